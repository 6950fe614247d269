// test_transition.c: the transition function (paper section 3.1 with the errata of NOTES.md)
// and the equality-constraint design of docs/transition.md.
#include <math.h>

#include "ct/math/ct_transition.h"
#include "ct_test.h"

// the paper's cubic as printed, written out independently of the library's form
static double paper_cubic(double d, double x) {
  return -2.0 * x * x * x + 3.0 * (2.0 * d - 1.0) * x * x - 6.0 * d * (d - 1.0) * x +
         2.0 * d * d * d - 3.0 * d * d + 1.0;
}

static double smoothstep(double t) { return 3.0 * t * t - 2.0 * t * t * t; }

static double clampd(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

static ctu_ineq_def ineq(double ti, double thickness, int side) {
  ctu_ineq_def def = ctu_default_ineq_def();
  def.ti = ti;
  def.thickness = thickness;
  def.side = side;
  return def;
}

// ---------------------------------------------------------------- the surface
static void test_surface_ends(void) {
  const double h = 1e-6;
  for (int i = 0; i <= 20; i++) {
    double d = i / 20.0;
    // exact values at the ends of the cubic and beyond (erratum 3)
    CT_CHECK(ctu_transition_f(d, d - 1.0) == 0.0);
    CT_CHECK(ctu_transition_f(d, d) == 1.0);
    CT_CHECK(ctu_transition_f(d, d - 1.5) == 0.0);
    CT_CHECK(ctu_transition_f(d, d + 0.5) == 1.0);
    // zero slope at both ends, from inside the cubic (slope there is 6 t (1 - t) ~ 6h)
    double s0 = (ctu_transition_f(d, d - 1.0 + h) - ctu_transition_f(d, d - 1.0)) / h;
    double s1 = (ctu_transition_f(d, d) - ctu_transition_f(d, d - h)) / h;
    CT_CHECK(fabs(s0) < 1e-4);
    CT_CHECK(fabs(s1) < 1e-4);
    // and the slope is not zero everywhere: 1.5 at the middle of the step
    double sm = (ctu_transition_f(d, d - 0.5 + h) - ctu_transition_f(d, d - 0.5 - h)) / (2 * h);
    CT_CHECK_NEAR(sm, 1.5, 1e-6);
    CT_CHECK_NEAR(ctu_transition_f(d, d - 0.5), 0.5, 1e-15);
  }
}

static void test_surface_cubic(void) {
  // inside the step the library's value is the paper's printed cubic and the smoothstep
  double worst_paper = 0.0, worst_ss = 0.0;
  for (int i = 0; i <= 50; i++) {
    double d = i / 50.0;
    for (int j = 1; j < 100; j++) {
      double t = j / 100.0, delta = d - 1.0 + t;
      double f = ctu_transition_f(d, delta);
      worst_paper = fmax(worst_paper, fabs(f - paper_cubic(d, delta)));
      worst_ss = fmax(worst_ss, fabs(f - smoothstep(t)));
    }
  }
  CT_CHECK(worst_paper < 1e-12);
  CT_CHECK(worst_ss < 1e-12);
}

static void test_surface_grid(void) {
  // 0 <= f <= 1 and non-decreasing in Delta on a dense grid, d in [0,1], Delta in [-2,2]
  int out_of_range = 0, decreasing = 0;
  for (int i = 0; i <= 100; i++) {
    double d = i / 100.0, prev = -1.0;
    for (int j = 0; j <= 4000; j++) {
      double delta = -2.0 + j / 1000.0;
      double f = ctu_transition_f(d, delta);
      if (!(f >= 0.0 && f <= 1.0)) out_of_range++;
      if (f < prev - 1e-15) decreasing++;
      prev = f;
    }
  }
  CT_CHECK(out_of_range == 0);
  CT_CHECK(decreasing == 0);
}

// ---------------------------------------------------------------- inequality constraints
static void test_floor_identity(void) {
  // NOTES erratum 4: for TD > TI, inside the zone f = smoothstep(1 - (xt - TI)/(TD - TI)),
  // whatever the coach
  ctu_ineq_def def = ineq(0.1, 0.05, 1);
  const double xcs[] = {-1.0, 0.1, 0.11, 0.125, 0.149, 0.15, 0.3};
  double worst = 0.0;
  for (int k = 0; k < (int)(sizeof(xcs) / sizeof(xcs[0])); k++) {
    for (int j = 1; j < 50; j++) {
      double xt = 0.1 + 0.05 * j / 50.0;
      ctu_transition tr;
      ctu_ineq_eval(&def, xcs[k], xt, &tr);
      worst = fmax(worst, fabs(tr.f - smoothstep(1.0 - (xt - 0.1) / 0.05)));
      CT_CHECK(tr.f > 0.0 && tr.f < 1.0);
    }
  }
  CT_CHECK(worst < 1e-12);

  // outside the zone: IK below TI, direct above TD
  ctu_transition tr;
  ctu_ineq_eval(&def, 0.12, 0.09, &tr);
  CT_CHECK(tr.f == 1.0 && tr.violated == 1);
  ctu_ineq_eval(&def, 0.12, 0.1, &tr);
  CT_CHECK(tr.f == 1.0 && tr.violated == 0);
  ctu_ineq_eval(&def, 0.12, ctu_ineq_td(&def), &tr);
  CT_CHECK(tr.f == 0.0 && tr.violated == 0);
  ctu_ineq_eval(&def, 0.12, 0.4, &tr);
  CT_CHECK(tr.f == 0.0);
}

static void test_variables(void) {
  ctu_ineq_def up = ineq(0.1, 0.05, 1), dn = ineq(0.1, 0.05, -1);
  ctu_transition tr;

  // thresholds of both orientations
  CT_CHECK_NEAR(ctu_ineq_td(&up), 0.15, 1e-15);
  CT_CHECK_NEAR(ctu_ineq_td(&dn), 0.05, 1e-15);
  ctu_ineq_eval(&up, 0.12, 0.13, &tr);
  CT_CHECK_NEAR(tr.min, 0.1, 1e-15);
  CT_CHECK_NEAR(tr.max, 0.15, 1e-15);
  CT_CHECK_NEAR(tr.trans, 0.05, 1e-15);
  CT_CHECK(tr.signe == 1);
  CT_CHECK_NEAR(tr.tg, 0.4, 1e-12);
  CT_CHECK_NEAR(tr.d, 0.4, 1e-12);
  CT_CHECK_NEAR(tr.D, 0.4 - 0.6, 1e-12);
  CT_CHECK_NEAR(tr.delta, -0.2, 1e-12);
  CT_CHECK_NEAR(tr.f, smoothstep(-0.2 - 0.4 + 1.0), 1e-12);
  CT_CHECK_NEAR(tr.goal, 0.12, 1e-15);
  CT_CHECK_NEAR(tr.dx, -0.01, 1e-15);
  ctu_ineq_eval(&dn, 0.06, 0.07, &tr);
  CT_CHECK_NEAR(tr.min, 0.05, 1e-15);
  CT_CHECK_NEAR(tr.max, 0.1, 1e-15);
  CT_CHECK_NEAR(tr.trans, -0.05, 1e-15);
  CT_CHECK(tr.signe == -1);
  CT_CHECK_NEAR(tr.tg, 0.2, 1e-12);
  CT_CHECK_NEAR(tr.d, 0.8, 1e-12);
  CT_CHECK_NEAR(tr.D, 0.2 - 0.4, 1e-12);
  CT_CHECK_NEAR(tr.delta, 0.2, 1e-12);
  // side -1: the trainee nearer TI (0.07 is 0.4 of the way from TD) gets t = 0.4
  CT_CHECK_NEAR(tr.f, smoothstep(0.4), 1e-12);

  // goal = clamp(xc, Min, Max) and dx = goal - xt, both orientations, coach on a grid
  for (int i = 0; i <= 60; i++) {
    double xc = -0.2 + i * 0.01, xt = 0.11;
    ctu_ineq_eval(&up, xc, xt, &tr);
    CT_CHECK_NEAR(tr.goal, clampd(xc, 0.1, 0.15), 1e-15);
    CT_CHECK_NEAR(tr.dx, tr.goal - xt, 1e-15);
    CT_CHECK(tr.tg >= 0.0 && tr.tg <= 1.0);
    ctu_ineq_eval(&dn, xc, xt, &tr);
    CT_CHECK_NEAR(tr.goal, clampd(xc, 0.05, 0.1), 1e-15);
    CT_CHECK_NEAR(tr.dx, tr.goal - xt, 1e-15);
    CT_CHECK(tr.d >= 0.0 && tr.d <= 1.0);
  }

  // violation on the side -1: above TI by more than tol
  ctu_ineq_eval(&dn, 0.0, 0.1 + 2e-5, &tr);
  CT_CHECK(tr.violated == 1 && tr.f == 1.0);
  ctu_ineq_eval(&dn, 0.0, 0.1 + 0.5e-5, &tr);
  CT_CHECK(tr.violated == 0 && tr.f == 1.0);
  ctu_ineq_eval(&dn, 0.0, 0.05, &tr);
  CT_CHECK(tr.violated == 0 && tr.f == 0.0);

  // non-finite input: NaN out, never a silent 0 or 1
  ctu_ineq_eval(&up, NAN, 0.12, &tr);
  CT_CHECK(isnan(tr.f) && isnan(tr.goal) && isnan(tr.dx));
  ctu_ineq_eval(&up, 0.12, INFINITY, &tr);
  CT_CHECK(isnan(tr.f));
  ctu_ineq_def z = ineq(0.0, 0.0, 1);
  ctu_ineq_eval(&z, 0.0, NAN, &tr);
  CT_CHECK(isnan(tr.f));
}

static void test_mirror(void) {
  // side -1 is side +1 seen through x -> -x: same d, Delta, f, violated; goal and dx negated
  const double ti = 0.3, w = 0.08;
  ctu_ineq_def up = ineq(ti, w, 1), dn = ineq(-ti, w, -1);
  int mismatches = 0;
  for (int i = 0; i <= 30; i++) {
    for (int j = 0; j <= 30; j++) {
      double xc = ti - 0.05 + 0.2 * i / 30.0, xt = ti - 0.05 + 0.2 * j / 30.0;
      ctu_transition a, b;
      ctu_ineq_eval(&up, xc, xt, &a);
      ctu_ineq_eval(&dn, -xc, -xt, &b);
      if (fabs(a.f - b.f) > 1e-12 || fabs(a.d - b.d) > 1e-12 || fabs(a.delta - b.delta) > 1e-12 ||
          fabs(a.goal + b.goal) > 1e-12 || fabs(a.dx + b.dx) > 1e-12 ||
          fabs(a.tg - (1.0 - b.tg)) > 1e-12 || a.violated != b.violated || a.signe != -b.signe)
        mismatches++;
    }
  }
  CT_CHECK(mismatches == 0);
}

static void test_strict_switch(void) {
  const double tol = 1e-5;
  ctu_transition tr;
  for (int s = -1; s <= 1; s += 2) {
    // x measured along the allowed side: positive = allowed, negative = beyond
    ctu_ineq_def def = ineq(0.2, 0.0, s);
    const double ti = 0.2;
#define X(a) (ti + s * (a))
    // the variables of a zero-thickness zone
    ctu_ineq_eval(&def, X(0.1), X(0.0), &tr);
    CT_CHECK(tr.signe == 0 && tr.trans == 0.0 && tr.min == ti && tr.max == ti);
    CT_CHECK(tr.tg == 0.0 && tr.d == 0.5 && tr.D == 0.0 && tr.delta == 0.0);
    CT_CHECK(tr.goal == ti);

    // trainee beyond TI: f = 1 whatever the coach
    const double coach[] = {-0.1, 0.0, 0.1};
    for (int k = 0; k < 3; k++) {
      ctu_ineq_eval(&def, X(coach[k]), X(-0.01), &tr);
      CT_CHECK(tr.f == 1.0 && tr.violated == 1);
      CT_CHECK_NEAR(tr.dx, s * 0.01, 1e-15);
    }
    // trainee on the limit (within tol): held unless the coach is strictly on the allowed side
    const double on[] = {0.0, 0.5 * tol, -0.5 * tol};
    for (int k = 0; k < 3; k++) {
      ctu_ineq_eval(&def, X(-0.1), X(on[k]), &tr);   // coach beyond
      CT_CHECK(tr.f == 1.0 && tr.violated == 0);
      ctu_ineq_eval(&def, X(0.0), X(on[k]), &tr);    // coach at the limit
      CT_CHECK(tr.f == 1.0);
      ctu_ineq_eval(&def, X(0.5 * tol), X(on[k]), &tr);   // coach within tol: still at it
      CT_CHECK(tr.f == 1.0);
      ctu_ineq_eval(&def, X(0.1), X(on[k]), &tr);    // coach away
      CT_CHECK(tr.f == 0.0 && tr.violated == 0);
      ctu_ineq_eval(&def, X(2.0 * tol), X(on[k]), &tr);   // coach just beyond the tolerance
      CT_CHECK(tr.f == 0.0);
    }
    // trainee away on the allowed side: f = 0 whatever the coach
    for (int k = 0; k < 3; k++) {
      ctu_ineq_eval(&def, X(coach[k]), X(0.01), &tr);
      CT_CHECK(tr.f == 0.0 && tr.violated == 0);
    }
#undef X
  }
}

// ---------------------------------------------------------------- equality constraints
static void check_same(const ctu_transition* a, const ctu_transition* b) {
  CT_CHECK(a->f == b->f && a->goal == b->goal && a->dx == b->dx && a->delta == b->delta &&
           a->d == b->d && a->signe == b->signe && a->violated == b->violated);
}

static void test_eq_sides(void) {
  ctu_eq_def def = ctu_default_eq_def();
  ctu_ineq_def lo, hi;
  def.target = 0.5;
  def.band = 0.1;
  def.thickness = 0.04;
  ctu_eq_sides(&def, &lo, &hi);
  CT_CHECK_NEAR(lo.ti, 0.4, 1e-15);
  CT_CHECK(lo.side == 1 && lo.thickness == 0.04 && lo.tol == def.tol);
  CT_CHECK_NEAR(ctu_ineq_td(&lo), 0.44, 1e-15);
  CT_CHECK_NEAR(hi.ti, 0.6, 1e-15);
  CT_CHECK(hi.side == -1 && hi.thickness == 0.04 && hi.tol == def.tol);
  CT_CHECK_NEAR(ctu_ineq_td(&hi), 0.56, 1e-15);
  // the two zones do not overlap
  CT_CHECK(ctu_ineq_td(&lo) <= ctu_ineq_td(&hi));
}

static void test_eq_rules(void) {
  // target 0, band 0.1, zones [-0.1, -0.06] and [0.06, 0.1]; ambiguous band [-0.06, 0.06]
  ctu_eq_def def = ctu_default_eq_def();
  ctu_ineq_def lo, hi;
  ctu_transition tr, ref;
  int side = 0;
  ctu_eq_rule rule = 0;
  def.band = 0.1;
  def.thickness = 0.04;
  ctu_eq_sides(&def, &lo, &hi);

  // rule 1, both sides, and its priority over the coach (which alone would pick the other)
  ctu_eq_eval(&def, 0.5, -0.2, &tr, &side, &rule);
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_TRAINEE_VIOLATES);
  CT_CHECK(tr.f == 1.0 && tr.violated == 1);
  ctu_ineq_eval(&lo, 0.5, -0.2, &ref);
  check_same(&tr, &ref);
  ctu_eq_eval(&def, -0.5, 0.2, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_TRAINEE_VIOLATES);
  CT_CHECK(tr.f == 1.0 && tr.violated == 1);
  CT_CHECK_NEAR(tr.goal, ctu_ineq_td(&hi), 1e-15);   // coach far inside: goal = TD_hi
  ctu_eq_eval(&def, 0.0, 0.1 + 0.5 * def.tol, &tr, &side, &rule);   // within tol: not violated
  CT_CHECK(rule != CT_EQ_RULE_TRAINEE_VIOLATES && tr.violated == 0);

  // rule 2: a trainee inside a zone selects that zone's side, wherever the coach is;
  // rule 3: else coach below TD_lo -> lower, above TD_hi -> upper
  const double xts[] = {-0.09, -0.03, 0.0, 0.03, 0.09};
  for (int k = 0; k < 5; k++) {
    int zone = xts[k] < ctu_ineq_td(&lo) ? -1 : xts[k] > ctu_ineq_td(&hi) ? 1 : 0;
    ctu_eq_eval(&def, -0.08, xts[k], &tr, &side, &rule);
    CT_CHECK(zone ? (side == zone && rule == CT_EQ_RULE_TRAINEE_IN_ZONE)
                  : (side == -1 && rule == CT_EQ_RULE_COACH_SIDE));
    ctu_ineq_eval(side < 0 ? &lo : &hi, -0.08, xts[k], &ref);
    check_same(&tr, &ref);
    ctu_eq_eval(&def, 0.08, xts[k], &tr, &side, &rule);
    CT_CHECK(zone ? (side == zone && rule == CT_EQ_RULE_TRAINEE_IN_ZONE)
                  : (side == 1 && rule == CT_EQ_RULE_COACH_SIDE));
    ctu_ineq_eval(side < 0 ? &lo : &hi, 0.08, xts[k], &ref);
    check_same(&tr, &ref);
  }
  // the coach's goal inside each zone, and the upper side is the lower one mirrored
  ctu_eq_eval(&def, -0.08, -0.09, &tr, &side, &rule);
  CT_CHECK_NEAR(tr.goal, -0.08, 1e-15);
  double f_lo = tr.f;
  CT_CHECK(f_lo > 0.0 && f_lo < 1.0);
  ctu_eq_eval(&def, 0.08, 0.09, &tr, &side, &rule);
  CT_CHECK_NEAR(tr.goal, 0.08, 1e-15);
  CT_CHECK_NEAR(tr.f, f_lo, 1e-12);

  // rule 4: coach in the ambiguous band, resolved by the trainee's situation (inside a zone
  // the trainee already decided by rule 2, with the same side)
  const double xcs[] = {ctu_ineq_td(&lo), -0.02, 0.0, 0.05, ctu_ineq_td(&hi)};   // [TD_lo, TD_hi]
  for (int k = 0; k < 5; k++) {
    ctu_eq_eval(&def, xcs[k], -0.09, &tr, &side, &rule);   // trainee in the lower zone
    CT_CHECK(side == -1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
    CT_CHECK_NEAR(tr.goal, -0.06, 1e-15);
    CT_CHECK_NEAR(tr.f, smoothstep(1.0 - 0.01 / 0.04), 1e-12);   // the lower zone holds it
    ctu_eq_eval(&def, xcs[k], 0.09, &tr, &side, &rule);    // trainee in the upper zone
    CT_CHECK(side == 1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
    CT_CHECK_NEAR(tr.goal, 0.06, 1e-15);
    CT_CHECK_NEAR(tr.f, smoothstep(1.0 - 0.01 / 0.04), 1e-12);
    ctu_eq_eval(&def, xcs[k], -0.01, &tr, &side, &rule);   // middle, lower half
    CT_CHECK(side == -1 && rule == CT_EQ_RULE_AMBIGUOUS && tr.f == 0.0);
    ctu_eq_eval(&def, xcs[k], 0.01, &tr, &side, &rule);    // middle, upper half
    CT_CHECK(side == 1 && rule == CT_EQ_RULE_AMBIGUOUS && tr.f == 0.0);
    ctu_eq_eval(&def, xcs[k], 0.0, &tr, &side, &rule);     // tie -> lower
    CT_CHECK(side == -1 && rule == CT_EQ_RULE_AMBIGUOUS);
  }
  // a trainee inside the other side's zone is held by that side whatever the coach does:
  // f does not jump as the coach enters the band (it did when the coach's side came first)
  ctu_eq_eval(&def, -0.0601, 0.09, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
  CT_CHECK_NEAR(tr.f, 0.84375, 1e-12);
  ctu_eq_eval(&def, -0.0599, 0.09, &tr, &side, &rule);
  CT_CHECK(side == 1);
  CT_CHECK_NEAR(tr.f, 0.84375, 1e-12);
  {
    // f continuous in xc everywhere: sweep the coach across the whole range at fixed trainees
    double worst = 0.0;
    for (int j = 0; j <= 40; j++) {
      double xt = -0.1 + 0.005 * j, prev = -1.0;
      for (int i = 0; i <= 2000; i++) {
        ctu_eq_eval(&def, -0.3 + 0.0003 * i, xt, &tr, NULL, NULL);
        if (prev >= 0.0 && fabs(tr.f - prev) > worst) worst = fabs(tr.f - prev);
        prev = tr.f;
      }
    }
    CT_CHECK(worst < 1e-12);  // inside the band f depends on the trainee only (to rounding)
  }

  // the output pointers are optional
  ctu_eq_eval(&def, 0.0, 0.09, &tr, NULL, NULL);
  CT_CHECK(tr.signe == -1);
}

static void test_eq_strict(void) {
  // band = thickness = 0: a strict equality, f = 1 and goal = target everywhere
  ctu_eq_def def = ctu_default_eq_def();
  ctu_transition tr;
  int side = 0, not_strict = 0;
  ctu_eq_rule rule = 0;
  def.target = 0.3;
  for (int i = 0; i <= 20; i++) {
    for (int j = 0; j <= 30; j++) {
      // trainee across the tolerance boundaries 0.3 +- 1e-5 (hit to the last bit)
      double xc = 0.3 + (i - 10) * 0.01, xt = 0.3 + (j - 15) * 1e-6;
      ctu_eq_eval(&def, xc, xt, &tr, &side, &rule);
      if (tr.f != 1.0 || tr.goal != 0.3) not_strict++;
    }
  }
  CT_CHECK(not_strict == 0);
  ctu_eq_eval(&def, 0.3, 0.2, &tr, &side, &rule);
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_TRAINEE_VIOLATES && tr.violated == 1);
  CT_CHECK_NEAR(tr.dx, 0.1, 1e-15);
  ctu_eq_eval(&def, 0.3, 0.4, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_TRAINEE_VIOLATES && tr.violated == 1);
  ctu_eq_eval(&def, 0.2, 0.3, &tr, &side, &rule);
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_COACH_SIDE && tr.f == 1.0);
  ctu_eq_eval(&def, 0.4, 0.3, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_COACH_SIDE && tr.f == 1.0);
  ctu_eq_eval(&def, 0.3, 0.3, &tr, &side, &rule);
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_AMBIGUOUS && tr.f == 1.0);

  // band > 0 with thickness 0: strict switches at both limits, free inside
  def.band = 0.1;
  ctu_eq_eval(&def, 0.3, 0.3, &tr, &side, &rule);
  CT_CHECK(tr.f == 0.0);
  ctu_eq_eval(&def, 0.1, 0.2, &tr, &side, &rule);   // held at the lower limit by the coach
  CT_CHECK(side == -1 && tr.f == 1.0);
  CT_CHECK_NEAR(tr.goal, 0.2, 1e-15);
  ctu_eq_eval(&def, 0.3, 0.2, &tr, &side, &rule);   // released: coach inside the band
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_AMBIGUOUS && tr.f == 0.0);

  // thickness = band: the zones touch at the target, the ambiguous band is one point
  // (binary-exact values so that TD_lo = TD_hi = target exactly)
  def.target = 0.5;
  def.band = 0.25;
  def.thickness = 0.25;
  CT_CHECK(ctu_eq_check(&def) == CT_OK);
  ctu_eq_eval(&def, 0.5, 0.375, &tr, &side, &rule);
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
  CT_CHECK_NEAR(tr.f, smoothstep(0.5), 1e-15);
  ctu_eq_eval(&def, 0.5, 0.625, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
  // the trainee's zone decides even with the coach beyond the other side's threshold
  ctu_eq_eval(&def, 0.5001, 0.375, &tr, &side, &rule);
  CT_CHECK(side == -1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
  ctu_eq_eval(&def, 0.4999, 0.625, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_TRAINEE_IN_ZONE);
  // the trainee exactly on the target: the ambiguous point, resolved as before
  ctu_eq_eval(&def, 0.5001, 0.5, &tr, &side, &rule);
  CT_CHECK(side == 1 && rule == CT_EQ_RULE_COACH_SIDE);
}

// ---------------------------------------------------------------- definitions
static void test_checks(void) {
  ctu_ineq_def d = ctu_default_ineq_def();
  CT_CHECK(ctu_ineq_check(&d) == CT_OK);
  CT_CHECK(d.ti == 0.0 && d.thickness == 0.02 && d.side == 1 && d.tol == 1e-5);
  d.thickness = 0.0;
  CT_CHECK(ctu_ineq_check(&d) == CT_OK);
  d.side = -1;
  CT_CHECK(ctu_ineq_check(&d) == CT_OK);
  CT_CHECK(ctu_ineq_check(NULL) == CT_ERR_ARG);

  const double bad_thick[] = {-0.01, NAN, INFINITY};
  for (int k = 0; k < 3; k++) {
    d = ctu_default_ineq_def();
    d.thickness = bad_thick[k];
    CT_CHECK(ctu_ineq_check(&d) == CT_ERR_RANGE);
  }
  d = ctu_default_ineq_def();
  d.ti = NAN;
  CT_CHECK(ctu_ineq_check(&d) == CT_ERR_RANGE);
  d = ctu_default_ineq_def();
  d.tol = -1e-6;
  CT_CHECK(ctu_ineq_check(&d) == CT_ERR_RANGE);
  d = ctu_default_ineq_def();
  d.tol = NAN;
  CT_CHECK(ctu_ineq_check(&d) == CT_ERR_RANGE);
  d = ctu_default_ineq_def();
  d.side = 0;
  CT_CHECK(ctu_ineq_check(&d) == CT_ERR_RANGE);
  d.side = 2;
  CT_CHECK(ctu_ineq_check(&d) == CT_ERR_RANGE);

  ctu_eq_def e = ctu_default_eq_def();
  CT_CHECK(ctu_eq_check(&e) == CT_OK);
  CT_CHECK(e.target == 0.0 && e.band == 0.0 && e.thickness == 0.0 && e.tol == 1e-5);
  CT_CHECK(ctu_eq_check(NULL) == CT_ERR_ARG);
  e.band = -0.1;
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
  e = ctu_default_eq_def();
  e.band = 0.1;
  e.thickness = -0.01;
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
  e.thickness = 0.11;   // thicker than the band
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
  e.thickness = 0.1;
  CT_CHECK(ctu_eq_check(&e) == CT_OK);
  e.thickness = NAN;
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
  e = ctu_default_eq_def();
  e.target = NAN;
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
  e = ctu_default_eq_def();
  e.band = INFINITY;
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
  e = ctu_default_eq_def();
  e.tol = -1.0;
  CT_CHECK(ctu_eq_check(&e) == CT_ERR_RANGE);
}

// the coach-held strict switch: f = 1 while the coach is on or beyond TI, even for a trainee
// well inside the allowed side; otherwise the same as the default strict switch
static void test_coach_hold(void) {
  ctu_ineq_def def = ctu_default_ineq_def(), plain;
  ctu_transition a, b;
  def.thickness = 0.0;
  plain = def;
  def.coach_hold = 1;
  ctu_ineq_eval(&def, -0.01, 0.05, &a);   // coach under the floor, trainee 5 cm above it
  ctu_ineq_eval(&plain, -0.01, 0.05, &b);
  CT_CHECK(a.f == 1.0 && a.goal == 0.0 && b.f == 0.0);
  CT_CHECK_NEAR(a.dx, -0.05, 1e-15);
  ctu_ineq_eval(&def, 0.01, 0.05, &a);    // coach above: released like the plain switch
  CT_CHECK(a.f == 0.0);
  ctu_ineq_eval(&def, 0.01, -0.01, &a);   // trainee beyond: held like the plain switch
  CT_CHECK(a.f == 1.0);
  def.side = -1;                         // mirrored orientation
  ctu_ineq_eval(&def, 0.01, -0.05, &a);
  CT_CHECK(a.f == 1.0);
  def.side = 1;
  def.thickness = 0.02;                  // no effect with a zone
  ctu_ineq_eval(&def, -0.01, 0.05, &a);
  plain.thickness = 0.02;
  ctu_ineq_eval(&plain, -0.01, 0.05, &b);
  CT_CHECK(a.f == b.f && a.f == 0.0);
}

int main(void) {
  test_coach_hold();
  test_surface_ends();
  test_surface_cubic();
  test_surface_grid();
  test_floor_identity();
  test_variables();
  test_mirror();
  test_strict_switch();
  test_eq_sides();
  test_eq_rules();
  test_eq_strict();
  test_checks();
  return ct_test_finish("test_transition");
}
