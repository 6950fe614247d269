// ct_glassexp.h: the glass experiment of paper section 3.3: its config (read strictly from
// the run config, written back as the effective config), the run (the coach's arm motion
// corrected frame by frame so that the glass's two tilt angles stay in a band) and its
// metrics. The arm: ct/glass/ct_glassmodel.h; the measures and the coach: ct/glass/ct_glass.h.
// Config keys, metrics and measured numbers: docs/glass.md.
#ifndef CT_GLASSEXP_H
#define CT_GLASSEXP_H

#include "ct/base/ct_opt.h"
#include <cjson/cJSON.h>
#include "ct/base/ct_cfg.h"
#include "ct/base/ct_status.h"
#include "ct/math/ct_secondary.h"
#include "ct/correct/ct_correct.h"
#include "ct/glass/ct_glass.h"

// ---------------------------------------------------------------- the config
typedef enum ct_glass_mode_ { CT_GLASS_MODE_COACH = 0, CT_GLASS_MODE_CORRECTED = 1 } ct_glass_mode;

// Mode names as in the config ("coach", "corrected"), NULL-terminated.
extern const char* const ct_glass_mode_names[];

// What the secondary task dz asks of the hand (docs/glass.md, "The hand as a lower-priority
// task"): CT_GLASS_HAND_NONE, the paper's dz (every joint follows the coach's, the hand goes
// where the joints take it); CT_GLASS_HAND_SECONDARY, dz also brings the wrist onto the
// coach's wrist, as a task below the two tilt rows (they keep the priority).
typedef enum ct_glass_hand_ { CT_GLASS_HAND_NONE = 0, CT_GLASS_HAND_SECONDARY = 1 } ct_glass_hand;

// Names as in the config ("none", "secondary"), NULL-terminated.
extern const char* const ct_glass_hand_names[];

typedef struct ct_glass_def_ {
  double duration;             // s of output; default 8
  double fps;                  // output frames per second = correction steps per s; default 100
  double band_deg;             // half-width of the allowed band of each angle, deg; default 5
  double thickness_deg;        // transition zone inside the band, deg, <= band; default 3
  double tol_deg;              // tolerance of band_violation_frames, deg; default 0.1
  ct_glass_mode mode;          // default CT_GLASS_MODE_CORRECTED
  ct_glass_hand hand;          // the hand's task in dz; default CT_GLASS_HAND_NONE (the paper)
  double hand_gain;            // fraction of the wrist's gap closed by one step's dz, in [0, 1];
                               // default 1 (the whole gap, first order)
  ctu_secondary_def secondary;  // gap_rate (rad/s) of dz; default 1
  ct_correct_def correct;      // damping of the pseudo-inverse (library defaults)
  ct_glass_coach_def coach;    // period and amplitude scale
  ct_glass_arm_def arm;        // the structure (defaults; not in the config)
} ct_glass_def;

// The options of a glass run config (ct_opt.h): its root, and its "coach" object (the arm's
// structure is written under "fixed", not read).
#define CT_GLASS_OPTIONS(X)                                                                    \
  X(duration, NUM, "duration", "8", 1e-3, 3600, NULL, "s", "output duration")                 \
  X(fps, NUM, "fps", "100", 1, 10000, NULL, "", "output frames = correction steps per s")     \
  X(band_deg, NUM, "band_deg", "5", 0, 45, NULL, "deg", "half-width of each angle's band")     \
  X(thickness_deg, NUM, "thickness_deg", "3", 0, 45, NULL, "deg",                              \
    "transition zone inside the band, <= band_deg")                                           \
  X(tol_deg, NUM, "tol_deg", "0.1", 0, 10, NULL, "deg", "tolerance of band_violation_frames") \
  X(secondary.gap_rate, NUM, "gap_rate", NULL, 0, 100, NULL, "rad/s", "saturation of dz's gap") \
  X(mode, CHOICE, "mode", "corrected", 0, 0, ct_glass_mode_names, "",                          \
    "the coach alone, or corrected (docs/glass.md)")                                          \
  X(hand, CHOICE, "hand", "none", 0, 0, ct_glass_hand_names, "",                               \
    "what dz asks of the hand: nothing (the paper), or to follow the coach's wrist")          \
  X(hand_gain, NUM, "hand_gain", "1", 0, 1, NULL, "", "the wrist gap's share closed by one step")
#define CT_GLASS_COACH_OPTIONS(X)                                                              \
  X(coach.period, NUM, "period", NULL, 0.1, 100, NULL, "s", "the keyframed coach's period")    \
  X(coach.scale, NUM, "scale", NULL, 0, 2, NULL, "", "its amplitude scale")

extern const ct_opt ct_glass_options[];
extern const int ct_glass_noptions;
extern const ct_opt ct_glass_coach_options[];
extern const int ct_glass_coach_noptions;

// Default experiment (the defaults of the lists, and of the modules' own members).
ct_glass_def ct_default_glass_def(void);

// Read the glass keys of a run config (the root object) into def, strictly.
int ct_glass_read(ct_cfg* c, ct_cfg_obj* root, ct_glass_def* def);

// The effective config, every parameter included (caller deletes).
cJSON* ct_glass_config_json(const ct_glass_def* def);

// The arm's MJCF a run of def compiles, for its provenance (run.json's model_hash): *text
// malloc'd (caller frees), NUL-terminated, *len bytes.
ct_status ct_glass_model_text(const ct_glass_def* def, char** text, size_t* len, char* err,
                              int err_sz);

// ---------------------------------------------------------------- the run and its metrics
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
