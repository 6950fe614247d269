// ct_secondary.c: the secondary task dz = sat(gain * gap, gap_rate * dt) + coach_inc.
#include "ct/math/ct_secondary.h"

#include <math.h>

ctu_secondary_def ctu_default_secondary_def(void) {
  ctu_secondary_def d;
  d.gap_rate = 1.0;
  d.gap_gain = 1.0;
  return d;
}

double ctu_secondary_task(const ctu_secondary_def* def, double* dz, const double* gap,
                         const double* coach_inc, int n, double dt) {
  ctu_secondary_def d = def ? *def : ctu_default_secondary_def();
  double gain = d.gap_gain, limit = d.gap_rate * dt, amax = 0.0, s = 1.0;
  int i, bad = 0;
  if (!dz || n < 1) return 0.0;

  // the part of the gap closed in this step, and its largest component
  gain = gain > 0.0 ? (gain < 1.0 ? gain : 1.0) : 0.0;   // [0,1] (NaN -> 0)
  if (!(limit >= 0.0)) limit = 0.0;                        // negative or NaN -> no motion
  for (i = 0; gap && i < n; i++) {
    double a = fabs(gain * gap[i]);
    if (!isfinite(a)) bad = 1;
    else if (a > amax) amax = a;
  }
  // saturation scales the whole vector (its direction is kept); a non-finite gap is dropped
  if (bad) s = 0.0;
  else if (amax > limit) s = limit / amax;
  for (i = 0; i < n; i++) {
    double g = (gap && s > 0.0) ? s * gain * gap[i] : 0.0;
    // the bound holds exactly, whatever the rounding of s
    if (g > limit) g = limit;
    if (g < -limit) g = -limit;
    dz[i] = g + (coach_inc ? coach_inc[i] : 0.0);
  }
  return s;
}
