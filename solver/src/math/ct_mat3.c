// ct_mat3.c: 3x3 row-major matrices (ct_mat3.h).
#include "ct/math/ct_mat3.h"

#include <string.h>

void ctu_mat3_mul(double out[9], const double a[9], const double c[9]) {
  double t[9];
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      t[3 * i + k] = a[3 * i] * c[k] + a[3 * i + 1] * c[3 + k] + a[3 * i + 2] * c[6 + k];
  memcpy(out, t, sizeof(t));
}
