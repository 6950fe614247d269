// ct_mat3.c: 3x3 row-major matrices and 3-vectors (ct_mat3.h).
#include "ct/math/ct_mat3.h"

#include <math.h>
#include <string.h>

void ctu_mat3_mul(double out[9], const double a[9], const double c[9]) {
  double t[9];
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      t[3 * i + k] = a[3 * i] * c[k] + a[3 * i + 1] * c[3 + k] + a[3 * i + 2] * c[6 + k];
  memcpy(out, t, sizeof(t));
}

void ctu_mat3_mul_tn(double out[9], const double a[9], const double b[9]) {
  double t[9];
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      t[3 * i + k] = a[i] * b[k] + a[3 + i] * b[3 + k] + a[6 + i] * b[6 + k];
  memcpy(out, t, sizeof(t));
}

void ctu_mat3_mul_nt(double out[9], const double a[9], const double b[9]) {
  double t[9];
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      t[3 * i + k] = a[3 * i] * b[3 * k] + a[3 * i + 1] * b[3 * k + 1] + a[3 * i + 2] * b[3 * k + 2];
  memcpy(out, t, sizeof(t));
}

void ctu_mat3_mul_v(double out[3], const double a[9], const double v[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
  memcpy(out, t, sizeof(t));
}

void ctu_mat3_mul_tv(double out[3], const double a[9], const double v[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = a[i] * v[0] + a[3 + i] * v[1] + a[6 + i] * v[2];
  memcpy(out, t, sizeof(t));
}

void ctu_mat3_axis(double out[9], int axis, double angle) {
  double c = cos(angle), s = sin(angle);
  int i = (axis + 1) % 3, k = (axis + 2) % 3;
  memset(out, 0, 9 * sizeof(double));
  out[4 * axis] = 1;
  out[3 * i + i] = c;
  out[3 * i + k] = -s;
  out[3 * k + i] = s;
  out[3 * k + k] = c;
}

double ctu_vec3_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double ctu_vec3_norm(const double a[3]) { return sqrt(ctu_vec3_dot(a, a)); }

void ctu_vec3_cross(double out[3], const double a[3], const double b[3]) {
  double t[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  memcpy(out, t, sizeof(t));
}

void ctu_mat3_to_quat(double q[4], const double m[9]) {
  double tr = m[0] + m[4] + m[8];
  if (tr > 0) {
    double s = 2 * sqrt(tr + 1);
    q[0] = s / 4;
    q[1] = (m[7] - m[5]) / s;
    q[2] = (m[2] - m[6]) / s;
    q[3] = (m[3] - m[1]) / s;
  } else if (m[0] > m[4] && m[0] > m[8]) {
    double s = 2 * sqrt(1 + m[0] - m[4] - m[8]);
    q[0] = (m[7] - m[5]) / s;
    q[1] = s / 4;
    q[2] = (m[1] + m[3]) / s;
    q[3] = (m[2] + m[6]) / s;
  } else if (m[4] > m[8]) {
    double s = 2 * sqrt(1 + m[4] - m[0] - m[8]);
    q[0] = (m[2] - m[6]) / s;
    q[1] = (m[1] + m[3]) / s;
    q[2] = s / 4;
    q[3] = (m[5] + m[7]) / s;
  } else {
    double s = 2 * sqrt(1 + m[8] - m[0] - m[4]);
    q[0] = (m[3] - m[1]) / s;
    q[1] = (m[2] + m[6]) / s;
    q[2] = (m[5] + m[7]) / s;
    q[3] = s / 4;
  }
}

void ctu_mat3_from_quat(double m[9], const double q_in[4]) {
  double n = sqrt(q_in[0] * q_in[0] + q_in[1] * q_in[1] + q_in[2] * q_in[2] + q_in[3] * q_in[3]);
  double w = 1, x = 0, y = 0, z = 0;
  if (n > 0) {
    w = q_in[0] / n;
    x = q_in[1] / n;
    y = q_in[2] / n;
    z = q_in[3] / n;
  }
  m[0] = 1 - 2 * (y * y + z * z);
  m[1] = 2 * (x * y - w * z);
  m[2] = 2 * (x * z + w * y);
  m[3] = 2 * (x * y + w * z);
  m[4] = 1 - 2 * (x * x + z * z);
  m[5] = 2 * (y * z - w * x);
  m[6] = 2 * (x * z - w * y);
  m[7] = 2 * (y * z + w * x);
  m[8] = 1 - 2 * (x * x + y * y);
}

int ctu_mat3_quat_accumulate(double acc[4], const double m[9], int n) {
  double q[4], d;
  ctu_mat3_to_quat(q, m);
  d = acc[0] * q[0] + acc[1] * q[1] + acc[2] * q[2] + acc[3] * q[3];
  for (int i = 0; i < 4; i++) acc[i] += d < 0 ? -q[i] : q[i];
  return n + 1;
}
