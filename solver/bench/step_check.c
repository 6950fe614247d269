// step_check.c: the step benchmark's checks before any timing: the solver at the pose, and
// that the KDL chain and tasks are ours (step_bench.h, docs/benchmark.md).
#include "step_bench.h"

#include <math.h>

double step_max_abs_diff(const double* a, const double* b, int n) {
  double e = 0.0;
  int i;
  for (i = 0; i < n; i++)
    if (fabs(a[i] - b[i]) > e || a[i] != a[i] || b[i] != b[i]) e = fabs(a[i] - b[i]);
  return e;
}

// singular values and damping of the 6-row step at the pose, and the two backends' agreement
int step_check_solver(bench* b) {
  double dt[BK_COUNT][NJ];
  ctu_pinv_diag diag;
  int k, fails = 0;
  for (k = 0; k < BK_COUNT; k++) {
    if (ctu_solve(&b->ws, &b->def[k], dt[k], b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6, NJ, &diag) !=
        CT_OK) {
      printf("check: ctu_solve (%s) failed at the benchmark pose: FAIL\n", BK_NAME[k]);
      fails++;
    }
  }
  if (ctu_solve(&b->ws, &b->def[BK_JACOBI], dt[BK_JACOBI], b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6,
               NJ, &diag) == CT_OK)
    printf("pose: 6 x 7 Jacobian sigma_max %.4g, sigma_min %.4g (rank %d, %d damped below "
           "sigma0 %.3g)\n",
           diag.sigma_max, diag.sigma_min, diag.rank, diag.damped, b->def[0].sigma0);
  if (ctu_solve(&b->ws, &b->def[BK_DEFAULT], dt[BK_DEFAULT], b->J6, TASK_DX6, TASK_F6, TASK_DZ, 6,
               NJ, &diag) == CT_OK)
    printf("pose: the library default %s the certified path\n",
           diag.fast ? "takes" : "does not take");
  {
    double e = step_max_abs_diff(dt[BK_DEFAULT], dt[BK_JACOBI], NJ);
    int ok = e <= SOL_TOL;
    printf("check: 6-row step, default (certified) vs Jacobi SVD: max |ddtheta| = %.3g rad "
           "(tol %g): %s\n", e, SOL_TOL, ok ? "ok" : "FAIL");
    fails += !ok;
  }
  {
    double e = step_max_abs_diff(dt[BK_JACOBI], dt[BK_LAPACK], NJ);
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
    ok = ctu_solve(&b->ws, &und, dt[k], b->J6, TASK_DX6, TASK_ONES6, TASK_DZ, 6, NJ, NULL) == CT_OK;
    for (r = 0; r < 6; r++) {
      jd[r] = 0.0;
      for (c = 0; c < NJ; c++) jd[r] += b->J6[r * NJ + c] * dt[k][c];
    }
    e = step_max_abs_diff(jd, TASK_DX6, 6);
    ok = ok && e <= SOL_TOL;
    printf("check: 6-row step (%s, F = 1, undamped) meets the task: max |J dtheta - dx| = %.3g: "
           "%s\n", BK_NAME[k], e, ok ? "ok" : "FAIL");
    fails += !ok;
  }
  return fails;
}

#ifdef CT_HAVE_KDL
// the KDL chain and tasks, and the checks that they are ours
int step_check_kdl(bench* b, char* err, int err_sz) {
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
  e = step_max_abs_diff(Jk, b->J6, 6 * NJ);
  ok = e <= JAC_TOL;
  printf("check: KDL Jacobian vs MuJoCo site Jacobian (6 x 7): max |diff| = %.3g (tol %g): %s\n",
         e, JAC_TOL, ok ? "ok" : "FAIL");
  fails += !ok;
  {
    double pk[3], pm[3];
    ct_site_pos(b->m, b->d, b->site, pm);
    ok = ctb_kdl_tip_position(b->kdl6, LEG_POSE, pk) == 0;
    e = ok ? step_max_abs_diff(pk, pm, 3) : HUGE_VAL;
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
    if (ctu_solve(&b->ws, &und, dc, b->J6, TASK_DX6, TASK_ONES6, TASK_DZ, 6, NJ, NULL) != CT_OK) {
      printf("check: ctu_solve undamped (%s) failed: FAIL\n", BK_NAME[k]);
      fails++;
      continue;
    }
    e = step_max_abs_diff(dk, dc, NJ);
    ok = e <= SOL_TOL;
    printf("check: KDL pinv_nso vs ctu_solve (%s, F = 1, undamped): max |ddtheta| = %.3g rad "
           "(tol %g): %s\n", BK_NAME[k], e, SOL_TOL, ok ? "ok" : "FAIL");
    fails += !ok;
  }

  // the scalar task in KDL is a 6-row task with 5 zero rows: a different answer (reported)
  if (ctb_kdl_solve(b->kdl1, dk) == 0 &&
      ctu_solve_scalar(&b->def[0], dc, b->jrow, TASK_DX_Z, 1.0, TASK_DZ, NJ, NULL) == CT_OK) {
    printf("note: the scalar task through KDL (twist vz only) also holds x, y and the rotation: "
           "its dtheta differs from ctu_solve_scalar (f = 1) by up to %.3g rad\n",
           step_max_abs_diff(dk, dc, NJ));
  }
  return fails;
}
#endif
