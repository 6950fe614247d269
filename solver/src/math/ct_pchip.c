// ct_pchip.c: Fritsch-Carlson shape-preserving piecewise cubic Hermite interpolation with the
// slope rules of MATLAB's pchip (weighted harmonic mean at interior knots, one-sided
// three-point formula with shape clamps at the two ends), and its periodic variant.
//
// A periodic curve of m distinct phases is stored as one period plus its closing knot:
// x[0] < ... < x[m-1] < x[0] + 1 (n = m + 1 knots, x[0] in [0,1)), with the slopes the plain
// interpolation of the three repeated copies (x - 1, x, x + 1) gives at its middle copy. Those
// slopes only involve each knot's two neighbours, which the repetition makes periodic, so the
// curve is exactly the one described in ct_pchip.h, with room for 63 phases instead of 21.
#include "ct/math/ct_pchip.h"

#include <math.h>

#define PCHIP_DUP_TOL 1e-12   // abscissae closer than this (modulo 1) are one point

// sign as MATLAB's sign(): -1, 0 or +1
static int pchip_sign(double v) { return (v > 0.0) - (v < 0.0); }

// end slope from the two nearest intervals (h1 next to the end), MATLAB's pchipend
static double pchip_end_slope(double h1, double h2, double del1, double del2) {
  double d = ((2.0 * h1 + h2) * del1 - h1 * del2) / (h1 + h2);
  if (pchip_sign(d) != pchip_sign(del1)) {
    d = 0.0;
  } else if (pchip_sign(del1) != pchip_sign(del2) && fabs(d) > fabs(3.0 * del1)) {
    d = 3.0 * del1;
  }
  return d;
}

// interior slope from the left (hl, dl) and right (hr, dr) intervals: 0 at a local extremum
// or a flat side, else the weighted harmonic mean of the two secants
static double pchip_interior_slope(double hl, double hr, double dl, double dr) {
  double w1, w2;
  if (pchip_sign(dl) * pchip_sign(dr) <= 0) return 0.0;
  w1 = 2.0 * hr + hl;
  w2 = hr + 2.0 * hl;
  return (w1 + w2) / (w1 / dl + w2 / dr);
}

ct_status ctu_pchip_init(ctu_pchip* p, const double* x, const double* y, int n) {
  double h[CTU_PCHIP_MAX], del[CTU_PCHIP_MAX];
  if (!p || !x || !y || n < 2 || n > CTU_PCHIP_MAX) return CT_ERR_ARG;
  for (int i = 0; i < n; i++) {
    if (!isfinite(x[i]) || !isfinite(y[i])) return CT_ERR_ARG;
    if (i > 0 && !(x[i] > x[i - 1])) return CT_ERR_ARG;
  }
  p->n = n;
  p->periodic = 0;
  for (int i = 0; i < n; i++) {
    p->x[i] = x[i];
    p->y[i] = y[i];
  }

  // secants
  for (int i = 0; i < n - 1; i++) {
    h[i] = x[i + 1] - x[i];
    del[i] = (y[i + 1] - y[i]) / h[i];
  }

  // two knots: the straight line
  if (n == 2) {
    p->s[0] = p->s[1] = del[0];
    return CT_OK;
  }

  // interior knots, then the two ends
  for (int i = 1; i < n - 1; i++) {
    p->s[i] = pchip_interior_slope(h[i - 1], h[i], del[i - 1], del[i]);
  }
  p->s[0] = pchip_end_slope(h[0], h[1], del[0], del[1]);
  p->s[n - 1] = pchip_end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  return CT_OK;
}

ct_status ctu_pchip_init_periodic(ctu_pchip* p, const double* x, const double* y, int n) {
  double px[CTU_PCHIP_MAX], py[CTU_PCHIP_MAX];
  int m = 0;
  if (!p || !x || !y || n < 1) return CT_ERR_ARG;

  // phases reduced into [0,1), inserted in order, duplicates (modulo 1) merged
  for (int i = 0; i < n; i++) {
    double r;
    int k, dup = -1;
    if (!isfinite(x[i]) || !isfinite(y[i])) return CT_ERR_ARG;
    r = x[i] - floor(x[i]);
    if (r >= 1.0 - PCHIP_DUP_TOL) r = 0.0;   // just below an integer: the same point as 0
    for (k = 0; k < m; k++) {
      double gap = fabs(px[k] - r);
      if (gap <= PCHIP_DUP_TOL || 1.0 - gap <= PCHIP_DUP_TOL) dup = k;
    }
    if (dup >= 0) {
      // one point given twice must carry one value
      if (fabs(py[dup] - y[i]) > 1e-9 * fmax(1.0, fabs(y[i]))) return CT_ERR_ARG;
      continue;
    }
    if (m + 1 >= CTU_PCHIP_MAX) return CT_ERR_SIZE;   // m phases + the closing knot
    for (k = m; k > 0 && px[k - 1] > r; k--) {
      px[k] = px[k - 1];
      py[k] = py[k - 1];
    }
    px[k] = r;
    py[k] = y[i];
    m++;
  }

  // one period and its closing knot
  p->n = m + 1;
  p->periodic = 1;
  for (int k = 0; k < m; k++) {
    p->x[k] = px[k];
    p->y[k] = py[k];
  }
  p->x[m] = px[0] + 1.0;
  p->y[m] = py[0];

  // slopes with periodic neighbours: knot k sits between k-1 and k+1 (indices mod m, with the
  // period added or removed across the wrap); a single phase is a constant
  if (m == 1) {
    p->s[0] = p->s[1] = 0.0;
    return CT_OK;
  }
  for (int k = 0; k < m; k++) {
    int kl = (k + m - 1) % m, kr = (k + 1) % m;
    double xl = px[kl] - (k == 0 ? 1.0 : 0.0);
    double xr = px[kr] + (k == m - 1 ? 1.0 : 0.0);
    double hl = px[k] - xl, hr = xr - px[k];
    p->s[k] = pchip_interior_slope(hl, hr, (py[k] - py[kl]) / hl, (py[kr] - py[k]) / hr);
  }
  p->s[m] = p->s[0];
  return CT_OK;
}

// interval i with x[i] <= x < x[i+1] (the first or last interval outside the knots)
static int pchip_find(const ctu_pchip* p, double x) {
  int lo = 0, hi = p->n - 2;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (x >= p->x[mid]) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// periodic curves: x into [x[0], x[0] + 1)
static double pchip_wrap(const ctu_pchip* p, double x) {
  double x0 = p->x[0];
  if (!p->periodic) return x;
  x = x0 + (x - x0 - floor(x - x0));
  if (x >= x0 + 1.0) x = x0;   // rounding just below a period
  return x;
}

double ctu_pchip_eval(const ctu_pchip* p, double x) {
  int i;
  double h, s, s2, s3;
  x = pchip_wrap(p, x);
  i = pchip_find(p, x);
  h = p->x[i + 1] - p->x[i];
  s = (x - p->x[i]) / h;
  s2 = s * s;
  s3 = s2 * s;
  // cubic Hermite basis (outside the knots: the end cubic extrapolated, as MATLAB's ppval)
  return (2.0 * s3 - 3.0 * s2 + 1.0) * p->y[i] + (s3 - 2.0 * s2 + s) * h * p->s[i] +
         (-2.0 * s3 + 3.0 * s2) * p->y[i + 1] + (s3 - s2) * h * p->s[i + 1];
}

double ctu_pchip_deriv(const ctu_pchip* p, double x) {
  int i;
  double h, s, s2;
  x = pchip_wrap(p, x);
  i = pchip_find(p, x);
  h = p->x[i + 1] - p->x[i];
  s = (x - p->x[i]) / h;
  s2 = s * s;
  // derivatives of the basis, d/dx = (1/h) d/ds
  return (6.0 * s2 - 6.0 * s) / h * p->y[i] + (3.0 * s2 - 4.0 * s + 1.0) * p->s[i] +
         (-6.0 * s2 + 6.0 * s) / h * p->y[i + 1] + (3.0 * s2 - 2.0 * s) * p->s[i + 1];
}
