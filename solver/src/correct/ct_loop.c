// ct_loop.c: the baseline "simple correction loop" of the paper's Fig. 1a (ct_loop.h).
#include "ct/correct/ct_loop.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

// ---------------------------------------------------------------- definition

ct_loop_def ct_default_loop_def(void) {
  ct_loop_def def;
  def.max_iter = 200;
  def.max_step = 0.005;
  def.gain = 0.1;
  def.pinv = ctu_default_pinv_def();
  return def;
}

// ---------------------------------------------------------------- workspace

ct_status ct_loop_ws_init(ct_loop_ws* ws, int nv) {
  ct_status st;
  if (!ws || nv <= 0) return CT_ERR_ARG;
  memset(ws, 0, sizeof(*ws));
  ws->nv = nv;
  st = ctu_solve_ws_init(&ws->solve, CT_LOOP_MAX_ROWS, CT_CHAIN_MAX_DOF);
  if (st != CT_OK) {
    ct_loop_ws_free(ws);
    return st;
  }
  ws->scratch = (mjtNum*)calloc((size_t)(3 * nv), sizeof(mjtNum));
  ws->jfull = (mjtNum*)calloc((size_t)(CT_LOOP_MAX_ROWS * nv), sizeof(mjtNum));
  ws->gap = (mjtNum*)calloc((size_t)nv, sizeof(mjtNum));
  ws->qvel = (mjtNum*)calloc((size_t)nv, sizeof(mjtNum));
  ws->J = (double*)calloc((size_t)(CT_LOOP_MAX_ROWS * CT_CHAIN_MAX_DOF), sizeof(double));
  ws->dx = (double*)calloc(CT_LOOP_MAX_ROWS, sizeof(double));
  ws->f = (double*)calloc(CT_LOOP_MAX_ROWS, sizeof(double));
  ws->dz = (double*)calloc(CT_CHAIN_MAX_DOF, sizeof(double));
  ws->dth = (double*)calloc(CT_CHAIN_MAX_DOF, sizeof(double));
  if (!ws->scratch || !ws->jfull || !ws->gap || !ws->qvel || !ws->J || !ws->dx || !ws->f ||
      !ws->dz || !ws->dth) {
    ct_loop_ws_free(ws);
    return CT_ERR_NOMEM;
  }
  return CT_OK;
}

void ct_loop_ws_free(ct_loop_ws* ws) {
  if (!ws) return;
  ctu_solve_ws_free(&ws->solve);
  free(ws->scratch);
  free(ws->jfull);
  free(ws->gap);
  free(ws->qvel);
  free(ws->J);
  free(ws->dx);
  free(ws->f);
  free(ws->dz);
  free(ws->dth);
  ws->scratch = ws->jfull = ws->gap = ws->qvel = NULL;
  ws->J = ws->dx = ws->f = ws->dz = ws->dth = NULL;
  ws->nv = 0;
}

// ---------------------------------------------------------------- strict rows

// strict evaluation of a row at value xt: f = 1 and dx = TI - xt when violated (the violated
// side of an equality's band), f = 0 and dx = 0 otherwise; *beyond = distance beyond TI (>= 0)
static void strict_row(const ct_con* con, double xt, double* dx, double* f, double* beyond) {
  ctu_ineq_def lo, hi;
  const ctu_ineq_def* viol = NULL;
  double b = 0.0;

  if (con->kind == CT_CON_EQ) {
    ctu_eq_sides(&con->eq, &lo, &hi);
    if (xt < lo.ti) b = lo.ti - xt;
    if (xt > hi.ti) b = xt - hi.ti;
    if (xt < lo.ti - lo.tol) viol = &lo;
    if (xt > hi.ti + hi.tol) viol = &hi;
  } else {
    int side = con->ineq.side < 0 ? -1 : 1;
    double s = side * (xt - con->ineq.ti);
    if (s < 0.0) b = -s;
    if (s < -con->ineq.tol) viol = &con->ineq;
  }
  *beyond = b;
  *f = viol ? 1.0 : 0.0;
  *dx = viol ? viol->ti - xt : 0.0;
}

// ---------------------------------------------------------------- the loop

ct_status ct_loop_correct(ct_loop_ws* ws, const ct_loop_def* def, const mjModel* m, mjData* d,
                          const mjtNum* qpos_coach, const ct_chain* chain, const ct_con* rows,
                          int nrows, ct_loop_result* res) {
  ct_status st;
  double xt, beyond;
  int i, k, nv, n, holds, active;

  if (!ws || !def || !m || !d || !qpos_coach || !chain || !res || nrows < 0 ||
      (nrows > 0 && !rows) || def->max_iter < 0 || !(def->max_step > 0.0))
    return CT_ERR_ARG;
  memset(res, 0, sizeof(*res));
  if (nrows > CT_LOOP_MAX_ROWS || chain->ndof < 0 || chain->ndof > CT_CHAIN_MAX_DOF ||
      m->nv != ws->nv)
    return CT_ERR_SIZE;
  nv = m->nv;
  n = chain->ndof;

  for (;;) {
    // evaluate every row on the current configuration
    ct_kin_forward(m, d);
    res->kinematics_evals++;
    holds = 1;
    res->violation = 0.0;
    for (i = 0; i < nrows; i++) {
      mjtNum* jrow = ws->jfull + i * nv;
      rows[i].measure.fn(rows[i].measure.ctx, m, d, &xt, jrow, ws->scratch);
      if (!isfinite(xt)) return CT_ERR_NUMERIC;
      strict_row(&rows[i], xt, &ws->dx[i], &ws->f[i], &beyond);
      if (beyond > res->violation) res->violation = beyond;
      if (ct_con_violated(&rows[i], xt)) holds = 0;
    }
    if (holds) {
      res->converged = 1;
      return CT_OK;
    }
    if (res->iterations >= def->max_iter || n == 0) return CT_ERR_NOT_CONVERGED;

    // main task: the violated rows only (the active set; a row that holds is left free),
    // each approached by at most max_step per iteration
    active = 0;
    for (i = 0; i < nrows; i++) {
      if (ws->f[i] <= 0.0) continue;
      ws->dx[active] = fmax(-def->max_step, fmin(def->max_step, ws->dx[i]));
      ws->f[active] = 1.0;
      for (k = 0; k < n; k++) ws->J[active * n + k] = ws->jfull[i * nv + chain->dof[k]];
      active++;
    }

    // secondary task: configuration tracking of the coach only (no coach kinematics)
    ct_qpos_diff(m, ws->gap, d->qpos, qpos_coach);
    for (k = 0; k < n; k++) ws->dz[k] = def->gain * ws->gap[chain->dof[k]];

    // solve and move the chain's dofs
    st = ctu_solve(&ws->solve, &def->pinv, ws->dth, ws->J, ws->dx, ws->f, ws->dz, active, n,
                  NULL);
    if (st != CT_OK) return st;
    memset(ws->qvel, 0, sizeof(mjtNum) * (size_t)nv);
    for (k = 0; k < n; k++) ws->qvel[chain->dof[k]] = ws->dth[k];
    ct_qpos_integrate(m, d->qpos, ws->qvel);
    res->iterations++;
  }
}
