// ct_solve.c: dtheta = dz + J+ F (dx - J dz), the Coach-Trainee general solution.
#include "ct/math/ct_solve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

ct_status ctu_solve_ws_init(ctu_solve_ws* ws, int m_max, int n_max) {
  ct_status st;
  if (!ws) return CT_ERR_ARG;
  memset(ws, 0, sizeof(*ws));
  if (m_max < 1 || n_max < 1) return CT_ERR_ARG;
  st = ctu_pinv_ws_init(&ws->pinv, m_max, n_max);
  if (st != CT_OK) return st;
  // r, y, A, P, JP, r2 and t share one block
  ws->r = (double*)calloc((size_t)m_max + (size_t)n_max + 2 * (size_t)m_max * (size_t)m_max +
                              (size_t)n_max * (size_t)n_max + (size_t)m_max * (size_t)n_max +
                              (size_t)m_max + (size_t)n_max,
                          sizeof(double));
  if (!ws->r) {
    ctu_pinv_ws_free(&ws->pinv);
    return CT_ERR_NOMEM;
  }
  ws->y = ws->r + m_max;
  ws->A = ws->y + n_max;
  ws->P = ws->A + 2 * (size_t)m_max * (size_t)m_max;
  ws->JP = ws->P + (size_t)n_max * (size_t)n_max;
  ws->r2 = ws->JP + (size_t)m_max * (size_t)n_max;
  ws->t = ws->r2 + m_max;
  ws->m_max = m_max;
  ws->n_max = n_max;
  return CT_OK;
}

void ctu_solve_ws_free(ctu_solve_ws* ws) {
  if (!ws) return;
  ctu_pinv_ws_free(&ws->pinv);
  free(ws->r);
  memset(ws, 0, sizeof(*ws));
}

static int all_finite(const double* x, int n) {
  int i;
  for (i = 0; i < n; i++)
    if (!isfinite(x[i])) return 0;
  return 1;
}

static double clamp01(double f) {
  return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
}

// the fallback of every error: follow the secondary task (the coach)
static ct_status fail(ct_status st, double* dtheta, const double* dz, int n, ctu_pinv_diag* diag) {
  int i;
  if (dtheta && dz)
    for (i = 0; i < n; i++) dtheta[i] = isfinite(dz[i]) ? dz[i] : 0.0;
  if (diag) memset(diag, 0, sizeof(*diag));
  return st;
}

// m = 1: dtheta = dz + j (g(|j|)/|j|) f (dx - j . dz), O(n)
static ct_status solve_row(const ctu_pinv_def* def, double* dtheta, const double* j, double dx,
                           double f, const double* dz, int n, ctu_pinv_diag* diag) {
  ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
  double s2 = 0.0, jdz = 0.0, sigma, g, w;
  int i;
  if (!isfinite(dx) || !isfinite(f) || !all_finite(j, n) || !all_finite(dz, n))
    return fail(CT_ERR_NUMERIC, dtheta, dz, n, diag);
  for (i = 0; i < n; i++) {
    s2 += j[i] * j[i];
    jdz += j[i] * dz[i];
  }
  sigma = sqrt(s2);
  g = ctu_pinv_gain(&d, sigma, sigma);
  w = g > 0.0 ? g / sigma * (clamp01(f) * (dx - jdz)) : 0.0;
  for (i = 0; i < n; i++) dtheta[i] = dz[i] + w * j[i];
  if (!all_finite(dtheta, n)) return fail(CT_ERR_NUMERIC, dtheta, dz, n, diag);
  if (diag) {
    diag->rank = g > 0.0;
    diag->damped = g > 0.0 && d.lambda_max > 0.0 && d.sigma0 > 0.0 && sigma < d.sigma0;
    diag->sigma_max = sigma;
    diag->sigma_min = g > 0.0 ? sigma : 0.0;
    diag->fast = 0;
  }
  return CT_OK;
}

ct_status ctu_solve_scalar(const ctu_pinv_def* def, double* dtheta, const double* j,
                          double dx, double f, const double* dz, int n, ctu_pinv_diag* diag) {
  if (!dtheta || !j || !dz || n < 1) return fail(CT_ERR_ARG, dtheta, dz, n, diag);
  return solve_row(def, dtheta, j, dx, f, dz, n, diag);
}

// in-place Cholesky of the m x m symmetric matrix L (lower triangle used); 0 if not positive
// definite
static int cholesky(double* L, int m) {
  for (int j = 0; j < m; j++) {
    double d = L[j * m + j];
    for (int k = 0; k < j; k++) d -= L[j * m + k] * L[j * m + k];
    if (!(d > 0.0)) return 0;
    d = sqrt(d);
    L[j * m + j] = d;
    for (int i = j + 1; i < m; i++) {
      double v = L[i * m + j];
      for (int k = 0; k < j; k++) v -= L[i * m + k] * L[j * m + k];
      L[i * m + j] = v / d;
    }
  }
  return 1;
}

// the certified path: y = J^T (J J^T)^-1 r when every singular value exceeds sqrt(t);
// returns 0 (nothing written) when the certificate fails
static int solve_certified(ctu_solve_ws* ws, const ctu_pinv_def* d, const double* J, int m,
                           int n, ctu_pinv_diag* diag) {
  double *A = ws->A, *L = ws->A + (size_t)m * (size_t)m, *z = ws->r;
  double trace = 0.0, t;
  // A = J J^T
  for (int i = 0; i < m; i++)
    for (int k = 0; k <= i; k++) {
      const double *a = J + (size_t)i * n, *b = J + (size_t)k * n;
      double v = 0.0;
      for (int c = 0; c < n; c++) v += a[c] * b[c];
      A[i * m + k] = A[k * m + i] = v;
    }
  for (int i = 0; i < m; i++) trace += A[i * m + i];
  t = fmax(d->sigma0 * d->sigma0, d->rank_tol * d->rank_tol * trace);
  // the certificate: A - t I positive definite
  for (int i = 0; i < m * m; i++) L[i] = A[i];
  for (int i = 0; i < m; i++) L[i * m + i] -= t;
  if (!(t > 0.0) || !cholesky(L, m)) return 0;
  // solve A z = r (forward and back substitution on the factor of A), y = J^T z
  for (int i = 0; i < m * m; i++) L[i] = A[i];
  if (!cholesky(L, m)) return 0;
  for (int i = 0; i < m; i++) {
    double v = z[i];
    for (int k = 0; k < i; k++) v -= L[i * m + k] * z[k];
    z[i] = v / L[i * m + i];
  }
  for (int i = m - 1; i >= 0; i--) {
    double v = z[i];
    for (int k = i + 1; k < m; k++) v -= L[k * m + i] * z[k];
    z[i] = v / L[i * m + i];
  }
  for (int c = 0; c < n; c++) {
    double v = 0.0;
    for (int i = 0; i < m; i++) v += J[(size_t)i * n + c] * z[i];
    ws->y[c] = v;
  }
  if (diag) {
    diag->rank = m;
    diag->damped = 0;
    diag->sigma_max = sqrt(trace);
    diag->sigma_min = sqrt(t);
    diag->fast = 1;
  }
  return 1;
}

ct_status ctu_solve(ctu_solve_ws* ws, const ctu_pinv_def* def, double* dtheta,
                   const double* J, const double* dx, const double* f, const double* dz,
                   int m, int n, ctu_pinv_diag* diag) {
  ct_status st;
  int i, k;
  if (!dtheta || !dz || n < 1 || m < 0 || (m > 0 && (!J || !dx || !f)))
    return fail(CT_ERR_ARG, dtheta, dz, n, diag);

  // no main task: follow the secondary task
  if (m == 0) {
    if (!all_finite(dz, n)) return fail(CT_ERR_NUMERIC, dtheta, dz, n, diag);
    memcpy(dtheta, dz, (size_t)n * sizeof(double));
    if (diag) memset(diag, 0, sizeof(*diag));
    return CT_OK;
  }
  // a single row: the closed form
  if (m == 1) return solve_row(def, dtheta, J, dx[0], f[0], dz, n, diag);

  if (!ws || !ws->r) return fail(CT_ERR_ARG, dtheta, dz, n, diag);
  if (m > ws->m_max || n > ws->n_max) return fail(CT_ERR_SIZE, dtheta, dz, n, diag);
  if (!all_finite(dx, m) || !all_finite(f, m) || !all_finite(dz, n))
    return fail(CT_ERR_NUMERIC, dtheta, dz, n, diag);

  // r = F (dx - J dz)
  for (i = 0; i < m; i++) {
    const double* row = J + (size_t)i * (size_t)n;
    double jdz = 0.0;
    for (k = 0; k < n; k++) jdz += row[k] * dz[k];
    ws->r[i] = clamp01(f[i]) * (dx[i] - jdz);
  }
  // y = J+ r: the certified path when it applies, else the SVD (ctu_pinv_apply checks J)
  {
    ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
    int done = d.certified_fast && m <= n && all_finite(J, m * n) &&
               solve_certified(ws, &d, J, m, n, diag);
    if (!done) {
      st = ctu_pinv_apply(&ws->pinv, def, ws->y, J, ws->r, m, n, diag);
      if (st != CT_OK) return fail(st, dtheta, dz, n, diag);
      if (diag) diag->fast = 0;
    }
  }
  for (k = 0; k < n; k++) dtheta[k] = dz[k] + ws->y[k];
  if (!all_finite(dtheta, n)) return fail(CT_ERR_NUMERIC, dtheta, dz, n, diag);
  return CT_OK;
}

ct_status ctu_solve_priority(ctu_solve_ws* ws, const ctu_pinv_def* def, double* dtheta,
                             const double* J, const double* dx, const double* f,
                             const double* dz, int m, int m2, int n, ctu_pinv_diag* diag) {
  const double* J2;
  ct_status st;
  int i, k, l;
  if (m2 <= 0) return ctu_solve(ws, def, dtheta, J, dx, f, dz, m, n, diag);
  if (!ws || !J || !dx || !f || !dz || !dtheta || n < 1 || m < 0)
    return fail(CT_ERR_ARG, dtheta, dz, n, diag);
  if (m + m2 > ws->m_max || n > ws->n_max) return fail(CT_ERR_SIZE, dtheta, dz, n, diag);
  if (m == 0) {
    // no primary level: the secondary rows are the general solution
    return ctu_solve(ws, def, dtheta, J, dx, f, dz, m2, n, diag);
  }
  if ((st = ctu_solve(ws, def, dtheta, J, dx, f, dz, m, n, diag)) != CT_OK) return st;
  if ((st = ctu_nullspace(&ws->pinv, def, ws->P, J, m, n, NULL)) != CT_OK) return st;
  J2 = J + (size_t)m * (size_t)n;
  for (i = 0; i < m2; i++) {
    const double* row = J2 + (size_t)i * (size_t)n;
    double jdz = 0.0, jd = 0.0, fi = clamp01(f[m + i]);
    for (k = 0; k < n; k++) {
      jdz += row[k] * dz[k];
      jd += row[k] * (dz[k] - dtheta[k]);
    }
    ws->r2[i] = fi * (dx[m + i] - jdz) + jd;
    for (l = 0; l < n; l++) {
      double s = 0.0;
      for (k = 0; k < n; k++) s += row[k] * ws->P[k * n + l];
      ws->JP[i * n + l] = s;
    }
  }
  if (!all_finite(ws->r2, m2)) return CT_ERR_NUMERIC;
  {
    // what the projection leaves of a row the primary level already spans is rounding (1e-16
    // of the row): cleared below 1e-12 of the secondary rows' norm, so that the rank
    // tolerance, relative to the projected matrix itself, never inverts it
    double s2 = 0.0, cut;
    for (k = 0; k < m2 * n; k++) s2 += J2[k] * J2[k];
    cut = 1e-12 * sqrt(s2);
    for (k = 0; k < m2 * n; k++)
      if (fabs(ws->JP[k]) <= cut) ws->JP[k] = 0.0;
  }
  if ((st = ctu_pinv_apply(&ws->pinv, def, ws->t, ws->JP, ws->r2, m2, n, NULL)) != CT_OK) return st;
  {
    // the secondary level never moves the chain more than the primary level's correction
    // does: a large primary correction (a point deep in the ground) done with none of the
    // motion the secondary rows forbid would need joint motions far beyond the first-order
    // step (ct_solve.h)
    double tt = 0.0, pp = 0.0;
    for (k = 0; k < n; k++) {
      tt += ws->t[k] * ws->t[k];
      pp += (dtheta[k] - dz[k]) * (dtheta[k] - dz[k]);
    }
    if (tt > pp && tt > 0)
      for (k = 0; k < n; k++) ws->t[k] *= sqrt(pp / tt);
  }
  for (k = 0; k < n; k++) dtheta[k] += ws->t[k];
  return CT_OK;
}
