// ct_pchip.h: shape-preserving piecewise cubic Hermite interpolation (Fritsch-Carlson, as
// MATLAB's pchip), plain and periodic. Pure math (ctu_), caller-owned arrays, no allocation.
#ifndef CT_PCHIP_H
#define CT_PCHIP_H

#include "ct/base/ct_status.h"

#define CTU_PCHIP_MAX 64   // largest number of knots of one curve (after periodic repetition)

typedef struct ctu_pchip_ {
  int n;                   // number of knots
  double x[CTU_PCHIP_MAX]; // strictly increasing abscissae
  double y[CTU_PCHIP_MAX]; // values
  double s[CTU_PCHIP_MAX]; // slopes at the knots (computed by the init functions)
  int periodic;            // 1: evaluation wraps x into [x_first_period, x_first_period + 1)
} ctu_pchip;

// Curve through n knots (x strictly increasing, n >= 2). CT_ERR_ARG on bad input.
ct_status ctu_pchip_init(ctu_pchip* p, const double* x, const double* y, int n);

// Periodic curve of period 1 through n control points with phases in any order (may lie
// outside [0,1)): the points are repeated at x - 1, x and x + 1, sorted, duplicate abscissae
// (equal modulo 1 within 1e-12) dropped, then interpolated as ctu_pchip_init does.
ct_status ctu_pchip_init_periodic(ctu_pchip* p, const double* x, const double* y, int n);

// Value at x (periodic curves accept any x).
double ctu_pchip_eval(const ctu_pchip* p, double x);

// First derivative at x.
double ctu_pchip_deriv(const ctu_pchip* p, double x);

#endif
