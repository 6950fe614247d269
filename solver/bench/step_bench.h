// step_bench.h: the parts of the step benchmark (bench_step.c, docs/benchmark.md), shared by
// its files: the leg chain and the task (step_leg.c), the checks before any timing
// (step_check.c), the timed cases (step_cases.c), the timing harness (step_time.c) and the
// report (step_report.c). Internal to solver/bench/: not a library header.
#ifndef STEP_BENCH_H
#define STEP_BENCH_H

#include <stdio.h>

#include <mujoco/mujoco.h>

#include "ct/kin/ct_kin.h"
#include "ct/math/ct_solve.h"

#ifdef CT_HAVE_KDL
#include "bench_step_kdl.h"
#endif

// ---------------------------------------------------------------- sizes and tolerances
#define NJ 7                    // joints of the chain
#define NB_MAX 31               // most batches accepted by --batches
#define BATCH_TARGET_NS 5.0e6   // calibrated batch length (ns of CPU time)
#define JAC_TOL 1e-9            // KDL vs MuJoCo Jacobian entries (m/rad, rad/rad)
#define SOL_TOL 1e-9            // KDL vs ctu_solve dtheta entries (rad)

// ---------------------------------------------------------------- the leg chain (step_leg.c)
// the chain's joints, hip to toe: the walker's (ct_walker_leg_joint_short, NJ = CT_LEG_NJOINT)
extern const double LEG_POSE[NJ];          // the stance pose (rad)
#ifdef CT_HAVE_KDL
// the same chain for KDL, from the numbers of the MJCF (checked through the Jacobians)
extern const double LEG_BASE[3];           // hip joint centre in the world (m)
extern const ctb_kdl_joint LEG_KDL[NJ];
extern const double LEG_TIP[3];            // toe tip in the toe frame (m)
extern const double KDL_ALPHA;             // pinv_nso null-space gain (its default)
#endif

// ---------------------------------------------------------------- the task (step_leg.c)
extern const double TASK_DX_Z;    // scalar step: lower the toe tip (m)
extern const double TASK_F_Z;     // scalar step: transition value
extern const double TASK_DZ[NJ];  // the secondary task dz: a coach-trainee gap (rad)
extern const double TASK_DX6[6];  // 6-row step: toe tip displacement (m), rotation (rad)
extern const double TASK_F6[6];   // 6-row step: a mixed F
extern const double TASK_ONES6[6];

// ---------------------------------------------------------------- benchmark state
enum { BK_JACOBI = 0, BK_LAPACK = 1, BK_DEFAULT = 2, BK_COUNT = 3 };
// the SVD backends alone (certified path off), and the library default (certified normal-
// equation path first, Jacobi SVD when the certificate fails: ct_solve.h)
extern const char* const BK_NAME[BK_COUNT];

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
  ctu_solve_ws ws;        // ctu_solve workspace, 6 x 7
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

// The model at the pose, its Jacobians, the solver definitions and the bare dgesvd's
// workspace. Returns 0, or 1 with a message in err.
int step_init(bench* b, char* err, int err_sz);

// Free everything step_init (and step_check_kdl) allocated.
void step_free(bench* b);

// J6 (6 x chain) from b's jacp and jacr (3 x nv each).
void step_gather_j6(bench* b, double* J6);

// ---------------------------------------------------------------- checks (step_check.c)
// Largest |a_i - b_i| (NaN counts).
double step_max_abs_diff(const double* a, const double* b, int n);

// Print the pose's singular values and the checks of the solver; returns the failed checks.
int step_check_solver(bench* b);

#ifdef CT_HAVE_KDL
// Build the KDL chain and tasks, print the checks that they are ours; returns the failures.
int step_check_kdl(bench* b, char* err, int err_sz);
#endif

// ---------------------------------------------------------------- cases (step_cases.c)
typedef struct bench_case_ {
  const char* name;
  const char* what;
  void (*run)(bench* b, long iters, int arg);  // iters calls; arg selects the SVD backend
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

// Every case, in the table's order.
extern bench_case step_cases[C_COUNT];

// ---------------------------------------------------------------- timing (step_time.c)
// Calls per batch of every case (reps, or calibrated when reps is 0), one warm-up batch each,
// then nbatch interleaved batches; fills the cases' times and their median, min and max.
void step_run_all(bench* b, int nbatch, long reps);

// ---------------------------------------------------------------- report (step_report.c)
// The table of times per call.
void step_print_table(int nbatch);

// The ratio lines and the info lines.
void step_print_ratios(void);

// The table as CSV; returns 0, or 1 when the file cannot be written.
int step_write_csv(const char* path, int nbatch);

#endif
