// test_kink.c: the window-free measure of the magnetic shoes and of a hard touchdown (the
// velocity jump across one frame interval, ct_gait_frame_kink, and the kink ratios of
// ct_walk_metrics_compute; docs/metrics.md, "Kinks") on SYNTHETIC curves sampled at 25 Hz to
// 1 kHz, whose answers are known:
//   - a kink (rest, then a rise at v; a descent at v, then rest) reads v, whatever the rate and
//     wherever the kink falls between two samples;
//   - a rise with continuous velocity (constant acceleration a over tau from rest, then v = a
//     tau) reads at most 2 dt a, which vanishes as the frames get finer.
// The gait: the coach's foot is a triangle wave through the floor (down and up at V, DEPTH
// below the floor at the dip, period P); the magnetic-shoes trainee is max(coach, 0) (held on
// the floor until the coach comes up through it, then following it); the smooth trainee is a
// smooth maximum of the same two, EPS ln(1 + exp(coach / EPS)), whose velocity is continuous.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/walk/ct_gaitevents.h"
#include "ct/walk/ct_walkmetrics.h"
#include "ct_test.h"

#define V 0.25        // m/s, the coach's vertical speed down and up
#define DEPTH 0.04    // m, how far the coach's foot goes through the floor
#define P 1.0         // s, gait cycle
#define EPS 0.005     // m, the smooth maximum's scale: max |z''| = V^2 / (4 EPS) = 3.1 m/s^2
#define DURATION 4.0  // s

static const double rates[] = {25, 50, 100, 200, 400, 1000};
#define NRATES (int)(sizeof(rates) / sizeof(rates[0]))

static double array_z(const void* ctx, int k) { return ((const double*)ctx)[k]; }

// ---------------------------------------------------------------- the rule's jump

// a kink at t0 from rest to speed v (v < 0: a descent at -v to rest at t0), the smooth rise of
// acceleration a over tau from t0 (kind 1), sampled at rate over 1 s
static double curve(int kind, double t, double t0, double v, double tau) {
  double u = t - t0, a = v / tau;
  if (kind == 0) return fmax(0, v * u);   // v < 0: a descent at -v, at rest from t0
  if (u <= 0) return 0;
  if (u <= tau) return 0.5 * a * u * u;
  return v * (u - 0.5 * tau);
}

static void test_rule(void) {
  double* z = malloc(sizeof(double) * 1001);
  int ok_kink = 1, ok_stop = 1, ok_smooth = 1, shrinks = 1, at_ok = 1;
  double prev = INFINITY;
  for (int r = 0; r < NRATES; r++) {
    double dt = 1 / rates[r], worst = 0;
    int n = (int)(rates[r] + 0.5) + 1;
    ct_gait_frames s = {array_z, z, n, dt};
    for (int ph = 0; ph < 7; ph++) {
      double t0 = 0.5 + ph * dt / 7;   // the kink anywhere between two samples
      int at;
      for (int k = 0; k < n; k++) z[k] = curve(0, k * dt, t0, V, 0);
      ok_kink &= fabs(ct_gait_frame_kink(&s, 1, n - 3, &at) - V) < 1e-9;
      at_ok &= at * dt <= t0 + 1e-12 && t0 <= (at + 1) * dt + 1e-12;   // [k, k + 1] holds it
      for (int k = 0; k < n; k++) z[k] = curve(0, k * dt, t0, -V, 0);   // a stop
      ok_stop &= fabs(ct_gait_frame_kink(&s, 1, n - 3, NULL) - V) < 1e-9;
      for (int k = 0; k < n; k++) z[k] = curve(1, k * dt, t0, V, 0.1);
      worst = fmax(worst, ct_gait_frame_kink(&s, 1, n - 3, NULL));
    }
    ok_smooth &= worst <= 2 * dt * V / 0.1 + 1e-12;
    shrinks &= worst < prev;
    prev = worst;
    printf("%4.0f Hz: kink %.4f m/s, smooth rise %.4f m/s (bound %.4f)\n", rates[r], V, worst,
           2 * dt * V / 0.1);
  }
  CT_CHECK(ok_kink);
  CT_CHECK(at_ok);
  CT_CHECK(ok_stop);
  CT_CHECK(ok_smooth);
  CT_CHECK(shrinks);
  CT_CHECK(prev < 0.03 * V);   // at 1 kHz a smooth rise reads smooth
  // an empty range
  {
    int at = 7;
    ct_gait_frames s = {array_z, z, 3, 0.01};
    CT_CHECK(ct_gait_frame_kink(&s, 1, 5, &at) == 0 && at == -1);
  }
  free(z);
}

static void test_cross(void) {
  const double z[6] = {0, 0.002, 0.006, 0.01, 0.004, 0.0};
  ct_gait_frames s = {array_z, z, 6, 0.01};
  CT_CHECK(ct_gait_frame_cross(&s, 0, 6, 0.005, 1) == 2);
  CT_CHECK(ct_gait_frame_cross(&s, 0, 6, 0.005, -1) == 4);
  CT_CHECK(ct_gait_frame_cross(&s, 0, 6, 0.02, 1) == -1);
  CT_CHECK(ct_gait_frame_lowest(&s, 0, 6, 0) == 0 && ct_gait_frame_lowest(&s, 0, 6, 1) == 5);
  CT_CHECK(fabs(ct_gait_frame_secant(&s, 1) - 0.4) < 1e-12);
}

// ---------------------------------------------------------------- the ratios on frames

typedef enum { T_SHOES, T_SMOOTH, T_SAME } trainee_kind;

static double coach_z(int side, double t) {
  double u = t - 0.3 - 0.5 * side;
  u -= P * floor(u / P + 0.5);   // [-P/2, P/2): the dip at 0
  return -DEPTH + V * fabs(u);
}

static double trainee_z(trainee_kind k, double zc) {
  if (k == T_SHOES) return fmax(zc, 0);
  if (k == T_SMOOTH) return EPS * log1p(exp(zc / EPS));
  return zc;
}

static ct_walk_metrics measure(trainee_kind kind, double rate, double phase) {
  int n = (int)(DURATION * rate);
  ct_walk_frame* fr = calloc((size_t)n, sizeof(ct_walk_frame));
  ct_metrics_def def = ct_default_metrics_def();
  ct_walk_metrics m;
  for (int k = 0; k < n; k++) {
    double t = k / rate + phase;
    fr[k].t = t;
    for (int side = 0; side < 2; side++) {
      double zc = coach_z(side, t);
      for (int p = 0; p < 4; p++) {
        fr[k].pz[1][side][p] = zc;
        fr[k].pz[0][side][p] = trainee_z(kind, zc);
      }
      fr[k].geo[0][side] = fr[k].geo[1][side] = def.margin;
    }
  }
  ct_walk_metrics_compute(&def, fr, n, 1 / rate, &m);
  free(fr);
  return m;
}

static void test_ratios(void) {
  int shoes_ok = 1, shrinks = 1, events = 1, same_ok = 1;
  double prev_lo = INFINITY, prev_td = INFINITY;
  for (int r = 0; r < NRATES; r++) {
    double worst_lo = 0, worst_td = 0;
    for (int ph = 0; ph < 5; ph++) {
      double phase = ph / (5 * rates[r]);
      ct_walk_metrics a = measure(T_SHOES, rates[r], phase);
      ct_walk_metrics b = measure(T_SMOOTH, rates[r], phase);
      ct_walk_metrics c = measure(T_SAME, rates[r], phase);
      // the shoes: the coach's own speed gained at lift-off and lost at touchdown
      shoes_ok &= fabs(a.liftoff_kink_ratio - 1) < 1e-6 && fabs(a.touchdown_kink_ratio - 1) < 1e-6;
      events &= a.liftoff_kink_events >= 6 && a.touchdown_kink_events >= 6 &&
                b.liftoff_kink_events >= 6 && b.touchdown_kink_events >= 6;
      // the trainee that is the coach reads what the coach reads of itself
      same_ok &= fabs(c.liftoff_kink_ratio - c.coach_liftoff_kink_ratio) < 1e-9 &&
                 fabs(c.touchdown_kink_ratio - c.coach_touchdown_kink_ratio) < 1e-9;
      worst_lo = fmax(worst_lo, b.liftoff_kink_ratio);
      worst_td = fmax(worst_td, b.touchdown_kink_ratio);
      if (ph == 0)
        printf("%4.0f Hz: shoes %.3f / %.3f, smooth %.3f / %.3f, coach's own (its dip is a "
               "kink) %.3f / %.3f\n",
               rates[r], a.liftoff_kink_ratio, a.touchdown_kink_ratio, b.liftoff_kink_ratio,
               b.touchdown_kink_ratio, a.coach_liftoff_kink_ratio, a.coach_touchdown_kink_ratio);
    }
    shrinks &= worst_lo < prev_lo && worst_td < prev_td;
    prev_lo = worst_lo;
    prev_td = worst_td;
  }
  CT_CHECK(shoes_ok);
  CT_CHECK(events);
  CT_CHECK(same_ok);
  CT_CHECK(shrinks);
  // at 1 kHz the smooth trainee reads smooth: 2 dt max|z''| / V = 0.025
  CT_CHECK(prev_lo < 0.05 && prev_td < 0.05);
  // the triangle coach's dip is itself a kink of 2 V: it reads 2 over its own speed V
  {
    ct_walk_metrics a = measure(T_SHOES, 1000, 0);
    CT_CHECK(fabs(a.coach_liftoff_kink_ratio - 2) < 1e-6);
  }
}

int main(void) {
  test_rule();
  test_cross();
  test_ratios();
  return ct_test_finish("test_kink");
}
