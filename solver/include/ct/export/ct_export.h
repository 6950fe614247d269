// ct_export.h: a walk run's motion as BVH (`ct export`, docs/export.md). The run directory's
// run.json gives the effective config (the structure, the coach source, the fps) and the
// coach's pelvis height; its trajectory.csv the walker's qpos at every frame (ct_walktraj.h).
// A run whose coach is a BVH clip is written in the clip's own hierarchy through the inverse
// of the retargeting (ct_bvhcoach_invert); any other run in the walker's skeleton
// (ct_walkbvh.h). A clip run is written at the clip's own Frame Time (the run's frames
// resampled), any other at the run's (frame k at k / fps).
#ifndef CT_EXPORT_H
#define CT_EXPORT_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_status.h"
#include "ct/exp/ct_walkexp.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/walk/ct_walkexport.h"

// The body written: (id, name of --structure).
#define CT_EXPORT_STRUCTURE_LIST(X) \
  X(CT_EXPORT_TRAINEE, "trainee")   \
  X(CT_EXPORT_COACH, "coach")

typedef enum ct_export_structure_ {
#define CT_EXPORT_STRUCTURE_ENUM_(id, name) id,
  CT_EXPORT_STRUCTURE_LIST(CT_EXPORT_STRUCTURE_ENUM_)
#undef CT_EXPORT_STRUCTURE_ENUM_
  CT_EXPORT_NSTRUCTURES
} ct_export_structure;

// Names of the structures in enum order, NULL-terminated.
extern const char* const ct_export_structure_names[];

// The structure called name, or -1.
int ct_export_structure_find(const char* name);

// The skeleton written: (id, name of --skeleton). auto: a clip run in the clip's hierarchy,
// any other in the walker's; walker: the walker's skeleton whatever the coach (a clip run's
// walker pose seen outside the project).
#define CT_EXPORT_SKELETON_LIST(X) \
  X(CT_EXPORT_SKEL_AUTO, "auto")     \
  X(CT_EXPORT_SKEL_WALKER, "walker") \
  X(CT_EXPORT_SKEL_CLIP, "clip")

typedef enum ct_export_skeleton_ {
#define CT_EXPORT_SKELETON_ENUM_(id, name) id,
  CT_EXPORT_SKELETON_LIST(CT_EXPORT_SKELETON_ENUM_)
#undef CT_EXPORT_SKELETON_ENUM_
  CT_EXPORT_NSKELETONS
} ct_export_skeleton;

extern const char* const ct_export_skeleton_names[];
int ct_export_skeleton_find(const char* name);

// What to write.
typedef struct ct_export_def_ {
  ct_export_structure structure;  // default CT_EXPORT_TRAINEE
  ct_export_skeleton skeleton;    // default CT_EXPORT_SKEL_AUTO
  int run_rate;                   // 1: the run's frames (k / fps); 0 (default): a clip run at
                                  // the clip's own Frame Time (ct_export_resample)
} ct_export_def;

ct_export_def ct_default_export_def(void);

// What an export wrote.
typedef struct ct_export_info_ {
  int frames;                // rows
  double fps;                // frames per second (Frame Time = 1 / fps)
  int clip;                  // 1: the clip's hierarchy, 0: the walker's skeleton
  int joints, channels;      // of the hierarchy
} ct_export_info;

// ---------------------------------------------------------------- from a run directory

// Export the run of run_dir (run.json + trajectory.csv) to out_path, atomically (on any error
// nothing is written and out_path is left as it was). Errors name the file: a missing or
// foreign run.json, a missing trajectory.csv or one without the qpos columns (a run without
// output.trajectory, or by an older ct), a row out of place. info may be NULL.
ct_status ct_export_run(const char* run_dir, ct_export_structure structure,
                        const char* out_path, ct_export_info* info, char* err, int err_sz);

// The same with every choice of def (ct_export_run: the defaults with that structure).
ct_status ct_export_run_def(const char* run_dir, const ct_export_def* def,
                            const char* out_path, ct_export_info* info, char* err, int err_sz);

#endif
