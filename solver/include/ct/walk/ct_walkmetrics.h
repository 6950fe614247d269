// ct_walkmetrics.h: MuJoCo's validation of every output frame of a walking run, and the
// metrics computed from the frame series (exact definitions in docs/metrics.md).
//
// Per frame, mj_collision between the foot/toe geoms and the floor (the only pairs the walker
// lets collide) gives the signed distance of the lowest geometry of each foot: negative is
// penetration, positive within the contact margin is Float. Both structures are checked: the
// trainee and the coach.
#ifndef CT_WALKMETRICS_H
#define CT_WALKMETRICS_H

#include <mujoco/mujoco.h>
#include "ct/walk/ct_walker.h"

enum { CT_BODY_TRAINEE = 0, CT_BODY_COACH = 1 };

#define CT_LEG_NJOINT 7   // hip flex, abd, rot, knee, ankle flex, ankle inv, toe

// One output frame, as validated.
typedef struct ct_walk_frame_ {
  double t;                      // s, exactly k / fps
  double geo[2][2];              // [body][side] lowest geometry of the foot above the floor, m
                                 // (negative = penetration; = margin when nothing is that close)
  double pz[2][2][4];            // [body][side][point] height of the four points, m
  double pxy[2][2][4][2];        // [body][side][point] horizontal position, m
  double q[2][2][CT_LEG_NJOINT]; // [body][side][joint] leg joint angles, rad
  double f[2];                   // [side] transition value of the last step
  int state[2];                  // [side] CT_LEG_DIRECT / CT_LEG_INVERSE
  int active[2];                 // [side] CT_POINT_* driving the correction
  int limit_violations;          // trainee joints outside their range in this frame
} ct_walk_frame;

// Parameters of the metrics (their defaults are the field's usual values).
typedef struct ct_metrics_def_ {
  double contact_height;   // m, a point is in contact below this height; default 0.005
  double skate_height;     // m, foot-skating ratio contact height (GMD); default 0.05
  double skate_speed;      // m/s, foot-skating speed threshold (GMD); default 0.5
  double window;           // s, half-width of the lift-off acceleration window, and the
                           // averaging span of the snap's velocities; default 0.05
  double band_top;         // m, top of the touchdown band (slowdown ratio); default 0.03
  double band_bottom;      // m, bottom of the touchdown band, > 0 so that a point held
                           // within the constraint's tolerance counts as down; default 0.001
  double margin;           // m, the walker's contact margin (caps Float); default 0.05
} ct_metrics_def;

// Default metric parameters.
ct_metrics_def ct_default_metrics_def(void);

// Fill the geometric and point parts of a frame for one structure (d after ct_kin_forward):
// runs mj_collision on d. margin caps the distance when no contact is reported.
void ct_walk_validate(const mjModel* m, mjData* d, const ct_walker_map* map, double margin,
                      int body, ct_walk_frame* fr);

// Count the trainee joints of d outside their range (limited joints, by more than 1e-9).
int ct_walk_limit_violations(const mjModel* m, const mjData* d);

// The metrics of a run (see docs/metrics.md). Values in mm, ms, degrees, ratios.
typedef struct ct_walk_metrics_ {
  double penetration_max_mm, penetration_mean_mm;        // trainee geometry
  double coach_penetration_max_mm, coach_penetration_mean_mm;
  double points_penetration_max_mm;                      // trainee's four points
  int hidden_penetration_frames;                         // geometry below, points not
  double float_mean_mm, coach_float_mean_mm;
  double skate_mean_mm, coach_skate_mean_mm;
  double skating_ratio, coach_skating_ratio;
  double liftoff_delay_ms;       // mean trainee - coach lift-off time
  double liftoff_accel_ratio;    // mean peak |a_z| trainee / coach around lift-off
  double touchdown_speed_ratio;  // mean |v_z| trainee at its touchdown / coach at its own
  double touchdown_lag_mm;       // mean height at which the trainee starts lagging the coach
  int liftoff_events, touchdown_events;
  double joint_rms_deg, joint_max_deg;   // trainee vs coach, leg joints, all frames
  double joint_rms_direct_deg;           // legs under pure direct kinematics (f = 0)
  double joint_vel_jump_max_deg_s;       // largest frame-to-frame joint velocity jump
  double direct_fraction;                // (frame, leg) pairs with f = 0
  int joint_limit_violations;            // (frame, joint) pairs out of range
  int frames;
} ct_walk_metrics;

// The artifact measures, taken on a trace of states at arbitrary increasing times (the
// accepted internal steps of a run, ct_walk_trace) with the height of each foot's lowest point
// linear between two states (docs/metrics.md, "Artifact measures"). Events:
//   stance: the point at or below contact_height, interrupted less than 0.1 s (merged), at
//   least 0.05 s long; its lift-off and touchdown are the interpolated crossings of
//   contact_height; a trainee event is matched to the coach's nearest within 0.25 s.
// The times (delay, descent) are taken on both bodies clipped at the floor (z < 0 read as 0):
// the coach clipped is the motion of a follower that only respects the floor, sampled at the
// same states, so that a floor-respecting trainee sampled coarsely is not credited with a
// delay or a slowdown by the interpolation between its state on the floor and the next one.
// liftoff_delay_crossing_ms: mean t_liftoff(trainee) - t_liftoff(coach), both
//   crossings of contact_height: for a coach below the floor, measured from its floor
//   crossing, not its start of rise.
// liftoff_snap_ratio: mean J(trainee) / J(coach), J = the largest velocity jump of a body's
//   lift-off, jump(x) = the mean vertical velocity over [x, x + window] minus that over
//   [x - window, x] (m/s: a jump over a fixed span, whatever the frame rate), its largest value
//   for x from the coach's start of rise (its last lowest state in the stance) to its crossing
//   + window, and for the trainee over the same span before its own crossing, to its crossing
//   + window; 1 = as abrupt as the coach's own lift-off.
// touchdown_slowdown_ratio: mean T(coach) / T(trainee), T = the time from the last downward
//   crossing of band_top before touchdown to the first crossing of band_bottom; 1 = the
//   coach's descent, below 1 = slowed before contact (mattress).
typedef struct ct_walk_artifacts_ {
  double liftoff_delay_crossing_ms;
  double liftoff_snap_ratio;
  double touchdown_slowdown_ratio;
  int liftoff_events;             // matched lift-offs (delay and snap)
  int snap_events;                // of which with a coach dv > 1e-3 m/s (the snap's mean)
  int slowdown_events;            // matched touchdowns through the whole band
} ct_walk_artifacts;

// Compute the artifact measures of a trace of n states: t (n) increasing, z (4 n) as in
// ct_walk_trace ([i * 4 + body * 2 + side], body 0 trainee, 1 coach). A measure without an
// event is 0 (its count says so).
void ct_walk_artifacts_compute(const ct_metrics_def* def, const double* t, const double* z,
                               int n, ct_walk_artifacts* out);

// Compute the metrics of n frames spaced by dt seconds.
void ct_walk_metrics_compute(const ct_metrics_def* def, const ct_walk_frame* frames, int n,
                             double dt, ct_walk_metrics* out);

#endif
