// ct_gaitevents.c: stance periods, touchdowns, lift-offs and their matching, on output frames
// and on the step trace (ct_gaitevents.h, docs/metrics.md).
#include "ct/walk/ct_gaitevents.h"

#include <math.h>
#include <stdlib.h>

// ---------------------------------------------------------------- the frame rule

int ct_gait_span_frames(double span_s, double dt) { return (int)ceil(span_s / dt); }

int ct_gait_frame_stances(const ct_gait_frames* s, double h, int* start, int* end) {
  const int min_stance = ct_gait_span_frames(CT_GAIT_MIN_STANCE_S, s->dt);
  const int min_swing = ct_gait_span_frames(CT_GAIT_MIN_SWING_S, s->dt);
  int np = 0, k = 0, j = 0;
  while (k < s->n && np < CT_GAIT_MAX_EVENTS) {
    int a, e;
    while (k < s->n && s->z(s->ctx, k) > h) k++;
    if (k >= s->n) break;
    a = k;
    while (k < s->n && s->z(s->ctx, k) <= h) k++;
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
  for (int i = 0; i < np; i++)
    if (end[i] - start[i] >= min_stance) {
      start[j] = start[i];
      end[j] = end[i];
      j++;
    }
  return j;
}

int ct_gait_frame_lowest(const ct_gait_frames* s, int a, int e, int last) {
  int kmin = a;
  for (int k = a + 1; k < e; k++) {
    double z = s->z(s->ctx, k), zm = s->z(s->ctx, kmin);
    if (z < zm || (last && z == zm)) kmin = k;
  }
  return kmin;
}

int ct_gait_frame_liftoff(const ct_gait_frames* s, int a, int e, double h) {
  int kmin = ct_gait_frame_lowest(s, a, e, 1);
  double zmin = s->z(s->ctx, kmin);
  if (e >= s->n) return -1;
  for (int k = kmin; k < s->n; k++)
    if (s->z(s->ctx, k) > zmin + h) return k;
  return -1;
}

int ct_gait_frame_events(const ct_gait_frames* s, double h, ct_gait_frame_stance* out) {
  int start[CT_GAIT_MAX_EVENTS], end[CT_GAIT_MAX_EVENTS];
  int np = ct_gait_frame_stances(s, h, start, end);
  for (int i = 0; i < np; i++) {
    out[i].start = start[i];
    out[i].end = end[i];
    out[i].touchdown = start[i] > 0 ? start[i] : -1;
    out[i].liftoff = ct_gait_frame_liftoff(s, start[i], end[i], h);
  }
  return np;
}

int ct_gait_frame_nearest(const int* list, int n, int k, int maxd, int first) {
  int best = -1;
  for (int i = 0; i < n; i++)
    if (list[i] >= first && abs(list[i] - k) <= maxd &&
        (best < 0 || abs(list[i] - k) < abs(best - k)))
      best = list[i];
  return best;
}

int ct_gait_frame_lag_start(const ct_gait_frames* trainee, const ct_gait_frames* coach, int kt) {
  int j = kt;
  while (j - 1 >= 0 && (kt - (j - 1)) * trainee->dt <= CT_GAIT_LAG_SPAN_S &&
         trainee->z(trainee->ctx, j - 1) - coach->z(coach->ctx, j - 1) > CT_GAIT_LAG_THRESHOLD_M)
    j--;
  return j;
}

// ---------------------------------------------------------------- velocity jumps (kinks)

double ct_gait_frame_secant(const ct_gait_frames* s, int j) {
  return (s->z(s->ctx, j + 1) - s->z(s->ctx, j)) / s->dt;
}

double ct_gait_frame_kink(const ct_gait_frames* s, int a, int b, int* at) {
  double best = 0;
  int kb = -1;
  if (a < 1) a = 1;
  if (b > s->n - 3) b = s->n - 3;
  for (int k = a; k <= b; k++) {
    double jump = ct_gait_frame_secant(s, k + 1) - ct_gait_frame_secant(s, k - 1);
    if (kb < 0 || jump > best) {
      best = jump;
      kb = k;
    }
  }
  if (at) *at = kb;
  return kb < 0 ? 0 : best;
}

int ct_gait_frame_cross(const ct_gait_frames* s, int a, int e, double h, int dir) {
  if (a < 1) a = 1;
  if (e > s->n) e = s->n;
  for (int j = a; j < e; j++) {
    double z0 = s->z(s->ctx, j - 1), z1 = s->z(s->ctx, j);
    if (dir > 0 ? (z0 <= h && z1 > h) : (z0 > h && z1 <= h)) return j;
  }
  return -1;
}

// ---------------------------------------------------------------- the trace rule

double ct_gait_trace_z(const ct_gait_trace* s, int i) {
  double z = s->z[s->stride * i + s->col];
  return s->clip && z < 0 ? 0 : z;
}

double ct_gait_trace_at(const ct_gait_trace* s, double x) {
  int lo = 0, hi = s->n - 1;
  double a;
  if (x <= s->t[0]) return ct_gait_trace_z(s, 0);
  if (x >= s->t[hi]) return ct_gait_trace_z(s, hi);
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (s->t[mid] <= x) lo = mid; else hi = mid;
  }
  a = (x - s->t[lo]) / (s->t[hi] - s->t[lo]);
  return ct_gait_trace_z(s, lo) + a * (ct_gait_trace_z(s, hi) - ct_gait_trace_z(s, lo));
}

double ct_gait_trace_cross(const ct_gait_trace* s, int i, double h) {
  double z0 = ct_gait_trace_z(s, i - 1), z1 = ct_gait_trace_z(s, i);
  double a = z1 != z0 ? (h - z0) / (z1 - z0) : 0.5;
  if (a < 0) a = 0;
  if (a > 1) a = 1;
  return s->t[i - 1] + a * (s->t[i] - s->t[i - 1]);
}

// the start of rise of the stance whose first state in contact is i0 and whose lift-off is
// at time lo (-1: none): its last lowest state up to the lift-off
static double rise_time(const ct_gait_trace* s, int i0, double lo) {
  int kmin = i0;
  for (int q = i0; q < s->n && (lo < 0 || s->t[q] <= lo); q++)
    if (ct_gait_trace_z(s, q) <= ct_gait_trace_z(s, kmin)) kmin = q;
  return s->t[kmin];
}

int ct_gait_trace_stances(const ct_gait_trace* s, double h, ct_gait_stance* out) {
  int np = 0, i = 0, j = 0;
  double start[CT_GAIT_MAX_EVENTS], end[CT_GAIT_MAX_EVENTS];
  int starti[CT_GAIT_MAX_EVENTS];
  // the stretches at or below h, with their crossings (-1 at an end of the trace)
  while (i < s->n && np < CT_GAIT_MAX_EVENTS) {
    double a, e;
    int ai;
    while (i < s->n && ct_gait_trace_z(s, i) > h) i++;
    if (i >= s->n) break;
    ai = i;
    a = i > 0 ? ct_gait_trace_cross(s, i, h) : -1;
    while (i < s->n && ct_gait_trace_z(s, i) <= h) i++;
    e = i < s->n ? ct_gait_trace_cross(s, i, h) : -1;
    if (np > 0 && end[np - 1] >= 0 && a >= 0 && a - end[np - 1] < CT_GAIT_MIN_SWING_S) {
      end[np - 1] = e;  // a short lift: the same stance
    } else {
      start[np] = a;
      starti[np] = ai;
      end[np] = e;
      np++;
    }
  }
  // the short ones dropped (an end of the trace stands for a missing crossing)
  for (int k = 0; k < np; k++) {
    double a = start[k] >= 0 ? start[k] : s->t[0];
    double e = end[k] >= 0 ? end[k] : s->t[s->n - 1];
    if (e - a < CT_GAIT_MIN_STANCE_S) continue;
    out[j].touchdown = start[k];
    out[j].liftoff = end[k];
    out[j].touchdown_i = starti[k];
    out[j].rise = rise_time(s, starti[k], end[k]);
    j++;
  }
  return j;
}

int ct_gait_trace_match(const ct_gait_stance* st, int n, int event, double x) {
  int best = -1;
  for (int k = 0; k < n; k++) {
    double ev = event == CT_GAIT_LIFTOFF ? st[k].liftoff : st[k].touchdown;
    double eb = best < 0 ? 0 : event == CT_GAIT_LIFTOFF ? st[best].liftoff : st[best].touchdown;
    if (ev >= 0 && fabs(ev - x) <= CT_GAIT_MATCH_S && (best < 0 || fabs(ev - x) < fabs(eb - x)))
      best = k;
  }
  return best;
}
