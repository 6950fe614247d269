// test_blend.c: the blend of two walking sources (ct_blend.h): the weight and its integral,
// exactly A before t0 and B's angles at B's phase after t1, continuity of every pose field,
// a monotone phase, bad definitions and configs naming their JSON path, and a corrected walk
// on a Boulic 1.0 -> 1.8 m/s blend.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/motion/ct_blend.h"
#include "ct/exp/ct_walkexp.h"
#include "ct_test.h"

#define GAIT_CSV CT_SOURCE_DIR "/../shared/data/gait/schwartz2008_kinematics_means.csv"

// the pose as a flat array of its fields (phase excluded: it wraps)
#define NFIELD 26
static void flatten(const ct_gait_pose* p, double v[NFIELD]) {
  int n = 0;
  for (int i = 0; i < 3; i++) v[n++] = p->pelvis_pos[i];
  v[n++] = p->pelvis_tilt;
  v[n++] = p->pelvis_list;
  v[n++] = p->pelvis_torsion;
  v[n++] = p->trunk_tilt;
  v[n++] = p->thorax_torsion;
  for (int s = 0; s < 2; s++) {
    v[n++] = p->hip_flex[s];
    v[n++] = p->hip_abd[s];
    v[n++] = p->hip_rot[s];
    v[n++] = p->knee_flex[s];
    v[n++] = p->ankle_flex[s];
    v[n++] = p->ankle_inv[s];
    v[n++] = p->toe_flex[s];
    v[n++] = p->shoulder_flex[s];
    v[n++] = p->elbow_flex[s];
  }
}

// the weight, its closed-form integral against a fine midpoint sum
static void test_weight(void) {
  double sum = 0, h = 1e-4;
  CT_CHECK(ct_blend_weight(3, 5, 2.9) == 0 && ct_blend_weight(3, 5, 3) == 0);
  CT_CHECK(ct_blend_weight(3, 5, 5) == 1 && ct_blend_weight(3, 5, 7) == 1);
  CT_CHECK_NEAR(ct_blend_weight(3, 5, 4), 0.5, 1e-15);
  for (int i = 0; i < 60000; i++) sum += h * ct_blend_weight(3, 5, (i + 0.5) * h);
  CT_CHECK_NEAR(ct_blend_weight_integral(3, 5, 6), sum, 1e-9);
  CT_CHECK_NEAR(ct_blend_weight_integral(3, 5, 6), 2.0, 1e-12);  // 1 (half the ramp) + 1
  CT_CHECK(ct_blend_weight_integral(3, 5, 3) == 0);
}

// poses at both ends, continuity, the phase
static void test_pose(const ct_blend* b, const char* label) {
  ct_gait_pose p, q, pa, pb;
  double v[NFIELD], u[NFIELD], w, phi, tau[2], prev_phi = -1, jump = 0, h = 1e-5;
  int exact_a = 1, exact_b = 1, monotone = 1;
  // before t0: exactly A alone at t
  for (double t = 0; t <= b->def.t0; t += 0.0137) {
    ct_blend_state(b, t, &w, &phi, tau);
    CT_CHECK(w == 0 && tau[0] == t);
    CT_CHECK(ct_blend_pose(b, t, &p) == CT_OK);
    ct_blend_source_pose(&b->src[0], t, &pa);
    if (memcmp(&p, &pa, sizeof(p)) != 0) exact_a = 0;
  }
  CT_CHECK(exact_a);
  // after t1: exactly B's angles at B's phase-aligned time
  for (double t = b->def.t1; t < b->def.t1 + 3; t += 0.0137) {
    ct_blend_state(b, t, &w, &phi, tau);
    CT_CHECK(w == 1);
    ct_blend_pose(b, t, &p);
    ct_blend_source_pose(&b->src[1], tau[1], &pb);
    if (p.hip_flex[0] != pb.hip_flex[0] || p.knee_flex[1] != pb.knee_flex[1] ||
        p.ankle_flex[0] != pb.ankle_flex[0] || p.pelvis_tilt != pb.pelvis_tilt ||
        p.pelvis_pos[2] != pb.pelvis_pos[2] || p.toe_flex[1] != pb.toe_flex[1])
      exact_b = 0;
    // B's own phase at tau_B is the common phase
    CT_CHECK_NEAR(fmod(tau[1] / b->src[1].cycle, 1.0), p.phase, 1e-9);
  }
  CT_CHECK(exact_b);
  // continuity: a step of h moves no field by more than a slope bound (across t0, t1 too)
  for (double t = 0; t < b->def.t1 + 2; t += 0.001) {
    ct_blend_pose(b, t, &p);
    ct_blend_pose(b, t + h, &q);
    flatten(&p, v);
    flatten(&q, u);
    for (int i = 0; i < NFIELD; i++)
      if (fabs(u[i] - v[i]) > jump) jump = fabs(u[i] - v[i]);
    ct_blend_state(b, t, NULL, &phi, NULL);
    if (!(phi > prev_phi)) monotone = 0;
    prev_phi = phi;
  }
  for (int k = 0; k < 2; k++) {
    double te = k == 0 ? b->def.t0 : b->def.t1;
    ct_blend_pose(b, te - 1e-9, &p);
    ct_blend_pose(b, te + 1e-9, &q);
    flatten(&p, v);
    flatten(&q, u);
    for (int i = 0; i < NFIELD; i++) CT_CHECK_NEAR(u[i], v[i], 1e-7);
  }
  printf("%s: cycles %.4f s -> %.4f s, largest field change over %g s: %.3g (rad or m)\n", label,
         b->src[0].cycle, b->src[1].cycle, h, jump);
  CT_CHECK(jump < 2e-4);  // 20 rad/s or m/s at most
  CT_CHECK(monotone);
  // the phase rate is the blended cycle frequency
  ct_blend_state(b, 0.5 * (b->def.t0 + b->def.t1), &w, &phi, NULL);
  {
    double tm = 0.5 * (b->def.t0 + b->def.t1), p1, p0;
    ct_blend_state(b, tm + 1e-6, NULL, &p1, NULL);
    ct_blend_state(b, tm - 1e-6, NULL, &p0, NULL);
    CT_CHECK_NEAR((p1 - p0) / 2e-6, (1 - w) / b->src[0].cycle + w / b->src[1].cycle, 1e-6);
  }
  CT_CHECK(ct_blend_pose(b, -1, &p) == CT_ERR_ARG && ct_blend_pose(b, NAN, &p) == CT_ERR_ARG);
}

// bad definitions name their field
static void test_check(void) {
  ct_blend_def d = ct_default_blend_def();
  char err[512];
  CT_CHECK(ct_blend_check(&d, err, sizeof(err)) == CT_OK);
  d.t1 = d.t0;
  CT_CHECK(ct_blend_check(&d, err, sizeof(err)) == CT_ERR_RANGE && !strncmp(err, "t1:", 3));
  d = ct_default_blend_def();
  d.src[1].boulic.speed = 9;
  CT_CHECK(ct_blend_check(&d, err, sizeof(err)) == CT_ERR_RANGE && !strncmp(err, "b.speed:", 8));
  d = ct_default_blend_def();
  d.src[0].boulic.knee_gain = 3;
  CT_CHECK(ct_blend_check(&d, err, sizeof(err)) == CT_ERR_RANGE &&
           !strncmp(err, "a.knee_gain:", 12));
  d = ct_default_blend_def();
  d.src[1].kind = CT_BLEND_GAITDATA;
  CT_CHECK(ct_blend_init(&(ct_blend){0}, &d, NULL, err, sizeof(err)) == CT_ERR_ARG);
}

// config keys and their JSON paths
static void test_config(void) {
  static const char* const bad[][2] = {
      {"{\"coach\": {\"source\": \"blend\", \"blend\": {\"b\": {\"speed\": 9}}}}",
       "$.coach.blend.b.speed"},
      {"{\"coach\": {\"source\": \"blend\", \"blend\": {\"a\": {\"source\": \"gaitdata\", "
       "\"speed\": 3}}}}",
       "$.coach.blend.a.speed"},
      {"{\"coach\": {\"source\": \"blend\", \"blend\": {\"t0\": 5, \"t1\": 4}}}",
       "$.coach.blend.t1"},
      {"{\"coach\": {\"source\": \"blend\", \"blend\": {\"b\": {\"sped\": 1}}}}",
       "$.coach.blend.b.sped"},
      {"{\"coach\": {\"source\": \"blend\", \"blend\": {\"b\": {\"source\": \"bvh\"}}}}",
       "$.coach.blend.b.source"},
      {"{\"coach\": {\"source\": \"blend\", \"blend\": {\"b\": {\"source\": \"gaitdata\", "
       "\"step_gain\": 1.2}}}}",
       "$.coach.blend.b"},
      {"{\"coach\": {\"source\": \"boulic\", \"blend\": {}}}", "$.coach.blend"},
  };
  for (int i = 0; i < (int)(sizeof(bad) / sizeof(bad[0])); i++) {
    ct_walkexp_def def = ct_default_walkexp_def();
    char err[1024] = "";
    ct_cfg c;
    ct_cfg_obj root;
    cJSON* j = cJSON_Parse(bad[i][0]);
    ct_cfg_begin(&c, "exp.json", err, sizeof(err));
    ct_cfg_root(&c, j, &root);
    CT_CHECK(!(ct_walkexp_read(&c, &root, &def) && ct_cfg_finish(&c, &root)));
    if (!strstr(err, bad[i][1])) {
      fprintf(stderr, "config case %d: '%s' does not name %s\n", i, err, bad[i][1]);
      CT_CHECK(0);
    }
    cJSON_Delete(j);
  }
  {
    // a good one, and its effective config read back gives the same definition
    ct_walkexp_def def = ct_default_walkexp_def(), back = ct_default_walkexp_def();
    char err[1024] = "";
    ct_cfg c;
    ct_cfg_obj root;
    cJSON* j = cJSON_Parse(
        "{\"walker\": {\"height\": 1.8}, \"coach\": {\"source\": \"blend\", \"blend\": {\"a\": "
        "{\"speed\": 1.2, \"hip_gain\": 1.1}, \"b\": {\"source\": \"gaitdata\", \"speed\": 1.5},"
        " \"t0\": 1, \"t1\": 2.5}}}");
    cJSON* eff;
    ct_cfg_begin(&c, "exp.json", err, sizeof(err));
    ct_cfg_root(&c, j, &root);
    CT_CHECK(ct_walkexp_read(&c, &root, &def) && ct_cfg_finish(&c, &root));
    CT_CHECK(def.source == CT_COACH_BLEND && def.blend.t0 == 1 && def.blend.t1 == 2.5);
    CT_CHECK(def.blend.src[0].boulic.speed == 1.2 && def.blend.src[0].boulic.hip_gain == 1.1);
    CT_CHECK(def.blend.src[0].boulic.height == 1.8);
    CT_CHECK(def.blend.src[1].kind == CT_BLEND_GAITDATA && def.blend.src[1].gaitdata.speed == 1.5);
    CT_CHECK_NEAR(def.blend.src[1].gaitdata.leg_length, 0.491 * 1.8, 1e-12);
    eff = ct_walkexp_config_json(&def);
    ct_cfg_begin(&c, "run.json", err, sizeof(err));
    ct_cfg_root(&c, eff, &root);
    CT_CHECK(ct_walkexp_read(&c, &root, &back) && ct_cfg_finish(&c, &root));
    CT_CHECK(memcmp(&back.blend, &def.blend, sizeof(def.blend)) == 0);
    if (c.failed) fprintf(stderr, "%s\n", err);
    cJSON_Delete(eff);
    cJSON_Delete(j);
    // the other sources' effective configs carry no blend
    def = ct_default_walkexp_def();
    eff = ct_walkexp_config_json(&def);
    CT_CHECK(cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "coach"), "blend") == NULL);
    cJSON_Delete(eff);
  }
}

// lowest point of the four points of both feet, per body, inside the transition
typedef struct {
  double t0, t1;
  double low[2];   // m, lowest point height in [t0, t1] ([coach, trainee] = [1, 0] bodies)
  double high[2];  // m, highest "lowest point of both feet" in [t0, t1] (float)
} window_stats;

static void on_frame(void* user, const mjModel* m, const mjData* coach, const mjData* trainee,
                     const ct_walk_frame* fr) {
  window_stats* ws = (window_stats*)user;
  (void)m;
  (void)coach;
  (void)trainee;
  if (fr->t < ws->t0 || fr->t > ws->t1) return;
  for (int body = 0; body < 2; body++) {
    double lo = INFINITY;
    for (int s = 0; s < 2; s++)
      for (int k = 0; k < 4; k++)
        if (fr->pz[body][s][k] < lo) lo = fr->pz[body][s][k];
    if (lo < ws->low[body]) ws->low[body] = lo;
    if (lo > ws->high[body]) ws->high[body] = lo;
  }
}

// a corrected walk on the blend: the four points on the floor through the transition
static void test_walk_run(void) {
  ct_walkexp_def def = ct_default_walkexp_def();
  cJSON *m = NULL, *d = NULL;
  char err[1024] = "";
  window_stats ws = {2.0, 4.0, {INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  def.source = CT_COACH_BLEND;
  def.duration = 5.0;
  def.walker.leg_scale = 1.05;
  def.blend.t0 = 2.0;
  def.blend.t1 = 4.0;
  CT_CHECK(ct_walkexp_run(&def, NULL, 1, on_frame, &ws, &m, &d, err, sizeof(err)) == CT_OK);
  if (m && d) {
    double pts = cJSON_GetObjectItem(m, "points_penetration_max_mm")->valuedouble;
    double coach = cJSON_GetObjectItem(m, "coach_penetration_max_mm")->valuedouble;
    printf("walk on the blend (Boulic 1.0 -> 1.8 m/s over 2-4 s, 5 s, legs x1.05, "
           "dissymmetric): points %.3f mm, coach %.1f mm, pelvis z %.4f m (cycle of A %.3f s)\n",
           pts, coach, cJSON_GetObjectItem(d, "coach_pelvis_z_m")->valuedouble,
           cJSON_GetObjectItem(d, "coach_cycle_s")->valuedouble);
    printf("  in the transition: coach lowest point %.1f mm, float %.1f mm; trainee %.2f mm, "
           "float %.1f mm\n",
           1e3 * ws.low[CT_BODY_COACH], 1e3 * ws.high[CT_BODY_COACH],
           1e3 * ws.low[CT_BODY_TRAINEE], 1e3 * ws.high[CT_BODY_TRAINEE]);
    CT_CHECK(pts < 0.5);
    CT_CHECK(coach > 10);
    CT_CHECK(ws.low[CT_BODY_COACH] < -0.01);      // the coach goes through during the blend
    CT_CHECK(ws.low[CT_BODY_TRAINEE] > -0.0005);  // the trainee's points stay on the floor
    printf("  unresolved steps %g, shortenings %g\n",
           cJSON_GetObjectItem(m, "unresolved_steps")->valuedouble,
           cJSON_GetObjectItem(m, "step_shortenings")->valuedouble);
    // a few steps accepted at dt_min (Boulic 1.0 m/s alone on these legs: 9 in 5 s)
    CT_CHECK(cJSON_GetObjectItem(m, "unresolved_steps")->valuedouble < 50);
    CT_CHECK(cJSON_GetObjectItem(d, "mujoco_warnings")->valuedouble == 0);
  } else {
    fprintf(stderr, "%s\n", err);
  }
  cJSON_Delete(m);
  cJSON_Delete(d);
}

int main(void) {
  ct_blend b;
  ct_blend_def def = ct_default_blend_def();
  static ct_gaitdata_table table;
  char err[1024] = "";
  test_weight();
  CT_CHECK(ct_blend_init(&b, &def, NULL, err, sizeof(err)) == CT_OK);
  test_pose(&b, "boulic 1.0 -> boulic 1.8");
  // a source of another nature: Boulic 1.4 -> gait data 1.4 m/s, with gains
  def.src[0].boulic.speed = 1.4;
  def.src[0].boulic.knee_gain = 1.2;
  def.src[1].kind = CT_BLEND_GAITDATA;
  def.src[1].gaitdata.speed = 1.4;
  def.t0 = 1.0;
  def.t1 = 2.0;
  CT_CHECK(ct_gaitdata_load(&table, GAIT_CSV, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_blend_init(&b, &def, &table, err, sizeof(err)) == CT_OK);
  test_pose(&b, "boulic 1.4 -> gaitdata 1.4");
  test_check();
  test_config();
  test_walk_run();
  return ct_test_finish("test_blend");
}
