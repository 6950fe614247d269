// step_cases.c: the step benchmark's timed cases, each a loop of iters calls, and their
// table (step_bench.h, docs/benchmark.md: "What each line measures").
#include "step_bench.h"

#include <lapacke.h>
#include <string.h>

// ---------------------------------------------------------------- timed loops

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
    b->bad |= ctu_solve_scalar(&b->def[0], b->dtheta, b->jrow, TASK_DX_Z, TASK_F_Z, TASK_DZ, NJ,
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
    b->bad |= ctu_solve_scalar(&b->def[0], b->dtheta, b->jrow_tmp, TASK_DX_Z, TASK_F_Z, TASK_DZ,
                              NJ, NULL) != CT_OK;
  }
  b->sink += b->dtheta[0];
}

static void run_six_step(bench* b, long iters, int arg) {
  long it;
  for (it = 0; it < iters; it++)
    b->bad |= ctu_solve(&b->ws, &b->def[arg], b->dtheta, b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6, NJ,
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
    step_gather_j6(b, J6);
    b->bad |= ctu_solve(&b->ws, &b->def[arg], b->dtheta, J6, TASK_DX6, TASK_F6, TASK_DZ, 6, NJ,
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
bench_case step_cases[C_COUNT] = {
    {"mj_kinematics", "mj_kinematics alone", run_kinematics, 0, 0, {0}, {0}, 0, 0, 0, 0},
    {"mj_comPos", "mj_comPos alone (cdof, subtree com: read by mj_jacSite)", run_compos, 0, 0,
     {0}, {0}, 0, 0, 0, 0},
    {"mj_jacSite", "mj_jacSite alone (jacp + jacr, 3 x nv each)", run_jacsite, 0, 0, {0}, {0}, 0,
     0, 0, 0},
    {"kin_jac", "BASELINE: mj_kinematics + mj_comPos + mj_jacSite, a site Jacobian from q",
     run_kin_jac, 0, 0, {0}, {0}, 0, 0, 0, 0},
    {"scalar_step", "ctu_solve_scalar on the height row (row given)", run_scalar_step, 0, 0, {0},
     {0}, 0, 0, 0, 0},
    {"scalar_full", "kin_jac (jacp only) + height row + ctu_solve_scalar", run_scalar_full, 0, 0,
     {0}, {0}, 0, 0, 0, 0},
    {"six_step_jacobi", "ctu_solve 6 x 7, mixed F, Jacobi SVD (J given)", run_six_step,
     BK_JACOBI, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_step_lapack", "ctu_solve 6 x 7, mixed F, LAPACKE dgesvd (J given)", run_six_step,
     BK_LAPACK, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_full_jacobi", "kin_jac + 6 x 7 gather + ctu_solve, Jacobi SVD", run_six_full, BK_JACOBI,
     0, {0}, {0}, 0, 0, 0, 0},
    {"six_full_lapack", "kin_jac + 6 x 7 gather + ctu_solve, LAPACKE dgesvd", run_six_full,
     BK_LAPACK, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_step_default", "ctu_solve 6 x 7, mixed F, library default: certified path (J given)",
     run_six_step, BK_DEFAULT, 0, {0}, {0}, 0, 0, 0, 0},
    {"six_full_default", "kin_jac + 6 x 7 gather + ctu_solve, library default", run_six_full,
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
