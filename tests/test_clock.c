// test_clock.c: the one clock and the one pi (ct_clock.h): ct_clock_s reads CLOCK_MONOTONIC in
// seconds (it lies between two direct reads of that clock), never goes back, advances with a
// sub-millisecond resolution, and measures a known sleep within generous bounds; CT_PI is the
// double nearest pi, the same value as MuJoCo's mjPI.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <time.h>

#include <mujoco/mujoco.h>

#include "ct/base/ct_clock.h"
#include "ct_test.h"

static double raw_monotonic(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// the value is CLOCK_MONOTONIC in seconds: bracketed by two direct reads of that clock
static void test_is_monotonic_clock(void) {
  int outside = 0;
  for (int k = 0; k < 1000; k++) {
    double a = raw_monotonic(), c = ct_clock_s(), b = raw_monotonic();
    // 1e-7 s: the rounding of a double of about 1e6 s is far smaller
    if (!(c >= a - 1e-7 && c <= b + 1e-7)) outside++;
  }
  CT_CHECK(outside == 0);
  CT_CHECK(isfinite(ct_clock_s()) && ct_clock_s() >= 0);
}

// never decreasing over many consecutive reads, and it advances in steps below 1 ms
static void test_monotonic_and_resolution(void) {
  double prev = ct_clock_s(), t0 = prev, smallest = 1e9;
  int backwards = 0;
  for (int k = 0; k < 200000; k++) {
    double t = ct_clock_s();
    if (t < prev) backwards++;
    if (t > prev && t - prev < smallest) smallest = t - prev;
    prev = t;
  }
  printf("200000 reads in %.3g s, smallest positive step %.3g s\n", prev - t0, smallest);
  CT_CHECK(backwards == 0);
  CT_CHECK(prev > t0);          // the clock moved at all
  CT_CHECK(smallest < 1e-3);    // a clock of seconds with a sub-millisecond resolution
}

// a known sleep of 50 ms measures at least that (minus rounding) and far below a second
static void test_sleep(void) {
  struct timespec req = {0, 50 * 1000 * 1000};
  double t0 = ct_clock_s(), dt;
  clock_nanosleep(CLOCK_MONOTONIC, 0, &req, NULL);
  dt = ct_clock_s() - t0;
  printf("50 ms sleep measured %.4f s\n", dt);
  CT_CHECK(dt >= 0.050 - 1e-6);
  CT_CHECK(dt < 2.0);
}

static void test_pi(void) {
  CT_CHECK(CT_PI == acos(-1.0));
  CT_CHECK(CT_PI == 4.0 * atan(1.0));
  CT_CHECK(CT_PI == mjPI);
  CT_CHECK_NEAR(sin(CT_PI), 0.0, 1e-15);
}

int main(void) {
  test_is_monotonic_clock();
  test_monotonic_and_resolution();
  test_sleep();
  test_pi();
  return ct_test_finish("test_clock");
}
