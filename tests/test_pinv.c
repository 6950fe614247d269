// test_pinv.c: the damped pseudo-inverse (ct_pinv.h), on both SVD backends.
#include <math.h>
#include <string.h>

#include "ct/math/ct_pinv.h"
#include "ct_test.h"
#define CT_TEST_SEED 88172645463325252ULL
#include "ct_test_math.h"

#define MAXM 8
#define MAXN 10

static const int backends[2] = {CTU_SVD_JACOBI, CTU_SVD_LAPACK};

// ---------------------------------------------------------------- helpers

// largest |A - A^T| of a square n x n matrix
static double asym(const double* A, int n) {
  double d = 0.0;
  int i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++)
      if (fabs(A[i * n + j] - A[j * n + i]) > d) d = fabs(A[i * n + j] - A[j * n + i]);
  return d;
}

static ctu_pinv_def def_of(int svd, double lambda_max) {
  ctu_pinv_def d = ctu_default_pinv_def();
  d.svd = svd;
  d.lambda_max = lambda_max;
  return d;
}

// the planar 2-link leg hanging from the hip: foot = (l1 s1 + l2 s12, -(l1 c1 + l2 c12))
static void leg_jacobian(double J[4], double q1, double q2) {
  const double l1 = 0.45, l2 = 0.45;
  double c1 = cos(q1), s1 = sin(q1), c12 = cos(q1 + q2), s12 = sin(q1 + q2);
  J[0] = l1 * c1 + l2 * c12;
  J[1] = l2 * c12;
  J[2] = l1 * s1 + l2 * s12;
  J[3] = l2 * s12;
}

// ---------------------------------------------------------------- known answers
static void test_defaults(void) {
  ctu_pinv_def d = ctu_default_pinv_def();
  CT_CHECK(d.sigma0 == 0.02);
  CT_CHECK(d.lambda_max == 0.02);
  CT_CHECK(d.rank_tol == 1e-10);
  CT_CHECK(d.svd == CTU_SVD_JACOBI);
}

// full rank 2x3: J+ = J^T (J J^T)^-1, J J^T = [14 32; 32 77], det 54
static void test_full_rank_2x3(ctu_pinv_ws* ws, int svd) {
  const double J[6] = {1, 2, 3, 4, 5, 6};
  const double expect[6] = {-51.0 / 54, 24.0 / 54, -6.0 / 54, 6.0 / 54, 39.0 / 54, -12.0 / 54};
  ctu_pinv_def d = def_of(svd, 0.02);
  ctu_pinv_diag dg;
  double Jp[6];
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK(max_diff(Jp, expect, 6) < 1e-13);
  CT_CHECK(dg.rank == 2);
  CT_CHECK(dg.damped == 0);  // both singular values are far above sigma0
  // singular values: sigma^2 are the eigenvalues of J J^T: (91 +- sqrt(91^2 - 4*54)) / 2
  CT_CHECK_NEAR(dg.sigma_max, sqrt((91.0 + sqrt(91.0 * 91.0 - 216.0)) / 2.0), 1e-12);
  CT_CHECK_NEAR(dg.sigma_min, sqrt((91.0 - sqrt(91.0 * 91.0 - 216.0)) / 2.0), 1e-12);
}

// two identical rows r: J = [1 1]^T r, sigma = sqrt(2)|r|, J+ = J^T / (2 |r|^2)
static void test_identical_rows(ctu_pinv_ws* ws, int svd) {
  const double J[6] = {1, 2, 3, 1, 2, 3};
  const double expect[6] = {1.0 / 28, 1.0 / 28, 2.0 / 28, 2.0 / 28, 3.0 / 28, 3.0 / 28};
  ctu_pinv_def d = def_of(svd, 0.02);
  ctu_pinv_diag dg;
  double Jp[6], P[9], y[3];
  const double v[2] = {0.3, -0.1};
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK(max_diff(Jp, expect, 6) < 1e-14);
  CT_CHECK(dg.rank == 1);
  CT_CHECK_NEAR(dg.sigma_max, sqrt(28.0), 1e-13);
  CT_CHECK_NEAR(dg.sigma_min, sqrt(28.0), 1e-13);
  // apply: J+ v = r (v1 + v2) / 28
  CT_CHECK(ctu_pinv_apply(ws, &d, y, J, v, 2, 3, NULL) == CT_OK);
  CT_CHECK_NEAR(y[0], 0.2 / 28, 1e-15);
  CT_CHECK_NEAR(y[2], 0.6 / 28, 1e-15);
  // projector: I - r r^T / |r|^2
  CT_CHECK(ctu_nullspace(ws, &d, P, J, 2, 3, NULL) == CT_OK);
  CT_CHECK_NEAR(P[0], 1.0 - 1.0 / 14, 1e-14);
  CT_CHECK_NEAR(P[1], -2.0 / 14, 1e-14);
  CT_CHECK_NEAR(P[8], 1.0 - 9.0 / 14, 1e-14);
}

// diag(2, s): J+ = diag(1/2, g(s)), g the damping rule, exactly
static void test_diagonal_gain(ctu_pinv_ws* ws, int svd) {
  ctu_pinv_def d = def_of(svd, 0.02);
  ctu_pinv_diag dg;
  double J[6] = {2, 0, 0, 0, 0.01, 0}, Jp[6];
  // s = 0.01 < sigma0 = 0.02: lambda^2 = 0.02^2 (1 - 0.25) = 3e-4, g = 0.01 / 4e-4 = 25
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK_NEAR(Jp[0], 0.5, 1e-15);
  CT_CHECK_NEAR(Jp[3], 25.0, 1e-11);
  CT_CHECK(Jp[1] == 0.0 && Jp[2] == 0.0 && Jp[4] == 0.0 && Jp[5] == 0.0);
  CT_CHECK(dg.rank == 2 && dg.damped == 1);
  CT_CHECK_NEAR(dg.sigma_min, 0.01, 1e-16);
  CT_CHECK_NEAR(dg.sigma_max, 2.0, 1e-15);
  // undamped, the same matrix gives 1/s = 100
  d.lambda_max = 0.0;
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK_NEAR(Jp[3], 100.0, 1e-11);
  CT_CHECK(dg.damped == 0);
  // lambda_max = 0.01: lambda^2 = 1e-4 * 0.75, g = 0.01 / 1.75e-4
  d.lambda_max = 0.01;
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, NULL) == CT_OK);
  CT_CHECK_NEAR(Jp[3], 0.01 / 1.75e-4, 1e-10);
  // above sigma0: exact inverse
  d.lambda_max = 0.02;
  J[4] = 0.03;
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK_NEAR(Jp[3], 1.0 / 0.03, 1e-11);
  CT_CHECK(dg.damped == 0);
  // below the rank tolerance (1e-10 * 2): an exact zero
  J[4] = 1e-12;
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK(Jp[3] == 0.0);
  CT_CHECK(dg.rank == 1 && dg.damped == 0);
  CT_CHECK_NEAR(dg.sigma_min, 2.0, 1e-15);
  // a zero matrix: rank 0, J+ = 0, P = I
  memset(J, 0, sizeof(J));
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, 2, 3, &dg) == CT_OK);
  CT_CHECK(dg.rank == 0 && dg.sigma_max == 0.0 && dg.sigma_min == 0.0);
  CT_CHECK(max_diff(Jp, J, 6) == 0.0);
}

// the gain function itself: continuity at sigma0, the bound, the rank tolerance
static void test_gain_rule(void) {
  ctu_pinv_def d = ctu_default_pinv_def();
  double s0 = d.sigma0, gmax = 0.0, s;
  int i;
  CT_CHECK_NEAR(ctu_pinv_gain(&d, s0 * (1 + 1e-9), 1.0), ctu_pinv_gain(&d, s0 * (1 - 1e-9), 1.0),
                1e-6);
  CT_CHECK_NEAR(ctu_pinv_gain(&d, s0, 1.0), 1.0 / s0, 1e-12);
  CT_CHECK(ctu_pinv_gain(&d, 0.0, 1.0) == 0.0);
  CT_CHECK(ctu_pinv_gain(&d, -1.0, 1.0) == 0.0);
  CT_CHECK(ctu_pinv_gain(&d, 1e-11, 1.0) == 0.0);             // rank tolerance
  CT_CHECK(ctu_pinv_gain(&d, 1e-9, 1.0) > 0.0);
  CT_CHECK_NEAR(ctu_pinv_gain(&d, 0.5, 1.0), 2.0, 1e-15);      // undamped above sigma0
  // defaults (lambda_max = sigma0): g = sigma / sigma0^2, bounded by 1/sigma0
  for (i = 1; i < 1000; i++) {
    s = s0 * i / 1000.0;
    CT_CHECK_NEAR(ctu_pinv_gain(&d, s, 1.0), s / (s0 * s0), 1e-9);
  }
  // lambda_max < sigma0/sqrt(2): bound 1/(2 l sqrt(1 - l^2/s0^2)) reached at l/sqrt(1 - l^2/s0^2)
  d.lambda_max = 0.005;
  for (i = 1; i < 100000; i++) {
    s = s0 * i / 100000.0;
    if (ctu_pinv_gain(&d, s, 1.0) > gmax) gmax = ctu_pinv_gain(&d, s, 1.0);
  }
  {
    double a = sqrt(1.0 - (0.005 / s0) * (0.005 / s0));
    double bound = 1.0 / (2.0 * 0.005 * a);
    CT_CHECK(gmax <= bound * (1 + 1e-12));
    CT_CHECK(gmax > bound * (1 - 1e-6));
    CT_CHECK(gmax > 1.0 / s0);  // the peak sits inside the damped zone
  }
  // damping disabled: 1/sigma everywhere above the rank tolerance
  d.lambda_max = 0.0;
  CT_CHECK_NEAR(ctu_pinv_gain(&d, 1e-3, 1.0), 1e3, 1e-9);
  CT_CHECK_NEAR(ctu_pinv_gain(NULL, 0.01, 1.0), 25.0, 1e-12);  // NULL = defaults
}

// ---------------------------------------------------------------- Moore-Penrose (undamped)
static void check_moore_penrose(ctu_pinv_ws* ws, int svd, const double* J, int m, int n,
                                int rank) {
  ctu_pinv_def d = def_of(svd, 0.0);
  ctu_pinv_diag dg;
  double Jp[MAXM * MAXN], JJp[MAXM * MAXM], JpJ[MAXN * MAXN], T[MAXM * MAXN], T2[MAXM * MAXN];
  CT_CHECK(ctu_pinv(ws, &d, Jp, J, m, n, &dg) == CT_OK);
  CT_CHECK(dg.rank == rank);
  matmul(JJp, J, Jp, m, n, m);
  matmul(JpJ, Jp, J, n, m, n);
  matmul(T, JJp, J, m, m, n);      // J J+ J = J
  CT_CHECK(max_diff(T, J, m * n) < 1e-12);
  matmul(T2, JpJ, Jp, n, n, m);    // J+ J J+ = J+
  CT_CHECK(max_diff(T2, Jp, n * m) < 1e-11);
  CT_CHECK(asym(JJp, m) < 1e-12);  // (J J+)^T = J J+
  CT_CHECK(asym(JpJ, n) < 1e-12);  // (J+ J)^T = J+ J
}

static void test_moore_penrose(ctu_pinv_ws* ws, int svd) {
  static const int sizes[][2] = {{3, 5}, {5, 3}, {6, 7}, {1, 4}, {4, 1}, {4, 4}, {8, 10}, {8, 3}};
  double J[MAXM * MAXN], A[MAXM * 2], B[2 * MAXN];
  int t;
  for (t = 0; t < (int)(sizeof(sizes) / sizeof(sizes[0])); t++) {
    int m = sizes[t][0], n = sizes[t][1];
    fill_rnd(J, m * n);
    check_moore_penrose(ws, svd, J, m, n, m < n ? m : n);
  }
  // rank 2 products: 4x6 and 6x3
  fill_rnd(A, 4 * 2);
  fill_rnd(B, 2 * 6);
  matmul(J, A, B, 4, 2, 6);
  check_moore_penrose(ws, svd, J, 4, 6, 2);
  fill_rnd(A, 6 * 2);
  fill_rnd(B, 2 * 3);
  matmul(J, A, B, 6, 2, 3);
  check_moore_penrose(ws, svd, J, 6, 3, 2);
}

// ---------------------------------------------------------------- null space
static void test_nullspace(ctu_pinv_ws* ws, int svd) {
  static const int sizes[][2] = {{3, 7}, {6, 7}, {2, 3}, {1, 5}};
  double J[MAXM * MAXN], P[MAXN * MAXN], Jp[MAXN * MAXM], JpJ[MAXN * MAXN], PP[MAXN * MAXN];
  double dz[MAXN], Pdz[MAXN], JPdz[MAXM], Q[MAXN * MAXN];
  int t, i, trial;
  for (t = 0; t < (int)(sizeof(sizes) / sizeof(sizes[0])); t++) {
    int m = sizes[t][0], n = sizes[t][1];
    for (trial = 0; trial < 5; trial++) {
      ctu_pinv_def d = def_of(svd, 0.0);
      fill_rnd(J, m * n);
      fill_rnd(dz, n);
      CT_CHECK(ctu_nullspace(ws, &d, P, J, m, n, NULL) == CT_OK);
      matmul(Pdz, P, dz, n, n, 1);
      matmul(JPdz, J, Pdz, m, n, 1);
      for (i = 0; i < m; i++) CT_CHECK(fabs(JPdz[i]) < 1e-13);  // J (I - J+ J) dz = 0
      CT_CHECK(asym(P, n) == 0.0);                                // exactly symmetric
      matmul(PP, P, P, n, n, n);
      CT_CHECK(max_diff(PP, P, n * n) < 1e-13);                   // idempotent
      // the complement of the damped J+ too
      d = def_of(svd, 0.5);
      d.sigma0 = 0.8;
      CT_CHECK(ctu_nullspace(ws, &d, P, J, m, n, NULL) == CT_OK);
      CT_CHECK(ctu_pinv(ws, &d, Jp, J, m, n, NULL) == CT_OK);
      matmul(JpJ, Jp, J, n, m, n);
      for (i = 0; i < n * n; i++) Q[i] = (i % (n + 1) == 0 ? 1.0 : 0.0) - JpJ[i];
      CT_CHECK(max_diff(Q, P, n * n) < 1e-13);
    }
  }
}

// ---------------------------------------------------------------- apply = J+ v
static void test_apply(ctu_pinv_ws* ws, int svd) {
  static const int sizes[][2] = {{2, 3}, {6, 7}, {7, 4}, {1, 6}, {8, 8}};
  double J[MAXM * MAXN], Jp[MAXN * MAXM], v[MAXM], y[MAXN], y2[MAXN];
  ctu_pinv_diag d1, d2;
  int t;
  for (t = 0; t < (int)(sizeof(sizes) / sizeof(sizes[0])); t++) {
    int m = sizes[t][0], n = sizes[t][1];
    ctu_pinv_def d = def_of(svd, 0.3);
    d.sigma0 = 0.6;  // damp some directions of these random matrices
    fill_rnd(J, m * n);
    fill_rnd(v, m);
    CT_CHECK(ctu_pinv(ws, &d, Jp, J, m, n, &d1) == CT_OK);
    CT_CHECK(ctu_pinv_apply(ws, &d, y, J, v, m, n, &d2) == CT_OK);
    matmul(y2, Jp, v, n, m, 1);
    CT_CHECK(max_diff(y, y2, n) < 1e-12);
    CT_CHECK(d1.rank == d2.rank && d1.damped == d2.damped);
    CT_CHECK_NEAR(d1.sigma_max, d2.sigma_max, 1e-13);
    CT_CHECK_NEAR(d1.sigma_min, d2.sigma_min, 1e-13);
  }
}

// ---------------------------------------------------------------- closed form of one row
static void test_row(ctu_pinv_ws* ws, int svd) {
  double j[7], jp[7], Jp[7];
  ctu_pinv_diag d1, d2;
  double scale[4] = {1.0, 0.015, 0.003, 0.0};  // undamped, damped, damped, zero
  int s, i;
  for (s = 0; s < 4; s++) {
    ctu_pinv_def d = def_of(svd, 0.02);
    fill_rnd(j, 7);
    for (i = 0; i < 7; i++) j[i] *= scale[s] / sqrt(7.0);
    ctu_pinv_row(&d, jp, j, 7, &d1);
    CT_CHECK(ctu_pinv(ws, &d, Jp, j, 1, 7, &d2) == CT_OK);
    CT_CHECK(max_diff(jp, Jp, 7) < 1e-12 * (1.0 + fabs(Jp[0])));
    CT_CHECK(d1.rank == d2.rank && d1.damped == d2.damped);
    CT_CHECK_NEAR(d1.sigma_max, d2.sigma_max, 1e-15);
  }
  // undamped closed form: j^T / |j|^2
  {
    const double r[3] = {1, 2, 2};
    ctu_pinv_row(NULL, jp, r, 3, &d1);
    CT_CHECK_NEAR(jp[0], 1.0 / 9, 1e-16);
    CT_CHECK_NEAR(jp[2], 2.0 / 9, 1e-16);
    CT_CHECK(d1.rank == 1 && d1.damped == 0);
    CT_CHECK_NEAR(d1.sigma_max, 3.0, 1e-15);
  }
}

// ---------------------------------------------------------------- backends agree
static void test_backends_agree(ctu_pinv_ws* ws) {
  static const int sizes[][2] = {{2, 3}, {6, 7}, {7, 4}, {3, 3}, {8, 10}};
  double J[MAXM * MAXN], A[MAXN * MAXM], B[MAXN * MAXM], P1[MAXN * MAXN], P2[MAXN * MAXN];
  int t, trial;
  for (t = 0; t < (int)(sizeof(sizes) / sizeof(sizes[0])); t++) {
    int m = sizes[t][0], n = sizes[t][1];
    for (trial = 0; trial < 10; trial++) {
      ctu_pinv_def dj = def_of(CTU_SVD_JACOBI, 0.02), dl = def_of(CTU_SVD_LAPACK, 0.02);
      fill_rnd(J, m * n);
      // make one direction nearly dependent: row 1 ~ row 0 (sigma ~ 1e-2 .. 1e-6)
      if (m >= 2) {
        int i;
        double eps = pow(10.0, -2.0 - 4.0 * trial / 9.0);
        for (i = 0; i < n; i++) J[n + i] = J[i] + eps * J[n + i];
      }
      CT_CHECK(ctu_pinv(ws, &dj, A, J, m, n, NULL) == CT_OK);
      CT_CHECK(ctu_pinv(ws, &dl, B, J, m, n, NULL) == CT_OK);
      CT_CHECK(max_diff(A, B, m * n) < 1e-9);
      CT_CHECK(ctu_nullspace(ws, &dj, P1, J, m, n, NULL) == CT_OK);
      CT_CHECK(ctu_nullspace(ws, &dl, P2, J, m, n, NULL) == CT_OK);
      CT_CHECK(max_diff(P1, P2, n * n) < 1e-9);
    }
  }
}

// ---------------------------------------------------------------- a straightening leg
// As the knee straightens the rows of the leg's Jacobian become dependent (det = l1 l2 sin q2):
// the undamped inverse grows like 1/q2, the damped one stays below max(1/sigma0, 1/sigma_max)
// and varies continuously, also where sigma_min crosses sigma0.
static void test_leg(ctu_pinv_ws* ws, int svd) {
  const double dx[2] = {0.0, 0.01};  // push the foot 1 cm along the leg
  ctu_pinv_def d = def_of(svd, 0.02), du = def_of(svd, 0.0);
  ctu_pinv_diag dg;
  double J[4], y[2], yprev[2] = {0, 0}, yu[2], jump = 0.0, ymax = 0.0, q2;
  const double dq = 1e-4, q1 = 0.1;
  int i, crossed = 0, prev_damped = 0;
  for (i = 0; i <= 3000; i++) {
    q2 = 0.3 - i * dq;  // 0.3 rad down to exactly straight
    leg_jacobian(J, q1, q2);
    CT_CHECK(ctu_pinv_apply(ws, &d, y, J, dx, 2, 2, &dg) == CT_OK);
    if (i > 0) {
      double dj = hypot(y[0] - yprev[0], y[1] - yprev[1]);
      if (dj > jump) jump = dj;
      if (dg.damped && !prev_damped) crossed++;
    }
    if (hypot(y[0], y[1]) > ymax) ymax = hypot(y[0], y[1]);
    yprev[0] = y[0];
    yprev[1] = y[1];
    prev_damped = dg.damped;
  }
  CT_CHECK(crossed == 1);                  // sigma_min went below sigma0 once
  CT_CHECK(ymax <= 0.01 / 0.02 * (1 + 1e-9));  // |J+ dx| <= |dx| / sigma0
  CT_CHECK(ymax > 0.3);                    // the bound is nearly reached (not a vacuous test)
  CT_CHECK(jump < 1000.0 * dq * 0.01);     // no jump anywhere (a jump at sigma0 would be ~0.5)
  CT_CHECK(dg.rank == 1);                  // straight: rank 1, the singular direction dropped
  // undamped, the same push is huge near straight
  leg_jacobian(J, q1, 1e-3);
  CT_CHECK(ctu_pinv_apply(ws, &du, yu, J, dx, 2, 2, NULL) == CT_OK);
  CT_CHECK(hypot(yu[0], yu[1]) > 10.0);
}

// ---------------------------------------------------------------- errors
static void test_errors(void) {
  ctu_pinv_ws ws, zero;
  ctu_pinv_def d = ctu_default_pinv_def();
  ctu_pinv_diag dg;
  double J[MAXM * MAXN], Jp[MAXM * MAXN], P[MAXN * MAXN], v[MAXM], y[MAXN];
  double* mem;
  int i;
  memset(&zero, 0, sizeof(zero));
  ctu_pinv_ws_free(&zero);  // safe on a zeroed workspace
  CT_CHECK(ctu_pinv_ws_init(&ws, 0, 3) == CT_ERR_ARG);
  CT_CHECK(ctu_pinv_ws_init(NULL, 2, 3) == CT_ERR_ARG);
  CT_CHECK(ctu_pinv_ws_init(&ws, 3, 4) == CT_OK);
  CT_CHECK(ws.lwork >= 1 && ws.mem != NULL);
  mem = ws.mem;
  fill_rnd(J, MAXM * MAXN);
  fill_rnd(v, MAXM);
  // workspace too small
  for (i = 0; i < MAXM * MAXN; i++) Jp[i] = 7.0;
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 4, 4, &dg) == CT_ERR_SIZE);
  CT_CHECK(Jp[0] == 0.0 && Jp[15] == 0.0 && dg.rank == 0);
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 3, 5, NULL) == CT_ERR_SIZE);
  CT_CHECK(ctu_pinv_apply(&ws, &d, y, J, v, 4, 2, NULL) == CT_ERR_SIZE);
  CT_CHECK(ctu_nullspace(&ws, &d, P, J, 2, 5, NULL) == CT_ERR_SIZE);
  CT_CHECK(P[0] == 1.0 && P[1] == 0.0 && P[6] == 1.0);  // identity on error
  // arguments
  CT_CHECK(ctu_pinv(&ws, &d, NULL, J, 2, 2, NULL) == CT_ERR_ARG);
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 0, 2, NULL) == CT_ERR_ARG);
  CT_CHECK(ctu_pinv(&zero, &d, Jp, J, 2, 2, NULL) == CT_ERR_ARG);
  CT_CHECK(ctu_pinv_apply(&ws, &d, y, J, NULL, 2, 2, NULL) == CT_ERR_ARG);
  d.rank_tol = 1.0;
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 2, 2, NULL) == CT_ERR_ARG);
  d = ctu_default_pinv_def();
  d.sigma0 = -1.0;
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 2, 2, NULL) == CT_ERR_ARG);
  d = ctu_default_pinv_def();
  d.svd = 7;
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 2, 2, NULL) == CT_ERR_ARG);
  d = ctu_default_pinv_def();
  // non-finite input
  J[3] = NAN;
  CT_CHECK(ctu_pinv(&ws, &d, Jp, J, 2, 2, NULL) == CT_ERR_NUMERIC);
  CT_CHECK(ctu_nullspace(&ws, &d, P, J, 2, 2, NULL) == CT_ERR_NUMERIC);
  J[3] = 0.5;
  v[1] = INFINITY;
  CT_CHECK(ctu_pinv_apply(&ws, &d, y, J, v, 2, 2, NULL) == CT_ERR_NUMERIC);
  CT_CHECK(y[0] == 0.0 && y[1] == 0.0);
  v[1] = 0.5;
  // NULL def means the defaults; the largest size works; the block never moves
  CT_CHECK(ctu_pinv(&ws, NULL, Jp, J, 3, 4, &dg) == CT_OK);
  CT_CHECK(dg.rank == 3);
  CT_CHECK(ws.mem == mem);
  ctu_pinv_ws_free(&ws);
  CT_CHECK(ws.mem == NULL);
  ctu_pinv_ws_free(&ws);  // twice is safe
}

int main(void) {
  ctu_pinv_ws ws;
  int b;
  test_defaults();
  test_gain_rule();
  test_errors();
  CT_CHECK(ctu_pinv_ws_init(&ws, MAXM, MAXN) == CT_OK);
  for (b = 0; b < 2; b++) {
    test_full_rank_2x3(&ws, backends[b]);
    test_identical_rows(&ws, backends[b]);
    test_diagonal_gain(&ws, backends[b]);
    test_moore_penrose(&ws, backends[b]);
    test_nullspace(&ws, backends[b]);
    test_apply(&ws, backends[b]);
    test_row(&ws, backends[b]);
    test_leg(&ws, backends[b]);
  }
  test_backends_agree(&ws);
  ctu_pinv_ws_free(&ws);
  return ct_test_finish("test_pinv");
}
