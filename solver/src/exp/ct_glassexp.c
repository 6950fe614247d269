// ct_glassexp.c: the glass experiment of paper section 3.3: config, run, metrics
// (ct_glassexp.h, docs/glass.md).
#include "ct/exp/ct_glassexp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/kin/ct_kin.h"

#define DEG (mjPI / 180.0)

const char* const ct_glass_mode_names[] = {"coach", "corrected", NULL};
const char* const ct_glass_hand_names[] = {"none", "secondary", NULL};

// ---------------------------------------------------------------- config

#define GLASS_ROW_(...) CT_OPT_ROW(ct_glass_def, __VA_ARGS__)
const ct_opt ct_glass_options[] = {CT_GLASS_OPTIONS(GLASS_ROW_)};
const int ct_glass_noptions = CT_OPT_COUNT(ct_glass_options);
const ct_opt ct_glass_coach_options[] = {CT_GLASS_COACH_OPTIONS(GLASS_ROW_)};
const int ct_glass_coach_noptions = CT_OPT_COUNT(ct_glass_coach_options);
#undef GLASS_ROW_

ct_glass_def ct_default_glass_def(void) {
  ct_glass_def d;
  memset(&d, 0, sizeof(d));
  d.secondary = ctu_default_secondary_def();
  d.correct = ct_default_correct_def();
  d.coach = ct_default_glass_coach_def();
  d.arm = ct_default_glass_arm_def();
  ct_opt_defaults(ct_glass_options, ct_glass_noptions, &d);
  return d;
}

int ct_glass_read(ct_cfg* c, ct_cfg_obj* root, ct_glass_def* def) {
  ct_cfg_obj coach;
  ct_cfg_accept(root, "experiment");
  ct_cfg_accept(root, "name");
  ct_opt_read(c, root, ct_glass_options, ct_glass_noptions, def);
  ct_cfg_object(c, root, "coach", &coach);
  ct_opt_read(c, &coach, ct_glass_coach_options, ct_glass_coach_noptions, def);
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
  ct_opt_write(cfg, ct_glass_options, ct_glass_noptions, d);
  coach = cJSON_AddObjectToObject(cfg, "coach");
  ct_opt_write(coach, ct_glass_coach_options, ct_glass_coach_noptions, d);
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

// running sums of the per-frame metrics
typedef struct {
  double tilt_sum, coach_tilt_sum, joint_sq, hand_sq;
  int joint_n;
} glass_acc;

// everything a run holds: the model, its coach, the two states, the two rows and the loop's
// buffers (allocated once by run_open, freed by run_close; must not move: the coach and the
// rows point into it)
typedef struct {
  mjModel* m;
  mjData *coach, *trainee;
  ct_glass_coach gc;
  ct_correct_ws ws;
  ctu_pinv_ws hand_ws;                 // the wrist's 3 x nv pseudo-inverse (hand = secondary)
  mjtNum *hand_jac, *hand_dq;          // 3 x nv; nv
  mjtNum hand_prev[3];                 // the coach's wrist at the previous frame
  ct_glass_tilt tilt[2];
  ct_con rows[2];
  mjtNum *q_prev, *gap, *inc, *qvel;   // nq; nv; nv; nv
  glass_acc acc;
  double fsum[2];                      // sum of f_k over the steps
  int ndirect[2], nsteps;              // steps with f_k = 0; steps
} glass_run;

static double frame_tilt(const mjData* d, int site, double alpha[2], double* axis_deg) {
  double n[3];
  ct_glass_axis(d, site, n);
  ct_glass_angles(alpha, n);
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

// the model, its coach, the two states and every buffer of the loop, once
static ct_status run_open(glass_run* g, const ct_glass_def* def, char* err, int err_sz) {
  ct_status s;
  if (!(g->m = ct_glass_load(&def->arm, err, err_sz))) return CT_ERR_MODEL;
  if ((s = ct_glass_coach_init(&g->gc, &def->coach, g->m, err, err_sz)) != CT_OK) return s;
  g->coach = mj_makeData(g->m);
  g->trainee = mj_makeData(g->m);
  g->q_prev = (mjtNum*)calloc((size_t)g->m->nq, sizeof(mjtNum));
  g->gap = (mjtNum*)calloc((size_t)g->m->nv, sizeof(mjtNum));
  g->inc = (mjtNum*)calloc((size_t)g->m->nv, sizeof(mjtNum));
  g->qvel = (mjtNum*)calloc((size_t)g->m->nv, sizeof(mjtNum));
  g->hand_jac = (mjtNum*)calloc((size_t)(3 * g->m->nv), sizeof(mjtNum));
  g->hand_dq = (mjtNum*)calloc((size_t)g->m->nv, sizeof(mjtNum));
  if (!g->coach || !g->trainee || !g->q_prev || !g->gap || !g->inc || !g->qvel || !g->hand_jac ||
      !g->hand_dq) {
    snprintf(err, (size_t)err_sz, "glass: out of memory");
    return CT_ERR_NOMEM;
  }
  if ((s = ct_correct_ws_init(&g->ws, g->m->nv)) != CT_OK) {
    snprintf(err, (size_t)err_sz, "glass: workspace: %s", ct_strerror(s));
    return s;
  }
  if ((s = ctu_pinv_ws_init(&g->hand_ws, 3, g->m->nv)) != CT_OK) {
    snprintf(err, (size_t)err_sz, "glass: hand workspace: %s", ct_strerror(s));
    return s;
  }

  // the two rows: alpha1 = 0 and alpha2 = 0 within the band (radians internally)
  for (int k = 0; k < 2; k++) {
    ct_con* row = &g->rows[k];
    g->tilt[k].site = g->gc.map.site;
    g->tilt[k].angle = k;
    row->kind = CT_CON_EQ;
    row->ineq = ctu_default_ineq_def();
    row->eq = ctu_default_eq_def();
    row->eq.band = def->band_deg * DEG;
    row->eq.thickness = def->thickness_deg * DEG;
    row->measure = ct_measure_glass_tilt(&g->tilt[k]);
    if (ctu_eq_check(&row->eq) != CT_OK) {
      snprintf(err, (size_t)err_sz, "glass: band %g deg and thickness %g deg are invalid",
               def->band_deg, def->thickness_deg);
      return CT_ERR_RANGE;
    }
  }
  return CT_OK;
}

static void run_close(glass_run* g) {
  ct_correct_ws_free(&g->ws);
  ctu_pinv_ws_free(&g->hand_ws);
  free(g->hand_jac);
  free(g->hand_dq);
  free(g->q_prev);
  free(g->gap);
  free(g->inc);
  free(g->qvel);
  if (g->coach) mj_deleteData(g->coach);
  if (g->trainee) mj_deleteData(g->trainee);
  if (g->m) mj_deleteModel(g->m);
}

// hand = secondary: dz <- dz + Jw+ (dw - Jw dz) with dw = (wc(t_k) - wc(t_k-1)) + gain (wc(t_k-1)
// - w), Jw the wrist's translational Jacobian on the trainee (3 x nv), w the trainee's wrist
// (body `hand`'s origin) and wc the coach's: the joint motion closest to the paper's dz that
// moves the wrist as the coach's moves and closes `gain` of its gap, to first order (gain 1: the
// wrist goes onto the coach's). The tilt rows then correct this dz as they corrected the
// paper's, so they keep the priority (docs/glass.md).
static void hand_task(glass_run* g, const ct_glass_def* def) {
  const mjModel* m = g->m;
  int hb = g->gc.map.hand_body, nv = m->nv;
  mjtNum e[3];
  mj_jacBody(m, g->trainee, g->hand_jac, NULL, hb);
  for (int i = 0; i < 3; i++) {
    e[i] = g->coach->xpos[3 * hb + i] - g->hand_prev[i];
    e[i] += def->hand_gain * (g->hand_prev[i] - g->trainee->xpos[3 * hb + i]);
    e[i] -= mju_dot(g->hand_jac + i * nv, g->qvel, nv);
  }
  if (ctu_pinv_apply(&g->hand_ws, &def->correct.pinv, g->hand_dq, g->hand_jac, e, 3, nv, NULL) ==
      CT_OK)
    mju_addTo(g->qvel, g->hand_dq, nv);
}

// frame k (k >= 1, at t = k / fps): the coach's pose, then one correction step of 1/fps
// (fixed step) or, in coach mode, the coach itself; the frame's metrics
static ct_status run_frame(glass_run* g, const ct_glass_def* def, int k, ct_glass_result* r,
                           char* err, int err_sz) {
  const mjModel* m = g->m;
  double tk = (double)k / def->fps;
  ct_status s;
  mju_copy(g->q_prev, g->coach->qpos, m->nq);
  mju_copy3(g->hand_prev, g->coach->xpos + 3 * g->gc.map.hand_body);
  if ((s = ct_coach_sample(&g->gc.coach, tk, g->coach->qpos)) != CT_OK) return s;
  ct_kin_forward(m, g->coach);
  if (def->mode == CT_GLASS_MODE_COACH) {
    mju_copy(g->trainee->qpos, g->coach->qpos, m->nq);
    for (int i = 0; i < 2; i++) g->ndirect[i]++;
  } else {
    ct_correct_diag diag;
    ct_status cs;
    // dz = saturated gap to the coach at the previous time + the coach's increment
    ct_qpos_diff(m, g->gap, g->trainee->qpos, g->q_prev);
    ct_qpos_diff(m, g->inc, g->q_prev, g->coach->qpos);
    ctu_secondary_task(&def->secondary, g->qvel, g->gap, g->inc, m->nv, 1.0 / def->fps);
    if (def->hand == CT_GLASS_HAND_SECONDARY) hand_task(g, def);
    cs = ct_correct_chain(&g->ws, &def->correct, m, g->coach, g->trainee, &g->gc.map.chain,
                          g->rows, 2, NULL, g->qvel, &diag);
    if (cs == CT_ERR_NUMERIC) {
      r->numeric_errors++;
    } else if (cs != CT_OK) {
      snprintf(err, (size_t)err_sz, "glass: frame %d (t = %.3f s): %s", k, tk, ct_strerror(cs));
      return cs;
    }
    for (int i = 0; i < 2; i++) {
      double f = cs == CT_OK ? diag.f[i] : 0;
      g->fsum[i] += f;
      g->ndirect[i] += f == 0;
      if (g->nsteps == 0 || f < r->f_min[i]) r->f_min[i] = f;
      if (g->nsteps == 0 || f > r->f_max[i]) r->f_max[i] = f;
    }
    ct_qpos_integrate(m, g->trainee->qpos, g->qvel);
  }
  g->nsteps++;
  ct_kin_forward(m, g->trainee);
  frame_metrics(def, &g->gc.map, g->coach, g->trainee, r, &g->acc);
  return CT_OK;
}

// the means, fractions and warning counts of the finished run
static void run_totals(const glass_run* g, int nframes, ct_glass_result* r) {
  r->frames = nframes;
  r->glass_tilt_mean_deg = g->acc.tilt_sum / nframes;
  r->coach_glass_tilt_mean_deg = g->acc.coach_tilt_sum / nframes;
  r->joint_rms_deg = sqrt(g->acc.joint_sq / g->acc.joint_n);
  r->hand_position_rms_mm = 1e3 * sqrt(g->acc.hand_sq / nframes);
  for (int i = 0; i < 2; i++) {
    r->direct_fraction[i] = (double)g->ndirect[i] / g->nsteps;
    r->f_mean[i] = g->fsum[i] / g->nsteps;
  }
  r->mujoco_warnings = mujoco_warnings(g->coach) + mujoco_warnings(g->trainee);
}

ct_status ct_glass_run(const ct_glass_def* def, ct_glass_result* r, char* err, int err_sz) {
  ct_status s;
  glass_run g;
  double t0;
  int nframes;

  memset(&g, 0, sizeof(g));
  if (!def || !r) return CT_ERR_ARG;
  memset(r, 0, sizeof(*r));
  nframes = (int)llround(def->duration * def->fps);
  if (nframes < 2 || !(def->fps > 0)) {
    snprintf(err, (size_t)err_sz, "glass: duration x fps gives %d frames (need at least 2)",
             nframes);
    return CT_ERR_RANGE;
  }
  if ((s = run_open(&g, def, err, err_sz)) != CT_OK) goto end;

  // frame 0: the trainee starts on the coach
  if ((s = ct_coach_sample(&g.gc.coach, 0.0, g.coach->qpos)) != CT_OK) goto end;
  mju_copy(g.trainee->qpos, g.coach->qpos, g.m->nq);
  ct_kin_forward(g.m, g.coach);
  ct_kin_forward(g.m, g.trainee);
  frame_metrics(def, &g.gc.map, g.coach, g.trainee, r, &g.acc);

  // frames k / fps, one correction step of 1/fps each (fixed step)
  t0 = ct_clock_s();
  for (int k = 1; k < nframes; k++)
    if ((s = run_frame(&g, def, k, r, err, err_sz)) != CT_OK) goto end;
  r->us_per_frame = 1e6 * (ct_clock_s() - t0) / (nframes - 1);
  run_totals(&g, nframes, r);

end:
  run_close(&g);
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

// ---------------------------------------------------------------- the model text (provenance)
ct_status ct_glass_model_text(const ct_glass_def* def, char** text, size_t* len, char* err,
                              int err_sz) {
  const int cap = 4096;  // the buffer ct_glass_load compiles from
  ct_status s;
  *len = 0;
  if (!(*text = (char*)malloc((size_t)cap))) {
    snprintf(err, (size_t)err_sz, "glass: out of memory for the model text");
    return CT_ERR_NOMEM;
  }
  if ((s = ct_glass_xml(&def->arm, *text, cap)) != CT_OK) {
    free(*text);
    *text = NULL;
    snprintf(err, (size_t)err_sz, "glass: the arm's MJCF cannot be generated (%s)",
             ct_strerror(s));
    return s;
  }
  *len = strlen(*text);
  return CT_OK;
}
