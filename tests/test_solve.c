// test_solve.c: the Coach-Trainee general solution (ct_solve.h).
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/math/ct_solve.h"
#include "ct_test.h"
#define CT_TEST_SEED 0x9E3779B97F4A7C15ULL
#include "ct_test_math.h"

#define MAXM 6
#define MAXN 7

// the SVD backends alone, then the certified fast path (ct_solve.h) in front of Jacobi
static const int backends[3] = {CTU_SVD_JACOBI, CTU_SVD_LAPACK, 2};

// ---------------------------------------------------------------- helpers

static double norm(const double* x, int n) {
  double s = 0.0;
  int i;
  for (i = 0; i < n; i++) s += x[i] * x[i];
  return sqrt(s);
}

static ctu_pinv_def def_of(int svd, double lambda_max) {
  ctu_pinv_def d = ctu_default_pinv_def();
  d.svd = svd == 2 ? CTU_SVD_JACOBI : svd;
  d.certified_fast = svd == 2;
  d.lambda_max = lambda_max;
  return d;
}

// the certified path gives the SVD path's answer, is taken on well-conditioned matrices and
// refused where a singular value is at or below sigma0
static void test_certified(ctu_solve_ws* ws) {
  double J[MAXM * MAXN], dx[MAXM], f[MAXM], dz[MAXN], a[MAXN], b[MAXN];
  ctu_pinv_def fast = def_of(2, 0.02), svd = def_of(CTU_SVD_JACOBI, 0.02);
  ctu_pinv_diag da, db;
  double worst = 0.0;
  int taken = 0, tries = 0;
  for (int m = 2; m <= MAXM; m++)
    for (int rep = 0; rep < 50; rep++) {
      fill_rnd(J, m * MAXN);
      fill_rnd(dx, m);
      fill_rnd(dz, MAXN);
      for (int i = 0; i < m; i++) f[i] = 0.5 * (rnd() + 1.0);
      CT_CHECK(ctu_solve(ws, &fast, a, J, dx, f, dz, m, MAXN, &da) == CT_OK);
      CT_CHECK(ctu_solve(ws, &svd, b, J, dx, f, dz, m, MAXN, &db) == CT_OK);
      worst = fmax(worst, max_diff(a, b, MAXN));
      taken += da.fast;
      tries++;
      // when taken, the certificate is right: nothing was damped on the SVD path either
      if (da.fast) CT_CHECK(db.damped == 0 && db.rank == m && db.sigma_min >= da.sigma_min);
    }
  printf("certified path: taken %d of %d random solves, largest difference to the SVD %.3g\n",
         taken, tries, worst);
  CT_CHECK(worst < 1e-9);
  CT_CHECK(taken > tries / 2);
  // two nearly dependent rows (sigma_min ~ 1e-3 < sigma0): refused, the SVD damps
  fill_rnd(J, MAXN);
  for (int c = 0; c < MAXN; c++) J[MAXN + c] = J[c] + 1e-3 * rnd();
  fill_rnd(dz, MAXN);
  dx[0] = dx[1] = 0.1;
  f[0] = f[1] = 1.0;
  CT_CHECK(ctu_solve(ws, &fast, a, J, dx, f, dz, 2, MAXN, &da) == CT_OK);
  CT_CHECK(ctu_solve(ws, &svd, b, J, dx, f, dz, 2, MAXN, &db) == CT_OK);
  CT_CHECK(da.fast == 0 && da.damped > 0);
  CT_CHECK(max_diff(a, b, MAXN) == 0.0);
}

// the paper's formula, unsimplified: J+ (F dx + (I - F) J dz) + (I - J+ J) dz
static void paper_formula(ctu_pinv_ws* pw, const ctu_pinv_def* d, double* out, const double* J,
                          const double* dx, const double* f, const double* dz, int m, int n) {
  double Jp[MAXN * MAXM], P[MAXN * MAXN], Jdz[MAXM], t[MAXM], a[MAXN], b[MAXN];
  int i;
  CT_CHECK(ctu_pinv(pw, d, Jp, J, m, n, NULL) == CT_OK);
  CT_CHECK(ctu_nullspace(pw, d, P, J, m, n, NULL) == CT_OK);
  matmul(Jdz, J, dz, m, n, 1);
  for (i = 0; i < m; i++) t[i] = f[i] * dx[i] + (1.0 - f[i]) * Jdz[i];
  matmul(a, Jp, t, n, m, 1);
  matmul(b, P, dz, n, n, 1);
  for (i = 0; i < n; i++) out[i] = a[i] + b[i];
}

// ---------------------------------------------------------------- f = 0 and f = 1
static void test_direct_kinematics(ctu_solve_ws* ws, int svd) {
  static const int rows[3] = {1, 2, 6};
  ctu_pinv_def d = def_of(svd, 0.02);
  double J[MAXM * MAXN], dx[MAXM], f[MAXM], dz[MAXN], dth[MAXN];
  int t;
  for (t = 0; t < 3; t++) {
    int m = rows[t];
    fill_rnd(J, m * MAXN);
    fill_rnd(dx, m);
    fill_rnd(dz, MAXN);
    memset(f, 0, sizeof(f));
    CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, m, MAXN, NULL) == CT_OK);
    CT_CHECK(memcmp(dth, dz, sizeof(dz)) == 0);  // exactly dz
    // f < 0 is clamped to 0
    f[0] = -0.3;
    CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, m, MAXN, NULL) == CT_OK);
    CT_CHECK(memcmp(dth, dz, sizeof(dz)) == 0);
  }
}

static void test_inverse_kinematics(ctu_solve_ws* ws, int svd) {
  static const int rows[4] = {1, 2, 3, 6};
  double J[MAXM * MAXN], dx[MAXM], f[MAXM], dz[MAXN], dth[MAXN], dth2[MAXN], Jdth[MAXM];
  int t, i, trial;
  for (t = 0; t < 4; t++) {
    int m = rows[t];
    for (trial = 0; trial < 5; trial++) {
      ctu_pinv_def d = def_of(svd, 0.0);
      fill_rnd(J, m * MAXN);
      fill_rnd(dx, m);
      fill_rnd(dz, MAXN);
      for (i = 0; i < m; i++) f[i] = 1.0;
      CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, m, MAXN, NULL) == CT_OK);
      matmul(Jdth, J, dth, m, MAXN, 1);
      CT_CHECK(max_diff(Jdth, dx, m) < 1e-12);  // the goal is reached
      // f > 1 is clamped to 1
      for (i = 0; i < m; i++) f[i] = 1.7;
      CT_CHECK(ctu_solve(ws, &d, dth2, J, dx, f, dz, m, MAXN, NULL) == CT_OK);
      CT_CHECK(max_diff(dth, dth2, MAXN) == 0.0);
    }
  }
}

// ---------------------------------------------------------------- paper section 4: F = diag(1, 0)
// dtheta = dz + J+ [x1 - (j11 z1 + j12 z2); 0]   (and on a 2x3 J with j13 z3 as well)
static void test_mixed_2x2(ctu_solve_ws* ws, int svd) {
  const double J[4] = {1.0, 0.5, 0.3, 2.0};
  const double det = 1.0 * 2.0 - 0.5 * 0.3;
  const double Ji[4] = {2.0 / det, -0.5 / det, -0.3 / det, 1.0 / det};  // J+ = J^-1
  const double dx[2] = {0.2, -0.7}, f[2] = {1.0, 0.0}, dz[2] = {0.05, -0.1};
  ctu_pinv_def d = def_of(svd, 0.02);
  double dth[2], e, expect[2], Jdth[2];
  e = dx[0] - (J[0] * dz[0] + J[1] * dz[1]);
  expect[0] = dz[0] + Ji[0] * e;  // z1 + j+11 e
  expect[1] = dz[1] + Ji[2] * e;  // z2 + j+21 e
  CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, 2, 2, NULL) == CT_OK);
  CT_CHECK(max_diff(dth, expect, 2) < 1e-14);
  // row 1 reaches x1 (inverse kinematics), row 2 moves as the secondary task does (direct)
  matmul(Jdth, J, dth, 2, 2, 1);
  CT_CHECK_NEAR(Jdth[0], dx[0], 1e-14);
  CT_CHECK_NEAR(Jdth[1], J[2] * dz[0] + J[3] * dz[1], 1e-14);
}

static void test_mixed_2x3(ctu_solve_ws* ws, int svd) {
  const double J[6] = {1.0, 0.5, -0.2, 0.3, 2.0, 0.7};
  const double dx[2] = {0.2, -0.7}, f[2] = {1.0, 0.0}, dz[3] = {0.05, -0.1, 0.02};
  ctu_pinv_def d = def_of(svd, 0.02);
  double G[4], Gi[4], Jt[6], Jp[6], det, e, expect[3], dth[3], Jdth[2];
  int i, j;
  // J+ = J^T (J J^T)^-1 by hand
  for (i = 0; i < 2; i++)
    for (j = 0; j < 3; j++) Jt[j * 2 + i] = J[i * 3 + j];
  matmul(G, J, Jt, 2, 3, 2);
  det = G[0] * G[3] - G[1] * G[2];
  Gi[0] = G[3] / det;
  Gi[1] = -G[1] / det;
  Gi[2] = -G[2] / det;
  Gi[3] = G[0] / det;
  matmul(Jp, Jt, Gi, 3, 2, 2);
  e = dx[0] - (J[0] * dz[0] + J[1] * dz[1] + J[2] * dz[2]);
  for (i = 0; i < 3; i++) expect[i] = dz[i] + Jp[i * 2] * e;
  CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, 2, 3, NULL) == CT_OK);
  CT_CHECK(max_diff(dth, expect, 3) < 1e-14);
  matmul(Jdth, J, dth, 2, 3, 1);
  CT_CHECK_NEAR(Jdth[0], dx[0], 1e-14);
  CT_CHECK_NEAR(Jdth[1], J[3] * dz[0] + J[4] * dz[1] + J[5] * dz[2], 1e-14);
}

// ---------------------------------------------------------------- the identity behind ctu_solve
static void test_general_identity(ctu_solve_ws* ws, int svd) {
  static const int rows[4] = {1, 2, 4, 6};
  double J[MAXM * MAXN], dx[MAXM], f[MAXM], dz[MAXN], dth[MAXN], ref[MAXN];
  int t, i, trial;
  for (t = 0; t < 4; t++) {
    int m = rows[t];
    for (trial = 0; trial < 5; trial++) {
      ctu_pinv_def d = def_of(svd, 0.3);
      d.sigma0 = 0.5;  // damp some directions: the identity holds for a damped J+ too
      fill_rnd(J, m * MAXN);
      fill_rnd(dx, m);
      fill_rnd(dz, MAXN);
      for (i = 0; i < m; i++) f[i] = 0.5 * (rnd() + 1.0);
      CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, m, MAXN, NULL) == CT_OK);
      paper_formula(&ws->pinv, &d, ref, J, dx, f, dz, m, MAXN);
      CT_CHECK(max_diff(dth, ref, MAXN) < 1e-12);
    }
  }
}

// ---------------------------------------------------------------- scalar form (m = 1)
// dtheta = f J+ dx + (I - f J+ J) dz, with J+ the closed form, the SVD path and ctu_solve
static void test_scalar_form(ctu_solve_ws* ws, int svd) {
  static const double scales[3] = {1.0, 0.012, 0.0};  // undamped, damped, a zero row
  double j[MAXN], jp[MAXN], Jp[MAXN], dz[MAXN], ref[MAXN], dth[MAXN], dth2[MAXN], M[MAXN * MAXN];
  int s, a, b, trial;
  for (s = 0; s < 3; s++) {
    for (trial = 0; trial < 4; trial++) {
      ctu_pinv_def d = def_of(svd, 0.02);
      double dx = rnd(), f = 0.5 * (rnd() + 1.0);
      ctu_pinv_diag d1, d2;
      fill_rnd(j, MAXN);
      for (a = 0; a < MAXN; a++) j[a] *= scales[s] / sqrt((double)MAXN);
      fill_rnd(dz, MAXN);
      ctu_pinv_row(&d, jp, j, MAXN, NULL);
      CT_CHECK(ctu_pinv(&ws->pinv, &d, Jp, j, 1, MAXN, NULL) == CT_OK);  // the SVD path
      CT_CHECK(max_diff(jp, Jp, MAXN) < 1e-12 * (1.0 + fabs(jp[0])));
      // M = I - f j+ j, ref = f j+ dx + M dz
      for (a = 0; a < MAXN; a++)
        for (b = 0; b < MAXN; b++) M[a * MAXN + b] = (a == b ? 1.0 : 0.0) - f * Jp[a] * j[b];
      matmul(ref, M, dz, MAXN, MAXN, 1);
      for (a = 0; a < MAXN; a++) ref[a] += f * Jp[a] * dx;
      CT_CHECK(ctu_solve(ws, &d, dth, j, &dx, &f, dz, 1, MAXN, &d1) == CT_OK);
      CT_CHECK(max_diff(dth, ref, MAXN) < 1e-12);
      CT_CHECK(ctu_solve_scalar(&d, dth2, j, dx, f, dz, MAXN, &d2) == CT_OK);
      CT_CHECK(max_diff(dth, dth2, MAXN) == 0.0);
      CT_CHECK(d1.rank == (s < 2) && d2.rank == d1.rank);
      CT_CHECK(d1.damped == (s == 1));
    }
  }
  // m = 1 needs no workspace
  {
    double dx = 0.1, f = 1.0;
    fill_rnd(j, MAXN);
    fill_rnd(dz, MAXN);
    CT_CHECK(ctu_solve(NULL, NULL, dth, j, &dx, &f, dz, 1, MAXN, NULL) == CT_OK);
    CT_CHECK(ctu_solve_scalar(NULL, dth2, j, dx, f, dz, MAXN, NULL) == CT_OK);
    CT_CHECK(max_diff(dth, dth2, MAXN) == 0.0);
  }
}

// ---------------------------------------------------------------- errors
static void test_errors(ctu_solve_ws* ws) {
  double J[(MAXM + 1) * (MAXN + 1)], dx[MAXM + 1], f[MAXM + 1], dz[MAXN + 1], dth[MAXN + 1];
  ctu_pinv_diag dg;
  int i;
  fill_rnd(J, (MAXM + 1) * (MAXN + 1));
  fill_rnd(dx, MAXM + 1);
  fill_rnd(dz, MAXN + 1);
  for (i = 0; i <= MAXM; i++) f[i] = 1.0;
  // workspace too small
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, MAXM + 1, MAXN, &dg) == CT_ERR_SIZE);
  CT_CHECK(memcmp(dth, dz, MAXN * sizeof(double)) == 0 && dg.rank == 0);
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 2, MAXN + 1, NULL) == CT_ERR_SIZE);
  CT_CHECK(memcmp(dth, dz, (MAXN + 1) * sizeof(double)) == 0);
  // one row never uses the workspace: any n
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 1, MAXN + 1, NULL) == CT_OK);
  // no main task
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 0, MAXN, NULL) == CT_OK);
  CT_CHECK(memcmp(dth, dz, MAXN * sizeof(double)) == 0);
  // arguments
  CT_CHECK(ctu_solve(NULL, NULL, dth, J, dx, f, dz, 2, MAXN, NULL) == CT_ERR_ARG);
  CT_CHECK(memcmp(dth, dz, MAXN * sizeof(double)) == 0);
  CT_CHECK(ctu_solve(ws, NULL, dth, NULL, dx, f, dz, 2, MAXN, NULL) == CT_ERR_ARG);
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 2, 0, NULL) == CT_ERR_ARG);
  // non-finite inputs: dtheta = dz (a non-finite dz entry becomes 0)
  for (i = 0; i < 4; i++) {
    int m = i < 2 ? 2 : 1;  // both the SVD and the closed-form paths
    double save;
    double* target = (i % 2 == 0) ? J + 1 : dx;
    save = *target;
    *target = (i % 2 == 0) ? NAN : INFINITY;
    CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, m, MAXN, &dg) == CT_ERR_NUMERIC);
    CT_CHECK(memcmp(dth, dz, MAXN * sizeof(double)) == 0);
    CT_CHECK(dg.rank == 0);
    *target = save;
  }
  f[1] = NAN;
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 2, MAXN, NULL) == CT_ERR_NUMERIC);
  CT_CHECK(memcmp(dth, dz, MAXN * sizeof(double)) == 0);
  f[1] = 1.0;
  dz[3] = NAN;
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 2, MAXN, NULL) == CT_ERR_NUMERIC);
  CT_CHECK(dth[3] == 0.0 && dth[2] == dz[2]);
  CT_CHECK(ctu_solve_scalar(NULL, dth, J, dx[0], f[0], dz, MAXN, NULL) == CT_ERR_NUMERIC);
  CT_CHECK(dth[3] == 0.0 && dth[4] == dz[4]);
  // an overflowing result is caught too
  dz[3] = 0.0;
  for (i = 0; i < 2 * MAXN; i++) J[i] *= 1e-3;  // damped gains ~ 1/sigma0 = 50
  dx[0] = 1e308;
  dx[1] = -1e308;
  CT_CHECK(ctu_solve(ws, NULL, dth, J, dx, f, dz, 2, MAXN, NULL) == CT_ERR_NUMERIC);
  CT_CHECK(memcmp(dth, dz, MAXN * sizeof(double)) == 0);
  // workspace init / free
  {
    ctu_solve_ws w2;
    CT_CHECK(ctu_solve_ws_init(&w2, 0, 3) == CT_ERR_ARG);
    ctu_solve_ws_free(&w2);
    ctu_solve_ws_free(&w2);
  }
}

// ---------------------------------------------------------------- a straightening leg
// Planar 2-link leg (0.45 m + 0.45 m) from the hip: strict inverse kinematics pushing the foot
// 1 cm along the leg while the knee straightens: with damping |dtheta| stays below
// |dx| / sigma0 and varies continuously; without it dtheta blows up.
static void test_leg(ctu_solve_ws* ws, int svd) {
  const double l1 = 0.45, l2 = 0.45, q1 = 0.1, dq = 1e-4;
  const double dx[2] = {0.0, 0.01}, f[2] = {1.0, 1.0}, dz[2] = {0.0, 0.0};
  ctu_pinv_def d = def_of(svd, 0.02), du = def_of(svd, 0.0);
  double J[4], dth[2], prev[2] = {0, 0}, big = 0.0, jump = 0.0, jrow[2];
  int i;
  for (i = 0; i <= 3000; i++) {
    double q2 = 0.3 - i * dq;
    J[0] = l1 * cos(q1) + l2 * cos(q1 + q2);
    J[1] = l2 * cos(q1 + q2);
    J[2] = l1 * sin(q1) + l2 * sin(q1 + q2);
    J[3] = l2 * sin(q1 + q2);
    CT_CHECK(ctu_solve(ws, &d, dth, J, dx, f, dz, 2, 2, NULL) == CT_OK);
    if (norm(dth, 2) > big) big = norm(dth, 2);
    if (i > 0 && hypot(dth[0] - prev[0], dth[1] - prev[1]) > jump)
      jump = hypot(dth[0] - prev[0], dth[1] - prev[1]);
    prev[0] = dth[0];
    prev[1] = dth[1];
  }
  CT_CHECK(big <= 0.01 / d.sigma0 * (1 + 1e-9));
  CT_CHECK(jump < 1000.0 * dq * 0.01);
  // undamped near straight: far beyond the bound
  J[0] = l1 * cos(q1) + l2 * cos(q1 + 1e-3);
  J[1] = l2 * cos(q1 + 1e-3);
  J[2] = l1 * sin(q1) + l2 * sin(q1 + 1e-3);
  J[3] = l2 * sin(q1 + 1e-3);
  CT_CHECK(ctu_solve(ws, &du, dth, J, dx, f, dz, 2, 2, NULL) == CT_OK);
  CT_CHECK(norm(dth, 2) > 10.0);
  // the scalar height row of a vertical leg: j -> 0, |dtheta| <= |dx| / sigma0 still
  for (i = 0; i <= 1000; i++) {
    double a = 0.05 - i * 5e-5, ff = 1.0, h = 0.01;
    jrow[0] = l1 * sin(a) + l2 * sin(a);  // d(-height)/dq: lever arms vanish at vertical
    jrow[1] = l2 * sin(a);
    CT_CHECK(ctu_solve(ws, &d, dth, jrow, &h, &ff, dz, 1, 2, NULL) == CT_OK);
    CT_CHECK(norm(dth, 2) <= 0.01 / d.sigma0 * (1 + 1e-9));
  }
}

// two priority levels (ctu_solve_priority): m2 = 0 is ctu_solve; F = 0 everywhere is dz; the
// primary level is met exactly and undisturbed; a secondary level the primary leaves room for
// is met too; one it conflicts with is met in the least-squares sense inside the primary's
// null space (the primary still exact), and its correction lies in that null space
static void test_priority(ctu_solve_ws* ws, int svd) {
  ctu_pinv_def d = def_of(svd, 0.0);
  double J[MAXM * MAXN], dx[MAXM], f[MAXM], dz[MAXN], a[MAXN], b[MAXN], Jd[MAXM];
  int capped = 0;
  for (int trial = 0; trial < 20; trial++) {
    int m1 = 1 + trial % 3, m2 = 1 + (trial / 3) % 3, n = MAXN;
    fill_rnd(J, (m1 + m2) * n);
    fill_rnd(dx, m1 + m2);
    fill_rnd(dz, n);
    for (int i = 0; i < m1 + m2; i++) f[i] = 1.0;
    // m2 = 0
    CT_CHECK(ctu_solve_priority(ws, &d, a, J, dx, f, dz, m1, 0, n, NULL) == CT_OK);
    CT_CHECK(ctu_solve(ws, &d, b, J, dx, f, dz, m1, n, NULL) == CT_OK);
    CT_CHECK(max_diff(a, b, n) == 0.0);
    // both levels feasible together (m1 + m2 <= n rows, random: full row rank): the primary
    // met exactly; the secondary met when its correction is no larger than the primary's,
    // else that correction scaled to the primary's size (along the same direction)
    CT_CHECK(ctu_solve_priority(ws, &d, a, J, dx, f, dz, m1, m2, n, NULL) == CT_OK);
    matmul(Jd, J, a, m1 + m2, n, 1);
    CT_CHECK(max_diff(Jd, dx, m1) < 1e-9);
    {
      double e2 = max_diff(Jd + m1, dx + m1, m2), pc = 0, tc = 0, t[MAXN], full[MAXM];
      CT_CHECK(ctu_solve(ws, &d, b, J, dx, f, dz, m1, n, NULL) == CT_OK);   // level 1 alone
      for (int k = 0; k < n; k++) {
        t[k] = a[k] - b[k];
        pc += (b[k] - dz[k]) * (b[k] - dz[k]);
        tc += t[k] * t[k];
      }
      matmul(full, J, t, m1 + m2, n, 1);
      for (int i = 0; i < m1; i++) CT_CHECK(fabs(full[i]) < 1e-9);   // t in level 1's null space
      if (e2 >= 1e-9) CT_CHECK(fabs(sqrt(tc) - sqrt(pc)) < 1e-9);   // capped
      capped += e2 >= 1e-9;
    }
    // F = 0: dz
    for (int i = 0; i < m1 + m2; i++) f[i] = 0.0;
    CT_CHECK(ctu_solve_priority(ws, &d, a, J, dx, f, dz, m1, m2, n, NULL) == CT_OK);
    CT_CHECK(max_diff(a, dz, n) < 1e-12);
  }
  {
    // a secondary row that contradicts the primary one (the same row, another goal): the
    // primary is met, the secondary changes nothing
    double J2[2 * MAXN], dx2[2] = {0.3, -0.7}, f2[2] = {1, 1};
    fill_rnd(J2, MAXN);
    memcpy(J2 + MAXN, J2, MAXN * sizeof(double));
    fill_rnd(dz, MAXN);
    CT_CHECK(ctu_solve_priority(ws, &d, a, J2, dx2, f2, dz, 1, 1, MAXN, NULL) == CT_OK);
    CT_CHECK(ctu_solve(ws, &d, b, J2, dx2, f2, dz, 1, MAXN, NULL) == CT_OK);
    CT_CHECK(max_diff(a, b, MAXN) < 1e-12);
    matmul(Jd, J2, a, 1, MAXN, 1);
    CT_CHECK_NEAR(Jd[0], dx2[0], 1e-12);
  }
  if (svd == 0) printf("priority: the secondary level capped in %d of 20 random solves\n", capped);
  CT_CHECK(capped < 20);
  CT_CHECK(ctu_solve_priority(ws, &d, a, J, dx, f, dz, MAXM, 1, MAXN, NULL) == CT_ERR_SIZE);
  CT_CHECK(max_diff(a, dz, MAXN) == 0.0);   // the fallback: dz
}

int main(void) {
  ctu_solve_ws ws;
  int b;
  CT_CHECK(ctu_solve_ws_init(&ws, MAXM, MAXN) == CT_OK);
  for (b = 0; b < 3; b++) {
    test_direct_kinematics(&ws, backends[b]);
    test_inverse_kinematics(&ws, backends[b]);
    test_mixed_2x2(&ws, backends[b]);
    test_mixed_2x3(&ws, backends[b]);
    test_general_identity(&ws, backends[b]);
    test_scalar_form(&ws, backends[b]);
    test_leg(&ws, backends[b]);
    test_priority(&ws, backends[b]);
  }
  test_errors(&ws);
  test_certified(&ws);
  ctu_solve_ws_free(&ws);
  return ct_test_finish("test_solve");
}
