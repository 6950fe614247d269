// ct_correct.c: one Coach-Trainee correction step of one chain (ct_correct.h).
#include "ct/correct/ct_correct.h"

#include <stdlib.h>
#include <string.h>

// ---------------------------------------------------------------- definition

ct_correct_def ct_default_correct_def(void) {
  ct_correct_def def;
  def.pinv = ctu_default_pinv_def();
  return def;
}

// ---------------------------------------------------------------- workspace

ct_status ct_correct_ws_init(ct_correct_ws* ws, int nv) {
  ct_status st;
  if (!ws || nv <= 0) return CT_ERR_ARG;
  memset(ws, 0, sizeof(*ws));
  ws->nv = nv;
  st = ctu_solve_ws_init(&ws->solve, CT_CORRECT_MAX_ROWS, CT_CHAIN_MAX_DOF);
  if (st != CT_OK) {
    ct_correct_ws_free(ws);
    return st;
  }
  ws->scratch = (mjtNum*)calloc((size_t)(3 * nv), sizeof(mjtNum));
  ws->jfull = (mjtNum*)calloc((size_t)(CT_CORRECT_MAX_ROWS * nv), sizeof(mjtNum));
  ws->J = (double*)calloc((size_t)(CT_CORRECT_MAX_ROWS * CT_CHAIN_MAX_DOF), sizeof(double));
  ws->dz = (double*)calloc(CT_CHAIN_MAX_DOF, sizeof(double));
  ws->dth = (double*)calloc(CT_CHAIN_MAX_DOF, sizeof(double));
  if (!ws->scratch || !ws->jfull || !ws->J || !ws->dz || !ws->dth) {
    ct_correct_ws_free(ws);
    return CT_ERR_NOMEM;
  }
  return CT_OK;
}

void ct_correct_ws_free(ct_correct_ws* ws) {
  if (!ws) return;
  ctu_solve_ws_free(&ws->solve);
  free(ws->scratch);
  free(ws->jfull);
  free(ws->J);
  free(ws->dz);
  free(ws->dth);
  ws->scratch = ws->jfull = NULL;
  ws->J = ws->dz = ws->dth = NULL;
  ws->nv = 0;
}

// ---------------------------------------------------------------- the step

ct_status ct_correct_chain(ct_correct_ws* ws, const ct_correct_def* def, const mjModel* m,
                           const mjData* coach, const mjData* trainee, const ct_chain* chain,
                           const ct_con* rows, int nrows, const double* f_override,
                           mjtNum* qvel, ct_correct_diag* diag) {
  return ct_correct_chain_priority(ws, def, m, coach, trainee, chain, rows, nrows, 0, f_override,
                                   qvel, diag);
}

ct_status ct_correct_chain_priority(ct_correct_ws* ws, const ct_correct_def* def,
                                    const mjModel* m, const mjData* coach, const mjData* trainee,
                                    const ct_chain* chain, const ct_con* rows, int nrows, int nsec,
                                    const double* f_override, mjtNum* qvel,
                                    ct_correct_diag* diag) {
  double dx[CT_CORRECT_MAX_ROWS], f[CT_CORRECT_MAX_ROWS], xc, xt, comp;
  ctu_transition tr;
  ct_status st;
  int i, k, v, nv, n;

  if (!ws || !def || !m || !coach || !trainee || !chain || !qvel || nrows < 0 || nsec < 0 ||
      nsec > nrows || (nrows > 0 && !rows))
    return CT_ERR_ARG;
  if (nrows > CT_CORRECT_MAX_ROWS || chain->ndof < 0 || chain->ndof > CT_CHAIN_MAX_DOF ||
      m->nv != ws->nv)
    return CT_ERR_SIZE;
  nv = m->nv;
  n = chain->ndof;
  if (diag) {
    memset(diag, 0, sizeof(*diag));
    diag->nrows = nrows;
  }
  if (nrows == 0 || n == 0) return CT_OK;

  for (i = 0; i < nrows; i++) {
    mjtNum* jrow = ws->jfull + i * nv;

    // the row on the coach (value) and on the trainee (value and full Jacobian row)
    rows[i].measure.fn(rows[i].measure.ctx, m, coach, &xc, NULL, ws->scratch);
    rows[i].measure.fn(rows[i].measure.ctx, m, trainee, &xt, jrow, ws->scratch);
    ct_con_eval(&rows[i], xc, xt, &tr);

    // motion of the dofs outside the chain (they follow dz): J_rest dz_rest
    comp = 0.0;
    for (v = 0; v < nv; v++)
      if (!ct_chain_has(chain, v)) comp += jrow[v] * qvel[v];
    dx[i] = tr.dx - comp;

    // transition value, possibly imposed by the caller
    f[i] = tr.f;
    if (f_override && f_override[i] >= 0.0) f[i] = f_override[i] > 1.0 ? 1.0 : f_override[i];

    // the chain's columns of the row
    for (k = 0; k < n; k++) ws->J[i * n + k] = jrow[chain->dof[k]];

    if (diag) {
      diag->xc[i] = xc;
      diag->xt[i] = xt;
      diag->tr[i] = tr;
      diag->f[i] = f[i];
      diag->dx_eff[i] = dx[i];
    }
  }

  // the general solution on the chain, with dz restricted to the chain
  for (k = 0; k < n; k++) ws->dz[k] = qvel[chain->dof[k]];
  st = ctu_solve_priority(&ws->solve, &def->pinv, ws->dth, ws->J, dx, f, ws->dz, nrows - nsec,
                          nsec, n, diag ? &diag->pinv : NULL);
  if (st != CT_OK) return st;  // the chain keeps dz
  for (k = 0; k < n; k++) qvel[chain->dof[k]] = ws->dth[k];
  return CT_OK;
}
