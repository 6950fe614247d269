// ct_walkexp_int.h: the parts of the walk experiment's config (ct_walkexp.h) kept in their own
// file: the BVH coach's keys (ct_walkexp_bvh.c).
#ifndef CT_WALKEXP_INT_H
#define CT_WALKEXP_INT_H

#include "ct/exp/ct_walkexp.h"

// coach.bvh, coach.bvh_start (a number of s or "auto") and coach.bvh_map (role -> joint name)
void ct_walkexp_read_bvh(ct_cfg* c, ct_cfg_obj* coach, ct_walkexp_def* def);

// the clip of a BVH coach: it must load, hold a humanoid skeleton (with the map's joints), and
// hold the run after its start; duration_clip (1: $.duration "clip" or absent) sets the
// duration to the clip's after its start
void ct_walkexp_check_bvh(ct_cfg* c, ct_walkexp_def* def, int duration_clip);

// walker.body: its default by the coach ("clip" for a BVH coach on the generated walker), a
// "clip" only with a BVH coach, walker.segments only with a "clip" body (read after the coach)
void ct_walkexp_read_body(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def);

// a "clip" body: the walker's segments and height from the clip's skeleton (ct_body.h), at
// $.walker.body when they cannot be (called by ct_walkexp_check_bvh with the clip loaded)
void ct_walkexp_clip_body(ct_cfg* c, ct_walkexp_def* def, const ct_bvh* b, const ct_bvhskel* sk);

// a walker.height given beside a "clip" body must be the clip's stature
void ct_walkexp_check_body_height(ct_cfg* c, ct_cfg_obj* root, const ct_walkexp_def* def);

// walker.segments of the effective config: the lengths used, when explicit
void ct_walkexp_body_json(cJSON* walker, const ct_walkexp_def* d);

// the BVH keys of the effective coach object
void ct_walkexp_bvh_json(cJSON* coach, const ct_walkexp_def* d);

// a run's BVH coach (b, bc: the caller's, b zeroed): the clip loaded, the coach made
// (ct_walkexp_bvhcoach_def), the run's nframes checked against the clip after its start
// ($.duration), the skeleton's warnings (a quadruped, a spine far from upright) printed on
// stderr, as run.json's diagnostics.bvh_skeleton.warnings holds them
ct_status ct_walkexp_bvh_open(ct_bvh* b, ct_bvhcoach* bc, const ct_walkexp_def* def, int nframes,
                              char* err, int err_sz);

// the pelvis height of a BVH coach on the nominal body m: its stance feet on floor_z on the
// median of the clip's flat-foot frames (ct_walkcoach_calibrate_stance), or, for a clip
// without any, its lowest foot point over the clip on it (ct_walkcoach_calibrate)
ct_status ct_walkexp_bvh_calibrate(const mjModel* m, const ct_bvhcoach* bc, int nsamples,
                                   double floor_z, double* pelvis_z, char* err, int err_sz);

// run.json's diagnostics of a footskate cleanup (mode kovar2002; ct_walkdiag.c): its plants
// (foot, interval s, ankle target m), the constrained and missed (frame, foot) pairs, the
// largest miss and root adjustment (caller deletes)
cJSON* ct_walkexp_kovar_json(const ct_kovar* kv, const ct_plant_plan* plan);

// run.json's diagnostics of the planted feet (ct_walkdiag.c): the plan's plants and root
// offset per leg, and the steps that held them (caller deletes)
cJSON* ct_walkexp_plant_json(const ct_plant_plan* plan, const ct_walk_diag* dg);

#endif
