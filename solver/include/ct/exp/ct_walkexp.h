// ct_walkexp.h: the walking experiment, from its config to its result: the walker (generated
// with its caricatures, or an MJCF file with the walker's names), the coach (Boulic model,
// gait data, a BVH clip or a blend) calibrated on the nominal body, the correction (ct_walk.h)
// on every output frame, MuJoCo's validation and the metrics (ct_walkmetrics.h), and the
// per-frame trajectory. Config keys and units: docs/experiments.md.
//
// Files: ct_walkexp.c (the definition and its config: read, effective config as JSON),
// ct_walkrun.c (the run: the coach-source table, the frame loop, the metrics as JSON),
// ct_walktraj.c (trajectory.csv), ct_walkschema.c (`ct schema`: what the figures read).
#ifndef CT_WALKEXP_H
#define CT_WALKEXP_H

#include <cjson/cJSON.h>
#include "ct/motion/ct_blend.h"
#include "ct/motion/ct_boulic.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/base/ct_cfg.h"
#include "ct/motion/ct_gaitdata.h"
#include "ct/walk/ct_plant.h"
#include "ct/walk/ct_walk.h"
#include "ct/valid/ct_judge.h"
#include "ct/walk/ct_walkmetrics.h"

// coach.bvh_floor: the walker's floor under a clip, under its lowest foot point over the clip
// (the Boulic coach's rule, the default), or where its stance feet stand on the median
// flat-foot frame
enum { CT_BVH_FLOOR_LOWEST = 0, CT_BVH_FLOOR_STANCE = 1 };
extern const char* const ct_walkexp_bvh_floor_names[];
extern const char* const ct_walkexp_bvh_ground_names[];  // "axis", "fit" (ct_bvhcoach_def.ground)

// the longest run, s: a number given as $.duration, or a clip's length with "clip"
#define CT_WALKEXP_DURATION_MIN 1e-3
#define CT_WALKEXP_DURATION_MAX 3600.0

// The coach sources, (id, name of coach.source): the enum and the names come from this list,
// the run's coach-source table (ct_walkrun.c) has one entry per id.
#define CT_COACH_SOURCE_LIST(X)      \
  X(CT_COACH_BOULIC, "boulic")       \
  X(CT_COACH_GAITDATA, "gaitdata")   \
  X(CT_COACH_BVH, "bvh")             \
  X(CT_COACH_BLEND, "blend")

typedef enum ct_coach_source_ {
#define CT_COACH_SOURCE_ENUM_(id, name) id,
  CT_COACH_SOURCE_LIST(CT_COACH_SOURCE_ENUM_)
#undef CT_COACH_SOURCE_ENUM_
  CT_COACH_NSOURCES
} ct_coach_source;

// Names of the coach sources in enum order, NULL-terminated.
extern const char* const ct_coach_source_names[];

// The readings of the paper that the config chooses (README, docs/transition.md): keys of
// `correction`, in the order the figures show them, NULL-terminated; each is a row of
// ct_walk_options (its names, its default), found by ct_walkexp_reading_opt.
extern const char* const ct_walkexp_reading_keys[];

// The option row of reading i of ct_walkexp_reading_keys (NULL past the end).
const ct_opt* ct_walkexp_reading_opt(int i);

typedef struct ct_walkexp_def_ {
  double duration;           // s of output; default 10, a BVH coach's whole clip after its
                             // start (config "clip", or the key absent)
  double fps;                // output frames per second; default 100
  ct_walker_def walker;      // the structure (caricatures)
  char model[1024];          // MJCF file with the walker's names; "" = generated walker
  ct_coach_source source;    // default CT_COACH_BOULIC
  ct_boulic_def boulic;      // speed, height, personification
  ct_gaitdata_def gaitdata;  // speed, leg length, gains (height from walker)
  char gait_csv[1024];       // normative curves; default the shared data set
  char bvh[1024];            // BVH clip (source CT_COACH_BVH); default the shared CMU clip
  double bvh_start;          // s of clip skipped, or CT_BVHCOACH_START_AUTO (config "auto", the
                             // default): the frames of a reference pose (ct_bvhskel.h)
  ct_bvhskel_def bvh_map;    // joints named per role (coach.bvh_map); default none: all found
                             // by the hierarchy's shape
  int bvh_ground;            // a clip's ground plane (coach.bvh_ground): CT_BVHCOACH_GROUND_AXIS
                             // or CT_BVHCOACH_GROUND_FIT (ct_walkexp_bvh_ground_names)
  int bvh_floor;             // where a clip's floor is (coach.bvh_floor): CT_BVH_FLOOR_LOWEST
                             // (default) or CT_BVH_FLOOR_STANCE (ct_walkexp_bvh_floor_names)
  ct_blend_def blend;        // source CT_COACH_BLEND: sources A and B, t0, t1 (heights from
                             // walker; docs/coach-blend.md); default Boulic 1.0 -> 1.8 m/s, 3-5 s
  ct_walk_def walk;          // the correction (walk.terrain is set by the run)
  ct_plant_def plant;        // planted feet and the root offset (correction.planting,
                             // correction.root, correction.plant; docs/contact.md)
  ct_terrain_def terrain;    // the ground: flat (default), a ramp, steps or bumps (docs/terrain.md)
  ct_metrics_def metrics;    // metric thresholds
  ct_dyn_def dyn;            // the judgement in forces (config "dynamics"; docs/dynamics.md)
  int trajectory;            // 1: write trajectory.csv; default 0
} ct_walkexp_def;

// The option tables of the run config's own keys, of "coach" and of "output" (ct_opt.h; the
// other objects' are their modules': ct_walker_options, ct_walk_options, ct_walk_loop_options,
// ct_plant_switch_options, ct_plant_options, ct_terrain_options, ct_metrics_options,
// ct_dyn_options).
extern const ct_opt ct_walkexp_options[];
extern const int ct_walkexp_noptions;
extern const ct_opt ct_walkexp_coach_options[];         // coach: source (ct_walkexp_def)
extern const int ct_walkexp_coach_noptions;
extern const ct_opt ct_walkexp_gain_options[];          // coach and blend sources: speed and
extern const int ct_walkexp_gain_noptions;              // gains (ct_boulic_def), step_gain last
extern const ct_opt ct_walkexp_coach_tail_options[];    // coach: data, bvh keys, blend
extern const int ct_walkexp_coach_tail_noptions;
extern const ct_opt ct_walkexp_blend_options[];         // coach.blend: a, b, t0, t1 (ct_blend_def)
extern const int ct_walkexp_blend_noptions;
extern const ct_opt ct_walkexp_blend_source_options[];  // coach.blend.a, b: source
extern const int ct_walkexp_blend_source_noptions;      // (ct_blend_source_def), then the gains
extern const ct_opt ct_walkexp_output_options[];
extern const int ct_walkexp_output_noptions;

// Default definition (the nominal walker at 1.4 m/s, dissymmetric correction, 2 cm zone).
ct_walkexp_def ct_default_walkexp_def(void);

// The BVH coach's definition of a walk definition (its start, leg length and map).
ct_bvhcoach_def ct_walkexp_bvhcoach_def(const ct_walkexp_def* def);

// Read the walk keys of a run config (the root object) into def, strictly.
int ct_walkexp_read(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def);

// The effective config, every parameter included (caller deletes).
cJSON* ct_walkexp_config_json(const ct_walkexp_def* def);

// What a coach calibration is computed from (ct_walkcache.h): the coach object of the
// effective config, the nominal body's height and margin, the floor and, for a body of explicit
// segments (walker.body "clip"), the body and its segments; NULL when out of memory (malloc'd,
// the caller frees).
char* ct_walkexp_calibration_key(const ct_walkexp_def* def);

// Called on every output frame after its validation: the model, the coach and the trainee at
// the frame time (forward kinematics done), and the validated frame. Runs are deterministic,
// so a consumer (renders, figures) can replay a run from its recorded config.
typedef void (*ct_walkexp_frame_fn)(void* user, const mjModel* m, const mjData* coach,
                                    const mjData* trainee, const ct_walk_frame* frame);

// The constants and names a reader of run.json needs (caller deletes), the output of `ct
// schema`: {"events": the gait-event constants (ct_gaitevents.h) and the metric parameters'
// defaults, "metrics": [{"key", "label", "unit"}, ...] every key of run.json's "metrics" in
// its order (ct_walk_metric_table), "modes": the correction modes, "readings": {key:
// {"values": [default first, then the others in enum order], "default"}}}.
cJSON* ct_walkexp_schema(void);

// Run and return the metrics and diagnostics objects (caller deletes); writes
// outdir/trajectory.csv atomically when def->trajectory (outdir may be NULL otherwise).
// on_frame (may be NULL) is called on every frame. Progress on stderr unless quiet.
ct_status ct_walkexp_run(const ct_walkexp_def* def, const char* outdir, int quiet,
                         ct_walkexp_frame_fn on_frame, void* user, cJSON** metrics,
                         cJSON** diagnostics, char* err, int err_sz);

// The model text a run of def uses, for its provenance (run.json's model_hash): the
// structure's MJCF (the file def->model, else the generated walker with its terrain's
// heightfield, whose elevations come from the terrain definition in the config), a separator
// line, then the generated nominal body the coach is calibrated on. *text is malloc'd (caller frees),
// NUL-terminated, *len bytes. CT_ERR_IO when the model file cannot be read.
ct_status ct_walkexp_model_text(const ct_walkexp_def* def, char** text, size_t* len, char* err,
                                int err_sz);

#endif
