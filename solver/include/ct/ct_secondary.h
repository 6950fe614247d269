// ct_secondary.h: the secondary task dz (paper section 2 and step 3 of section 5).
//
//   dz = sat(gap, limit) + coach_increment
//
// gap (nv) = the COACH-TRAINEE configuration gap (ct_qpos_diff(trainee -> coach)),
// coach_increment (nv) = the COACH's own joint increment over the step (its current
// kinematics). The saturation keeps the little-movement hypothesis: the gap is scaled as a
// whole (its direction kept) so that its largest component is at most
// limit = gap_rate * dt (rad for hinges, m for slides and the free joint's translation).
#ifndef CT_SECONDARY_H
#define CT_SECONDARY_H

typedef struct ct_secondary_def_ {
  double gap_rate;   // largest closing speed of the gap, rad/s (or m/s); default 1.0
  double gap_gain;   // fraction of the gap to close per step before saturation, [0,1]; default 1
} ct_secondary_def;

// Default definition.
ct_secondary_def ct_default_secondary_def(void);

// dz (n) from gap (n) and coach_inc (n) over a step of dt seconds. coach_inc may be NULL (0).
// Returns the saturation factor applied to the gap (1 = not saturated).
double ct_secondary_task(const ct_secondary_def* def, double* dz, const double* gap,
                         const double* coach_inc, int n, double dt);

#endif
