// ct_loop.h: the baseline of the paper's Fig. 1a, the "simple correction loop": the CURRENT
// coach configuration is corrected by constant-time iterations until the constraints hold.
// Each iteration moves the constrained values by at most max_step towards their limit
// (little-movement hypothesis) while the secondary task is configuration tracking only,
// proportional to the gap between the coach configuration and the current one:
//   q <- q + J+ sat(dx, max_step) + (I - J+ J) gain (q_coach - q)
// It forgets the coach's kinematics (Fig. 1b) and its cost grows with the deviation.
#ifndef CT_LOOP_H
#define CT_LOOP_H

#include "ct/kin/ct_constraint.h"
#include "ct/math/ct_solve.h"

#define CT_LOOP_MAX_ROWS 8

typedef struct ct_loop_def_ {
  int max_iter;         // iteration budget per frame; default 200
  double max_step;      // largest change of a constrained value per iteration (its units, m); default 0.005
  double gain;          // configuration-tracking gain per iteration, [0,1]; default 0.1
  ctu_pinv_def pinv;    // damping
} ct_loop_def;

// Default definition.
ct_loop_def ct_default_loop_def(void);

typedef struct ct_loop_result_ {
  int iterations;          // iterations run
  int converged;           // 1 if every row holds (within its tolerance) at the end
  double violation;        // largest remaining violation beyond TI (units of the rows), 0 if none
  int kinematics_evals;    // number of ct_kin_forward calls
} ct_loop_result;

typedef struct ct_loop_ws_ {
  int nv;
  ctu_solve_ws solve;
  mjtNum *scratch, *jfull, *gap, *qvel;
  double *J, *dx, *f, *dz, *dth;
} ct_loop_ws;

// Allocate a workspace for a model with nv dofs.
ct_status ct_loop_ws_init(ct_loop_ws* ws, int nv);

// Free a workspace.
void ct_loop_ws_free(ct_loop_ws* ws);

// Correct d, which on entry holds the current coach configuration (qpos), in place, on the
// chain's dofs; qpos_coach (nq) is the configuration to track (it must not alias d->qpos).
// Rows are evaluated strictly (the goal is the limit TI, no transition zone). Returns CT_OK
// or CT_ERR_NOT_CONVERGED (the result is filled in both cases).
// Details decided here:
// - one iteration = ct_kin_forward, evaluate every row; stop if every row holds
//   (!ct_con_violated) or max_iter iterations have run; else one update of the chain's dofs.
//   So kinematics_evals = iterations + 1 and d is forward-consistent on return.
// - strict row: a violated row has f = 1 and dx = TI - xt (an equality: the TI of the violated
//   side of its band), clamped to [-max_step, max_step] row by row; a row that holds is
//   left out of the main task (active set: only the violated rows are solved), so that a
//   satisfied point is not pinned to the secondary task.
// - secondary task: dz = gain * ct_qpos_diff(q -> qpos_coach) on the chain's dofs; the dofs
//   outside the chain do not move.
// - errors: CT_ERR_ARG, CT_ERR_SIZE (nrows > CT_LOOP_MAX_ROWS, chain too long, nv mismatch),
//   CT_ERR_NUMERIC (non-finite row value), or the status of ctu_solve when it fails (an SVD
//   that does not converge is also CT_ERR_NOT_CONVERGED: res.iterations < max_iter then).
ct_status ct_loop_correct(ct_loop_ws* ws, const ct_loop_def* def, const mjModel* m, mjData* d,
                          const mjtNum* qpos_coach, const ct_chain* chain, const ct_con* rows,
                          int nrows, ct_loop_result* res);

#endif
