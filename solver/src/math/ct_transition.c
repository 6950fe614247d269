// ct_transition.c: the transition function of paper section 3.1 (errata of NOTES.md) and the
// project's equality-constraint design (docs/transition.md).
#include "ct/math/ct_transition.h"

#include <math.h>

// ---------------------------------------------------------------- the surface
double ctu_transition_f(double d, double delta) {
  double t;
  // clamps of erratum 3: exactly 0 from d - 1 down, exactly 1 from d up
  if (delta <= d - 1.0) return 0.0;
  if (delta >= d) return 1.0;

  // inside: the paper's cubic is the smoothstep of t = Delta - d + 1 (same polynomial,
  // fewer cancellations near the ends); t is kept in [0,1] against rounding
  t = delta - d + 1.0;
  if (t < 0.0) t = 0.0;
  if (t > 1.0) t = 1.0;
  return t * t * (3.0 - 2.0 * t);
}

// ---------------------------------------------------------------- inequality constraints
ctu_ineq_def ctu_default_ineq_def(void) {
  ctu_ineq_def def;
  def.ti = 0.0;
  def.thickness = 0.02;
  def.side = 1;
  def.tol = 1e-5;
  def.coach_hold = 0;
  return def;
}

ct_status ctu_ineq_check(const ctu_ineq_def* def) {
  if (!def) return CT_ERR_ARG;
  if (!isfinite(def->ti) || !isfinite(def->thickness) || !isfinite(def->tol)) return CT_ERR_RANGE;
  if (def->thickness < 0.0 || def->tol < 0.0) return CT_ERR_RANGE;
  if (def->side != 1 && def->side != -1) return CT_ERR_RANGE;
  return CT_OK;
}

double ctu_ineq_td(const ctu_ineq_def* def) {
  return def->side < 0 ? def->ti - def->thickness : def->ti + def->thickness;
}

// 1 if x is beyond TI by more than tol; the one test of "violated" shared by the inequality
// and the equality rules, so that both agree to the last bit at the tolerance boundary
static int is_beyond(const ctu_ineq_def* def, double x) {
  int side = def->side < 0 ? -1 : 1;
  return side * (x - def->ti) < -def->tol;
}

// fill the variables that do not depend on the thresholds with NaN (non-finite input)
static void transition_nan(ctu_transition* out) {
  out->tg = NAN;
  out->d = NAN;
  out->D = NAN;
  out->delta = NAN;
  out->f = NAN;
  out->goal = NAN;
  out->dx = NAN;
  out->violated = 0;
}

// zero-thickness zone: strict switch, no transition
static void eval_strict(const ctu_ineq_def* def, int side, double xc, double xt,
                        ctu_transition* out) {
  // signed distances to TI, positive on the allowed side
  double st = side * (xt - def->ti);
  double sc = side * (xc - def->ti);
  out->tg = 0.0;
  out->d = 0.5;
  out->D = 0.0;
  out->delta = 0.0;
  out->goal = def->ti;
  out->dx = def->ti - xt;
  if (def->coach_hold && sc <= def->tol)
    out->f = 1.0;                           // held while the coach is on or beyond TI
  else if (st < -def->tol)
    out->f = 1.0;                           // trainee beyond TI
  else if (st <= def->tol)
    out->f = (sc > def->tol) ? 0.0 : 1.0;   // trainee on the limit: released by the coach only
  else
    out->f = 0.0;                           // trainee away on the allowed side
}

void ctu_ineq_eval(const ctu_ineq_def* def, double xc, double xt, ctu_transition* out) {
  int side = def->side < 0 ? -1 : 1;
  double td = ctu_ineq_td(def);
  double w, tg;

  // thresholds and their order
  out->min = fmin(def->ti, td);
  out->max = fmax(def->ti, td);
  out->trans = td - def->ti;
  out->signe = out->trans > 0.0 ? 1 : (out->trans < 0.0 ? -1 : 0);
  if (!isfinite(xc) || !isfinite(xt)) {
    transition_nan(out);
    return;
  }
  out->violated = is_beyond(def, xt);
  if (out->signe == 0) {
    eval_strict(def, side, xc, xt, out);
    return;
  }

  // normalised goal (erratum 2: divide by the zone width Max - Min)
  w = out->max - out->min;
  tg = (xc - out->min) / w;
  if (tg < 0.0) tg = 0.0;
  if (tg > 1.0) tg = 1.0;
  out->tg = tg;

  // d, D, Delta and f of section 3.1
  out->d = (1.0 - out->signe) / 2.0 + out->signe * tg;
  out->D = tg - (xt - out->min) / w;
  out->delta = out->signe * out->D;
  out->f = ctu_transition_f(out->d, out->delta);

  // the trainee's goal and the nominal task
  out->goal = out->min + tg * w;
  out->dx = out->goal - xt;
}

// ---------------------------------------------------------------- equality constraints
ctu_eq_def ctu_default_eq_def(void) {
  ctu_eq_def def;
  def.target = 0.0;
  def.band = 0.0;
  def.thickness = 0.0;
  def.tol = 1e-5;
  return def;
}

ct_status ctu_eq_check(const ctu_eq_def* def) {
  if (!def) return CT_ERR_ARG;
  if (!isfinite(def->target) || !isfinite(def->band) || !isfinite(def->thickness) ||
      !isfinite(def->tol))
    return CT_ERR_RANGE;
  if (def->band < 0.0 || def->thickness < 0.0 || def->tol < 0.0) return CT_ERR_RANGE;
  if (def->thickness > def->band) return CT_ERR_RANGE;
  return CT_OK;
}

void ctu_eq_sides(const ctu_eq_def* def, ctu_ineq_def* lower, ctu_ineq_def* upper) {
  // lower: x >= target - band, its zone goes up; upper: x <= target + band, its zone goes down
  lower->ti = def->target - def->band;
  lower->thickness = def->thickness;
  lower->side = 1;
  lower->tol = def->tol;
  lower->coach_hold = 0;
  upper->ti = def->target + def->band;
  upper->thickness = def->thickness;
  upper->side = -1;
  upper->tol = def->tol;
  upper->coach_hold = 0;
}

void ctu_eq_eval(const ctu_eq_def* def, double xc, double xt, ctu_transition* out,
                int* side_out, ctu_eq_rule* rule_out) {
  ctu_ineq_def lo, hi;
  int side;
  ctu_eq_rule rule;
  ctu_eq_sides(def, &lo, &hi);

  // rule 1: a violated side drives the row (both cannot be violated: band >= 0)
  if (is_beyond(&lo, xt)) {
    side = -1;
    rule = CT_EQ_RULE_TRAINEE_VIOLATES;
  } else if (is_beyond(&hi, xt)) {
    side = 1;
    rule = CT_EQ_RULE_TRAINEE_VIOLATES;
  } else if (lo.thickness > 0 && xt < ctu_ineq_td(&lo)) {
    // rule 2: the trainee is inside a side's zone: that side holds it (f = max(f_lo, f_hi),
    // continuous in the coach's value)
    side = -1;
    rule = CT_EQ_RULE_TRAINEE_IN_ZONE;
  } else if (hi.thickness > 0 && xt > ctu_ineq_td(&hi)) {
    side = 1;
    rule = CT_EQ_RULE_TRAINEE_IN_ZONE;
  } else if (xc < ctu_ineq_td(&lo)) {
    // rule 3: the coach is outside the ambiguous band [TD_lo, TD_hi]
    side = -1;
    rule = CT_EQ_RULE_COACH_SIDE;
  } else if (xc > ctu_ineq_td(&hi)) {
    side = 1;
    rule = CT_EQ_RULE_COACH_SIDE;
  } else {
    // rule 4: the coach is in the ambiguous band: the limit nearer the trainee (lower on a tie)
    side = (xt - lo.ti <= hi.ti - xt) ? -1 : 1;
    rule = CT_EQ_RULE_AMBIGUOUS;
  }

  // a NaN xc or xt fails every comparison above and is caught by the evaluation (NaN values)
  ctu_ineq_eval(side < 0 ? &lo : &hi, xc, xt, out);
  if (side_out) *side_out = side;
  if (rule_out) *rule_out = rule;
}
