// test_mat3.c: the 3x3 row-major kernel (ct_mat3.h): hand-computed products (both orders,
// the row-major convention on single entries, identity), out aliasing a, b, or both, and
// rotations: composition about one axis adds the angles, the product of two quarter turns
// is the hand-derived permutation, products of rotations stay orthonormal, associativity; the
// transposed products and the matrix-vector products against explicit transposes, with
// aliasing; the axis rotations against the hand-written Rx, Ry, Rz; 3-vectors; rotations as
// quaternions (every branch, either sign) and their mean.
#include <math.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/math/ct_mat3.h"
#include "ct_test.h"

static const double A[9] = {1, 2, 3, 4, 5, 6, 7, 8, 10};
static const double B[9] = {2, 0, 1, 1, 3, 0, 0, 1, 4};
static const double AB[9] = {4, 9, 13, 13, 21, 28, 22, 34, 47};   // by hand
static const double BA[9] = {9, 12, 16, 13, 17, 21, 32, 37, 46};
static const double AA[9] = {30, 36, 45, 66, 81, 102, 109, 134, 169};
static const double I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

static double max_diff9(const double* a, const double* b) {
  double d = 0;
  for (int i = 0; i < 9; i++) d = fmax(d, fabs(a[i] - b[i]));
  return d;
}

static void rx(double R[9], double a) {
  const double c = cos(a), s = sin(a), t[9] = {1, 0, 0, 0, c, -s, 0, s, c};
  memcpy(R, t, sizeof(t));
}
static void ry(double R[9], double a) {
  const double c = cos(a), s = sin(a), t[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  memcpy(R, t, sizeof(t));
}
static void rz(double R[9], double a) {
  const double c = cos(a), s = sin(a), t[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  memcpy(R, t, sizeof(t));
}

static void test_products(void) {
  double out[9];
  ctu_mat3_mul(out, A, B);
  CT_CHECK(max_diff9(out, AB) == 0);  // small integers: exact
  ctu_mat3_mul(out, B, A);
  CT_CHECK(max_diff9(out, BA) == 0);
  ctu_mat3_mul(out, I3, A);
  CT_CHECK(max_diff9(out, A) == 0);
  ctu_mat3_mul(out, A, I3);
  CT_CHECK(max_diff9(out, A) == 0);
  // row major: a(0,1) = 1 times b(1,2) = 1 is out(0,2) = 1, nothing else
  {
    const double e01[9] = {0, 1, 0, 0, 0, 0, 0, 0, 0}, e12[9] = {0, 0, 0, 0, 0, 1, 0, 0, 0};
    const double e02[9] = {0, 0, 1, 0, 0, 0, 0, 0, 0}, zero[9] = {0};
    ctu_mat3_mul(out, e01, e12);
    CT_CHECK(max_diff9(out, e02) == 0);
    ctu_mat3_mul(out, e12, e01);  // the other order: (1,2)(0,1) = 0
    CT_CHECK(max_diff9(out, zero) == 0);
  }
}

static void test_aliasing(void) {
  double x[9];
  memcpy(x, A, sizeof(x));
  ctu_mat3_mul(x, x, B);  // out = a
  CT_CHECK(max_diff9(x, AB) == 0);
  memcpy(x, B, sizeof(x));
  ctu_mat3_mul(x, A, x);  // out = b
  CT_CHECK(max_diff9(x, AB) == 0);
  memcpy(x, A, sizeof(x));
  ctu_mat3_mul(x, x, x);  // out = a = b
  CT_CHECK(max_diff9(x, AA) == 0);
}

static void test_rotations(void) {
  double R1[9], R2[9], R[9], ref[9], Rt[9], RtR[9];
  // about one axis the angles add, in both orders
  rz(R1, 0.3);
  rz(R2, -1.1);
  ctu_mat3_mul(R, R1, R2);
  rz(ref, 0.3 - 1.1);
  CT_CHECK(max_diff9(R, ref) < 1e-15);
  ctu_mat3_mul(R, R2, R1);
  CT_CHECK(max_diff9(R, ref) < 1e-15);
  // Rx(90) Ry(90): e_z -> e_x (Ry) -> e_x (Rx), e_x -> -e_z -> e_y, e_y -> e_y -> e_z
  {
    const double perm[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0}, perm_yx[9] = {0, 1, 0, 0, 0, -1, -1, 0, 0};
    rx(R1, CT_PI / 2);
    ry(R2, CT_PI / 2);
    ctu_mat3_mul(R, R1, R2);
    CT_CHECK(max_diff9(R, perm) < 1e-15);
    ctu_mat3_mul(R, R2, R1);  // Ry(90) Rx(90): rotations do not commute
    CT_CHECK(max_diff9(R, perm_yx) < 1e-15);
  }
  // a product of three rotations is a rotation: R^T R = I, det R = 1; associativity
  {
    double R3[9], L[9], Rr[9], det;
    rx(R1, 0.7);
    ry(R2, -0.4);
    rz(R3, 2.2);
    ctu_mat3_mul(L, R1, R2);
    ctu_mat3_mul(L, L, R3);    // (R1 R2) R3
    ctu_mat3_mul(Rr, R2, R3);
    ctu_mat3_mul(Rr, R1, Rr);  // R1 (R2 R3)
    CT_CHECK(max_diff9(L, Rr) < 1e-15);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) Rt[3 * i + j] = L[3 * j + i];
    ctu_mat3_mul(RtR, Rt, L);
    CT_CHECK(max_diff9(RtR, I3) < 1e-15);
    det = L[0] * (L[4] * L[8] - L[5] * L[7]) - L[1] * (L[3] * L[8] - L[5] * L[6]) +
          L[2] * (L[3] * L[7] - L[4] * L[6]);
    CT_CHECK_NEAR(det, 1.0, 1e-15);
  }
}

static void transpose(double out[9], const double a[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) out[3 * i + j] = a[3 * j + i];
}

static void test_transposed(void) {
  double At[9], Bt[9], ref[9], out[9], x[9], v[3] = {1, -2, 3}, w[3], wr[3];
  transpose(At, A);
  transpose(Bt, B);
  ctu_mat3_mul(ref, At, B);
  ctu_mat3_mul_tn(out, A, B);
  CT_CHECK(max_diff9(out, ref) == 0);
  ctu_mat3_mul(ref, A, Bt);
  ctu_mat3_mul_nt(out, A, B);
  CT_CHECK(max_diff9(out, ref) == 0);
  memcpy(x, A, sizeof(x));
  ctu_mat3_mul_tn(x, x, x);   // out = a = b: A^T A
  ctu_mat3_mul(ref, At, A);
  CT_CHECK(max_diff9(x, ref) == 0);
  memcpy(x, B, sizeof(x));
  ctu_mat3_mul_nt(x, A, x);   // out = b: A B^T
  ctu_mat3_mul(ref, A, Bt);
  CT_CHECK(max_diff9(x, ref) == 0);
  // A v = (1 - 4 + 9, 4 - 10 + 18, 7 - 16 + 30), A^T v = (1 - 8 + 21, 2 - 10 + 24, 3 - 12 + 30)
  {
    const double av[3] = {6, 12, 21}, atv[3] = {14, 16, 21};
    ctu_mat3_mul_v(w, A, v);
    for (int i = 0; i < 3; i++) CT_CHECK(w[i] == av[i]);
    ctu_mat3_mul_tv(wr, A, v);
    for (int i = 0; i < 3; i++) CT_CHECK(wr[i] == atv[i]);
    memcpy(w, v, sizeof(w));
    ctu_mat3_mul_v(w, A, w);   // out = v
    for (int i = 0; i < 3; i++) CT_CHECK(w[i] == av[i]);
    memcpy(w, v, sizeof(w));
    ctu_mat3_mul_tv(w, A, w);
    for (int i = 0; i < 3; i++) CT_CHECK(w[i] == atv[i]);
  }
}

static void test_axis(void) {
  double R[9], ref[9];
  for (double a = -3.0; a <= 3.0; a += 0.7) {
    ctu_mat3_axis(R, 0, a);
    rx(ref, a);
    CT_CHECK(max_diff9(R, ref) == 0);
    ctu_mat3_axis(R, 1, a);
    ry(ref, a);
    CT_CHECK(max_diff9(R, ref) == 0);
    ctu_mat3_axis(R, 2, a);
    rz(ref, a);
    CT_CHECK(max_diff9(R, ref) == 0);
  }
}

// 3-vectors against hand values; quaternions: a rotation and back, every branch of Shepperd's
// method (traces above 0, and each diagonal entry largest), q and -q the same rotation; the
// mean of rotations: equal ones give themselves, signs aligned, two about one axis give the
// half angle
static void test_vectors_quaternions(void) {
  const double a[3] = {1, 2, 3}, b[3] = {-2, 0.5, 4};
  double c[3], q[4], R[9], Q[9], acc[4] = {0, 0, 0, 0}, M[9], ref[9];
  int n = 0;
  CT_CHECK_NEAR(ctu_vec3_dot(a, b), 11, 0);
  CT_CHECK_NEAR(ctu_vec3_norm(a), sqrt(14.0), 1e-15);
  ctu_vec3_cross(c, a, b);  // (2*4 - 3*0.5, 3*-2 - 1*4, 1*0.5 - 2*-2)
  CT_CHECK(c[0] == 6.5 && c[1] == -10 && c[2] == 4.5);
  ctu_vec3_cross(c, c, b);  // aliasing
  CT_CHECK_NEAR(ctu_vec3_dot(c, b), 0, 1e-12);
  for (int axis = 0; axis < 3; axis++)
    for (double ang = -3.0; ang <= 3.0; ang += 0.75) {  // traces from -1 to 3
      double m[9], qn[4];
      ctu_mat3_axis(R, axis, ang);
      ctu_mat3_axis(m, (axis + 1) % 3, 0.3);
      ctu_mat3_mul(R, R, m);
      ctu_mat3_to_quat(q, R);
      CT_CHECK_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1, 1e-12);
      ctu_mat3_from_quat(Q, q);
      CT_CHECK(max_diff9(Q, R) < 1e-12);
      for (int i = 0; i < 4; i++) qn[i] = -3 * q[i];  // any scale, either sign
      ctu_mat3_from_quat(Q, qn);
      CT_CHECK(max_diff9(Q, R) < 1e-12);
    }
  {
    const double zero[4] = {0, 0, 0, 0};
    ctu_mat3_from_quat(Q, zero);
    CT_CHECK(max_diff9(Q, I3) == 0);
  }
  // the mean: three copies of one rotation (a quaternion of either sign each time) is itself
  ctu_mat3_axis(R, 1, 2.9);
  for (int k = 0; k < 3; k++) n = ctu_mat3_quat_accumulate(acc, R, n);
  ctu_mat3_from_quat(M, acc);
  CT_CHECK(n == 3 && max_diff9(M, R) < 1e-12);
  // rotations of 2.9 and 3.3 rad about y (quaternions of opposite hemispheres): 3.1 rad
  memset(acc, 0, sizeof(acc));
  n = ctu_mat3_quat_accumulate(acc, R, 0);
  ctu_mat3_axis(Q, 1, 3.3);
  n = ctu_mat3_quat_accumulate(acc, Q, n);
  ctu_mat3_from_quat(M, acc);
  ctu_mat3_axis(ref, 1, 3.1);
  CT_CHECK(n == 2 && max_diff9(M, ref) < 1e-12);
}

int main(void) {
  test_vectors_quaternions();
  test_products();
  test_aliasing();
  test_rotations();
  test_transposed();
  test_axis();
  return ct_test_finish("test_mat3");
}
