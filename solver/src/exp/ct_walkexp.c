#define _POSIX_C_SOURCE 200809L
#include "ct/exp/ct_walkexp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ct/base/ct_io.h"
#include "ct/kin/ct_kin.h"
#include "ct/kin/ct_model.h"
#include "ct/walk/ct_walkcoach.h"

#ifndef CT_SOURCE_DIR
#define CT_SOURCE_DIR "."
#endif

#define CT_PI 3.14159265358979323846

static const char* const source_names[] = {"boulic", "gaitdata", "bvh", "blend", NULL};
static const char* const strict_names[] = {"limit", "coach", NULL};  // ct_strict_switch
static const char* const svd_names[] = {"jacobi", "lapack", NULL};  // ctu_svd_kind order
static const char* const points_names[] = {"paper", "corners", NULL};   // ct_walk_points order
static const char* const goal_time_names[] = {"step_end", "step_start", NULL};  // ct_goal_time
static const char* const leave_names[] = {"f_zero", "f_below_one", NULL};  // ct_leave_inverse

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
  d.bvh_start = 1.0 / 120.0;
  d.blend = ct_default_blend_def();
  d.walk = ct_default_walk_def();
  d.metrics = ct_default_metrics_def();
  d.trajectory = 0;
  return d;
}

// ---------------------------------------------------------------- config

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
                 source_names[src]);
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
    sd->gaitdata.leg_length = 0.491 * walker->height;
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

int ct_walkexp_read(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  ct_cfg_obj walker, coach, corr, loop, metrics, output;
  int mode = (int)def->walk.mode, src = (int)def->source;
  double speed = def->boulic.speed, hip = def->boulic.hip_gain, knee = def->boulic.knee_gain;
  double ankle = def->boulic.ankle_gain;
  char err[512];

  ct_cfg_accept(root, "experiment");
  ct_cfg_accept(root, "name");
  ct_cfg_number(c, root, "duration", &def->duration, 1e-3, 3600);
  ct_cfg_number(c, root, "fps", &def->fps, 1, 10000);
  ct_cfg_string(c, root, "model", def->model, (int)sizeof(def->model));
  if (!c->failed && def->model[0]) {
    // the model must load and carry the walker's names
    ct_walker_map map;
    mjModel* mm = ct_model_from_file(def->model, err, (int)sizeof(err));
    if (!mm) {
      ct_cfg_error(c, "$.model", "%s", err);
    } else {
      if (ct_walker_map_init(&map, mm, err, (int)sizeof(err)) != CT_OK)
        ct_cfg_error(c, "$.model", "%s: %s", def->model, err);
      mj_deleteModel(mm);
    }
  }

  // the structure
  ct_cfg_object(c, root, "walker", &walker);
  ct_cfg_number(c, &walker, "height", &def->walker.height, 1.0, 2.5);
  ct_cfg_number(c, &walker, "leg_scale", &def->walker.leg_scale, 0.5, 2.0);
  ct_cfg_number(c, &walker, "thigh_shank", &def->walker.thigh_shank, 0.5, 2.0);
  ct_cfg_number(c, &walker, "foot_scale", &def->walker.foot_scale, 0.5, 2.0);
  ct_cfg_number(c, &walker, "margin", &def->walker.margin, 0.0, 0.5);
  ct_cfg_finish(c, &walker);

  // the coach
  ct_cfg_object(c, root, "coach", &coach);
  ct_cfg_choice(c, &coach, "source", source_names, &src);
  read_coach_gains(c, &coach, &speed, &hip, &knee, &ankle, &def->boulic.step_gain);
  ct_cfg_string(c, &coach, "data", def->gait_csv, (int)sizeof(def->gait_csv));
  ct_cfg_string(c, &coach, "bvh", def->bvh, (int)sizeof(def->bvh));
  ct_cfg_number(c, &coach, "bvh_start", &def->bvh_start, 0, 3600);
  read_blend(c, &coach, src, &def->walker, &def->blend);
  ct_cfg_finish(c, &coach);
  if (!c->failed && src == CT_COACH_BVH) {
    // the clip must parse, and hold the whole run after its start (it is not periodic)
    ct_bvh* b = (ct_bvh*)calloc(1, sizeof(*b));
    if (!b) {
      ct_cfg_error(c, "$.coach.bvh", "out of memory");
    } else if (ct_bvh_load(b, def->bvh, err, (int)sizeof(err)) != CT_OK) {
      ct_cfg_error(c, "$.coach.bvh", "%s", err);
    } else if (!(def->bvh_start < ct_bvh_duration(b))) {
      ct_cfg_error(c, "$.coach.bvh_start", "%g s is not inside the clip %s (%g s)",
                   def->bvh_start, def->bvh, ct_bvh_duration(b));
    } else if (def->duration > ct_bvh_duration(b) - def->bvh_start + 1e-9) {
      ct_cfg_error(c, "$.duration",
                   "%g s is longer than the BVH clip after coach.bvh_start: %g s (%s)",
                   def->duration, ct_bvh_duration(b) - def->bvh_start, def->bvh);
    }
    if (b) ct_bvh_free(b);
    free(b);
  }
  def->source = (ct_coach_source)src;
  def->boulic.speed = def->gaitdata.speed = speed;
  def->boulic.hip_gain = def->gaitdata.hip_gain = hip;
  def->boulic.knee_gain = def->gaitdata.knee_gain = knee;
  def->boulic.ankle_gain = def->gaitdata.ankle_gain = ankle;
  def->boulic.height = def->walker.height;
  def->gaitdata.leg_length = 0.491 * def->walker.height;
  if (!c->failed && ((def->source == CT_COACH_BOULIC &&
                       ct_boulic_check(&def->boulic, err, (int)sizeof(err)) != CT_OK) ||
                      (def->source == CT_COACH_GAITDATA &&
                       ct_gaitdata_check(&def->gaitdata, err, (int)sizeof(err)) != CT_OK))) {
    // the coach's own check names its field: report it at that key
    static const char* const keys[] = {"speed", "step_gain", "hip_gain", "knee_gain",
                                       "ankle_gain", NULL};
    const char* path = "$.coach";
    char buf[64];
    for (int i = 0; keys[i]; i++)
      if (strstr(err, keys[i])) {
        snprintf(buf, sizeof(buf), "$.coach.%s", keys[i]);
        path = buf;
        break;
      }
    ct_cfg_error(c, path, "%s", err);
  }

  // the correction
  ct_cfg_object(c, root, "correction", &corr);
  ct_cfg_choice(c, &corr, "mode", ct_walk_mode_names, &mode);
  def->walk.mode = (ct_walk_mode)mode;
  ct_cfg_number(c, &corr, "thickness", &def->walk.thickness, 0, 0.5);
  ct_cfg_number(c, &corr, "floor", &def->walk.floor_z, -1, 1);
  ct_cfg_number(c, &corr, "tol", &def->walk.tol, 0, 0.01);
  {
    int st = (int)def->walk.strict;
    ct_cfg_choice(c, &corr, "strict_switch", strict_names, &st);
    def->walk.strict = (ct_strict_switch)st;
  }
  {
    int pts = (int)def->walk.points, gt = (int)def->walk.goal_time;
    int li = (int)def->walk.leave_inverse;
    ct_cfg_choice(c, &corr, "points", points_names, &pts);
    def->walk.points = (ct_walk_points)pts;
    ct_cfg_choice(c, &corr, "goal_time", goal_time_names, &gt);
    def->walk.goal_time = (ct_goal_time)gt;
    ct_cfg_choice(c, &corr, "leave_inverse", leave_names, &li);
    def->walk.leave_inverse = (ct_leave_inverse)li;
  }
  ct_cfg_bool(c, &corr, "joint_limits", &def->walk.joint_limits);
  {
    double zone_deg = def->walk.limit_zone * 180 / CT_PI;
    ct_cfg_number(c, &corr, "limit_zone_deg", &zone_deg, 0, 45);
    def->walk.limit_zone = zone_deg * CT_PI / 180;
  }
  ct_cfg_number(c, &corr, "gap_rate", &def->walk.secondary.gap_rate, 0, 100);
  ct_cfg_number(c, &corr, "dt_max", &def->walk.dt_max, 1e-5, 0.1);
  ct_cfg_number(c, &corr, "dt_min", &def->walk.dt_min, 1e-6, 0.1);
  ct_cfg_number(c, &corr, "shorten", &def->walk.shorten, 0.05, 0.95);
  ct_cfg_number(c, &corr, "lengthen", &def->walk.lengthen, 1, 4);
  ct_cfg_number(c, &corr, "sigma0", &def->walk.correct.pinv.sigma0, 0, 10);
  ct_cfg_number(c, &corr, "lambda_max", &def->walk.correct.pinv.lambda_max, 0, 10);
  ct_cfg_choice(c, &corr, "svd", svd_names, &def->walk.correct.pinv.svd);
  ct_cfg_object(c, &corr, "loop", &loop);
  ct_cfg_int(c, &loop, "max_iter", &def->walk.loop.max_iter, 1, 100000);
  ct_cfg_number(c, &loop, "max_step", &def->walk.loop.max_step, 1e-5, 1);
  ct_cfg_number(c, &loop, "gain", &def->walk.loop.gain, 0, 1);
  ct_cfg_finish(c, &loop);
  ct_cfg_finish(c, &corr);
  def->walk.loop.pinv = def->walk.correct.pinv;
  if (!c->failed && def->walk.dt_min > def->walk.dt_max)
    ct_cfg_error(c, "$.correction.dt_min", "%g is larger than dt_max = %g", def->walk.dt_min,
                 def->walk.dt_max);

  // metrics and output
  ct_cfg_object(c, root, "metrics", &metrics);
  ct_cfg_number(c, &metrics, "contact_height", &def->metrics.contact_height, 0, 0.1);
  ct_cfg_number(c, &metrics, "skate_height", &def->metrics.skate_height, 0, 0.5);
  ct_cfg_number(c, &metrics, "skate_speed", &def->metrics.skate_speed, 0, 10);
  ct_cfg_number(c, &metrics, "window", &def->metrics.window, 1e-3, 1);
  ct_cfg_number(c, &metrics, "band_top", &def->metrics.band_top, 0, 0.5);
  ct_cfg_number(c, &metrics, "band_bottom", &def->metrics.band_bottom, 0, 0.5);
  ct_cfg_finish(c, &metrics);
  if (!c->failed && !(def->metrics.band_bottom < def->metrics.band_top))
    ct_cfg_error(c, "$.metrics.band_bottom", "%g m is not below band_top = %g m",
                 def->metrics.band_bottom, def->metrics.band_top);
  def->metrics.margin = def->walker.margin;
  ct_cfg_object(c, root, "output", &output);
  ct_cfg_bool(c, &output, "trajectory", &def->trajectory);
  ct_cfg_finish(c, &output);
  return !c->failed;
}

cJSON* ct_walkexp_config_json(const ct_walkexp_def* d) {
  cJSON* cfg = cJSON_CreateObject();
  cJSON *walker, *coach, *corr, *loop, *metrics, *output;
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
  coach = cJSON_AddObjectToObject(cfg, "coach");
  cJSON_AddStringToObject(coach, "source", source_names[d->source]);
  cJSON_AddNumberToObject(coach, "speed", d->boulic.speed);
  cJSON_AddNumberToObject(coach, "hip_gain", d->boulic.hip_gain);
  cJSON_AddNumberToObject(coach, "knee_gain", d->boulic.knee_gain);
  cJSON_AddNumberToObject(coach, "ankle_gain", d->boulic.ankle_gain);
  cJSON_AddNumberToObject(coach, "step_gain", d->boulic.step_gain);
  cJSON_AddStringToObject(coach, "data", d->gait_csv);
  cJSON_AddStringToObject(coach, "bvh", d->bvh);
  cJSON_AddNumberToObject(coach, "bvh_start", d->bvh_start);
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
  corr = cJSON_AddObjectToObject(cfg, "correction");
  cJSON_AddStringToObject(corr, "mode", ct_walk_mode_names[d->walk.mode]);
  cJSON_AddNumberToObject(corr, "thickness", d->walk.thickness);
  cJSON_AddNumberToObject(corr, "floor", d->walk.floor_z);
  cJSON_AddNumberToObject(corr, "tol", d->walk.tol);
  cJSON_AddStringToObject(corr, "strict_switch", strict_names[d->walk.strict]);
  cJSON_AddStringToObject(corr, "points", points_names[d->walk.points]);
  cJSON_AddStringToObject(corr, "goal_time", goal_time_names[d->walk.goal_time]);
  cJSON_AddStringToObject(corr, "leave_inverse", leave_names[d->walk.leave_inverse]);
  cJSON_AddBoolToObject(corr, "joint_limits", d->walk.joint_limits);
  cJSON_AddNumberToObject(corr, "limit_zone_deg", d->walk.limit_zone * 180 / CT_PI);
  cJSON_AddNumberToObject(corr, "gap_rate", d->walk.secondary.gap_rate);
  cJSON_AddNumberToObject(corr, "dt_max", d->walk.dt_max);
  cJSON_AddNumberToObject(corr, "dt_min", d->walk.dt_min);
  cJSON_AddNumberToObject(corr, "shorten", d->walk.shorten);
  cJSON_AddNumberToObject(corr, "lengthen", d->walk.lengthen);
  cJSON_AddNumberToObject(corr, "sigma0", d->walk.correct.pinv.sigma0);
  cJSON_AddNumberToObject(corr, "lambda_max", d->walk.correct.pinv.lambda_max);
  cJSON_AddStringToObject(corr, "svd", svd_names[d->walk.correct.pinv.svd ? 1 : 0]);
  loop = cJSON_AddObjectToObject(corr, "loop");
  cJSON_AddNumberToObject(loop, "max_iter", d->walk.loop.max_iter);
  cJSON_AddNumberToObject(loop, "max_step", d->walk.loop.max_step);
  cJSON_AddNumberToObject(loop, "gain", d->walk.loop.gain);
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

// ---------------------------------------------------------------- the run

static ct_status gaitdata_pose_fn(const void* src, double t, ct_gait_pose* out) {
  ct_gaitdata_pose((const ct_gaitdata*)src, t, out);
  return CT_OK;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char* const joint_short[CT_LEG_NJOINT] = {"hip_flex", "hip_abd", "hip_rot", "knee",
                                                        "ankle_flex", "ankle_inv", "toe"};

// leg joint angles of a state into a frame
static void leg_angles(const ct_walk* w, const mjData* d, int body, ct_walk_frame* fr) {
  for (int side = 0; side < 2; side++) {
    const int adr[CT_LEG_NJOINT] = {w->map.hip_flex_qadr[side], w->map.hip_abd_qadr[side],
                                    w->map.hip_rot_qadr[side], w->map.knee_qadr[side],
                                    w->map.ankle_flex_qadr[side], w->map.ankle_inv_qadr[side],
                                    w->map.toe_qadr[side]};
    for (int j = 0; j < CT_LEG_NJOINT; j++) fr->q[body][side][j] = d->qpos[adr[j]];
  }
}

// trajectory.csv: header
static void traj_header(FILE* fp) {
  static const char* const sides[2] = {"r", "l"};
  fprintf(fp, "t,coach_x,trainee_x");
  for (int s = 0; s < 2; s++) {
    fprintf(fp, ",%s_f,%s_state,%s_active,%s_tg,%s_d,%s_D,%s_delta,%s_goal", sides[s], sides[s],
            sides[s], sides[s], sides[s], sides[s], sides[s], sides[s]);
    fprintf(fp, ",%s_geo_t,%s_geo_c", sides[s], sides[s]);
    for (int k = 0; k < 4; k++)
      fprintf(fp, ",%s_%s_z_t,%s_%s_z_c", sides[s], ct_walker_point_name(k), sides[s],
              ct_walker_point_name(k));
    for (int k = 0; k < 4; k++)
      fprintf(fp, ",%s_%s_x_t,%s_%s_x_c", sides[s], ct_walker_point_name(k), sides[s],
              ct_walker_point_name(k));
    for (int j = 0; j < CT_LEG_NJOINT; j++)
      fprintf(fp, ",%s_%s_t_deg,%s_%s_c_deg", sides[s], joint_short[j], sides[s], joint_short[j]);
  }
  fprintf(fp, "\n");
}

static void traj_row(FILE* fp, const ct_walk* w, const ct_walk_frame* fr) {
  fprintf(fp, "%.6f,%.6f,%.6f", fr->t, w->coach_d->qpos[w->map.root_qadr],
          w->trainee_d->qpos[w->map.root_qadr]);
  for (int s = 0; s < 2; s++) {
    const ct_transition* tr = &w->leg[s].tr;
    fprintf(fp, ",%.6f,%d,%d,%.6f,%.6f,%.6f,%.6f,%.6f", fr->f[s], fr->state[s], fr->active[s],
            tr->tg, tr->d, tr->D, tr->delta, tr->goal);
    fprintf(fp, ",%.6f,%.6f", fr->geo[0][s], fr->geo[1][s]);
    for (int k = 0; k < 4; k++) fprintf(fp, ",%.6f,%.6f", fr->pz[0][s][k], fr->pz[1][s][k]);
    for (int k = 0; k < 4; k++)
      fprintf(fp, ",%.6f,%.6f", fr->pxy[0][s][k][0], fr->pxy[1][s][k][0]);
    for (int j = 0; j < CT_LEG_NJOINT; j++)
      fprintf(fp, ",%.4f,%.4f", fr->q[0][s][j] * 180 / CT_PI, fr->q[1][s][j] * 180 / CT_PI);
  }
  fprintf(fp, "\n");
}

static cJSON* metrics_json(const ct_walk_metrics* mt, const ct_walk_artifacts* ar,
                           const ct_walk_diag* dg, double us_per_frame, double us_kin) {
  cJSON* o = cJSON_CreateObject();
  double nf = mt->frames > 0 ? mt->frames : 1;
#define ADD(name, value) cJSON_AddNumberToObject(o, name, value)
  ADD("penetration_max_mm", mt->penetration_max_mm);
  ADD("penetration_mean_mm", mt->penetration_mean_mm);
  ADD("coach_penetration_max_mm", mt->coach_penetration_max_mm);
  ADD("coach_penetration_mean_mm", mt->coach_penetration_mean_mm);
  ADD("points_penetration_max_mm", mt->points_penetration_max_mm);
  ADD("hidden_penetration_frames", mt->hidden_penetration_frames);
  ADD("float_mean_mm", mt->float_mean_mm);
  ADD("coach_float_mean_mm", mt->coach_float_mean_mm);
  ADD("skate_mean_mm", mt->skate_mean_mm);
  ADD("coach_skate_mean_mm", mt->coach_skate_mean_mm);
  ADD("skating_ratio", mt->skating_ratio);
  ADD("coach_skating_ratio", mt->coach_skating_ratio);
  ADD("liftoff_delay_ms", mt->liftoff_delay_ms);
  ADD("liftoff_accel_ratio", mt->liftoff_accel_ratio);
  ADD("touchdown_speed_ratio", mt->touchdown_speed_ratio);
  ADD("touchdown_lag_mm", mt->touchdown_lag_mm);
  ADD("liftoff_events", mt->liftoff_events);
  ADD("touchdown_events", mt->touchdown_events);
  ADD("liftoff_delay_crossing_ms", ar->liftoff_delay_crossing_ms);
  ADD("liftoff_snap_ratio", ar->liftoff_snap_ratio);
  ADD("touchdown_slowdown_ratio", ar->touchdown_slowdown_ratio);
  ADD("liftoff_crossing_events", ar->liftoff_events);
  ADD("snap_events", ar->snap_events);
  ADD("slowdown_events", ar->slowdown_events);
  ADD("joint_rms_deg", mt->joint_rms_deg);
  ADD("joint_max_deg", mt->joint_max_deg);
  ADD("joint_rms_direct_deg", mt->joint_rms_direct_deg);
  ADD("joint_vel_jump_max_deg_s", mt->joint_vel_jump_max_deg_s);
  ADD("direct_fraction", mt->direct_fraction);
  ADD("joint_limit_violations", mt->joint_limit_violations);
  ADD("step_shortenings", (double)dg->shortenings);
  ADD("unresolved_steps", (double)dg->unresolved);
  ADD("steps_per_frame", (double)dg->steps / nf);
  ADD("kin_evals_per_frame", (double)dg->kin_evals / nf);
  ADD("loop_iterations_per_frame", (double)dg->loop_iterations / nf);
  ADD("loop_nonconverged_frames", (double)dg->loop_nonconverged);
  ADD("frames", mt->frames);
  ADD("us_per_frame", us_per_frame);
  ADD("frame_cost_vs_kinematics", us_kin > 0 ? us_per_frame / us_kin : 0);
#undef ADD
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
  cJSON_AddNumberToObject(o, "steps", (double)dg->steps);
  cJSON_AddNumberToObject(o, "shortenings", (double)dg->shortenings);
  cJSON_AddNumberToObject(o, "unresolved", (double)dg->unresolved);
  cJSON_AddNumberToObject(o, "kin_evals", (double)dg->kin_evals);
  cJSON_AddNumberToObject(o, "loop_iterations", (double)dg->loop_iterations);
  cJSON_AddNumberToObject(o, "loop_nonconverged", (double)dg->loop_nonconverged);
  cJSON_AddNumberToObject(o, "singular_steps", (double)dg->singular_steps);
  cJSON_AddNumberToObject(o, "numeric_errors", (double)dg->numeric_errors);
  cJSON_AddNumberToObject(o, "limit_rows", (double)dg->limit_rows);
  cJSON_AddNumberToObject(o, "limit_rejections", (double)dg->limit_rejections);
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

// time of one mj_kinematics of the model, us (the cost baseline of the same run)
static double time_kinematics(const mjModel* m, mjData* d) {
  int reps = 2000;
  double t0 = now_s();
  for (int i = 0; i < reps; i++) mj_kinematics(m, d);
  return 1e6 * (now_s() - t0) / reps;
}

ct_status ct_walkexp_run(const ct_walkexp_def* def, const char* outdir, int quiet,
                         ct_walkexp_frame_fn on_frame, void* user, cJSON** metrics_out,
                         cJSON** diag_out, char* err, int err_sz) {
  ct_status s = CT_OK;
  mjModel *m = NULL, *nominal = NULL;
  ct_boulic boulic, boulic_nominal;
  ct_gaitdata gd, gd_nominal;
  ct_gaitdata_table* table = NULL;
  ct_bvh* bvh = NULL;
  ct_bvhcoach bvhcoach;
  ct_blend* blend = NULL;
  ct_walkcoach wc;
  ct_walk w;
  ct_walk_frame* frames = NULL;
  ct_walk_metrics mt;
  ct_walk_artifacts ar;
  ct_walk_trace trace;
  int trace_per_frame;
  ct_pose_fn pose, pose_nominal = NULL;
  const void *src, *src_nominal;
  double pelvis_z = 0, cycle = 0, t0, elapsed, us_kin;
  int nframes = (int)llround(def->duration * def->fps);
  FILE* traj = NULL;
  char traj_tmp[4096] = "", traj_path[4096] = "";

  memset(&w, 0, sizeof(w));
  memset(&trace, 0, sizeof(trace));
  *metrics_out = *diag_out = NULL;
  if (nframes < 2) {
    snprintf(err, (size_t)err_sz, "duration x fps gives %d frames (need at least 2)", nframes);
    return CT_ERR_RANGE;
  }

  // the structure: the caricatured walker (or a file) and the nominal body of the same height
  {
    ct_walker_def nom = ct_default_walker_def();
    nom.height = def->walker.height;
    nom.margin = def->walker.margin;
    if ((s = ct_walker_check(&def->walker, err, err_sz)) != CT_OK) return s;
    m = def->model[0] ? ct_model_from_file(def->model, err, err_sz)
                      : ct_walker_load(&def->walker, err, err_sz);
    if (!m) {
      s = CT_ERR_MODEL;
      goto end;
    }
    if (def->model[0]) {
      // a model file must carry the walker's names: say which file lacks which
      ct_walker_map map;
      char msg[1024];
      if (ct_walker_map_init(&map, m, msg, (int)sizeof(msg)) != CT_OK) {
        snprintf(err, (size_t)err_sz, "%s: %s", def->model, msg);
        s = CT_ERR_MODEL;
        goto end;
      }
    }
    if (!(nominal = ct_walker_load(&nom, err, err_sz))) {
      s = CT_ERR_MODEL;
      goto end;
    }
  }

  // the coach source, and the same source without personification for the calibration
  if (def->source == CT_COACH_BOULIC) {
    ct_boulic_def bn = def->boulic;
    bn.hip_gain = bn.knee_gain = bn.ankle_gain = bn.step_gain = 1.0;
    if ((s = ct_boulic_init(&boulic, &def->boulic, err, err_sz)) != CT_OK ||
        (s = ct_boulic_init(&boulic_nominal, &bn, err, err_sz)) != CT_OK)
      goto end;
    pose = ct_boulic_pose_fn;
    src = &boulic;
    src_nominal = &boulic_nominal;
    cycle = boulic.dc;
  } else if (def->source == CT_COACH_BVH) {
    // the clip retargeted on the nominal leg length; no personification gains
    ct_bvhcoach_def bd = ct_default_bvhcoach_def();
    bd.start = def->bvh_start;
    bd.leg_length = 0.491 * def->walker.height;
    if (!(bvh = (ct_bvh*)calloc(1, sizeof(*bvh)))) {
      s = CT_ERR_NOMEM;
      goto end;
    }
    if ((s = ct_bvh_load(bvh, def->bvh, err, err_sz)) != CT_OK ||
        (s = ct_bvhcoach_init(&bvhcoach, bvh, &bd, err, err_sz)) != CT_OK)
      goto end;
    if ((double)(nframes - 1) / def->fps > bvhcoach.duration + 1e-9) {
      snprintf(err, (size_t)err_sz,
               "$.duration: %g s is longer than the BVH clip after coach.bvh_start: %g s (%s)",
               def->duration, bvhcoach.duration, def->bvh);
      s = CT_ERR_RANGE;
      goto end;
    }
    pose = ct_bvhcoach_pose_fn;
    src = src_nominal = &bvhcoach;
    cycle = bvhcoach.duration;  // the calibration spans the whole clip
  } else if (def->source == CT_COACH_BLEND) {
    // the blend; calibrated on source A's nominal cycle (w = 0 at t = 0), so the transition
    // to B brings its own penetration or float that the correction must handle
    const ct_blend_source_def* sa = &def->blend.src[0];
    if (!(blend = (ct_blend*)calloc(1, sizeof(*blend)))) {
      s = CT_ERR_NOMEM;
      goto end;
    }
    if (sa->kind == CT_BLEND_GAITDATA || def->blend.src[1].kind == CT_BLEND_GAITDATA) {
      if (!(table = (ct_gaitdata_table*)calloc(1, sizeof(*table)))) {
        s = CT_ERR_NOMEM;
        goto end;
      }
      if ((s = ct_gaitdata_load(table, def->gait_csv, err, err_sz)) != CT_OK) goto end;
    }
    {
      char msg[512];
      if ((s = ct_blend_init(blend, &def->blend, table, msg, (int)sizeof(msg))) != CT_OK) {
        snprintf(err, (size_t)err_sz, "$.coach.blend.%s", msg);
        goto end;
      }
    }
    if (sa->kind == CT_BLEND_BOULIC) {
      ct_boulic_def bn = sa->boulic;
      bn.hip_gain = bn.knee_gain = bn.ankle_gain = bn.step_gain = 1.0;
      if ((s = ct_boulic_init(&boulic_nominal, &bn, err, err_sz)) != CT_OK) goto end;
      pose_nominal = ct_boulic_pose_fn;
      src_nominal = &boulic_nominal;
    } else {
      ct_gaitdata_def gn = sa->gaitdata;
      gn.hip_gain = gn.knee_gain = gn.ankle_gain = 1.0;
      if ((s = ct_gaitdata_init(&gd_nominal, table, &gn, err, err_sz)) != CT_OK) goto end;
      pose_nominal = gaitdata_pose_fn;
      src_nominal = &gd_nominal;
    }
    pose = ct_blend_pose_fn;
    src = blend;
    cycle = blend->src[0].cycle;
  } else {
    ct_gaitdata_def gn = def->gaitdata;
    gn.hip_gain = gn.knee_gain = gn.ankle_gain = 1.0;
    table = (ct_gaitdata_table*)calloc(1, sizeof(*table));
    if (!table) {
      s = CT_ERR_NOMEM;
      goto end;
    }
    if ((s = ct_gaitdata_load(table, def->gait_csv, err, err_sz)) != CT_OK ||
        (s = ct_gaitdata_init(&gd, table, &def->gaitdata, err, err_sz)) != CT_OK ||
        (s = ct_gaitdata_init(&gd_nominal, table, &gn, err, err_sz)) != CT_OK)
      goto end;
    pose = gaitdata_pose_fn;
    src = &gd;
    src_nominal = &gd_nominal;
    cycle = gd.cycle_duration;
  }
  {
    // a clip is sampled at its own frame rate (one cycle of a model at 200 phases)
    int nsamples = def->source == CT_COACH_BVH ? bvh->nframe : 200;
    if (!pose_nominal) pose_nominal = pose;
    if ((s = ct_walkcoach_calibrate(nominal, pose_nominal, src_nominal, cycle, nsamples,
                                    def->walk.floor_z, &pelvis_z, err, err_sz)) != CT_OK ||
        (s = ct_walkcoach_init(&wc, m, pose, src, pelvis_z, source_names[def->source], err,
                               err_sz)) != CT_OK)
      goto end;
  }
  if (def->source == CT_COACH_BVH) wc.coach.duration = bvhcoach.duration;
  if ((s = ct_walk_init(&w, &def->walk, m, &wc.coach, err, err_sz)) != CT_OK) goto end;

  // every buffer of the frame loop is allocated here, once
  frames = (ct_walk_frame*)calloc((size_t)nframes, sizeof(*frames));
  // the step trace of the artifact measures: room for four steps a frame, grown between frames
  // (trace_reserve) when a chattering run needs more
  trace_per_frame = (int)ceil(1.0 / (def->fps * def->walk.dt_min)) + 2;
  if (!frames || trace_reserve(&trace, 4 * nframes + trace_per_frame) != CT_OK) {
    s = CT_ERR_NOMEM;
    goto end;
  }
  if (def->trajectory) {
    if (!outdir) {
      snprintf(err, (size_t)err_sz, "walk: a trajectory needs an output directory");
      s = CT_ERR_ARG;
      goto end;
    }
    if (snprintf(traj_path, sizeof(traj_path), "%s/trajectory.csv", outdir) >=
            (int)sizeof(traj_path) - 32 ||
        snprintf(traj_tmp, sizeof(traj_tmp), "%s.tmp.%ld", traj_path, (long)getpid()) >=
            (int)sizeof(traj_tmp)) {
      snprintf(err, (size_t)err_sz, "%s: output directory name too long", outdir);
      s = CT_ERR_IO;
      goto end;
    }
    if ((s = ct_mkdir_p(outdir, err, err_sz)) != CT_OK) goto end;
    if (!(traj = fopen(traj_tmp, "w"))) {
      snprintf(err, (size_t)err_sz, "%s: cannot write", traj_path);
      s = CT_ERR_IO;
      goto end;
    }
    traj_header(traj);
  }

  // the frames: k / fps exactly, validated by MuJoCo
  us_kin = time_kinematics(m, w.cand_d);
  ct_walk_attach_trace(&w, &trace);
  t0 = now_s();
  for (int k = 0; k < nframes; k++) {
    ct_walk_frame* fr = &frames[k];
    double tk = (double)k / def->fps;
    // an advance accepts at most one step per dt_min plus the one cut to the frame
    if (k > 0 && trace.cap - trace.n < trace_per_frame &&
        (s = trace_reserve(&trace, 2 * trace.cap + trace_per_frame)) != CT_OK) {
      snprintf(err, (size_t)err_sz, "walk: out of memory for the step trace");
      goto end;
    }
    if (k > 0 && (s = ct_walk_advance(&w, tk)) != CT_OK) {
      snprintf(err, (size_t)err_sz, "walk: frame %d (t = %.3f s): %s", k, tk, ct_strerror(s));
      goto end;
    }
    fr->t = tk;
    ct_walk_validate(m, w.trainee_d, &w.map, def->walker.margin, CT_BODY_TRAINEE, fr);
    ct_walk_validate(m, w.coach_d, &w.map, def->walker.margin, CT_BODY_COACH, fr);
    leg_angles(&w, w.trainee_d, CT_BODY_TRAINEE, fr);
    leg_angles(&w, w.coach_d, CT_BODY_COACH, fr);
    fr->limit_violations = ct_walk_limit_violations(m, w.trainee_d);
    for (int side = 0; side < 2; side++) {
      fr->f[side] = w.leg[side].f;
      fr->state[side] = w.leg[side].state;
      fr->active[side] = w.leg[side].active;
    }
    if (traj) traj_row(traj, &w, fr);
    if (on_frame) on_frame(user, m, w.coach_d, w.trainee_d, fr);
    if (!quiet && isatty(2) && (k % 100 == 0 || k == nframes - 1))
      fprintf(stderr, "\rwalk: frame %d/%d", k + 1, nframes);
  }
  elapsed = now_s() - t0;
  if (!quiet && isatty(2)) fprintf(stderr, "\n");

  ct_walk_metrics_compute(&def->metrics, frames, nframes, 1.0 / def->fps, &mt);
  ct_walk_artifacts_compute(&def->metrics, trace.t, trace.z, trace.n, &ar);
  *metrics_out = metrics_json(&mt, &ar, &w.diag, 1e6 * elapsed / nframes, us_kin);
  *diag_out = diag_json(&w.diag, &trace, pelvis_z, cycle,
                        mujoco_warnings(w.coach_d) + mujoco_warnings(w.trainee_d) +
                            mujoco_warnings(w.cand_d));

  if (traj) {
    int bad = fclose(traj) != 0;
    traj = NULL;
    if (bad || rename(traj_tmp, traj_path) != 0) {
      snprintf(err, (size_t)err_sz, "%s: cannot write", traj_path);
      s = CT_ERR_IO;
    }
    traj_tmp[0] = 0;
  }

end:
  if (traj) fclose(traj);
  if (traj_tmp[0]) remove(traj_tmp);
  if (s != CT_OK) {
    cJSON_Delete(*metrics_out);
    cJSON_Delete(*diag_out);
    *metrics_out = *diag_out = NULL;
  }
  free(frames);
  free(trace.t);
  free(trace.z);
  free(table);
  free(blend);
  if (bvh) ct_bvh_free(bvh);
  free(bvh);
  ct_walk_free(&w);
  if (m) mj_deleteModel(m);
  if (nominal) mj_deleteModel(nominal);
  return s;
}
