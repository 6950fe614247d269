// ct_pinv.c: damped pseudo-inverse of small dense matrices through a thin SVD.
//
// Both backends produce the same view of the SVD,  J = sum_i sigma_i u_i v_i^T  (i < k):
// u_i (m entries) at U + i*ldu, v_i (n entries) at V + i*ldv, inside the workspace block.
// Everything a call needs lives in that block (sized in ctu_pinv_ws_init): no allocation here.
#include "ct/math/ct_pinv.h"

#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

// a Jacobi run that needs more sweeps than this has met a pathological matrix
#define CT_JACOBI_MAX_SWEEPS 40

ctu_pinv_def ctu_default_pinv_def(void) {
  ctu_pinv_def d;
  d.sigma0 = 0.02;
  d.lambda_max = 0.02;
  d.rank_tol = 1e-10;
  d.svd = CTU_SVD_JACOBI;
  d.certified_fast = 1;
  return d;
}

// ---------------------------------------------------------------- workspace layout
// offsets (in doubles) of the parts of the workspace block
typedef struct layout_ {
  size_t B;       // (k_max x (pad4(m_max) + pad4(n_max))) Jacobi rows and the rows rotated along
  size_t sig;     // (k_max) singular values
  size_t gain;    // (k_max) damped inverse gains
  size_t nrm;     // (k_max) squared row norms during the Jacobi sweeps
  size_t a;       // (m_max * n_max) LAPACK: copy of J (destroyed by dgesvd)
  size_t u;       // (n_max * k_max) LAPACK: left vectors of J^T = right vectors of J
  size_t vt;      // (k_max * m_max) LAPACK: right vectors of J^T, transposed
  size_t ut;      // (k_max * m_max) LAPACK: left vectors of J, one per row
  size_t work;    // (lwork) LAPACK work
  size_t total;
} layout;

// x rounded up to a multiple of 4: the Jacobi rows are padded with zeros to that length, so
// that the loops over them come in groups of four the compiler turns into vector operations
// (zeros rotate to zeros and add nothing to inner products: the padding changes no result)
static int pad4(int x) {
  return (x + 3) & ~3;
}

static layout ws_layout(int m_max, int n_max, int lwork) {
  layout L;
  size_t m = (size_t)m_max, n = (size_t)n_max, k = m < n ? m : n;
  L.B = 0;
  L.sig = L.B + k * (size_t)(pad4(m_max) + pad4(n_max));
  L.gain = L.sig + k;
  L.nrm = L.gain + k;
  L.a = L.nrm + k;
  L.u = L.a + m * n;
  L.vt = L.u + n * k;
  L.ut = L.vt + k * m;
  L.work = L.ut + k * m;
  L.total = L.work + (size_t)(lwork > 1 ? lwork : 1);
  return L;
}

// largest optimal dgesvd work length over every problem size the workspace accepts
static int lapack_lwork(int m_max, int n_max) {
  double q = 0.0, dummy[1] = {0.0};
  int best = 1, mm, nn;
  for (mm = 1; mm <= m_max; mm++) {
    for (nn = 1; nn <= n_max; nn++) {
      int k = mm < nn ? mm : nn;
      // J^T is nn x mm in column-major order (see svd_lapack)
      lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', nn, mm, dummy, nn, dummy,
                                            dummy, nn, dummy, k, &q, -1);
      if (info == 0 && q > best) best = (int)q;
    }
  }
  return best;
}

ct_status ctu_pinv_ws_init(ctu_pinv_ws* ws, int m_max, int n_max) {
  layout L;
  if (!ws) return CT_ERR_ARG;
  memset(ws, 0, sizeof(*ws));
  if (m_max < 1 || n_max < 1) return CT_ERR_ARG;

  // the workspace query, once for all sizes
  ws->lwork = lapack_lwork(m_max, n_max);
  L = ws_layout(m_max, n_max, ws->lwork);
  ws->mem = (double*)calloc(L.total, sizeof(double));
  if (!ws->mem) return CT_ERR_NOMEM;
  ws->mem_sz = L.total;
  ws->m_max = m_max;
  ws->n_max = n_max;

  // one SVD at the largest size, so that any lazy set-up inside LAPACK/BLAS happens now
  {
    int k = m_max < n_max ? m_max : n_max, i;
    double* a = ws->mem + L.a;
    for (i = 0; i < k; i++) a[(size_t)i * (size_t)n_max + (size_t)i] = 1.0;
    LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', n_max, m_max, a, n_max, ws->mem + L.sig,
                        ws->mem + L.u, n_max, ws->mem + L.vt, k, ws->mem + L.work, ws->lwork);
  }
  return CT_OK;
}

void ctu_pinv_ws_free(ctu_pinv_ws* ws) {
  if (!ws) return;
  free(ws->mem);
  memset(ws, 0, sizeof(*ws));
}

// ---------------------------------------------------------------- damping rule
double ctu_pinv_gain(const ctu_pinv_def* def, double sigma, double sigma_max) {
  ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
  double r, lam2;
  // rank tolerance: an exact zero
  if (!(sigma > 0.0) || sigma <= d.rank_tol * sigma_max) return 0.0;
  // far enough from singular (or damping off): the exact inverse
  if (!(d.lambda_max > 0.0) || !(d.sigma0 > 0.0) || sigma >= d.sigma0) return 1.0 / sigma;
  // variable damping, vanishing at sigma0
  r = sigma / d.sigma0;
  lam2 = d.lambda_max * d.lambda_max * (1.0 - r * r);
  return sigma / (sigma * sigma + lam2);
}

static int is_damped(const ctu_pinv_def* d, double sigma) {
  return d->lambda_max > 0.0 && d->sigma0 > 0.0 && sigma < d->sigma0;
}

// gains of k singular values, and the diagnostics
static void fill_gains(const ctu_pinv_def* d, const double* sig, double* gain, int k,
                       ctu_pinv_diag* diag) {
  double smax = 0.0, smin = 0.0;
  int i, rank = 0, damped = 0;
  for (i = 0; i < k; i++)
    if (sig[i] > smax) smax = sig[i];
  for (i = 0; i < k; i++) {
    gain[i] = ctu_pinv_gain(d, sig[i], smax);
    if (gain[i] > 0.0) {
      if (rank == 0 || sig[i] < smin) smin = sig[i];
      rank++;
      damped += is_damped(d, sig[i]);
    }
  }
  if (diag) {
    diag->rank = rank;
    diag->damped = damped;
    diag->sigma_max = smax;
    diag->sigma_min = rank ? smin : 0.0;
    diag->fast = 0;
  }
}

static void zero_diag(ctu_pinv_diag* diag) {
  if (diag) memset(diag, 0, sizeof(*diag));
}

// ---------------------------------------------------------------- small vector kernels
static double dot(const double* a, const double* b, int n) {
  double s = 0.0;
  int i;
  for (i = 0; i < n; i++) s += a[i] * b[i];
  return s;
}

// the same for n a multiple of 4, four partial sums
static double dot4(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i;
  for (i = 0; i < n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  return (s0 + s2) + (s1 + s3);
}

// [a; b] <- [cs -sn; sn cs] [a; b] for n a multiple of 4
static void rot4(double* a, double* b, int n, double cs, double sn) {
  int i;
  for (i = 0; i < n; i += 4) {
    double x0 = a[i], x1 = a[i + 1], x2 = a[i + 2], x3 = a[i + 3];
    double y0 = b[i], y1 = b[i + 1], y2 = b[i + 2], y3 = b[i + 3];
    a[i] = cs * x0 - sn * y0;
    a[i + 1] = cs * x1 - sn * y1;
    a[i + 2] = cs * x2 - sn * y2;
    a[i + 3] = cs * x3 - sn * y3;
    b[i] = sn * x0 + cs * y0;
    b[i + 1] = sn * x1 + cs * y1;
    b[i + 2] = sn * x2 + cs * y2;
    b[i + 3] = sn * x3 + cs * y3;
  }
}

static int all_finite(const double* x, int n) {
  int i;
  for (i = 0; i < n; i++)
    if (!isfinite(x[i])) return 0;
  return 1;
}

// ---------------------------------------------------------------- one-sided Jacobi
// Rotate rows p and q of B so that their first c entries become orthogonal; the other
// ld - c entries are rotated along (c and ld multiples of 4). nrm holds the squared norms
// (first c entries). Returns 1 if a rotation was applied, 0 if the pair was already orthogonal.
static int jacobi_pair(double* B, double* nrm, int p, int q, int c, int ld, double tol2) {
  double* a = B + (size_t)p * (size_t)ld;
  double* b = B + (size_t)q * (size_t)ld;
  double al = nrm[p], be = nrm[q], ga, ze, t, cs, sn;

  // a zero (or underflowing) row is orthogonal to anything
  if (!(al > DBL_MIN && be > DBL_MIN)) return 0;
  ga = dot4(a, b, c);
  if (ga * ga <= tol2 * al * be) return 0;

  // the rotation angle that zeroes the inner product (smaller root of t^2 + 2 ze t - 1)
  ze = (be - al) / (2.0 * ga);
  if (fabs(ze) > 1e100) t = 0.5 / ze;
  else t = (ze >= 0.0 ? 1.0 : -1.0) / (fabs(ze) + sqrt(1.0 + ze * ze));
  cs = 1.0 / sqrt(1.0 + t * t);
  sn = cs * t;
  rot4(a, b, ld, cs, sn);

  // updated norms; recomputed when the update cancelled (nearly dependent rows)
  nrm[p] = al - t * ga;
  nrm[q] = be + t * ga;
  if (nrm[p] < 0.5 * al) nrm[p] = dot4(a, a, c);
  if (nrm[q] < 0.5 * be) nrm[q] = dot4(b, b, c);
  return 1;
}

// Orthogonalise the first c entries of the r rows of B (row stride ld >= c, both multiples
// of 4, zero padded) by plane rotations; the rest of each row is rotated along. Sweeps visit
// the pairs in round-robin order: each round holds r/2 disjoint pairs, whose rotations are
// independent (the processor overlaps their divisions and square roots). On return nrm (r)
// holds the squared norms. Returns the number of sweeps, or -1 if the rows did not converge.
static int jacobi_rows(double* B, double* nrm, int r, int c, int ld) {
  const double tol = (double)c * DBL_EPSILON;
  const double tol2 = tol * tol;
  const int R = r + (r & 1);  // an even number of slots; slot r is a dummy when r is odd
  int i, sweep, t, h, rotated, ok = 0;

  for (i = 0; i < r; i++) nrm[i] = dot4(B + (size_t)i * (size_t)ld, B + (size_t)i * (size_t)ld, c);
  for (sweep = 0; sweep < CT_JACOBI_MAX_SWEEPS && !ok; sweep++) {
    rotated = 0;
    for (t = 0; t < R - 1; t++) {
      // round t pairs slot R-1 with t, and (t+h) with (t-h) modulo R-1
      for (h = 0; h < R / 2; h++) {
        int p = h == 0 ? t : (t + h) % (R - 1);
        int q = h == 0 ? R - 1 : (t - h + R - 1) % (R - 1);
        if (p >= r || q >= r) continue;
        rotated += jacobi_pair(B, nrm, p, q, c, ld, tol2);
      }
    }
    ok = rotated == 0;
  }
  // exact norms for the singular values
  for (i = 0; i < r; i++) nrm[i] = dot4(B + (size_t)i * (size_t)ld, B + (size_t)i * (size_t)ld, c);
  return ok ? sweep : -1;
}

// ---------------------------------------------------------------- the SVD view
typedef struct svd_ {
  int k;              // number of singular triplets, min(m, n)
  double* sig;        // (k) singular values
  double* gain;       // (k) damped inverse gains
  const double* U;    // u_i = U + i*ldu (m entries); only when asked for
  int ldu;
  const double* V;    // v_i = V + i*ldv (n entries)
  int ldv;
} svd;

// scale the first c entries of each of the r rows of B (stride ld) to unit norm
static void normalise_rows(double* B, const double* sig, int r, int c, int ld) {
  int i, j;
  for (i = 0; i < r; i++) {
    double* b = B + (size_t)i * (size_t)ld;
    double s = sig[i] > 0.0 ? 1.0 / sig[i] : 0.0;
    for (j = 0; j < c; j++) b[j] *= s;
  }
}

// Jacobi backend. m <= n: the rows of J are orthogonalised, Q^T J = diag(sigma) V^T, the
// identity rotated along gives Q^T whose rows are the u_i. m > n: the rows of J^T (the
// columns of J) are orthogonalised instead, and the roles of u and v swap.
static ct_status svd_jacobi(double* mem, const layout* L, const double* J, int m, int n,
                            int need_u, svd* s) {
  double* B = mem + L->B;
  int i, j, sweeps;
  if (m <= n) {
    // rows [ J_i 0.. | e_i 0.. ], the identity part only when U is wanted
    int c4 = pad4(n), ex = need_u ? pad4(m) : 0, ld = c4 + ex;
    memset(B, 0, (size_t)m * (size_t)ld * sizeof(double));
    for (i = 0; i < m; i++) {
      double* b = B + (size_t)i * (size_t)ld;
      memcpy(b, J + (size_t)i * (size_t)n, (size_t)n * sizeof(double));
      if (need_u) b[c4 + i] = 1.0;
    }
    sweeps = jacobi_rows(B, mem + L->nrm, m, c4, ld);
    for (i = 0; i < m; i++) s->sig[i] = sqrt(mem[L->nrm + (size_t)i]);
    normalise_rows(B, s->sig, m, n, ld);
    s->V = B;
    s->ldv = ld;
    s->U = need_u ? B + c4 : NULL;
    s->ldu = ld;
  } else {
    // rows [ column i of J, 0.. | e_i 0.. ]
    int c4 = pad4(m), ld = c4 + pad4(n);
    memset(B, 0, (size_t)n * (size_t)ld * sizeof(double));
    for (i = 0; i < n; i++) {
      double* b = B + (size_t)i * (size_t)ld;
      for (j = 0; j < m; j++) b[j] = J[(size_t)j * (size_t)n + (size_t)i];
      b[c4 + i] = 1.0;
    }
    sweeps = jacobi_rows(B, mem + L->nrm, n, c4, ld);
    for (i = 0; i < n; i++) s->sig[i] = sqrt(mem[L->nrm + (size_t)i]);
    normalise_rows(B, s->sig, n, m, ld);
    s->U = B;
    s->ldu = ld;
    s->V = B + c4;
    s->ldv = ld;
  }
  return sweeps < 0 ? CT_ERR_NOT_CONVERGED : CT_OK;
}

// LAPACK backend. The row-major buffer of J is, read column-major, J^T (n x m); dgesvd on it
// gives J^T = U' diag(sigma) VT', i.e. J = VT'^T diag(sigma) U'^T: v_i = column i of U'
// (contiguous) and u_i = row i of VT' (strided, copied into ut). Column-major is what keeps
// LAPACKE_dgesvd_work from allocating transposed copies.
static ct_status svd_lapack(const ctu_pinv_ws* ws, const layout* L, const double* J, int m, int n,
                            svd* s) {
  double* a = ws->mem + L->a;
  double* u = ws->mem + L->u;
  double* vt = ws->mem + L->vt;
  double* ut = ws->mem + L->ut;
  int k = m < n ? m : n, i, j;
  lapack_int info;
  memcpy(a, J, (size_t)m * (size_t)n * sizeof(double));
  info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', n, m, a, n, s->sig, u, n, vt, k,
                             ws->mem + L->work, ws->lwork);
  if (info != 0) return CT_ERR_LAPACK;
  for (i = 0; i < k; i++)
    for (j = 0; j < m; j++)
      ut[(size_t)i * (size_t)m + (size_t)j] = vt[(size_t)i + (size_t)j * (size_t)k];
  s->U = ut;
  s->ldu = m;
  s->V = u;
  s->ldv = n;
  return CT_OK;
}

// checks shared by the general path
static ct_status check_call(const ctu_pinv_ws* ws, const ctu_pinv_def* d, const double* J,
                            const void* out, int m, int n) {
  if (!ws || !ws->mem || !J || !out || m < 1 || n < 1) return CT_ERR_ARG;
  if (!(d->sigma0 >= 0.0) || !(d->lambda_max >= 0.0) || !(d->rank_tol >= 0.0) ||
      !(d->rank_tol < 1.0) || !isfinite(d->sigma0) || !isfinite(d->lambda_max) ||
      (d->svd != CTU_SVD_JACOBI && d->svd != CTU_SVD_LAPACK))
    return CT_ERR_ARG;
  if (m > ws->m_max || n > ws->n_max) return CT_ERR_SIZE;
  if (!all_finite(J, m * n)) return CT_ERR_NUMERIC;
  return CT_OK;
}

// the SVD of J and its gains
static ct_status decompose(ctu_pinv_ws* ws, const ctu_pinv_def* d, const double* J, int m, int n,
                           int need_u, svd* s, ctu_pinv_diag* diag) {
  layout L = ws_layout(ws->m_max, ws->n_max, ws->lwork);
  ct_status st;
  s->k = m < n ? m : n;
  s->sig = ws->mem + L.sig;
  s->gain = ws->mem + L.gain;
  if (d->svd == CTU_SVD_LAPACK) st = svd_lapack(ws, &L, J, m, n, s);
  else st = svd_jacobi(ws->mem, &L, J, m, n, need_u, s);
  if (st != CT_OK) return st;
  if (!all_finite(s->sig, s->k)) return CT_ERR_NUMERIC;
  fill_gains(d, s->sig, s->gain, s->k, diag);
  return CT_OK;
}

// ---------------------------------------------------------------- general path
ct_status ctu_pinv(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* Jp,
                   const double* J, int m, int n, ctu_pinv_diag* diag) {
  ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
  svd s;
  int i, r, c;
  ct_status st = check_call(ws, &d, J, Jp, m, n);
  if (st == CT_OK) st = decompose(ws, &d, J, m, n, 1, &s, diag);
  if (Jp && m > 0 && n > 0) memset(Jp, 0, (size_t)m * (size_t)n * sizeof(double));
  if (st != CT_OK) {
    zero_diag(diag);
    return st;
  }
  // Jp = sum_i g_i v_i u_i^T
  for (i = 0; i < s.k; i++) {
    const double* u = s.U + (size_t)i * (size_t)s.ldu;
    const double* v = s.V + (size_t)i * (size_t)s.ldv;
    if (s.gain[i] == 0.0) continue;
    for (r = 0; r < n; r++) {
      double w = s.gain[i] * v[r];
      double* row = Jp + (size_t)r * (size_t)m;
      for (c = 0; c < m; c++) row[c] += w * u[c];
    }
  }
  return CT_OK;
}

// Jacobi with the vector rotated along (m <= n): after Q^T [J | v], row i holds sigma_i v_i^T
// and u_i . v, so J+ v = sum_i (g_i / sigma_i) (u_i . v) (sigma_i v_i) needs no U at all.
static ct_status apply_jacobi_vec(ctu_pinv_ws* ws, const ctu_pinv_def* d, double* y,
                                  const double* J, const double* v, int m, int n,
                                  ctu_pinv_diag* diag) {
  layout L = ws_layout(ws->m_max, ws->n_max, ws->lwork);
  double* B = ws->mem + L.B;
  double* sig = ws->mem + L.sig;
  double* gain = ws->mem + L.gain;
  int c4 = pad4(n), ld = c4 + 4, i, j, sweeps;
  // rows [ J_i 0.. | v_i 0 0 0 ]
  memset(B, 0, (size_t)m * (size_t)ld * sizeof(double));
  for (i = 0; i < m; i++) {
    double* b = B + (size_t)i * (size_t)ld;
    memcpy(b, J + (size_t)i * (size_t)n, (size_t)n * sizeof(double));
    b[c4] = v[i];
  }
  sweeps = jacobi_rows(B, ws->mem + L.nrm, m, c4, ld);
  if (sweeps < 0) return CT_ERR_NOT_CONVERGED;
  for (i = 0; i < m; i++) sig[i] = sqrt(ws->mem[L.nrm + (size_t)i]);
  if (!all_finite(sig, m)) return CT_ERR_NUMERIC;
  fill_gains(d, sig, gain, m, diag);
  for (j = 0; j < n; j++) y[j] = 0.0;
  for (i = 0; i < m; i++) {
    const double* b = B + (size_t)i * (size_t)ld;
    double w;
    if (gain[i] == 0.0) continue;
    w = gain[i] / sig[i] * b[c4];
    for (j = 0; j < n; j++) y[j] += w * b[j];
  }
  return CT_OK;
}

ct_status ctu_pinv_apply(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* y,
                         const double* J, const double* v, int m, int n, ctu_pinv_diag* diag) {
  ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
  svd s;
  int i, j;
  ct_status st = check_call(ws, &d, J, y, m, n);
  if (st == CT_OK && !v) st = CT_ERR_ARG;
  if (st == CT_OK && !all_finite(v, m)) st = CT_ERR_NUMERIC;
  if (st == CT_OK && d.svd == CTU_SVD_JACOBI && m <= n) {
    st = apply_jacobi_vec(ws, &d, y, J, v, m, n, diag);
  } else if (st == CT_OK) {
    st = decompose(ws, &d, J, m, n, 1, &s, diag);
    if (st == CT_OK) {
      // y = sum_i g_i (u_i . v) v_i
      for (j = 0; j < n; j++) y[j] = 0.0;
      for (i = 0; i < s.k; i++) {
        const double* u = s.U + (size_t)i * (size_t)s.ldu;
        const double* vi = s.V + (size_t)i * (size_t)s.ldv;
        double w;
        if (s.gain[i] == 0.0) continue;
        w = s.gain[i] * dot(u, v, m);
        for (j = 0; j < n; j++) y[j] += w * vi[j];
      }
    }
  }
  if (st != CT_OK) {
    if (y && n > 0) memset(y, 0, (size_t)n * sizeof(double));
    zero_diag(diag);
  }
  return st;
}

ct_status ctu_nullspace(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* P,
                        const double* J, int m, int n, ctu_pinv_diag* diag) {
  ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
  svd s;
  int i, r, c;
  ct_status st = check_call(ws, &d, J, P, m, n);
  if (st == CT_OK) st = decompose(ws, &d, J, m, n, 0, &s, diag);
  if (P && n > 0) {
    memset(P, 0, (size_t)n * (size_t)n * sizeof(double));
    for (r = 0; r < n; r++) P[(size_t)r * (size_t)n + (size_t)r] = 1.0;
  }
  if (st != CT_OK) {
    zero_diag(diag);
    return st;
  }
  // P = I - sum_i g_i sigma_i v_i v_i^T, upper triangle then mirrored (exactly symmetric)
  for (i = 0; i < s.k; i++) {
    const double* v = s.V + (size_t)i * (size_t)s.ldv;
    double h = s.gain[i] * s.sig[i];
    if (h == 0.0) continue;
    for (r = 0; r < n; r++) {
      double w = h * v[r];
      double* row = P + (size_t)r * (size_t)n;
      for (c = r; c < n; c++) row[c] -= w * v[c];
    }
  }
  for (r = 0; r < n; r++)
    for (c = 0; c < r; c++)
      P[(size_t)r * (size_t)n + (size_t)c] = P[(size_t)c * (size_t)n + (size_t)r];
  return CT_OK;
}

// ---------------------------------------------------------------- single row
void ctu_pinv_row(const ctu_pinv_def* def, double* jp, const double* j, int n,
                  ctu_pinv_diag* diag) {
  ctu_pinv_def d = def ? *def : ctu_default_pinv_def();
  double sigma = sqrt(dot(j, j, n));
  double g = ctu_pinv_gain(&d, sigma, sigma);
  double coef = g > 0.0 ? g / sigma : 0.0;
  int i;
  // j+ = v g u^T with v = j/|j|, u = 1
  for (i = 0; i < n; i++) jp[i] = coef * j[i];
  if (diag) {
    diag->rank = g > 0.0;
    diag->damped = g > 0.0 && is_damped(&d, sigma);
    diag->sigma_max = sigma;
    diag->sigma_min = g > 0.0 ? sigma : 0.0;
    diag->fast = 0;
  }
}
