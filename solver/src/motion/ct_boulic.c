// ct_boulic.c: the global human walking model (Boulic, Magnenat Thalmann, Thalmann 1990) as
// written in shared/docs/walking-model.md. Degrees and phases as in the model inside; radians
// and metres in the output. See docs/coach-boulic.md.
#include "ct/motion/ct_boulic.h"

#include "ct/base/ct_clock.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#define BOULIC_DEG2RAD  (CT_PI / 180.0)
#define BOULIC_RV_MAX   3.0      // the model's range of relative velocity
#define BOULIC_RV_VALID 2.3      // its usual published validity for walking
#define BOULIC_RV_AB    0.5      // class a / b boundary
#define BOULIC_RV_BC    1.3      // class b / c boundary

static void boulic_err(char* err, int err_sz, const char* fmt, ...) {
  va_list ap;
  if (!err || err_sz <= 0) return;
  va_start(ap, fmt);
  vsnprintf(err, (size_t)err_sz, fmt, ap);
  va_end(ap);
}

ct_boulic_def ct_default_boulic_def(void) {
  ct_boulic_def def;
  def.speed = 1.4;
  def.height = 1.75;
  def.hip_gain = 1.0;
  def.knee_gain = 1.0;
  def.ankle_gain = 1.0;
  def.step_gain = 1.0;
  def.hip_blend = 0.1;
  return def;
}

// a gain field in [lo, hi]
static int boulic_bad(double v, double lo, double hi) { return !isfinite(v) || v < lo || v > hi; }

ct_status ct_boulic_check(const ct_boulic_def* def, char* err, int err_sz) {
  double ht, rv, dc;
  if (!def) {
    boulic_err(err, err_sz, "ct_boulic_check: no definition");
    return CT_ERR_ARG;
  }

  // height first: the speed's range depends on it
  if (boulic_bad(def->height, 1.0, 2.5)) {
    boulic_err(err, err_sz, "height = %g m outside [1, 2.5] m", def->height);
    return CT_ERR_RANGE;
  }
  ht = CT_GAIT_HT_RATIO * def->height;
  rv = def->speed / ht;
  if (!isfinite(def->speed) || !(rv > 0.0) || rv > BOULIC_RV_MAX) {
    boulic_err(err, err_sz,
               "speed = %g m/s gives RV = V / Ht = %g, outside (0, 3], the range of the walking "
               "model (speed in (0, %.4g] m/s for height %g m; the published validity for "
               "walking is usually RV <= 2.3, i.e. %.4g m/s)",
               def->speed, rv, BOULIC_RV_MAX * ht, def->height, BOULIC_RV_VALID * ht);
    return CT_ERR_RANGE;
  }

  // personification gains
  if (boulic_bad(def->hip_gain, 0.0, 2.0)) {
    boulic_err(err, err_sz, "hip_gain = %g outside [0, 2]", def->hip_gain);
    return CT_ERR_RANGE;
  }
  if (boulic_bad(def->knee_gain, 0.0, 2.0)) {
    boulic_err(err, err_sz, "knee_gain = %g outside [0, 2]", def->knee_gain);
    return CT_ERR_RANGE;
  }
  if (boulic_bad(def->ankle_gain, 0.0, 2.0)) {
    boulic_err(err, err_sz, "ankle_gain = %g outside [0, 2]", def->ankle_gain);
    return CT_ERR_RANGE;
  }
  if (boulic_bad(def->step_gain, 0.5, 2.0)) {
    boulic_err(err, err_sz, "step_gain = %g outside [0.5, 2]", def->step_gain);
    return CT_ERR_RANGE;
  }
  // a walk needs a double support: 0.252 Dc - 0.143 > 0 (shorter cycles are running)
  dc = def->step_gain * 1.346 * sqrt(rv) / rv;
  if (!(0.252 * dc - 0.143 > 0.0)) {
    boulic_err(err, err_sz,
               "step_gain = %g at speed %g m/s gives a cycle of %.4g s and a double support "
               "0.252 Dc - 0.143 = %.3g s <= 0 (no longer walking; step_gain must exceed %.4g)",
               def->step_gain, def->speed, dc, 0.252 * dc - 0.143,
               def->step_gain * (0.143 / 0.252) / dc);
    return CT_ERR_RANGE;
  }
  if (boulic_bad(def->hip_blend, 0.0, 1.0)) {
    boulic_err(err, err_sz, "hip_blend = %g outside [0, 1]", def->hip_blend);
    return CT_ERR_RANGE;
  }
  return CT_OK;
}

// ---------------------------------------------------------------- curves

// periodic curve of n control points (phase, degrees), stored in radians
static ct_status boulic_curve(ctu_pchip* p, double pts[][2], int n, const char* name,
                              char* err, int err_sz) {
  double x[8], y[8];
  ct_status st;
  for (int i = 0; i < n; i++) {
    x[i] = pts[i][0];
    y[i] = pts[i][1] * BOULIC_DEG2RAD;
  }
  st = ctu_pchip_init_periodic(p, x, y, n);
  if (st != CT_OK) boulic_err(err, err_sz, "ct_boulic_init: %s curve: %s", name, ct_strerror(st));
  return st;
}

// exact mean over one period of a periodic PCHIP (the integral of each cubic Hermite piece is
// h (y0 + y1) / 2 + h^2 (s0 - s1) / 12)
static double boulic_curve_mean(const ctu_pchip* p) {
  double sum = 0.0;
  for (int i = 0; i < p->n - 1; i++) {
    double h = p->x[i + 1] - p->x[i];
    sum += h * 0.5 * (p->y[i] + p->y[i + 1]) + h * h * (p->s[i] - p->s[i + 1]) / 12.0;
  }
  return sum;   // the knots span exactly one period
}

// minimum of a PCHIP: at a knot, since every piece is monotone between its knots
static double boulic_curve_min(const ctu_pchip* p) {
  double m = p->y[0];
  for (int i = 1; i < p->n; i++) m = fmin(m, p->y[i]);
  return m;
}

// hip flexion control points of a class (u for class c)
static void boulic_hip_points(ct_boulic_class c, double rv, double u, double pts[3][2]) {
  if (c == CT_BOULIC_CLASS_A) {
    pts[0][0] = -0.1;  pts[0][1] = 50.0 * rv;
    pts[1][0] = 0.5;   pts[1][1] = -30.0 * rv;
    pts[2][0] = 0.9;   pts[2][1] = 50.0 * rv;
  } else if (c == CT_BOULIC_CLASS_B) {
    pts[0][0] = -0.1;  pts[0][1] = 25.0;
    pts[1][0] = 0.5;   pts[1][1] = -15.0;
    pts[2][0] = 0.9;   pts[2][1] = 25.0;
  } else {
    pts[0][0] = 0.2 * u - 0.1;  pts[0][1] = 25.0 + 5.0 * u;
    pts[1][0] = 0.5;            pts[1][1] = -15.0;
    pts[2][0] = 0.9;            pts[2][1] = 25.0 + 6.0 * u;
  }
}

static ct_status boulic_curves(ct_boulic* s, char* err, int err_sz) {
  const double rv = s->rv, u = s->u, rds = s->rds;
  const ct_boulic_class c = s->gclass;
  double hip[3][2], knee[4][2], ankle[5][2], thorax[4][2], elbow[3][2];
  ct_status st;

  // hip flexion (thigh from the vertical, + forward); class c keeps the class b curve for the
  // blend across RV = 1.3
  boulic_hip_points(c, rv, u, hip);
  if ((st = boulic_curve(&s->hip, hip, 3, "hip", err, err_sz)) != CT_OK) return st;
  if (c == CT_BOULIC_CLASS_C) {
    boulic_hip_points(CT_BOULIC_CLASS_B, rv, 0.0, hip);
    if ((st = boulic_curve(&s->hip_b, hip, 3, "hip (class b)", err, err_sz)) != CT_OK) return st;
  } else {
    s->hip_b = s->hip;
  }

  // knee flexion
  if (c == CT_BOULIC_CLASS_C) {
    knee[0][0] = 0.17 - 0.05 * u;  knee[0][1] = 3.0 + 22.0 * u;
    knee[1][0] = 0.4;              knee[1][1] = 3.0;
    knee[2][0] = 0.75 - 0.05 * u;  knee[2][1] = 70.0 - 5.0 * u;
    knee[3][0] = 1.0 - 0.03 * u;   knee[3][1] = 3.0 + 3.0 * u;
  } else {
    knee[0][0] = 0.17;  knee[0][1] = 3.0;
    knee[1][0] = 0.4;   knee[1][1] = 3.0;
    knee[2][0] = 0.75;  knee[2][1] = c == CT_BOULIC_CLASS_A ? 140.0 * rv : 70.0;
    knee[3][0] = 1.0;   knee[3][1] = 3.0;
  }
  if ((st = boulic_curve(&s->knee, knee, 4, "knee", err, err_sz)) != CT_OK) return st;

  // ankle (+ dorsiflexion); the toe-off point sits at RDs, in (0.5, 0.752) for every walk
  ankle[3][0] = rds;
  if (c == CT_BOULIC_CLASS_A) {
    ankle[0][0] = 0.0;   ankle[0][1] = -3.0;
    ankle[1][0] = 0.08;  ankle[1][1] = -30.0 * rv - 3.0;
    ankle[2][0] = 0.5;   ankle[2][1] = 22.0 * rv - 3.0;
    ankle[3][1] = -34.0 * rv - 3.0;
    ankle[4][0] = 0.85;  ankle[4][1] = -3.0;
  } else if (c == CT_BOULIC_CLASS_B) {
    ankle[0][0] = 0.0;   ankle[0][1] = -3.0;
    ankle[1][0] = 0.08;  ankle[1][1] = -18.0;
    ankle[2][0] = 0.5;   ankle[2][1] = 8.0;
    ankle[3][1] = -20.0;
    ankle[4][0] = 0.85;  ankle[4][1] = -3.0;
  } else {
    ankle[0][0] = 0.0;            ankle[0][1] = 5.0 * u - 3.0;
    ankle[1][0] = 0.08;           ankle[1][1] = 4.0 * u - 18.0;
    ankle[2][0] = 0.5 - 0.1 * u;  ankle[2][1] = 8.0 - 3.0 * u;
    ankle[3][1] = -20.0 - 8.0 * u;
    ankle[4][0] = 0.85;           ankle[4][1] = 5.0 * u - 3.0;
  }
  if ((st = boulic_curve(&s->ankle, ankle, 5, "ankle", err, err_sz)) != CT_OK) return st;

  // thorax torsion, every class
  thorax[0][0] = 0.1;  thorax[0][1] = 4.0 * rv / 3.0;
  thorax[1][0] = 0.4;  thorax[1][1] = -1.5 * rv;
  thorax[2][0] = 0.6;  thorax[2][1] = -4.0 * rv / 3.0;
  thorax[3][0] = 0.9;  thorax[3][1] = 1.5 * rv;
  if ((st = boulic_curve(&s->thorax, thorax, 4, "thorax", err, err_sz)) != CT_OK) return st;

  // elbow flexion (class c with u = (RV - 1.3) / 1.7, not the (RV - .13) of one encoding)
  if (c == CT_BOULIC_CLASS_A) {
    elbow[0][0] = 0.05;  elbow[0][1] = 6.0 * rv + 3.0;
    elbow[1][0] = 0.5;   elbow[1][1] = 34.0 * rv + 3.0;
    elbow[2][0] = 0.9;   elbow[2][1] = 10.0 * rv + 3.0;
  } else if (c == CT_BOULIC_CLASS_B) {
    double r = rv - 0.5;
    elbow[0][0] = 0.05;             elbow[0][1] = 6.0 + 10.0 * r;
    elbow[1][0] = 0.5 + 0.0125 * r; elbow[1][1] = 20.0 + 30.0 * r;
    elbow[2][0] = 0.9;              elbow[2][1] = 8.0 + 11.25 * r;
  } else {
    elbow[0][0] = 0.05;             elbow[0][1] = 14.0 - 6.0 * u;
    elbow[1][0] = 0.51 + 0.04 * u;  elbow[1][1] = 44.0 + 26.0 * u;
    elbow[2][0] = 0.9 - 0.1 * u;    elbow[2][1] = 17.0 - 6.0 * u;
  }
  return boulic_curve(&s->elbow, elbow, 3, "elbow", err, err_sz);
}

// ---------------------------------------------------------------- init

ct_status ct_boulic_init(ct_boulic* s, const ct_boulic_def* def, char* err, int err_sz) {
  ct_status st;
  double rv;
  if (!s) {
    boulic_err(err, err_sz, "ct_boulic_init: no state");
    return CT_ERR_ARG;
  }
  if ((st = ct_boulic_check(def, err, err_sz)) != CT_OK) return st;
  memset(s, 0, sizeof(*s));
  s->def = *def;

  // global parameters from the speed (step_gain lengthens the cycle at the same speed)
  s->ht = CT_GAIT_HT_RATIO * def->height;
  s->rv = rv = def->speed / s->ht;
  s->rlc = 1.346 * sqrt(rv);
  s->lc = def->step_gain * s->rlc * s->ht;
  s->dc = s->lc / def->speed;
  s->ds = 0.752 * s->dc - 0.143;
  s->swing = 0.248 * s->dc + 0.143;
  s->dsupport = 0.252 * s->dc - 0.143;
  s->rds = s->ds / s->dc;
  s->foot_opening = (8.5 - 1.4 * rv) * BOULIC_DEG2RAD;

  // gait class
  if (rv < BOULIC_RV_AB) {
    s->gclass = CT_BOULIC_CLASS_A;
  } else if (rv < BOULIC_RV_BC) {
    s->gclass = CT_BOULIC_CLASS_B;
  } else {
    s->gclass = CT_BOULIC_CLASS_C;
    s->u = (rv - BOULIC_RV_BC) / 1.7;
  }

  // closed-form amplitudes. Erratum (docs/coach-boulic.md): the class a lateral and forward
  // amplitudes are written -0.128 RV^2 + 0.128 RV and -0.084 RV^2 + 0.084 RV, magnitudes that
  // peak at RV = 0.5 with exactly the class b values 0.032 and 0.021 but of the opposite sign;
  // they take the class b sign here, so the translations join at RV = 0.5
  s->av = 0.015 * rv;
  s->al = s->gclass == CT_BOULIC_CLASS_A ? 0.128 * rv * rv - 0.128 * rv : -0.032;
  s->aa = s->gclass == CT_BOULIC_CLASS_A ? 0.084 * rv * rv - 0.084 * rv : -0.021;
  s->a1 = s->gclass == CT_BOULIC_CLASS_A ? -8.0 * rv * rv + 8.0 * rv : 2.0;
  s->a2 = 1.66 * rv;
  s->a3 = 4.0 * rv;
  s->as = 9.88 * rv;

  // control-point curves and the blend weight of the hip
  if ((st = boulic_curves(s, err, err_sz)) != CT_OK) return st;
  s->hip_w = 1.0;
  if (s->gclass == CT_BOULIC_CLASS_C && def->hip_blend > 0.0) {
    s->hip_w = fmin(1.0, s->u / def->hip_blend);
  }

  // centres of the personification gains
  s->hip_ref =
      s->hip_w * boulic_curve_mean(&s->hip) + (1.0 - s->hip_w) * boulic_curve_mean(&s->hip_b);
  s->knee_ref = boulic_curve_min(&s->knee);
  s->ankle_ref = boulic_curve_mean(&s->ankle);
  return CT_OK;
}

// ---------------------------------------------------------------- evaluation

// phase in [0,1)
static double boulic_wrap(double p) {
  p -= floor(p);
  if (p >= 1.0 || p < 0.0) p = 0.0;   // rounding just below an integer
  return p;
}

// pelvis list (deg): four cosine pieces joining with zero slope at 0.15, 0.5, 0.65 and 1
static double boulic_list(double a2, double t) {
  if (t < 0.15) return -a2 + a2 * cos(2.0 * CT_PI * 10.0 * t / 3.0);
  if (t < 0.5) return -a2 - a2 * cos(2.0 * CT_PI * 10.0 * (t - 0.15) / 7.0);
  if (t < 0.65) return a2 - a2 * cos(2.0 * CT_PI * 10.0 * (t - 0.5) / 3.0);
  return a2 + a2 * cos(2.0 * CT_PI * 10.0 * (t - 0.65) / 7.0);
}

// the pose at right-leg phase cycles (in cycles) with progression x (m)
static void boulic_eval(const ct_boulic* s, double cycles, double x, ct_gait_pose* out) {
  const double tw = 2.0 * CT_PI;
  double ph[2], torsion, thorax;
  memset(out, 0, sizeof(*out));
  ph[CT_RIGHT] = boulic_wrap(cycles);
  ph[CT_LEFT] = boulic_wrap(ph[CT_RIGHT] + 0.5);
  out->phase = ph[CT_RIGHT];

  // translations (m): mean progression plus the forward, lateral and vertical oscillations
  out->pelvis_pos[0] = x + s->aa * sin(tw * (2.0 * ph[0] + 2.0 * (0.625 - s->rds)));
  out->pelvis_pos[1] = s->al * sin(tw * (ph[0] - 0.1));
  out->pelvis_pos[2] = -s->av + s->av * sin(tw * (2.0 * ph[0] - 0.35));

  // pelvis: list rotx(list) and torsion rotz(-torsion) keep the encoding's values; the
  // model's forward/back rotation is the upper body's (roty(-tilt), tilt <= 0 leans it
  // forward), so the pelvis segment does not tilt
  torsion = -s->a3 * cos(tw * ph[0]);
  out->pelvis_tilt = 0.0;
  out->pelvis_list = boulic_list(s->a2, ph[0]) * BOULIC_DEG2RAD;
  out->pelvis_torsion = torsion * BOULIC_DEG2RAD;

  // upper body, relative to the pelvis: forward lean = -tilt; the encoding's thorax torsion
  // is absolute (its upper body does not ride on the pelvis), so the pelvis torsion is removed
  out->trunk_tilt = (s->a1 - s->a1 * sin(tw * (2.0 * ph[0] - 0.1))) * BOULIC_DEG2RAD;
  thorax = ctu_pchip_eval(&s->thorax, ph[0]);
  out->thorax_torsion = thorax - out->pelvis_torsion;

  // legs and arms, each side at its own phase
  for (int k = 0; k < 2; k++) {
    const double p = ph[k];
    double hip = s->hip_w * ctu_pchip_eval(&s->hip, p);
    if (s->hip_w < 1.0) hip += (1.0 - s->hip_w) * ctu_pchip_eval(&s->hip_b, p);
    out->hip_flex[k] = s->hip_ref + s->def.hip_gain * (hip - s->hip_ref);
    out->knee_flex[k] =
        s->knee_ref + s->def.knee_gain * (ctu_pchip_eval(&s->knee, p) - s->knee_ref);
    out->ankle_flex[k] =
        s->ankle_ref + s->def.ankle_gain * (ctu_pchip_eval(&s->ankle, p) - s->ankle_ref);
    out->hip_rot[k] = s->foot_opening;   // external rotation opens the foot
    out->hip_abd[k] = 0.0;               // not in the model
    out->ankle_inv[k] = 0.0;
    out->toe_flex[k] = 0.0;
    out->shoulder_flex[k] = (3.0 - 0.5 * s->as - s->as * cos(tw * p)) * BOULIC_DEG2RAD;
    out->elbow_flex[k] = ctu_pchip_eval(&s->elbow, p);
  }
}

ct_status ct_boulic_pose(const ct_boulic* s, double t, ct_gait_pose* out) {
  if (!s || !out || !isfinite(t) || t < 0.0) return CT_ERR_ARG;
  boulic_eval(s, t / s->dc, s->def.speed * t, out);
  return CT_OK;
}

ct_status ct_boulic_pose_cycles(const ct_boulic* s, double cycles, ct_gait_pose* out) {
  if (!s || !out || !isfinite(cycles)) return CT_ERR_ARG;
  boulic_eval(s, cycles, cycles * s->lc, out);
  return CT_OK;
}

ct_status ct_boulic_pose_fn(const void* src, double t, ct_gait_pose* out) {
  return ct_boulic_pose((const ct_boulic*)src, t, out);
}

void ct_boulic_events(const ct_boulic* s, double heel_strike[2], double toe_off[2]) {
  heel_strike[CT_RIGHT] = 0.0;
  heel_strike[CT_LEFT] = 0.5;
  toe_off[CT_RIGHT] = s->rds;
  toe_off[CT_LEFT] = boulic_wrap(s->rds + 0.5);
}

void ct_boulic_summarize(const ct_boulic* s, ct_boulic_summary* out) {
  memset(out, 0, sizeof(*out));
  out->speed = s->def.speed;
  out->height = s->def.height;
  out->rv = s->rv;
  out->cycle_duration = s->dc;
  out->cycle_length = s->lc;
  out->step_length = 0.5 * s->lc;
  out->cadence = 120.0 / s->dc;
  out->support = s->ds;
  out->double_support = s->dsupport;
  out->rel_support = s->rds;
  out->foot_opening = s->foot_opening;
  out->gclass = s->gclass;
  out->gclass_name = (char)('a' + (int)s->gclass);
  out->u = s->u;
  out->beyond_validity = s->rv > BOULIC_RV_VALID;
}
