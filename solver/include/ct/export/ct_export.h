// ct_export.h: a walk run's motion as BVH (`ct export`, docs/export.md). The run directory's
// run.json gives the effective config (the structure, the coach source, the fps) and the
// coach's pelvis height; its trajectory.csv the walker's qpos at every frame (ct_walktraj.h).
// A run whose coach is a BVH clip is written in the clip's own hierarchy through the inverse
// of the retargeting (ct_bvhcoach_invert); any other run in the walker's skeleton
// (ct_walkbvh.h). Frame k is at k / fps, the run's frames.
#ifndef CT_EXPORT_H
#define CT_EXPORT_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_status.h"
#include "ct/exp/ct_walkexp.h"
#include "ct/motion/ct_bvhcoach.h"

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

// What an export wrote.
typedef struct ct_export_info_ {
  int frames;                // rows
  double fps;                // frames per second (Frame Time = 1 / fps)
  int clip;                  // 1: the clip's hierarchy, 0: the walker's skeleton
  int joints, channels;      // of the hierarchy
} ct_export_info;

// ---------------------------------------------------------------- from memory

// The walker's skeleton and nframes qpos rows (nframes x m->nq) as a BVH in out (out->data
// allocated: free with ct_bvh_free). Errors: ct_walkbvh_init's.
ct_status ct_export_walker(const mjModel* m, const mjtNum* qpos, int nframes, double fps,
                           ct_bvh* out, char* err, int err_sz);

// The clip's hierarchy posed by nframes walker qpos rows through the inverse of bc's
// retargeting: frame k at clip time start + k / fps, the walker's root at pelvis_z above the
// pose's oscillation (the run's coach_pelvis_z_m); the clip's OFFSETs of the thigh, shank and
// foot scaled by the walker's lengths over the nominal body's (the caricature: leg_scale,
// thigh_shank, foot_scale of walker). map: the walker's layout in m.
ct_status ct_export_clip(const ct_bvhcoach* bc, const ct_walker_def* walker,
                         const ct_walker_map* map, const mjModel* m, const mjtNum* qpos,
                         int nframes, double fps, double pelvis_z, ct_bvh* out, char* err,
                         int err_sz);

// ---------------------------------------------------------------- from a run directory

// Export the run of run_dir (run.json + trajectory.csv) to out_path, atomically (on any error
// nothing is written and out_path is left as it was). Errors name the file: a missing or
// foreign run.json, a missing trajectory.csv or one without the qpos columns (a run without
// output.trajectory, or by an older ct), a row out of place. info may be NULL.
ct_status ct_export_run(const char* run_dir, ct_export_structure structure,
                        const char* out_path, ct_export_info* info, char* err, int err_sz);

#endif
