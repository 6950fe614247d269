// ct_transition.h: the transition function of paper section 3.1 (with the errata of
// shared/paper/NOTES.md) for inequality constraints, and the project's design for equality
// constraints (section 3.2, docs/transition.md). Pure functions, no MuJoCo.
//
// Inequality constraint on a scalar x, with COACH value xc and TRAINEE value xt:
//   side = +1:  x >= TI, direct threshold TD = TI + thickness (floor: x = height, TI = 0)
//   side = -1:  x <= TI, direct threshold TD = TI - thickness
//   Min = min(TI,TD), Max = max(TI,TD), Trans = TD - TI, signe = sign(Trans)
//   Tg = clamp((xc - Min) / (Max - Min), 0, 1)                      (erratum 2)
//   d  = (1 - signe)/2 + signe Tg
//   D  = Tg - (xt - Min) / (Max - Min),   Delta = signe D
//   f  = 0 if Delta <= d - 1,  1 if Delta >= d,  else the cubic      (erratum 3)
//   goal given to the trainee = Min + Tg (Max - Min) = clamp(xc, Min, Max)
// Zero thickness (TD = TI) is a strict switch without transition:
//   f = 1 if the trainee is beyond TI by more than tol, or within tol of TI while the coach
//   is not strictly on the allowed side; f = 0 otherwise. goal = TI. Tg, d, D, Delta are set
//   to 0, 0.5, 0, 0 (Trans = 0, signe = 0). "Strictly on the allowed side" uses the same
//   tolerance as "on the limit": side (xc - TI) > tol (a coach within tol of TI is on it).
// A non-finite xc or xt gives NaN for Tg, d, D, Delta, f, goal, dx and violated = 0 (the
// caller counts it as a numerical warning).
#ifndef CT_TRANSITION_H
#define CT_TRANSITION_H

#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- the surface
// f(d, Delta) of Fig. 4 with the clamps: 0 for Delta <= d-1, 1 for Delta >= d, else
// -2 Delta^3 + 3(2d-1) Delta^2 - 6 d (d-1) Delta + 2 d^3 - 3 d^2 + 1.
double ctu_transition_f(double d, double delta);

// ---------------------------------------------------------------- inequality constraints
typedef struct ctu_ineq_def_ {
  double ti;         // inverse-kinematics threshold TI (units of x: m for a height); default 0
  double thickness;  // |TD - TI| >= 0 (units of x); 0 = strict switch; default 0.02
  int side;          // +1: x >= TI (TD above), -1: x <= TI (TD below); default +1
  double tol;        // tolerance on x for "on the limit" and "violated" (units of x); default 1e-5
  int coach_hold;    // zero thickness only. 0 (default): the strict switch above, the limit of
                     // the transition function as the zone thins (a trainee above TI + tol is
                     // released). 1: the constraint is also held (f = 1, goal TI) while the
                     // COACH is on or beyond TI, wherever the trainee is: the classic switch
                     // that produces the paper's "magnetic shoes"
} ctu_ineq_def;

// Default definition: floor at 0, x >= 0, 2 cm zone, 10 um tolerance.
ctu_ineq_def ctu_default_ineq_def(void);

// CT_OK, or CT_ERR_RANGE (negative or non-finite thickness, non-finite ti, tol < 0 or
// non-finite, side not +-1); CT_ERR_ARG for NULL.
ct_status ctu_ineq_check(const ctu_ineq_def* def);

// Direct threshold TD of a definition.
double ctu_ineq_td(const ctu_ineq_def* def);

// Every variable of section 3.1 for one evaluation (diagnostics as data).
typedef struct ctu_transition_ {
  double min, max;   // Min, Max
  double trans;      // Trans = TD - TI
  int signe;         // sign of Trans (0 for a zero-thickness zone)
  double tg;         // normalised trainee goal, [0,1]
  double d;          // normalised goal-to-IK-limit distance, [0,1]
  double D;          // normalised deviation trainee goal - trainee
  double delta;      // Delta = signe D
  double f;          // transition value, [0,1]
  double goal;       // trainee goal in units of x
  double dx;         // nominal task: goal - xt
  int violated;      // 1 if the trainee is beyond TI by more than tol
} ctu_transition;

// Evaluate the transition for coach value xc and trainee value xt (def passes ctu_ineq_check).
void ctu_ineq_eval(const ctu_ineq_def* def, double xc, double xt, ctu_transition* out);

// ---------------------------------------------------------------- equality constraints
// x = target within a band, built from two non-overlapping inequality constraints:
//   lower: x >= target - band,  TD_lo = target - band + thickness
//   upper: x <= target + band,  TD_hi = target + band - thickness
// valid when 0 <= thickness <= band (band = thickness = 0 is a strict equality).
// One of the two drives the row (see docs/transition.md):
//   1. the trainee violates one side            -> that side;
//   2. else the trainee is inside a side's zone (xt < TD_lo, xt > TD_hi) -> that side;
//   3. else the coach is below TD_lo (above TD_hi) -> lower (upper);
//   4. else (coach in the ambiguous band [TD_lo, TD_hi]) -> the side whose TI is nearer
//      the trainee (lower on a tie).
// Since each side's f depends only on xt inside the band, rules 1-2 give f = max(f_lo, f_hi)
// and the selection never makes f jump when the coach moves.
typedef struct ctu_eq_def_ {
  double target;     // x value to hold (units of x); default 0
  double band;       // half-width of the allowed band >= 0 (units of x); default 0
  double thickness;  // transition zone inside the band, 0 <= thickness <= band; default 0
  double tol;        // as in ctu_ineq_def; default 1e-5
} ctu_eq_def;

// Default definition: strict equality x = 0.
ctu_eq_def ctu_default_eq_def(void);

// CT_OK, or CT_ERR_RANGE (negative band, thickness or tol, thickness > band, non-finite);
// CT_ERR_ARG for NULL.
ct_status ctu_eq_check(const ctu_eq_def* def);

// The two inequality constraints of an equality constraint.
void ctu_eq_sides(const ctu_eq_def* def, ctu_ineq_def* lower, ctu_ineq_def* upper);

typedef enum ctu_eq_rule_ {
  CT_EQ_RULE_TRAINEE_VIOLATES = 1,  // rule 1
  CT_EQ_RULE_TRAINEE_IN_ZONE = 2,   // rule 2
  CT_EQ_RULE_COACH_SIDE = 3,        // rule 3
  CT_EQ_RULE_AMBIGUOUS = 4          // rule 4: resolved by the trainee's situation
} ctu_eq_rule;

// Evaluate: out holds the transition of the selected side; *side_out = -1 (lower) or +1
// (upper) and *rule_out the rule that chose it (either pointer may be NULL). Note that
// side_out names the limit, not the orientation: the lower side is the ctu_ineq_def with
// side = +1 (x >= target - band). "Violates" in rule 1 means beyond TI by more than tol.
void ctu_eq_eval(const ctu_eq_def* def, double xc, double xt, ctu_transition* out,
                int* side_out, ctu_eq_rule* rule_out);

#endif
