// ct_glass.h: the paper's second example (section 3.3), an arm motion corrected to hold a
// glass of water near the horizontal. A 7-dof arm fixed to the world (shoulder 3 hinges,
// elbow, forearm pronation, wrist 2 hinges) holds a glass (a cylinder) whose axis n is the
// local z of the site "glass". Its two tilt angles (radians, 0 when upright)
//   alpha1 = atan2(-n_y, n_z)   (about world x),   alpha2 = atan2(n_x, n_z)   (about world y)
// are two measures, each held by an equality constraint (ct_eq_def, target 0) in one call of
// ct_correct_chain on the 7 arm dofs: the solution is vectorial, F = diag(f1, f2).
// Config keys, metrics and measured numbers: docs/glass.md.
#ifndef CT_GLASS_H
#define CT_GLASS_H

#include <cjson/cJSON.h>
#include <mujoco/mujoco.h>
#include "ct/base/ct_cfg.h"
#include "ct/kin/ct_coach.h"
#include "ct/kin/ct_constraint.h"
#include "ct/correct/ct_correct.h"
#include "ct/kin/ct_kin.h"
#include "ct/math/ct_secondary.h"

#define CT_GLASS_NJOINT 7

// Joint names of the arm, in tree (dof) order.
extern const char* const ct_glass_joint_names[CT_GLASS_NJOINT];

// ---------------------------------------------------------------- the model
typedef struct ct_glass_arm_def_ {
  double upper_arm;     // m, shoulder to elbow (hanging down at q = 0); default 0.30
  double forearm;       // m, elbow to wrist (pointing forward, +x, at q = 0); default 0.26
  double hand;          // m, wrist to the glass's axis; default 0.08
  double glass_radius;  // m; default 0.035
  double glass_height;  // m; default 0.12
} ct_glass_arm_def;

// Default arm.
ct_glass_arm_def ct_default_glass_arm_def(void);

// Write the MJCF of the arm into buf (buf_sz bytes). At q = 0 the elbow is bent by 90 deg,
// the forearm points along +x and the glass stands upright. Returns CT_ERR_SIZE when buf is
// too small, CT_ERR_RANGE for a non-positive or non-finite length.
ct_status ct_glass_xml(const ct_glass_arm_def* def, char* buf, int buf_sz);

// Compile the arm (NULL and a message in err on failure).
mjModel* ct_glass_load(const ct_glass_arm_def* def, char* err, int err_sz);

// Ids of a model carrying the arm's names.
typedef struct ct_glass_map_ {
  int site;                      // site "glass" (at the glass's centre, z = its axis)
  int hand_body;                 // body "hand" (its origin is the wrist)
  int qadr[CT_GLASS_NJOINT];     // qpos address of each joint
  ct_chain chain;                // the 7 arm dofs
} ct_glass_map;

// Look up the names; a missing one is CT_ERR_MODEL with its name in err.
ct_status ct_glass_map_init(ct_glass_map* map, const mjModel* m, char* err, int err_sz);

// ---------------------------------------------------------------- the tilt measures
// The two angles (rad) of a unit axis n (world).
void ctu_glass_angles(double alpha[2], const double n[3]);

// Their gradients with respect to n: grad (2 x 3, row-major).
void ctu_glass_angles_grad(double grad[6], const double n[3]);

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

// ---------------------------------------------------------------- the experiment
typedef enum ct_glass_mode_ { CT_GLASS_MODE_COACH = 0, CT_GLASS_MODE_CORRECTED = 1 } ct_glass_mode;

// Mode names as in the config ("coach", "corrected"), NULL-terminated.
extern const char* const ct_glass_mode_names[];

typedef struct ct_glass_def_ {
  double duration;             // s of output; default 8
  double fps;                  // output frames per second = correction steps per s; default 100
  double band_deg;             // half-width of the allowed band of each angle, deg; default 5
  double thickness_deg;        // transition zone inside the band, deg, <= band; default 3
  double tol_deg;              // tolerance of band_violation_frames, deg; default 0.1
  ct_glass_mode mode;          // default CT_GLASS_MODE_CORRECTED
  ct_secondary_def secondary;  // gap_rate (rad/s) of dz; default 1
  ct_correct_def correct;      // damping of the pseudo-inverse (library defaults)
  ct_glass_coach_def coach;    // period and amplitude scale
  ct_glass_arm_def arm;        // the structure (defaults; not in the config)
} ct_glass_def;

// Default experiment.
ct_glass_def ct_default_glass_def(void);

// Read the glass keys of a run config (the root object) into def, strictly.
int ct_glass_read(ct_cfg* c, ct_cfg_obj* root, ct_glass_def* def);

// The effective config, every parameter included (caller deletes).
cJSON* ct_glass_config_json(const ct_glass_def* def);

// Metrics of a run (angles in deg over every output frame; f over the corrected steps).
typedef struct ct_glass_result_ {
  int frames;
  double glass_tilt_max_deg;         // trainee: max over frames of max(|alpha1|, |alpha2|)
  double glass_tilt_mean_deg;        // trainee: mean of the same
  double coach_glass_tilt_max_deg;   // the same on the coach
  double coach_glass_tilt_mean_deg;
  double alpha_max_deg[2];           // trainee max |alpha_k|
  double coach_alpha_max_deg[2];     // coach max |alpha_k|
  double axis_tilt_max_deg;          // trainee: max angle between n and world z
  int band_violation_frames;         // frames with some |alpha_k| > band + tol
  double joint_rms_deg;              // trainee - coach over the 7 joints and every frame
  double joint_max_deg;
  double direct_fraction[2];         // fraction of steps with f_k = 0
  double f_mean[2];                  // mean f_k over the steps
  double f_min[2], f_max[2];         // range of f_k (in [0,1])
  double hand_position_rms_mm;       // |hand(trainee) - hand(coach)| RMS over frames
  double hand_position_max_mm;
  int numeric_errors;                // steps where ct_correct_chain failed (chain kept dz)
  int mujoco_warnings;               // MuJoCo's warning counters, summed
  double us_per_frame;               // wall time per frame (not reproducible)
} ct_glass_result;

// Run (no file written). Allocation happens before the frame loop only.
ct_status ct_glass_run(const ct_glass_def* def, ct_glass_result* res, char* err, int err_sz);

// The metrics object of a result (caller deletes).
cJSON* ct_glass_metrics_json(const ct_glass_result* res);

#endif
