// step_leg.c: the step benchmark's leg chain, its task and its set-up (step_bench.h,
// docs/benchmark.md).
#include "step_bench.h"

#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "ct/kin/ct_model.h"
#include "ct/walk/ct_walker.h"

// ---------------------------------------------------------------- the leg chain

// A right leg of a 1.75 m adult hanging from a fixed pelvis: hip joint centre 0.93 m above
// the floor, thigh 0.43 m, shank 0.42 m, ankle 0.07 m above the floor, toe joint
// (metatarsal heads) 0.14 m ahead of and 0.05 m below the ankle, toe tip 0.05 m further.
// Axes: x forward, y left, z up; flexion about y, abduction and inversion about x, rotation
// about z. The hip and the ankle are groups of hinges in one body (applied in order).
static const char* const LEG_XML =
    "<mujoco model='leg7'>"
    "  <compiler angle='radian'/>"
    "  <option gravity='0 0 0'/>"
    "  <worldbody>"
    "    <body name='pelvis' pos='0 0 0.93'>"
    "      <geom type='sphere' size='0.08'/>"
    "      <body name='thigh' pos='0 -0.09 0'>"
    "        <joint name='hip_flex' axis='0 1 0'/>"
    "        <joint name='hip_abd' axis='1 0 0'/>"
    "        <joint name='hip_rot' axis='0 0 1'/>"
    "        <geom type='capsule' fromto='0 0 0 0 0 -0.43' size='0.06'/>"
    "        <body name='shank' pos='0 0 -0.43'>"
    "          <joint name='knee' axis='0 1 0'/>"
    "          <geom type='capsule' fromto='0 0 0 0 0 -0.42' size='0.045'/>"
    "          <body name='foot' pos='0 0 -0.42'>"
    "            <joint name='ankle_flex' axis='0 1 0'/>"
    "            <joint name='ankle_inv' axis='1 0 0'/>"
    "            <geom type='box' size='0.09 0.04 0.025' pos='0.05 0 -0.045'/>"
    "            <body name='toes' pos='0.14 0 -0.05'>"
    "              <joint name='toe' axis='0 1 0'/>"
    "              <geom type='box' size='0.025 0.04 0.01' pos='0.025 0 -0.01'/>"
    "              <site name='toe_tip' pos='0.05 0 -0.02'/>"
    "            </body>"
    "          </body>"
    "        </body>"
    "      </body>"
    "    </body>"
    "  </worldbody>"
    "</mujoco>";


#ifdef CT_HAVE_KDL
// the same chain for KDL, from the numbers of LEG_XML (checked through the Jacobians)
const double LEG_BASE[3] = {0.0, -0.09, 0.93};  // hip joint centre in the world (m)
const ctb_kdl_joint LEG_KDL[NJ] = {
    {{0.0, 0.0, 0.0}, 1},     // hip_flex
    {{0.0, 0.0, 0.0}, 0},     // hip_abd
    {{0.0, 0.0, 0.0}, 2},     // hip_rot
    {{0.0, 0.0, -0.43}, 1},   // knee
    {{0.0, 0.0, -0.42}, 1},   // ankle_flex
    {{0.0, 0.0, 0.0}, 0},     // ankle_inv
    {{0.14, 0.0, -0.05}, 1},  // toe
};
const double LEG_TIP[3] = {0.05, 0.0, -0.02};  // toe tip in the toe frame (m)
const double KDL_ALPHA = 0.25;                 // pinv_nso null-space gain (its default)
#endif

// Stance pose (rad): hip flexed 3.4 deg, slightly abducted and rotated, knee flexed 3 deg,
// the foot flat within a degree.
const double LEG_POSE[NJ] = {-0.06, 0.02, 0.03, 3.0 * mjPI / 180.0, 0.01, -0.015, 0.02};

// ---------------------------------------------------------------- the task
// scalar step: lower the toe tip by 4 mm, transition value 0.6
const double TASK_DX_Z = -0.004;  // m
const double TASK_F_Z = 0.6;
// the secondary task dz: a coach-trainee configuration gap (rad)
const double TASK_DZ[NJ] = {0.010, -0.004, 0.006, 0.015, -0.008, 0.003, 0.012};
// 6-row step: toe tip displacement (m) and rotation (rad), world axes, and a mixed F
const double TASK_DX6[6] = {0.002, -0.001, -0.004, 0.010, -0.005, 0.002};
const double TASK_F6[6] = {1.0, 1.0, 0.6, 0.0, 0.5, 1.0};
const double TASK_ONES6[6] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};

// the SVD backends alone (certified path off), and the library default (certified normal-
// equation path first, Jacobi SVD when the certificate fails: ct_solve.h)
const char* const BK_NAME[BK_COUNT] = {"jacobi", "lapack", "default"};

// J6 (6 x chain) from jacp and jacr (3 x nv each)
void step_gather_j6(bench* b, double* J6) {
  int r, k, nv = b->m->nv;
  for (r = 0; r < 3; r++) {
    for (k = 0; k < NJ; k++) {
      J6[r * NJ + k] = b->jacp[r * nv + b->chain.dof[k]];
      J6[(r + 3) * NJ + k] = b->jacr[r * nv + b->chain.dof[k]];
    }
  }
}

// ---------------------------------------------------------------- set-up
int step_init(bench* b, char* err, int err_sz) {
  int nv, k;
  memset(b, 0, sizeof(*b));
  b->m = ct_model_from_string(LEG_XML, err, err_sz);
  if (!b->m) return 1;
  b->d = mj_makeData(b->m);
  nv = b->m->nv;
  b->jacp = (mjtNum*)calloc((size_t)(9 * nv), sizeof(mjtNum));
  if (!b->d || !b->jacp) {
    snprintf(err, (size_t)err_sz, "out of memory");
    return 1;
  }
  b->jacr = b->jacp + 3 * nv;
  b->scratch = b->jacr + 3 * nv;
  if (ct_chain_from_joints(&b->chain, b->m, ct_walker_leg_joint_short, NJ, err, err_sz) != CT_OK) return 1;
  b->site = mj_name2id(b->m, mjOBJ_SITE, "toe_tip");
  if (b->site < 0 || b->chain.ndof != NJ) {
    snprintf(err, (size_t)err_sz, "leg model: no site toe_tip or not %d dofs", NJ);
    return 1;
  }

  // the pose, and the Jacobians the "step" cases are given
  for (k = 0; k < NJ; k++) {
    int jnt = mj_name2id(b->m, mjOBJ_JOINT, ct_walker_leg_joint_short[k]);
    b->d->qpos[b->m->jnt_qposadr[jnt]] = LEG_POSE[k];
  }
  mj_kinematics(b->m, b->d);
  mj_comPos(b->m, b->d);
  mj_jacSite(b->m, b->d, b->jacp, b->jacr, b->site);
  step_gather_j6(b, b->J6);
  memcpy(b->jrow, b->J6 + 2 * NJ, sizeof(b->jrow));

  // the solver: library defaults, one definition per SVD backend
  if (ctu_solve_ws_init(&b->ws, 6, NJ) != CT_OK) {
    snprintf(err, (size_t)err_sz, "ctu_solve_ws_init failed");
    return 1;
  }
  b->def[BK_JACOBI] = ctu_default_pinv_def();
  b->def[BK_JACOBI].svd = CTU_SVD_JACOBI;
  b->def[BK_JACOBI].certified_fast = 0;
  b->def[BK_LAPACK] = ctu_default_pinv_def();
  b->def[BK_LAPACK].svd = CTU_SVD_LAPACK;
  b->def[BK_LAPACK].certified_fast = 0;
  b->def[BK_DEFAULT] = ctu_default_pinv_def();

  // the bare dgesvd: its workspace query, once
  {
    double q = 0.0;
    memcpy(b->svd_a, b->J6, sizeof(b->svd_a));
    if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', NJ, 6, b->svd_a, NJ, b->svd_s, b->svd_u,
                            NJ, b->svd_vt, 6, &q, -1) != 0) {
      snprintf(err, (size_t)err_sz, "dgesvd workspace query failed");
      return 1;
    }
    b->svd_lwork = (int)q;
    b->svd_work = (double*)malloc((size_t)b->svd_lwork * sizeof(double));
    if (!b->svd_work) {
      snprintf(err, (size_t)err_sz, "out of memory");
      return 1;
    }
  }
  return 0;
}

void step_free(bench* b) {
#ifdef CT_HAVE_KDL
  ctb_kdl_free(b->kdl6);
  ctb_kdl_free(b->kdl1);
#endif
  ctu_solve_ws_free(&b->ws);
  free(b->svd_work);
  free(b->jacp);
  if (b->d) mj_deleteData(b->d);
  if (b->m) mj_deleteModel(b->m);
}
