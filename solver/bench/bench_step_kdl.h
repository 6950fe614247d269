// bench_step_kdl.h: the C interface of the Orocos KDL side of solver/bench/bench_step.c.
//
// Only the benchmark links KDL (CMake adds solver/bench/bench_step_kdl.cpp and defines
// CT_HAVE_KDL=1 when pkg-config finds orocos-kdl). The chain is a serial chain of revolute
// joints about the x, y or z axis of their own frame, described by the caller so that the
// C side builds the MuJoCo model and the KDL chain from the same numbers.
// No C++ exception crosses this interface: errors are return codes and messages.
#ifndef BENCH_STEP_KDL_H
#define BENCH_STEP_KDL_H

#ifdef __cplusplus
extern "C" {
#endif

#define CTB_KDL_MAX_JOINTS 16

// ---------------------------------------------------------------- chain description
// One revolute joint. Its frame is the previous joint's frame (after that joint's rotation)
// translated by `offset`; for the first joint, the base frame translated by `offset`.
typedef struct ctb_kdl_joint_ {
  double offset[3];  // translation from the previous joint's frame, in that frame (m)
  int axis;          // rotation axis in the joint's own frame: 0 = x, 1 = y, 2 = z
} ctb_kdl_joint;

// the KDL chain, its solvers and the task of the timed calls (opaque)
typedef struct ctb_kdl_ ctb_kdl;

// ---------------------------------------------------------------- life cycle
// Build the chain: a fixed segment from the world origin to `base` (m), the joints, and the
// tip point `tip` (m, in the last joint's frame). Returns NULL and writes a message into err
// (err_sz bytes) on failure.
ctb_kdl* ctb_kdl_create(const double base[3], const ctb_kdl_joint* joints, int njoints,
                        const double tip[3], char* err, int err_sz);

// Free everything (safe on NULL).
void ctb_kdl_free(ctb_kdl* k);

// Version string of the KDL headers the benchmark was compiled with (never NULL).
const char* ctb_kdl_version(void);

// ---------------------------------------------------------------- computations
// J (6 x n, row-major) = KDL's Jacobian of the tip point at q (n), in world axes: rows
// vx vy vz (m/rad) then wx wy wz (rad/rad), the layout of mj_jacSite's jacp over jacr.
// Returns 0, or a negative KDL error code.
int ctb_kdl_jacobian(ctb_kdl* k, const double* q, double* J);

// pos (3, m) = the tip position at q (n) through ChainFkSolverPos_recursive::JntToCart.
// Returns 0, or a negative KDL error code.
int ctb_kdl_tip_position(ctb_kdl* k, const double* q, double pos[3]);

// The task of ctb_kdl_solve and of the timed loops: joint positions q (n, rad), the twist
// (vx vy vz m, wx wy wz rad, KDL's order), and the null-space criterion of
// ChainIkSolverVel_pinv_nso: setOptPos(opt_pos) (n, rad), setWeights(weights) (n), and
// setAlpha(alpha) (dimensionless). Returns 0, or a negative KDL error code.
int ctb_kdl_set_task(ctb_kdl* k, const double* q, const double twist[6], const double* opt_pos,
                     const double* weights, double alpha);

// qdot (n, rad) = ChainIkSolverVel_pinv_nso::CartToJnt on the task. Returns 0, or a negative
// KDL error code.
int ctb_kdl_solve(ctb_kdl* k, double* qdot);

// iters calls of CartToJnt on the task (the timed loop). Returns the last call's code.
int ctb_kdl_solve_loop(ctb_kdl* k, long iters);

// iters calls of ChainJntToJacSolver::JntToJac at the task's q (KDL's share of CartToJnt
// spent on the Jacobian). Returns the last call's code.
int ctb_kdl_jacobian_loop(ctb_kdl* k, long iters);

// iters calls of ChainFkSolverPos_recursive::JntToCart at the task's q (the tip position a
// KDL user needs besides CartToJnt to know the task error dx). Returns the last call's code.
int ctb_kdl_fk_loop(ctb_kdl* k, long iters);

#ifdef __cplusplus
}
#endif

#endif
