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
#include "ct/ct_walker.h"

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
  double window;           // s, half-width of the lift-off acceleration window; default 0.05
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

// Compute the metrics of n frames spaced by dt seconds.
void ct_walk_metrics_compute(const ct_metrics_def* def, const ct_walk_frame* frames, int n,
                             double dt, ct_walk_metrics* out);

#endif
