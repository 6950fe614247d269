// ct_mat3.h: 3x3 row-major matrices, 3-vectors and quaternions, the small kernel the
// motion-capture modules share (the BVH reader and writer, the skeleton detection, the
// retargeting and its calibration). Every output may alias an input.
#ifndef CT_MAT3_H
#define CT_MAT3_H

// out = a b.
void ctu_mat3_mul(double out[9], const double a[9], const double b[9]);

// out = a^T b.
void ctu_mat3_mul_tn(double out[9], const double a[9], const double b[9]);

// out = a b^T.
void ctu_mat3_mul_nt(double out[9], const double a[9], const double b[9]);

// out = a v.
void ctu_mat3_mul_v(double out[3], const double a[9], const double v[3]);

// out = a^T v.
void ctu_mat3_mul_tv(double out[3], const double a[9], const double v[3]);

// out = the rotation by angle (rad) about axis 0 (x), 1 (y) or 2 (z).
void ctu_mat3_axis(double out[9], int axis, double angle);

// ---------------------------------------------------------------- 3-vectors

// a . b.
double ctu_vec3_dot(const double a[3], const double b[3]);

// |a|.
double ctu_vec3_norm(const double a[3]);

// out = a x b.
void ctu_vec3_cross(double out[3], const double a[3], const double b[3]);

// ---------------------------------------------------------------- rotations and quaternions

// The unit quaternion q = (w, x, y, z) of the rotation matrix m (Shepperd's method: the
// largest of w, x, y, z is computed first, so it is exact to rounding for every rotation).
void ctu_mat3_to_quat(double q[4], const double m[9]);

// The rotation matrix of the quaternion q (normalised first; q = 0 gives the identity).
void ctu_mat3_from_quat(double m[9], const double q[4]);

// Accumulate rotation m into the sum of quaternions acc[4] (start from acc = 0), its sign
// aligned with the sum so far: ctu_mat3_from_quat(acc) is then the mean rotation of the
// accumulated ones (the normalised quaternion mean, which is the chordal L2 mean to second
// order when they are close; Markley et al. 2007). Returns the count accumulated so far + 1
// when n is that count.
int ctu_mat3_quat_accumulate(double acc[4], const double m[9], int n);

#endif
