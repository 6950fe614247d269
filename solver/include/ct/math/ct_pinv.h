// ct_pinv.h: pseudo-inverse of small dense Jacobians (ctu_ = pure math, no MuJoCo).
//
// Matrices are row-major, double precision. J is m x n (m task rows, n joints).
// The general path goes through a thin SVD  J = sum_i sigma_i u_i v_i^T  (i < k = min(m, n)),
// computed by one of two backends (ctu_pinv_def.svd):
//   CTU_SVD_JACOBI (default): one-sided Jacobi (Hestenes) rotations on the rows of J, in
//     round-robin order, written for the small matrices of this project; 2-3x faster than
//     LAPACK on a 6 x 7 Jacobian and accurate to working precision (see docs/solver.md);
//   CTU_SVD_LAPACK: LAPACKE_dgesvd_work, column-major on the row-major buffer of J read as
//     J^T (n x m), so that LAPACKE never transposes nor allocates; the workspace query is
//     done once in ctu_pinv_ws_init. It is the reference the tests compare the Jacobi path to.
// A single row uses a closed form (ctu_pinv_row).
//
// Damping rule (damped least squares near singularities, variable damping of
// Maciejewski 1988 / Chiaverini 1997):
//   singular values  sigma <= rank_tol * sigma_max  are treated as exactly zero (rank
//   deficiency: gain 0); the others get the inverse gain
//     g(sigma) = 1/sigma                         if sigma >= sigma0,
//     g(sigma) = sigma / (sigma^2 + lambda^2)    if sigma <  sigma0,
//   with  lambda^2 = lambda_max^2 * (1 - (sigma/sigma0)^2),  and  J+ = sum_i g(sigma_i) v_i u_i^T.
// g is continuous in sigma (lambda = 0 at sigma0) and equals 1/sigma above sigma0. Below it,
// g is bounded: by 1/sigma0 when lambda_max >= sigma0/sqrt(2) (the defaults: lambda_max =
// sigma0, where g = sigma/sigma0^2 is a straight ramp to 0), otherwise by
// 1/(2 lambda_max sqrt(1 - lambda_max^2/sigma0^2)). Only the directions whose singular value is
// below sigma0 are damped; the others are inverted exactly. lambda_max = 0 or sigma0 = 0
// gives the undamped (Moore-Penrose) pseudo-inverse, up to the rank tolerance.
#ifndef CT_PINV_H
#define CT_PINV_H

#include <stddef.h>
#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- definition
// SVD backend of the general path.
typedef enum ctu_svd_kind_ {
  CTU_SVD_JACOBI = 0,   // one-sided Jacobi, no LAPACK call (default, fastest on small J)
  CTU_SVD_LAPACK = 1    // LAPACKE_dgesvd_work (reference)
} ctu_svd_kind;

typedef struct ctu_pinv_def_ {
  double sigma0;      // damping threshold, units of J (m/rad for a position row); default 0.02
  double lambda_max;  // largest damping factor, units of J; default 0.02; 0 disables damping
  double rank_tol;    // relative rank tolerance (dimensionless, in [0,1)); default 1e-10
  int svd;            // ctu_svd_kind of the general path; default CTU_SVD_JACOBI
  int certified_fast; // ctu_solve only: 1 (default) tries the certified normal-equation path
                      // first (ct_solve.h), 0 always goes through the SVD
} ctu_pinv_def;

// Default definition (see the damping rule above).
ctu_pinv_def ctu_default_pinv_def(void);

// ---------------------------------------------------------------- diagnostics (data)
typedef struct ctu_pinv_diag_ {
  int rank;            // number of singular values kept (above rank_tol * sigma_max)
  int damped;          // number of kept singular values that were damped (below sigma0)
  double sigma_max;    // largest singular value
  double sigma_min;    // smallest kept singular value (0 if rank 0)
  int fast;            // 1 when ctu_solve's certified path was taken: then sigma_max and
                       // sigma_min are bounds (sigma_max <= sqrt(trace J J^T) reported,
                       // sigma_min >= the certified threshold reported), not exact values
} ctu_pinv_diag;

// ---------------------------------------------------------------- workspace
// Sized once for m <= m_max, n <= n_max; no allocation afterwards.
typedef struct ctu_pinv_ws_ {
  int m_max, n_max;
  int lwork;         // LAPACK work length (doubles), the largest optimum over all m, n sizes
  double* mem;       // one block owned by the workspace
  size_t mem_sz;     // number of doubles in mem
} ctu_pinv_ws;

// Allocate a workspace for m <= m_max rows and n <= n_max columns (both >= 1).
ct_status ctu_pinv_ws_init(ctu_pinv_ws* ws, int m_max, int n_max);

// Free a workspace (safe on a zeroed or already freed workspace).
void ctu_pinv_ws_free(ctu_pinv_ws* ws);

// ---------------------------------------------------------------- general path (SVD)
// Common to the three functions below: def NULL means the defaults; m, n >= 1;
// CT_ERR_SIZE if m > m_max or n > n_max, CT_ERR_NUMERIC on a non-finite input,
// CT_ERR_NOT_CONVERGED / CT_ERR_LAPACK if the SVD fails. On error the output is zero (P: the
// identity), i.e. what a zero Jacobian gives, and diag (if given) is zeroed.

// Jp (n x m) = damped pseudo-inverse of J (m x n). diag may be NULL.
ct_status ctu_pinv(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* Jp,
                   const double* J, int m, int n, ctu_pinv_diag* diag);

// y (n) = J+ v without forming J+ (v has m entries). diag may be NULL.
ct_status ctu_pinv_apply(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* y,
                         const double* J, const double* v, int m, int n, ctu_pinv_diag* diag);

// P (n x n) = I - J+ J, the projector on the null space of J (with the same damping,
// so that P is the exact complement of what ctu_pinv maps). P is exactly symmetric.
// diag may be NULL.
ct_status ctu_nullspace(ctu_pinv_ws* ws, const ctu_pinv_def* def, double* P,
                        const double* J, int m, int n, ctu_pinv_diag* diag);

// ---------------------------------------------------------------- single row (closed form)
// jp (n) = j+ of the single row j (n). Its SVD is sigma = |j|, u = 1, v = j/|j|, so
//   j+ = j^T g(|j|) / |j|   (= j^T / |j|^2 undamped; 0 for a zero row).
// Needs no workspace. def NULL means the defaults. diag may be NULL.
void ctu_pinv_row(const ctu_pinv_def* def, double* jp, const double* j, int n, ctu_pinv_diag* diag);

// Damped inverse gain g(sigma) of one singular value (the rule above); 0 for sigma <= 0 or
// sigma <= rank_tol * sigma_max. def NULL means the defaults.
double ctu_pinv_gain(const ctu_pinv_def* def, double sigma, double sigma_max);

#endif
