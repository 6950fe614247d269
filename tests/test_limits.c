// test_limits.c: joint limits as constraints (docs/walking.md): the joint measure
// (ct_constraint.h), the config keys of correction.joint_limits, and the walking runs where
// the motion-capture coach drives the walker's leg joints far outside their ranges.
#include <math.h>
#include <string.h>

#include "ct/exp/ct_walkexp.h"
#include "ct_test.h"
#include "ct_test_walk.h"

#define PI 3.14159265358979323846

// the joint measure: qpos of the joint, Jacobian row its unit dof vector, NaN for a free joint
static void test_measure(void) {
  char err[512];
  ct_walker_def wd = ct_default_walker_def();
  mjModel* m = ct_walker_load(&wd, err, (int)sizeof(err));
  mjData* d;
  CT_CHECK(m != NULL);
  if (!m) return;
  d = mj_makeData(m);
  CT_CHECK(m->nv > 0 && m->nv <= 64);
  {
    mjtNum jac[64], scratch[3 * 64], qv[64];
    const char* names[3] = {"r_knee", "l_ankle_flex", "r_toe"};
    for (int i = 0; i < 3; i++) {
      ct_joint_coord jc;
      ct_measure me;
      double value = 0, v1 = 0;
      int adr, dof;
      jc.joint = mj_name2id(m, mjOBJ_JOINT, names[i]);
      CT_CHECK(jc.joint >= 0);
      adr = m->jnt_qposadr[jc.joint];
      dof = m->jnt_dofadr[jc.joint];
      d->qpos[adr] = 0.3 + 0.1 * i;
      ct_kin_forward(m, d);
      me = ct_measure_joint(&jc);
      CT_CHECK(me.ctx == &jc && me.fn != NULL);
      for (int k = 0; k < m->nv; k++) jac[k] = 7;
      me.fn(me.ctx, m, d, &value, jac, scratch);
      CT_CHECK(value == 0.3 + 0.1 * i);
      for (int k = 0; k < m->nv; k++) CT_CHECK(jac[k] == (k == dof ? 1.0 : 0.0));
      // the Jacobian is the derivative: integrate a small velocity on every dof
      {
        double dot = 0;
        for (int k = 0; k < m->nv; k++) qv[k] = 1e-3 * (1 + k % 5);
        for (int k = 0; k < m->nv; k++) dot += jac[k] * qv[k];
        ct_qpos_integrate(m, d->qpos, qv);
        ct_kin_forward(m, d);
        me.fn(me.ctx, m, d, &v1, NULL, scratch);
        CT_CHECK_NEAR(v1 - value, dot, 1e-12);
      }
    }
    {
      // the root is a free joint: no single coordinate
      ct_joint_coord jc;
      ct_measure me;
      double value = 0;
      jc.joint = 0;
      CT_CHECK(m->jnt_type[0] == mjJNT_FREE);
      me = ct_measure_joint(&jc);
      me.fn(me.ctx, m, d, &value, jac, scratch);
      CT_CHECK(isnan(value));
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

static void test_config(void) {
  ct_walkexp_def def;
  char err[1024];
  cJSON *eff, *corr;
  // defaults: off, 5 deg
  CT_CHECK(ct_test_walk_read("{}", &def, err, (int)sizeof(err)));
  CT_CHECK(def.walk.joint_limits == 0);
  CT_CHECK_NEAR(def.walk.limit_zone, 5 * PI / 180, 1e-15);
  eff = ct_walkexp_config_json(&def);
  corr = cJSON_GetObjectItem(eff, "correction");
  CT_CHECK(cJSON_IsFalse(cJSON_GetObjectItem(corr, "joint_limits")));
  CT_CHECK_NEAR(cJSON_GetObjectItem(corr, "limit_zone_deg")->valuedouble, 5, 1e-12);
  cJSON_Delete(eff);
  // set, and recorded in the effective config
  CT_CHECK(ct_test_walk_read("{\"correction\": {\"joint_limits\": true, \"limit_zone_deg\": 10}}",
                             &def, err, (int)sizeof(err)));
  CT_CHECK(def.walk.joint_limits == 1);
  CT_CHECK_NEAR(def.walk.limit_zone, 10 * PI / 180, 1e-15);
  eff = ct_walkexp_config_json(&def);
  corr = cJSON_GetObjectItem(eff, "correction");
  CT_CHECK(cJSON_IsTrue(cJSON_GetObjectItem(corr, "joint_limits")));
  CT_CHECK_NEAR(cJSON_GetObjectItem(corr, "limit_zone_deg")->valuedouble, 10, 1e-12);
  cJSON_Delete(eff);
  // wrong type and out of range name the key
  CT_CHECK(
      !ct_test_walk_read("{\"correction\": {\"joint_limits\": 1}}", &def, err, (int)sizeof(err)));
  CT_CHECK(strstr(err, "$.correction.joint_limits") != NULL);
  CT_CHECK(!ct_test_walk_read("{\"correction\": {\"limit_zone_deg\": 50}}", &def, err,
                              (int)sizeof(err)));
  CT_CHECK(strstr(err, "$.correction.limit_zone_deg") != NULL);
  // the engine's own check
  {
    ct_walk_def wd = ct_default_walk_def();
    ct_walk w;
    ct_walker_def wk = ct_default_walker_def();
    mjModel* m = ct_walker_load(&wk, err, (int)sizeof(err));
    ct_coach dummy;
    memset(&dummy, 0, sizeof(dummy));
    wd.limit_tol = -1;
    CT_CHECK(m && ct_walk_init(&w, &wd, m, &dummy, err, (int)sizeof(err)) == CT_ERR_RANGE);
    if (m) mj_deleteModel(m);
  }
}

// the largest excursion of a leg joint of the trainee beyond its range over frames t > 0
typedef struct excursion_ {
  double max_rad;
} excursion;

static void on_frame(void* user, const mjModel* m, const mjData* coach, const mjData* trainee,
                     const ct_walk_frame* fr) {
  excursion* ex = (excursion*)user;
  (void)coach;
  if (fr->t <= 0) return;  // the first frame is the strict loop's start (docs/walking.md)
  for (int j = 0; j < m->njnt; j++) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    double q, lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    if (!m->jnt_limited[j] || !name || (name[0] != 'r' && name[0] != 'l') || name[1] != '_')
      continue;
    if (strstr(name, "shoulder") || strstr(name, "elbow")) continue;  // the arms follow dz
    q = trainee->qpos[m->jnt_qposadr[j]];
    if (q < lo - ex->max_rad) ex->max_rad = lo - q;
    if (q > hi + ex->max_rad) ex->max_rad = q - hi;
  }
}

static double metric(const cJSON* mt, const char* key) {
  const cJSON* it = cJSON_GetObjectItem(mt, key);
  return it ? it->valuedouble : NAN;
}

// one run of the walk experiment; the metrics (caller deletes), NULL on failure
static cJSON* run(ct_walkexp_def* def, excursion* ex, cJSON** diag) {
  char err[1024];
  cJSON* mt = NULL;
  ex->max_rad = 0;
  if (ct_walkexp_run(def, NULL, 1, on_frame, ex, &mt, diag, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "run: %s\n", err);
    return NULL;
  }
  return mt;
}

// the motion-capture coach on legs 5 % longer: 135 of 800 (frame, joint) pairs out of range
// without the limits, 14 with them (the upper body's, never corrected), the four points on
// the floor in both
static void test_bvh(void) {
  ct_walkexp_def def = ct_default_walkexp_def();
  excursion ex_off, ex_on;
  cJSON *off, *on, *d_off = NULL, *d_on = NULL;
  def.duration = 8.0;
  def.source = CT_COACH_BVH;
  def.walker.leg_scale = 1.05;
  def.walk.mode = CT_WALK_DISSYMMETRIC;
  off = run(&def, &ex_off, &d_off);
  def.walk.joint_limits = 1;
  on = run(&def, &ex_on, &d_on);
  CT_CHECK(off && on);
  if (off && on) {
    double v_off = metric(off, "joint_limit_violations"), v_on = metric(on, "joint_limit_violations");
    printf("bvh: violations %g -> %g, points pen %g -> %g mm, joint RMS %g -> %g deg, "
           "excursion %g -> %g deg, shortenings %g -> %g, unresolved %g -> %g, limit rows %g\n",
           v_off, v_on, metric(off, "points_penetration_max_mm"),
           metric(on, "points_penetration_max_mm"), metric(off, "joint_rms_deg"),
           metric(on, "joint_rms_deg"), ex_off.max_rad * 180 / PI, ex_on.max_rad * 180 / PI,
           metric(off, "step_shortenings"), metric(on, "step_shortenings"),
           metric(off, "unresolved_steps"), metric(on, "unresolved_steps"),
           metric(d_on, "limit_rows"));
    CT_CHECK(v_off > 100);
    // the count includes the upper body, retargeted from the clip and never corrected (14
    // (frame, joint) pairs of the CMU clip's arms and trunk beyond the walker's ranges, the
    // same with and without limits); the legs' own violations are the excursion's below
    CT_CHECK(v_on < 0.15 * v_off);
    CT_CHECK(ex_off.max_rad > 10 * PI / 180);
    // what remains lies within the verification's tolerance
    CT_CHECK(ex_on.max_rad <= def.walk.limit_tol * (1 + 1e-6));
    CT_CHECK(metric(on, "points_penetration_max_mm") < 0.2);
    CT_CHECK(metric(on, "unresolved_steps") <= 5);
    CT_CHECK(metric(d_off, "limit_rows") == 0 && metric(d_on, "limit_rows") > 0);
    CT_CHECK(metric(d_on, "numeric_errors") == 0);
  }
  cJSON_Delete(off);
  cJSON_Delete(on);
  cJSON_Delete(d_off);
  cJSON_Delete(d_on);
}

// the Boulic coach with doubled knee and ankle gains stays inside the ranges: the limit rows
// still act near the limits (the knee at full extension) without making the floor give way
static void test_boulic_gains(void) {
  ct_walkexp_def def = ct_default_walkexp_def();
  excursion ex_off, ex_on;
  cJSON *off, *on, *d_off = NULL, *d_on = NULL;
  def.duration = 3.0;
  def.walker.leg_scale = 1.05;
  def.boulic.knee_gain = def.gaitdata.knee_gain = 2;
  def.boulic.ankle_gain = def.gaitdata.ankle_gain = 2;
  off = run(&def, &ex_off, &d_off);
  def.walk.joint_limits = 1;
  on = run(&def, &ex_on, &d_on);
  CT_CHECK(off && on);
  if (off && on) {
    printf("boulic x2: violations %g -> %g, points pen %g -> %g mm, joint RMS %g -> %g deg, "
           "limit rows %g\n",
           metric(off, "joint_limit_violations"), metric(on, "joint_limit_violations"),
           metric(off, "points_penetration_max_mm"), metric(on, "points_penetration_max_mm"),
           metric(off, "joint_rms_deg"), metric(on, "joint_rms_deg"), metric(d_on, "limit_rows"));
    CT_CHECK(metric(on, "joint_limit_violations") <= metric(off, "joint_limit_violations"));
    CT_CHECK(ex_on.max_rad <= def.walk.limit_tol * (1 + 1e-6));
    CT_CHECK(metric(on, "points_penetration_max_mm") < 0.2);
    CT_CHECK(metric(d_on, "limit_rows") > 0);
  }
  cJSON_Delete(off);
  cJSON_Delete(on);
  cJSON_Delete(d_off);
  cJSON_Delete(d_on);
}

int main(void) {
  test_measure();
  test_config();
  test_bvh();
  test_boulic_gains();
  return ct_test_finish("test_limits");
}
