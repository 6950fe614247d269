// ct_walkexp.c: the walk experiment's definition and its config: the defaults, the strict
// reading of a config into a ct_walkexp_def (errors at their JSON path), the effective config
// as JSON, the name tables of the config's choices (ct_walkexp.h). The run: ct_walkrun.c.
#include "ct/exp/ct_walkexp.h"

#include "ct_walkexp_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/base/ct_io.h"
#include "ct/kin/ct_model.h"

#ifndef CT_SOURCE_DIR
#define CT_SOURCE_DIR "."
#endif

// ---------------------------------------------------------------- name tables

#define CT_COACH_SOURCE_NAME_(id, name) name,
const char* const ct_coach_source_names[] = {CT_COACH_SOURCE_LIST(CT_COACH_SOURCE_NAME_) NULL};
#undef CT_COACH_SOURCE_NAME_

const char* const ct_walkexp_reading_keys[] = {"goal_time", "strict_switch", "leave_inverse",
                                               "verify", NULL};

const ct_opt* ct_walkexp_reading_opt(int i) {
  for (int j = 0; j <= i; j++)
    if (i < 0 || !ct_walkexp_reading_keys[j]) return NULL;
  for (int k = 0; k < ct_walk_noptions; k++)
    if (!strcmp(ct_walk_options[k].key, ct_walkexp_reading_keys[i])) return &ct_walk_options[k];
  return NULL;
}

// ---------------------------------------------------------------- the options
// The run config's own keys, the coach's and the output's (ct_opt.h); the other objects' are
// their modules' lists (walker, correction, terrain, metrics). DOC rows: read by code below.
#define EXP_ROW_(...) CT_OPT_ROW(ct_walkexp_def, __VA_ARGS__)
const ct_opt ct_walkexp_options[] = {
    CT_OPT_DOC_ROW("name", NULL, "", "string: a free label")
    CT_OPT_DOC_ROW("duration", "10", "s",
                   "number or \"clip\": the walking output duration, (0, 3600]; a BVH coach: "
                   "\"clip\" (or the key absent), the whole clip after coach.bvh_start, or a "
                   "number that fits in it")
    EXP_ROW_(fps, NUM, "fps", NULL, 1, 10000, NULL, "", "output frame rate; frames fall "
             "exactly on k / fps")
    EXP_ROW_(model, STR, "model", NULL, 0, 0, NULL, "",
             "an MJCF walker with the names of docs/walker.md; \"\" = the generated walker")};
const int ct_walkexp_noptions = CT_OPT_COUNT(ct_walkexp_options);
const ct_opt ct_walkexp_coach_options[] = {
    EXP_ROW_(source, CHOICE, "source", NULL, 0, 0, ct_coach_source_names, "",
             "the walking model, the normative curves, a motion-capture clip (docs/coach-bvh.md)"
             " or a blend of two periodic sources (docs/coach-blend.md)")};
const int ct_walkexp_coach_noptions = CT_OPT_COUNT(ct_walkexp_coach_options);
// the speed and the personification of a periodic source: the coach's, and each blended
// source's (step_gain, the last, is Boulic's only)
#define GAIN_ROW_(...) CT_OPT_ROW(ct_boulic_def, __VA_ARGS__)
const ct_opt ct_walkexp_gain_options[] = {
    GAIN_ROW_(speed, NUM, "speed", NULL, -1e9, 1e9, NULL, "m/s",
              "walking speed (Boulic: V / (0.491 H) in (0, 3]; gait data: v* in [0.172, 0.694])")
    GAIN_ROW_(hip_gain, NUM, "hip_gain", NULL, 0, 2, NULL, "",
              "personification: the hip's amplitude (docs/coach-boulic.md)")
    GAIN_ROW_(knee_gain, NUM, "knee_gain", NULL, 0, 2, NULL, "",
              "personification: the knee's amplitude")
    GAIN_ROW_(ankle_gain, NUM, "ankle_gain", NULL, 0, 2, NULL, "",
              "personification: the ankle's amplitude")
    GAIN_ROW_(step_gain, NUM, "step_gain", NULL, 0.5, 2, NULL, "",
              "Boulic only: step length at the same speed")};
const int ct_walkexp_gain_noptions = CT_OPT_COUNT(ct_walkexp_gain_options);
#undef GAIN_ROW_
const char* const ct_walkexp_bvh_floor_names[] = {"lowest", "stance", NULL};
const char* const ct_walkexp_bvh_ground_names[] = {"axis", "fit", NULL};
const ct_opt ct_walkexp_coach_tail_options[] = {
    EXP_ROW_(gait_csv, STR, "data", NULL, 0, 0, NULL, "", "the gait data source (a CSV file)")
    EXP_ROW_(bvh_ground, CHOICE, "bvh_ground", "axis", 0, 0, ct_walkexp_bvh_ground_names, "",
             "a clip's ground: level along the file's up axis, or the plane fitted to its stance "
             "feet (a capture floor tilted in the file; docs/coach-bvh.md)")
    EXP_ROW_(bvh_floor, CHOICE, "bvh_floor", "lowest", 0, 0, ct_walkexp_bvh_floor_names, "",
             "a clip's floor: under its lowest foot point over the clip, or under its stance "
             "feet on the median flat-foot frame (docs/coach-bvh.md)")
    CT_OPT_DOC_ROW("bvh", NULL, "", "string: a BVH clip of any humanoid layout, its skeleton "
                   "found by shape (ct bvh-info; docs/coach-bvh.md); default the shared CMU clip "
                   "131_01")
    CT_OPT_DOC_ROW("bvh_start", "auto", "s", "number or \"auto\": the clip time of the run's "
                   "t = 0, or \"auto\": the first frame after a reference pose")
    CT_OPT_DOC_ROW("bvh_map", "{}", "", "object: joints named per role, overriding the shape; a "
                   "bad name fails at $.coach.bvh_map.<role>")
    CT_OPT_DOC_ROW("blend", NULL, "", "object: for source blend, the two sources and the "
                   "transition (coach.blend.*; docs/coach-blend.md)")};
const int ct_walkexp_coach_tail_noptions = CT_OPT_COUNT(ct_walkexp_coach_tail_options);
// coach.blend (source blend) and its sources a and b (each: source, then the gains)
const ct_opt ct_walkexp_blend_options[] = {
    CT_OPT_DOC_ROW("a", NULL, "", "object: the source A (weight 0): source and gains")
    CT_OPT_DOC_ROW("b", NULL, "", "object: the source B (weight 1)")
    CT_OPT_ROW(ct_blend_def, t0, NUM, "t0", NULL, 0, 3600, NULL, "s",
               "start of the transition from A to B (docs/coach-blend.md)")
    CT_OPT_ROW(ct_blend_def, t1, NUM, "t1", NULL, 0, 3600, NULL, "s", "its end, after t0")};
const int ct_walkexp_blend_noptions = CT_OPT_COUNT(ct_walkexp_blend_options);
const ct_opt ct_walkexp_blend_source_options[] = {
    CT_OPT_ROW(ct_blend_source_def, kind, CHOICE, "source", NULL, 0, 0, ct_blend_kind_names, "",
               "boulic or gaitdata; then the gains of coach (step_gain for boulic only)")};
const int ct_walkexp_blend_source_noptions = CT_OPT_COUNT(ct_walkexp_blend_source_options);
const ct_opt ct_walkexp_output_options[] = {
    EXP_ROW_(trajectory, BOOL, "trajectory", NULL, 0, 0, NULL, "", "also write trajectory.csv")};
const int ct_walkexp_output_noptions = CT_OPT_COUNT(ct_walkexp_output_options);
#undef EXP_ROW_

// ---------------------------------------------------------------- the definition

ct_walkexp_def ct_default_walkexp_def(void) {
  ct_walkexp_def d;
  memset(&d, 0, sizeof(d));
  d.duration = 10.0;
  d.fps = 100.0;
  d.walker = ct_default_walker_def();
  d.model[0] = 0;
  d.source = CT_COACH_BOULIC;
  d.boulic = ct_default_boulic_def();
  d.gaitdata = ct_default_gaitdata_def();
  snprintf(d.gait_csv, sizeof(d.gait_csv), "%s",
           CT_SOURCE_DIR "/../shared/data/gait/schwartz2008_kinematics_means.csv");
  snprintf(d.bvh, sizeof(d.bvh), "%s",
           CT_SOURCE_DIR "/../shared/data/mocap/cmu_131_01_start_walk_stop.bvh");
  d.bvh_start = CT_BVHCOACH_START_AUTO;
  d.bvh_map = ct_default_bvhskel_def();
  d.blend = ct_default_blend_def();
  d.walk = ct_default_walk_def();
  d.plant = ct_default_plant_def();
  d.terrain = ct_default_terrain_def();
  d.metrics = ct_default_metrics_def();
  d.dyn = ct_default_dyn_def();
  d.trajectory = 0;
  return d;
}

// ---------------------------------------------------------------- reading a config

// coach.blend (source "blend"): the two sources and the transition times, strictly
static void read_blend(ct_cfg* c, ct_cfg_obj* coach, int src, const ct_walker_def* walker,
                       ct_blend_def* bd) {
  ct_cfg_obj blend, so;
  char err[512];
  ct_cfg_object(c, coach, "blend", &blend);
  if (!c->failed && blend.node && src != CT_COACH_BLEND) {
    ct_cfg_error(c, blend.path, "only read with coach.source \"blend\" (source is \"%s\")",
                 ct_coach_source_names[src]);
    return;
  }
  for (int i = 0; i < 2; i++) {
    ct_blend_source_def* sd = &bd->src[i];
    if (sd->kind != CT_BLEND_BOULIC) sd->boulic.speed = sd->gaitdata.speed;
    ct_cfg_object(c, &blend, i == 0 ? "a" : "b", &so);
    ct_opt_read(c, &so, ct_walkexp_blend_source_options, ct_walkexp_blend_source_noptions, sd);
    ct_opt_read(c, &so, ct_walkexp_gain_options, ct_walkexp_gain_noptions, &sd->boulic);
    if (!c->failed && sd->kind == CT_BLEND_GAITDATA && so.node &&
        cJSON_GetObjectItemCaseSensitive(so.node, "step_gain"))
      ct_cfg_error(c, so.path, "step_gain applies to source \"boulic\" only");
    ct_cfg_finish(c, &so);
    sd->gaitdata.speed = sd->boulic.speed;
    sd->gaitdata.hip_gain = sd->boulic.hip_gain;
    sd->gaitdata.knee_gain = sd->boulic.knee_gain;
    sd->gaitdata.ankle_gain = sd->boulic.ankle_gain;
    sd->boulic.height = walker->height;
    sd->gaitdata.leg_length = CT_WALKER_F_LEG * walker->height;
  }
  ct_opt_read(c, &blend, ct_walkexp_blend_options, ct_walkexp_blend_noptions, bd);
  ct_cfg_accept(&blend, "a");
  ct_cfg_accept(&blend, "b");
  ct_cfg_finish(c, &blend);
  if (!c->failed && src == CT_COACH_BLEND && ct_blend_check(bd, err, (int)sizeof(err)) != CT_OK) {
    // the check's message starts with the field's path inside the blend ("b.speed: ...")
    char path[320];
    size_t n = strcspn(err, ":");
    snprintf(path, sizeof(path), "%s.%.*s", blend.path, (int)(n < 32 ? n : 32), err);
    ct_cfg_error(c, path, "%s", err[n] ? err + n + 2 : err);
  }
}

// a file named in the config: a relative path is the config file's directory's (c->file), made
// absolute so that run.json names the file whatever the working directory of a later export
static void resolve_path(ct_cfg* c, const char* at, char* path, size_t sz) {
  if (!c->failed && !ct_path_resolve(path, sz, c->file))
    ct_cfg_error(c, at, "'%s' made absolute against the config's directory is longer than %zu "
                 "bytes", path, sz - 1);
}

// $.model: the file must load and carry the walker's names
static void check_model(ct_cfg* c, const char* model) {
  char err[512];
  ct_walker_map map;
  mjModel* mm;
  if (c->failed || !model[0]) return;
  if (!(mm = ct_model_from_file(model, err, (int)sizeof(err)))) {
    ct_cfg_error(c, "$.model", "%s", err);
    return;
  }
  if (ct_walker_map_init(&map, mm, err, (int)sizeof(err)) != CT_OK)
    ct_cfg_error(c, "$.model", "%s: %s", model, err);
  mj_deleteModel(mm);
}

// the Boulic or gait-data coach's own check, reported at the key its message names
static void check_coach(ct_cfg* c, const ct_walkexp_def* def) {
  static const char* const keys[] = {"speed", "step_gain", "hip_gain", "knee_gain",
                                     "ankle_gain", NULL};
  const char* path = "$.coach";
  char err[512], buf[64];
  if (c->failed || !((def->source == CT_COACH_BOULIC &&
                      ct_boulic_check(&def->boulic, err, (int)sizeof(err)) != CT_OK) ||
                     (def->source == CT_COACH_GAITDATA &&
                      ct_gaitdata_check(&def->gaitdata, err, (int)sizeof(err)) != CT_OK)))
    return;
  for (int i = 0; keys[i]; i++)
    if (strstr(err, keys[i])) {
      snprintf(buf, sizeof(buf), "$.coach.%s", keys[i]);
      path = buf;
      break;
    }
  ct_cfg_error(c, path, "%s", err);
}

// $.coach.data: the gait data table must load, when the coach (or a blended source) reads it,
// so that a bad file is a config error naming the config and the key, not a failed run
static void check_gaitdata_file(ct_cfg* c, const ct_walkexp_def* def) {
  char err[1024];
  ct_gaitdata_table* table;
  int needs = def->source == CT_COACH_GAITDATA ||
              (def->source == CT_COACH_BLEND && (def->blend.src[0].kind == CT_BLEND_GAITDATA ||
                                                 def->blend.src[1].kind == CT_BLEND_GAITDATA));
  if (c->failed || !needs) return;
  if (!(table = (ct_gaitdata_table*)calloc(1, sizeof(*table)))) {
    ct_cfg_error(c, "$.coach.data", "out of memory");
    return;
  }
  if (ct_gaitdata_load(table, def->gait_csv, err, (int)sizeof(err)) != CT_OK)
    ct_cfg_error(c, "$.coach.data", "%s", err);
  free(table);
}

// $.walker: the structure
static void read_walker(ct_cfg* c, ct_cfg_obj* root, ct_walker_def* w) {
  ct_cfg_obj walker;
  ct_cfg_object(c, root, "walker", &walker);
  ct_opt_read(c, &walker, ct_walker_options, ct_walker_noptions, w);
  ct_cfg_accept(&walker, "segments");   // checked by ct_walkexp_read_body
  ct_cfg_finish(c, &walker);
}

// $.coach: the source, its gains (one set for Boulic and gait data), files and blend
static void read_coach(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  ct_cfg_obj coach;
  ct_cfg_object(c, root, "coach", &coach);
  ct_opt_read(c, &coach, ct_walkexp_coach_options, ct_walkexp_coach_noptions, def);
  ct_opt_read(c, &coach, ct_walkexp_gain_options, ct_walkexp_gain_noptions, &def->boulic);
  ct_opt_read(c, &coach, ct_walkexp_coach_tail_options, ct_walkexp_coach_tail_noptions, def);
  ct_walkexp_read_bvh(c, &coach, def);
  resolve_path(c, "$.coach.bvh", def->bvh, sizeof(def->bvh));
  resolve_path(c, "$.coach.data", def->gait_csv, sizeof(def->gait_csv));
  read_blend(c, &coach, (int)def->source, &def->walker, &def->blend);
  ct_cfg_finish(c, &coach);
  def->gaitdata.speed = def->boulic.speed;
  def->gaitdata.hip_gain = def->boulic.hip_gain;
  def->gaitdata.knee_gain = def->boulic.knee_gain;
  def->gaitdata.ankle_gain = def->boulic.ankle_gain;
  def->boulic.height = def->walker.height;
  def->gaitdata.leg_length = CT_WALKER_F_LEG * def->walker.height;
  check_coach(c, def);
}

// $.correction.planting, .root and .plant: planted feet and the root offset
static void read_plant(ct_cfg* c, ct_cfg_obj* corr, ct_plant_def* p) {
  static const struct {
    const char* key;
    size_t hi, lo;
  } pairs[] = {{"height_off", offsetof(ct_plant_def, height_off), offsetof(ct_plant_def, height_on)},
               {"frac_off", offsetof(ct_plant_def, frac_off), offsetof(ct_plant_def, frac_on)},
               {"flat_off", offsetof(ct_plant_def, flat_off), offsetof(ct_plant_def, flat_on)},
               {"speed_off", offsetof(ct_plant_def, speed_off), offsetof(ct_plant_def, speed_on)}};
  ct_cfg_obj o;
  ct_opt_read(c, corr, ct_plant_switch_options, ct_plant_switch_noptions, p);
  ct_cfg_object(c, corr, "plant", &o);
  ct_opt_read(c, &o, ct_plant_options, ct_plant_noptions, p);
  ct_cfg_finish(c, &o);
  // an _off threshold below its _on
  for (int i = 0; i < 4 && !c->failed; i++) {
    double hi = *(const double*)((const char*)p + pairs[i].hi);
    double lo = *(const double*)((const char*)p + pairs[i].lo);
    char path[64];
    if (!(hi < lo)) continue;
    snprintf(path, sizeof(path), "$.correction.plant.%s", pairs[i].key);
    ct_cfg_error(c, path, "%g is smaller than %.*s_on = %g", hi,
                 (int)(strlen(pairs[i].key) - 4), pairs[i].key, lo);
  }
}

// $.correction: the mode, the zone, the readings, the limits, the steps, the loop, the grounder,
// planting
static void read_correction(ct_cfg* c, ct_cfg_obj* root, ct_walk_def* w, ct_plant_def* plant) {
  ct_cfg_obj corr, loop, grounder;
  ct_cfg_object(c, root, "correction", &corr);
  ct_opt_read(c, &corr, ct_walk_options, ct_walk_noptions, w);
  ct_cfg_object(c, &corr, "loop", &loop);
  ct_opt_read(c, &loop, ct_walk_loop_options, ct_walk_loop_noptions, w);
  ct_cfg_finish(c, &loop);
  ct_cfg_object(c, &corr, "grounder", &grounder);
  ct_opt_read(c, &grounder, ct_walk_grounder_options, ct_walk_grounder_noptions, w);
  ct_cfg_finish(c, &grounder);
  read_plant(c, &corr, plant);
  ct_cfg_finish(c, &corr);
  w->loop.pinv = w->correct.pinv;
  if (!c->failed && w->dt_min > w->dt_max)
    ct_cfg_error(c, "$.correction.dt_min", "%g is larger than dt_max = %g", w->dt_min,
                 w->dt_max);
}

// $.terrain: the ground, every key of every kind (so a sweep over terrain.kind keeps one
// base); the cross-field checks reported at the key their message names
static void read_terrain(ct_cfg* c, ct_cfg_obj* root, ct_terrain_def* t) {
  ct_cfg_obj o;
  char err[512], path[320];
  ct_cfg_object(c, root, "terrain", &o);
  ct_opt_read(c, &o, ct_terrain_options, ct_terrain_noptions, t);
  ct_cfg_finish(c, &o);
  if (!c->failed && ct_terrain_check(t, err, (int)sizeof(err)) != CT_OK) {
    size_t n = strcspn(err, ":");
    snprintf(path, sizeof(path), "$.terrain.%.*s", (int)(n < 32 ? n : 32), err);
    ct_cfg_error(c, path, "%s", err[n] ? err + n + 2 : err);
  }
}

// $.metrics, $.dynamics and $.output
static void read_metrics_output(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  ct_cfg_obj metrics, dyn, output;
  ct_metrics_def* m = &def->metrics;
  ct_cfg_object(c, root, "metrics", &metrics);
  ct_opt_read(c, &metrics, ct_metrics_options, ct_metrics_noptions, m);
  ct_cfg_finish(c, &metrics);
  if (!c->failed && !(m->band_bottom < m->band_top))
    ct_cfg_error(c, "$.metrics.band_bottom", "%g m is not below band_top = %g m",
                 m->band_bottom, m->band_top);
  m->margin = def->walker.margin;
  ct_cfg_object(c, root, "dynamics", &dyn);
  ct_opt_read(c, &dyn, ct_dyn_options, ct_dyn_noptions, &def->dyn);
  ct_cfg_finish(c, &dyn);
  if (!c->failed && def->dyn.enabled && !(def->dyn.cutoff_hz < 0.5 * def->fps))
    ct_cfg_error(c, "$.dynamics.cutoff_hz",
                 "%g Hz is not below the frames' Nyquist frequency %g Hz (fps %g; 0 turns the "
                 "filter off)",
                 def->dyn.cutoff_hz, 0.5 * def->fps, def->fps);
  ct_cfg_object(c, root, "output", &output);
  ct_opt_read(c, &output, ct_walkexp_output_options, ct_walkexp_output_noptions, def);
  ct_cfg_finish(c, &output);
}

// duration x fps: the frames the run makes (2 at least, 3 for the judge in forces), checked
// here so that the run does not fail on them after it started
static void check_frames(ct_cfg* c, const ct_walkexp_def* def, int clip) {
  double n = def->duration * def->fps;
  int need = def->dyn.enabled ? 3 : 2;
  if (!c->failed && !(llround(n) >= need))
    ct_cfg_error(c, "$.duration", "%s%g s at %g fps gives %lld frames, fewer than the %d %s", clip
                 ? "\"clip\": " : "", def->duration, def->fps, llround(n), need, need == 3 ?
                 "the judge in forces needs (dynamics.enabled)" : "a run needs");
}

// $.duration: a number of s, or "clip" (a BVH coach: the whole clip after its start, also when
// the key is absent); 1 when the clip's
static int read_duration(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  const cJSON* d = root->node ? cJSON_GetObjectItemCaseSensitive(root->node, "duration") : NULL;
  if (cJSON_IsString(d)) {
    ct_cfg_accept(root, "duration");
    if (strcmp(d->valuestring, "clip") != 0)
      ct_cfg_error(c, "$.duration", "'%s' is neither a number of s nor \"clip\"", d->valuestring);
    return 1;
  }
  ct_cfg_number(c, root, "duration", &def->duration, CT_WALKEXP_DURATION_MIN,
                CT_WALKEXP_DURATION_MAX);
  return !d;
}

int ct_walkexp_read(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  int clip;
  ct_cfg_accept(root, "experiment");
  ct_cfg_accept(root, "name");
  clip = read_duration(c, root, def);
  ct_opt_read(c, root, ct_walkexp_options, ct_walkexp_noptions, def);
  resolve_path(c, "$.model", def->model, sizeof(def->model));
  check_model(c, def->model);
  read_walker(c, root, &def->walker);
  read_coach(c, root, def);
  if (!c->failed && clip && def->source != CT_COACH_BVH && root->node &&
      cJSON_IsString(cJSON_GetObjectItemCaseSensitive(root->node, "duration")))
    ct_cfg_error(c, "$.duration", "\"clip\" needs coach.source \"bvh\" (source is \"%s\")",
                 ct_coach_source_names[def->source]);
  ct_walkexp_read_body(c, root, def);
  ct_walkexp_check_bvh(c, def, clip);
  ct_walkexp_check_body_height(c, root, def);
  check_gaitdata_file(c, def);
  read_correction(c, root, &def->walk, &def->plant);
  read_terrain(c, root, &def->terrain);
  if (!c->failed && def->model[0] && def->terrain.kind != CT_TERRAIN_FLAT)
    ct_cfg_error(c, "$.terrain.kind", "a terrain needs the generated walker (model is \"%s\")",
                 def->model);
  read_metrics_output(c, root, def);
  check_frames(c, def, clip);
  return !c->failed;
}

// ---------------------------------------------------------------- the effective config

// the coach object: every key, and the blend only for its own source
static void coach_json(cJSON* cfg, const ct_walkexp_def* d) {
  cJSON* coach = cJSON_AddObjectToObject(cfg, "coach");
  ct_opt_write(coach, ct_walkexp_coach_options, ct_walkexp_coach_noptions, d);
  ct_opt_write(coach, ct_walkexp_gain_options, ct_walkexp_gain_noptions, &d->boulic);
  ct_opt_write(coach, ct_walkexp_coach_tail_options, ct_walkexp_coach_tail_noptions, d);
  ct_walkexp_bvh_json(coach, d);
  if (d->source == CT_COACH_BLEND) {
    // only for this source, so the other sources' records are unchanged
    cJSON* blend = cJSON_AddObjectToObject(coach, "blend");
    for (int i = 0; i < 2; i++) {
      const ct_blend_source_def* sd = &d->blend.src[i];
      cJSON* so = cJSON_AddObjectToObject(blend, i == 0 ? "a" : "b");
      ct_opt_write(so, ct_walkexp_blend_source_options, ct_walkexp_blend_source_noptions, sd);
      // step_gain (the last gain) only for a Boulic source
      ct_opt_write(so, ct_walkexp_gain_options,
                   ct_walkexp_gain_noptions - (sd->kind == CT_BLEND_BOULIC ? 0 : 1), &sd->boulic);
    }
    ct_opt_write(blend, ct_walkexp_blend_options, ct_walkexp_blend_noptions, &d->blend);
  }
}

// the correction object: the walk's options, its loop, the planting keys
static void correction_json(cJSON* cfg, const ct_walk_def* w, const ct_plant_def* plant) {
  cJSON* corr = cJSON_AddObjectToObject(cfg, "correction");
  ct_opt_write(corr, ct_walk_options, ct_walk_noptions, w);
  ct_opt_write(cJSON_AddObjectToObject(corr, "loop"), ct_walk_loop_options, ct_walk_loop_noptions,
               w);
  ct_opt_write(cJSON_AddObjectToObject(corr, "grounder"), ct_walk_grounder_options,
               ct_walk_grounder_noptions, w);
  ct_opt_write(corr, ct_plant_switch_options, ct_plant_switch_noptions, plant);
  ct_opt_write(cJSON_AddObjectToObject(corr, "plant"), ct_plant_options, ct_plant_noptions, plant);
}

cJSON* ct_walkexp_config_json(const ct_walkexp_def* d) {
  cJSON* cfg = cJSON_CreateObject();
  cJSON* walker;
  cJSON_AddStringToObject(cfg, "experiment", "walk");
  cJSON_AddNumberToObject(cfg, "duration", d->duration);
  ct_opt_write(cfg, ct_walkexp_options, ct_walkexp_noptions, d);
  walker = cJSON_AddObjectToObject(cfg, "walker");
  ct_opt_write(walker, ct_walker_options, ct_walker_noptions, &d->walker);
  ct_walkexp_body_json(walker, d);
  coach_json(cfg, d);
  correction_json(cfg, &d->walk, &d->plant);
  ct_opt_write(cJSON_AddObjectToObject(cfg, "terrain"), ct_terrain_options, ct_terrain_noptions,
               &d->terrain);
  ct_opt_write(cJSON_AddObjectToObject(cfg, "metrics"), ct_metrics_options, ct_metrics_noptions,
               &d->metrics);
  ct_opt_write(cJSON_AddObjectToObject(cfg, "dynamics"), ct_dyn_options, ct_dyn_noptions,
               &d->dyn);
  ct_opt_write(cJSON_AddObjectToObject(cfg, "output"), ct_walkexp_output_options,
               ct_walkexp_output_noptions, d);
  return cfg;
}

// ---------------------------------------------------------------- the calibration's key

char* ct_walkexp_calibration_key(const ct_walkexp_def* def) {
  cJSON* cfg = ct_walkexp_config_json(def);
  char* coach = cfg ? cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(cfg, "coach"))
                    : NULL;
  size_t cap = coach ? strlen(coach) + 128 + 32 * CT_WALKER_NSEGMENTS : 0;
  char* key = coach ? (char*)malloc(cap) : NULL;
  if (key) {
    int n = snprintf(key, cap, "height %.17g margin %.17g floor %.17g coach %s",
                     def->walker.height, def->walker.margin, def->walk.floor_z, coach);
    // a body of explicit segments (its coach at the clip's own size): the lengths too
    if (ct_walker_segments_given(&def->walker.segments)) {
      n += snprintf(key + n, cap - (size_t)n, " body %s", ct_walker_body_names[def->walker.body]);
      for (int i = 0; i < CT_WALKER_NSEGMENTS && n > 0 && (size_t)n < cap; i++)
        n += snprintf(key + n, cap - (size_t)n, " %.17g",
                      ct_walker_segment_carray(&def->walker.segments)[i]);
    }
  }
  cJSON_free(coach);
  cJSON_Delete(cfg);
  return key;
}

// ---------------------------------------------------------------- the model text (provenance)

ct_status ct_walkexp_model_text(const ct_walkexp_def* def, char** text, size_t* len, char* err,
                                int err_sz) {
  ct_walker_def nom = ct_walker_nominal_def(&def->walker);
  char* structure = NULL;
  size_t n = 0, cap;
  int k;
  *text = NULL;
  *len = 0;
  if (def->model[0]) {
    if (!(structure = ct_read_file(def->model, &n, err, err_sz))) return CT_ERR_IO;
  }
  // the structure (the file, or the generated walker), then the nominal body it is calibrated on
  cap = n + 2 * (size_t)CT_WALKER_MJCF_MAX + 64;
  if (!(*text = (char*)malloc(cap))) {
    free(structure);
    snprintf(err, (size_t)err_sz, "walk: out of memory for the model text");
    return CT_ERR_NOMEM;
  }
  if (structure) {
    memcpy(*text, structure, n);
    free(structure);
    k = 0;
  } else {
    // the walker as the run compiles it: with the terrain's heightfield when there is one
    ct_terrain t;
    memset(&t, 0, sizeof(t));
    if (ct_terrain_build(&t, &def->terrain, def->walk.floor_z, err, err_sz) != CT_OK) {
      free(*text);
      *text = NULL;
      return CT_ERR_RANGE;
    }
    k = ct_walker_mjcf_terrain(&def->walker, &t, *text, CT_WALKER_MJCF_MAX);
    n = k >= 0 ? (size_t)k : 0;
    ct_terrain_free(&t);
  }
  if (k >= 0) {
    n += (size_t)snprintf(*text + n, cap - n, "\n<!-- nominal body -->\n");
    k = ct_walker_mjcf(&nom, *text + n, (int)(cap - n));
  }
  if (k < 0) {
    free(*text);
    *text = NULL;
    snprintf(err, (size_t)err_sz, "walk: the walker's MJCF cannot be generated");
    return CT_ERR_RANGE;
  }
  *len = n + (size_t)k;
  return CT_OK;
}
