// bench_step.c: the cost of one Coach-Trainee correction step on a 7-joint leg chain.
//
// Measures, in one run, on one leg chain at one stance pose (docs/benchmark.md):
//   - one site Jacobian from q through MuJoCo (mj_kinematics + mj_comPos + mj_jacSite), the
//     baseline every step needs, and its three parts;
//   - our scalar step (ct_solve_scalar on the height row) and our 6-row step (ct_solve on the
//     6 x 7 site Jacobian, for each SVD backend), each given the Jacobian ("step") and from q
//     ("full" = the baseline + the step);
//   - Orocos KDL's ChainIkSolverVel_pinv_nso::CartToJnt on the same chain and task (when the
//     build found KDL), which computes its own Jacobian: it is compared with the full steps.
// Before timing, it checks that the KDL chain is the MuJoCo chain (Jacobians equal to 1e-9)
// and that KDL and ct_solve solve the same 6-row task (same dtheta, undamped, F = 1).
//
// Timing: every case runs in batches of N calls; the batches of all cases are interleaved
// (case 1, case 2, ..., case 1, ...) so that a slow phase of the shared machine hits every
// case alike; each case reports the median, min and max over the batches of the per-call
// thread CPU time (clock_gettime(CLOCK_THREAD_CPUTIME_ID): time spent waiting for a
// processor is not counted) and the median wall time (CLOCK_MONOTONIC).
// Ratios are ratios of medians. No timing is asserted: the exit status is 1 only when a
// check fails, 2 on a usage error.
#define _POSIX_C_SOURCE 200809L

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <mujoco/mujoco.h>

#include "ct/kin/ct_kin.h"
#include "ct/kin/ct_model.h"
#include "ct/math/ct_solve.h"

#ifdef CT_HAVE_KDL
#include "bench_step_kdl.h"
#endif

// ---------------------------------------------------------------- the leg chain
#define NJ 7                    // joints of the chain
#define NB_MAX 31               // most batches accepted by --batches
#define BATCH_TARGET_NS 5.0e6   // calibrated batch length (ns of CPU time)
#define JAC_TOL 1e-9            // KDL vs MuJoCo Jacobian entries (m/rad, rad/rad)
#define SOL_TOL 1e-9            // KDL vs ct_solve dtheta entries (rad)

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

static const char* const LEG_JOINTS[NJ] = {"hip_flex", "hip_abd",   "hip_rot", "knee",
                                           "ankle_flex", "ankle_inv", "toe"};

#ifdef CT_HAVE_KDL
// the same chain for KDL, from the numbers of LEG_XML (checked through the Jacobians)
static const double LEG_BASE[3] = {0.0, -0.09, 0.93};  // hip joint centre in the world (m)
static const ctb_kdl_joint LEG_KDL[NJ] = {
    {{0.0, 0.0, 0.0}, 1},     // hip_flex
    {{0.0, 0.0, 0.0}, 0},     // hip_abd
    {{0.0, 0.0, 0.0}, 2},     // hip_rot
    {{0.0, 0.0, -0.43}, 1},   // knee
    {{0.0, 0.0, -0.42}, 1},   // ankle_flex
    {{0.0, 0.0, 0.0}, 0},     // ankle_inv
    {{0.14, 0.0, -0.05}, 1},  // toe
};
static const double LEG_TIP[3] = {0.05, 0.0, -0.02};  // toe tip in the toe frame (m)
static const double KDL_ALPHA = 0.25;                 // pinv_nso null-space gain (its default)
#endif

// Stance pose (rad): hip flexed 3.4 deg, slightly abducted and rotated, knee flexed 3 deg,
// the foot flat within a degree.
static const double LEG_POSE[NJ] = {-0.06, 0.02, 0.03, 3.0 * 3.14159265358979323846 / 180.0,
                                    0.01, -0.015, 0.02};

// ---------------------------------------------------------------- the task
// scalar step: lower the toe tip by 4 mm, transition value 0.6
static const double TASK_DX_Z = -0.004;  // m
static const double TASK_F_Z = 0.6;
// the secondary task dz: a coach-trainee configuration gap (rad)
static const double TASK_DZ[NJ] = {0.010, -0.004, 0.006, 0.015, -0.008, 0.003, 0.012};
// 6-row step: toe tip displacement (m) and rotation (rad), world axes, and a mixed F
static const double TASK_DX6[6] = {0.002, -0.001, -0.004, 0.010, -0.005, 0.002};
static const double TASK_F6[6] = {1.0, 1.0, 0.6, 0.0, 0.5, 1.0};
static const double TASK_ONES6[6] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};

// ---------------------------------------------------------------- benchmark state
enum { BK_JACOBI = 0, BK_LAPACK = 1, BK_DEFAULT = 2, BK_COUNT = 3 };
// the SVD backends alone (certified path off), and the library default (certified normal-
// equation path first, Jacobi SVD when the certificate fails: ct_solve.h)
static const char* const BK_NAME[BK_COUNT] = {"jacobi", "lapack", "default"};

typedef struct bench_ {
  mjModel* m;
  mjData* d;
  ct_chain chain;
  int site;
  mjtNum* jacp;          // (3 x nv) site translation Jacobian
  mjtNum* jacr;          // (3 x nv) site rotation Jacobian
  mjtNum* scratch;       // (3 x nv) for ct_site_jac_axis
  double jrow[NJ];       // height row of the site Jacobian over the chain (m/rad)
  double jrow_tmp[NJ];   // the same, recomputed by the full scalar step
  double J6[6 * NJ];     // 6 x 7 site Jacobian over the chain (rows jacp then jacr)
  double dtheta[NJ];     // the last step (rad)
  ct_solve_ws ws;        // ct_solve workspace, 6 x 7
  ctu_pinv_def def[BK_COUNT];  // library defaults, one per SVD backend
  // LAPACKE_dgesvd_work alone on the Jacobian, the layout of the LAPACK backend
  double svd_a[6 * NJ], svd_s[6], svd_u[NJ * 6], svd_vt[6 * 6];
  double* svd_work;
  int svd_lwork;
  int bad;               // nonzero status seen inside a timed loop
  double sink;           // results read after each loop
#ifdef CT_HAVE_KDL
  ctb_kdl* kdl6;         // the 6-row task (the 6-D twist of TASK_DX6)
  ctb_kdl* kdl1;         // the scalar task as a KDL user writes it: only vz != 0
#endif
} bench;

// ---------------------------------------------------------------- timed loops
static volatile double g_sink;

// each runs iters calls of the case; arg selects the SVD backend where there is one

static void run_kinematics(bench* b, long iters, int arg) {
  long it;
  (void)arg;
  for (it = 0; it < iters; it++) mj_kinematics(b->m, b->d);
}

static void run_compos(bench* b, long iters, int arg) {
  long it;
  (void)arg;
  for (it = 0; it < iters; it++) mj_comPos(b->m, b->d);
}

static void run_jacsite(bench* b, long iters, int arg) {
  long it;
  (void)arg;
  for (it = 0; it < iters; it++) mj_jacSite(b->m, b->d, b->jacp, b->jacr, b->site);
  b->sink += b->jacp[0];
}

static void run_kin_jac(bench* b, long iters, int arg) {
  long it;
  (void)arg;
  for (it = 0; it < iters; it++) {
    mj_kinematics(b->m, b->d);
    mj_comPos(b->m, b->d);
    mj_jacSite(b->m, b->d, b->jacp, b->jacr, b->site);
  }
  b->sink += b->jacp[0];
}

static void run_scalar_step(bench* b, long iters, int arg) {
  long it;
  (void)arg;
  for (it = 0; it < iters; it++)
    b->bad |= ct_solve_scalar(&b->def[0], b->dtheta, b->jrow, TASK_DX_Z, TASK_F_Z, TASK_DZ, NJ,
                              NULL) != CT_OK;
  b->sink += b->dtheta[0];
}

static void run_scalar_full(bench* b, long iters, int arg) {
  long it;
  (void)arg;
  for (it = 0; it < iters; it++) {
    mj_kinematics(b->m, b->d);
    mj_comPos(b->m, b->d);
    ct_site_jac_axis(b->m, b->d, b->site, 2, &b->chain, b->jrow_tmp, NULL, b->scratch);
    b->bad |= ct_solve_scalar(&b->def[0], b->dtheta, b->jrow_tmp, TASK_DX_Z, TASK_F_Z, TASK_DZ,
                              NJ, NULL) != CT_OK;
  }
  b->sink += b->dtheta[0];
}

// J6 (6 x chain) from jacp and jacr (3 x nv each)
static void gather_j6(bench* b, double* J6) {
  int r, k, nv = b->m->nv;
  for (r = 0; r < 3; r++) {
    for (k = 0; k < NJ; k++) {
      J6[r * NJ + k] = b->jacp[r * nv + b->chain.dof[k]];
      J6[(r + 3) * NJ + k] = b->jacr[r * nv + b->chain.dof[k]];
    }
  }
}

static void run_six_step(bench* b, long iters, int arg) {
  long it;
  for (it = 0; it < iters; it++)
    b->bad |= ct_solve(&b->ws, &b->def[arg], b->dtheta, b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6, NJ,
                       NULL) != CT_OK;
  b->sink += b->dtheta[0];
}

static void run_six_full(bench* b, long iters, int arg) {
  double J6[6 * NJ];
  long it;
  for (it = 0; it < iters; it++) {
    mj_kinematics(b->m, b->d);
    mj_comPos(b->m, b->d);
    mj_jacSite(b->m, b->d, b->jacp, b->jacr, b->site);
    gather_j6(b, J6);
    b->bad |= ct_solve(&b->ws, &b->def[arg], b->dtheta, J6, TASK_DX6, TASK_F6, TASK_DZ, 6, NJ,
                       NULL) != CT_OK;
  }
  b->sink += b->dtheta[0];
}

// the SVD call of the LAPACK backend: the row-major 6 x 7 buffer read as J^T (7 x 6)
// column-major, thin U and V^T; arg 1 = singular values only
static void run_dgesvd(bench* b, long iters, int arg) {
  char job = arg ? 'N' : 'S';
  long it;
  for (it = 0; it < iters; it++) {
    memcpy(b->svd_a, b->J6, sizeof(b->svd_a));
    b->bad |= LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, job, job, NJ, 6, b->svd_a, NJ, b->svd_s,
                                  b->svd_u, NJ, b->svd_vt, 6, b->svd_work, b->svd_lwork) != 0;
  }
  b->sink += b->svd_s[0];
}

#ifdef CT_HAVE_KDL
static void run_kdl_jac(bench* b, long iters, int arg) {
  (void)arg;
  b->bad |= ctb_kdl_jacobian_loop(b->kdl6, iters) < 0;
}

static void run_kdl_fk(bench* b, long iters, int arg) {
  (void)arg;
  b->bad |= ctb_kdl_fk_loop(b->kdl6, iters) < 0;
}

static void run_kdl_six(bench* b, long iters, int arg) {
  (void)arg;
  b->bad |= ctb_kdl_solve_loop(b->kdl6, iters) < 0;
}

static void run_kdl_scalar(bench* b, long iters, int arg) {
  (void)arg;
  b->bad |= ctb_kdl_solve_loop(b->kdl1, iters) < 0;
}
#endif

// ---------------------------------------------------------------- cases
typedef struct bench_case_ {
  const char* name;
  const char* what;
  void (*run)(bench* b, long iters, int arg);
  int arg;
  long iters;            // calls per batch
  double cpu[NB_MAX];    // per-call thread CPU time of each batch (ns)
  double wall[NB_MAX];   // per-call wall time of each batch (ns)
  double med, min, max, wall_med;
} bench_case;

enum {
  C_KIN, C_COMPOS, C_JACSITE, C_KIN_JAC,
  C_SCALAR_STEP, C_SCALAR_FULL,
  C_SIX_STEP_J, C_SIX_STEP_L, C_SIX_FULL_J, C_SIX_FULL_L, C_SIX_STEP_D, C_SIX_FULL_D,
  C_DGESVD, C_DGESVD_N,
#ifdef CT_HAVE_KDL
  C_KDL_JAC, C_KDL_FK, C_KDL_SIX, C_KDL_SCALAR,
#endif
  C_COUNT
};

static bench_case g_cases[C_COUNT] = {
    {"mj_kinematics", "mj_kinematics alone", run_kinematics, 0, 0, {0}, {0}, 0, 0, 0, 0},
    {"mj_comPos", "mj_comPos alone (cdof, subtree com: read by mj_jacSite)", run_compos, 0, 0,
     {0}, {0}, 0, 0, 0, 0},
    {"mj_jacSite", "mj_jacSite alone (jacp + jacr, 3 x nv each)", run_jacsite, 0, 0, {0}, {0}, 0,
     0, 0, 0},
    {"kin_jac", "BASELINE: mj_kinematics + mj_comPos + mj_jacSite, a site Jacobian from q",
     run_kin_jac, 0, 0, {0}, {0}, 0, 0, 0, 0},
    {"scalar_step", "ct_solve_scalar on the height row (row given)", run_scalar_step, 0, 0, {0},
     {0}, 0, 0, 0, 0},
    {"scalar_full", "kin_jac (jacp only) + height row + ct_solve_scalar", run_scalar_full, 0, 0,
     {0}, {0}, 0, 0, 0, 0},
    {"six_step_jacobi", "ct_solve 6 x 7, mixed F, Jacobi SVD (J given)", run_six_step,
     BK_JACOBI, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_step_lapack", "ct_solve 6 x 7, mixed F, LAPACKE dgesvd (J given)", run_six_step,
     BK_LAPACK, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_full_jacobi", "kin_jac + 6 x 7 gather + ct_solve, Jacobi SVD", run_six_full, BK_JACOBI,
     0, {0}, {0}, 0, 0, 0, 0},
    {"six_full_lapack", "kin_jac + 6 x 7 gather + ct_solve, LAPACKE dgesvd", run_six_full,
     BK_LAPACK, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_step_default", "ct_solve 6 x 7, mixed F, library default: certified path (J given)",
     run_six_step, BK_DEFAULT, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_full_default", "kin_jac + 6 x 7 gather + ct_solve, library default", run_six_full,
     BK_DEFAULT, 0, {0}, {0}, 0, 0, 0, 0},
    {"dgesvd", "LAPACKE_dgesvd_work alone, 6 x 7, thin U and V (the LAPACK backend's call)",
     run_dgesvd, 0, 0, {0}, {0}, 0, 0, 0, 0},
    {"dgesvd_values", "LAPACKE_dgesvd_work alone, 6 x 7, singular values only", run_dgesvd, 1, 0,
     {0}, {0}, 0, 0, 0, 0},
#ifdef CT_HAVE_KDL
    {"kdl_jac", "KDL ChainJntToJacSolver::JntToJac alone", run_kdl_jac, 0, 0, {0}, {0}, 0, 0, 0,
     0},
    {"kdl_fk", "KDL ChainFkSolverPos_recursive::JntToCart alone (the tip position)", run_kdl_fk,
     0, 0, {0}, {0}, 0, 0, 0, 0},
    {"kdl_six", "KDL pinv_nso CartToJnt, 6-D twist (its own Jacobian inside)", run_kdl_six, 0, 0,
     {0}, {0}, 0, 0, 0, 0},
    {"kdl_scalar", "KDL pinv_nso CartToJnt, twist with only vz != 0 (no 1-row API)",
     run_kdl_scalar, 0, 0, {0}, {0}, 0, 0, 0, 0},
#endif
};

// ---------------------------------------------------------------- timing
static double clock_ns(clockid_t id) {
  struct timespec ts;
  clock_gettime(id, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

// one batch of c: per-call CPU and wall time (ns)
static void time_batch(bench* b, const bench_case* c, long iters, double* cpu, double* wall) {
  double w0 = clock_ns(CLOCK_MONOTONIC), c0 = clock_ns(CLOCK_THREAD_CPUTIME_ID), w1, c1;
  c->run(b, iters, c->arg);
  c1 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
  w1 = clock_ns(CLOCK_MONOTONIC);
  *cpu = (c1 - c0) / (double)iters;
  *wall = (w1 - w0) / (double)iters;
}

// calls per batch: doubled until a batch takes BATCH_TARGET_NS of CPU time
static long calibrate(bench* b, const bench_case* c) {
  long iters = 1;
  double cpu, wall;
  for (;;) {
    time_batch(b, c, iters, &cpu, &wall);
    if (cpu * (double)iters >= BATCH_TARGET_NS || iters >= (1L << 26)) break;
    iters *= 2;
  }
  return iters;
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double median(const double* v, int n) {
  double s[NB_MAX];
  memcpy(s, v, (size_t)n * sizeof(double));
  qsort(s, (size_t)n, sizeof(double), cmp_double);
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

static void run_all(bench* b, int nbatch, long reps) {
  int i, k;
  double cpu, wall;
  // calls per batch, and one warm-up batch of each case
  for (i = 0; i < C_COUNT; i++) {
    g_cases[i].iters = reps > 0 ? reps : calibrate(b, &g_cases[i]);
    time_batch(b, &g_cases[i], g_cases[i].iters, &cpu, &wall);
  }
  // interleaved batches
  for (k = 0; k < nbatch; k++)
    for (i = 0; i < C_COUNT; i++)
      time_batch(b, &g_cases[i], g_cases[i].iters, &g_cases[i].cpu[k], &g_cases[i].wall[k]);
  for (i = 0; i < C_COUNT; i++) {
    bench_case* c = &g_cases[i];
    c->med = median(c->cpu, nbatch);
    c->wall_med = median(c->wall, nbatch);
    c->min = c->max = c->cpu[0];
    for (k = 1; k < nbatch; k++) {
      if (c->cpu[k] < c->min) c->min = c->cpu[k];
      if (c->cpu[k] > c->max) c->max = c->cpu[k];
    }
  }
}

// ---------------------------------------------------------------- set-up and checks
static int bench_init(bench* b, char* err, int err_sz) {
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
  if (ct_chain_from_joints(&b->chain, b->m, LEG_JOINTS, NJ, err, err_sz) != CT_OK) return 1;
  b->site = mj_name2id(b->m, mjOBJ_SITE, "toe_tip");
  if (b->site < 0 || b->chain.ndof != NJ) {
    snprintf(err, (size_t)err_sz, "leg model: no site toe_tip or not %d dofs", NJ);
    return 1;
  }

  // the pose, and the Jacobians the "step" cases are given
  for (k = 0; k < NJ; k++) {
    int jnt = mj_name2id(b->m, mjOBJ_JOINT, LEG_JOINTS[k]);
    b->d->qpos[b->m->jnt_qposadr[jnt]] = LEG_POSE[k];
  }
  mj_kinematics(b->m, b->d);
  mj_comPos(b->m, b->d);
  mj_jacSite(b->m, b->d, b->jacp, b->jacr, b->site);
  gather_j6(b, b->J6);
  memcpy(b->jrow, b->J6 + 2 * NJ, sizeof(b->jrow));

  // the solver: library defaults, one definition per SVD backend
  if (ct_solve_ws_init(&b->ws, 6, NJ) != CT_OK) {
    snprintf(err, (size_t)err_sz, "ct_solve_ws_init failed");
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

static void bench_free(bench* b) {
#ifdef CT_HAVE_KDL
  ctb_kdl_free(b->kdl6);
  ctb_kdl_free(b->kdl1);
#endif
  ct_solve_ws_free(&b->ws);
  free(b->svd_work);
  free(b->jacp);
  if (b->d) mj_deleteData(b->d);
  if (b->m) mj_deleteModel(b->m);
}

static double max_abs_diff(const double* a, const double* b, int n) {
  double e = 0.0;
  int i;
  for (i = 0; i < n; i++)
    if (fabs(a[i] - b[i]) > e || a[i] != a[i] || b[i] != b[i]) e = fabs(a[i] - b[i]);
  return e;
}

// singular values and damping of the 6-row step at the pose, and the two backends' agreement
static int check_solver(bench* b) {
  double dt[BK_COUNT][NJ];
  ctu_pinv_diag diag;
  int k, fails = 0;
  for (k = 0; k < BK_COUNT; k++) {
    if (ct_solve(&b->ws, &b->def[k], dt[k], b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6, NJ, &diag) !=
        CT_OK) {
      printf("check: ct_solve (%s) failed at the benchmark pose: FAIL\n", BK_NAME[k]);
      fails++;
    }
  }
  if (ct_solve(&b->ws, &b->def[BK_JACOBI], dt[BK_JACOBI], b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6,
               NJ, &diag) == CT_OK)
    printf("pose: 6 x 7 Jacobian sigma_max %.4g, sigma_min %.4g (rank %d, %d damped below "
           "sigma0 %.3g)\n",
           diag.sigma_max, diag.sigma_min, diag.rank, diag.damped, b->def[0].sigma0);
  if (ct_solve(&b->ws, &b->def[BK_DEFAULT], dt[BK_DEFAULT], b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6,
               NJ, &diag) == CT_OK)
    printf("pose: the library default %s the certified path\n",
           diag.fast ? "takes" : "does not take");
  {
    double e = max_abs_diff(dt[BK_DEFAULT], dt[BK_JACOBI], NJ);
    int ok = e <= SOL_TOL;
    printf("check: 6-row step, default (certified) vs Jacobi SVD: max |ddtheta| = %.3g rad "
           "(tol %g): %s\n", e, SOL_TOL, ok ? "ok" : "FAIL");
    fails += !ok;
  }
  {
    double e = max_abs_diff(dt[BK_JACOBI], dt[BK_LAPACK], NJ);
    int ok = e <= SOL_TOL;
    printf("check: 6-row step, Jacobi vs LAPACKE backend: max |ddtheta| = %.3g rad (tol %g): "
           "%s\n", e, SOL_TOL, ok ? "ok" : "FAIL");
    fails += !ok;
  }
  // F = 1 and no damping: the step meets the main task, J dtheta = dx
  for (k = 0; k < BK_COUNT; k++) {
    ctu_pinv_def und = b->def[k];
    double jd[6], e;
    int r, c, ok;
    und.lambda_max = 0.0;
    ok = ct_solve(&b->ws, &und, dt[k], b->J6, TASK_DX6, TASK_ONES6, TASK_DZ, 6, NJ, NULL) == CT_OK;
    for (r = 0; r < 6; r++) {
      jd[r] = 0.0;
      for (c = 0; c < NJ; c++) jd[r] += b->J6[r * NJ + c] * dt[k][c];
    }
    e = max_abs_diff(jd, TASK_DX6, 6);
    ok = ok && e <= SOL_TOL;
    printf("check: 6-row step (%s, F = 1, undamped) meets the task: max |J dtheta - dx| = %.3g: "
           "%s\n", BK_NAME[k], e, ok ? "ok" : "FAIL");
    fails += !ok;
  }
  return fails;
}

#ifdef CT_HAVE_KDL
// the KDL chain and tasks, and the checks that they are ours
static int check_kdl(bench* b, char* err, int err_sz) {
  double Jk[6 * NJ], opt[NJ], w[NJ], tw1[6] = {0.0, 0.0, TASK_DX_Z, 0.0, 0.0, 0.0};
  double dk[NJ], dc[NJ];
  ctu_pinv_def und;
  int k, fails = 0, ok;
  double e;

  b->kdl6 = ctb_kdl_create(LEG_BASE, LEG_KDL, NJ, LEG_TIP, err, err_sz);
  b->kdl1 = b->kdl6 ? ctb_kdl_create(LEG_BASE, LEG_KDL, NJ, LEG_TIP, err, err_sz) : NULL;
  if (!b->kdl6 || !b->kdl1) {
    printf("check: KDL chain: %s: FAIL\n", err);
    return 1;
  }

  // the Jacobians of the two libraries at the pose
  if (ctb_kdl_jacobian(b->kdl6, LEG_POSE, Jk) != 0) {
    printf("check: KDL JntToJac failed: FAIL\n");
    return 1;
  }
  e = max_abs_diff(Jk, b->J6, 6 * NJ);
  ok = e <= JAC_TOL;
  printf("check: KDL Jacobian vs MuJoCo site Jacobian (6 x 7): max |diff| = %.3g (tol %g): %s\n",
         e, JAC_TOL, ok ? "ok" : "FAIL");
  fails += !ok;
  {
    double pk[3], pm[3];
    ct_site_pos(b->m, b->d, b->site, pm);
    ok = ctb_kdl_tip_position(b->kdl6, LEG_POSE, pk) == 0;
    e = ok ? max_abs_diff(pk, pm, 3) : HUGE_VAL;
    ok = ok && e <= JAC_TOL;
    printf("check: KDL tip vs MuJoCo site position (%.4f %.4f %.4f m): max |diff| = %.3g m: %s\n",
           pm[0], pm[1], pm[2], e, ok ? "ok" : "FAIL");
    fails += !ok;
  }

  // the null-space task: with unit weights, pinv_nso's secondary velocity is
  // alpha (opt_pos - q), so opt_pos = q + dz / alpha makes it our dz
  for (k = 0; k < NJ; k++) {
    opt[k] = LEG_POSE[k] + TASK_DZ[k] / KDL_ALPHA;
    w[k] = 1.0;
  }
  if (ctb_kdl_set_task(b->kdl6, LEG_POSE, TASK_DX6, opt, w, KDL_ALPHA) != 0 ||
      ctb_kdl_set_task(b->kdl1, LEG_POSE, tw1, opt, w, KDL_ALPHA) != 0) {
    printf("check: KDL set task failed: FAIL\n");
    return fails + 1;
  }

  // same 6-row task, same answer: F = 1 and no damping (pinv_nso has none)
  if (ctb_kdl_solve(b->kdl6, dk) != 0) {
    printf("check: KDL CartToJnt failed: FAIL\n");
    return fails + 1;
  }
  for (k = 0; k < BK_COUNT; k++) {
    und = b->def[k];
    und.lambda_max = 0.0;
    if (ct_solve(&b->ws, &und, dc, b->J6, TASK_DX6, TASK_ONES6, TASK_DZ, 6, NJ, NULL) != CT_OK) {
      printf("check: ct_solve undamped (%s) failed: FAIL\n", BK_NAME[k]);
      fails++;
      continue;
    }
    e = max_abs_diff(dk, dc, NJ);
    ok = e <= SOL_TOL;
    printf("check: KDL pinv_nso vs ct_solve (%s, F = 1, undamped): max |ddtheta| = %.3g rad "
           "(tol %g): %s\n", BK_NAME[k], e, SOL_TOL, ok ? "ok" : "FAIL");
    fails += !ok;
  }

  // the scalar task in KDL is a 6-row task with 5 zero rows: a different answer (reported)
  if (ctb_kdl_solve(b->kdl1, dk) == 0 &&
      ct_solve_scalar(&b->def[0], dc, b->jrow, TASK_DX_Z, 1.0, TASK_DZ, NJ, NULL) == CT_OK) {
    printf("note: the scalar task through KDL (twist vz only) also holds x, y and the rotation: "
           "its dtheta differs from ct_solve_scalar (f = 1) by up to %.3g rad\n",
           max_abs_diff(dk, dc, NJ));
  }
  return fails;
}
#endif

// ---------------------------------------------------------------- report
static double ratio(int num, int den) {
  return g_cases[den].med > 0.0 ? g_cases[num].med / g_cases[den].med : 0.0;
}

static void print_ratio(const char* name, double r, const char* def, double target) {
  if (target > 0.0)
    printf("ratio %-28s = %8.2f   %s; target >= %g: %s\n", name, r, def, target,
           r >= target ? "met" : "NOT met");
  else
    printf("ratio %-28s = %8.3f   %s\n", name, r, def);
}

static int write_csv(const char* path, int nbatch) {
  FILE* fp = fopen(path, "w");
  int i;
  if (!fp) return 1;
  fprintf(fp, "case,median_cpu_ns,min_cpu_ns,max_cpu_ns,median_wall_ns,calls_per_batch,batches\n");
  for (i = 0; i < C_COUNT; i++) {
    const bench_case* c = &g_cases[i];
    fprintf(fp, "%s,%.2f,%.2f,%.2f,%.2f,%ld,%d\n", c->name, c->med, c->min, c->max, c->wall_med,
            c->iters, nbatch);
  }
  return fclose(fp) != 0;
}

static void usage(FILE* fp) {
  fprintf(fp,
          "usage: bench_step [--reps N] [--batches B] [--csv FILE]\n"
          "  --reps N     calls per batch for every case (default: calibrated to ~%.0f ms)\n"
          "  --batches B  timed batches per case, 1..%d (default 7); times are their median\n"
          "  --csv FILE   also write the table of times as CSV\n"
          "exit status: 0 done (targets are reported, not asserted), 1 a check failed,\n"
          "2 usage error\n",
          BATCH_TARGET_NS / 1e6, NB_MAX);
}

int main(int argc, char** argv) {
  bench b;
  char err[1000] = "";
  const char* csv = NULL;
  long reps = 0;
  int nbatch = 7, i, fails = 0;

  // options
  for (i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = strtol(argv[++i], NULL, 10);
      if (reps < 1) {
        fprintf(stderr, "bench_step: --reps must be >= 1\n");
        return 2;
      }
    } else if (!strcmp(argv[i], "--batches") && i + 1 < argc) {
      nbatch = (int)strtol(argv[++i], NULL, 10);
      if (nbatch < 1 || nbatch > NB_MAX) {
        fprintf(stderr, "bench_step: --batches must be in 1..%d\n", NB_MAX);
        return 2;
      }
    } else if (!strcmp(argv[i], "--csv") && i + 1 < argc) {
      csv = argv[++i];
    } else {
      fprintf(stderr, "bench_step: unknown or incomplete option '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }

  // the chain, the checks
  if (bench_init(&b, err, (int)sizeof(err))) {
    fprintf(stderr, "bench_step: %s\n", err);
    bench_free(&b);
    return 1;
  }
  printf("bench_step: 7-joint leg chain (hip flex/abd/rot, knee, ankle flex/inv, toe), site "
         "toe_tip, knee %.1f deg; MuJoCo %s",
         LEG_POSE[3] * 180.0 / 3.14159265358979323846, mj_versionString());
#ifdef CT_HAVE_KDL
  printf(", Orocos KDL %s\n", ctb_kdl_version());
#else
  printf(", Orocos KDL not built in (pkg-config orocos-kdl not found or CT_BENCH_KDL=OFF)\n");
#endif
#if !defined(NDEBUG) || defined(__SANITIZE_ADDRESS__)
  printf("warning: not an optimised build (no NDEBUG, or sanitizers): the times mean nothing\n");
#endif
  fails += check_solver(&b);
#ifdef CT_HAVE_KDL
  fails += check_kdl(&b, err, (int)sizeof(err));
#endif
  if (fails) {
    fprintf(stderr, "bench_step: %d check(s) failed, no timing\n", fails);
    bench_free(&b);
    return 1;
  }

  // the measurements
  run_all(&b, nbatch, reps);
  if (b.bad) {
    fprintf(stderr, "bench_step: a timed call returned an error\n");
    bench_free(&b);
    return 1;
  }
  printf("\ntimes per call, ns of thread CPU time over %d batches (median, min, max) and the "
         "median wall time\n", nbatch);
  printf("%-16s %9s %9s %9s %9s %9s  %s\n", "case", "median", "min", "max", "wall", "calls",
         "what");
  for (i = 0; i < C_COUNT; i++) {
    const bench_case* c = &g_cases[i];
    printf("%-16s %9.1f %9.1f %9.1f %9.1f %9ld  %s\n", c->name, c->med, c->min, c->max,
           c->wall_med, c->iters, c->what);
  }

  // the ratios of the issue
  printf("\n");
#ifdef CT_HAVE_KDL
  print_ratio("scalar_vs_kdl", ratio(C_KDL_SCALAR, C_SCALAR_FULL), "kdl_scalar / scalar_full",
              10.0);
  print_ratio("six_row_vs_kdl[default]", ratio(C_KDL_SIX, C_SIX_FULL_D),
              "kdl_six / six_full_default", 3.0);
  print_ratio("six_row_vs_kdl[jacobi]", ratio(C_KDL_SIX, C_SIX_FULL_J),
              "kdl_six / six_full_jacobi", 3.0);
  print_ratio("six_row_vs_kdl[lapack]", ratio(C_KDL_SIX, C_SIX_FULL_L),
              "kdl_six / six_full_lapack", 3.0);
#else
  printf("ratio scalar_vs_kdl and six_row_vs_kdl: n/a (built without KDL)\n");
#endif
#ifdef CT_HAVE_KDL
  // the step as the walking loop runs it: the forward kinematics of the state is shared with
  // the point selection, the verification and the validation, so a step costs one
  // mj_jacSite on the forwarded data plus the solve (sum of the two medians)
  {
    double js = g_cases[C_JACSITE].med;
    printf("ratio scalar_step_vs_kdl[state forwarded] = %6.2f   kdl_scalar / (mj_jacSite + "
           "scalar_step); target >= 10: %s\n",
           g_cases[C_KDL_SCALAR].med / (js + g_cases[C_SCALAR_STEP].med),
           g_cases[C_KDL_SCALAR].med / (js + g_cases[C_SCALAR_STEP].med) >= 10 ? "met" : "NOT met");
    printf("ratio six_row_vs_kdl[state forwarded] = %6.2f   kdl_six / (mj_jacSite + "
           "six_step_default); target >= 3: %s\n",
           g_cases[C_KDL_SIX].med / (js + g_cases[C_SIX_STEP_D].med),
           g_cases[C_KDL_SIX].med / (js + g_cases[C_SIX_STEP_D].med) >= 3 ? "met" : "NOT met");
  }
#endif
  print_ratio("scalar_vs_kinematics", ratio(C_SCALAR_STEP, C_KIN_JAC),
              "scalar_step / kin_jac (step cost in Jacobians)", 0.0);
  print_ratio("six_row_vs_kinematics[default]", ratio(C_SIX_STEP_D, C_KIN_JAC),
              "six_step_default / kin_jac", 0.0);
  print_ratio("six_row_vs_kinematics[jacobi]", ratio(C_SIX_STEP_J, C_KIN_JAC),
              "six_step_jacobi / kin_jac", 0.0);
  print_ratio("six_row_vs_kinematics[lapack]", ratio(C_SIX_STEP_L, C_KIN_JAC),
              "six_step_lapack / kin_jac", 0.0);
#ifdef CT_HAVE_KDL
  print_ratio("kdl_vs_kinematics", ratio(C_KDL_SIX, C_KIN_JAC), "kdl_six / kin_jac", 0.0);
  // solver against solver: KDL's CartToJnt minus its Jacobian, against our steps given J
  {
    double solve = g_cases[C_KDL_SIX].med - g_cases[C_KDL_JAC].med;
    printf("info  kdl solve part (kdl_six - kdl_jac) = %.1f ns: %.1f x scalar_step, "
           "%.2f x six_step_jacobi, %.2f x six_step_lapack\n",
           solve, solve / g_cases[C_SCALAR_STEP].med, solve / g_cases[C_SIX_STEP_J].med,
           solve / g_cases[C_SIX_STEP_L].med);
    // the literal reading: our step given J against KDL's whole call (which includes its J)
    printf("info  step given J vs KDL's whole CartToJnt (not like for like): kdl_scalar / "
           "scalar_step = %.1f, kdl_six / six_step_jacobi = %.2f, / six_step_lapack = %.2f\n",
           ratio(C_KDL_SCALAR, C_SCALAR_STEP), ratio(C_KDL_SIX, C_SIX_STEP_J),
           ratio(C_KDL_SIX, C_SIX_STEP_L));
    // a correction cycle needs the tip position (for dx) too: ours has it from mj_kinematics
    printf("info  with KDL's forward kinematics for dx: (kdl_fk + kdl_scalar) / scalar_full = "
           "%.2f, (kdl_fk + kdl_six) / six_full_jacobi = %.2f, / six_full_lapack = %.2f\n",
           (g_cases[C_KDL_FK].med + g_cases[C_KDL_SCALAR].med) / g_cases[C_SCALAR_FULL].med,
           (g_cases[C_KDL_FK].med + g_cases[C_KDL_SIX].med) / g_cases[C_SIX_FULL_J].med,
           (g_cases[C_KDL_FK].med + g_cases[C_KDL_SIX].med) / g_cases[C_SIX_FULL_L].med);
  }
#endif
  printf("info  dgesvd share of six_step_lapack = %.0f%%\n",
         100.0 * g_cases[C_DGESVD].med / g_cases[C_SIX_STEP_L].med);

  if (csv && write_csv(csv, nbatch)) {
    fprintf(stderr, "bench_step: cannot write %s\n", csv);
    bench_free(&b);
    return 1;
  }
  g_sink = b.sink;  // the results stay observable
  bench_free(&b);
  return 0;
}
