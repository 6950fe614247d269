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

static const char* const strict_names[] = {"limit", "coach", NULL};  // ct_strict_switch
static const char* const svd_names[] = {"jacobi", "lapack", NULL};  // ctu_svd_kind order
static const char* const points_names[] = {"paper", "corners", NULL};   // ct_walk_points order
static const char* const contact_xy_names[] = {"free", "follow", NULL};  // ct_contact_xy
static const char* const driving_names[] = {"lowest", "predicted", NULL};  // ct_walk_driving
static const char* const contacts_names[] = {"one", "all", NULL};  // ct_walk_contacts
static const char* const geometry_names[] = {"off", "collision", NULL};  // ct_walk_geometry
static const char* const verify_names[] = {"violation", "goal", NULL};  // ct_walk_verify
static const char* const goal_time_names[] = {"step_end", "step_start", NULL};  // ct_goal_time
static const char* const leave_names[] = {"f_zero", "f_below_one", NULL};  // ct_leave_inverse

static int goal_time_of(const ct_walk_def* w) { return (int)w->goal_time; }
static int strict_of(const ct_walk_def* w) { return (int)w->strict; }
static int leave_of(const ct_walk_def* w) { return (int)w->leave_inverse; }
static int verify_of(const ct_walk_def* w) { return (int)w->verify; }

const ct_walkexp_reading ct_walkexp_readings[] = {
    {"correction.goal_time", goal_time_names, goal_time_of},
    {"correction.strict_switch", strict_names, strict_of},
    {"correction.leave_inverse", leave_names, leave_of},
    {"correction.verify", verify_names, verify_of},
    {NULL, NULL, NULL}};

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
  d.trajectory = 0;
  return d;
}

// ---------------------------------------------------------------- reading a config

// the speed and personification gains of a coach object (shared by the coach and by each
// source of a blend); the speed's range is checked by the source itself
static void read_coach_gains(ct_cfg* c, ct_cfg_obj* o, double* speed, double* hip, double* knee,
                             double* ankle, double* step_gain) {
  ct_cfg_number(c, o, "speed", speed, -1e9, 1e9);
  ct_cfg_number(c, o, "hip_gain", hip, 0, 2);
  ct_cfg_number(c, o, "knee_gain", knee, 0, 2);
  ct_cfg_number(c, o, "ankle_gain", ankle, 0, 2);
  ct_cfg_number(c, o, "step_gain", step_gain, 0.5, 2);
}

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
    int kind = (int)sd->kind;
    double speed = sd->kind == CT_BLEND_BOULIC ? sd->boulic.speed : sd->gaitdata.speed;
    double hip = sd->boulic.hip_gain, knee = sd->boulic.knee_gain;
    double ankle = sd->boulic.ankle_gain;
    ct_cfg_object(c, &blend, i == 0 ? "a" : "b", &so);
    ct_cfg_choice(c, &so, "source", ct_blend_kind_names, &kind);
    read_coach_gains(c, &so, &speed, &hip, &knee, &ankle, &sd->boulic.step_gain);
    if (!c->failed && kind == CT_BLEND_GAITDATA && so.node &&
        cJSON_GetObjectItemCaseSensitive(so.node, "step_gain"))
      ct_cfg_error(c, so.path, "step_gain applies to source \"boulic\" only");
    ct_cfg_finish(c, &so);
    sd->kind = (ct_blend_kind)kind;
    sd->boulic.speed = sd->gaitdata.speed = speed;
    sd->boulic.hip_gain = sd->gaitdata.hip_gain = hip;
    sd->boulic.knee_gain = sd->gaitdata.knee_gain = knee;
    sd->boulic.ankle_gain = sd->gaitdata.ankle_gain = ankle;
    sd->boulic.height = walker->height;
    sd->gaitdata.leg_length = CT_WALKER_F_LEG * walker->height;
  }
  ct_cfg_number(c, &blend, "t0", &bd->t0, 0, 3600);
  ct_cfg_number(c, &blend, "t1", &bd->t1, 0, 3600);
  ct_cfg_finish(c, &blend);
  if (!c->failed && src == CT_COACH_BLEND && ct_blend_check(bd, err, (int)sizeof(err)) != CT_OK) {
    // the check's message starts with the field's path inside the blend ("b.speed: ...")
    char path[320];
    size_t n = strcspn(err, ":");
    snprintf(path, sizeof(path), "%s.%.*s", blend.path, (int)(n < 32 ? n : 32), err);
    ct_cfg_error(c, path, "%s", err[n] ? err + n + 2 : err);
  }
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

// $.walker: the structure
static void read_walker(ct_cfg* c, ct_cfg_obj* root, ct_walker_def* w) {
  ct_cfg_obj walker;
  ct_cfg_object(c, root, "walker", &walker);
  ct_cfg_number(c, &walker, "height", &w->height, 1.0, 2.5);
  ct_cfg_number(c, &walker, "leg_scale", &w->leg_scale, 0.5, 2.0);
  ct_cfg_number(c, &walker, "thigh_shank", &w->thigh_shank, 0.5, 2.0);
  ct_cfg_number(c, &walker, "foot_scale", &w->foot_scale, 0.5, 2.0);
  ct_cfg_number(c, &walker, "margin", &w->margin, 0.0, 0.5);
  ct_cfg_finish(c, &walker);
}

// $.coach: the source, its gains (one set for Boulic and gait data), files and blend
static void read_coach(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  ct_cfg_obj coach;
  int src = (int)def->source;
  double speed = def->boulic.speed, hip = def->boulic.hip_gain, knee = def->boulic.knee_gain;
  double ankle = def->boulic.ankle_gain;
  ct_cfg_object(c, root, "coach", &coach);
  ct_cfg_choice(c, &coach, "source", ct_coach_source_names, &src);
  read_coach_gains(c, &coach, &speed, &hip, &knee, &ankle, &def->boulic.step_gain);
  ct_cfg_string(c, &coach, "data", def->gait_csv, (int)sizeof(def->gait_csv));
  ct_walkexp_read_bvh(c, &coach, def);
  read_blend(c, &coach, src, &def->walker, &def->blend);
  ct_cfg_finish(c, &coach);
  def->source = (ct_coach_source)src;
  def->boulic.speed = def->gaitdata.speed = speed;
  def->boulic.hip_gain = def->gaitdata.hip_gain = hip;
  def->boulic.knee_gain = def->gaitdata.knee_gain = knee;
  def->boulic.ankle_gain = def->gaitdata.ankle_gain = ankle;
  def->boulic.height = def->walker.height;
  def->gaitdata.leg_length = CT_WALKER_F_LEG * def->walker.height;
  check_coach(c, def);
}

// $.correction.planting, .root and .plant: planted feet and the root offset
static void read_plant(ct_cfg* c, ct_cfg_obj* corr, ct_plant_def* p) {
  ct_cfg_obj o;
  int root = (int)p->root, rg = (int)p->root_ground;
  ct_cfg_bool(c, corr, "planting", &p->enabled);
  ct_cfg_choice(c, corr, "root", ct_root_mode_names, &root);
  p->root = (ct_root_mode)root;
  ct_cfg_object(c, corr, "plant", &o);
  ct_cfg_number(c, &o, "height_on", &p->height_on, 0, 0.5);
  ct_cfg_number(c, &o, "height_off", &p->height_off, 0, 0.5);
  ct_cfg_number(c, &o, "frac_on", &p->frac_on, 0, 1);
  ct_cfg_number(c, &o, "frac_off", &p->frac_off, 0, 1);
  ct_cfg_number(c, &o, "speed_on", &p->speed_on, 0, 10);
  ct_cfg_number(c, &o, "speed_off", &p->speed_off, 0, 10);
  ct_cfg_number(c, &o, "vfrac_on", &p->vfrac_on, 0, 1);
  ct_cfg_number(c, &o, "vfrac_off", &p->vfrac_off, 0, 1);
  ct_cfg_number(c, &o, "window", &p->window, 0.01, 10);
  ct_cfg_number(c, &o, "min_stance", &p->min_stance, 0, 10);
  ct_cfg_number(c, &o, "min_swing", &p->min_swing, 0, 10);
  ct_cfg_number(c, &o, "level_pct", &p->level_pct, 0, 100);
  ct_cfg_bool(c, &o, "whole_foot", &p->whole_foot);
  ct_cfg_bool(c, &o, "hold_contacts", &p->hold_contacts);
  ct_cfg_number(c, &o, "flat_on", &p->flat_on, 0, 90);
  ct_cfg_number(c, &o, "flat_off", &p->flat_off, 0, 90);
  ct_cfg_number(c, &o, "ramp", &p->ramp, 0, 1);
  ct_cfg_bool(c, &o, "clearance", &p->clearance);
  ct_cfg_number(c, &o, "pull_speed", &p->pull_speed, 1e-3, 10);
  ct_cfg_choice(c, &o, "root_ground", ct_root_ground_names, &rg);
  p->root_ground = (ct_root_ground)rg;
  ct_cfg_number(c, &o, "root_smooth", &p->root_smooth, 0, 5);
  ct_cfg_number(c, &o, "root_max", &p->root_max, 0, 1);
  ct_cfg_finish(c, &o);
  if (!c->failed && p->height_off < p->height_on)
    ct_cfg_error(c, "$.correction.plant.height_off", "%g is smaller than height_on = %g",
                 p->height_off, p->height_on);
  if (!c->failed && p->frac_off < p->frac_on)
    ct_cfg_error(c, "$.correction.plant.frac_off", "%g is smaller than frac_on = %g",
                 p->frac_off, p->frac_on);
  if (!c->failed && p->flat_off < p->flat_on)
    ct_cfg_error(c, "$.correction.plant.flat_off", "%g is smaller than flat_on = %g", p->flat_off,
                 p->flat_on);
  if (!c->failed && p->speed_off < p->speed_on)
    ct_cfg_error(c, "$.correction.plant.speed_off", "%g is smaller than speed_on = %g",
                 p->speed_off, p->speed_on);
}

// $.correction: the mode, the zone, the readings, the limits, the steps, the loop, planting
static void read_correction(ct_cfg* c, ct_cfg_obj* root, ct_walk_def* w, ct_plant_def* plant) {
  ct_cfg_obj corr, loop;
  int mode = (int)w->mode, st = (int)w->strict, pts = (int)w->points;
  int gt = (int)w->goal_time, li = (int)w->leave_inverse, cxy = (int)w->contact_xy;
  int drv = (int)w->driving, cts = (int)w->contacts, geo = (int)w->geometry;
  int ver = (int)w->verify;
  double zone_deg = w->limit_zone * 180 / CT_PI;
  ct_cfg_object(c, root, "correction", &corr);
  ct_cfg_choice(c, &corr, "mode", ct_walk_mode_names, &mode);
  w->mode = (ct_walk_mode)mode;
  ct_cfg_number(c, &corr, "thickness", &w->thickness, 0, 0.5);
  ct_cfg_number(c, &corr, "floor", &w->floor_z, -1, 1);
  ct_cfg_number(c, &corr, "tol", &w->tol, 0, 0.01);
  ct_cfg_choice(c, &corr, "strict_switch", strict_names, &st);
  w->strict = (ct_strict_switch)st;
  ct_cfg_choice(c, &corr, "points", points_names, &pts);
  w->points = (ct_walk_points)pts;
  ct_cfg_choice(c, &corr, "contact_xy", contact_xy_names, &cxy);
  w->contact_xy = (ct_contact_xy)cxy;
  ct_cfg_choice(c, &corr, "driving", driving_names, &drv);
  w->driving = (ct_walk_driving)drv;
  ct_cfg_choice(c, &corr, "contacts", contacts_names, &cts);
  w->contacts = (ct_walk_contacts)cts;
  ct_cfg_choice(c, &corr, "geometry", geometry_names, &geo);
  w->geometry = (ct_walk_geometry)geo;
  ct_cfg_choice(c, &corr, "verify", verify_names, &ver);
  w->verify = (ct_walk_verify)ver;
  ct_cfg_choice(c, &corr, "goal_time", goal_time_names, &gt);
  w->goal_time = (ct_goal_time)gt;
  ct_cfg_choice(c, &corr, "leave_inverse", leave_names, &li);
  w->leave_inverse = (ct_leave_inverse)li;
  ct_cfg_bool(c, &corr, "joint_limits", &w->joint_limits);
  ct_cfg_number(c, &corr, "limit_zone_deg", &zone_deg, 0, 45);
  w->limit_zone = zone_deg * CT_PI / 180;
  ct_cfg_number(c, &corr, "gap_rate", &w->secondary.gap_rate, 0, 100);
  ct_cfg_number(c, &corr, "dt_max", &w->dt_max, 1e-5, 0.1);
  ct_cfg_number(c, &corr, "dt_min", &w->dt_min, 1e-6, 0.1);
  ct_cfg_number(c, &corr, "shorten", &w->shorten, 0.05, 0.95);
  ct_cfg_number(c, &corr, "lengthen", &w->lengthen, 1, 4);
  ct_cfg_number(c, &corr, "sigma0", &w->correct.pinv.sigma0, 0, 10);
  ct_cfg_number(c, &corr, "lambda_max", &w->correct.pinv.lambda_max, 0, 10);
  ct_cfg_choice(c, &corr, "svd", svd_names, &w->correct.pinv.svd);
  ct_cfg_object(c, &corr, "loop", &loop);
  ct_cfg_int(c, &loop, "max_iter", &w->loop.max_iter, 1, 100000);
  ct_cfg_number(c, &loop, "max_step", &w->loop.max_step, 1e-5, 1);
  ct_cfg_number(c, &loop, "gain", &w->loop.gain, 0, 1);
  ct_cfg_finish(c, &loop);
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
  int kind = (int)t->kind;
  ct_cfg_object(c, root, "terrain", &o);
  ct_cfg_choice(c, &o, "kind", ct_terrain_kind_names, &kind);
  t->kind = (ct_terrain_kind)kind;
  ct_cfg_number(c, &o, "x_start", &t->x_start, -5, 50);
  ct_cfg_number(c, &o, "length", &t->length, 0.2, 50);
  ct_cfg_number(c, &o, "half_width", &t->half_width, 0.2, 5);
  ct_cfg_number(c, &o, "angle_deg", &t->angle_deg, 0, 15);
  ct_cfg_number(c, &o, "ramp_length", &t->ramp_length, 0.1, 25);
  ct_cfg_number(c, &o, "step_height", &t->step_height, 0, 0.3);
  ct_cfg_number(c, &o, "step_length", &t->step_length, 0.1, 10);
  ct_cfg_int(c, &o, "step_count", &t->step_count, 1, 20);
  ct_cfg_number(c, &o, "amplitude", &t->amplitude, 0, 0.1);
  ct_cfg_number(c, &o, "wavelength", &t->wavelength, 0.1, 5);
  ct_cfg_int(c, &o, "seed", &t->seed, 0, 2147483647);
  ct_cfg_number(c, &o, "cell", &t->cell, 0.005, 0.5);
  ct_cfg_number(c, &o, "cell_y", &t->cell_y, 0.005, 1);
  ct_cfg_finish(c, &o);
  if (!c->failed && ct_terrain_check(t, err, (int)sizeof(err)) != CT_OK) {
    size_t n = strcspn(err, ":");
    snprintf(path, sizeof(path), "$.terrain.%.*s", (int)(n < 32 ? n : 32), err);
    ct_cfg_error(c, path, "%s", err[n] ? err + n + 2 : err);
  }
}

// $.metrics and $.output
static void read_metrics_output(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  ct_cfg_obj metrics, output;
  ct_metrics_def* m = &def->metrics;
  ct_cfg_object(c, root, "metrics", &metrics);
  ct_cfg_number(c, &metrics, "contact_height", &m->contact_height, 0, 0.1);
  ct_cfg_number(c, &metrics, "skate_height", &m->skate_height, 0, 0.5);
  ct_cfg_number(c, &metrics, "skate_speed", &m->skate_speed, 0, 10);
  ct_cfg_number(c, &metrics, "window", &m->window, 1e-3, 1);
  ct_cfg_number(c, &metrics, "band_top", &m->band_top, 0, 0.5);
  ct_cfg_number(c, &metrics, "band_bottom", &m->band_bottom, 0, 0.5);
  ct_cfg_finish(c, &metrics);
  if (!c->failed && !(m->band_bottom < m->band_top))
    ct_cfg_error(c, "$.metrics.band_bottom", "%g m is not below band_top = %g m",
                 m->band_bottom, m->band_top);
  m->margin = def->walker.margin;
  ct_cfg_object(c, root, "output", &output);
  ct_cfg_bool(c, &output, "trajectory", &def->trajectory);
  ct_cfg_finish(c, &output);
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
  ct_cfg_number(c, root, "duration", &def->duration, 1e-3, 3600);
  return !d;
}

int ct_walkexp_read(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  int clip;
  ct_cfg_accept(root, "experiment");
  ct_cfg_accept(root, "name");
  clip = read_duration(c, root, def);
  ct_cfg_number(c, root, "fps", &def->fps, 1, 10000);
  ct_cfg_string(c, root, "model", def->model, (int)sizeof(def->model));
  check_model(c, def->model);
  read_walker(c, root, &def->walker);
  read_coach(c, root, def);
  if (!c->failed && clip && def->source != CT_COACH_BVH && root->node &&
      cJSON_IsString(cJSON_GetObjectItemCaseSensitive(root->node, "duration")))
    ct_cfg_error(c, "$.duration", "\"clip\" needs coach.source \"bvh\" (source is \"%s\")",
                 ct_coach_source_names[def->source]);
  ct_walkexp_check_bvh(c, def, clip);
  read_correction(c, root, &def->walk, &def->plant);
  read_terrain(c, root, &def->terrain);
  if (!c->failed && def->model[0] && def->terrain.kind != CT_TERRAIN_FLAT)
    ct_cfg_error(c, "$.terrain.kind", "a terrain needs the generated walker (model is \"%s\")",
                 def->model);
  read_metrics_output(c, root, def);
  return !c->failed;
}

// ---------------------------------------------------------------- the effective config

// the coach object: every key, and the blend only for its own source
static void coach_json(cJSON* cfg, const ct_walkexp_def* d) {
  cJSON* coach = cJSON_AddObjectToObject(cfg, "coach");
  cJSON_AddStringToObject(coach, "source", ct_coach_source_names[d->source]);
  cJSON_AddNumberToObject(coach, "speed", d->boulic.speed);
  cJSON_AddNumberToObject(coach, "hip_gain", d->boulic.hip_gain);
  cJSON_AddNumberToObject(coach, "knee_gain", d->boulic.knee_gain);
  cJSON_AddNumberToObject(coach, "ankle_gain", d->boulic.ankle_gain);
  cJSON_AddNumberToObject(coach, "step_gain", d->boulic.step_gain);
  cJSON_AddStringToObject(coach, "data", d->gait_csv);
  ct_walkexp_bvh_json(coach, d);
  if (d->source == CT_COACH_BLEND) {
    // only for this source, so the other sources' records are unchanged
    cJSON* blend = cJSON_AddObjectToObject(coach, "blend");
    for (int i = 0; i < 2; i++) {
      const ct_blend_source_def* sd = &d->blend.src[i];
      cJSON* so = cJSON_AddObjectToObject(blend, i == 0 ? "a" : "b");
      cJSON_AddStringToObject(so, "source", ct_blend_kind_names[sd->kind]);
      cJSON_AddNumberToObject(so, "speed", sd->boulic.speed);
      cJSON_AddNumberToObject(so, "hip_gain", sd->boulic.hip_gain);
      cJSON_AddNumberToObject(so, "knee_gain", sd->boulic.knee_gain);
      cJSON_AddNumberToObject(so, "ankle_gain", sd->boulic.ankle_gain);
      if (sd->kind == CT_BLEND_BOULIC)
        cJSON_AddNumberToObject(so, "step_gain", sd->boulic.step_gain);
    }
    cJSON_AddNumberToObject(blend, "t0", d->blend.t0);
    cJSON_AddNumberToObject(blend, "t1", d->blend.t1);
  }
}

// the planting keys of the correction object
static void plant_json(cJSON* corr, const ct_plant_def* p) {
  cJSON* o;
  cJSON_AddBoolToObject(corr, "planting", p->enabled);
  cJSON_AddStringToObject(corr, "root", ct_root_mode_names[p->root]);
  o = cJSON_AddObjectToObject(corr, "plant");
  cJSON_AddNumberToObject(o, "height_on", p->height_on);
  cJSON_AddNumberToObject(o, "height_off", p->height_off);
  cJSON_AddNumberToObject(o, "frac_on", p->frac_on);
  cJSON_AddNumberToObject(o, "frac_off", p->frac_off);
  cJSON_AddNumberToObject(o, "speed_on", p->speed_on);
  cJSON_AddNumberToObject(o, "speed_off", p->speed_off);
  cJSON_AddNumberToObject(o, "vfrac_on", p->vfrac_on);
  cJSON_AddNumberToObject(o, "vfrac_off", p->vfrac_off);
  cJSON_AddNumberToObject(o, "window", p->window);
  cJSON_AddNumberToObject(o, "min_stance", p->min_stance);
  cJSON_AddNumberToObject(o, "min_swing", p->min_swing);
  cJSON_AddNumberToObject(o, "level_pct", p->level_pct);
  cJSON_AddBoolToObject(o, "whole_foot", p->whole_foot);
  cJSON_AddBoolToObject(o, "hold_contacts", p->hold_contacts);
  cJSON_AddNumberToObject(o, "flat_on", p->flat_on);
  cJSON_AddNumberToObject(o, "flat_off", p->flat_off);
  cJSON_AddNumberToObject(o, "ramp", p->ramp);
  cJSON_AddBoolToObject(o, "clearance", p->clearance);
  cJSON_AddNumberToObject(o, "pull_speed", p->pull_speed);
  cJSON_AddStringToObject(o, "root_ground", ct_root_ground_names[p->root_ground]);
  cJSON_AddNumberToObject(o, "root_smooth", p->root_smooth);
  cJSON_AddNumberToObject(o, "root_max", p->root_max);
}

// the correction object
static void correction_json(cJSON* cfg, const ct_walk_def* w, const ct_plant_def* plant) {
  cJSON* corr = cJSON_AddObjectToObject(cfg, "correction");
  cJSON* loop;
  cJSON_AddStringToObject(corr, "mode", ct_walk_mode_names[w->mode]);
  cJSON_AddNumberToObject(corr, "thickness", w->thickness);
  cJSON_AddNumberToObject(corr, "floor", w->floor_z);
  cJSON_AddNumberToObject(corr, "tol", w->tol);
  cJSON_AddStringToObject(corr, "strict_switch", strict_names[w->strict]);
  cJSON_AddStringToObject(corr, "points", points_names[w->points]);
  cJSON_AddStringToObject(corr, "contact_xy", contact_xy_names[w->contact_xy]);
  cJSON_AddStringToObject(corr, "driving", driving_names[w->driving]);
  cJSON_AddStringToObject(corr, "contacts", contacts_names[w->contacts]);
  cJSON_AddStringToObject(corr, "geometry", geometry_names[w->geometry]);
  cJSON_AddStringToObject(corr, "verify", verify_names[w->verify]);
  cJSON_AddStringToObject(corr, "goal_time", goal_time_names[w->goal_time]);
  cJSON_AddStringToObject(corr, "leave_inverse", leave_names[w->leave_inverse]);
  cJSON_AddBoolToObject(corr, "joint_limits", w->joint_limits);
  cJSON_AddNumberToObject(corr, "limit_zone_deg", w->limit_zone * 180 / CT_PI);
  cJSON_AddNumberToObject(corr, "gap_rate", w->secondary.gap_rate);
  cJSON_AddNumberToObject(corr, "dt_max", w->dt_max);
  cJSON_AddNumberToObject(corr, "dt_min", w->dt_min);
  cJSON_AddNumberToObject(corr, "shorten", w->shorten);
  cJSON_AddNumberToObject(corr, "lengthen", w->lengthen);
  cJSON_AddNumberToObject(corr, "sigma0", w->correct.pinv.sigma0);
  cJSON_AddNumberToObject(corr, "lambda_max", w->correct.pinv.lambda_max);
  cJSON_AddStringToObject(corr, "svd", svd_names[w->correct.pinv.svd ? 1 : 0]);
  loop = cJSON_AddObjectToObject(corr, "loop");
  cJSON_AddNumberToObject(loop, "max_iter", w->loop.max_iter);
  cJSON_AddNumberToObject(loop, "max_step", w->loop.max_step);
  cJSON_AddNumberToObject(loop, "gain", w->loop.gain);
  plant_json(corr, plant);
}

// the terrain object: every key
static void terrain_json(cJSON* cfg, const ct_terrain_def* t) {
  cJSON* o = cJSON_AddObjectToObject(cfg, "terrain");
  cJSON_AddStringToObject(o, "kind", ct_terrain_kind_names[t->kind]);
  cJSON_AddNumberToObject(o, "x_start", t->x_start);
  cJSON_AddNumberToObject(o, "length", t->length);
  cJSON_AddNumberToObject(o, "half_width", t->half_width);
  cJSON_AddNumberToObject(o, "angle_deg", t->angle_deg);
  cJSON_AddNumberToObject(o, "ramp_length", t->ramp_length);
  cJSON_AddNumberToObject(o, "step_height", t->step_height);
  cJSON_AddNumberToObject(o, "step_length", t->step_length);
  cJSON_AddNumberToObject(o, "step_count", t->step_count);
  cJSON_AddNumberToObject(o, "amplitude", t->amplitude);
  cJSON_AddNumberToObject(o, "wavelength", t->wavelength);
  cJSON_AddNumberToObject(o, "seed", t->seed);
  cJSON_AddNumberToObject(o, "cell", t->cell);
  cJSON_AddNumberToObject(o, "cell_y", t->cell_y);
}

cJSON* ct_walkexp_config_json(const ct_walkexp_def* d) {
  cJSON* cfg = cJSON_CreateObject();
  cJSON *walker, *metrics, *output;
  cJSON_AddStringToObject(cfg, "experiment", "walk");
  cJSON_AddNumberToObject(cfg, "duration", d->duration);
  cJSON_AddNumberToObject(cfg, "fps", d->fps);
  cJSON_AddStringToObject(cfg, "model", d->model);
  walker = cJSON_AddObjectToObject(cfg, "walker");
  cJSON_AddNumberToObject(walker, "height", d->walker.height);
  cJSON_AddNumberToObject(walker, "leg_scale", d->walker.leg_scale);
  cJSON_AddNumberToObject(walker, "thigh_shank", d->walker.thigh_shank);
  cJSON_AddNumberToObject(walker, "foot_scale", d->walker.foot_scale);
  cJSON_AddNumberToObject(walker, "margin", d->walker.margin);
  coach_json(cfg, d);
  correction_json(cfg, &d->walk, &d->plant);
  terrain_json(cfg, &d->terrain);
  metrics = cJSON_AddObjectToObject(cfg, "metrics");
  cJSON_AddNumberToObject(metrics, "contact_height", d->metrics.contact_height);
  cJSON_AddNumberToObject(metrics, "skate_height", d->metrics.skate_height);
  cJSON_AddNumberToObject(metrics, "skate_speed", d->metrics.skate_speed);
  cJSON_AddNumberToObject(metrics, "window", d->metrics.window);
  cJSON_AddNumberToObject(metrics, "band_top", d->metrics.band_top);
  cJSON_AddNumberToObject(metrics, "band_bottom", d->metrics.band_bottom);
  output = cJSON_AddObjectToObject(cfg, "output");
  cJSON_AddBoolToObject(output, "trajectory", d->trajectory);
  return cfg;
}

// ---------------------------------------------------------------- the model text (provenance)

ct_status ct_walkexp_model_text(const ct_walkexp_def* def, char** text, size_t* len, char* err,
                                int err_sz) {
  ct_walker_def nom = ct_default_walker_def();
  char* structure = NULL;
  size_t n = 0, cap;
  int k;
  *text = NULL;
  *len = 0;
  nom.height = def->walker.height;
  nom.margin = def->walker.margin;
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
