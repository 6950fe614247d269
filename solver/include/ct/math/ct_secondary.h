// ct_secondary.h: the secondary task dz (paper section 2 and step 3 of section 5).
//
//   dz = sat(gain * gap, limit) + coach_increment
//
// gap (nv) = the COACH-TRAINEE configuration gap (ct_qpos_diff(trainee -> coach)),
// coach_increment (nv) = the COACH's own joint increment over the step (its current
// kinematics). The saturation keeps the little-movement hypothesis: gain * gap is scaled as a
// whole (its direction kept) by s = min(1, limit / max_i |gain * gap_i|) so that its largest
// component is at most limit = gap_rate * dt (rad for hinges, m for slides and the free
// joint's translation). The coach increment is never saturated.
#ifndef CT_SECONDARY_H
#define CT_SECONDARY_H

typedef struct ctu_secondary_def_ {
  double gap_rate;   // largest closing speed of the gap, rad/s (or m/s); default 1.0
  double gap_gain;   // fraction of the gap to close per step before saturation, [0,1]
                     // (clamped); default 1
} ctu_secondary_def;

// Default definition.
ctu_secondary_def ctu_default_secondary_def(void);

// dz (n) from gap (n) and coach_inc (n) over a step of dt seconds. gap or coach_inc may be
// NULL (0). def NULL means the defaults. Returns the saturation factor s applied to
// gain * gap (1 = not saturated). A negative or NaN limit counts as 0; a non-finite gap entry
// drops the whole gap (s = 0, dz = coach_inc).
double ctu_secondary_task(const ctu_secondary_def* def, double* dz, const double* gap,
                         const double* coach_inc, int n, double dt);

#endif
