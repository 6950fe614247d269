// test_plant.c: planted feet and the root that follows (ct_plant.h, docs/contact.md): the
// stance rule on a synthetic coach, the weight's continuity and ramps, the root offset of a
// floating coach and the coach that carries it, the config's errors, and whole runs: a plant
// starts and ends without a joint-velocity jump larger than without planting, holds a foot
// that the coach lets skate, and pulls a floating clip onto the floor.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/base/ct_cfg.h"
#include "ct/exp/ct_walkexp.h"
#include "ct/walk/ct_plant.h"
#include "ct/walk/ct_walker.h"
#include "ct_test.h"
#include "ct_test_walk.h"

// ---------------------------------------------------------------- a synthetic coach
// The nominal walker standing straight, feet flat on z = lift; between T0 and T1 the whole
// body hops forward: the pelvis rises by HOP (a sin^2 hump) and moves HOP_X forward, so both
// feet leave the floor fast and land again still.
#define T0 1.0
#define T1 1.4
#define HOP 0.10
#define HOP_X 0.8
#define PI 3.14159265358979323846

typedef struct {
  ct_coach coach;
  ct_walker_map map;
  double z0;     // m, the root height that puts the soles on z = 0
  double lift;   // m, extra height (a floating coach)
  double slide;  // m/s, the whole body's forward drift (a coach whose planted feet slide)
} hop_coach;

static ct_status hop_sample(const ct_coach* c, double t, mjtNum* qpos) {
  const hop_coach* h = (const hop_coach*)c->ctx;
  const mjModel* m = c->model;
  double u = t <= T0 ? 0 : t >= T1 ? 1 : (t - T0) / (T1 - T0);
  mju_copy(qpos, m->qpos0, m->nq);
  qpos[h->map.root_qadr + 0] = HOP_X * (u - sin(2 * PI * u) / (2 * PI)) + h->slide * t;
  qpos[h->map.root_qadr + 2] = h->z0 + h->lift + HOP * pow(sin(PI * u), 2);
  return CT_OK;
}

static mjModel* walker(void) {
  char err[512];
  ct_walker_def def = ct_default_walker_def();
  mjModel* m = ct_walker_load(&def, err, (int)sizeof(err));
  if (!m) fprintf(stderr, "walker: %s\n", err);
  return m;
}

static void hop_init(hop_coach* h, const mjModel* m, double lift) {
  ct_walker_dims dims;
  ct_walker_def def = ct_default_walker_def();
  char err[512];
  memset(h, 0, sizeof(*h));
  ct_walker_map_init(&h->map, m, err, (int)sizeof(err));
  ct_walker_dimensions(&def, &dims);
  h->z0 = dims.standing_pelvis_z;
  h->lift = lift;
  h->coach.name = "hop";
  h->coach.model = m;
  h->coach.sample = hop_sample;
  h->coach.ctx = h;
  h->coach.duration = INFINITY;
}

// the stance rule and the weights on the hop
static void test_plan(const mjModel* m) {
  hop_coach h;
  ct_plant_def def = ct_default_plant_def();
  ct_plant_plan p;
  char err[512] = "";
  double worst = 0, prev;
  hop_init(&h, m, 0.0);
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  printf("plan: right %d plants [%.3f, %.3f] [%.3f, %.3f], planted %.2f of the run\n", p.n[0],
         p.on[0][0], p.off[0][0], p.n[0] > 1 ? p.on[0][1] : -1, p.n[0] > 1 ? p.off[0][1] : -1,
         p.planted_fraction[0]);
  for (int f = 0; f < 2; f++) {
    CT_CHECK(p.n[f] == 2);
    CT_CHECK(p.on[f][0] == 0);
    CT_CHECK(p.off[f][0] > T0 && p.off[f][0] < T0 + 0.15);   // lift-off early in the hop
    CT_CHECK(p.on[f][1] > T1 - 0.15 && p.on[f][1] < T1 + 0.1);   // touchdown late in it
    CT_CHECK(p.off[f][1] == 2.5);
  }
  // the weights: 1 at t = 0 (a plant holding the start has no ramp-in), 0 in the hop, a
  // smooth ramp: no step of 1 ms changes w by more than the cubic's slope allows
  CT_CHECK(ct_plant_weight(&p, 0, 0.0) == 1.0);
  CT_CHECK(ct_plant_weight(&p, 0, 0.5 * (T0 + T1)) == 0.0);
  CT_CHECK_NEAR(ct_plant_weight(&p, 0, p.off[0][0] - 0.5 * def.ramp), 0.5, 1e-12);
  CT_CHECK_NEAR(ct_plant_weight(&p, 1, p.on[1][1] + 0.5 * def.ramp), 0.5, 1e-12);
  CT_CHECK(ct_plant_weight(&p, 1, 2.5) == 1.0);   // no ramp-out at the end either
  prev = ct_plant_weight(&p, 0, 0);
  for (double t = 1e-3; t <= 2.5; t += 1e-3) {
    double w = ct_plant_weight(&p, 0, t);
    CT_CHECK(w >= 0 && w <= 1);
    worst = fmax(worst, fabs(w - prev));
    prev = w;
  }
  printf("plan: largest change of the weight in 1 ms: %.4f (bound %.4f)\n", worst,
         1.5e-3 / def.ramp + 1e-9);
  CT_CHECK(worst <= 1.5e-3 / def.ramp + 1e-9);
  CT_CHECK(p.offset_min == 0 && p.offset_max == 0);   // root fixed: no offset
  ct_plant_plan_free(&p);

  // a zero-length ramp switches in one sample; a bad definition is refused, named
  def.height_off = 0.5 * def.height_on;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) ==
           CT_ERR_RANGE);
  CT_CHECK(strstr(err, "height_on <= height_off") != NULL);
  def = ct_default_plant_def();
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 0.0, err, (int)sizeof(err)) ==
           CT_ERR_RANGE);
  CT_CHECK(strstr(err, "duration") != NULL);
}

// the root offset of a coach that floats 3 cm: the pelvis goes down by the float while a foot
// is planted, and the wrapped coach carries it
static void test_root(const mjModel* m) {
  hop_coach h;
  ct_plant_def def = ct_default_plant_def();
  ct_plant_plan p;
  ct_plant_root_coach rc;
  char err[512] = "";
  mjtNum q0[256], q1[256];
  hop_init(&h, m, 0.03);
  def.root = CT_ROOT_FOLLOW;
  CT_CHECK(m->nq <= 256);
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  printf("root: offset %.2f .. %.2f mm, at t = 0.5 s %.3f mm\n", 1e3 * p.offset_min,
         1e3 * p.offset_max, 1e3 * ct_plant_offset(&p, 0.5));
  CT_CHECK_NEAR(ct_plant_offset(&p, 0.5), -0.03, 1e-6);
  CT_CHECK_NEAR(ct_plant_offset(&p, 2.3), -0.03, 1e-6);
  // at a landing the planted foot is still coming down: the offset follows its float there,
  // within the hop's height and never raising a coach that only floats
  CT_CHECK(p.offset_min >= -HOP);
  CT_CHECK(p.offset_max <= 0);
  CT_CHECK(ct_plant_root_coach_init(&rc, &h.coach, &p, m, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_coach_sample(&h.coach, 0.5, q0) == CT_OK);
  CT_CHECK(ct_coach_sample(&rc.coach, 0.5, q1) == CT_OK);
  CT_CHECK_NEAR(q1[h.map.root_qadr + 2] - q0[h.map.root_qadr + 2], -0.03, 1e-6);
  for (int i = 0; i < m->nq; i++)
    if (i != h.map.root_qadr + 2) CT_CHECK(q1[i] == q0[i]);
  ct_plant_plan_free(&p);

  // root_max clamps it
  def.root_max = 0.01;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK_NEAR(p.offset_min, -0.01, 1e-12);
  ct_plant_plan_free(&p);
}

static void test_config(void) {
  static const char* const bad[][2] = {
      {"{\"correction\": {\"planting\": 1}}", "$.correction.planting"},
      {"{\"correction\": {\"root\": \"up\"}}", "$.correction.root"},
      {"{\"correction\": {\"plant\": {\"speed\": 1}}}", "$.correction.plant.speed"},
      {"{\"correction\": {\"plant\": {\"height_on\": 0.05, \"height_off\": 0.01}}}",
       "$.correction.plant.height_off"},
      {"{\"correction\": {\"plant\": {\"speed_on\": 2, \"speed_off\": 1}}}",
       "$.correction.plant.speed_off"},
      {"{\"correction\": {\"plant\": {\"ramp\": 2}}}", "$.correction.plant.ramp"},
      {"{\"correction\": {\"plant\": {\"root_max\": -1}}}", "$.correction.plant.root_max"},
      {"{\"correction\": {\"plant\": {\"level_pct\": 101}}}", "$.correction.plant.level_pct"},
      {"{\"correction\": {\"plant\": {\"flat_on\": 20, \"flat_off\": 10}}}",
       "$.correction.plant.flat_off"},
      {"{\"correction\": {\"plant\": {\"root_ground\": \"up\"}}}",
       "$.correction.plant.root_ground"},
      {"{\"correction\": {\"plant\": {\"whole_foot\": 1}}}", "$.correction.plant.whole_foot"},
      {"{\"correction\": {\"plant\": {\"clearance\": \"yes\"}}}", "$.correction.plant.clearance"},
      {"{\"correction\": {\"plant\": {\"hold_contacts\": 0}}}",
       "$.correction.plant.hold_contacts"},
      {"{\"correction\": {\"contact_xy\": \"x\"}}", "$.correction.contact_xy"},
      {"{\"correction\": {\"driving\": \"x\"}}", "$.correction.driving"},
      {"{\"correction\": {\"contacts\": \"x\"}}", "$.correction.contacts"},
      {"{\"correction\": {\"geometry\": \"x\"}}", "$.correction.geometry"}};
  char err[1024];
  ct_walkexp_def def;
  for (int i = 0; i < (int)(sizeof(bad) / sizeof(bad[0])); i++) {
    CT_CHECK(!ct_test_walk_read(bad[i][0], &def, err, (int)sizeof(err)));
    CT_CHECK(strstr(err, "exp.json") != NULL && strstr(err, bad[i][1]) != NULL);
    if (i == 3) printf("config error: %s\n", err);
  }
  CT_CHECK(
      ct_test_walk_read("{\"correction\": {\"planting\": true, \"root\": \"follow\", \"plant\": "
                        "{\"ramp\": 0.2}}}",
                        &def, err, (int)sizeof(err)));
  CT_CHECK(def.plant.enabled == 1 && def.plant.root == CT_ROOT_FOLLOW && def.plant.ramp == 0.2);
  CT_CHECK(ct_test_walk_read(
      "{\"correction\": {\"contact_xy\": \"follow\", \"driving\": \"predicted\", "
      "\"contacts\": \"all\", \"geometry\": \"collision\", \"plant\": {\"whole_foot\": "
      "true, \"level_pct\": 25, \"flat_on\": 3, \"flat_off\": 6, \"root_ground\": "
      "\"float\", \"hold_contacts\": true, \"clearance\": true}}}",
      &def, err, (int)sizeof(err)));
  CT_CHECK(def.walk.contact_xy == CT_CONTACT_XY_FOLLOW && def.walk.driving == CT_DRIVING_PREDICTED &&
           def.walk.contacts == CT_CONTACTS_ALL && def.walk.geometry == CT_GEOMETRY_COLLISION);
  CT_CHECK(def.plant.whole_foot == 1 && def.plant.level_pct == 25 && def.plant.flat_on == 3 &&
           def.plant.flat_off == 6 && def.plant.root_ground == CT_ROOT_GROUND_FLOAT &&
           def.plant.hold_contacts == 1 && def.plant.clearance == 1);
}

// a 10 cm step from x = 0.5 m on (the hop lands beyond it)
static double step_ground(const void* ctx, double x, double y) {
  (void)ctx;
  (void)y;
  return x > 0.5 ? 0.1 : 0.0;
}

// the root offset of a coach whose feet sink 2 cm: root_ground contact raises the pelvis by
// the depth while a foot is planted, root_ground float leaves it to the legs; the reach bound
// holds a coach that slides its planted feet forward (its hip leaves the held anchor behind);
// the flat intervals of a coach standing on flat soles are its plants
static void test_ground(const mjModel* m) {
  hop_coach h;
  ct_plant_def def = ct_default_plant_def();
  ct_plant_plan p;
  char err[512] = "";
  hop_init(&h, m, -0.02);
  def.root = CT_ROOT_FOLLOW;
  CT_CHECK(def.root_ground == CT_ROOT_GROUND_CONTACT);
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  printf("sinking coach: offset at 0.5 s %.3f mm (contact)", 1e3 * ct_plant_offset(&p, 0.5));
  CT_CHECK_NEAR(ct_plant_offset(&p, 0.5), 0.02, 1e-6);
  // after the hop the feet are held where they touched down, a few mm behind where the coach
  // comes to rest: the reach bound takes 0.3 mm off
  CT_CHECK_NEAR(ct_plant_offset(&p, 2.3), 0.02, 1e-3);
  CT_CHECK(ct_plant_offset(&p, 2.3) <= 0.02 + 1e-9);
  // the flat intervals: both soles flat all along each plant
  for (int f = 0; f < 2; f++) {
    CT_CHECK(p.nflat[f] == p.n[f]);
    for (int k = 0; k < p.nflat[f] && k < p.n[f]; k++)
      CT_CHECK(p.flat_a[f][k] == p.on[f][k] && p.flat_b[f][k] == p.off[f][k]);
    CT_CHECK_NEAR(p.flat_fraction[f], p.planted_fraction[f], 1e-12);
  }
  for (double t = 0; t <= 2.5; t += 0.01)
    CT_CHECK(ct_plant_flat_weight(&p, 0, t) == ct_plant_weight(&p, 0, t));
  ct_plant_plan_free(&p);
  def.root_ground = CT_ROOT_GROUND_FLOAT;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  printf(", %.3f mm (float)\n", 1e3 * ct_plant_offset(&p, 0.5));
  CT_CHECK(ct_plant_offset(&p, 0.5) == 0.0);
  ct_plant_plan_free(&p);
  // the same coach sliding forward at 0.2 m/s: the trainee holds each foot where its plant
  // started, so the hip moves away from it and the reach bound lowers the raise
  def = ct_default_plant_def();
  def.root = CT_ROOT_FOLLOW;
  h.slide = 0.2;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  printf("sliding coach: offset %.2f mm at 0.1 s, %.2f mm at 0.9 s\n",
         1e3 * ct_plant_offset(&p, 0.1), 1e3 * ct_plant_offset(&p, 0.9));
  CT_CHECK(p.n[0] == 2);
  CT_CHECK(ct_plant_offset(&p, 0.9) < ct_plant_offset(&p, 0.1) - 0.005);
  CT_CHECK(ct_plant_offset(&p, 0.1) <= 0.02 + 1e-9);
  ct_plant_plan_free(&p);
  h.slide = 0;
  // the swing clearance: NAN while planted; on flat ground the floor; over a 10 cm step the
  // hop lands on (the ground from x = 0.5 m), the step's height once risen
  def = ct_default_plant_def();
  def.clearance = 1;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(isnan(ct_plant_clearance(&p, 0, 0.5)));
  CT_CHECK(ct_plant_clearance(&p, 0, 0.5 * (T0 + T1)) == 0.0);
  ct_plant_plan_free(&p);
  def.ground = step_ground;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  printf("swing clearance over the step: %.4f m at lift-off + 5 ms, %.4f m in mid-hop\n",
         ct_plant_clearance(&p, 0, p.off[0][0] + 0.005), ct_plant_clearance(&p, 0, 0.5 * (T0 + T1)));
  CT_CHECK(ct_plant_clearance(&p, 0, p.off[0][0] + 0.005) < 0.01);
  CT_CHECK_NEAR(ct_plant_clearance(&p, 0, 0.5 * (T0 + T1)), 0.1, 1e-12);
  CT_CHECK(isnan(ct_plant_clearance(&p, 0, 2.3)));
  ct_plant_plan_free(&p);
  // a stance level at the 25th percentile finds the same plants on this coach
  def = ct_default_plant_def();
  def.level_pct = 25;
  CT_CHECK(ct_plant_plan_build(&p, &def, &h.coach, m, 2.5, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(p.n[0] == 2 && p.n[1] == 2);
  ct_plant_plan_free(&p);
}

// ---------------------------------------------------------------- whole runs
static double metric(const cJSON* mt, const char* key) {
  double v = ct_test_walk_metric(mt, key);
  CT_CHECK(!isnan(v));
  return v;
}

// a run of a config text; its metrics (caller deletes), NULL on failure
static cJSON* run(const char* text) {
  cJSON* mt = ct_test_walk_run(text, NULL);
  CT_CHECK(mt != NULL);
  return mt;
}

#define BOULIC                                                                               \
  "{\"duration\": 2.0, \"walker\": {\"leg_scale\": 1.05}, \"coach\": {\"source\": \"boulic\", " \
  "\"speed\": 1.4}, \"correction\": {\"mode\": \"dissymmetric\", \"planting\": "
#define CLIP                                                                                  \
  "{\"duration\": 4.0, \"walker\": {\"leg_scale\": 1.05}, \"coach\": {\"source\": \"bvh\"}, " \
  "\"correction\": {\"goal_time\": \"step_end\", \"strict_switch\": \"limit\", \"points\": " \
  "\"corners\", \"mode\": \"dissymmetric\", \"planting\": "

static void test_runs(void) {
  cJSON *b0 = run(BOULIC "false}}"), *b1 = run(BOULIC "true}}");
  cJSON *c0 = run(CLIP "false}}"), *c1 = run(CLIP "true}}");
  cJSON *c2 = run(CLIP "true, \"root\": \"follow\"}}");
  if (!b0 || !b1 || !c0 || !c1 || !c2) goto end;
  printf("boulic: joint-velocity jump %.0f -> %.0f deg/s, 4-point pen %.3f -> %.3f mm, skate "
         "%.2f -> %.2f mm (coach %.2f)\n",
         metric(b0, "joint_vel_jump_max_deg_s"), metric(b1, "joint_vel_jump_max_deg_s"),
         metric(b0, "points_penetration_max_mm"), metric(b1, "points_penetration_max_mm"),
         metric(b0, "skate_mean_mm"), metric(b1, "skate_mean_mm"),
         metric(b0, "coach_skate_mean_mm"));
  // the plants start and end without a jump larger than without them, the floor still holds
  CT_CHECK(metric(b1, "joint_vel_jump_max_deg_s") <= metric(b0, "joint_vel_jump_max_deg_s") + 1);
  CT_CHECK(metric(b1, "points_penetration_max_mm") <= 0.5);
  printf("clip: skate %.2f -> %.2f mm (coach %.2f), float %.2f -> %.2f -> %.2f mm (root "
         "follow), pen %.3f mm, jump %.0f -> %.0f -> %.0f deg/s\n",
         metric(c0, "skate_mean_mm"), metric(c1, "skate_mean_mm"),
         metric(c0, "coach_skate_mean_mm"), metric(c0, "float_mean_mm"),
         metric(c1, "float_mean_mm"), metric(c2, "float_mean_mm"),
         metric(c1, "penetration_max_mm"), metric(c0, "joint_vel_jump_max_deg_s"),
         metric(c1, "joint_vel_jump_max_deg_s"), metric(c2, "joint_vel_jump_max_deg_s"));
  // on the clip: the planted feet stop skating and come down onto the floor
  CT_CHECK(metric(c1, "skate_mean_mm") <= 0.5 * metric(c1, "coach_skate_mean_mm"));
  CT_CHECK(metric(c1, "skate_mean_mm") < metric(c0, "skate_mean_mm"));
  CT_CHECK(metric(c1, "float_mean_mm") < metric(c0, "float_mean_mm"));
  CT_CHECK(metric(c2, "float_mean_mm") < 0.5 * metric(c0, "float_mean_mm"));
  CT_CHECK(metric(c1, "penetration_max_mm") <= 1.0);
  CT_CHECK(metric(c2, "penetration_max_mm") <= 1.0);
end:
  cJSON_Delete(b0);
  cJSON_Delete(b1);
  cJSON_Delete(c0);
  cJSON_Delete(c1);
  cJSON_Delete(c2);
}

int main(void) {
  mjModel* m = walker();
  CT_CHECK(m != NULL);
  if (m) {
    test_plan(m);
    test_root(m);
    test_ground(m);
    mj_deleteModel(m);
  }
  test_config();
  test_runs();
  return ct_test_finish("test_plant");
}
