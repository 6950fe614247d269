// ct_glass.c: the glass's tilt measures and the coach's arm motion (paper section 3.3;
// ct_glass.h, docs/glass.md).
#include "ct/glass/ct_glass.h"

#include <math.h>
#include <stdio.h>

#define DEG (mjPI / 180.0)

// ---------------------------------------------------------------- the tilt measures

void ct_glass_angles(double alpha[2], const double n[3]) {
  alpha[0] = atan2(-n[1], n[2]);
  alpha[1] = atan2(n[0], n[2]);
}

void ct_glass_angles_grad(double grad[6], const double n[3]) {
  // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
  double s1 = n[1] * n[1] + n[2] * n[2], s2 = n[0] * n[0] + n[2] * n[2];
  grad[0] = 0;
  grad[1] = -n[2] / s1;
  grad[2] = n[1] / s1;
  grad[3] = n[2] / s2;
  grad[4] = 0;
  grad[5] = -n[0] / s2;
}

void ct_glass_axis(const mjData* d, int site, double n[3]) {
  const mjtNum* R = d->site_xmat + 9 * site;
  n[0] = R[2];
  n[1] = R[5];
  n[2] = R[8];
}

static void glass_tilt_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                          mjtNum* jac_full, mjtNum* scratch) {
  const ct_glass_tilt* gt = (const ct_glass_tilt*)ctx;
  double n[3], alpha[2], grad[6];
  ct_glass_axis(d, gt->site, n);
  ct_glass_angles(alpha, n);
  *value = alpha[gt->angle];
  if (!jac_full) return;
  // rotational Jacobian of the site (3 x nv), then dn = omega x n per dof
  mj_jacSite(m, d, NULL, scratch, gt->site);
  ct_glass_angles_grad(grad, n);
  {
    const double* g = grad + 3 * gt->angle;
    int nv = m->nv;
    for (int v = 0; v < nv; v++) {
      double w0 = scratch[v], w1 = scratch[nv + v], w2 = scratch[2 * nv + v];
      double dn0 = w1 * n[2] - w2 * n[1];
      double dn1 = w2 * n[0] - w0 * n[2];
      double dn2 = w0 * n[1] - w1 * n[0];
      jac_full[v] = g[0] * dn0 + g[1] * dn1 + g[2] * dn2;
    }
  }
}

ct_measure ct_measure_glass_tilt(const ct_glass_tilt* gt) {
  ct_measure me;
  me.fn = glass_tilt_fn;
  me.ctx = gt;
  return me;
}

// ---------------------------------------------------------------- the coach

ct_glass_coach_def ct_default_glass_coach_def(void) {
  ct_glass_coach_def d;
  d.period = 4.0;
  d.scale = 1.0;
  return d;
}

// amplitudes (deg) and phases (rad) of harmonics 1..3 per joint: a reach, a turn of the
// forearm and a wave of the wrist superposed, all in one period
static const double coach_amp_deg[CT_GLASS_NJOINT][3] = {
    {30, 10, 0}, {12, 0, 5}, {35, 10, 0}, {40, 0, 10}, {12, 6, 0}, {20, 0, 8}, {30, 10, 0}};
static const double coach_phase[CT_GLASS_NJOINT][3] = {
    {0.0, 1.0, 0}, {0.5, 0, 2.0}, {1.2, 0.3, 0}, {3.4, 0, 1.5},
    {2.0, 0.7, 0}, {0.9, 0, 0.2}, {1.7, 2.5, 0}};

static ct_status glass_coach_sample(const ct_coach* coach, double t, mjtNum* qpos) {
  const ct_glass_coach* gc = (const ct_glass_coach*)coach->ctx;
  double w = 2 * mjPI / gc->def.period;
  for (int i = 0; i < gc->nq; i++) qpos[i] = 0;
  for (int j = 0; j < CT_GLASS_NJOINT; j++) {
    double q = 0;
    for (int k = 0; k < 3; k++)
      q += coach_amp_deg[j][k] * DEG *
           (sin(w * (k + 1) * t + coach_phase[j][k]) - sin(coach_phase[j][k]));
    qpos[gc->map.qadr[j]] = gc->def.scale * q;
  }
  return CT_OK;
}

ct_status ct_glass_coach_init(ct_glass_coach* gc, const ct_glass_coach_def* def,
                              const mjModel* m, char* err, int err_sz) {
  ct_status s;
  if (!gc || !def || !m) return CT_ERR_ARG;
  if (!(def->period > 0) || !isfinite(def->period) || !(def->scale >= 0) ||
      !isfinite(def->scale)) {
    snprintf(err, (size_t)err_sz, "glass coach: period must be > 0 and scale >= 0");
    return CT_ERR_RANGE;
  }
  if ((s = ct_glass_map_init(&gc->map, m, err, err_sz)) != CT_OK) return s;
  gc->def = *def;
  gc->nq = m->nq;
  gc->coach.name = "glass-arm";
  gc->coach.model = m;
  gc->coach.sample = glass_coach_sample;
  gc->coach.ctx = gc;
  gc->coach.duration = INFINITY;
  return CT_OK;
}
