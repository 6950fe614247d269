// test_gaitevents.c: the gait-event rule of ct_gaitevents.h on small hand-made series whose
// events are known: stance periods with the merge (< 0.1 s) and drop (< 0.05 s) spans, the
// lift-off from the period's own minimum, the touchdowns and lift-offs of a series in one
// call, the nearest-event matching within 0.25 s, the lag before a touchdown, for the frame
// rule; the interpolated crossings, merging, start of rise and ends of the trace, for the
// trace rule.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/walk/ct_gaitevents.h"
#include "ct_test.h"

static double array_z(const void* ctx, int k) { return ((const double*)ctx)[k]; }

static ct_gait_frames frames_of(const double* z, int n, double dt) {
  ct_gait_frames s;
  s.z = array_z;
  s.ctx = z;
  s.n = n;
  s.dt = dt;
  return s;
}

static void test_constants(void) {
  // the rule's spans, as docs/metrics.md states them
  CT_CHECK(CT_GAIT_MIN_STANCE_S == 0.05 && CT_GAIT_MIN_SWING_S == 0.1);
  CT_CHECK(CT_GAIT_MATCH_S == 0.25);
  CT_CHECK(CT_GAIT_LAG_THRESHOLD_M == 0.001 && CT_GAIT_LAG_SPAN_S == 0.3);
  CT_CHECK(ct_gait_span_frames(0.05, 0.01) == 5 && ct_gait_span_frames(0.1, 0.01) == 10);
  CT_CHECK(ct_gait_span_frames(0.25, 0.04) == 7);   // 6.25 frames: rounded up
}

// 100 frames at 100 fps: a stance [10, 50) with a 5-frame lift at 30-34 (merged), a 3-frame
// touch at 80-82 (dropped)
static void test_frame_stances(void) {
  double z[100] = {0};
  int st[CT_GAIT_MAX_EVENTS], en[CT_GAIT_MAX_EVENTS], np;
  ct_gait_frames s = frames_of(z, 100, 0.01);
  for (int k = 0; k < 100; k++) z[k] = 0.05;
  for (int k = 10; k < 50; k++) z[k] = 0.0;
  for (int k = 30; k < 35; k++) z[k] = 0.05;
  for (int k = 80; k < 83; k++) z[k] = 0.0;
  np = ct_gait_frame_stances(&s, 0.005, st, en);
  CT_CHECK(np == 1);
  CT_CHECK(st[0] == 10 && en[0] == 50);
  // a lift of exactly 10 frames (0.1 s) is not merged
  for (int k = 30; k < 40; k++) z[k] = 0.05;
  np = ct_gait_frame_stances(&s, 0.005, st, en);
  CT_CHECK(np == 2 && st[0] == 10 && en[0] == 30 && st[1] == 40 && en[1] == 50);
  // a touch of exactly 5 frames (0.05 s) is kept
  for (int k = 80; k < 85; k++) z[k] = 0.0;
  np = ct_gait_frame_stances(&s, 0.005, st, en);
  CT_CHECK(np == 3 && st[2] == 80 && en[2] == 85);
  // nothing below h: no stance
  for (int k = 0; k < 100; k++) z[k] = 0.05;
  CT_CHECK(ct_gait_frame_stances(&s, 0.005, st, en) == 0);
}

static void test_frame_liftoff(void) {
  double z[60] = {0};
  ct_gait_frames s = frames_of(z, 60, 0.01);
  for (int k = 0; k < 60; k++) z[k] = k < 10 || k >= 50 ? 0.05 : 0.0;
  // the two lowest frames 40 and 42: the last one counts, so the rise at 41 does not; from
  // 45 the foot is 4 mm up (still in contact at h = 5 mm) but 6 mm above its -2 mm minimum
  z[40] = z[42] = -0.002;
  z[41] = 0.004;
  for (int k = 45; k < 50; k++) z[k] = 0.004;
  CT_CHECK(ct_gait_frame_liftoff(&s, 10, 50, 0.005) == 45);
  // without the dip, the lift-off is the first frame above h
  z[40] = z[42] = 0;
  CT_CHECK(ct_gait_frame_liftoff(&s, 10, 50, 0.005) == 50);
  // a stance that runs to the end of the series has none
  CT_CHECK(ct_gait_frame_liftoff(&s, 10, 60, 0.005) == -1);
}

// the events of the stances in one call: a stance from frame 0 (no touchdown seen, lift-off
// at 20), one at 40 with a dip (lift-off from its -2 mm minimum at 55), one to the end (no
// lift-off); the same frames as ct_gait_frame_stances and ct_gait_frame_liftoff give
static void test_frame_events(void) {
  double z[100] = {0};
  int st[CT_GAIT_MAX_EVENTS], en[CT_GAIT_MAX_EVENTS], np;
  ct_gait_frame_stance ev[CT_GAIT_MAX_EVENTS];
  ct_gait_frames s = frames_of(z, 100, 0.01);
  for (int k = 0; k < 100; k++) z[k] = k < 20 || (k >= 40 && k < 60) || k >= 90 ? 0.0 : 0.05;
  z[50] = -0.002;
  for (int k = 55; k < 60; k++) z[k] = 0.004;
  np = ct_gait_frame_events(&s, 0.005, ev);
  CT_CHECK(np == 3);
  CT_CHECK(ev[0].start == 0 && ev[0].end == 20 && ev[0].touchdown == -1 && ev[0].liftoff == 20);
  CT_CHECK(ev[1].start == 40 && ev[1].end == 60 && ev[1].touchdown == 40 && ev[1].liftoff == 55);
  CT_CHECK(ev[2].start == 90 && ev[2].end == 100 && ev[2].touchdown == 90 && ev[2].liftoff == -1);
  CT_CHECK(ct_gait_frame_stances(&s, 0.005, st, en) == np);
  for (int i = 0; i < np; i++) {
    CT_CHECK(ev[i].start == st[i] && ev[i].end == en[i]);
    CT_CHECK(ev[i].liftoff == ct_gait_frame_liftoff(&s, st[i], en[i], 0.005));
  }
  // a short touch (3 frames < 0.05 s) is no stance, so neither a touchdown nor a lift-off
  for (int k = 0; k < 100; k++) z[k] = k >= 30 && k < 33 ? 0.0 : 0.05;
  CT_CHECK(ct_gait_frame_events(&s, 0.005, ev) == 0);
}

static void test_frame_nearest(void) {
  const int list[4] = {-1, 10, 20, 30};
  const int td[2] = {0, 3};
  CT_CHECK(ct_gait_frame_nearest(list, 4, 24, 5, 0) == 20);
  CT_CHECK(ct_gait_frame_nearest(list, 4, 25, 5, 0) == 20);   // a tie: the earlier
  CT_CHECK(ct_gait_frame_nearest(list, 4, 26, 5, 0) == 30);
  CT_CHECK(ct_gait_frame_nearest(list, 4, 25, 4, 0) == -1);   // none within 4 frames
  CT_CHECK(ct_gait_frame_nearest(list, 4, 0, 3, 0) == -1);    // a missing event never matches
  CT_CHECK(ct_gait_frame_nearest(td, 2, 1, 5, 0) == 0);
  CT_CHECK(ct_gait_frame_nearest(td, 2, 1, 5, 1) == 3);       // touchdowns need frame >= 1
}

static void test_frame_lag(void) {
  double zt[30] = {0}, zc[30] = {0};
  ct_gait_frames t = frames_of(zt, 30, 0.01), c = frames_of(zc, 30, 0.01);
  for (int k = 0; k < 30; k++) zt[k] = zc[k] = 0.0;
  for (int k = 15; k < 20; k++) zt[k] = 0.002;   // 2 mm above the coach before touchdown
  zt[14] = 0.0005;                               // within the 1 mm threshold
  CT_CHECK(ct_gait_frame_lag_start(&t, &c, 20) == 15);
  CT_CHECK(ct_gait_frame_lag_start(&t, &c, 14) == 14);   // the frame before does not lag
  // the search goes back at most 0.3 s: 2 frames of 0.125 s
  t.dt = c.dt = 0.125;
  CT_CHECK(ct_gait_frame_lag_start(&t, &c, 20) == 18);
}

// the trace rule: crossings interpolated between states at uneven times
static void test_trace(void) {
  const double t[13] = {0.0, 0.1, 0.2, 0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 0.72, 0.74, 0.8, 1.0};
  const double z[13] = {0.02, 0.0, 0.0, 0.0, 0.02, 0.0, 0.0, 0.02, 0.02, 0.0, 0.02, 0.02, 0.02};
  ct_gait_stance st[CT_GAIT_MAX_EVENTS];
  ct_gait_trace s;
  int np;
  s.t = t;
  s.z = z;
  s.stride = 1;
  s.col = 0;
  s.n = 13;
  s.clip = 0;
  CT_CHECK_NEAR(ct_gait_trace_cross(&s, 1, 0.01), 0.05, 1e-15);
  CT_CHECK_NEAR(ct_gait_trace_cross(&s, 2, 0.01), 0.15, 1e-15);   // flat: the midpoint
  CT_CHECK_NEAR(ct_gait_trace_at(&s, 0.325), 0.01, 1e-15);
  CT_CHECK(ct_gait_trace_at(&s, -1) == 0.02 && ct_gait_trace_at(&s, 2) == 0.02);
  // [0.05, 0.325] and [0.375, 0.55] merged (a 0.05 s lift); [0.71, 0.73] dropped (0.02 s)
  np = ct_gait_trace_stances(&s, 0.01, st);
  CT_CHECK(np == 1);
  CT_CHECK_NEAR(st[0].touchdown, 0.05, 1e-12);
  CT_CHECK_NEAR(st[0].liftoff, 0.55, 1e-12);
  CT_CHECK(st[0].touchdown_i == 1);
  CT_CHECK(st[0].rise == 0.5);   // the last lowest state before the lift-off
}

// stances at the ends of a trace, the clip at the floor, the matching
static void test_trace_ends(void) {
  double t[11], z[22];
  ct_gait_stance st[CT_GAIT_MAX_EVENTS];
  ct_gait_trace s;
  int np;
  for (int i = 0; i < 11; i++) {
    t[i] = 0.1 * i;
    z[2 * i] = i >= 3 && i <= 6 ? 0.02 : -0.01;   // column 0: down, up, down to the end
    z[2 * i + 1] = 0.05;                          // column 1: never down
  }
  s.t = t;
  s.z = z;
  s.stride = 2;
  s.col = 0;
  s.n = 11;
  s.clip = 0;
  np = ct_gait_trace_stances(&s, 0.005, st);
  CT_CHECK(np == 2);
  CT_CHECK(st[0].touchdown == -1 && st[1].liftoff == -1);
  CT_CHECK_NEAR(st[0].liftoff, 0.2 + 0.1 * 0.5, 1e-12);   // -0.01 -> 0.02 crosses 5 mm halfway
  CT_CHECK_NEAR(st[1].touchdown, 0.6 + 0.1 * 0.5, 1e-12);
  CT_CHECK(st[0].rise == t[2]);   // every state equally low: the last one
  // clipped, the heights below the floor read 0
  s.clip = 1;
  CT_CHECK(ct_gait_trace_z(&s, 0) == 0 && ct_gait_trace_z(&s, 3) == 0.02);
  CT_CHECK_NEAR(ct_gait_trace_cross(&s, 3, 0.005), 0.2 + 0.1 * 0.25, 1e-12);
  s.col = 1;
  CT_CHECK(ct_gait_trace_stances(&s, 0.005, st) == 0);
  {
    // matching: the nearest within 0.25 s, the earlier of a tie, never a missing event
    ct_gait_stance m[3];
    memset(m, 0, sizeof(m));
    m[0].liftoff = 0.25;
    m[1].liftoff = 0.75;
    m[2].liftoff = -1;
    m[0].touchdown = -1;
    m[1].touchdown = 0.5;
    m[2].touchdown = 1.0;
    CT_CHECK(ct_gait_trace_match(m, 3, CT_GAIT_LIFTOFF, 0.5) == 0);
    CT_CHECK(ct_gait_trace_match(m, 3, CT_GAIT_LIFTOFF, 0.625) == 1);
    CT_CHECK(ct_gait_trace_match(m, 3, CT_GAIT_LIFTOFF, 1.25) == -1);
    CT_CHECK(ct_gait_trace_match(m, 3, CT_GAIT_LIFTOFF, -1) == -1);
    CT_CHECK(ct_gait_trace_match(m, 3, CT_GAIT_TOUCHDOWN, 0.0) == -1);
    CT_CHECK(ct_gait_trace_match(m, 3, CT_GAIT_TOUCHDOWN, 0.875) == 2);
  }
}

int main(void) {
  test_constants();
  test_frame_stances();
  test_frame_liftoff();
  test_frame_events();
  test_frame_nearest();
  test_frame_lag();
  test_trace();
  test_trace_ends();
  return ct_test_finish("test_gaitevents");
}
