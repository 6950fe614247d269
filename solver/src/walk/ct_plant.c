// ct_plant.c: planted feet read off the coach, their weights, the root offset and the coach
// that carries it (ct_plant.h, docs/contact.md).
#include "ct/walk/ct_plant.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/kin/ct_kin.h"
#include "ct/math/ct_transition.h"
#include "ct/math/ct_sort.h"
#include "ct_plant_int.h"

const char* const ct_root_mode_names[] = {CT_ROOT_MODE_LIST(CT_ENUM_NAME) NULL};
const char* const ct_root_ground_names[] = {CT_ROOT_GROUND_LIST(CT_ENUM_NAME) NULL};

#define PLANT_ROW_(...) CT_OPT_ROW(ct_plant_def, __VA_ARGS__)
const ct_opt ct_plant_switch_options[] = {CT_PLANT_SWITCH_OPTIONS(PLANT_ROW_)};
const int ct_plant_switch_noptions = CT_OPT_COUNT(ct_plant_switch_options);
const ct_opt ct_plant_options[] = {CT_PLANT_OPTIONS(PLANT_ROW_)};
const int ct_plant_noptions = CT_OPT_COUNT(ct_plant_options);
#undef PLANT_ROW_

ct_plant_def ct_default_plant_def(void) {
  ct_plant_def d;
  memset(&d, 0, sizeof(d));
  d.dt = 0.005;
  d.floor_z = 0.0;
  d.ground = NULL;
  d.ground_ctx = NULL;
  ct_opt_defaults(ct_plant_switch_options, ct_plant_switch_noptions, &d);
  ct_opt_defaults(ct_plant_options, ct_plant_noptions, &d);
  return d;
}

ct_status ct_plant_check(const ct_plant_def* d, char* err, int err_sz) {
  const char* bad = NULL;
  char why[256];
  // every option in its type and range (the lists of ct_plant.h), then what joins two of them
  if (!ct_opt_check(ct_plant_switch_options, ct_plant_switch_noptions, d, "correction", why,
                    (int)sizeof(why)) ||
      !ct_opt_check(ct_plant_options, ct_plant_noptions, d, "correction.plant", why,
                    (int)sizeof(why))) {
    snprintf(err, (size_t)err_sz, "planting: invalid definition: %s", why);
    return CT_ERR_RANGE;
  }
  if (!(d->height_on >= 0 && d->height_off >= d->height_on && isfinite(d->height_off)))
    bad = "0 <= height_on <= height_off";
  else if (!(d->frac_on >= 0 && d->frac_off >= d->frac_on && d->frac_off <= 1))
    bad = "0 <= frac_on <= frac_off <= 1";
  else if (!(d->speed_on >= 0 && d->speed_off >= d->speed_on && isfinite(d->speed_off)))
    bad = "0 <= speed_on <= speed_off";
  else if (!(d->window > 0 && isfinite(d->window)))
    bad = "window > 0";
  else if (!(d->min_stance >= 0 && d->min_swing >= 0 && isfinite(d->min_stance) &&
             isfinite(d->min_swing)))
    bad = "min_stance >= 0, min_swing >= 0";
  else if (!(d->level_pct >= 0 && d->level_pct <= 100))
    bad = "0 <= level_pct <= 100";
  else if (!(d->flat_on >= 0 && d->flat_off >= d->flat_on && d->flat_off <= 90))
    bad = "0 <= flat_on <= flat_off <= 90";
  else if (!(d->ramp >= 0 && isfinite(d->ramp)))
    bad = "ramp >= 0";
  else if (!(d->pull_speed > 0 && isfinite(d->pull_speed)))
    bad = "pull_speed > 0";
  else if (!(d->dt > 0 && d->dt <= 0.1))
    bad = "0 < dt <= 0.1";
  else if ((int)d->root < 0 || d->root > CT_ROOT_FOLLOW)
    bad = "root is fixed or follow";
  else if ((int)d->root_ground < 0 || d->root_ground > CT_ROOT_GROUND_CONTACT)
    bad = "root_ground is float or contact";
  else if (!(d->root_smooth >= 0 && isfinite(d->root_smooth) && d->root_max >= 0 &&
             isfinite(d->root_max)))
    bad = "root_smooth >= 0, root_max >= 0";
  else if (!isfinite(d->floor_z))
    bad = "a finite floor_z";
  if (!bad) return CT_OK;
  snprintf(err, (size_t)err_sz, "planting: invalid definition (needs %s)", bad);
  return CT_ERR_RANGE;
}

// ---------------------------------------------------------------- sampling the coach

// the samples (ct_plant_int.h), allocated once before the run
static void samples_free(samples* s) {
  for (int f = 0; f < 2; f++) {
    free(s->z[f]);
    free(s->v[f]);
    free(s->x[f]);
    free(s->y[f]);
    free(s->zmin[f]);
    free(s->zmax[f]);
    free(s->vmin[f]);
    free(s->vmax[f]);
    free(s->pitch[f]);
    free(s->hip[f]);
    free(s->site[f]);
    free(s->lo[f]);
  }
  free(s->scratch);
}

static ct_status samples_alloc(samples* s, int n, int w) {
  memset(s, 0, sizeof(*s));
  s->n = n;
  if (!(s->scratch = (double*)calloc((size_t)(2 * w + 1), sizeof(double)))) return CT_ERR_NOMEM;
  for (int f = 0; f < 2; f++) {
    s->z[f] = (double*)calloc((size_t)n, sizeof(double));
    s->v[f] = (double*)calloc((size_t)n, sizeof(double));
    s->x[f] = (double*)calloc((size_t)n, sizeof(double));
    s->y[f] = (double*)calloc((size_t)n, sizeof(double));
    s->zmin[f] = (double*)calloc((size_t)n, sizeof(double));
    s->zmax[f] = (double*)calloc((size_t)n, sizeof(double));
    s->vmin[f] = (double*)calloc((size_t)n, sizeof(double));
    s->vmax[f] = (double*)calloc((size_t)n, sizeof(double));
    s->pitch[f] = (double*)calloc((size_t)n, sizeof(double));
    s->hip[f] = (double*)calloc((size_t)(3 * n), sizeof(double));
    s->site[f] = (double*)calloc((size_t)(12 * n), sizeof(double));
    s->lo[f] = (int*)calloc((size_t)n, sizeof(int));
    if (!s->pitch[f] || !s->hip[f] || !s->site[f] || !s->lo[f] || !s->z[f] || !s->v[f] || !s->x[f] || !s->y[f] || !s->zmin[f] || !s->zmax[f] ||
        !s->vmin[f] || !s->vmax[f])
      return CT_ERR_NOMEM;
  }
  return CT_OK;
}

// the four points of both feet at time t (sites[side][k][3])
static ct_status sites_at(const ct_coach* coach, const mjModel* m, mjData* d,
                          const ct_walker_map* map, double t, double pos[2][4][3]) {
  ct_status s = ct_coach_sample(coach, t, d->qpos);
  if (s != CT_OK) return s;
  mj_kinematics(m, d);
  for (int f = 0; f < 2; f++)
    for (int k = 0; k < 4; k++) mju_copy3(pos[f][k], d->site_xpos + 3 * map->site[f][k]);
  return CT_OK;
}

// z, v, x, y of every sample; the speed of the lowest point by a central difference of the
// same point over +-dt/2
static ct_status sample_coach(samples* s, const ct_plant_def* def, const ct_coach* coach,
                              const mjModel* m, mjData* d, const ct_walker_map* map,
                              double duration) {
  double p[2][4][3], pa[2][4][3], pb[2][4][3], h = 0.5 * def->dt;
  ct_status st;
  for (int i = 0; i < s->n; i++) {
    double t = fmin(i * def->dt, duration);
    double ta = fmax(t - h, 0.0), tb = fmin(t + h, duration);
    if ((st = sites_at(coach, m, d, map, t, p)) != CT_OK ||
        (st = sites_at(coach, m, d, map, ta, pa)) != CT_OK ||
        (st = sites_at(coach, m, d, map, tb, pb)) != CT_OK)
      return st;
    // sites_at left d at t + h: the hips of t again
    if ((st = sites_at(coach, m, d, map, t, p)) != CT_OK) return st;
    for (int f = 0; f < 2; f++) {
      int lo = 0;
      mju_copy3(s->hip[f] + 3 * i, d->xpos + 3 * map->thigh_body[f]);
      for (int k = 1; k < 4; k++)
        if (p[f][k][2] < p[f][lo][2]) lo = k;
      s->z[f][i] = p[f][lo][2];
      s->lo[f][i] = lo;
      for (int k = 0; k < 4; k++) mju_copy3(s->site[f] + 12 * i + 3 * k, p[f][k]);
      s->x[f][i] = p[f][lo][0];
      s->y[f][i] = p[f][lo][1];
      s->pitch[f][i] = atan2(p[f][1][2] - p[f][0][2], hypot(p[f][1][0] - p[f][0][0],
                                                            p[f][1][1] - p[f][0][1])) *
                       180.0 / CT_PI;
      s->v[f][i] = tb > ta
                       ? hypot(pb[f][lo][0] - pa[f][lo][0], pb[f][lo][1] - pa[f][lo][1]) / (tb - ta)
                       : 0.0;
    }
  }
  return CT_OK;
}

// zmin (the level_pct percentile of z), zmax, vmin, vmax over [i - w, i + w] samples (a
// sliding window, O(n w log w): w is a few hundred samples, once before the run)
static void local_ground(samples* s, int w, double pct) {
  for (int f = 0; f < 2; f++)
    for (int i = 0; i < s->n; i++) {
      int a = i - w < 0 ? 0 : i - w, b = i + w >= s->n ? s->n - 1 : i + w;
      double lo = s->z[f][a], hi = lo, vlo = s->v[f][a], vhi = vlo;
      for (int j = a + 1; j <= b; j++) {
        lo = fmin(lo, s->z[f][j]);
        hi = fmax(hi, s->z[f][j]);
        vlo = fmin(vlo, s->v[f][j]);
        vhi = fmax(vhi, s->v[f][j]);
      }
      if (pct > 0) {
        // the percentile by linear interpolation between the order statistics
        int m = b - a + 1;
        double r = pct / 100.0 * (m - 1), u;
        int k = (int)floor(r);
        memcpy(s->scratch, s->z[f] + a, (size_t)m * sizeof(double));
        ctu_sort(s->scratch, m);
        u = r - k;
        lo = k + 1 < m ? s->scratch[k] + u * (s->scratch[k + 1] - s->scratch[k]) : s->scratch[k];
      }
      s->zmin[f][i] = lo;
      s->zmax[f][i] = hi;
      s->vmin[f][i] = vlo;
      s->vmax[f][i] = vhi;
    }
}

// ---------------------------------------------------------------- the stance rule

static void add_plant(ct_plant_plan* p, int f, double a, double b) {
  if (p->n[f] >= CT_PLANT_MAX) {
    p->dropped[f]++;
    return;
  }
  p->on[f][p->n[f]] = a;
  p->off[f][p->n[f]] = b;
  p->n[f]++;
}

// the hysteresis rule on the samples, then the merge of short swings and the drop of short
// plants
static void stance_rule(ct_plant_plan* p, const samples* s) {
  const ct_plant_def* d = &p->def;
  for (int f = 0; f < 2; f++) {
    int planted = 0, n = 0;
    double a = 0, on[CT_PLANT_MAX], off[CT_PLANT_MAX];
    int dropped = 0;
    for (int i = 0; i < s->n; i++) {
      double t = fmin(i * d->dt, p->duration), rel = s->z[f][i] - s->zmin[f][i];
      double step = s->zmax[f][i] - s->zmin[f][i], vrel = s->v[f][i] - s->vmin[f][i];
      double vspan = s->vmax[f][i] - s->vmin[f][i];
      if (!planted && rel <= d->height_on + d->frac_on * step &&
          vrel <= d->speed_on + d->vfrac_on * vspan) {
        planted = 1;
        a = t;
      } else if (planted && (rel > d->height_off + d->frac_off * step ||
                             vrel > d->speed_off + d->vfrac_off * vspan)) {
        planted = 0;
        if (n < CT_PLANT_MAX) {
          on[n] = a;
          off[n++] = t;
        } else {
          dropped++;
        }
      }
    }
    if (planted) {
      if (n < CT_PLANT_MAX) {
        on[n] = a;
        off[n++] = p->duration;
      } else {
        dropped++;
      }
    }
    p->n[f] = 0;
    p->dropped[f] = dropped;
    for (int k = 0; k < n; k++) {
      // merge a plant into the previous one across a short swing
      if (p->n[f] > 0 && on[k] - p->off[f][p->n[f] - 1] < d->min_swing) {
        p->off[f][p->n[f] - 1] = off[k];
        continue;
      }
      add_plant(p, f, on[k], off[k]);
    }
    // drop the short ones (keeping the order)
    n = 0;
    for (int k = 0; k < p->n[f]; k++)
      if (p->off[f][k] - p->on[f][k] >= d->min_stance) {
        p->on[f][n] = p->on[f][k];
        p->off[f][n++] = p->off[f][k];
      }
    p->n[f] = n;
  }
}

// the flat intervals: inside each plant, the sole within flat_on deg of level from a sample,
// until above flat_off deg (hysteresis); shorter than min_stance dropped
static void add_flat(ct_plant_plan* p, int f, double a, double b) {
  if (b - a >= p->def.min_stance && p->nflat[f] < CT_PLANT_MAX) {
    p->flat_a[f][p->nflat[f]] = a;
    p->flat_b[f][p->nflat[f]++] = b;
  }
}

static void flat_rule(ct_plant_plan* p, const samples* s) {
  const ct_plant_def* d = &p->def;
  for (int f = 0; f < 2; f++) {
    int k = 0, flat = 0, pk = 0;
    double a = 0;
    p->nflat[f] = 0;
    for (int i = 0; i < s->n; i++) {
      double t = fmin(i * d->dt, p->duration), pa = fabs(s->pitch[f][i]);
      int in;
      while (k < p->n[f] && p->off[f][k] < t) k++;
      in = k < p->n[f] && t >= p->on[f][k];
      if (flat && (!in || k != pk || pa > d->flat_off)) {
        // the plant ended (the interval ends with it) or the sole pitched
        add_flat(p, f, a, in && k == pk ? t : p->off[f][pk]);
        flat = 0;
      }
      if (!flat && in && pa <= d->flat_on) {
        flat = 1;
        a = t;
        pk = k;
      }
    }
    if (flat) add_flat(p, f, a, fmin(p->duration, p->off[f][pk]));
  }
}

// the fraction of the planned span each foot is planted (w > 0)
static void planted_fraction(ct_plant_plan* p) {
  for (int f = 0; f < 2; f++) {
    double sum = 0;
    for (int k = 0; k < p->n[f]; k++) sum += p->off[f][k] - p->on[f][k];
    p->planted_fraction[f] = p->duration > 0 ? sum / p->duration : 0.0;
    sum = 0;
    for (int k = 0; k < p->nflat[f]; k++) sum += p->flat_b[f][k] - p->flat_a[f][k];
    p->flat_fraction[f] = p->duration > 0 ? sum / p->duration : 0.0;
  }
}

ct_status ct_plant_plan_build(ct_plant_plan* p, const ct_plant_def* def, const ct_coach* coach,
                              const mjModel* m, double duration, char* err, int err_sz) {
  ct_walker_map map;
  samples s;
  mjData* d = NULL;
  ct_status st;
  memset(p, 0, sizeof(*p));
  memset(&s, 0, sizeof(s));
  if (!def || !coach || !m) return CT_ERR_ARG;
  if ((st = ct_plant_check(def, err, err_sz)) != CT_OK) return st;
  if (!(duration > 0) || !isfinite(duration)) {
    snprintf(err, (size_t)err_sz, "planting: the duration must be positive (got %g s)", duration);
    return CT_ERR_RANGE;
  }
  if ((st = ct_walker_map_init(&map, m, err, err_sz)) != CT_OK) return st;
  p->def = *def;
  p->duration = duration;
  p->nsamples = (int)ceil(duration / def->dt - 1e-9) + 1;
  p->offset = (double*)calloc((size_t)p->nsamples, sizeof(double));
  if (def->clearance)
    for (int f = 0; f < 2; f++) p->clear[f] = (double*)calloc((size_t)p->nsamples, sizeof(double));
  if (!p->offset || (def->clearance && (!p->clear[0] || !p->clear[1])) ||
      samples_alloc(&s, p->nsamples, (int)ceil(def->window / def->dt)) != CT_OK || !(d = mj_makeData(m))) {
    snprintf(err, (size_t)err_sz, "planting: out of memory for %d samples", p->nsamples);
    st = CT_ERR_NOMEM;
    goto end;
  }
  if ((st = sample_coach(&s, def, coach, m, d, &map, duration)) != CT_OK) {
    snprintf(err, (size_t)err_sz, "planting: the coach failed (%s)", ct_strerror(st));
    goto end;
  }
  local_ground(&s, (int)ceil(def->window / def->dt), def->level_pct);
  stance_rule(p, &s);
  flat_rule(p, &s);
  planted_fraction(p);
  if (def->clearance) ct_plant_clearance_grid(p, &s);
  if (def->root == CT_ROOT_FOLLOW) {
    ct_plant_root_offset(p, &s);
  } else {
    p->offset_min = p->offset_max = 0.0;
  }
end:
  if (d) mj_deleteData(d);
  samples_free(&s);
  if (st != CT_OK) ct_plant_plan_free(p);
  return st;
}

void ct_plant_plan_free(ct_plant_plan* p) {
  if (!p) return;
  free(p->offset);
  p->offset = NULL;
  for (int f = 0; f < 2; f++) {
    free(p->clear[f]);
    p->clear[f] = NULL;
  }
  p->nsamples = 0;
}
