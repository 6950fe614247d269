// ct_walkexport.h: a walker's motion as BVH, in memory (docs/export.md): the walker's skeleton
// (ct_walkbvh.h), or a clip's own hierarchy through the inverse of its retargeting
// (ct_bvhcoach_invert). Below the run (exp), so that a run can measure its own export on the
// clip's skeleton (the rig check, ct_walkrig.h); `ct export` (export/ct_export.h) writes it.
#ifndef CT_WALKEXPORT_H
#define CT_WALKEXPORT_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_status.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/walk/ct_walker.h"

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

// nframes walker qpos rows at fps resampled at the clip's own frame times (frame k at
// k x frame_time, up to the last run frame; hinges and the root's position linear, the root's
// quaternion slerped): *out_q (allocated, free() it) and their count *out_n. The run's frames
// are kept as they are (the correction ran at the run's rate); only the file is at the clip's.
ct_status ct_export_resample(const mjModel* m, const ct_walker_map* map, const mjtNum* qpos,
                             int nframes, double fps, double frame_time, mjtNum** out_q,
                             int* out_n);

#endif
