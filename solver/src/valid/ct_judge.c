// ct_judge.c: the validation of a walking run, per frame and across frames (ct_judge.h).
#include "ct/valid/ct_judge.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_hash.h"
#include "ct/base/ct_io.h"

#define DYN_ROW_(...) CT_OPT_ROW(ct_dyn_def, __VA_ARGS__)
const ct_opt ct_dyn_options[] = {CT_DYN_OPTIONS(DYN_ROW_)};
const int ct_dyn_noptions = CT_OPT_COUNT(ct_dyn_options);
#undef DYN_ROW_

ct_dyn_def ct_default_dyn_def(void) {
  ct_dyn_def d;
  memset(&d, 0, sizeof(d));
  ct_opt_defaults(ct_dyn_options, ct_dyn_noptions, &d);
  return d;
}

ct_status ct_judge_init(ct_judge* j, const mjModel* m, const ct_terrain* terrain,
                        const ct_dyn_def* def, double margin, double height, int n, double dt,
                        char* err, int err_sz) {
  ct_status s;
  memset(j, 0, sizeof(*j));
  j->def = *def;
  j->m = m;
  j->terrain = terrain;
  j->margin = margin;
  j->height = height;
  j->n = n;
  j->dt = dt;
  j->frames = (ct_walk_frame*)calloc((size_t)n, sizeof(*j->frames));
  if (!j->frames) {
    snprintf(err, (size_t)err_sz, "walk: out of memory for %d frames", n);
    return CT_ERR_NOMEM;
  }
  if (!def->enabled) return CT_OK;
  {
    ct_grf_def gd = ct_default_grf_def(def->contact_distance, def->mu);
    if ((s = ct_grf_init(&j->grf, m, &gd, err, err_sz)) != CT_OK) return s;
  }
  for (int b = 0; b < 2; b++) {
    if ((s = ct_invdyn_init(&j->id[b], m, n, dt, def->cutoff_hz, err, err_sz)) != CT_OK)
      return s;
    j->dyn[b] = (ct_dyn_frame*)calloc((size_t)n, sizeof(ct_dyn_frame));
    if (!j->dyn[b]) {
      snprintf(err, (size_t)err_sz, "dynamics: out of memory for %d frames", n);
      return CT_ERR_NOMEM;
    }
  }
  return CT_OK;
}

// leg joint angles of a state into a frame
static void leg_angles(const ct_walk* w, const mjData* d, int body, ct_walk_frame* fr) {
  for (int side = 0; side < 2; side++)
    for (int jn = 0; jn < CT_LEG_NJOINT; jn++)
      fr->q[body][side][jn] = d->qpos[w->map.leg_qadr[side][jn]];
}

void ct_judge_frame(ct_judge* j, int k, double t, const ct_walk* w) {
  ct_judge_frame_coach(j, k, t, w, w->coach_d);
}

void ct_judge_frame_coach(ct_judge* j, int k, double t, const ct_walk* w, mjData* coach) {
  ct_walk_frame* fr = &j->frames[k];
  fr->t = t;
  ct_walk_validate(j->m, w->trainee_d, &w->map, j->terrain, j->margin, CT_BODY_TRAINEE, fr);
  ct_walk_validate(j->m, coach, &w->map, j->terrain, j->margin, CT_BODY_COACH, fr);
  leg_angles(w, w->trainee_d, CT_BODY_TRAINEE, fr);
  leg_angles(w, coach, CT_BODY_COACH, fr);
  fr->limit_violations = ct_walk_limit_violations(j->m, w->trainee_d);
  for (int side = 0; side < 2; side++) {
    fr->f[side] = w->leg[side].f;
    fr->state[side] = w->leg[side].state;
    fr->active[side] = w->leg[side].active;
  }
  if (j->def.enabled) {
    ct_invdyn_set_pose(&j->id[CT_BODY_TRAINEE], k, w->trainee_d->qpos);
    // the forces: of the coach the trainee followed (root follow: a clip as it came floats
    // and cannot be judged in forces, docs/dynamics.md "The real clip")
    ct_invdyn_set_pose(&j->id[CT_BODY_COACH], k, w->coach_d->qpos);
  }
}

ct_status ct_judge_finish_body(ct_judge* j, int b, char* err, int err_sz) {
  ct_invdyn* id = &j->id[b];
  ct_status s;
  int before = j->grf.nfit_failed;
  if (!j->def.enabled) return CT_OK;
  if ((s = ct_invdyn_prepare(id)) != CT_OK) {
    snprintf(err, (size_t)err_sz, "dynamics: the %s's velocities: %s",
             b == CT_BODY_TRAINEE ? "trainee" : "coach", ct_strerror(s));
    return s;
  }
  // each body's fits start from no residual and warm-start from its own previous frame, so
  // that its forces are a function of its own series (ct_judge_body_key)
  memset(j->grf.r, 0, sizeof(j->grf.r));
  for (int k = 0; k < j->n; k++) {
    ct_dyn_frame* df = &j->dyn[b][k];
    const double* qacc = id->qacc + (size_t)k * id->nv;
    ct_invdyn_frame(id, k);
    ct_grf_fit(&j->grf, id->m, id->d, j->terrain, &df->grf);
    for (int side = 0; side < 2; side++)
      for (int jn = 0; jn < CT_LEG_NJOINT; jn++) {
        int dof = j->grf.leg_dof[side][jn];
        df->qacc[side][jn] = dof >= 0 ? qacc[dof] : 0.0;
      }
  }
  j->nfail[b] = j->grf.nfit_failed - before;
  j->body_done[b] = 1;
  j->done = j->body_done[0] && j->body_done[1];
  return CT_OK;
}

ct_status ct_judge_finish(ct_judge* j, char* err, int err_sz) {
  ct_status s = CT_OK;
  for (int b = 0; b < 2 && s == CT_OK; b++) s = ct_judge_finish_body(j, b, err, err_sz);
  return s;
}

uint64_t ct_judge_body_key(const ct_judge* j, int b) {
  const mjModel* m = j->m;
  const ct_invdyn* id = &j->id[b];
  uint64_t h = CT_HASH_INIT;
  h = ct_hash_bytes(h, &j->def, sizeof(j->def));
  h = ct_hash_bytes(h, &j->dt, sizeof(j->dt));
  h = ct_hash_bytes(h, &j->n, sizeof(j->n));
  if (id->qpos) h = ct_hash_bytes(h, id->qpos, (size_t)j->n * id->nq * sizeof(double));
  h = ct_hash_bytes(h, m->body_pos, (size_t)m->nbody * 3 * sizeof(double));
  h = ct_hash_bytes(h, m->body_quat, (size_t)m->nbody * 4 * sizeof(double));
  h = ct_hash_bytes(h, m->body_mass, (size_t)m->nbody * sizeof(double));
  h = ct_hash_bytes(h, m->body_ipos, (size_t)m->nbody * 3 * sizeof(double));
  h = ct_hash_bytes(h, m->body_inertia, (size_t)m->nbody * 3 * sizeof(double));
  h = ct_hash_bytes(h, m->geom_size, (size_t)m->ngeom * 3 * sizeof(double));
  h = ct_hash_bytes(h, m->geom_pos, (size_t)m->ngeom * 3 * sizeof(double));
  h = ct_hash_bytes(h, m->opt.gravity, 3 * sizeof(double));
  if (j->terrain && !ct_terrain_is_flat(j->terrain))
    h = ct_hash_bytes(h, j->terrain->data,
                      (size_t)j->terrain->nrow * (size_t)j->terrain->ncol * sizeof(float));
  return h;
}

void ct_judge_set_body(ct_judge* j, int b, const ct_dyn_frame* dyn, int nfail) {
  if (!j->def.enabled) return;
  if (dyn != j->dyn[b]) memcpy(j->dyn[b], dyn, (size_t)j->n * sizeof(ct_dyn_frame));
  j->nfail[b] = nfail;
  j->body_done[b] = 1;
  j->done = j->body_done[0] && j->body_done[1];
}

void ct_judge_metrics(const ct_judge* j, const ct_metrics_def* md, ct_walk_metrics* mt,
                      ct_walk_dynamics* dm) {
  ct_walk_metrics_compute(md, j->frames, j->n, j->dt, mt);
  memset(dm, 0, sizeof(*dm));
  if (j->done) {
    ct_dynmetrics_def dd;
    const ct_dyn_frame* const dyn[2] = {j->dyn[0], j->dyn[1]};
    dd.load_bw = j->def.load_bw;
    dd.skate_speed = j->def.skate_speed;
    dd.window = md->window;
    dd.contact_height = md->contact_height;
    ct_dynmetrics_compute(&dd, dyn, j->frames, j->n, j->dt, j->grf.weight, j->height,
                          j->nfail[0] + j->nfail[1], dm);
  }
}

// ---------------------------------------------------------------- dynamics.csv

static void put(char** p, const char* end, const char* fmt, double v) {
  int w = snprintf(*p, (size_t)(end - *p), fmt, v);
  if (w > 0 && *p + w < end) *p += w;
}

static void put_text(char** p, const char* end, const char* text) {
  size_t n = strlen(text);
  if (*p + n < end) {
    memcpy(*p, text, n + 1);
    *p += n;
  }
}

static void put_body(char** p, const char* end, const ct_dyn_frame* df) {
  const ct_grf_frame* g = &df->grf;
  for (int side = 0; side < 2; side++)
    for (int i = 0; i < 3; i++) put(p, end, ",%.4f", g->foot[side][i]);
  for (int i = 0; i < 6; i++) put(p, end, ",%.4f", g->residual[i]);
  if (g->cop_ok) {
    put(p, end, ",%.5f", g->cop[0]);
    put(p, end, ",%.5f", g->cop[1]);
    put(p, end, ",%.5f", g->cop_outside);
  } else {
    put_text(p, end, ",,,");
  }
  for (int side = 0; side < 2; side++)
    for (int gr = 0; gr < CT_GRF_NGROUP; gr++) put(p, end, ",%.4f", g->tau[side][gr]);
}

ct_status ct_judge_write_csv(const ct_judge* j, const char* path, char* err, int err_sz) {
  static const char* const cols[] = {
      "r_fx", "r_fy", "r_fz", "l_fx", "l_fy", "l_fz", "res_fx", "res_fy", "res_fz",
      "res_mx", "res_my", "res_mz", "cop_x", "cop_y", "cop_outside", "r_hip_tau",
      "r_knee_tau", "r_ankle_tau", "l_hip_tau", "l_knee_tau", "l_ankle_tau"};
  const int ncol = (int)(sizeof(cols) / sizeof(cols[0]));
  size_t cap = (size_t)(j->n + 2) * 2 * ncol * 16 + 4096;
  char *buf, *p, *end;
  ct_status s;
  if (!j->done) return CT_OK;
  if (!(buf = (char*)malloc(cap))) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", path);
    return CT_ERR_NOMEM;
  }
  p = buf;
  end = buf + cap;
  p += snprintf(p, (size_t)(end - p), "t");
  for (int b = 0; b < 2; b++)
    for (int c = 0; c < ncol; c++)
      p += snprintf(p, (size_t)(end - p), ",%s_%s", b == CT_BODY_TRAINEE ? "t" : "c", cols[c]);
  p += snprintf(p, (size_t)(end - p), "\n");
  for (int k = 0; k < j->n; k++) {
    put(&p, end, "%.6f", j->frames[k].t);
    put_body(&p, end, &j->dyn[CT_BODY_TRAINEE][k]);
    put_body(&p, end, &j->dyn[CT_BODY_COACH][k]);
    put_text(&p, end, "\n");
  }
  s = ct_write_atomic(path, buf, (size_t)(p - buf), err, err_sz);
  free(buf);
  return s;
}

void ct_judge_free(ct_judge* j) {
  free(j->frames);
  for (int b = 0; b < 2; b++) {
    ct_invdyn_free(&j->id[b]);
    free(j->dyn[b]);
  }
  ct_grf_free(&j->grf);
  memset(j, 0, sizeof(*j));
}
