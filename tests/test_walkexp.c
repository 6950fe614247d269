// test_walkexp.c: the walk experiment (ct_walkexp.h): config errors name their JSON path and
// the file, the effective config reads back to itself (every coach source), the name tables
// (coach sources, readings) agree with the config, `ct schema`'s object is generated from the
// C definitions, and short runs of every coach source write run.json's metrics in the field
// list's order and a trajectory of one row per frame.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/exp/ct_walkexp.h"
#include "ct/walk/ct_gaitevents.h"
#include "ct/exp/ct_walkrig.h"
#include "ct_test.h"
#include "ct_test_walk.h"

static void test_config_errors(void) {
  static const char* const bad[][2] = {
      {"{\"duration\": 0}", "$.duration"},
      {"{\"fps\": 0.5}", "$.fps"},
      {"{\"durations\": 2}", "$.durations"},
      {"{\"model\": \"/nonexistent/walker.xml\"}", "$.model"},
      {"{\"walker\": {\"height\": 3.0}}", "$.walker.height"},
      {"{\"walker\": {\"lge_scale\": 1.1}}", "$.walker.lge_scale"},
      {"{\"walker\": []}", "$.walker"},
      {"{\"coach\": {\"source\": \"mocap\"}}", "$.coach.source"},
      {"{\"coach\": {\"speed\": 5}}", "$.coach.speed"},
      {"{\"coach\": {\"step_gain\": 3}}", "$.coach.step_gain"},
      {"{\"coach\": {\"source\": \"gaitdata\", \"knee_gain\": 2.5}}", "$.coach.knee_gain"},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh\": \"/nonexistent.bvh\"}}", "$.coach.bvh"},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_start\": 100}}", "$.coach.bvh_start"},
      {"{\"duration\": 60, \"coach\": {\"source\": \"bvh\"}}", "$.duration"},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_start\": \"first\"}}", "$.coach.bvh_start"},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"left_kne\": \"LeftKnee\"}}}",
       "$.coach.bvh_map.left_kne: unknown key"},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"left_knee\": \"LeftLeg\"}}}",
       "$.coach.bvh_map.left_knee: "},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"left_knee\": 3}}}", "$.coach.bvh_map.left_knee"},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"left_ankle\": \"LeftHip\"}}}",
       "$.coach.bvh_map.left_ankle: "},
      // a named pelvis the found thighs are not below: an error at that entry, not a silent
      // coach with its pelvis on a foot
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"pelvis\": \"LeftAnkle\"}}}",
       "$.coach.bvh_map.pelvis: "},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"trunk\": \"LeftAnkle\"}}}",
       "$.coach.bvh_map.trunk: "},
      {"{\"coach\": {\"source\": \"bvh\", \"bvh\": \"" CT_SOURCE_DIR "/mujoco_models/walker.xml\"}}",
       "$.coach.bvh"},
      {"{\"duration\": \"clip\"}", "$.duration: \"clip\" needs coach.source \"bvh\""},
      {"{\"duration\": \"all\", \"coach\": {\"source\": \"bvh\"}}", "$.duration"},
      {"{\"correction\": {\"mode\": \"magnetic\"}}", "$.correction.mode"},
      {"{\"fps\": 10}", "$.dynamics.cutoff_hz: 6 Hz is not below"},
      {"{\"dynamics\": {\"mu\": -1}}", "$.dynamics.mu"},
      {"{\"dynamics\": {\"cutof_hz\": 3}}", "$.dynamics.cutof_hz: unknown key"},
      {"{\"correction\": {\"thickness\": -1}}", "$.correction.thickness"},
      {"{\"correction\": {\"points\": \"all\"}}", "$.correction.points"},
      {"{\"correction\": {\"svd\": \"qr\"}}", "$.correction.svd"},
      {"{\"correction\": {\"goal_time\": 1}}", "$.correction.goal_time"},
      {"{\"correction\": {\"limit_zone_deg\": 50}}", "$.correction.limit_zone_deg"},
      {"{\"correction\": {\"dt_min\": 0.05}}", "$.correction.dt_min"},
      {"{\"correction\": {\"loop\": {\"max_iter\": 0}}}", "$.correction.loop.max_iter"},
      {"{\"correction\": {\"loop\": {\"gian\": 0.1}}}", "$.correction.loop.gian"},
      {"{\"metrics\": {\"window\": 0}}", "$.metrics.window"},
      {"{\"metrics\": {\"band_bottom\": 0.05}}", "$.metrics.band_bottom"},
      {"{\"output\": {\"trajectory\": \"yes\"}}", "$.output.trajectory"},
      {"{\"output\": {\"traj\": true}}", "$.output.traj"},
  };
  for (int i = 0; i < (int)(sizeof(bad) / sizeof(bad[0])); i++) {
    ct_walkexp_def def;
    char err[1024];
    int ok = ct_test_walk_read(bad[i][0], &def, err, sizeof(err));
    CT_CHECK(!ok);
    if (!strstr(err, bad[i][1]) || !strstr(err, "exp.json")) {
      fprintf(stderr, "config case %d (%s): '%s' does not name exp.json and %s\n", i,
              bad[i][0], err, bad[i][1]);
      CT_CHECK(0);
    }
  }
}

// the effective config of a text, as a string (caller frees)
static char* effective(const ct_walkexp_def* def) {
  cJSON* eff = ct_walkexp_config_json(def);
  char* s = cJSON_Print(eff);
  cJSON_Delete(eff);
  return s;
}

static void test_round_trip(void) {
  static const char* const good[] = {
      "{}",
      "{\"experiment\": \"walk\", \"name\": \"x\", \"duration\": 2.5, \"fps\": 50, "
      "\"walker\": {\"height\": 1.6, \"leg_scale\": 1.1, \"thigh_shank\": 1.2, \"foot_scale\": 0.9,"
      " \"margin\": 0.04}, \"coach\": {\"speed\": 1.2, \"hip_gain\": 1.1, \"knee_gain\": 0.9,"
      " \"ankle_gain\": 1.2, \"step_gain\": 1.1}, \"correction\": {\"mode\": \"symmetric\","
      " \"thickness\": 0.03, \"floor\": 0.01, \"tol\": 0.0002, \"strict_switch\": \"limit\","
      " \"points\": \"corners\", \"goal_time\": \"step_end\", \"leave_inverse\": \"f_below_one\","
      " \"joint_limits\": true, \"limit_zone_deg\": 7, \"gap_rate\": 2, \"dt_max\": 0.005,"
      " \"dt_min\": 0.0002, \"shorten\": 0.4, \"lengthen\": 2, \"sigma0\": 0.03,"
      " \"lambda_max\": 0.01, \"svd\": \"lapack\", \"loop\": {\"max_iter\": 50,"
      " \"max_step\": 0.01, \"gain\": 0.2}}, \"metrics\": {\"contact_height\": 0.004,"
      " \"skate_height\": 0.04, \"skate_speed\": 0.6, \"window\": 0.04, \"band_top\": 0.02,"
      " \"band_bottom\": 0.002}, \"output\": {\"trajectory\": true}}",
      "{\"coach\": {\"source\": \"gaitdata\", \"speed\": 1.1, \"knee_gain\": 1.2}}",
      "{\"duration\": 2, \"coach\": {\"source\": \"bvh\", \"bvh_start\": 0.5}}",
      "{\"duration\": \"clip\", \"coach\": {\"source\": \"bvh\", \"bvh_start\": \"auto\", \"bvh_map\": "
      "{\"left_knee\": \"LeftKnee\", \"trunk\": \"Chest\"}}}",
      "{\"coach\": {\"source\": \"blend\", \"blend\": {\"a\": {\"speed\": 1.1}, \"b\": {\"source\":"
      " \"gaitdata\", \"speed\": 1.4}, \"t0\": 1, \"t1\": 2}}}",
  };
  for (int i = 0; i < (int)(sizeof(good) / sizeof(good[0])); i++) {
    ct_walkexp_def def, back;
    char err[1024];
    char *a, *b;
    int ok = ct_test_walk_read(good[i], &def, err, sizeof(err));
    CT_CHECK(ok);
    if (!ok) {
      fprintf(stderr, "round trip %d: %s\n", i, err);
      continue;
    }
    a = effective(&def);
    ok = ct_test_walk_read(a, &back, err, sizeof(err));
    CT_CHECK(ok);
    b = effective(&back);
    CT_CHECK(!strcmp(a, b));
    if (strcmp(a, b)) fprintf(stderr, "round trip %d:\n%s\n---\n%s\n", i, a, b);
    CT_CHECK(back.source == def.source && back.walk.mode == def.walk.mode);
    CT_CHECK(back.walker.leg_scale == def.walker.leg_scale && back.fps == def.fps);
    CT_CHECK(back.gaitdata.leg_length == def.gaitdata.leg_length);
    CT_CHECK(back.walk.goal_time == def.walk.goal_time && back.walk.strict == def.walk.strict);
    CT_CHECK(back.metrics.margin == def.walker.margin);
    free(a);
    free(b);
  }
  {
    // the second config: each key went where it belongs
    ct_walkexp_def def;
    char err[1024];
    ct_test_walk_read(good[1], &def, err, sizeof(err));
    CT_CHECK(def.duration == 2.5 && def.walker.height == 1.6 && def.boulic.height == 1.6);
    CT_CHECK(def.gaitdata.leg_length == CT_WALKER_F_LEG * 1.6);
    CT_CHECK(def.boulic.knee_gain == 0.9 && def.gaitdata.knee_gain == 0.9);
    CT_CHECK(def.walk.mode == CT_WALK_SYMMETRIC && def.walk.points == CT_POINTS_CORNERS);
    CT_CHECK(def.walk.goal_time == CT_GOAL_STEP_END && def.walk.strict == CT_STRICT_LIMIT);
    CT_CHECK(def.walk.leave_inverse == CT_LEAVE_F_BELOW_ONE && def.walk.joint_limits == 1);
    CT_CHECK_NEAR(def.walk.limit_zone, 7 * 3.14159265358979323846 / 180, 1e-15);
    CT_CHECK(def.walk.loop.max_iter == 50 && def.walk.loop.pinv.svd == def.walk.correct.pinv.svd);
    CT_CHECK(def.metrics.band_bottom == 0.002 && def.trajectory == 1);
  }
}

// the BVH coach's keys: the start "auto" by default, the whole clip after it when the
// duration is absent or "clip", the map kept in the effective config
static void test_bvh_keys(void) {
  static const char* const clip = CT_SOURCE_DIR "/../shared/data/mocap/cmu_49_04_run_leap_mb.bvh";
  char text[1024], err[1024];
  ct_walkexp_def def;
  cJSON *eff, *coach;
  snprintf(text, sizeof(text), "{\"coach\": {\"source\": \"bvh\", \"bvh\": \"%s\"}}", clip);
  CT_CHECK(ct_test_walk_read(text, &def, err, sizeof(err)));
  CT_CHECK(def.bvh_start == CT_BVHCOACH_START_AUTO);
  CT_CHECK_NEAR(def.duration, 250 * 0.0083333, 1e-9);  // 252 frames, the first a T-pose
  snprintf(text, sizeof(text), "{\"duration\": \"clip\", \"coach\": {\"source\": \"bvh\", \"bvh\": "
           "\"%s\", \"bvh_start\": 0.5, \"bvh_map\": {\"right_toe\": \"RightToeBase\"}}}", clip);
  CT_CHECK(ct_test_walk_read(text, &def, err, sizeof(err)));
  CT_CHECK_NEAR(def.duration, 251 * 0.0083333 - 0.5, 1e-9);
  CT_CHECK(!strcmp(def.bvh_map.map[CT_BVHROLE_R_TOE], "RightToeBase") && !def.bvh_map.map[0][0]);
  eff = ct_walkexp_config_json(&def);
  coach = cJSON_GetObjectItem(eff, "coach");
  CT_CHECK(cJSON_GetObjectItem(coach, "bvh_start")->valuedouble == 0.5);
  CT_CHECK(!strcmp(cJSON_GetObjectItem(cJSON_GetObjectItem(coach, "bvh_map"), "right_toe")->valuestring,
                   "RightToeBase"));
  CT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(coach, "bvh_map")) == 1);
  cJSON_Delete(eff);
  def.bvh_start = CT_BVHCOACH_START_AUTO;
  eff = ct_walkexp_config_json(&def);
  CT_CHECK(!strcmp(cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "coach"), "bvh_start")->valuestring, "auto"));
  cJSON_Delete(eff);
}

static void test_names(void) {
  const ct_walk_def wd = ct_default_walk_def();
  ct_walkexp_def def = ct_default_walkexp_def();
  cJSON* eff = ct_walkexp_config_json(&def);
  int n = 0;
  CT_CHECK(!strcmp(ct_coach_source_names[CT_COACH_BOULIC], "boulic"));
  CT_CHECK(!strcmp(ct_coach_source_names[CT_COACH_GAITDATA], "gaitdata"));
  CT_CHECK(!strcmp(ct_coach_source_names[CT_COACH_BVH], "bvh"));
  CT_CHECK(!strcmp(ct_coach_source_names[CT_COACH_BLEND], "blend"));
  CT_CHECK(ct_coach_source_names[CT_COACH_NSOURCES] == NULL);
  // each reading's default is the value the effective config records
  for (const ct_opt* r; (r = ct_walkexp_reading_opt(n)) != NULL; n++) {
    const cJSON* v = cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "correction"), r->key);
    int value = *(const int*)((const char*)&wd + r->offset);
    CT_CHECK(r->type == CT_OPT_CHOICE && !strcmp(r->key, ct_walkexp_reading_keys[n]));
    CT_CHECK(cJSON_IsString(v) && !strcmp(v->valuestring, r->choices[value]));
    if (n == 0) CT_CHECK(!strcmp(r->choices[value], "step_start"));
  }
  CT_CHECK(n == 4 && ct_walkexp_reading_opt(4) == NULL);
  cJSON_Delete(eff);
}

static void test_schema(void) {
  cJSON* s = ct_walkexp_schema();
  const cJSON* ev = cJSON_GetObjectItem(s, "events");
  const cJSON* mets = cJSON_GetObjectItem(s, "metrics");
  const cJSON* modes = cJSON_GetObjectItem(s, "modes");
  const cJSON* rd = cJSON_GetObjectItem(s, "readings");
  const ct_metrics_def md = ct_default_metrics_def();
  int i = 0;
  CT_CHECK(cJSON_GetObjectItem(ev, "min_stance_s")->valuedouble == CT_GAIT_MIN_STANCE_S);
  CT_CHECK(cJSON_GetObjectItem(ev, "min_swing_s")->valuedouble == CT_GAIT_MIN_SWING_S);
  CT_CHECK(cJSON_GetObjectItem(ev, "match_s")->valuedouble == CT_GAIT_MATCH_S);
  CT_CHECK(cJSON_GetObjectItem(ev, "contact_height_m")->valuedouble == md.contact_height);
  CT_CHECK(cJSON_GetObjectItem(ev, "window_s")->valuedouble == md.window);
  CT_CHECK(cJSON_GetObjectItem(ev, "band_top_m")->valuedouble == md.band_top);
  CT_CHECK(cJSON_GetObjectItem(ev, "band_bottom_m")->valuedouble == md.band_bottom);
  CT_CHECK(cJSON_GetObjectItem(ev, "lag_threshold_m")->valuedouble == CT_GAIT_LAG_THRESHOLD_M);
  CT_CHECK(cJSON_GetObjectItem(ev, "lag_span_s")->valuedouble == CT_GAIT_LAG_SPAN_S);
  CT_CHECK(cJSON_GetArraySize(ev) == 9);
  CT_CHECK(cJSON_GetArraySize(mets) == CT_WALK_NMETRICS);
  for (const cJSON* m = mets ? mets->child : NULL; m; m = m->next, i++)
    CT_CHECK(i < CT_WALK_NMETRICS &&
             !strcmp(cJSON_GetObjectItem(m, "key")->valuestring, ct_walk_metric_table[i].key) &&
             !strcmp(cJSON_GetObjectItem(m, "unit")->valuestring, ct_walk_metric_table[i].unit));
  i = 0;
  for (const cJSON* m = modes ? modes->child : NULL; m; m = m->next, i++)
    CT_CHECK(ct_walk_mode_names[i] && !strcmp(m->valuestring, ct_walk_mode_names[i]));
  CT_CHECK(i == 8);
  {
    const cJSON* gt = cJSON_GetObjectItem(rd, "correction.goal_time");
    const cJSON* ss = cJSON_GetObjectItem(rd, "correction.strict_switch");
    const cJSON* li = cJSON_GetObjectItem(rd, "correction.leave_inverse");
    const cJSON* ve = cJSON_GetObjectItem(rd, "correction.verify");
    CT_CHECK(cJSON_GetArraySize(rd) == 4);
    CT_CHECK(!strcmp(cJSON_GetObjectItem(ve, "default")->valuestring, "violation"));
    CT_CHECK(!strcmp(cJSON_GetObjectItem(gt, "default")->valuestring, "step_start"));
    CT_CHECK(!strcmp(cJSON_GetArrayItem(cJSON_GetObjectItem(gt, "values"), 0)->valuestring,
                     "step_start"));
    CT_CHECK(!strcmp(cJSON_GetArrayItem(cJSON_GetObjectItem(gt, "values"), 1)->valuestring,
                     "step_end"));
    CT_CHECK(!strcmp(cJSON_GetObjectItem(ss, "default")->valuestring, "coach"));
    CT_CHECK(!strcmp(cJSON_GetArrayItem(cJSON_GetObjectItem(ss, "values"), 1)->valuestring,
                     "limit"));
    CT_CHECK(!strcmp(cJSON_GetObjectItem(li, "default")->valuestring, "f_zero"));
    CT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(li, "values")) == 2);
  }
  cJSON_Delete(s);
}

// a short run of a config text; its metrics and diagnostics (caller deletes)
static ct_status run_text(const char* text, const char* outdir, cJSON** mt, cJSON** dg,
                          char* err, int err_sz) {
  ct_walkexp_def def;
  if (!ct_test_walk_read(text, &def, err, err_sz)) return CT_ERR_CONFIG;
  return ct_walkexp_run(&def, outdir, 1, NULL, NULL, mt, dg, err, err_sz);
}

static void test_runs(void) {
  static const char* const sources[] = {
      "{\"duration\": 0.2, \"coach\": {\"source\": \"boulic\"}}",
      "{\"duration\": 0.2, \"coach\": {\"source\": \"gaitdata\"}}",
      "{\"duration\": 0.2, \"coach\": {\"source\": \"bvh\"}}",
      "{\"duration\": 0.2, \"coach\": {\"source\": \"blend\"}}",
  };
  char err[1024];
  for (int i = 0; i < 4; i++) {
    cJSON *mt = NULL, *dg = NULL;
    ct_status s = run_text(sources[i], NULL, &mt, &dg, err, sizeof(err));
    int k = 0;
    CT_CHECK(s == CT_OK);
    if (s != CT_OK) {
      fprintf(stderr, "run %d: %s\n", i, err);
      continue;
    }
    // run.json's metrics: the field list, in its order, then a clip run's rig check
    {
      int rig = strstr(sources[i], "\"bvh\"") != NULL ? CT_RIG_NMETRICS : 0;
      CT_CHECK(cJSON_GetArraySize(mt) == CT_WALK_NMETRICS + rig);
      for (const cJSON* m = mt->child; m; m = m->next, k++)
        CT_CHECK(k < CT_WALK_NMETRICS ? !strcmp(m->string, ct_walk_metric_table[k].key)
                                      : k - CT_WALK_NMETRICS < rig &&
                                            !strcmp(m->string,
                                                    ct_rig_metric_table[k - CT_WALK_NMETRICS].key));
    }
    CT_CHECK(cJSON_GetObjectItem(mt, "frames")->valuedouble == 20);
    CT_CHECK(cJSON_GetObjectItem(dg, "coach_cycle_s")->valuedouble > 0.5);
    CT_CHECK(cJSON_GetObjectItem(dg, "coach_pelvis_z_m")->valuedouble > 0.8);
    cJSON_Delete(mt);
    cJSON_Delete(dg);
  }
  {
    // errors of the run itself
    ct_walkexp_def def = ct_default_walkexp_def();
    cJSON *mt = NULL, *dg = NULL;
    def.duration = 0.01;
    CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &mt, &dg, err, sizeof(err)) ==
             CT_ERR_RANGE);
    def = ct_default_walkexp_def();
    def.duration = 0.1;
    def.trajectory = 1;
    CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &mt, &dg, err, sizeof(err)) ==
             CT_ERR_ARG);
    CT_CHECK(strstr(err, "trajectory") != NULL && mt == NULL && dg == NULL);
    def.trajectory = 0;
    def.source = (ct_coach_source)7;
    CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &mt, &dg, err, sizeof(err)) ==
             CT_ERR_RANGE);
  }
}

// trajectory.csv: a header of 137 columns (83 + the qpos of both bodies) and one row per frame,
// written atomically
static void test_trajectory(void) {
  char dir[] = "/tmp/test_walkexp_XXXXXX", path[256], line[8192], err[1024];
  cJSON *mt = NULL, *dg = NULL;
  FILE* fp;
  int rows = 0, cols = 1;
  if (!mkdtemp(dir)) {
    CT_CHECK(0);
    return;
  }
  CT_CHECK(run_text("{\"duration\": 0.3, \"output\": {\"trajectory\": true}}", dir, &mt, &dg,
                    err, sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/trajectory.csv", dir);
  fp = fopen(path, "r");
  CT_CHECK(fp != NULL);
  if (fp) {
    if (fgets(line, sizeof(line), fp))
      for (const char* p = line; *p; p++) cols += *p == ',';
    while (fgets(line, sizeof(line), fp)) rows++;
    fclose(fp);
  }
  CT_CHECK(cols == 158 && rows == 30);
  CT_CHECK(!strncmp(line, "0.290000,", 9));
  remove(path);
  // dynamics.csv beside it: the time, then 21 columns per body
  snprintf(path, sizeof(path), "%s/dynamics.csv", dir);
  fp = fopen(path, "r");
  CT_CHECK(fp != NULL);
  rows = 0;
  cols = 1;
  if (fp) {
    if (fgets(line, sizeof(line), fp)) {
      CT_CHECK(!strncmp(line, "t,t_r_fx,", 9));
      for (const char* p = line; *p; p++) cols += *p == ',';
    }
    while (fgets(line, sizeof(line), fp)) rows++;
    fclose(fp);
  }
  CT_CHECK(cols == 43 && rows == 30);
  remove(path);
  CT_CHECK(rmdir(dir) == 0);   // nothing else left (no temporary file)
  cJSON_Delete(mt);
  cJSON_Delete(dg);
}

int main(void) {
  test_bvh_keys();
  test_config_errors();
  test_round_trip();
  test_names();
  test_schema();
  test_runs();
  test_trajectory();
  return ct_test_finish("test_walkexp");
}
