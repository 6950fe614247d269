// ct_glass.h: the paper's second example (section 3.3), an arm motion corrected to hold a
// glass of water near the horizontal: the glass's two tilt angles as measures, and the
// coach's arm motion. The arm (ct_glassmodel.h) holds a glass whose axis n is the local z of
// the site "glass". Its two tilt angles (radians, 0 when upright)
//   alpha1 = atan2(-n_y, n_z)   (about world x),   alpha2 = atan2(n_x, n_z)   (about world y)
// are two measures, each held by an equality constraint (ctu_eq_def, target 0) in one call of
// ct_correct_chain on the 7 arm dofs: the solution is vectorial, F = diag(f1, f2).
// The experiment (config, run, metrics): ct/exp/ct_glassexp.h. Numbers: docs/glass.md.
#ifndef CT_GLASS_H
#define CT_GLASS_H

#include <mujoco/mujoco.h>
#include "ct/kin/ct_coach.h"
#include "ct/kin/ct_constraint.h"
#include "ct/glass/ct_glassmodel.h"

// ---------------------------------------------------------------- the tilt measures
// The two angles (rad) of a unit axis n (world).
void ct_glass_angles(double alpha[2], const double n[3]);

// Their gradients with respect to n: grad (2 x 3, row-major).
void ct_glass_angles_grad(double grad[6], const double n[3]);

// Axis of the glass in world coordinates (the site's local z, after ct_kin_forward).
void ct_glass_axis(const mjData* d, int site, double n[3]);

typedef struct ct_glass_tilt_ {
  int site;    // site id of the glass
  int angle;   // 0 = alpha1 (about world x), 1 = alpha2 (about world y)
} ct_glass_tilt;

// Measure of one tilt angle (rad). Its Jacobian row: with jacr (3 x nv) the rotational
// Jacobian of the site (mj_jacSite), dn = omega x n = -[n]x jacr dq, so
//   J = (d alpha / d n) (-[n]x jacr).
ct_measure ct_measure_glass_tilt(const ct_glass_tilt* gt);

// ---------------------------------------------------------------- the coach
// A closed-form periodic motion: joint j follows
//   q_j(t) = scale * sum_k a_jk (sin(2 pi k t / period + phi_jk) - sin(phi_jk)),  k = 1..3,
// so q(0) = 0 (glass upright) and q(t + period) = q(t). With scale 1 the amplitudes are tens
// of degrees and the glass tilts by up to 60 deg (docs/glass.md).
typedef struct ct_glass_coach_def_ {
  double period;   // s; default 4
  double scale;    // multiplier of every amplitude, >= 0; default 1
} ct_glass_coach_def;

// Default coach.
ct_glass_coach_def ct_default_glass_coach_def(void);

typedef struct ct_glass_coach_ {
  ct_glass_coach_def def;
  ct_glass_map map;
  int nq;
  ct_coach coach;   // name "glass-arm", periodic (duration INFINITY); ctx = this struct
} ct_glass_coach;

// Set up the coach on an arm model (gc must not move afterwards: coach.ctx points to it).
ct_status ct_glass_coach_init(ct_glass_coach* gc, const ct_glass_coach_def* def,
                              const mjModel* m, char* err, int err_sz);

#endif
