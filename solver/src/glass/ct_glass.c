// ct_glass.c: the glass-holding arm of paper section 3.3 (docs/glass.md).
#define _POSIX_C_SOURCE 200809L
#include "ct/glass/ct_glass.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ct/kin/ct_model.h"

#define CT_PI 3.14159265358979323846
#define DEG (CT_PI / 180.0)

const char* const ct_glass_joint_names[CT_GLASS_NJOINT] = {
    "shoulder_flex", "shoulder_abd", "shoulder_rot", "elbow",
    "pronation",     "wrist_flex",   "wrist_dev"};

const char* const ct_glass_mode_names[] = {"coach", "corrected", NULL};

// ---------------------------------------------------------------- the model

ct_glass_arm_def ct_default_glass_arm_def(void) {
  ct_glass_arm_def d;
  d.upper_arm = 0.30;
  d.forearm = 0.26;
  d.hand = 0.08;
  d.glass_radius = 0.035;
  d.glass_height = 0.12;
  return d;
}

static int positive(double x) { return isfinite(x) && x > 0; }

ct_status ct_glass_xml(const ct_glass_arm_def* def, char* buf, int buf_sz) {
  int n;
  if (!def || !buf || buf_sz < 1) return CT_ERR_ARG;
  if (!positive(def->upper_arm) || !positive(def->forearm) || !positive(def->hand) ||
      !positive(def->glass_radius) || !positive(def->glass_height))
    return CT_ERR_RANGE;
  // kinematic model only: no contacts, the geoms give the inertias MuJoCo needs to compile
  n = snprintf(
      buf, (size_t)buf_sz,
      "<mujoco model=\"glass_arm\">\n"
      "  <compiler angle=\"radian\"/>\n"
      "  <default><geom contype=\"0\" conaffinity=\"0\" density=\"1000\"/>"
      "<joint type=\"hinge\" limited=\"false\"/></default>\n"
      "  <worldbody>\n"
      "    <body name=\"upper_arm\" pos=\"0 0 1.4\">\n"
      "      <joint name=\"shoulder_flex\" axis=\"0 1 0\"/>\n"
      "      <joint name=\"shoulder_abd\" axis=\"1 0 0\"/>\n"
      "      <joint name=\"shoulder_rot\" axis=\"0 0 1\"/>\n"
      "      <geom type=\"capsule\" fromto=\"0 0 0 0 0 %.9g\" size=\"0.04\"/>\n"
      "      <body name=\"forearm\" pos=\"0 0 %.9g\">\n"
      "        <joint name=\"elbow\" axis=\"0 1 0\"/>\n"
      "        <joint name=\"pronation\" axis=\"1 0 0\"/>\n"
      "        <geom type=\"capsule\" fromto=\"0 0 0 %.9g 0 0\" size=\"0.035\"/>\n"
      "        <body name=\"hand\" pos=\"%.9g 0 0\">\n"
      "          <joint name=\"wrist_flex\" axis=\"0 1 0\"/>\n"
      "          <joint name=\"wrist_dev\" axis=\"0 0 1\"/>\n"
      "          <geom type=\"box\" pos=\"%.9g 0 0\" size=\"%.9g 0.012 0.04\"/>\n"
      "          <body name=\"glass\" pos=\"%.9g 0 0\">\n"
      "            <geom type=\"cylinder\" size=\"%.9g %.9g\" density=\"300\" rgba=\"0.6 0.8 1 0.5\"/>\n"
      "            <site name=\"glass\" pos=\"0 0 0\" size=\"0.01\"/>\n"
      "          </body>\n"
      "        </body>\n"
      "      </body>\n"
      "    </body>\n"
      "  </worldbody>\n"
      "</mujoco>\n",
      -def->upper_arm, -def->upper_arm, def->forearm, def->forearm, 0.5 * def->hand,
      0.5 * def->hand, def->hand + def->glass_radius, def->glass_radius,
      0.5 * def->glass_height);
  return (n < 0 || n >= buf_sz) ? CT_ERR_SIZE : CT_OK;
}

mjModel* ct_glass_load(const ct_glass_arm_def* def, char* err, int err_sz) {
  char xml[4096];
  ct_status s = ct_glass_xml(def, xml, (int)sizeof(xml));
  if (s != CT_OK) {
    snprintf(err, (size_t)err_sz, "glass arm: %s", ct_strerror(s));
    return NULL;
  }
  return ct_model_from_string(xml, err, err_sz);
}

ct_status ct_glass_map_init(ct_glass_map* map, const mjModel* m, char* err, int err_sz) {
  if (!map || !m) return CT_ERR_ARG;
  map->site = mj_name2id(m, mjOBJ_SITE, "glass");
  map->hand_body = mj_name2id(m, mjOBJ_BODY, "hand");
  if (map->site < 0 || map->hand_body < 0) {
    snprintf(err, (size_t)err_sz, "model has no %s", map->site < 0 ? "site 'glass'" : "body 'hand'");
    return CT_ERR_MODEL;
  }
  for (int j = 0; j < CT_GLASS_NJOINT; j++) {
    int id = mj_name2id(m, mjOBJ_JOINT, ct_glass_joint_names[j]);
    if (id < 0 || m->jnt_type[id] != mjJNT_HINGE) {
      snprintf(err, (size_t)err_sz, "model has no hinge '%s'", ct_glass_joint_names[j]);
      return CT_ERR_MODEL;
    }
    map->qadr[j] = m->jnt_qposadr[id];
  }
  if (ct_chain_from_joints(&map->chain, m, ct_glass_joint_names, CT_GLASS_NJOINT, err,
                           err_sz) != CT_OK)
    return CT_ERR_MODEL;
  return CT_OK;
}

// ---------------------------------------------------------------- the tilt measures

void ctu_glass_angles(double alpha[2], const double n[3]) {
  alpha[0] = atan2(-n[1], n[2]);
  alpha[1] = atan2(n[0], n[2]);
}

void ctu_glass_angles_grad(double grad[6], const double n[3]) {
  // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
  double s1 = n[1] * n[1] + n[2] * n[2], s2 = n[0] * n[0] + n[2] * n[2];
  grad[0] = 0;
  grad[1] = -n[2] / s1;
  grad[2] = n[1] / s1;
  grad[3] = n[2] / s2;
  grad[4] = 0;
  grad[5] = -n[0] / s2;
}

void ct_glass_axis(const mjData* d, int site, double n[3]) {
  const mjtNum* R = d->site_xmat + 9 * site;
  n[0] = R[2];
  n[1] = R[5];
  n[2] = R[8];
}

static void glass_tilt_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                          mjtNum* jac_full, mjtNum* scratch) {
  const ct_glass_tilt* gt = (const ct_glass_tilt*)ctx;
  double n[3], alpha[2], grad[6];
  ct_glass_axis(d, gt->site, n);
  ctu_glass_angles(alpha, n);
  *value = alpha[gt->angle];
  if (!jac_full) return;
  // rotational Jacobian of the site (3 x nv), then dn = omega x n per dof
  mj_jacSite(m, d, NULL, scratch, gt->site);
  ctu_glass_angles_grad(grad, n);
  {
    const double* g = grad + 3 * gt->angle;
    int nv = m->nv;
    for (int v = 0; v < nv; v++) {
      double w0 = scratch[v], w1 = scratch[nv + v], w2 = scratch[2 * nv + v];
      double dn0 = w1 * n[2] - w2 * n[1];
      double dn1 = w2 * n[0] - w0 * n[2];
      double dn2 = w0 * n[1] - w1 * n[0];
      jac_full[v] = g[0] * dn0 + g[1] * dn1 + g[2] * dn2;
    }
  }
}

ct_measure ct_measure_glass_tilt(const ct_glass_tilt* gt) {
  ct_measure me;
  me.fn = glass_tilt_fn;
  me.ctx = gt;
  return me;
}

// ---------------------------------------------------------------- the coach

ct_glass_coach_def ct_default_glass_coach_def(void) {
  ct_glass_coach_def d;
  d.period = 4.0;
  d.scale = 1.0;
  return d;
}

// amplitudes (deg) and phases (rad) of harmonics 1..3 per joint: a reach, a turn of the
// forearm and a wave of the wrist superposed, all in one period
static const double coach_amp_deg[CT_GLASS_NJOINT][3] = {
    {30, 10, 0}, {12, 0, 5}, {35, 10, 0}, {40, 0, 10}, {12, 6, 0}, {20, 0, 8}, {30, 10, 0}};
static const double coach_phase[CT_GLASS_NJOINT][3] = {
    {0.0, 1.0, 0}, {0.5, 0, 2.0}, {1.2, 0.3, 0}, {3.4, 0, 1.5},
    {2.0, 0.7, 0}, {0.9, 0, 0.2}, {1.7, 2.5, 0}};

static ct_status glass_coach_sample(const ct_coach* coach, double t, mjtNum* qpos) {
  const ct_glass_coach* gc = (const ct_glass_coach*)coach->ctx;
  double w = 2 * CT_PI / gc->def.period;
  for (int i = 0; i < gc->nq; i++) qpos[i] = 0;
  for (int j = 0; j < CT_GLASS_NJOINT; j++) {
    double q = 0;
    for (int k = 0; k < 3; k++)
      q += coach_amp_deg[j][k] * DEG *
           (sin(w * (k + 1) * t + coach_phase[j][k]) - sin(coach_phase[j][k]));
    qpos[gc->map.qadr[j]] = gc->def.scale * q;
  }
  return CT_OK;
}

ct_status ct_glass_coach_init(ct_glass_coach* gc, const ct_glass_coach_def* def,
                              const mjModel* m, char* err, int err_sz) {
  ct_status s;
  if (!gc || !def || !m) return CT_ERR_ARG;
  if (!(def->period > 0) || !isfinite(def->period) || !(def->scale >= 0) ||
      !isfinite(def->scale)) {
    snprintf(err, (size_t)err_sz, "glass coach: period must be > 0 and scale >= 0");
    return CT_ERR_RANGE;
  }
  if ((s = ct_glass_map_init(&gc->map, m, err, err_sz)) != CT_OK) return s;
  gc->def = *def;
  gc->nq = m->nq;
  gc->coach.name = "glass-arm";
  gc->coach.model = m;
  gc->coach.sample = glass_coach_sample;
  gc->coach.ctx = gc;
  gc->coach.duration = INFINITY;
  return CT_OK;
}

// ---------------------------------------------------------------- config

ct_glass_def ct_default_glass_def(void) {
  ct_glass_def d;
  memset(&d, 0, sizeof(d));
  d.duration = 8.0;
  d.fps = 100.0;
  d.band_deg = 5.0;
  d.thickness_deg = 3.0;
  d.tol_deg = 0.1;
  d.mode = CT_GLASS_MODE_CORRECTED;
  d.secondary = ct_default_secondary_def();
  d.correct = ct_default_correct_def();
  d.coach = ct_default_glass_coach_def();
  d.arm = ct_default_glass_arm_def();
  return d;
}

int ct_glass_read(ct_cfg* c, ct_cfg_obj* root, ct_glass_def* def) {
  ct_cfg_obj coach;
  int mode = (int)def->mode;
  ct_cfg_accept(root, "experiment");
  ct_cfg_accept(root, "name");
  ct_cfg_number(c, root, "duration", &def->duration, 1e-3, 3600);
  ct_cfg_number(c, root, "fps", &def->fps, 1, 10000);
  ct_cfg_number(c, root, "band_deg", &def->band_deg, 0, 45);
  ct_cfg_number(c, root, "thickness_deg", &def->thickness_deg, 0, 45);
  ct_cfg_number(c, root, "tol_deg", &def->tol_deg, 0, 10);
  ct_cfg_number(c, root, "gap_rate", &def->secondary.gap_rate, 0, 100);
  ct_cfg_choice(c, root, "mode", ct_glass_mode_names, &mode);
  def->mode = (ct_glass_mode)mode;
  ct_cfg_object(c, root, "coach", &coach);
  ct_cfg_number(c, &coach, "period", &def->coach.period, 0.1, 100);
  ct_cfg_number(c, &coach, "scale", &def->coach.scale, 0, 2);
  ct_cfg_finish(c, &coach);
  if (!c->failed && def->thickness_deg > def->band_deg)
    ct_cfg_error(c, "$.thickness_deg", "%g is larger than band_deg = %g", def->thickness_deg,
                 def->band_deg);
  if (!c->failed && llround(def->duration * def->fps) < 2)
    ct_cfg_error(c, "$.duration", "duration x fps gives %lld frames (need at least 2)",
                 (long long)llround(def->duration * def->fps));
  return !c->failed;
}

cJSON* ct_glass_config_json(const ct_glass_def* d) {
  cJSON* cfg = cJSON_CreateObject();
  cJSON *coach, *arm;
  cJSON_AddStringToObject(cfg, "experiment", "glass");
  cJSON_AddNumberToObject(cfg, "duration", d->duration);
  cJSON_AddNumberToObject(cfg, "fps", d->fps);
  cJSON_AddNumberToObject(cfg, "band_deg", d->band_deg);
  cJSON_AddNumberToObject(cfg, "thickness_deg", d->thickness_deg);
  cJSON_AddNumberToObject(cfg, "tol_deg", d->tol_deg);
  cJSON_AddNumberToObject(cfg, "gap_rate", d->secondary.gap_rate);
  cJSON_AddStringToObject(cfg, "mode", ct_glass_mode_names[d->mode]);
  coach = cJSON_AddObjectToObject(cfg, "coach");
  cJSON_AddNumberToObject(coach, "period", d->coach.period);
  cJSON_AddNumberToObject(coach, "scale", d->coach.scale);
  // fixed parameters, recorded so the result says what it ran with (not config keys)
  arm = cJSON_AddObjectToObject(cfg, "fixed");
  cJSON_AddNumberToObject(arm, "upper_arm_m", d->arm.upper_arm);
  cJSON_AddNumberToObject(arm, "forearm_m", d->arm.forearm);
  cJSON_AddNumberToObject(arm, "hand_m", d->arm.hand);
  cJSON_AddNumberToObject(arm, "gap_gain", d->secondary.gap_gain);
  cJSON_AddNumberToObject(arm, "sigma0", d->correct.pinv.sigma0);
  cJSON_AddNumberToObject(arm, "lambda_max", d->correct.pinv.lambda_max);
  cJSON_AddNumberToObject(arm, "eq_tol_rad", 1e-5);
  return cfg;
}

// ---------------------------------------------------------------- the run

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// running sums of the per-frame metrics
typedef struct {
  double tilt_sum, coach_tilt_sum, joint_sq, hand_sq;
  int joint_n;
} glass_acc;

static double frame_tilt(const mjData* d, int site, double alpha[2], double* axis_deg) {
  double n[3];
  ct_glass_axis(d, site, n);
  ctu_glass_angles(alpha, n);
  if (axis_deg) *axis_deg = acos(fmax(-1.0, fmin(1.0, n[2]))) / DEG;
  return fmax(fabs(alpha[0]), fabs(alpha[1])) / DEG;
}

static void frame_metrics(const ct_glass_def* def, const ct_glass_map* map, const mjData* coach,
                          const mjData* trainee, ct_glass_result* r, glass_acc* acc) {
  double at[2], ac[2], axis_deg, dp2 = 0;
  double tt = frame_tilt(trainee, map->site, at, &axis_deg);
  double tc = frame_tilt(coach, map->site, ac, NULL);
  int viol = 0;
  r->glass_tilt_max_deg = fmax(r->glass_tilt_max_deg, tt);
  r->coach_glass_tilt_max_deg = fmax(r->coach_glass_tilt_max_deg, tc);
  r->axis_tilt_max_deg = fmax(r->axis_tilt_max_deg, axis_deg);
  acc->tilt_sum += tt;
  acc->coach_tilt_sum += tc;
  for (int k = 0; k < 2; k++) {
    r->alpha_max_deg[k] = fmax(r->alpha_max_deg[k], fabs(at[k]) / DEG);
    r->coach_alpha_max_deg[k] = fmax(r->coach_alpha_max_deg[k], fabs(ac[k]) / DEG);
    if (!(fabs(at[k]) / DEG <= def->band_deg + def->tol_deg)) viol = 1;
  }
  r->band_violation_frames += viol;
  for (int j = 0; j < CT_GLASS_NJOINT; j++) {
    double e = (trainee->qpos[map->qadr[j]] - coach->qpos[map->qadr[j]]) / DEG;
    acc->joint_sq += e * e;
    acc->joint_n++;
    r->joint_max_deg = fmax(r->joint_max_deg, fabs(e));
  }
  for (int i = 0; i < 3; i++) {
    double e = trainee->xpos[3 * map->hand_body + i] - coach->xpos[3 * map->hand_body + i];
    dp2 += e * e;
  }
  acc->hand_sq += dp2;
  r->hand_position_max_mm = fmax(r->hand_position_max_mm, 1e3 * sqrt(dp2));
}

static int mujoco_warnings(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; i++) n += d->warning[i].number;
  return n;
}

ct_status ct_glass_run(const ct_glass_def* def, ct_glass_result* r, char* err, int err_sz) {
  ct_status s = CT_OK;
  mjModel* m = NULL;
  mjData *coach = NULL, *trainee = NULL;
  ct_glass_coach gc;
  ct_correct_ws ws;
  ct_glass_tilt tilt[2];
  ct_con rows[2];
  ct_correct_diag diag;
  glass_acc acc;
  mjtNum *q_prev = NULL, *gap = NULL, *inc = NULL, *qvel = NULL;
  double dt, t0, fsum[2] = {0, 0};
  int ndirect[2] = {0, 0}, nsteps = 0;
  int nframes;

  memset(&ws, 0, sizeof(ws));
  memset(&acc, 0, sizeof(acc));
  if (!def || !r) return CT_ERR_ARG;
  memset(r, 0, sizeof(*r));
  nframes = (int)llround(def->duration * def->fps);
  if (nframes < 2 || !(def->fps > 0)) {
    snprintf(err, (size_t)err_sz, "glass: duration x fps gives %d frames (need at least 2)",
             nframes);
    return CT_ERR_RANGE;
  }
  dt = 1.0 / def->fps;

  // the model, its coach, the two states and every buffer of the loop, once
  if (!(m = ct_glass_load(&def->arm, err, err_sz))) return CT_ERR_MODEL;
  if ((s = ct_glass_coach_init(&gc, &def->coach, m, err, err_sz)) != CT_OK) goto end;
  coach = mj_makeData(m);
  trainee = mj_makeData(m);
  q_prev = (mjtNum*)calloc((size_t)m->nq, sizeof(mjtNum));
  gap = (mjtNum*)calloc((size_t)m->nv, sizeof(mjtNum));
  inc = (mjtNum*)calloc((size_t)m->nv, sizeof(mjtNum));
  qvel = (mjtNum*)calloc((size_t)m->nv, sizeof(mjtNum));
  if (!coach || !trainee || !q_prev || !gap || !inc || !qvel) {
    snprintf(err, (size_t)err_sz, "glass: out of memory");
    s = CT_ERR_NOMEM;
    goto end;
  }
  if ((s = ct_correct_ws_init(&ws, m->nv)) != CT_OK) {
    snprintf(err, (size_t)err_sz, "glass: workspace: %s", ct_strerror(s));
    goto end;
  }

  // the two rows: alpha1 = 0 and alpha2 = 0 within the band (radians internally)
  for (int k = 0; k < 2; k++) {
    tilt[k].site = gc.map.site;
    tilt[k].angle = k;
    rows[k].kind = CT_CON_EQ;
    rows[k].ineq = ct_default_ineq_def();
    rows[k].eq = ct_default_eq_def();
    rows[k].eq.band = def->band_deg * DEG;
    rows[k].eq.thickness = def->thickness_deg * DEG;
    rows[k].measure = ct_measure_glass_tilt(&tilt[k]);
    if (ct_eq_check(&rows[k].eq) != CT_OK) {
      snprintf(err, (size_t)err_sz, "glass: band %g deg and thickness %g deg are invalid",
               def->band_deg, def->thickness_deg);
      s = CT_ERR_RANGE;
      goto end;
    }
  }

  // frame 0: the trainee starts on the coach
  if ((s = ct_coach_sample(&gc.coach, 0.0, coach->qpos)) != CT_OK) goto end;
  mju_copy(trainee->qpos, coach->qpos, m->nq);
  ct_kin_forward(m, coach);
  ct_kin_forward(m, trainee);
  frame_metrics(def, &gc.map, coach, trainee, r, &acc);

  // frames k / fps, one correction step of 1/fps each (fixed step)
  t0 = now_s();
  for (int k = 1; k < nframes; k++) {
    double tk = (double)k / def->fps;
    mju_copy(q_prev, coach->qpos, m->nq);
    if ((s = ct_coach_sample(&gc.coach, tk, coach->qpos)) != CT_OK) goto end;
    ct_kin_forward(m, coach);
    if (def->mode == CT_GLASS_MODE_COACH) {
      mju_copy(trainee->qpos, coach->qpos, m->nq);
      for (int i = 0; i < 2; i++) ndirect[i]++;
    } else {
      ct_status cs;
      // dz = saturated gap to the coach at the previous time + the coach's increment
      ct_qpos_diff(m, gap, trainee->qpos, q_prev);
      ct_qpos_diff(m, inc, q_prev, coach->qpos);
      ct_secondary_task(&def->secondary, qvel, gap, inc, m->nv, dt);
      cs = ct_correct_chain(&ws, &def->correct, m, coach, trainee, &gc.map.chain, rows, 2, NULL,
                            qvel, &diag);
      if (cs == CT_ERR_NUMERIC) {
        r->numeric_errors++;
      } else if (cs != CT_OK) {
        snprintf(err, (size_t)err_sz, "glass: frame %d (t = %.3f s): %s", k, tk,
                 ct_strerror(cs));
        s = cs;
        goto end;
      }
      for (int i = 0; i < 2; i++) {
        double f = cs == CT_OK ? diag.f[i] : 0;
        fsum[i] += f;
        ndirect[i] += f == 0;
        if (nsteps == 0 || f < r->f_min[i]) r->f_min[i] = f;
        if (nsteps == 0 || f > r->f_max[i]) r->f_max[i] = f;
      }
      ct_qpos_integrate(m, trainee->qpos, qvel);
    }
    nsteps++;
    ct_kin_forward(m, trainee);
    frame_metrics(def, &gc.map, coach, trainee, r, &acc);
  }
  r->us_per_frame = 1e6 * (now_s() - t0) / (nframes - 1);

  // totals
  r->frames = nframes;
  r->glass_tilt_mean_deg = acc.tilt_sum / nframes;
  r->coach_glass_tilt_mean_deg = acc.coach_tilt_sum / nframes;
  r->joint_rms_deg = sqrt(acc.joint_sq / acc.joint_n);
  r->hand_position_rms_mm = 1e3 * sqrt(acc.hand_sq / nframes);
  for (int i = 0; i < 2; i++) {
    r->direct_fraction[i] = (double)ndirect[i] / nsteps;
    r->f_mean[i] = fsum[i] / nsteps;
  }
  r->mujoco_warnings = mujoco_warnings(coach) + mujoco_warnings(trainee);

end:
  ct_correct_ws_free(&ws);
  free(q_prev);
  free(gap);
  free(inc);
  free(qvel);
  if (coach) mj_deleteData(coach);
  if (trainee) mj_deleteData(trainee);
  if (m) mj_deleteModel(m);
  return s;
}

cJSON* ct_glass_metrics_json(const ct_glass_result* r) {
  cJSON* o = cJSON_CreateObject();
  static const char* const row[2] = {"alpha1", "alpha2"};
  char name[64];
#define ADD(key, value) cJSON_AddNumberToObject(o, key, value)
  ADD("glass_tilt_max_deg", r->glass_tilt_max_deg);
  ADD("glass_tilt_mean_deg", r->glass_tilt_mean_deg);
  ADD("coach_glass_tilt_max_deg", r->coach_glass_tilt_max_deg);
  ADD("coach_glass_tilt_mean_deg", r->coach_glass_tilt_mean_deg);
  ADD("axis_tilt_max_deg", r->axis_tilt_max_deg);
  ADD("band_violation_frames", r->band_violation_frames);
  ADD("joint_rms_deg", r->joint_rms_deg);
  ADD("joint_max_deg", r->joint_max_deg);
  for (int i = 0; i < 2; i++) {
    snprintf(name, sizeof(name), "%s_max_deg", row[i]);
    ADD(name, r->alpha_max_deg[i]);
    snprintf(name, sizeof(name), "coach_%s_max_deg", row[i]);
    ADD(name, r->coach_alpha_max_deg[i]);
    snprintf(name, sizeof(name), "direct_fraction_%s", row[i]);
    ADD(name, r->direct_fraction[i]);
    snprintf(name, sizeof(name), "f_mean_%s", row[i]);
    ADD(name, r->f_mean[i]);
  }
  ADD("hand_position_rms_mm", r->hand_position_rms_mm);
  ADD("hand_position_max_mm", r->hand_position_max_mm);
  ADD("numeric_errors", r->numeric_errors);
  ADD("mujoco_warnings", r->mujoco_warnings);
  ADD("frames", r->frames);
  ADD("us_per_frame", r->us_per_frame);
#undef ADD
  return o;
}
