// ct_walkmetrics.c: MuJoCo's validation of a frame, the metrics of the output frames, the
// artifact measures of the step trace, the cost entries, and the field list's table
// (ct_walkmetrics.h, docs/metrics.md). The events come from ct_gaitevents.
#include "ct/walk/ct_walkmetrics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/walk/ct_gaitevents.h"

#define INFO_(group, type, field, key, label, unit) {#key, label, unit},
const ct_walk_metric_info ct_walk_metric_table[CT_WALK_NMETRICS] = {
    CT_WALK_METRIC_LIST(INFO_)};
#undef INFO_

#define METRICS_ROW_(...) CT_OPT_ROW(ct_metrics_def, __VA_ARGS__)
const ct_opt ct_metrics_options[] = {CT_METRICS_OPTIONS(METRICS_ROW_)};
const int ct_metrics_noptions = CT_OPT_COUNT(ct_metrics_options);
#undef METRICS_ROW_

ct_metrics_def ct_default_metrics_def(void) {
  ct_metrics_def d;
  memset(&d, 0, sizeof(d));
  d.margin = 0.05;
  ct_opt_defaults(ct_metrics_options, ct_metrics_noptions, &d);
  return d;
}

// ---------------------------------------------------------------- per-frame validation

// the sole geom of a contact (the other geom is the floor or the terrain), or -1
static int contact_side(const ct_walker_map* map, const mjContact* c, int* terrain) {
  *terrain = map->terrain_geom >= 0 &&
             (c->geom1 == map->terrain_geom || c->geom2 == map->terrain_geom);
  for (int side = 0; side < 2; side++)
    if (c->geom1 == map->foot_geom[side] || c->geom1 == map->toes_geom[side] ||
        c->geom2 == map->foot_geom[side] || c->geom2 == map->toes_geom[side])
      return side;
  return -1;
}

// mj_collision with each foot's two geoms lowered by shift[side] (0: in place): the deepest
// terrain contact of each foot into dist[side] (1 when none)
static void lowered_collision(const mjModel* m, mjData* d, const ct_walker_map* map,
                              const double shift[2], double dist[2]) {
  for (int side = 0; side < 2; side++) {
    d->geom_xpos[3 * map->foot_geom[side] + 2] -= shift[side];
    d->geom_xpos[3 * map->toes_geom[side] + 2] -= shift[side];
  }
  mj_collision(m, d);
  dist[0] = dist[1] = 1;
  for (int i = 0; i < d->ncon; i++) {
    int on_terrain, side = contact_side(map, &d->contact[i], &on_terrain);
    if (side >= 0 && on_terrain) dist[side] = fmin(dist[side], d->contact[i].dist);
  }
  for (int side = 0; side < 2; side++) {
    d->geom_xpos[3 * map->foot_geom[side] + 2] += shift[side];
    d->geom_xpos[3 * map->toes_geom[side] + 2] += shift[side];
  }
}

// the terrain's Float of each foot not touching it: the smallest downward shift of the foot
// at which MuJoCo's collision (margin 0) finds a contact with the terrain, found by shifting
// by the margin and then by the depth it reports, bracketed (docs/terrain.md); the margin
// when even that shift touches nothing
static void terrain_float(const mjModel* m, mjData* d, const ct_walker_map* map, double margin,
                          const double pen[2], double out[2]) {
  double lo[2] = {0, 0}, hi[2], shift[2], dist[2];
  int done[2];
  for (int side = 0; side < 2; side++) {
    done[side] = pen[side] <= 0;   // touching or through it: the pass in place measured it
    out[side] = done[side] ? pen[side] : margin;
    shift[side] = done[side] ? 0 : margin;
    hi[side] = margin;
  }
  for (int it = 0; it < 6 && !(done[0] && done[1]); it++) {
    lowered_collision(m, d, map, shift, dist);
    for (int side = 0; side < 2; side++) {
      double next;
      if (done[side]) continue;
      if (dist[side] <= 0) {
        hi[side] = shift[side];
        out[side] = shift[side] + dist[side];   // the shift less the depth
        if (dist[side] > -1e-7 || it == 5) done[side] = 1;
        next = out[side];
      } else if (it == 0) {
        done[side] = 1;                          // nothing within the margin
        continue;
      } else {
        lo[side] = shift[side];
        next = 0.5 * (lo[side] + hi[side]);
        out[side] = next;
      }
      if (!(next > lo[side] && next < hi[side])) next = 0.5 * (lo[side] + hi[side]);
      shift[side] = next;
    }
    for (int side = 0; side < 2; side++)
      if (done[side]) shift[side] = 0;
  }
}

void ct_walk_validate(const mjModel* m, mjData* d, const ct_walker_map* map,
                      const ct_terrain* terrain, double margin, int body, ct_walk_frame* fr) {
  double pen[2] = {1, 1};
  // the soles' contacts: with the floor (within the margin) and with the terrain (margin 0)
  mj_collision(m, d);
  for (int side = 0; side < 2; side++) fr->geo[body][side] = margin;
  for (int i = 0; i < d->ncon; i++) {
    const mjContact* c = &d->contact[i];
    int on_terrain, side = contact_side(map, c, &on_terrain);
    if (side < 0) continue;
    if (c->dist < fr->geo[body][side]) fr->geo[body][side] = c->dist;
    if (on_terrain) pen[side] = fmin(pen[side], c->dist);
  }
  // the terrain's Float, then the contacts in place again
  if (!ct_terrain_is_flat(terrain) && map->terrain_geom >= 0) {
    double tf[2];
    terrain_float(m, d, map, margin, pen, tf);
    for (int side = 0; side < 2; side++) fr->geo[body][side] = fmin(fr->geo[body][side], tf[side]);
    mj_collision(m, d);
  }
  // the four points (on a terrain: their heights above it, from floor_z)
  for (int side = 0; side < 2; side++)
    for (int k = 0; k < 4; k++) {
      const mjtNum* p = d->site_xpos + 3 * map->site[side][k];
      fr->pz[body][side][k] = p[2];
      if (!ct_terrain_is_flat(terrain))
        fr->pz[body][side][k] = p[2] - ct_terrain_height(terrain, p[0], p[1], NULL) +
                                terrain->floor_z;
      fr->pxy[body][side][k][0] = p[0];
      fr->pxy[body][side][k][1] = p[1];
    }
}

int ct_walk_limit_violations(const mjModel* m, const mjData* d) {
  int n = 0;
  for (int j = 0; j < m->njnt; j++) {
    int t = m->jnt_type[j];
    double q;
    if (!m->jnt_limited[j] || (t != mjJNT_HINGE && t != mjJNT_SLIDE)) continue;
    q = d->qpos[m->jnt_qposadr[j]];
    if (q < m->jnt_range[2 * j] - 1e-9 || q > m->jnt_range[2 * j + 1] + 1e-9) n++;
  }
  return n;
}

// ---------------------------------------------------------------- frames as gait series

// lowest of the four points of a body's foot in frame k
static double lowz(const ct_walk_frame* fr, int body, int side) {
  double z = fr->pz[body][side][0];
  for (int k = 1; k < 4; k++) z = fmin(z, fr->pz[body][side][k]);
  return z;
}

static double foot_z(const void* ctx, int k) {
  const ct_walk_foot* f = (const ct_walk_foot*)ctx;
  return lowz(&f->fr[k], f->body, f->side);
}

void ct_walk_foot_frames(ct_walk_foot* f, const ct_walk_frame* fr, int n, double dt, int body,
                         int side, ct_gait_frames* out) {
  f->fr = fr;
  f->body = body;
  f->side = side;
  out->z = foot_z;
  out->ctx = f;
  out->n = n;
  out->dt = dt;
}

// second difference of a foot's lowest point at frame k (1 <= k < n-1), m/s^2
static double accel(const ct_walk_frame* fr, int body, int side, int k, double dt) {
  return (lowz(&fr[k + 1], body, side) - 2 * lowz(&fr[k], body, side) +
          lowz(&fr[k - 1], body, side)) / (dt * dt);
}

// ---------------------------------------------------------------- metrics

// penetration, float: the lowest geometry of both feet in each frame
static void ground_contact(const ct_metrics_def* def, const ct_walk_frame* fr, int n,
                           ct_walk_metrics* out) {
  double sum[2] = {0, 0}, fsum[2] = {0, 0}, mx[2] = {0, 0}, pmx = 0;
  for (int k = 0; k < n; k++) {
    for (int b = 0; b < 2; b++) {
      double g = fmin(fr[k].geo[b][0], fr[k].geo[b][1]);
      double pen = g < 0 ? -g : 0;
      sum[b] += pen;
      mx[b] = fmax(mx[b], pen);
      fsum[b] += g > 0 ? fmin(g, def->margin) : 0;
    }
    {
      double zp = fmin(lowz(&fr[k], 0, 0), lowz(&fr[k], 0, 1));
      double g = fmin(fr[k].geo[0][0], fr[k].geo[0][1]);
      pmx = fmax(pmx, zp < 0 ? -zp : 0);
      // the geometry goes through the floor by more than the contact height, the points not
      if (g < -def->contact_height && zp >= -def->contact_height) out->hidden_penetration_frames++;
    }
  }
  out->penetration_max_mm = 1e3 * mx[0];
  out->penetration_mean_mm = 1e3 * sum[0] / n;
  out->coach_penetration_max_mm = 1e3 * mx[1];
  out->coach_penetration_mean_mm = 1e3 * sum[1] / n;
  out->points_penetration_max_mm = 1e3 * pmx;
  out->float_mean_mm = 1e3 * fsum[0] / n;
  out->coach_float_mean_mm = 1e3 * fsum[1] / n;
}

// skate (PhysDiff) and the foot-skating ratio (GMD) of one structure. Skate's contact band
// starts at the structure's lowest point over the run when that is above the floor (a clip
// that floats 49 mm slides where its feet are lowest; a silent 0 hid it), at the floor
// otherwise (unchanged for a structure that touches it): docs/metrics.md
static void skate(const ct_metrics_def* def, const ct_walk_frame* fr, int n, double dt, int b,
                  double* skate_mean_mm, double* skating_ratio) {
  double skate_sum = 0, base = INFINITY, h;
  int skate_pairs = 0, skating = 0;
  for (int k = 0; k < n; k++)
    for (int side = 0; side < 2; side++)
      for (int p = 0; p < 4; p++) base = fmin(base, fr[k].pz[b][side][p]);
  h = base > 0 ? base + def->contact_height : def->contact_height;
  for (int k = 1; k < n; k++) {
    double disp = 0;
    int cnt = 0, sk = 0;
    for (int side = 0; side < 2; side++)
      for (int p = 0; p < 4; p++) {
        double z0 = fr[k - 1].pz[b][side][p], z1 = fr[k].pz[b][side][p];
        double dxy = hypot(fr[k].pxy[b][side][p][0] - fr[k - 1].pxy[b][side][p][0],
                           fr[k].pxy[b][side][p][1] - fr[k - 1].pxy[b][side][p][1]);
        if (z0 <= h && z1 <= h) {
          disp += dxy;
          cnt++;
        }
        if (z0 < def->skate_height && z1 < def->skate_height && dxy / dt > def->skate_speed)
          sk = 1;
      }
    if (cnt) {
      skate_sum += disp / cnt;
      skate_pairs++;
    }
    skating += sk;
  }
  *skate_mean_mm = skate_pairs ? 1e3 * skate_sum / skate_pairs : 0;
  *skating_ratio = (double)skating / (n - 1);
}

// the sums behind the frame-based lift-off and touchdown means; the kink ratios [body][0:
// lift-off, 1: touchdown]
typedef struct event_sums_ {
  double delay, aratio, vratio, lag, kink[2][2];
  int nd, na, nv, nlag, nkink[2][2];
} event_sums;

// the coach's lift-off speed of its stance [a, e): its upward speed over the interval in
// which it crosses the contact height h after its last lowest frame (0 when it does not)
static double liftoff_speed(const ct_gait_frames* c, int a, int e, double h) {
  int j = ct_gait_frame_cross(c, ct_gait_frame_lowest(c, a, e, 1) + 1, c->n, h, 1);
  return j > 0 ? ct_gait_frame_secant(c, j - 1) : 0;
}

// the coach's touchdown speed into its stance starting at frame a: its downward speed over
// the interval in which it enters the contact height (0 when a is the first frame)
static double touchdown_speed(const ct_gait_frames* c, int a) {
  return a >= 1 ? -ct_gait_frame_secant(c, a - 1) : 0;
}

// the kink ratios of one stance [a, e) of body b, whose lift-off frame is lo (-1: none), against
// the coach's speeds vlo and vtd of its matched events (<= 1e-3 m/s: not counted): the largest
// velocity jump from the stance's last lowest frame to its lift-off, and from the frame before
// its touchdown to its first lowest frame (docs/metrics.md); an event too near an end of the
// series for the jump's stencil (two frames beyond the kink's interval) is not counted
static void stance_kinks(const ct_gait_frames* s, int a, int e, int lo, double vlo, double vtd,
                         int b, event_sums* sum) {
  if (lo >= 0 && lo <= s->n - 3 && vlo > 1e-3) {
    sum->kink[b][0] += ct_gait_frame_kink(s, ct_gait_frame_lowest(s, a, e, 1) - 1, lo, NULL) / vlo;
    sum->nkink[b][0]++;
  }
  if (a >= 3 && vtd > 1e-3) {
    sum->kink[b][1] += ct_gait_frame_kink(s, a - 2, ct_gait_frame_lowest(s, a, e, 0), NULL) / vtd;
    sum->nkink[b][1]++;
  }
}

// the index of the stance of list (n) whose event is frame k, or -1
static int stance_of(const int* list, int n, int k) {
  for (int i = 0; i < n; i++)
    if (k >= 0 && list[i] == k) return i;
  return -1;
}

// lift-off and touchdown events of one leg of both structures, matched (the frame rule)
static void leg_events(const ct_metrics_def* def, const ct_walk_frame* fr, int n, double dt,
                       int side, event_sums* e) {
  int st[2][CT_GAIT_MAX_EVENTS], en[2][CT_GAIT_MAX_EVENTS], lo[2][CT_GAIT_MAX_EVENTS];
  int maxd = ct_gait_span_frames(CT_GAIT_MATCH_S, dt), win = ct_gait_span_frames(def->window, dt);
  int np[2];
  ct_walk_foot ft[2];
  ct_gait_frames s[2];
  for (int b = 0; b < 2; b++) {
    ct_walk_foot_frames(&ft[b], fr, n, dt, b, side, &s[b]);
    np[b] = ct_gait_frame_stances(&s[b], def->contact_height, st[b], en[b]);
    for (int i = 0; i < np[b]; i++)
      lo[b][i] = ct_gait_frame_liftoff(&s[b], st[b][i], en[b][i], def->contact_height);
  }
  // the kinks: the trainee's against its matched coach events, the coach's against its own
  for (int i = 0; i < np[1]; i++)
    stance_kinks(&s[1], st[1][i], en[1][i], lo[1][i],
                 liftoff_speed(&s[1], st[1][i], en[1][i], def->contact_height),
                 touchdown_speed(&s[1], st[1][i]), 1, e);
  for (int i = 0; i < np[0]; i++) {
    int cl = stance_of(lo[1], np[1], ct_gait_frame_nearest(lo[1], np[1], lo[0][i], maxd, 0));
    int ct = stance_of(st[1], np[1], ct_gait_frame_nearest(st[1], np[1], st[0][i], maxd, 1));
    stance_kinks(&s[0], st[0][i], en[0][i], cl >= 0 ? lo[0][i] : -1,
                 cl >= 0 ? liftoff_speed(&s[1], st[1][cl], en[1][cl], def->contact_height) : 0,
                 ct >= 0 ? touchdown_speed(&s[1], st[1][ct]) : 0, 0, e);
  }
  // lift-off: delay and the acceleration peak in the same window for both
  for (int i = 0; i < np[0]; i++) {
    int kt = lo[0][i], kc;
    double at = 0, ac = 0;
    if (kt < 0) continue;
    kc = ct_gait_frame_nearest(lo[1], np[1], kt, maxd, 0);
    if (kc < 0) continue;
    e->delay += (kt - kc) * dt;
    e->nd++;
    for (int k = kt - win; k <= kt + win; k++) {
      if (k < 1 || k >= n - 1) continue;
      at = fmax(at, fabs(accel(fr, 0, side, k, dt)));
      ac = fmax(ac, fabs(accel(fr, 1, side, k, dt)));
    }
    if (ac > 1e-9) {
      e->aratio += at / ac;
      e->na++;
    }
  }
  // touchdown: vertical speed entering contact, and where the trainee starts to lag
  for (int i = 0; i < np[0]; i++) {
    int kt = st[0][i], kc, j;
    double vt, vc;
    if (kt < 1) continue;
    kc = ct_gait_frame_nearest(st[1], np[1], kt, maxd, 1);
    if (kc < 0) continue;
    vt = (lowz(&fr[kt], 0, side) - lowz(&fr[kt - 1], 0, side)) / dt;
    vc = (lowz(&fr[kc], 1, side) - lowz(&fr[kc - 1], 1, side)) / dt;
    if (fabs(vc) > 1e-6) {
      e->vratio += fabs(vt) / fabs(vc);
      e->nv++;
    }
    j = ct_gait_frame_lag_start(&s[0], &s[1], kt);
    e->lag += j < kt ? lowz(&fr[j], 0, side) : 0;
    e->nlag++;
  }
}

// fidelity to the coach: the leg joints
static void fidelity(const ct_walk_frame* fr, int n, double dt, ct_walk_metrics* out) {
  double s2 = 0, mx = 0, s2d = 0, jump = 0;
  long cnt = 0, cntd = 0, direct = 0;
  int limits = 0;
  for (int k = 0; k < n; k++) {
    limits += fr[k].limit_violations;
    for (int side = 0; side < 2; side++) {
      if (fr[k].f[side] <= 0) direct++;
      for (int j = 0; j < CT_LEG_NJOINT; j++) {
        // differences of angles are taken modulo 2 pi (remainder: exact, and the identity
        // within pi): two angles 360 deg apart are one pose, a wrap is no motion
        double e = remainder(fr[k].q[0][side][j] - fr[k].q[1][side][j], 2 * CT_PI);
        s2 += e * e;
        cnt++;
        mx = fmax(mx, fabs(e));
        if (fr[k].f[side] <= 0) {
          s2d += e * e;
          cntd++;
        }
        if (k >= 2) {
          double v1 = remainder(fr[k].q[0][side][j] - fr[k - 1].q[0][side][j], 2 * CT_PI) / dt;
          double v0 = remainder(fr[k - 1].q[0][side][j] - fr[k - 2].q[0][side][j], 2 * CT_PI) / dt;
          jump = fmax(jump, fabs(v1 - v0));
        }
      }
    }
  }
  out->joint_rms_deg = cnt ? sqrt(s2 / cnt) * 180 / CT_PI : 0;
  out->joint_max_deg = mx * 180 / CT_PI;
  out->joint_rms_direct_deg = cntd ? sqrt(s2d / cntd) * 180 / CT_PI : 0;
  out->joint_vel_jump_max_deg_s = jump * 180 / CT_PI;
  out->direct_fraction = (double)direct / (2.0 * n);
  out->joint_limit_violations = limits;
}

void ct_walk_metrics_compute(const ct_metrics_def* def, const ct_walk_frame* fr, int n,
                             double dt, ct_walk_metrics* out) {
  event_sums e;
  memset(out, 0, sizeof(*out));
  memset(&e, 0, sizeof(e));
  out->frames = n;
  if (n < 2) return;
  ground_contact(def, fr, n, out);
  skate(def, fr, n, dt, 0, &out->skate_mean_mm, &out->skating_ratio);
  skate(def, fr, n, dt, 1, &out->coach_skate_mean_mm, &out->coach_skating_ratio);
  // lift-off and touchdown events of both structures, matched leg by leg
  for (int side = 0; side < 2; side++) leg_events(def, fr, n, dt, side, &e);
  out->liftoff_events = e.nd;
  out->touchdown_events = e.nv;
  out->liftoff_delay_ms = e.nd ? 1e3 * e.delay / e.nd : 0;
  out->liftoff_accel_ratio = e.na ? e.aratio / e.na : 0;
  out->touchdown_speed_ratio = e.nv ? e.vratio / e.nv : 0;
  out->touchdown_lag_mm = e.nlag ? 1e3 * e.lag / e.nlag : 0;
  out->liftoff_kink_ratio = e.nkink[0][0] ? e.kink[0][0] / e.nkink[0][0] : 0;
  out->touchdown_kink_ratio = e.nkink[0][1] ? e.kink[0][1] / e.nkink[0][1] : 0;
  out->coach_liftoff_kink_ratio = e.nkink[1][0] ? e.kink[1][0] / e.nkink[1][0] : 0;
  out->coach_touchdown_kink_ratio = e.nkink[1][1] ? e.kink[1][1] / e.nkink[1][1] : 0;
  out->liftoff_kink_events = e.nkink[0][0];
  out->touchdown_kink_events = e.nkink[0][1];
  fidelity(fr, n, dt, out);
}

void ct_walk_cost_compute(const ct_walk_diag* dg, int frames, double us_per_frame,
                          double us_kin, ct_walk_cost* out) {
  double nf = frames > 0 ? frames : 1;
  out->step_shortenings = (double)dg->shortenings;
  out->unresolved_steps = (double)dg->unresolved;
  out->hold_hop_max_mm = 1e3 * dg->hold_hop_max;
  out->steps_per_frame = (double)dg->steps / nf;
  out->kin_evals_per_frame = (double)dg->kin_evals / nf;
  out->loop_iterations_per_frame = (double)dg->loop_iterations / nf;
  out->loop_nonconverged_frames = (double)dg->loop_nonconverged;
  out->us_per_frame = us_per_frame;
  out->frame_cost_vs_kinematics = us_kin > 0 ? us_per_frame / us_kin : 0;
}

// ---------------------------------------------------------------- artifact measures on a trace

// velocity jump across x: mean velocity over [x, x + w] minus that over [x - w, x]
static double vel_jump(const ct_gait_trace* s, double x, double w) {
  double z0 = ct_gait_trace_at(s, x - w), z1 = ct_gait_trace_at(s, x);
  double z2 = ct_gait_trace_at(s, x + w);
  return (z2 - z1) / w - (z1 - z0) / w;
}

// the largest upward velocity jump at an instant of [a, b] (sampled every w / 20)
static double peak_jump(const ct_gait_trace* s, double a, double b, double w) {
  double best = -INFINITY, step = w / 20;
  for (double x = a; x <= b + 1e-12; x += step) best = fmax(best, vel_jump(s, x, w));
  return best;
}

// descent time through the band [bot, top] ending at the touchdown whose first state at or
// below h is index i: from the last downward crossing of top to the first crossing of bot;
// -1 if the trace does not hold the whole band
static double descent_time(const ct_gait_trace* s, int i, double top, double bot, double h) {
  int k = i, j;
  double t_bot, t_top;
  // first crossing of bot from above, at or after the touchdown's first state in contact and
  // before the point leaves the contact again
  while (k < s->n && ct_gait_trace_z(s, k) > bot) {
    if (ct_gait_trace_z(s, k) > h) return -1;
    k++;
  }
  if (k >= s->n || k < 1) return -1;
  t_bot = ct_gait_trace_cross(s, k, bot);
  // the last state above top before it
  j = k - 1;
  while (j >= 0 && ct_gait_trace_z(s, j) <= top) j--;
  if (j < 0) return -1;
  t_top = ct_gait_trace_cross(s, j + 1, top);
  return t_bot - t_top;
}

// the sums behind the three artifact means
typedef struct artifact_sums_ {
  double delay, snap, slow;
} artifact_sums;

// the artifact measures of one leg: its lift-offs and touchdowns matched to the coach's
static void leg_artifacts(const ct_metrics_def* def, const double* t, const double* z, int n,
                          int side, artifact_sums* sum, ct_walk_artifacts* out) {
  // s[0], s[1]: trainee and coach; s[2], s[3]: the same clipped at the floor. The times
  // (delay, descent) are taken on the clipped pair: the coach clipped is the motion of a
  // follower that only respects the floor, sampled at the same states as the trainee, so the
  // interpolation between a state on the floor and the next one above it does not count as
  // a delay or a slowdown at coarse steps. The snap compares the unclipped pair. A clipped
  // series has the stances of its own (z <= h for h >= 0); should the merging of short lifts
  // make them differ, the unclipped pair is used.
  ct_gait_trace s[4];
  ct_gait_stance st[4][CT_GAIT_MAX_EVENTS];
  int np[4], ct, cc;
  for (int b = 0; b < 4; b++) {
    s[b].t = t;
    s[b].z = z;
    s[b].n = n;
    s[b].stride = 4;
    s[b].col = 2 * (b % 2) + side;
    s[b].clip = b >= 2;
    np[b] = ct_gait_trace_stances(&s[b], def->contact_height, st[b]);
  }
  ct = np[2] == np[0] && np[3] == np[1] ? 2 : 0;
  cc = ct + 1;
  for (int k = 0; k < np[0]; k++) {
    // lift-off: delay from the coach's crossing, and the velocity jumps
    int c = st[0][k].liftoff >= 0 ? ct_gait_trace_match(st[1], np[1], CT_GAIT_LIFTOFF,
                                                         st[0][k].liftoff)
                                  : -1;
    if (c >= 0) {
      // the coach's lift-off spans its rise from its lowest state to its crossing; the
      // trainee's the same span before its own crossing (a trainee may leave the floor as
      // early as the coach starts to rise); each to its crossing + window
      double span = st[1][c].liftoff - st[1][c].rise;
      double dvc = peak_jump(&s[1], st[1][c].rise, st[1][c].liftoff + def->window, def->window);
      double dvt = peak_jump(&s[0], st[0][k].liftoff - span, st[0][k].liftoff + def->window,
                             def->window);
      sum->delay += st[ct][k].liftoff - st[cc][c].liftoff;
      out->liftoff_events++;
      if (dvc > 1e-3) {
        sum->snap += dvt / dvc;
        out->snap_events++;
      }
    }
    // touchdown: the descent through the band
    c = st[0][k].touchdown >= 0 ? ct_gait_trace_match(st[1], np[1], CT_GAIT_TOUCHDOWN,
                                                       st[0][k].touchdown)
                                : -1;
    if (c >= 0) {
      double tt = descent_time(&s[ct], st[ct][k].touchdown_i, def->band_top, def->band_bottom,
                               def->contact_height);
      double tc = descent_time(&s[cc], st[cc][c].touchdown_i, def->band_top, def->band_bottom,
                               def->contact_height);
      if (tt > 0 && tc > 0) {
        sum->slow += tc / tt;
        out->slowdown_events++;
      }
    }
  }
}

void ct_walk_artifacts_compute(const ct_metrics_def* def, const double* t, const double* z,
                               int n, ct_walk_artifacts* out) {
  artifact_sums sum = {0, 0, 0};
  memset(out, 0, sizeof(*out));
  if (n < 3) return;
  for (int side = 0; side < 2; side++) leg_artifacts(def, t, z, n, side, &sum, out);
  out->liftoff_delay_crossing_ms = out->liftoff_events ? 1e3 * sum.delay / out->liftoff_events : 0;
  out->liftoff_snap_ratio = out->snap_events ? sum.snap / out->snap_events : 0;
  out->touchdown_slowdown_ratio = out->slowdown_events ? sum.slow / out->slowdown_events : 0;
}
