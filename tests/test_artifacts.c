// test_artifacts.c: the artifact measures of ct_walk_artifacts_compute (liftoff_delay_crossing_ms,
// liftoff_snap_ratio, touchdown_slowdown_ratio and their event counts) on SYNTHETIC traces
// whose answer is known analytically (definitions: ct_walkmetrics.h, docs/metrics.md).
//
// The coach's foot: a periodic gait-like height made of two constant-acceleration pieces per
// half period, C1 everywhere (u = time from the dip's centre, wrapped to [-P/2, P/2)):
//   |u| <= T1: z = -DEPTH + A1 u^2 / 2        the stance: a penetration dip DEPTH below the
//                                              floor, then the rise (and, mirrored, the descent)
//   |u| >  T1: z = H - A2 (P/2 - |u|)^2 / 2   the swing arc, apex H at |u| = P/2
// with A2 and H chosen for continuity of z and z'. Everything an event sees (the dip, the
// crossings of 0, of contact_height and of the band, x -/+ window around the lift-off) lies in
// |u| <= T1, where the acceleration is the constant A1: the velocity jump of the coach over
// [x - w, x + w] is exactly A1 w, and its crossings are square roots.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/walk/ct_walkmetrics.h"
#include "ct_test.h"

#define P 1.0          // s, gait cycle
#define A1 1.5         // m/s^2, acceleration of the stance piece (dip, rise, descent)
#define DEPTH 0.02041875  // m, the dip below the floor: sqrt(2 DEPTH / A1) = 0.165 s exactly
#define T1 0.3         // s, half-width of the stance piece
#define T_START 0.8    // s, the traces cover [T_START, T_END]
#define T_END 4.0
#define DELAY 0.02     // s, the delayed trainee
#define LAG 0.2        // s, the lag the slowed trainee builds up through the band (see slow_lag)
#define SLOW_START -0.33  // s from the dip: where the slowed trainee starts its half-speed descent
#define CATCH_START 0.49  // s from the dip: where it starts to catch up (after lift-off + 2 w)

static const double dip[2] = {0.5, 0.9};   // dip centres of the right and left foot, mod P

static double wrap(double u) { return u - P * floor(u / P + 0.5); }   // to [-P/2, P/2)

static double gait(double u) {
  const double q = P / 2 - T1, a2 = A1 * T1 / q, h = -DEPTH + A1 * T1 * P / 4;
  u = fabs(wrap(u));
  if (u <= T1) return -DEPTH + 0.5 * A1 * u * u;
  return h - 0.5 * a2 * (P / 2 - u) * (P / 2 - u);
}

// The slowed trainee is the coach under a monotone time warp s = u + lag(u), periodic: from
// SLOW_START (in the swing, before band_top) it runs at half speed (s' = 1/2) until it lags by
// LAG, holds that lag through its stance and lift-off (s' = 1), and catches up in the swing at
// s' = 2.5. It crosses the whole band at half speed: T_trainee = 2 T_coach exactly. The corners
// of the warp are at least 0.078 s from every band crossing (more than one 25 Hz interval).
static double slow_lag(double u) {
  const double hold_end = CATCH_START - SLOW_START;
  double v = u - SLOW_START;
  v -= P * floor(v / P);                       // [0, P)
  if (v < 2 * LAG) return -v / 2;
  if (v < hold_end) return -LAG;
  if (v < hold_end + LAG / 1.5) return -LAG + 1.5 * (v - hold_end);
  return 0;
}

typedef enum { TR_SAME, TR_DELAY, TR_SHOES, TR_SLOW, TR_FLOAT, TR_BURIED } trainee_kind;

static double coach_z(int side, double t) { return gait(t - dip[side]); }

static double trainee_z(trainee_kind k, int side, double t) {
  double u = wrap(t - dip[side]);
  switch (k) {
    case TR_SAME: return gait(u);
    case TR_DELAY: return gait(u - DELAY);
    case TR_SHOES: return fmax(gait(u), 0.0);   // held on the floor until the coach crosses it
    case TR_SLOW: return gait(u + slow_lag(u));
    case TR_FLOAT: return 0.05;
    case TR_BURIED: return -0.01;
  }
  return 0;
}

// the artifacts of trainee kind k (and of the coach, or of the same flat curve for the two flat
// kinds) sampled at the n times t
static ct_walk_artifacts measure(trainee_kind k, const double* t, int n) {
  ct_metrics_def def = ct_default_metrics_def();
  ct_walk_artifacts a;
  double* z = malloc(sizeof(double) * 4 * (size_t)n);
  for (int i = 0; i < n; i++)
    for (int side = 0; side < 2; side++) {
      z[4 * i + 2 * CT_BODY_TRAINEE + side] = trainee_z(k, side, t[i]);
      z[4 * i + 2 * CT_BODY_COACH + side] =
          (k == TR_FLOAT || k == TR_BURIED) ? trainee_z(k, side, t[i]) : coach_z(side, t[i]);
    }
  ct_walk_artifacts_compute(&def, t, z, n, &a);
  free(z);
  return a;
}

// uniform times T_START + phase + i / rate up to T_END (caller frees)
static double* uniform_times(double rate, double phase, int* n) {
  int m = (int)floor((T_END - T_START - phase) * rate + 1e-9) + 1;
  double* t = malloc(sizeof(double) * (size_t)m);
  for (int i = 0; i < m; i++) t[i] = T_START + phase + i / rate;
  *n = m;
  return t;
}

// uniform in [0, 1) (xorshift64, fixed seed: the irregular traces are the same every run)
static double uniform01(void) {
  static unsigned long long x = 88172645463325252ULL;
  x ^= x << 13;
  x ^= x >> 7;
  x ^= x << 17;
  return (double)(x >> 11) / 9007199254740992.0;
}

// irregular times, steps uniform in [h_min, h_max] (caller frees)
static double* irregular_times(double h_min, double h_max, int* n) {
  int cap = (int)((T_END - T_START) / h_min) + 2, m = 0;
  double* t = malloc(sizeof(double) * (size_t)cap);
  for (double x = T_START; x <= T_END && m < cap; x += h_min + (h_max - h_min) * uniform01())
    t[m++] = x;
  *n = m;
  return t;
}

// ---------------------------------------------------------------- analytic values

// time from the dip's centre to the crossing of level zl on the stance piece (zl > -DEPTH)
static double u_cross(double zl) { return sqrt(2 * (zl + DEPTH) / A1); }

// The snap ratio of the magnetic shoes, by hand. The coach's jump (z(x+w) - 2 z(x) + z(x-w)) / w
// of a constant acceleration A1 is A1 w at every x of its span (all inside |u| <= T1). The
// trainee max(coach, 0) has velocity 0 up to the coach's floor crossing u0, then the coach's
// v0 + A1 (u - u0), v0 = A1 u0: across x = u0 + e its jump is v0 (1 - |e| / w) (the step of v0
// seen through the triangle weight of the second difference) plus the part of A1 after u0,
// A1 (w/2 + e - e^2 / (2 w)) for 0 <= e <= w, A1 (w - |e|)^2 / (2 w) for e < 0: largest at
// e = 0 when v0 >= A1 w (here 0.2475 >= 0.075), J = v0 + A1 w / 2.
static double shoes_snap_by_hand(double w) {
  double v0 = A1 * u_cross(0.0);
  return (v0 + A1 * w / 2) / (A1 * w);
}

// The same ratio straight from the definition on the continuous curves (no trace, no
// interpolation): the largest jump on a 1e-5 s grid over the coach's span [rise, crossing + w]
// (rise at the dip's centre, crossing where the coach passes contact_height) and, for the
// trainee, the same span before its own crossing (the same instant: above the floor it is the
// coach).
static double shoes_snap_brute(double w, double contact) {
  double uh = u_cross(contact), jc = -INFINITY, jt = -INFINITY;
  for (double x = 0; x <= uh + w; x += 1e-5) {
    jc = fmax(jc, (gait(x + w) - 2 * gait(x) + gait(x - w)) / w);
    jt = fmax(jt, (fmax(gait(x + w), 0) - 2 * fmax(gait(x), 0) + fmax(gait(x - w), 0)) / w);
  }
  return jt / jc;
}

// First-order bound on the relative error of the sampled shoes snap, largest state spacing h:
//  - the trainee's velocity step v0 falls between two states, and linear interpolation splits
//    it between them (fractions 1 - tau, tau): the largest jump loses up to v0 min(tau, 1 - tau)
//    h / w <= v0 h / (2 w);
//  - the peak is searched on a grid of w / 20 (peak_jump), so up to w / 40 away from the apex of
//    a triangle of slope v0 / w: v0 / 40 more;
//  - interpolating a piece of constant acceleration A1 errs by at most A1 h^2 / 8 in height, so
//    a jump by at most A1 h^2 / (4 w): the coach's A1 w by h^2 / (4 w^2) relative, either way.
// lo and hi: the ratio sampled over the ratio by hand is within [lo, hi].
static void shoes_snap_bound(double h, double w, double* lo, double* hi) {
  double v0 = A1 * u_cross(0.0), jt = v0 + A1 * w / 2, quad = A1 * h * h / (4 * w);
  double ec = quad / (A1 * w);
  *lo = (1 - v0 / jt * (h / (2 * w) + 1.0 / 40) - quad / jt) / (1 + ec);
  *hi = (1 + quad / jt) / (1 - ec);
}

// Bound on the relative error of the sampled slowdown ratio: a crossing of a level where the
// curve moves at speed v with acceleration a is off by at most a h^2 / (8 v) (the height error
// of the interpolation over the speed), twice per T (band_top and band_bottom). The slowed
// trainee moves through the band at half the speed with a quarter of the acceleration, over
// twice the time: its relative error is a quarter of the coach's.
static double slowdown_bound(double h, double top, double bot) {
  double tc = u_cross(top) - u_cross(bot);
  double ec = A1 * h * h / 8 * (1 / (A1 * u_cross(top)) + 1 / (A1 * u_cross(bot))) / tc;
  double et = ec / 4;
  return (1 + ec) / (1 - et) - 1;
}

// The same with the clipping of the time measures (both bodies read z < 0 as 0): the half-speed
// trainee and the coach both go under the floor, and the segment that crosses band_bottom may
// end on a state under it, read on the floor: that crossing comes up to h late, for either body
// and independently. With e_top the smooth bound above at band_top, the ratio over 0.5 is within
// [(Tc - e) / (Tt + h), (Tc + h) / (Tt - e)] / (Tc / Tt).
static double slowdown_bound_clipped(double h, double top, double bot) {
  double tc = u_cross(top) - u_cross(bot), tt = 2 * tc;
  double e = A1 * h * h / 8 / (A1 * u_cross(top));
  double up = (1 + h / tc) / (1 - e / tt) - 1, down = 1 - (1 - e / tc) / (1 + h / tt);
  return fmax(up, down);
}

// ---------------------------------------------------------------- tests

// A trace every side of which has the same events: from T_START = 0.8 s (the right foot in
// its swing, the left in the middle of a stance that started before the trace: no touchdown)
// to T_END = 4.0 s (the right foot at its swing's apex, the left in a stance that runs to the
// end, at least 0.05 s for every trainee at every rate: no lift-off), the right foot has 3
// lift-offs and 3 touchdowns, the left foot 3 and 3.
#define N_LIFTOFF 6
#define N_TOUCHDOWN 6

// trainee == coach: every measure exactly neutral, the same data on both sides of each ratio
static void test_identity(void) {
  int n;
  double* t = uniform_times(100, 0, &n);
  ct_walk_artifacts a = measure(TR_SAME, t, n);
  printf("identity: delay %g ms, snap %.17g, slowdown %.17g, events %d / %d / %d\n",
         a.liftoff_delay_crossing_ms, a.liftoff_snap_ratio, a.touchdown_slowdown_ratio,
         a.liftoff_events, a.snap_events, a.slowdown_events);
  CT_CHECK(a.liftoff_delay_crossing_ms == 0);
  CT_CHECK(a.liftoff_snap_ratio == 1);
  CT_CHECK(a.touchdown_slowdown_ratio == 1);
  CT_CHECK(a.liftoff_events == N_LIFTOFF);
  CT_CHECK(a.snap_events == N_LIFTOFF);
  CT_CHECK(a.slowdown_events == N_TOUCHDOWN);
  free(t);
  // irregular states: still exactly neutral, with the same events
  t = irregular_times(0.0005, 0.01, &n);
  a = measure(TR_SAME, t, n);
  CT_CHECK(a.liftoff_delay_crossing_ms == 0);
  CT_CHECK(a.liftoff_snap_ratio == 1);
  CT_CHECK(a.touchdown_slowdown_ratio == 1);
  CT_CHECK(a.liftoff_events == N_LIFTOFF && a.slowdown_events == N_TOUCHDOWN);
  free(t);
}

// trainee = coach 20 ms later. With 20 ms a multiple of the spacing (100, 200, 1000 Hz, at any
// phase) the trainee's states are the coach's two, four, twenty states later (to rounding), so
// its crossings, spans and jumps are the coach's shifted: 20 ms and ratios 1 to rounding
// (1e-6 ms, 1e-9). At irregular times (steps 0.5-10 ms) each crossing of contact_height is off
// by at most A1 h^2 / (8 v) = 0.07 ms (v = 0.27 m/s there), each jump by h^2 / (4 w^2) = 1 %
// of itself, each band crossing by at most 0.1 ms over T = 90 ms: 0.5 ms, 0.02 and 0.005.
static void test_delay(void) {
  const double rates[3] = {100, 200, 1000}, phases[2] = {0, 0.0037};
  int n;
  double* t;
  ct_walk_artifacts a;
  for (int r = 0; r < 3; r++)
    for (int p = 0; p < 2; p++) {
      t = uniform_times(rates[r], phases[p], &n);
      a = measure(TR_DELAY, t, n);
      CT_CHECK_NEAR(a.liftoff_delay_crossing_ms, 1e3 * DELAY, 1e-6);
      CT_CHECK_NEAR(a.liftoff_snap_ratio, 1, 1e-9);
      CT_CHECK_NEAR(a.touchdown_slowdown_ratio, 1, 1e-9);
      CT_CHECK(a.liftoff_events == N_LIFTOFF && a.slowdown_events == N_TOUCHDOWN);
      free(t);
    }
  t = irregular_times(0.0005, 0.01, &n);
  a = measure(TR_DELAY, t, n);
  printf("delayed 20 ms, irregular states: delay %.4f ms, snap %.5f, slowdown %.5f\n",
         a.liftoff_delay_crossing_ms, a.liftoff_snap_ratio, a.touchdown_slowdown_ratio);
  CT_CHECK_NEAR(a.liftoff_delay_crossing_ms, 1e3 * DELAY, 0.5);
  CT_CHECK_NEAR(a.liftoff_snap_ratio, 1, 0.02);
  CT_CHECK_NEAR(a.touchdown_slowdown_ratio, 1, 0.005);
  CT_CHECK(a.liftoff_events == N_LIFTOFF && a.slowdown_events == N_TOUCHDOWN);
  free(t);
}

// the magnetic shoes: trainee = max(coach, 0), held on the floor while the coach is under it,
// then following it. The same crossing of contact_height (above the floor they are one curve),
// a snap of (v0 + A1 w / 2) / (A1 w) = 3.8 by hand. At 200 Hz from the dip's centre, the floor
// crossing (0.165 s after it, on the w / 20 grid of the peak search too) and every x - w, x,
// x + w of the coach's constant jump fall on states: the sampled ratio is the analytic one to
// rounding. (0.165 s is not on a 10 ms grid: a coarser peak search would miss the apex.)
static void test_shoes(void) {
  ct_metrics_def def = ct_default_metrics_def();
  double by_hand = shoes_snap_by_hand(def.window);
  double brute = shoes_snap_brute(def.window, def.contact_height);
  int n;
  double* t = uniform_times(200, 0, &n);
  ct_walk_artifacts a = measure(TR_SHOES, t, n);
  printf("shoes: snap %.9f (by hand %.9f, definition on the curves %.9f), delay %g ms, "
         "slowdown %.9f\n", a.liftoff_snap_ratio, by_hand, brute, a.liftoff_delay_crossing_ms,
         a.touchdown_slowdown_ratio);
  CT_CHECK_NEAR(by_hand, 3.8, 1e-12);             // sqrt(2 A1 DEPTH) = 0.2475 m/s
  CT_CHECK_NEAR(brute, by_hand, 1e-3);            // the 1e-5 s grid: 1e-5 v0 / w / J = 2e-4
  CT_CHECK(a.liftoff_snap_ratio > 1);
  CT_CHECK_NEAR(a.liftoff_snap_ratio, by_hand, 1e-9);
  CT_CHECK_NEAR(a.liftoff_delay_crossing_ms, 0, 1e-9);
  // the descent is the coach's down to the floor (band_bottom 1 mm is above it)
  CT_CHECK_NEAR(a.touchdown_slowdown_ratio, 1, 1e-9);
  CT_CHECK(a.liftoff_events == N_LIFTOFF && a.snap_events == N_LIFTOFF);
  CT_CHECK(a.slowdown_events == N_TOUCHDOWN);
  free(t);
}

// a trainee crossing the whole band at half the coach's speed (the time warp of slow_lag):
// slowdown 1/2; it then holds a lag of LAG = 200 ms through its stance, so its lift-off is the
// coach's 200 ms later with the same snap. At 1000 Hz the interpolation moves the band
// crossings by at most 2e-6 s over T = 90 / 181 ms (slowdown_bound): 1e-4.
static void test_slowdown(void) {
  ct_metrics_def def = ct_default_metrics_def();
  int n;
  double* t = uniform_times(1000, 0, &n);
  ct_walk_artifacts a = measure(TR_SLOW, t, n);
  printf("half-speed descent: slowdown %.6f (bound %.1e), delay %.4f ms, snap %.6f, "
         "events %d / %d\n", a.touchdown_slowdown_ratio,
         slowdown_bound(1e-3, def.band_top, def.band_bottom), a.liftoff_delay_crossing_ms,
         a.liftoff_snap_ratio, a.liftoff_events, a.slowdown_events);
  CT_CHECK_NEAR(a.touchdown_slowdown_ratio, 0.5, 1e-4);
  CT_CHECK(a.slowdown_events == N_TOUCHDOWN);
  CT_CHECK_NEAR(a.liftoff_delay_crossing_ms, 1e3 * LAG, 1e-6);
  CT_CHECK_NEAR(a.liftoff_snap_ratio, 1, 1e-9);
  CT_CHECK(a.liftoff_events == N_LIFTOFF);
  free(t);
}

// no events: a flat curve floating above contact_height, one always in contact (a stance
// without crossings), and traces too short to hold anything
static void test_no_events(void) {
  const trainee_kind kinds[2] = {TR_FLOAT, TR_BURIED};
  int n;
  double* t = uniform_times(100, 0, &n);
  for (int k = 0; k < 2; k++) {
    ct_walk_artifacts a = measure(kinds[k], t, n);
    CT_CHECK(a.liftoff_events == 0 && a.snap_events == 0 && a.slowdown_events == 0);
    CT_CHECK(a.liftoff_delay_crossing_ms == 0);
    CT_CHECK(a.liftoff_snap_ratio == 0);
    CT_CHECK(a.touchdown_slowdown_ratio == 0);
  }
  for (int m = 0; m <= 2; m++) {   // n < 3: nothing
    ct_walk_artifacts a = measure(TR_SAME, t, m);
    CT_CHECK(a.liftoff_events == 0 && a.slowdown_events == 0);
    CT_CHECK(a.liftoff_snap_ratio == 0 && a.touchdown_slowdown_ratio == 0);
  }
  free(t);
}

// Stability under sampling: the shoes' snap and the half-speed slowdown at 25, 100, 200 and
// 1000 Hz, each at two phases (the states on the dip's centre, and 3.7 ms off it), and at
// irregular times (steps 0.5-10 ms, as the walker's adaptive steps). Tolerances: the bounds of
// shoes_snap_bound and slowdown_bound for the largest spacing h, not a fixed percentage,
// because the snap's error is first order in h / w: the trainee's velocity step is smeared
// over one state interval, which is 0.8 w at 25 Hz (bounds: snap -3.1 % .. +0.0 % at 1000 Hz,
// -6.8 % .. +0.3 % at 200 Hz, -12.0 % .. +1.3 % at 100 Hz and with steps up to 10 ms, -49 % ..
// +24 % at 25 Hz; slowdown_bound_clipped 45 % at 25 Hz, 11 % at 100 Hz, 1.1 % at 1000 Hz). Measured: the slowdown within
// 1.2 % of 0.5 at 100 Hz and finer, 13 % high at 25 Hz (the clipping, below); the snap within 0.7 % of 3.8 at 1000 Hz, 2.9 % at
// 200 Hz, 6.2 % at 100 Hz and 4.1 % at irregular times, always below it (the smeared step),
// but 27-31 % below it at 25 Hz: with a 50 ms window a 25 Hz trace cannot resolve the snap.
// The spread of the snap over the runs with h <= 10 ms (6.6 %) is printed, not checked beyond
// the bounds: it depends on where the floor crossing falls between two states.
// The time measures read both bodies clipped at the floor (ct_walkmetrics.h): the shoes, a
// trainee that only respects the floor, then get a delay of exactly 0 and a slowdown of exactly
// 1 at every sampling (unclipped, its slowdown read 0.83-0.84 at 25 Hz: the segment crossing
// band_bottom ended on the floor for the trainee, under it for the coach). The price is the
// half-speed trainee, which goes under the floor as its coach does: its slowdown is within
// slowdown_bound_clipped (up to one spacing h late at band_bottom, per body), 13 % high at 25 Hz.
static void test_sampling(void) {
  const double rates[4] = {25, 100, 200, 1000}, phases[2] = {0, 0.0037};
  ct_metrics_def def = ct_default_metrics_def();
  double by_hand = shoes_snap_by_hand(def.window), lo, hi;
  double fine_min = INFINITY, fine_max = -INFINITY;   // snap over the runs with h <= 10 ms
  for (int r = 0; r <= 4; r++)
    for (int p = 0; p < 2; p++) {
      int n;
      double h, *t;
      ct_walk_artifacts shoes, slow;
      if (r == 4 && p == 1) continue;
      if (r < 4) {
        t = uniform_times(rates[r], phases[p], &n);
        h = 1 / rates[r];
      } else {
        t = irregular_times(0.0005, 0.01, &n);
        h = 0;
        for (int i = 1; i < n; i++) h = fmax(h, t[i] - t[i - 1]);
      }
      shoes = measure(TR_SHOES, t, n);
      slow = measure(TR_SLOW, t, n);
      shoes_snap_bound(h, def.window, &lo, &hi);
      printf("sampling %s h %4.1f ms phase %.4f s: snap %.4f (%+5.1f %%, bound %+.1f .. %+.1f %%), "
             "slowdown %.5f (%+.2f %%, bound %.2f %%), shoes delay %+.3f ms, shoes slowdown %.4f\n",
             r < 4 ? "uniform  " : "irregular", 1e3 * h, r < 4 ? phases[p] : 0.0,
             shoes.liftoff_snap_ratio, 100 * (shoes.liftoff_snap_ratio / by_hand - 1),
             100 * (lo - 1), 100 * (hi - 1), slow.touchdown_slowdown_ratio,
             100 * (slow.touchdown_slowdown_ratio / 0.5 - 1),
             100 * slowdown_bound_clipped(h, def.band_top, def.band_bottom),
             shoes.liftoff_delay_crossing_ms, shoes.touchdown_slowdown_ratio);
      CT_CHECK(shoes.liftoff_snap_ratio >= lo * by_hand);
      CT_CHECK(shoes.liftoff_snap_ratio <= hi * by_hand);
      CT_CHECK(fabs(slow.touchdown_slowdown_ratio / 0.5 - 1) <=
               slowdown_bound_clipped(h, def.band_top, def.band_bottom) + 1e-9);
      CT_CHECK(shoes.touchdown_slowdown_ratio == 1);
      CT_CHECK(fabs(shoes.liftoff_delay_crossing_ms) < 1e-9);
      CT_CHECK(shoes.liftoff_events == N_LIFTOFF && slow.slowdown_events == N_TOUCHDOWN);
      if (h <= 0.01 + 1e-12) {
        fine_min = fmin(fine_min, shoes.liftoff_snap_ratio);
        fine_max = fmax(fine_max, shoes.liftoff_snap_ratio);
        // the floor crossing is 19.1 ms before that of contact_height: at h <= 10 ms the
        // segment crossing contact_height is the coach's own, the delay exactly 0
        CT_CHECK(fabs(shoes.liftoff_delay_crossing_ms) < 1e-9);
      }
      free(t);
    }
  printf("sampling: snap over h <= 10 ms from %.4f to %.4f (spread %.1f %%)\n", fine_min, fine_max,
         100 * (fine_max / fine_min - 1));
}

int main(void) {
  test_identity();
  test_delay();
  test_shoes();
  test_slowdown();
  test_no_events();
  test_sampling();
  return ct_test_finish("test_artifacts");
}
