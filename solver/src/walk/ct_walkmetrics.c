#include "ct/walk/ct_walkmetrics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CT_PI 3.14159265358979323846

ct_metrics_def ct_default_metrics_def(void) {
  ct_metrics_def d;
  d.contact_height = 0.005;
  d.skate_height = 0.05;
  d.skate_speed = 0.5;
  d.window = 0.05;
  d.band_top = 0.03;
  d.band_bottom = 0.001;
  d.margin = 0.05;
  return d;
}

// ---------------------------------------------------------------- per-frame validation

void ct_walk_validate(const mjModel* m, mjData* d, const ct_walker_map* map, double margin,
                      int body, ct_walk_frame* fr) {
  // foot-floor contacts only: the walker filters every other pair
  mj_collision(m, d);
  for (int side = 0; side < 2; side++) fr->geo[body][side] = margin;
  for (int i = 0; i < d->ncon; i++) {
    const mjContact* c = &d->contact[i];
    int g = c->geom1 == map->floor_geom ? c->geom2 : c->geom1;
    for (int side = 0; side < 2; side++)
      if ((g == map->foot_geom[side] || g == map->toes_geom[side]) && c->dist < fr->geo[body][side])
        fr->geo[body][side] = c->dist;
  }
  // the four points
  for (int side = 0; side < 2; side++)
    for (int k = 0; k < 4; k++) {
      const mjtNum* p = d->site_xpos + 3 * map->site[side][k];
      fr->pz[body][side][k] = p[2];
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

// ---------------------------------------------------------------- events

// the event rule of both the frame metrics and the artifact measures (docs/metrics.md)
#define EV_MIN_STANCE_S 0.05   // shortest stance period kept, s
#define EV_MIN_SWING_S 0.1     // shorter interruptions of a stance are merged, s
#define EV_MATCH_S 0.25        // a trainee event is matched to the coach's within this span, s

#define MAX_EVENTS 512

// lowest of the four points of a body's foot in frame k
static double lowz(const ct_walk_frame* fr, int body, int side) {
  double z = fr->pz[body][side][0];
  for (int k = 1; k < 4; k++) z = fmin(z, fr->pz[body][side][k]);
  return z;
}

// stance periods [start, end) of a body's foot: frames with the lowest point below h, gaps
// shorter than min_swing frames merged, periods shorter than min_stance frames dropped
static int stance_periods(const ct_walk_frame* fr, int n, int body, int side, double h,
                          int min_stance, int min_swing, int* start, int* end) {
  int np = 0;
  int k = 0;
  while (k < n && np < MAX_EVENTS) {
    int a, e;
    while (k < n && lowz(&fr[k], body, side) > h) k++;
    if (k >= n) break;
    a = k;
    while (k < n && lowz(&fr[k], body, side) <= h) k++;
    e = k;
    if (np > 0 && a - end[np - 1] < min_swing) {
      end[np - 1] = e;  // a short lift: the same stance
    } else {
      start[np] = a;
      end[np] = e;
      np++;
    }
  }
  // drop the short ones
  int j = 0;
  for (int i = 0; i < np; i++)
    if (end[i] - start[i] >= min_stance) {
      start[j] = start[i];
      end[j] = end[i];
      j++;
    }
  return j;
}

// lift-off of a stance period: the first frame after its lowest instant at which the lowest
// point is more than h above the period's own minimum (so that a coach whose foot is below
// the floor lifts off when it starts rising, not when it crosses the floor); -1 if the
// period runs to the end of the run
static int liftoff_frame(const ct_walk_frame* fr, int n, int body, int side, int a, int e,
                         double h) {
  int kmin = a;
  double zmin = lowz(&fr[a], body, side);
  if (e >= n) return -1;
  for (int k = a; k < e; k++)
    if (lowz(&fr[k], body, side) <= zmin) {
      zmin = lowz(&fr[k], body, side);
      kmin = k;
    }
  for (int k = kmin; k < n; k++)
    if (lowz(&fr[k], body, side) > zmin + h) return k;
  return -1;
}

// nearest event of list (times in frames) to frame k, within maxd frames; -1 if none
static int nearest(const int* list, int nl, int k, int maxd) {
  int best = -1;
  for (int i = 0; i < nl; i++)
    if (list[i] >= 0 && abs(list[i] - k) <= maxd && (best < 0 || abs(list[i] - k) < abs(best - k)))
      best = list[i];
  return best;
}

// second difference of a foot's lowest point at frame k (1 <= k < n-1), m/s^2
static double accel(const ct_walk_frame* fr, int body, int side, int k, double dt) {
  return (lowz(&fr[k + 1], body, side) - 2 * lowz(&fr[k], body, side) +
          lowz(&fr[k - 1], body, side)) / (dt * dt);
}

// ---------------------------------------------------------------- metrics

void ct_walk_metrics_compute(const ct_metrics_def* def, const ct_walk_frame* fr, int n,
                             double dt, ct_walk_metrics* out) {
  memset(out, 0, sizeof(*out));
  out->frames = n;
  if (n < 2) return;

  // penetration, float: the lowest geometry of both feet in each frame
  {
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

  // skate (PhysDiff) and the foot-skating ratio (GMD), for both structures
  for (int b = 0; b < 2; b++) {
    double skate_sum = 0;
    int skate_pairs = 0, skating = 0;
    for (int k = 1; k < n; k++) {
      double disp = 0;
      int cnt = 0, sk = 0;
      for (int side = 0; side < 2; side++)
        for (int p = 0; p < 4; p++) {
          double z0 = fr[k - 1].pz[b][side][p], z1 = fr[k].pz[b][side][p];
          double dxy = hypot(fr[k].pxy[b][side][p][0] - fr[k - 1].pxy[b][side][p][0],
                             fr[k].pxy[b][side][p][1] - fr[k - 1].pxy[b][side][p][1]);
          if (z0 <= def->contact_height && z1 <= def->contact_height) {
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
    if (b == 0) {
      out->skate_mean_mm = skate_pairs ? 1e3 * skate_sum / skate_pairs : 0;
      out->skating_ratio = (double)skating / (n - 1);
    } else {
      out->coach_skate_mean_mm = skate_pairs ? 1e3 * skate_sum / skate_pairs : 0;
      out->coach_skating_ratio = (double)skating / (n - 1);
    }
  }

  // lift-off and touchdown events of both structures, matched leg by leg
  {
    int st[2][MAX_EVENTS], en[2][MAX_EVENTS], lo[2][MAX_EVENTS];
    int min_stance = (int)ceil(EV_MIN_STANCE_S / dt), min_swing = (int)ceil(EV_MIN_SWING_S / dt);
    int maxd = (int)ceil(EV_MATCH_S / dt), win = (int)ceil(def->window / dt);
    double delay = 0, aratio = 0, vratio = 0, lag = 0;
    int nd = 0, na = 0, nv = 0, nlag = 0;
    for (int side = 0; side < 2; side++) {
      int np[2];
      for (int b = 0; b < 2; b++) {
        np[b] = stance_periods(fr, n, b, side, def->contact_height, min_stance, min_swing, st[b],
                               en[b]);
        for (int i = 0; i < np[b]; i++)
          lo[b][i] = liftoff_frame(fr, n, b, side, st[b][i], en[b][i], def->contact_height);
      }
      // lift-off: delay and the acceleration peak in the same window for both
      for (int i = 0; i < np[0]; i++) {
        int kt = lo[0][i], kc;
        double at = 0, ac = 0;
        if (kt < 0) continue;
        kc = nearest(lo[1], np[1], kt, maxd);
        if (kc < 0) continue;
        delay += (kt - kc) * dt;
        nd++;
        for (int k = kt - win; k <= kt + win; k++) {
          if (k < 1 || k >= n - 1) continue;
          at = fmax(at, fabs(accel(fr, 0, side, k, dt)));
          ac = fmax(ac, fabs(accel(fr, 1, side, k, dt)));
        }
        if (ac > 1e-9) {
          aratio += at / ac;
          na++;
        }
      }
      // touchdown: vertical speed entering contact, and where the trainee starts to lag
      for (int i = 0; i < np[0]; i++) {
        int kt = st[0][i], kc = -1, best = maxd + 1;
        double vt, vc;
        if (kt < 1) continue;
        for (int j = 0; j < np[1]; j++)
          if (st[1][j] >= 1 && abs(st[1][j] - kt) < best) {
            best = abs(st[1][j] - kt);
            kc = st[1][j];
          }
        if (kc < 0) continue;
        vt = (lowz(&fr[kt], 0, side) - lowz(&fr[kt - 1], 0, side)) / dt;
        vc = (lowz(&fr[kc], 1, side) - lowz(&fr[kc - 1], 1, side)) / dt;
        if (fabs(vc) > 1e-6) {
          vratio += fabs(vt) / fabs(vc);
          nv++;
        }
        {
          int j = kt;
          while (j - 1 >= 0 && (kt - (j - 1)) * dt <= 0.3 &&
                 lowz(&fr[j - 1], 0, side) - lowz(&fr[j - 1], 1, side) > 0.001)
            j--;
          lag += j < kt ? lowz(&fr[j], 0, side) : 0;
          nlag++;
        }
      }
    }
    out->liftoff_events = nd;
    out->touchdown_events = nv;
    out->liftoff_delay_ms = nd ? 1e3 * delay / nd : 0;
    out->liftoff_accel_ratio = na ? aratio / na : 0;
    out->touchdown_speed_ratio = nv ? vratio / nv : 0;
    out->touchdown_lag_mm = nlag ? 1e3 * lag / nlag : 0;
  }

  // fidelity to the coach: leg joints
  {
    double s2 = 0, mx = 0, s2d = 0, jump = 0;
    long cnt = 0, cntd = 0, direct = 0;
    int limits = 0;
    for (int k = 0; k < n; k++) {
      limits += fr[k].limit_violations;
      for (int side = 0; side < 2; side++) {
        if (fr[k].f[side] <= 0) direct++;
        for (int j = 0; j < CT_LEG_NJOINT; j++) {
          double e = fr[k].q[0][side][j] - fr[k].q[1][side][j];
          s2 += e * e;
          cnt++;
          mx = fmax(mx, fabs(e));
          if (fr[k].f[side] <= 0) {
            s2d += e * e;
            cntd++;
          }
          if (k >= 2) {
            double v1 = (fr[k].q[0][side][j] - fr[k - 1].q[0][side][j]) / dt;
            double v0 = (fr[k - 1].q[0][side][j] - fr[k - 2].q[0][side][j]) / dt;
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
}

// ---------------------------------------------------------------- artifact measures on a trace


// one body-side series of a trace
typedef struct series_ {
  const double* t;
  const double* z;   // z[4 i + col]
  int col, n;
  int clip;          // 1: heights below the floor (z = 0) read as 0
} series;

static double sz(const series* s, int i) {
  double z = s->z[4 * i + s->col];
  return s->clip && z < 0 ? 0 : z;
}

// the height at time x, linear between two states (held beyond the ends)
static double interp(const series* s, double x) {
  int lo = 0, hi = s->n - 1;
  if (x <= s->t[0]) return sz(s, 0);
  if (x >= s->t[hi]) return sz(s, hi);
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (s->t[mid] <= x) lo = mid; else hi = mid;
  }
  {
    double a = (x - s->t[lo]) / (s->t[hi] - s->t[lo]);
    return sz(s, lo) + a * (sz(s, hi) - sz(s, lo));
  }
}

// time at which the segment (i-1, i) crosses the level h
static double cross_time(const series* s, int i, double h) {
  double z0 = sz(s, i - 1), z1 = sz(s, i);
  double a = z1 != z0 ? (h - z0) / (z1 - z0) : 0.5;
  if (a < 0) a = 0;
  if (a > 1) a = 1;
  return s->t[i - 1] + a * (s->t[i] - s->t[i - 1]);
}

// stance periods: touchdown and lift-off times (crossings of h; -1 for a period that starts
// at the first state or runs to the last), short interruptions merged, short periods dropped
static int trace_stances(const series* s, double h, double* td, double* lo, int* td_i,
                         double* rise) {
  int np = 0, i = 0;
  double start[MAX_EVENTS], end[MAX_EVENTS];
  int starti[MAX_EVENTS];
  while (i < s->n && np < MAX_EVENTS) {
    double a, e;
    int ai;
    while (i < s->n && sz(s, i) > h) i++;
    if (i >= s->n) break;
    ai = i;
    a = i > 0 ? cross_time(s, i, h) : -1;
    while (i < s->n && sz(s, i) <= h) i++;
    e = i < s->n ? cross_time(s, i, h) : -1;
    if (np > 0 && end[np - 1] >= 0 && a >= 0 && a - end[np - 1] < EV_MIN_SWING_S) {
      end[np - 1] = e;
    } else {
      start[np] = a;
      starti[np] = ai;
      end[np] = e;
      np++;
    }
  }
  {
    int j = 0;
    for (int k = 0; k < np; k++) {
      double a = start[k] >= 0 ? start[k] : s->t[0];
      double e = end[k] >= 0 ? end[k] : s->t[s->n - 1];
      if (e - a < EV_MIN_STANCE_S) continue;
      td[j] = start[k];
      lo[j] = end[k];
      td_i[j] = starti[k];
      // start of rise: the last lowest state of the period before its lift-off
      {
        int i0 = starti[k], kmin = i0;
        for (int q = i0; q < s->n && (end[k] < 0 || s->t[q] <= end[k]); q++)
          if (sz(s, q) <= sz(s, kmin)) kmin = q;
        rise[j] = s->t[kmin];
      }
      j++;
    }
    return j;
  }
}

// the coach event nearest to x within EV_MATCH_S (-1 if none)
static int match(const double* ev, int nev, double x) {
  int best = -1;
  for (int k = 0; k < nev; k++)
    if (ev[k] >= 0 && fabs(ev[k] - x) <= EV_MATCH_S &&
        (best < 0 || fabs(ev[k] - x) < fabs(ev[best] - x)))
      best = k;
  return best;
}

// velocity jump across x: mean velocity over [x, x + w] minus that over [x - w, x]
static double vel_jump(const series* s, double x, double w) {
  double z0 = interp(s, x - w), z1 = interp(s, x), z2 = interp(s, x + w);
  return (z2 - z1) / w - (z1 - z0) / w;
}

// the largest upward velocity jump at an instant of [a, b] (sampled every w / 20)
static double peak_jump(const series* s, double a, double b, double w) {
  double best = -INFINITY, step = w / 20;
  for (double x = a; x <= b + 1e-12; x += step) best = fmax(best, vel_jump(s, x, w));
  return best;
}

// descent time through the band [bot, top] ending at the touchdown whose first state at or
// below h is index i: from the last downward crossing of top to the first crossing of bot;
// -1 if the trace does not hold the whole band
static double descent_time(const series* s, int i, double top, double bot, double h) {
  int k = i, j;
  double t_bot, t_top;
  // first crossing of bot from above, at or after the touchdown's first state in contact and
  // before the point leaves the contact again
  while (k < s->n && sz(s, k) > bot) {
    if (sz(s, k) > h) return -1;
    k++;
  }
  if (k >= s->n || k < 1) return -1;
  t_bot = cross_time(s, k, bot);
  // the last state above top before it
  j = k - 1;
  while (j >= 0 && sz(s, j) <= top) j--;
  if (j < 0) return -1;
  t_top = cross_time(s, j + 1, top);
  return t_bot - t_top;
}

void ct_walk_artifacts_compute(const ct_metrics_def* def, const double* t, const double* z,
                               int n, ct_walk_artifacts* out) {
  double delay = 0, snap = 0, slow = 0;
  memset(out, 0, sizeof(*out));
  if (n < 3) return;
  for (int side = 0; side < 2; side++) {
    // s[0], s[1]: trainee and coach; s[2], s[3]: the same clipped at the floor. The times
    // (delay, descent) are taken on the clipped pair: the coach clipped is the motion of a
    // follower that only respects the floor, sampled at the same states as the trainee, so the
    // interpolation between a state on the floor and the next one above it does not count as
    // a delay or a slowdown at coarse steps. The snap compares the unclipped pair. A clipped
    // series has the stances of its own (z <= h for h >= 0); should the merging of short lifts
    // make them differ, the unclipped pair is used.
    series s[4];
    int ct, cc;
    double td[4][MAX_EVENTS], lo[4][MAX_EVENTS], rise[4][MAX_EVENTS];
    int tdi[4][MAX_EVENTS], np[4];
    for (int b = 0; b < 4; b++) {
      s[b].t = t;
      s[b].z = z;
      s[b].n = n;
      s[b].col = 2 * (b % 2) + side;
      s[b].clip = b >= 2;
      np[b] = trace_stances(&s[b], def->contact_height, td[b], lo[b], tdi[b], rise[b]);
    }
    ct = np[2] == np[0] && np[3] == np[1] ? 2 : 0;
    cc = ct + 1;
    for (int k = 0; k < np[0]; k++) {
      // lift-off: delay from the coach's crossing, and the velocity jumps
      int c = lo[0][k] >= 0 ? match(lo[1], np[1], lo[0][k]) : -1;
      if (c >= 0) {
        // the coach's lift-off spans its rise from its lowest state to its crossing; the
        // trainee's the same span before its own crossing (a trainee may leave the floor as
        // early as the coach starts to rise); each to its crossing + window
        double span = lo[1][c] - rise[1][c];
        double dvc = peak_jump(&s[1], rise[1][c], lo[1][c] + def->window, def->window);
        double dvt = peak_jump(&s[0], lo[0][k] - span, lo[0][k] + def->window, def->window);
        delay += lo[ct][k] - lo[cc][c];
        out->liftoff_events++;
        if (dvc > 1e-3) {
          snap += dvt / dvc;
          out->snap_events++;
        }
      }
      // touchdown: the descent through the band
      c = td[0][k] >= 0 ? match(td[1], np[1], td[0][k]) : -1;
      if (c >= 0) {
        double tt = descent_time(&s[ct], tdi[ct][k], def->band_top, def->band_bottom,
                                 def->contact_height);
        double tc = descent_time(&s[cc], tdi[cc][c], def->band_top, def->band_bottom,
                                 def->contact_height);
        if (tt > 0 && tc > 0) {
          slow += tc / tt;
          out->slowdown_events++;
        }
      }
    }
  }
  out->liftoff_delay_crossing_ms = out->liftoff_events ? 1e3 * delay / out->liftoff_events : 0;
  out->liftoff_snap_ratio = out->snap_events ? snap / out->snap_events : 0;
  out->touchdown_slowdown_ratio = out->slowdown_events ? slow / out->slowdown_events : 0;
}
