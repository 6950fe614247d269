// test_secondary.c: the secondary task dz = sat(gain * gap, gap_rate * dt) + coach_inc.
#include <math.h>
#include <string.h>

#include "ct/math/ct_secondary.h"
#include "ct_test.h"

static void test_defaults(void) {
  ctu_secondary_def d = ctu_default_secondary_def();
  CT_CHECK(d.gap_rate == 1.0);
  CT_CHECK(d.gap_gain == 1.0);
}

// below the limit: dz = gain * gap + coach_inc, factor 1
static void test_not_saturated(void) {
  ctu_secondary_def d = ctu_default_secondary_def();
  const double gap[3] = {0.01, -0.02, 0.005}, inc[3] = {0.1, 0.2, -0.3};
  double dz[3], s;
  s = ctu_secondary_task(&d, dz, gap, inc, 3, 0.1);  // limit 0.1 rad
  CT_CHECK(s == 1.0);
  CT_CHECK(dz[0] == 0.01 + 0.1 && dz[1] == -0.02 + 0.2 && dz[2] == 0.005 - 0.3);
  d.gap_gain = 0.5;
  s = ctu_secondary_task(&d, dz, gap, NULL, 3, 0.1);
  CT_CHECK(s == 1.0);
  CT_CHECK(dz[0] == 0.005 && dz[1] == -0.01 && dz[2] == 0.0025);
}

// above the limit: the whole vector is scaled, its direction kept, the largest |component|
// equal to gap_rate * dt; the coach increment is added unsaturated
static void test_saturated(void) {
  ctu_secondary_def d = ctu_default_secondary_def();
  const double gap[4] = {0.1, -0.3, 0.05, 0.0}, inc[4] = {1.0, 0.0, 0.0, -2.0};
  double dz[4], s, amax = 0.0;
  int i;
  d.gap_rate = 2.0;
  s = ctu_secondary_task(&d, dz, gap, inc, 4, 0.05);  // limit 0.1
  CT_CHECK_NEAR(s, 1.0 / 3.0, 1e-15);
  for (i = 0; i < 4; i++) {
    double g = dz[i] - inc[i];
    CT_CHECK_NEAR(g, gap[i] / 3.0, 1e-15);  // same direction
    if (fabs(g) > amax) amax = fabs(g);
  }
  CT_CHECK(amax <= 0.1);  // exactly bounded
  CT_CHECK_NEAR(amax, 0.1, 1e-15);
  CT_CHECK(dz[3] == -2.0);
  // gain applies before the saturation: gain 0.5 -> largest 0.15 -> factor 2/3
  d.gap_gain = 0.5;
  s = ctu_secondary_task(&d, dz, gap, NULL, 4, 0.05);
  CT_CHECK_NEAR(s, 2.0 / 3.0, 1e-15);
  CT_CHECK_NEAR(dz[1], -0.1, 1e-15);
  CT_CHECK_NEAR(dz[0], 0.1 / 3.0, 1e-15);
  // the bound holds exactly even where (limit / amax) * amax rounds above limit
  {
    double g2[2] = {0.60719904960468363, -0.1};
    d = ctu_default_secondary_def();
    d.gap_rate = 0.087821083328603333;
    CT_CHECK((d.gap_rate / g2[0]) * g2[0] > d.gap_rate);  // the awkward case
    s = ctu_secondary_task(&d, dz, g2, NULL, 2, 1.0);
    CT_CHECK(fabs(dz[0]) <= d.gap_rate);
    CT_CHECK(s < 1.0);
  }
}

static void test_edges(void) {
  ctu_secondary_def d = ctu_default_secondary_def();
  const double gap[2] = {0.2, -0.1}, inc[2] = {0.01, 0.02};
  double dz[2], s, bad[2] = {NAN, 0.1};
  // dt = 0: nothing of the gap, the coach increment only
  s = ctu_secondary_task(&d, dz, gap, inc, 2, 0.0);
  CT_CHECK(s == 0.0 && dz[0] == 0.01 && dz[1] == 0.02);
  // zero gap: factor 1, dz = coach_inc
  {
    const double z[2] = {0.0, 0.0};
    s = ctu_secondary_task(&d, dz, z, inc, 2, 0.0);
    CT_CHECK(s == 1.0 && dz[0] == 0.01 && dz[1] == 0.02);
  }
  // gain clamped to [0,1]
  d.gap_gain = 3.0;
  s = ctu_secondary_task(&d, dz, gap, NULL, 2, 10.0);
  CT_CHECK(s == 1.0 && dz[0] == 0.2 && dz[1] == -0.1);
  d.gap_gain = -1.0;
  s = ctu_secondary_task(&d, dz, gap, inc, 2, 10.0);
  CT_CHECK(dz[0] == 0.01 && dz[1] == 0.02);
  // no gap given; a negative rate means no motion; a non-finite gap is dropped
  d = ctu_default_secondary_def();
  s = ctu_secondary_task(&d, dz, NULL, inc, 2, 0.1);
  CT_CHECK(s == 1.0 && dz[0] == 0.01 && dz[1] == 0.02);
  d.gap_rate = -1.0;
  s = ctu_secondary_task(&d, dz, gap, NULL, 2, 0.1);
  CT_CHECK(s == 0.0 && dz[0] == 0.0 && dz[1] == 0.0);
  d = ctu_default_secondary_def();
  s = ctu_secondary_task(&d, dz, bad, inc, 2, 0.1);
  CT_CHECK(s == 0.0 && dz[0] == 0.01 && dz[1] == 0.02);
  // an infinite rate never saturates; NULL def means the defaults
  d.gap_rate = INFINITY;
  s = ctu_secondary_task(&d, dz, gap, NULL, 2, 0.1);
  CT_CHECK(s == 1.0 && dz[0] == 0.2);
  s = ctu_secondary_task(NULL, dz, gap, NULL, 2, 0.1);  // limit 0.1
  CT_CHECK_NEAR(s, 0.5, 1e-15);
  CT_CHECK_NEAR(dz[0], 0.1, 1e-15);
}

int main(void) {
  test_defaults();
  test_not_saturated();
  test_saturated();
  test_edges();
  return ct_test_finish("test_secondary");
}
