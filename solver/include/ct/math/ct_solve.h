// ct_solve.h: the Coach-Trainee general solution (paper sections 3 and 4).
//
//   dtheta = J+ (F dx + (I - F) J dz) + (I - J+ J) dz
//
// J (m x n, row-major) the main-task Jacobian, dx (m) the nominal task, F = diag(f) (m) the
// transition values in [0,1], dz (n) the secondary task. Since
//   F dx + (I - F) J dz - J dz = F (dx - J dz),
// it is computed as  dtheta = dz + J+ F (dx - J dz)  (one pseudo-inverse application, neither
// J+ nor the projector is formed). The identity holds for any J+ (damped too), so F = 0 gives
// dtheta = dz exactly.
// Scalar form (m = 1):  dtheta = f J+ dx + (I - f J+ J) dz = dz + f j+ (dx - j . dz).
#ifndef CT_SOLVE_H
#define CT_SOLVE_H

#include "ct/math/ct_pinv.h"

// ---------------------------------------------------------------- workspace
typedef struct ctu_solve_ws_ {
  int m_max, n_max;
  ctu_pinv_ws pinv;   // SVD workspace
  double* r;          // (m_max) scratch: F (dx - J dz)
  double* y;          // (n_max) scratch: J+ r
  double* A;          // (2 m_max^2) scratch: J J^T and its Cholesky factor
  double* P;          // (n_max^2) scratch of ctu_solve_priority: the primary's null space
  double* JP;         // (m_max n_max) scratch: the secondary rows projected on it
  double* r2;         // (m_max) scratch: the secondary task
  double* t;          // (n_max) scratch: its correction
} ctu_solve_ws;

// Allocate a workspace for up to m_max rows and n_max joints.
ct_status ctu_solve_ws_init(ctu_solve_ws* ws, int m_max, int n_max);

// Free a workspace (safe on a zeroed or already freed workspace).
void ctu_solve_ws_free(ctu_solve_ws* ws);

// ---------------------------------------------------------------- solutions
// General solution for m rows. m = 1 is dispatched to the closed form and does not touch ws
// (which may then be NULL); m = 0 gives dtheta = dz. def NULL means the defaults. diag may be
// NULL. f values are clamped to [0,1]. On any error dtheta = dz (a non-finite entry of dz
// becomes 0 there): CT_ERR_NUMERIC for a non-finite input or result, CT_ERR_SIZE for m > m_max
// or n > n_max (m >= 2), CT_ERR_ARG for a NULL pointer or n < 1.
ct_status ctu_solve(ctu_solve_ws* ws, const ctu_pinv_def* def, double* dtheta,
                   const double* J, const double* dx, const double* f, const double* dz,
                   int m, int n, ctu_pinv_diag* diag);

// Two priority levels (beyond the paper; task priority as in Nakamura, Hanafusa and Yoshikawa
// 1987): rows 0..m-1 of J, dx, f are the primary level, rows m..m+m2-1 the secondary one.
//   dtheta1 = dz + J1+ F1 (dx1 - J1 dz)                      (the general solution, level 1)
//   r2      = F2 (dx2 - J2 dz) + J2 (dz - dtheta1)           (what level 2 asks beyond it)
//   t       = (J2 P1)+ r2,   P1 = I - J1+ J1                   (ctu_nullspace, same damping)
//   dtheta  = dtheta1 + min(1, |dtheta1 - dz| / |t|) t
// Level 2 is met as far as level 1 leaves the freedom to, and never disturbs it; and it never
// moves the chain more than level 1's own correction does (the scale: a large level-1
// correction, a point deep in the ground, made with none of the motion level 2 forbids would
// need joint motions far beyond what a first-order step may take; measured in
// docs/contact.md). Entries of
// J2 P1 below 1e-12 of |J2| (Frobenius) are rounding of rows level 1 already spans: cleared. F = 0 on
// every row gives dtheta = dz (r2 = 0). m2 = 0 is ctu_solve. Needs m + m2 <= m_max. On an
// error of level 2 dtheta is dtheta1 and its status is returned.
ct_status ctu_solve_priority(ctu_solve_ws* ws, const ctu_pinv_def* def, double* dtheta,
                             const double* J, const double* dx, const double* f,
                             const double* dz, int m, int m2, int n, ctu_pinv_diag* diag);

// Scalar solution (one row j of n entries), closed form, no workspace. diag may be NULL.
// Same conventions as ct_solve.
ct_status ctu_solve_scalar(const ctu_pinv_def* def, double* dtheta, const double* j,
                          double dx, double f, const double* dz, int n, ctu_pinv_diag* diag);

#endif
