// ct_walkrun.c: the walk experiment's run (ct_walkexp_run, ct_walkexp.h): the structure and
// the nominal body, the coach from the coach-source table, calibrated on the nominal body, the
// frame loop (correction, MuJoCo's validation, the step trace, the trajectory), the metrics
// and diagnostics as JSON.
#define _POSIX_C_SOURCE 200809L
#include "ct/exp/ct_walkexp.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/base/ct_clock.h"
#include "ct/base/ct_io.h"
#include "ct/exp/ct_walkcache.h"
#include "ct/exp/ct_walkrig.h"
#include "ct/exp/ct_walktraj.h"
#include "ct/kin/ct_kin.h"
#include "ct/kin/ct_model.h"
#include "ct/walk/ct_walkcoach.h"
#include "ct_walkexp_int.h"

// ---------------------------------------------------------------- the coach sources

// the coach source of a run: its pose function and state, the same source without
// personification for the calibration, and the calibration's span
typedef struct coach_src_ {
  ct_boulic boulic, boulic_nominal;
  ct_gaitdata gd, gd_nominal;
  ct_gaitdata_table* table;     // normative curves (gait data, a blend with gait data)
  ct_bvh* bvh;                  // the clip (source bvh)
  ct_bvhcoach bvhcoach;
  ct_blend* blend;
  ct_pose_fn pose, pose_nominal;
  const void *src, *src_nominal;
  double cycle;                 // s, the calibration spans [0, cycle)
  int nsamples;                 // calibration samples over it
  double duration;              // s, how long the coach is defined (INFINITY: periodic)
} coach_src;

// set up one source from the definition (nframes output frames); err says what failed
typedef ct_status (*coach_src_fn)(coach_src* cs, const ct_walkexp_def* def, int nframes,
                                  char* err, int err_sz);

static ct_status gaitdata_pose_fn(const void* src, double t, ct_gait_pose* out) {
  ct_gaitdata_pose((const ct_gaitdata*)src, t, out);
  return CT_OK;
}

// the normative curves of the shared data set (or coach.data)
static ct_status load_table(coach_src* cs, const ct_walkexp_def* def, char* err, int err_sz) {
  if (!(cs->table = (ct_gaitdata_table*)calloc(1, sizeof(*cs->table)))) return CT_ERR_NOMEM;
  return ct_gaitdata_load(cs->table, def->gait_csv, err, err_sz);
}

// the Boulic walking model; calibrated without its personification gains
static ct_status boulic_source(coach_src* cs, const ct_walkexp_def* def, int nframes, char* err,
                               int err_sz) {
  ct_boulic_def bn = def->boulic;
  ct_status s;
  (void)nframes;
  bn.hip_gain = bn.knee_gain = bn.ankle_gain = bn.step_gain = 1.0;
  if ((s = ct_boulic_init(&cs->boulic, &def->boulic, err, err_sz)) != CT_OK ||
      (s = ct_boulic_init(&cs->boulic_nominal, &bn, err, err_sz)) != CT_OK)
    return s;
  cs->pose = ct_boulic_pose_fn;
  cs->src = &cs->boulic;
  cs->src_nominal = &cs->boulic_nominal;
  cs->cycle = cs->boulic.dc;
  return CT_OK;
}

// the normative gait curves; calibrated without the gains
static ct_status gaitdata_source(coach_src* cs, const ct_walkexp_def* def, int nframes,
                                 char* err, int err_sz) {
  ct_gaitdata_def gn = def->gaitdata;
  ct_status s;
  (void)nframes;
  gn.hip_gain = gn.knee_gain = gn.ankle_gain = 1.0;
  if ((s = load_table(cs, def, err, err_sz)) != CT_OK ||
      (s = ct_gaitdata_init(&cs->gd, cs->table, &def->gaitdata, err, err_sz)) != CT_OK ||
      (s = ct_gaitdata_init(&cs->gd_nominal, cs->table, &gn, err, err_sz)) != CT_OK)
    return s;
  cs->pose = gaitdata_pose_fn;
  cs->src = &cs->gd;
  cs->src_nominal = &cs->gd_nominal;
  cs->cycle = cs->gd.cycle_duration;
  return CT_OK;
}

// the BVH clip retargeted on the nominal leg length (no personification gains; its skeleton's
// warnings on stderr); not periodic: the calibration spans the whole clip at its own rate
static ct_status bvh_source(coach_src* cs, const ct_walkexp_def* def, int nframes, char* err,
                            int err_sz) {
  ct_status s;
  if (!(cs->bvh = (ct_bvh*)calloc(1, sizeof(*cs->bvh)))) return CT_ERR_NOMEM;
  if ((s = ct_walkexp_bvh_open(cs->bvh, &cs->bvhcoach, def, nframes, err, err_sz)) != CT_OK)
    return s;
  cs->pose = ct_bvhcoach_pose_fn;
  cs->src = cs->src_nominal = &cs->bvhcoach;
  cs->cycle = cs->bvhcoach.duration;
  cs->nsamples = cs->bvh->nframe;
  cs->duration = cs->bvhcoach.duration;
  return CT_OK;
}

// a blend of two sources; calibrated on source A's nominal cycle (w = 0 at t = 0), so the
// transition to B brings its own penetration or float that the correction must handle
static ct_status blend_source(coach_src* cs, const ct_walkexp_def* def, int nframes, char* err,
                              int err_sz) {
  const ct_blend_source_def* sa = &def->blend.src[0];
  char msg[512];
  ct_status s;
  (void)nframes;
  if (!(cs->blend = (ct_blend*)calloc(1, sizeof(*cs->blend)))) return CT_ERR_NOMEM;
  if ((sa->kind == CT_BLEND_GAITDATA || def->blend.src[1].kind == CT_BLEND_GAITDATA) &&
      (s = load_table(cs, def, err, err_sz)) != CT_OK)
    return s;
  if ((s = ct_blend_init(cs->blend, &def->blend, cs->table, msg, (int)sizeof(msg))) != CT_OK) {
    snprintf(err, (size_t)err_sz, "$.coach.blend.%s", msg);
    return s;
  }
  if (sa->kind == CT_BLEND_BOULIC) {
    ct_boulic_def bn = sa->boulic;
    bn.hip_gain = bn.knee_gain = bn.ankle_gain = bn.step_gain = 1.0;
    if ((s = ct_boulic_init(&cs->boulic_nominal, &bn, err, err_sz)) != CT_OK) return s;
    cs->pose_nominal = ct_boulic_pose_fn;
    cs->src_nominal = &cs->boulic_nominal;
  } else {
    ct_gaitdata_def gn = sa->gaitdata;
    gn.hip_gain = gn.knee_gain = gn.ankle_gain = 1.0;
    if ((s = ct_gaitdata_init(&cs->gd_nominal, cs->table, &gn, err, err_sz)) != CT_OK) return s;
    cs->pose_nominal = gaitdata_pose_fn;
    cs->src_nominal = &cs->gd_nominal;
  }
  cs->pose = ct_blend_pose_fn;
  cs->src = cs->blend;
  cs->cycle = cs->blend->src[0].cycle;
  return CT_OK;
}

// the coach-source table: one entry per ct_coach_source (CT_COACH_SOURCE_LIST)
static const coach_src_fn coach_sources[CT_COACH_NSOURCES] = {
    [CT_COACH_BOULIC] = boulic_source,
    [CT_COACH_GAITDATA] = gaitdata_source,
    [CT_COACH_BVH] = bvh_source,
    [CT_COACH_BLEND] = blend_source,
};

// set up the definition's source: a model is sampled at 200 phases of its cycle, and is
// calibrated with its own pose function unless the source names another
static ct_status coach_src_init(coach_src* cs, const ct_walkexp_def* def, int nframes,
                                char* err, int err_sz) {
  ct_status s;
  memset(cs, 0, sizeof(*cs));
  cs->nsamples = 200;
  cs->duration = INFINITY;
  if ((int)def->source < 0 || def->source >= CT_COACH_NSOURCES || !coach_sources[def->source]) {
    snprintf(err, (size_t)err_sz, "walk: invalid coach source %d", (int)def->source);
    return CT_ERR_RANGE;
  }
  if ((s = coach_sources[def->source](cs, def, nframes, err, err_sz)) != CT_OK) return s;
  if (!cs->pose_nominal) cs->pose_nominal = cs->pose;
  return CT_OK;
}

static void coach_src_free(coach_src* cs) {
  free(cs->table);
  free(cs->blend);
  if (cs->bvh) ct_bvh_free(cs->bvh);
  free(cs->bvh);
}

// ---------------------------------------------------------------- the run's state

typedef struct walkrun_ {
  const ct_walkexp_def* def;
  int nframes;
  mjModel *m, *nominal;     // the structure, and the nominal body of the same height
  int m_owned, nominal_owned;  // 1: the run's own (deleted with it), 0: ct_walkcache's
  ct_terrain terrain;       // the ground (def->terrain on the floor)
  coach_src cs;
  ct_walkcoach wc;
  ct_plant_plan plan;       // planted feet and root offset (planting or root follow)
  ct_plant_root_coach rc;   // the coach with the root offset (root follow)
  mjData* base_d;           // root follow: the coach as it came, judged as the coach
  ct_kovar kovar;           // mode kovar2002: the cleaned frames
  ct_walk w;
  double pelvis_z;          // m, the coach's calibrated pelvis height
  ct_judge judge;           // MuJoCo's judgement: the validated frames, the forces
  ct_walk_trace trace;      // the step trace of the artifact measures
  int trace_per_frame;      // entries one advance may add
  ct_walktraj traj;         // trajectory.csv (def->trajectory)
  char traj_path[4096];
  char dyn_path[4096];      // dynamics.csv beside trajectory.csv
  double us_kin;            // us, one mj_kinematics of the structure
  double elapsed;           // s, the frame loop's wall time
  ct_walkrig rig;           // a clip run's trainee frames, for the rig check (ct_walkrig.h)
} walkrun;

static void walkrun_free(walkrun* r) {
  ct_judge_free(&r->judge);
  ct_walkrig_free(&r->rig);
  if (r->base_d) mj_deleteData(r->base_d);
  free(r->trace.t);
  free(r->trace.z);
  ct_walktraj_free(&r->traj);
  coach_src_free(&r->cs);
  ct_walk_free(&r->w);
  ct_plant_plan_free(&r->plan);
  ct_kovar_free(&r->kovar);
  ct_terrain_free(&r->terrain);
  if (r->m && r->m_owned) mj_deleteModel(r->m);
  if (r->nominal && r->nominal_owned) mj_deleteModel(r->nominal);
}

// the structure: the caricatured walker (or a file with the walker's names) and the nominal
// body of the same height
static ct_status load_models(walkrun* r, char* err, int err_sz) {
  const ct_walkexp_def* def = r->def;
  ct_walker_def nom = ct_walker_nominal_def(&def->walker);   // the same body, no caricature
  ct_status s;
  if ((s = ct_walker_check(&def->walker, err, err_sz)) != CT_OK ||
      (s = ct_terrain_build(&r->terrain, &def->terrain, def->walk.floor_z, err, err_sz)) != CT_OK)
    return s;
  r->m_owned = 1;
  r->m = def->model[0] ? ct_model_from_file(def->model, err, err_sz)
                       : ct_walkcache_walker(&def->walker, &r->terrain, &r->m_owned, err, err_sz);
  if (!r->m) return CT_ERR_MODEL;
  if (def->model[0]) {
    // a model file must carry the walker's names: say which file lacks which
    ct_walker_map map;
    char msg[1024];
    if (ct_walker_map_init(&map, r->m, msg, (int)sizeof(msg)) != CT_OK) {
      snprintf(err, (size_t)err_sz, "%s: %s", def->model, msg);
      return CT_ERR_MODEL;
    }
  }
  if (!(r->nominal = ct_walkcache_walker(&nom, NULL, &r->nominal_owned, err, err_sz)))
    return CT_ERR_MODEL;
  return CT_OK;
}

// the coach's pelvis height: calibrated on the nominal body, or the calibration of an earlier
// run of this process on the same inputs (ct_walkcache.h)
static ct_status calibrate(walkrun* r, char* err, int err_sz) {
  const coach_src* cs = &r->cs;
  char* key = ct_walkcache_enabled() ? ct_walkexp_calibration_key(r->def) : NULL;
  ct_status s = CT_OK;
  if (!key || !ct_walkcache_calibration(key, &r->pelvis_z)) {
    s = cs->bvh && r->def->bvh_floor == CT_BVH_FLOOR_STANCE
            ? ct_walkexp_bvh_calibrate(r->nominal, &cs->bvhcoach, cs->nsamples,
                                       r->def->walk.floor_z, &r->pelvis_z, err, err_sz)
                : ct_walkcoach_calibrate(r->nominal, cs->pose_nominal, cs->src_nominal, cs->cycle,
                                         cs->nsamples, r->def->walk.floor_z, &r->pelvis_z, err,
                                         err_sz);
    if (s == CT_OK) ct_walkcache_store_calibration(key, r->pelvis_z);
  }
  free(key);
  return s;
}

// planting and the root: the plan read off the coach of the structure over the run, the coach
// raised by the root offset, then the correction's run state on that coach with the plan
// attached (docs/contact.md)
static double terrain_ground(const void* ctx, double x, double y) {
  return ct_terrain_height((const ct_terrain*)ctx, x, y, NULL);
}

static ct_status plant_init(walkrun* r, const ct_walk_def* wd, char* err, int err_sz) {
  const ct_walkexp_def* def = r->def;
  const ct_coach* coach = &r->wc.coach;
  ct_status s;
  int need = def->plant.enabled || def->plant.root == CT_ROOT_FOLLOW;
  int kovar = def->walk.mode == CT_WALK_KOVAR2002;
  if ((need && !ct_walk_mode_per_frame(def->walk.mode)) || kovar) {
    double span = (r->nframes - 1) / def->fps;
    ct_plant_def pd = def->plant;
    pd.floor_z = wd->floor_z;   // the plan's floor is the correction's
    if (wd->terrain) {
      // the root offset follows the terrain under the coach's planted feet
      pd.ground = terrain_ground;
      pd.ground_ctx = wd->terrain;
    }
    if ((s = ct_plant_plan_build(&r->plan, &pd, coach, r->m, span, err, err_sz)) != CT_OK)
      return s;
    if (def->plant.root == CT_ROOT_FOLLOW && !kovar) {
      if ((s = ct_plant_root_coach_init(&r->rc, coach, &r->plan, r->m, err, err_sz)) != CT_OK)
        return s;
      coach = &r->rc.coach;
      if (!(r->base_d = mj_makeData(r->m))) return CT_ERR_NOMEM;
    }
  }
  if ((s = ct_walk_init(&r->w, wd, r->m, coach, err, err_sz)) != CT_OK) return s;
  if (kovar) {
    // the cleanup of the whole clip, before the run (the footplants: the plan's)
    ct_kovar_def kd = ct_default_kovar_def();
    if ((s = ct_kovar_build(&r->kovar, &kd, r->m, coach, &r->plan, r->nframes, def->fps,
                            wd->terrain, wd->floor_z, err, err_sz)) != CT_OK)
      return s;
    ct_walk_attach_kovar(&r->w, &r->kovar);
    return CT_OK;
  }
  if (need && def->plant.enabled && r->plan.nsamples > 0) ct_walk_attach_plan(&r->w, &r->plan);
  return CT_OK;
}

// the coach: its source calibrated on the nominal body, wrapped as the coach of the
// structure, and the correction's run state on it
static ct_status coach_init(walkrun* r, char* err, int err_sz) {
  const ct_walkexp_def* def = r->def;
  coach_src* cs = &r->cs;
  ct_walk_def wd = def->walk;
  ct_status s;
  wd.terrain = ct_terrain_is_flat(&r->terrain) ? NULL : &r->terrain;
  if ((s = coach_src_init(cs, def, r->nframes, err, err_sz)) != CT_OK ||
      (s = calibrate(r, err, err_sz)) != CT_OK ||
      (s = ct_walkcoach_init(&r->wc, r->m, cs->pose, cs->src, r->pelvis_z,
                             ct_coach_source_names[def->source], err, err_sz)) != CT_OK)
    return s;
  r->wc.coach.duration = cs->duration;
  return plant_init(r, &wd, err, err_sz);
}

// make room for cap entries in a step trace (its entries kept)
static ct_status trace_reserve(ct_walk_trace* tr, int cap) {
  double* t;
  double* z;
  if (cap <= tr->cap) return CT_OK;
  t = (double*)realloc(tr->t, (size_t)cap * sizeof(double));
  if (!t) return CT_ERR_NOMEM;
  tr->t = t;
  z = (double*)realloc(tr->z, (size_t)cap * 4 * sizeof(double));
  if (!z) return CT_ERR_NOMEM;
  tr->z = z;
  tr->cap = cap;
  return CT_OK;
}

// every buffer of the frame loop, allocated here once: the frames, the step trace (room for
// four steps a frame, grown between frames when a chattering run needs more), the trajectory
static ct_status buffers_init(walkrun* r, const char* outdir, char* err, int err_sz) {
  const ct_walkexp_def* def = r->def;
  ct_status s;
  if ((s = ct_judge_init(&r->judge, r->m, r->w.def.terrain, &def->dyn, def->walker.margin,
                         def->walker.height, r->nframes, 1.0 / def->fps, err, err_sz)) != CT_OK)
    return s;
  r->trace_per_frame = (int)ceil(1.0 / (def->fps * def->walk.dt_min)) + 2;
  if (trace_reserve(&r->trace, 4 * r->nframes + r->trace_per_frame) != CT_OK) {
    snprintf(err, (size_t)err_sz, "walk: out of memory");
    return CT_ERR_NOMEM;
  }
  if (r->cs.bvh && ct_walkrig_init(&r->rig, r->m, r->nframes) != CT_OK) {
    snprintf(err, (size_t)err_sz, "walk: out of memory for the rig check");
    return CT_ERR_NOMEM;
  }
  if (!def->trajectory) return CT_OK;
  if (!outdir) {
    snprintf(err, (size_t)err_sz, "walk: a trajectory needs an output directory");
    return CT_ERR_ARG;
  }
  // room left for the temporary file's suffix (ct_write_atomic)
  if (snprintf(r->traj_path, sizeof(r->traj_path), "%s/trajectory.csv", outdir) >=
      (int)sizeof(r->traj_path) - 32) {
    snprintf(err, (size_t)err_sz, "%s: output directory name too long", outdir);
    return CT_ERR_IO;
  }
  snprintf(r->dyn_path, sizeof(r->dyn_path), "%s/dynamics.csv", outdir);
  if ((s = ct_mkdir_p(outdir, err, err_sz)) != CT_OK) return s;
  if ((s = ct_walktraj_init(&r->traj, r->nframes)) != CT_OK)
    snprintf(err, (size_t)err_sz, "walk: out of memory for the trajectory");
  return s;
}

// ---------------------------------------------------------------- the frame loop

// the judgement across frames: the forces of both bodies, the coach's from the cache when an
// earlier run of this process had the same (ct_walkcache.h)
static ct_status judge_forces(walkrun* r, char* err, int err_sz) {
  ct_judge* j = &r->judge;
  uint64_t key = 0;
  ct_status s;
  if (!j->def.enabled) return CT_OK;
  if ((s = ct_judge_finish_body(j, CT_BODY_TRAINEE, err, err_sz)) != CT_OK) return s;
  if (ct_walkcache_enabled()) {
    int nfail;
    key = ct_judge_body_key(j, CT_BODY_COACH);
    if (ct_walkcache_forces(key, j->n, j->dyn[CT_BODY_COACH], &nfail)) {
      ct_judge_set_body(j, CT_BODY_COACH, j->dyn[CT_BODY_COACH], nfail);
      return CT_OK;
    }
  }
  if ((s = ct_judge_finish_body(j, CT_BODY_COACH, err, err_sz)) != CT_OK) return s;
  if (ct_walkcache_enabled())
    ct_walkcache_store_forces(key, j->n, j->dyn[CT_BODY_COACH], j->nfail[CT_BODY_COACH]);
  return CT_OK;
}

// the frames: k / fps exactly, each corrected, validated, recorded
static ct_status run_frames(walkrun* r, int quiet, ct_walkexp_frame_fn on_frame, void* user,
                            char* err, int err_sz) {
  const ct_walkexp_def* def = r->def;
  ct_walk* w = &r->w;
  ct_status s;
  double t0;
  // the cost baseline: one mj_kinematics of the model (timed once per cached walker; the
  // candidate's kinematics done either way)
  mj_kinematics(r->m, w->cand_d);
  r->us_kin = ct_walkcache_kinematics_us(r->m, w->cand_d);
  ct_walk_attach_trace(w, &r->trace);
  t0 = ct_clock_s();
  for (int k = 0; k < r->nframes; k++) {
    double tk = (double)k / def->fps;
    // an advance accepts at most one step per dt_min plus the one cut to the frame
    if (k > 0 && r->trace.cap - r->trace.n < r->trace_per_frame &&
        (s = trace_reserve(&r->trace, 2 * r->trace.cap + r->trace_per_frame)) != CT_OK) {
      snprintf(err, (size_t)err_sz, "walk: out of memory for the step trace");
      return s;
    }
    if (k > 0 && (s = ct_walk_advance(w, tk)) != CT_OK) {
      snprintf(err, (size_t)err_sz, "walk: frame %d (t = %.3f s): %s", k, tk, ct_strerror(s));
      return s;
    }
    if (r->base_d) ct_plant_root_base(&r->rc, r->m, w->coach_d, tk, r->base_d);
    ct_judge_frame_coach(&r->judge, k, tk, w, r->base_d ? r->base_d : w->coach_d);
    ct_walkrig_frame(&r->rig, k, w->trainee_d->qpos);
    if (def->trajectory)
      ct_walktraj_row(&r->traj, w, &r->judge.frames[k],
                      r->plan.nsamples > 0 && def->plant.root == CT_ROOT_FOLLOW
                          ? ct_plant_offset(&r->plan, tk)
                          : 0.0);
    if (on_frame) on_frame(user, r->m, w->coach_d, w->trainee_d, &r->judge.frames[k]);
    if (!quiet && isatty(2) && (k % 100 == 0 || k == r->nframes - 1))
      fprintf(stderr, "\rwalk: frame %d/%d", k + 1, r->nframes);
  }
  r->elapsed = ct_clock_s() - t0;
  if (!quiet && isatty(2)) fprintf(stderr, "\n");
  return judge_forces(r, err, err_sz);
}

// ---------------------------------------------------------------- the results as JSON

// run.json's "metrics": every entry of the field list (ct_walkmetrics.h), in its order
static cJSON* metrics_json(const ct_walk_metrics* mt, const ct_walk_artifacts* ar,
                           const ct_walk_dynamics* dm, const ct_walk_cost* cost) {
  cJSON* o = cJSON_CreateObject();
#define VALUE_FRAMES(field) mt->field
#define VALUE_TRACE(field) ar->field
#define VALUE_COST(field) cost->field
#define VALUE_DYN(field) dm->field
#define ADD_(group, type, field, key, label, unit) \
  cJSON_AddNumberToObject(o, #key, (double)VALUE_##group(field));
  CT_WALK_METRIC_LIST(ADD_)
#undef ADD_
#undef VALUE_FRAMES
#undef VALUE_TRACE
#undef VALUE_COST
#undef VALUE_DYN
  return o;
}

// MuJoCo's own warning counters of a data (numerical trouble is data, not silence)
static int mujoco_warnings(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; i++) n += d->warning[i].number;
  return n;
}

static cJSON* diag_json(const ct_walk_diag* dg, const ct_walk_trace* trace, double pelvis_z,
                        double cycle, int mj_warnings) {
  cJSON* o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "mujoco_warnings", mj_warnings);
  cJSON_AddNumberToObject(o, "trace_states", trace->n);
  cJSON_AddBoolToObject(o, "trace_truncated", trace->truncated);
  cJSON* tr = cJSON_CreateArray();
#define DIAG_ENTRY_(member, key, doc) {key, offsetof(ct_walk_diag, member)},
  static const struct {
    const char* key;
    size_t offset;
  } counters[] = {CT_WALK_DIAG_LIST(DIAG_ENTRY_)};
#undef DIAG_ENTRY_
  for (size_t i = 0; i < sizeof(counters) / sizeof(counters[0]); i++)
    cJSON_AddNumberToObject(o, counters[i].key,
                            (double)*(const long*)((const char*)dg + counters[i].offset));
  for (int s = 0; s < 2; s++) {
    cJSON* leg = cJSON_CreateObject();
    cJSON_AddStringToObject(leg, "leg", s == 0 ? "right" : "left");
    cJSON_AddNumberToObject(leg, "direct_to_inverse", (double)dg->transitions[s][0]);
    cJSON_AddNumberToObject(leg, "inverse_to_direct", (double)dg->transitions[s][1]);
    cJSON_AddItemToArray(tr, leg);
  }
  cJSON_AddItemToObject(o, "transitions", tr);
  cJSON_AddNumberToObject(o, "coach_pelvis_z_m", pelvis_z);
  cJSON_AddNumberToObject(o, "coach_cycle_s", cycle);
  return o;
}

// a BVH coach's skeleton as found (the roles, up axis, unit, reference frames), the start it
// ran from and the frames its anatomical frames were calibrated on (diagnostics)
static cJSON* bvh_json(const ct_bvhcoach* bc) {
  cJSON* o = ct_bvhskel_json(&bc->skel, bc->bvh);
  cJSON* cal = o ? cJSON_AddObjectToObject(o, "calibration") : NULL;
  if (!cal) return o;
  cJSON_AddNumberToObject(o, "start_s", bc->t0);
  cJSON_AddNumberToObject(o, "scale_m_per_unit", bc->scale);
  cJSON_AddNumberToObject(o, "heading_deg", bc->heading * 180 / CT_PI);
  cJSON_AddNumberToObject(o, "ground_tilt_deg", bc->ground_tilt_deg);  // coach.bvh_ground
  for (int s = 0; s < 2; s++) {
    cJSON* leg = cJSON_AddObjectToObject(cal, s == 0 ? "right" : "left");
    cJSON_AddNumberToObject(leg, "foot_frames", bc->n_stance[s]);
    cJSON_AddBoolToObject(leg, "foot_slowest_frames", bc->stance_fallback[s]);
    cJSON_AddNumberToObject(leg, "knee_axis_frames", bc->n_knee[s]);
  }
  return o;
}

// the metrics of the frames and of the step trace, the rig check of a clip run, and the
// diagnostics
static ct_status results(walkrun* r, int quiet, cJSON** metrics_out, cJSON** diag_out,
                         char* err, int err_sz) {
  const ct_walkexp_def* def = r->def;
  const ct_walk* w = &r->w;
  ct_walk_metrics mt;
  ct_walk_artifacts ar;
  ct_walk_dynamics dm;
  ct_walk_cost cost;
  ct_status s;
  ct_judge_metrics(&r->judge, &def->metrics, &mt, &dm);
  ct_walk_artifacts_compute(&def->metrics, r->trace.t, r->trace.z, r->trace.n, &ar);
  ct_walk_cost_compute(&w->diag, mt.frames, 1e6 * r->elapsed / r->nframes, r->us_kin, &cost);
  *metrics_out = metrics_json(&mt, &ar, &dm, &cost);
  *diag_out = diag_json(&w->diag, &r->trace, r->pelvis_z, r->cs.cycle,
                        mujoco_warnings(w->coach_d) + mujoco_warnings(w->trainee_d) +
                            mujoco_warnings(w->cand_d));
  if (r->plan.nsamples > 0)
    cJSON_AddItemToObject(*diag_out, "plant", ct_walkexp_plant_json(&r->plan, &w->diag));
  if (r->cs.bvh) cJSON_AddItemToObject(*diag_out, "bvh_skeleton", bvh_json(&r->cs.bvhcoach));
  if (r->kovar.q)
    cJSON_AddItemToObject(*diag_out, "kovar2002", ct_walkexp_kovar_json(&r->kovar, &r->plan));
  if (!r->rig.qpos) return CT_OK;
  if ((s = ct_walkrig_compute(&r->rig, &r->cs.bvhcoach, &def->walker, &w->map, r->m, def->fps,
                              r->pelvis_z, &mt, quiet, err, err_sz)) == CT_OK)
    ct_walkrig_json(&r->rig, *metrics_out, *diag_out);
  return s;
}

// ---------------------------------------------------------------- the run

ct_status ct_walkexp_run(const ct_walkexp_def* def, const char* outdir, int quiet,
                         ct_walkexp_frame_fn on_frame, void* user, cJSON** metrics_out,
                         cJSON** diag_out, char* err, int err_sz) {
  walkrun r;
  ct_status s;
  memset(&r, 0, sizeof(r));
  r.def = def;
  *metrics_out = *diag_out = NULL;
  // in double first: a definition made in code is not bounded by the config's check
  r.nframes = def->duration * def->fps < 1e9 ? (int)llround(def->duration * def->fps) : -1;
  if (r.nframes < 2) {
    snprintf(err, (size_t)err_sz, "$.duration: %g s at %g fps is not 2 to 1e9 frames",
             def->duration, def->fps);
    return CT_ERR_RANGE;
  }
  if ((s = load_models(&r, err, err_sz)) == CT_OK && (s = coach_init(&r, err, err_sz)) == CT_OK &&
      (s = buffers_init(&r, outdir, err, err_sz)) == CT_OK &&
      (s = run_frames(&r, quiet, on_frame, user, err, err_sz)) == CT_OK) {
    s = results(&r, quiet, metrics_out, diag_out, err, err_sz);
    if (s == CT_OK && def->trajectory &&
        (s = ct_walktraj_write(&r.traj, r.traj_path, err, err_sz)) == CT_OK)
      s = ct_judge_write_csv(&r.judge, r.dyn_path, err, err_sz);
  }
  if (s != CT_OK) {
    cJSON_Delete(*metrics_out), cJSON_Delete(*diag_out), *metrics_out = *diag_out = NULL;
  }
  walkrun_free(&r);
  return s;
}
