// ct_test_math.h: small dense-matrix helpers shared by the math tests (a fixed-seed random
// generator, a product, a difference). Define CT_TEST_SEED before including to pick the seed.
#ifndef CT_TEST_MATH_H
#define CT_TEST_MATH_H

#include <math.h>

#ifndef CT_TEST_SEED
#define CT_TEST_SEED 88172645463325252ULL
#endif

static unsigned long long rng = CT_TEST_SEED;

// uniform in [-1, 1] (xorshift64, fixed seed)
static double rnd(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (double)(rng >> 11) / 4503599627370496.0 - 1.0;
}

static void fill_rnd(double* x, int n) {
  int i;
  for (i = 0; i < n; i++) x[i] = rnd();
}

// C (r x c) = A (r x k) B (k x c)
static void matmul(double* C, const double* A, const double* B, int r, int k, int c) {
  int i, j, l;
  for (i = 0; i < r; i++)
    for (j = 0; j < c; j++) {
      double s = 0.0;
      for (l = 0; l < k; l++) s += A[i * k + l] * B[l * c + j];
      C[i * c + j] = s;
    }
}

// largest |a_i - b_i|
static double max_diff(const double* a, const double* b, int n) {
  double d = 0.0;
  int i;
  for (i = 0; i < n; i++)
    if (fabs(a[i] - b[i]) > d) d = fabs(a[i] - b[i]);
  return d;
}

#endif
