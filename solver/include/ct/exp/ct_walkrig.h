// ct_walkrig.h: the rig check of a clip run (docs/export.md, "The rig check"; keys in
// docs/metrics.md). At the end of every run whose coach is a BVH clip, the trainee's motion is
// exported in memory in the clip's own hierarchy at the clip's own Frame Time (ct_walkexport.h)
// and measured by forward kinematics (ct_bvh_global) on the clip's foot joints, each side's
// ankle joint and its toe joint (or the foot's End Site without one), in metres above the
// floor (the walker's z = 0 in the clip's frame, coach_pelvis_z_m below the retargeted hip
// midpoint); the clip as it came (its own frames from the run's start) is measured the same way.
#ifndef CT_WALKRIG_H
#define CT_WALKRIG_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_json.h"
#include "ct/base/ct_status.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/walk/ct_walker.h"
#include "ct/walk/ct_walkmetrics.h"

#define CT_RIG_BAND_M 0.015     // m: a joint is down within this of its lowest (the stance)
#define CT_RIG_AGREE_MM 1.0     // mm: the walker's and the rig's contact agree within this
#define CT_RIG_NJOINT 4         // the foot joints: right ankle, right toe, left ankle, left toe

// The rig's entries of run.json's "metrics" (clip runs only), in order: the one list of them.
// X(field, key, label, unit); `ct schema` prints them as "rig_metrics".
#define CT_RIG_METRIC_LIST(X)                                                                 \
  X(pen_max_mm, rig_penetration_max_mm,                                                       \
    "rig: foot joints below their standing height, max", "mm")                                \
  X(float_mean_mm, rig_float_mean_mm,                                                         \
    "rig: foot joints above their standing height while down, mean", "mm")                    \
  X(skate_mm_s, rig_skate_mm_s, "rig: foot joints' ground speed while down, mean", "mm/s")    \
  X(skate_mm_frame, rig_skate_mm_frame,                                                       \
    "rig: foot joints' ground slide while down, per frame of the clip", "mm")                 \
  X(joint_change_deg, rig_joint_change_deg,                                                   \
    "rig: RMS change of the root's and legs' rotation channels, trainee - clip", "deg")       \
  X(c_pen_max_mm, rig_coach_penetration_max_mm,                                               \
    "rig, the clip as it came: below the standing height, max", "mm")                         \
  X(c_float_mean_mm, rig_coach_float_mean_mm,                                                 \
    "rig, the clip as it came: above the standing height while down, mean", "mm")             \
  X(c_skate_mm_s, rig_coach_skate_mm_s,                                                       \
    "rig, the clip as it came: ground speed while down, mean", "mm/s")                        \
  X(c_skate_mm_frame, rig_coach_skate_mm_frame,                                               \
    "rig, the clip as it came: ground slide while down, per frame", "mm")                     \
  X(skate_ratio, rig_skate_ratio, "rig skate, trainee / the clip as it came", "ratio")        \
  X(frames, rig_frames, "rig: frames measured, at the clip's rate", "count")                  \
  X(fps, rig_fps, "rig: the clip's frame rate", "fps")

#define CT_RIG_FIELD_(field, key, label, unit) double field;
typedef struct ct_rig_metrics_ {
  CT_RIG_METRIC_LIST(CT_RIG_FIELD_)
} ct_rig_metrics;
#undef CT_RIG_FIELD_

#define CT_RIG_COUNT_(field, key, label, unit) +1
enum { CT_RIG_NMETRICS = 0 CT_RIG_METRIC_LIST(CT_RIG_COUNT_) };
#undef CT_RIG_COUNT_

// Every rig entry (key, label, unit), in run.json's order.
extern const ct_walk_metric_info ct_rig_metric_table[CT_RIG_NMETRICS];

// The foot points of the clip: [side * 2 + 0] the ankle joint, [side * 2 + 1] the toe joint
// (or the foot's End Site, end = 1).
void ct_rig_points(const ct_bvhcoach* bc, ct_bvhpoint pts[CT_RIG_NJOINT]);

// The foot points of motion (a BVH in the clip's hierarchy) at frames k = 0 .. n - 1, time
// t_from + k x motion's Frame Time, in the walker's world (m; z above the floor):
// xyz[(k * CT_RIG_NJOINT + j) * 3 + i].
void ct_rig_points_xyz(const ct_bvhcoach* bc, const ct_bvh* motion, double t_from, int n,
                       double pelvis_z, double* xyz);

// The run's recording: the trainee's qpos of every frame (clip runs only; n = 0 otherwise).
typedef struct ct_walkrig_ {
  int n, nq;
  mjtNum* qpos;          // (n x nq)
  ct_rig_metrics mt;
  double stand_m[CT_RIG_NJOINT];  // each joint's standing height (the clip as it came)
  cJSON* warnings;       // strings: the walker's and the rig's contact beyond 1 mm
  int done;
} ct_walkrig;

// Room for nframes rows of m.
ct_status ct_walkrig_init(ct_walkrig* r, const mjModel* m, int nframes);
void ct_walkrig_frame(ct_walkrig* r, int k, const mjtNum* qpos);
void ct_walkrig_free(ct_walkrig* r);

// The check: the export at the clip's rate measured against the clip as it came; the
// walker's contact metrics (mt, at fps) compared with the rig's (warnings on stderr unless
// quiet). err says what failed.
ct_status ct_walkrig_compute(ct_walkrig* r, const ct_bvhcoach* bc, const ct_walker_def* walker,
                             const ct_walker_map* map, const mjModel* m, double fps,
                             double pelvis_z, const ct_walk_metrics* mt, int quiet, char* err,
                             int err_sz);

// The rig's entries into metrics, its standing heights and warnings into diag ("rig").
void ct_walkrig_json(const ct_walkrig* r, cJSON* metrics, cJSON* diag);

// The documented clip default, the one file of its settings (`ct correct` reads it):
// <source tree>/experiments/clip.json.
const char* ct_rig_clip_default_path(void);

#endif
