// bench_step_kdl.cpp: the Orocos KDL side of the step benchmark (see bench_step_kdl.h).
// Built only when KDL is found; the rest of the project never includes a KDL header.
#include "bench_step_kdl.h"

#include <cstdio>
#include <exception>
#include <memory>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_pinv_nso.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/config.h>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

struct ctb_kdl_ {
  // the solvers keep a reference to the chain: it is declared (built) first
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainJntToJacSolver> jnt2jac;
  std::unique_ptr<KDL::ChainIkSolverVel_pinv_nso> ik;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  unsigned int n = 0;
  KDL::JntArray q, qdot;   // the task's joint positions and the last solution
  KDL::JntArray qs;        // joint positions of the one-off queries (the task's q is kept)
  KDL::Twist twist;        // the task's twist
  KDL::Jacobian jac;       // scratch of ctb_kdl_jacobian and of the Jacobian loop
  KDL::Frame tip;          // scratch of the forward kinematics
};

static void set_err(char* err, int err_sz, const char* msg) {
  if (err && err_sz > 0) std::snprintf(err, static_cast<size_t>(err_sz), "%s", msg);
}

// KDL's joint type of a rotation axis index
static KDL::Joint::JointType rot_type(int axis) {
  return axis == 0 ? KDL::Joint::RotX : (axis == 1 ? KDL::Joint::RotY : KDL::Joint::RotZ);
}

static KDL::Vector vec(const double v[3]) { return KDL::Vector(v[0], v[1], v[2]); }

extern "C" ctb_kdl* ctb_kdl_create(const double base[3], const ctb_kdl_joint* joints,
                                   int njoints, const double tip[3], char* err, int err_sz) {
  if (!base || !joints || !tip || njoints < 1 || njoints > CTB_KDL_MAX_JOINTS) {
    set_err(err, err_sz, "kdl chain: invalid argument");
    return nullptr;
  }
  for (int i = 0; i < njoints; i++) {
    if (joints[i].axis < 0 || joints[i].axis > 2) {
      set_err(err, err_sz, "kdl chain: joint axis must be 0 (x), 1 (y) or 2 (z)");
      return nullptr;
    }
  }
  try {
    std::unique_ptr<ctb_kdl> k(new ctb_kdl());
    // world -> first joint: a fixed segment (no Jacobian column)
    KDL::Vector first = vec(base) + vec(joints[0].offset);
    k->chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::None), KDL::Frame(first)));
    // segment i: the rotation of joint i, then the offset to joint i+1 (or to the tip)
    for (int i = 0; i < njoints; i++) {
      const double* next = i + 1 < njoints ? joints[i + 1].offset : tip;
      k->chain.addSegment(KDL::Segment(KDL::Joint(rot_type(joints[i].axis)),
                                       KDL::Frame(vec(next))));
    }
    k->n = k->chain.getNrOfJoints();
    k->jnt2jac.reset(new KDL::ChainJntToJacSolver(k->chain));
    k->ik.reset(new KDL::ChainIkSolverVel_pinv_nso(k->chain));
    k->fk.reset(new KDL::ChainFkSolverPos_recursive(k->chain));
    k->q.resize(k->n);
    k->qs.resize(k->n);
    k->qdot.resize(k->n);
    k->jac.resize(k->n);
    return k.release();
  } catch (const std::exception& e) {
    set_err(err, err_sz, e.what());
    return nullptr;
  }
}

extern "C" void ctb_kdl_free(ctb_kdl* k) { delete k; }

extern "C" const char* ctb_kdl_version(void) { return KDL_VERSION_STRING; }

extern "C" int ctb_kdl_jacobian(ctb_kdl* k, const double* q, double* J) {
  if (!k || !q || !J) return KDL::SolverI::E_UNDEFINED;
  for (unsigned int i = 0; i < k->n; i++) k->qs(i) = q[i];
  int rc = k->jnt2jac->JntToJac(k->qs, k->jac);
  if (rc < 0) return rc;
  // the Jacobian's reference point is the chain's tip, its axes the base (world) axes
  for (unsigned int r = 0; r < 6; r++)
    for (unsigned int c = 0; c < k->n; c++) J[r * k->n + c] = k->jac(r, c);
  return 0;
}

extern "C" int ctb_kdl_tip_position(ctb_kdl* k, const double* q, double pos[3]) {
  if (!k || !q || !pos) return KDL::SolverI::E_UNDEFINED;
  for (unsigned int i = 0; i < k->n; i++) k->qs(i) = q[i];
  int rc = k->fk->JntToCart(k->qs, k->tip);
  for (int i = 0; i < 3; i++) pos[i] = k->tip.p(i);
  return rc < 0 ? rc : 0;
}

extern "C" int ctb_kdl_set_task(ctb_kdl* k, const double* q, const double twist[6],
                                const double* opt_pos, const double* weights, double alpha) {
  if (!k || !q || !twist || !opt_pos || !weights) return KDL::SolverI::E_UNDEFINED;
  KDL::JntArray opt(k->n), w(k->n);
  for (unsigned int i = 0; i < k->n; i++) {
    k->q(i) = q[i];
    opt(i) = opt_pos[i];
    w(i) = weights[i];
  }
  k->twist = KDL::Twist(KDL::Vector(twist[0], twist[1], twist[2]),
                        KDL::Vector(twist[3], twist[4], twist[5]));
  int rc = k->ik->setOptPos(opt);
  if (rc < 0) return rc;
  rc = k->ik->setWeights(w);
  if (rc < 0) return rc;
  return k->ik->setAlpha(alpha);
}

extern "C" int ctb_kdl_solve(ctb_kdl* k, double* qdot) {
  if (!k || !qdot) return KDL::SolverI::E_UNDEFINED;
  int rc = k->ik->CartToJnt(k->q, k->twist, k->qdot);
  for (unsigned int i = 0; i < k->n; i++) qdot[i] = k->qdot(i);
  return rc;
}

extern "C" int ctb_kdl_solve_loop(ctb_kdl* k, long iters) {
  int rc = 0;
  if (!k) return KDL::SolverI::E_UNDEFINED;
  for (long it = 0; it < iters; it++) rc = k->ik->CartToJnt(k->q, k->twist, k->qdot);
  return rc;
}

extern "C" int ctb_kdl_jacobian_loop(ctb_kdl* k, long iters) {
  int rc = 0;
  if (!k) return KDL::SolverI::E_UNDEFINED;
  for (long it = 0; it < iters; it++) rc = k->jnt2jac->JntToJac(k->q, k->jac);
  return rc;
}

extern "C" int ctb_kdl_fk_loop(ctb_kdl* k, long iters) {
  int rc = 0;
  if (!k) return KDL::SolverI::E_UNDEFINED;
  for (long it = 0; it < iters; it++) rc = k->fk->JntToCart(k->q, k->tip);
  return rc;
}
