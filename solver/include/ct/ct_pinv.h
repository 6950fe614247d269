// ct_pinv.h: pseudo-inverse of small dense Jacobians (ctu_ = pure math, no MuJoCo).
//
// Matrices are row-major, double precision. J is m x n (m task rows, n joints).
// The general path uses LAPACKE's SVD (dgesvd); a single row uses a closed form.
//
// Damping rule (damped least squares near singularities, variable damping of
// Maciejewski 1988 / Chiaverini 1997):
//   singular values below  rank_tol * sigma_max  are treated as exactly zero (rank deficiency);
//   the others get  1/sigma                         if sigma >= sigma0,
//                   sigma / (sigma^2 + lambda^2)    if sigma <  sigma0,
//   with  lambda^2 = lambda_max^2 * (1 - (sigma/sigma0)^2).
// The inverse gain is therefore continuous in sigma, equals 1/sigma above sigma0, and is
// bounded by 1/(2 lambda_max) however close to singular J gets. Only the directions whose
// singular value is below sigma0 are damped; the others are inverted exactly.
#ifndef CT_PINV_H
#define CT_PINV_H

#include <stddef.h>
#include "ct/ct_status.h"

// ---------------------------------------------------------------- definition
typedef struct ctu_pinv_def_ {
  double sigma0;      // damping threshold, units of J (m/rad for a position row); default 0.02
  double lambda_max;  // largest damping factor, units of J; default 0.02; 0 disables damping
  double rank_tol;    // relative rank tolerance (dimensionless); default 1e-10
} ctu_pinv_def;

// Default definition (see the damping rule above).
ctu_pinv_def ctu_default_pinv_def(void);

// ---------------------------------------------------------------- diagnostics (data)
typedef struct ctu_pinv_diag_ {
  int rank;            // number of singular values kept (above rank_tol * sigma_max)
  int damped;          // number of kept singular values that were damped (below sigma0)
  double sigma_max;    // largest singular value
  double sigma_min;    // smallest kept singular value (0 if rank 0)
} ctu_pinv_diag;

// ---------------------------------------------------------------- workspace
// Sized once for m <= m_max, n <= n_max; no allocation afterwards.
typedef struct ctu_pinv_ws_ {
  int m_max, n_max;
  double* mem;       // one block owned by the workspace
  size_t mem_sz;     // number of doubles in mem
} ctu_pinv_ws;

// Allocate a workspace for m <= m_max rows and n <= n_max columns.
ct_status ctu_pinv_ws_init(ctu_pinv_ws* ws, int m_max, int n_max);

// Free a workspace (safe on a zeroed or already freed workspace).
void ctu_pinv_ws_free(ctu_pinv_ws* ws);

// ---------------------------------------------------------------- general path (SVD)
// Jp (n x m) = damped pseudo-inverse of J (m x n). diag may be NULL.
ct_status ctu_pinv(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* Jp,
                   const double* J, int m, int n, ctu_pinv_diag* diag);

// y (n) = J+ v without forming J+ (v has m entries). diag may be NULL.
ct_status ctu_pinv_apply(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* y,
                         const double* J, const double* v, int m, int n, ctu_pinv_diag* diag);

// P (n x n) = I - J+ J, the projector on the null space of J (with the same damping,
// so that P is the exact complement of what ctu_pinv maps). diag may be NULL.
ct_status ctu_nullspace(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* P,
                        const double* J, int m, int n, ctu_pinv_diag* diag);

// ---------------------------------------------------------------- single row (closed form)
// jp (n) = j+ of the single row j (n): j^T * g(|j|) with g the damped inverse gain of
// sigma = |j| squared (1/|j|^2 undamped). Needs no workspace. diag may be NULL.
void ctu_pinv_row(const ctu_pinv_def* def, double* jp, const double* j, int n, ctu_pinv_diag* diag);

// Damped inverse gain for one singular value sigma (the rule above); 0 for sigma <= 0.
double ctu_pinv_gain(const ctu_pinv_def* def, double sigma, double sigma_max);

#endif
