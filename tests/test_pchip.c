// test_pchip.c: shape-preserving cubic Hermite interpolation (ct_pchip.h), plain and periodic,
// against values of MATLAB's pchip worked out by hand.
#include <math.h>

#include "ct/math/ct_pchip.h"
#include "ct_test.h"

// ---------------------------------------------------------------- plain curves
static void test_hand_values(void) {
  // x = [0 1 3], y = [0 2 3]: secants 2 and 0.5; interior slope (w1 + w2) / (w1/2 + w2/0.5)
  // with w1 = 2*2 + 1 = 5, w2 = 2 + 2*1 = 4: 9 / 10.5 = 6/7; end slopes ((2+2)*2 - 0.5)/3 =
  // 2.5 (kept) and ((4+1)*0.5 - 2*2)/3 = -0.5 (sign differs from 0.5: set to 0). Hermite at
  // 0.5: 0.125*2.5 + 0.5*2 - 0.125*6/7 = 1.2053571428...; at 2: 1 + 0.25*6/7 + 1.5 = 19/7
  const double x[3] = {0.0, 1.0, 3.0}, y[3] = {0.0, 2.0, 3.0};
  ctu_pchip p;
  CT_CHECK(ctu_pchip_init(&p, x, y, 3) == CT_OK);
  CT_CHECK_NEAR(p.s[0], 2.5, 1e-15);
  CT_CHECK_NEAR(p.s[1], 6.0 / 7.0, 1e-15);
  CT_CHECK_NEAR(p.s[2], 0.0, 0.0);
  CT_CHECK_NEAR(ctu_pchip_eval(&p, 0.5), 0.3125 + 1.0 - 0.75 / 7.0, 1e-14);
  CT_CHECK_NEAR(ctu_pchip_eval(&p, 2.0), 19.0 / 7.0, 1e-14);

  // MATLAB's documentation example x = -3:3, y = [-1 -1 -1 0 1 1 1]: slopes 0 except 1 at 0,
  // so pchip(x, y, -0.5) = -0.5 - 0.125 = -0.625 and pchip(x, y, 0.5) = 0.625
  {
    const double xs[7] = {-3, -2, -1, 0, 1, 2, 3}, ys[7] = {-1, -1, -1, 0, 1, 1, 1};
    CT_CHECK(ctu_pchip_init(&p, xs, ys, 7) == CT_OK);
    CT_CHECK_NEAR(ctu_pchip_eval(&p, -0.5), -0.625, 1e-15);
    CT_CHECK_NEAR(ctu_pchip_eval(&p, 0.5), 0.625, 1e-15);
    CT_CHECK_NEAR(ctu_pchip_eval(&p, -2.5), -1.0, 1e-15);
    CT_CHECK_NEAR(ctu_pchip_deriv(&p, 0.0), 1.0, 1e-15);
  }

  // end-slope clamp to 3 * secant: x = [0 1 2], y = [0 1 0.9]... secants 1, -0.1; formula
  // ((2+1)*1 + 0.1)/2 = 1.55 keeps its sign, secant signs differ, |1.55| < 3: kept
  {
    const double xc[3] = {0, 1, 2}, yc[3] = {0, 1, 0.9};
    CT_CHECK(ctu_pchip_init(&p, xc, yc, 3) == CT_OK);
    CT_CHECK_NEAR(p.s[0], 1.55, 1e-15);
  }
  // and x = [0 1 1.1], y = [0 1 0]: secants 1, -10; ((2+0.1)*1 + 10)/1.1 = 11 > 3: set to 3
  {
    const double xc[3] = {0, 1, 1.1}, yc[3] = {0, 1, 0};
    CT_CHECK(ctu_pchip_init(&p, xc, yc, 3) == CT_OK);
    CT_CHECK_NEAR(p.s[0], 3.0, 1e-14);
  }

  // two knots: a straight line
  {
    const double x2[2] = {1, 3}, y2[2] = {2, 6};
    CT_CHECK(ctu_pchip_init(&p, x2, y2, 2) == CT_OK);
    CT_CHECK_NEAR(ctu_pchip_eval(&p, 2.5), 5.0, 1e-15);
    CT_CHECK_NEAR(ctu_pchip_deriv(&p, 1.2), 2.0, 1e-15);
  }
}

static void test_knots_and_derivative(void) {
  const double x[6] = {0.0, 0.3, 0.35, 1.0, 1.7, 2.0};
  const double y[6] = {1.0, -2.0, 4.0, 4.0, 0.5, 3.0};
  ctu_pchip p;
  double worst = 0.0;
  CT_CHECK(ctu_pchip_init(&p, x, y, 6) == CT_OK);
  for (int i = 0; i < 6; i++) CT_CHECK_NEAR(ctu_pchip_eval(&p, x[i]), y[i], 1e-14);
  // the derivative is the derivative of the value (central differences)
  for (int k = 1; k < 400; k++) {
    double xx = 2.0 * k / 400.0, h = 1e-6;
    double fd = (ctu_pchip_eval(&p, xx + h) - ctu_pchip_eval(&p, xx - h)) / (2.0 * h);
    int near_knot = 0;
    for (int i = 0; i < 6; i++) near_knot |= fabs(xx - x[i]) < 2e-6;
    if (!near_knot) worst = fmax(worst, fabs(fd - ctu_pchip_deriv(&p, xx)));
  }
  CT_CHECK(worst < 1e-5);
  // C1: the slope is continuous through each knot
  for (int i = 1; i < 5; i++) {
    CT_CHECK_NEAR(ctu_pchip_deriv(&p, x[i] - 1e-12), ctu_pchip_deriv(&p, x[i] + 1e-12), 1e-7);
  }
}

static void test_monotone(void) {
  // a step-like monotone data set: the curve is monotone and never leaves [y_i, y_i+1]
  const double x[7] = {0, 1, 2, 2.2, 3, 5, 6}, y[7] = {0, 0, 0.1, 3, 3.05, 3.05, 10};
  ctu_pchip p;
  int ok_mono = 1, ok_bounds = 1;
  double prev;
  CT_CHECK(ctu_pchip_init(&p, x, y, 7) == CT_OK);
  prev = ctu_pchip_eval(&p, 0.0);
  for (int k = 1; k <= 6000; k++) {
    double xx = 6.0 * k / 6000.0, v = ctu_pchip_eval(&p, xx);
    int i = 0;
    while (i < 5 && xx > x[i + 1]) i++;
    if (v < prev - 1e-14) ok_mono = 0;
    if (v < y[i] - 1e-14 || v > y[i + 1] + 1e-14) ok_bounds = 0;
    prev = v;
  }
  CT_CHECK(ok_mono);
  CT_CHECK(ok_bounds);
  // flat data stays flat (no overshoot next to a jump)
  CT_CHECK_NEAR(ctu_pchip_eval(&p, 0.5), 0.0, 0.0);
  CT_CHECK_NEAR(ctu_pchip_eval(&p, 4.0), 3.05, 1e-15);
}

static void test_bad_input(void) {
  const double x[3] = {0, 1, 1}, y[3] = {0, 1, 2};
  const double xd[2] = {0.1, 1.1}, yd[2] = {1.0, 2.0};
  double xm[64], ym[64];
  ctu_pchip p;
  CT_CHECK(ctu_pchip_init(&p, x, y, 3) == CT_ERR_ARG);      // not strictly increasing
  CT_CHECK(ctu_pchip_init(&p, x, y, 1) == CT_ERR_ARG);      // one knot
  CT_CHECK(ctu_pchip_init(NULL, x, y, 2) == CT_ERR_ARG);
  CT_CHECK(ctu_pchip_init_periodic(&p, x, y, 0) == CT_ERR_ARG);
  // one phase given twice (0.1 and 1.1) with two values
  CT_CHECK(ctu_pchip_init_periodic(&p, xd, yd, 2) == CT_ERR_ARG);
  // room: 50 phases fit (the gait-data coach), 64 do not
  for (int i = 0; i < 64; i++) {
    xm[i] = i / 64.0;
    ym[i] = sin(6.283185307179586 * xm[i]);
  }
  CT_CHECK(ctu_pchip_init_periodic(&p, xm, ym, 64) == CT_ERR_SIZE);
  for (int i = 0; i < 50; i++) xm[i] = i / 50.0;
  CT_CHECK(ctu_pchip_init_periodic(&p, xm, ym, 50) == CT_OK);
}

// ---------------------------------------------------------------- periodic curves
static void test_periodic_equals_repetition(void) {
  // the ankle of class b at RDs = 0.62: the periodic curve equals the plain curve through the
  // three copies at x - 1, x, x + 1 on the middle period
  const double x[5] = {0.0, 0.08, 0.5, 0.62, 0.85}, y[5] = {-3, -18, 8, -20, -3};
  double x3[15], y3[15], worst = 0.0, worst_d = 0.0;
  ctu_pchip per, plain;
  for (int c = 0; c < 3; c++) {
    for (int i = 0; i < 5; i++) {
      x3[5 * c + i] = x[i] + (c - 1);
      y3[5 * c + i] = y[i];
    }
  }
  CT_CHECK(ctu_pchip_init_periodic(&per, x, y, 5) == CT_OK);
  CT_CHECK(ctu_pchip_init(&plain, x3, y3, 15) == CT_OK);
  for (int k = 0; k < 1000; k++) {
    double t = k / 1000.0;
    worst = fmax(worst, fabs(ctu_pchip_eval(&per, t) - ctu_pchip_eval(&plain, t)));
    worst_d = fmax(worst_d, fabs(ctu_pchip_deriv(&per, t) - ctu_pchip_deriv(&plain, t)));
    // any x: period 1
    CT_CHECK_NEAR(ctu_pchip_eval(&per, t + 7.0), ctu_pchip_eval(&per, t), 1e-12);
    CT_CHECK_NEAR(ctu_pchip_eval(&per, t - 3.0), ctu_pchip_eval(&per, t), 1e-12);
  }
  CT_CHECK(worst < 1e-13);
  CT_CHECK(worst_d < 1e-11);
  for (int i = 0; i < 5; i++) CT_CHECK_NEAR(ctu_pchip_eval(&per, x[i]), y[i], 1e-13);
}

static void test_periodic_duplicates(void) {
  // the hip of class b: -0.1 and 0.9 are the same point; given in any order
  const double x[3] = {-0.1, 0.5, 0.9}, y[3] = {25, -15, 25};
  const double xr[3] = {0.5, 0.9, -0.1}, yr[3] = {-15, 25, 25};
  const double x2[2] = {0.5, 0.9}, y2[2] = {-15, 25};
  ctu_pchip a, b, c;
  CT_CHECK(ctu_pchip_init_periodic(&a, x, y, 3) == CT_OK);
  CT_CHECK(ctu_pchip_init_periodic(&b, xr, yr, 3) == CT_OK);
  CT_CHECK(ctu_pchip_init_periodic(&c, x2, y2, 2) == CT_OK);
  CT_CHECK(a.n == 3);   // two phases and the closing knot
  for (int k = 0; k < 200; k++) {
    double t = k / 200.0;
    CT_CHECK_NEAR(ctu_pchip_eval(&a, t), ctu_pchip_eval(&b, t), 1e-13);
    CT_CHECK_NEAR(ctu_pchip_eval(&a, t), ctu_pchip_eval(&c, t), 1e-13);
  }
  // two phases, extrema at both: slopes 0, the values +-, the curve within [-15, 25]
  CT_CHECK_NEAR(ctu_pchip_eval(&a, 0.9), 25.0, 1e-13);
  CT_CHECK_NEAR(ctu_pchip_eval(&a, -0.1), 25.0, 1e-13);
  CT_CHECK_NEAR(ctu_pchip_deriv(&a, 0.5), 0.0, 1e-13);
  CT_CHECK_NEAR(ctu_pchip_eval(&a, 0.7), 5.0, 1e-13);   // middle of a symmetric step
  // one phase: a constant
  {
    const double x1 = 0.3, y1 = 2.0;
    CT_CHECK(ctu_pchip_init_periodic(&c, &x1, &y1, 1) == CT_OK);
    CT_CHECK_NEAR(ctu_pchip_eval(&c, 0.77), 2.0, 0.0);
  }
}

static void test_periodic_wrap(void) {
  // value and slope continuous across the period boundary (x[0] and x[0] + 1) and across
  // integer phases, for a curve whose first knot is not at 0
  const double x[4] = {0.17, 0.4, 0.75, 1.0}, y[4] = {3, 3, 70, 3};
  const double xs[4] = {0.1, 0.4, 0.6, 0.9}, ys[4] = {1.3, -1.5, -1.3, 1.5};
  ctu_pchip p, q;
  const double e = 1e-10;
  CT_CHECK(ctu_pchip_init_periodic(&p, x, y, 4) == CT_OK);
  CT_CHECK(ctu_pchip_init_periodic(&q, xs, ys, 4) == CT_OK);
  CT_CHECK_NEAR(p.x[0], 0.0, 0.0);   // phase 1.0 reduced to 0
  for (int j = -2; j <= 3; j++) {
    double w[3] = {(double)j, j + 0.17, j + 0.1};
    for (int i = 0; i < 3; i++) {
      const ctu_pchip* c = i == 2 ? &q : &p;
      CT_CHECK_NEAR(ctu_pchip_eval(c, w[i] - e), ctu_pchip_eval(c, w[i] + e), 1e-7);
      CT_CHECK_NEAR(ctu_pchip_deriv(c, w[i] - e), ctu_pchip_deriv(c, w[i] + e), 1e-6);
    }
  }
  // a slope that is not zero at the wrap is continuous too (thorax-like curve at 0)
  CT_CHECK(fabs(ctu_pchip_deriv(&q, 0.0)) > 1.0);
  CT_CHECK_NEAR(ctu_pchip_deriv(&q, -e), ctu_pchip_deriv(&q, e), 1e-6);
}

int main(void) {
  test_hand_values();
  test_knots_and_derivative();
  test_monotone();
  test_bad_input();
  test_periodic_equals_repetition();
  test_periodic_duplicates();
  test_periodic_wrap();
  return ct_test_finish("test_pchip");
}
