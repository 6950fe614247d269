// ct_plantroot.c: the root offset of the plan (with its reach and clearance bounds), the swing
// clearance, and the coach that carries the offset (ct_plant.h, docs/contact.md). The plan's
// sampling and stance rule: ct_plant.c.
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct/kin/ct_kin.h"
#include "ct/math/ct_transition.h"
#include "ct/walk/ct_plant.h"
#include "ct_plant_int.h"

// ---------------------------------------------------------------- the root offset

// the reach of each planted leg (ct_plant.h): on a plant whose first sample a has the lowest
// point k0 at A (where the trainee holds the foot), o at most what keeps the hip within L of
// A, L the coach's own longest reach from the hip to that point over the plant
static double dist3(const double* a, const double* b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

static void reach_bound(const ct_plant_plan* p, const samples* s, double* o) {
  const ct_plant_def* d = &p->def;
  for (int f = 0; f < 2; f++) {
    int i = 0;
    while (i < s->n) {
      int a, b, k0;
      const double* A;
      double L = 0, g;
      if (ct_plant_weight(p, f, fmin(i * d->dt, p->duration)) <= 0) {
        i++;
        continue;
      }
      a = i;
      while (i < s->n && ct_plant_weight(p, f, fmin(i * d->dt, p->duration)) > 0) i++;
      b = i;   // the plant's samples: [a, b)
      k0 = s->lo[f][a];
      A = s->site[f] + 12 * a + 3 * k0;
      g = ct_plant_ground_at(d, A[0], A[1]);
      for (int j = a; j < b; j++) L = fmax(L, dist3(s->hip[f] + 3 * j, s->site[f] + 12 * j + 3 * k0));
      for (int j = a; j < b; j++) {
        const double* h = s->hip[f] + 3 * j;
        double dh2 = (h[0] - A[0]) * (h[0] - A[0]) + (h[1] - A[1]) * (h[1] - A[1]);
        // the hip at most L from A held on the ground (A's height is g once held)
        o[j] = fmin(o[j], g - h[2] + sqrt(fmax(L * L - dh2, 0.0)));
      }
    }
  }
}

// o(t) on the grid: min over the planted feet of o_i, linear across the gaps, bounded,
// smoothed and clamped (ct_plant.h)
void ct_plant_root_offset(ct_plant_plan* p, const samples* s) {
  const ct_plant_def* d = &p->def;
  double* o = p->offset;
  int n = s->n, last = -1, half = (int)floor(0.5 * d->root_smooth / d->dt + 0.5);
  double* tmp;
  for (int i = 0; i < n; i++) {
    double t = fmin(i * d->dt, p->duration), best = INFINITY;
    for (int f = 0; f < 2; f++) {
      double g, oi;
      if (ct_plant_weight(p, f, t) <= 0) continue;
      g = ct_plant_ground_at(d, s->x[f][i], s->y[f][i]);
      // the coach's lowest point of the planted foot onto its ground: float and penetration
      // (root_ground contact), or float only (the first release's rule, root_ground float)
      oi = d->root_ground == CT_ROOT_GROUND_CONTACT
               ? g - s->z[f][i]
               : (g - d->floor_z) - fmax(0.0, s->z[f][i] - d->floor_z);
      best = fmin(best, oi);
    }
    o[i] = best;
    if (isfinite(best)) {
      // fill the gap since the last planted sample: linear, or held before the
      // first
      for (int j = last + 1; j < i; j++)
        o[j] = last < 0 ? best : o[last] + (best - o[last]) * (j - last) / (double)(i - last);
      last = i;
    }
  }
  for (int j = last + 1; j < n; j++) o[j] = last < 0 ? 0.0 : o[last];
  reach_bound(p, s, o);
  // never lower the pelvis below the clearance of the lower foot (swing
  // included): the lowered coach keeps every foot at or above the ground it was
  // above (before smoothing)
  for (int i = 0; i < n; i++) {
    double bound = -INFINITY;
    for (int f = 0; f < 2; f++)
      bound = fmax(bound, ct_plant_ground_at(d, s->x[f][i], s->y[f][i]) - s->z[f][i]);
    o[i] = fmax(o[i], fmin(0.0, bound));
  }
  // centred moving average over 2 half + 1 samples (shrinking at the ends)
  if (half > 0 && (tmp = (double*)malloc((size_t)n * sizeof(double)))) {
    double sum = 0;
    int a = 0, b = -1;
    for (int i = 0; i < n; i++) {
      int lo = i - half < 0 ? 0 : i - half, hi = i + half >= n ? n - 1 : i + half;
      while (b < hi) sum += o[++b];
      while (a < lo) sum -= o[a++];
      tmp[i] = sum / (b - a + 1);
    }
    memcpy(o, tmp, (size_t)n * sizeof(double));
    free(tmp);
  }
  p->offset_min = INFINITY;
  p->offset_max = -INFINITY;
  for (int i = 0; i < n; i++) {
    o[i] = fmax(-d->root_max, fmin(d->root_max, o[i]));
    p->offset_min = fmin(p->offset_min, o[i]);
    p->offset_max = fmax(p->offset_max, o[i]);
  }
}

// the swing clearance on the grid (ct_plant.h): backwards from each touchdown, the running
// maximum of the ground under the coach's lowest point; then the rise from lift-off
void ct_plant_clearance_grid(ct_plant_plan* p, const samples* s) {
  const ct_plant_def* d = &p->def;
  for (int f = 0; f < 2; f++) {
    double* c = p->clear[f];
    double run = -INFINITY;
    int i;
    for (i = s->n - 1; i >= 0; i--) {
      double t = fmin(i * d->dt, p->duration), g = ct_plant_ground_at(d, s->x[f][i], s->y[f][i]);
      if (ct_plant_weight(p, f, t) > 0) {
        c[i] = NAN;
        run = g;   // the ground of the plant a swing lands in
        continue;
      }
      run = fmax(run, g);
      c[i] = run;
    }
    // the rise: from the ground at lift-off to the clearance over `ramp`
    for (i = 1; i < s->n; i++) {
      if (isnan(c[i]) || !isnan(c[i - 1])) continue;
      {
        double g0 = ct_plant_ground_at(d, s->x[f][i - 1], s->y[f][i - 1]), t0 = i * d->dt;
        for (int j = i; j < s->n && !isnan(c[j]); j++) {
          double u = d->ramp > 0 ? fmin(1.0, (j * d->dt - t0) / d->ramp) : 1.0;
          c[j] = g0 + (c[j] - g0) * ctu_transition_f(1.0, u);
        }
      }
    }
  }
}

double ct_plant_clearance(const ct_plant_plan* p, int side, double t) {
  double u, a, b;
  int i;
  if (!p || side < 0 || side > 1 || !p->clear[side] || p->nsamples < 1) return NAN;
  u = t / p->def.dt;
  if (!(u > 0)) return p->clear[side][0];
  i = (int)floor(u);
  if (i >= p->nsamples - 1) return p->clear[side][p->nsamples - 1];
  u -= i;
  a = p->clear[side][i];
  b = p->clear[side][i + 1];
  if (isnan(a) || isnan(b)) return NAN;
  return a + u * (b - a);
}

double ct_plant_offset(const ct_plant_plan* p, double t) {
  double u;
  int i;
  if (!p || !p->offset || p->nsamples < 1) return 0.0;
  u = t / p->def.dt;
  if (!(u > 0)) return p->offset[0];
  i = (int)floor(u);
  if (i >= p->nsamples - 1) return p->offset[p->nsamples - 1];
  u -= i;
  return p->offset[i] + u * (p->offset[i + 1] - p->offset[i]);
}

// ---------------------------------------------------------------- the coach with its root

static ct_status root_sample(const ct_coach* c, double t, mjtNum* qpos) {
  const ct_plant_root_coach* rc = (const ct_plant_root_coach*)c->ctx;
  ct_status s = ct_coach_sample(rc->base, t, qpos);
  if (s == CT_OK) qpos[rc->root_z] += ct_plant_offset(rc->plan, t);
  return s;
}

ct_status ct_plant_root_coach_init(ct_plant_root_coach* rc, const ct_coach* base,
                                   const ct_plant_plan* plan, const mjModel* m, char* err,
                                   int err_sz) {
  ct_walker_map map;
  ct_status s;
  memset(rc, 0, sizeof(*rc));
  if (!base || !plan || !m) return CT_ERR_ARG;
  if ((s = ct_walker_map_init(&map, m, err, err_sz)) != CT_OK) return s;
  rc->base = base;
  rc->plan = plan;
  rc->root_z = map.root_qadr + 2;
  rc->coach = *base;
  rc->coach.sample = root_sample;
  rc->coach.ctx = rc;
  return CT_OK;
}

void ct_plant_root_base(const ct_plant_root_coach* rc, const mjModel* m, const mjData* moved,
                        double t, mjData* out) {
  mju_copy(out->qpos, moved->qpos, m->nq);
  out->qpos[rc->root_z] -= ct_plant_offset(rc->plan, t);
  ct_kin_forward(m, out);
}
