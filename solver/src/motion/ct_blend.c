#include "ct/motion/ct_blend.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char* const ct_blend_kind_names[] = {"boulic", "gaitdata", NULL};

static void blend_err(char* err, int err_sz, const char* fmt, ...) {
  va_list ap;
  if (!err || err_sz <= 0) return;
  va_start(ap, fmt);
  vsnprintf(err, (size_t)err_sz, fmt, ap);
  va_end(ap);
}

ct_blend_def ct_default_blend_def(void) {
  ct_blend_def d;
  memset(&d, 0, sizeof(d));
  for (int i = 0; i < 2; i++) {
    d.src[i].kind = CT_BLEND_BOULIC;
    d.src[i].boulic = ct_default_boulic_def();
    d.src[i].gaitdata = ct_default_gaitdata_def();
  }
  d.src[0].boulic.speed = d.src[0].gaitdata.speed = 1.0;
  d.src[1].boulic.speed = d.src[1].gaitdata.speed = 1.8;
  d.t0 = 3.0;
  d.t1 = 5.0;
  return d;
}

ct_status ct_blend_check(const ct_blend_def* def, char* err, int err_sz) {
  // the fields a source's own check names at the start of its message (after "gaitdata: ")
  static const char* const keys[] = {"speed", "height", "leg_length", "g", "hip_gain",
                                     "knee_gain", "ankle_gain", "step_gain", "hip_blend", NULL};
  if (!def) {
    blend_err(err, err_sz, "blend: no definition");
    return CT_ERR_ARG;
  }
  if (!isfinite(def->t0) || def->t0 < 0) {
    blend_err(err, err_sz, "t0: %g s must be finite and >= 0", def->t0);
    return CT_ERR_RANGE;
  }
  if (!isfinite(def->t1) || !(def->t1 > def->t0)) {
    blend_err(err, err_sz, "t1: %g s must be finite and larger than t0 = %g s", def->t1,
              def->t0);
    return CT_ERR_RANGE;
  }
  for (int i = 0; i < 2; i++) {
    const ct_blend_source_def* s = &def->src[i];
    const char* name = i == 0 ? "a" : "b";
    const char* key = "source";
    char msg[512];
    ct_status st;
    if (s->kind == CT_BLEND_BOULIC)
      st = ct_boulic_check(&s->boulic, msg, (int)sizeof(msg));
    else if (s->kind == CT_BLEND_GAITDATA)
      st = ct_gaitdata_check(&s->gaitdata, msg, (int)sizeof(msg));
    else {
      blend_err(err, err_sz, "%s.source: unknown kind %d", name, (int)s->kind);
      return CT_ERR_RANGE;
    }
    if (st == CT_OK) continue;
    {
      const char* m = strncmp(msg, "gaitdata: ", 10) ? msg : msg + 10;
      size_t n = strspn(m, "abcdefghijklmnopqrstuvwxyz_");
      for (int k = 0; keys[k]; k++)
        if (strlen(keys[k]) == n && !strncmp(m, keys[k], n)) key = keys[k];
    }
    blend_err(err, err_sz, "%s.%s: %s", name, key, msg);
    return st;
  }
  return CT_OK;
}

ct_status ct_blend_init(ct_blend* b, const ct_blend_def* def, const ct_gaitdata_table* table,
                        char* err, int err_sz) {
  ct_status st;
  if (!b) return CT_ERR_ARG;
  if ((st = ct_blend_check(def, err, err_sz)) != CT_OK) return st;
  memset(b, 0, sizeof(*b));
  b->def = *def;
  for (int i = 0; i < 2; i++) {
    ct_blend_source* s = &b->src[i];
    char msg[512];
    s->kind = def->src[i].kind;
    if (s->kind == CT_BLEND_BOULIC) {
      if ((st = ct_boulic_init(&s->boulic, &def->src[i].boulic, msg, (int)sizeof(msg))) != CT_OK)
        goto fail;
      s->speed = s->boulic.def.speed;
      s->cycle = s->boulic.dc;
    } else {
      if (!table || !table->loaded) {
        blend_err(err, err_sz, "%s.source: gaitdata needs the loaded gait-data table",
                  i == 0 ? "a" : "b");
        return CT_ERR_ARG;
      }
      if ((st = ct_gaitdata_init(&s->gaitdata, table, &def->src[i].gaitdata, msg,
                                 (int)sizeof(msg))) != CT_OK)
        goto fail;
      s->speed = s->gaitdata.def.speed;
      s->cycle = s->gaitdata.cycle_duration;
    }
    if (!(s->cycle > 0) || !isfinite(s->cycle)) {
      blend_err(err, err_sz, "%s: cycle duration %g s is not positive", i == 0 ? "a" : "b",
                s->cycle);
      return CT_ERR_RANGE;
    }
    continue;
  fail:
    blend_err(err, err_sz, "%s: %s", i == 0 ? "a" : "b", msg);
    return st;
  }
  return CT_OK;
}

ct_status ct_blend_source_pose(const ct_blend_source* s, double tau, ct_gait_pose* out) {
  if (!s || !out) return CT_ERR_ARG;
  if (s->kind == CT_BLEND_BOULIC) return ct_boulic_pose(&s->boulic, tau, out);
  ct_gaitdata_pose(&s->gaitdata, tau, out);
  return CT_OK;
}

// ---------------------------------------------------------------- pure math

double ct_blend_weight(double t0, double t1, double t) {
  double s;
  if (t <= t0) return 0.0;
  if (t >= t1) return 1.0;
  s = (t - t0) / (t1 - t0);
  return s * s * (3.0 - 2.0 * s);
}

double ct_blend_weight_integral(double t0, double t1, double t) {
  double span = t1 - t0, s;
  if (t <= t0) return 0.0;
  if (t >= t1) return 0.5 * span + (t - t1);
  // int_0^s (3 u^2 - 2 u^3) du = s^3 - s^4 / 2
  s = (t - t0) / span;
  return span * s * s * s * (1.0 - 0.5 * s);
}

// ---------------------------------------------------------------- evaluation

void ct_blend_state(const ct_blend* b, double t, double* w, double* phi, double tau[2]) {
  double da = b->src[0].cycle, db = b->src[1].cycle;
  double W = ct_blend_weight_integral(b->def.t0, b->def.t1, t);
  // phi = int_0^t ((1 - w) / Dc_A + w / Dc_B) = t / Dc_A + (1 / Dc_B - 1 / Dc_A) W
  if (w) *w = ct_blend_weight(b->def.t0, b->def.t1, t);
  if (phi) *phi = t / da + (1.0 / db - 1.0 / da) * W;
  if (tau) {
    // written so that tau_A = t exactly while W = 0
    tau[0] = t + (da / db - 1.0) * W;
    tau[1] = t * (db / da) + (1.0 - db / da) * W;
  }
}

static double lerp(double a, double b, double w) { return (1.0 - w) * a + w * b; }

ct_status ct_blend_pose(const ct_blend* b, double t, ct_gait_pose* out) {
  ct_gait_pose pa, pb;
  double w, phi, tau[2], W, osc_a, osc_b;
  ct_status st;
  if (!b || !out || !isfinite(t) || t < 0) return CT_ERR_ARG;
  ct_blend_state(b, t, &w, &phi, tau);
  W = ct_blend_weight_integral(b->def.t0, b->def.t1, t);

  // both sources, each at its own phase-aligned time (always both: constant cost)
  if ((st = ct_blend_source_pose(&b->src[0], tau[0], &pa)) != CT_OK) return st;
  if ((st = ct_blend_source_pose(&b->src[1], tau[1], &pb)) != CT_OK) return st;

  // forward: V_A t + (V_B - V_A) W + (1 - w) osc_A + w osc_B with osc_X = x_X - V_X tau_X,
  // written from A's x so that it is exactly A's while w = W = 0
  osc_a = pa.pelvis_pos[0] - b->src[0].speed * tau[0];
  osc_b = pb.pelvis_pos[0] - b->src[1].speed * tau[1];
  out->pelvis_pos[0] = pa.pelvis_pos[0] + b->src[0].speed * (t - tau[0]) +
                       (b->src[1].speed - b->src[0].speed) * W + w * (osc_b - osc_a);

  // every other term linearly
  out->pelvis_pos[1] = lerp(pa.pelvis_pos[1], pb.pelvis_pos[1], w);
  out->pelvis_pos[2] = lerp(pa.pelvis_pos[2], pb.pelvis_pos[2], w);
  out->pelvis_tilt = lerp(pa.pelvis_tilt, pb.pelvis_tilt, w);
  out->pelvis_list = lerp(pa.pelvis_list, pb.pelvis_list, w);
  out->pelvis_torsion = lerp(pa.pelvis_torsion, pb.pelvis_torsion, w);
  out->trunk_tilt = lerp(pa.trunk_tilt, pb.trunk_tilt, w);
  out->thorax_torsion = lerp(pa.thorax_torsion, pb.thorax_torsion, w);
  for (int s = 0; s < 2; s++) {
    out->hip_flex[s] = lerp(pa.hip_flex[s], pb.hip_flex[s], w);
    out->hip_abd[s] = lerp(pa.hip_abd[s], pb.hip_abd[s], w);
    out->hip_rot[s] = lerp(pa.hip_rot[s], pb.hip_rot[s], w);
    out->knee_flex[s] = lerp(pa.knee_flex[s], pb.knee_flex[s], w);
    out->ankle_flex[s] = lerp(pa.ankle_flex[s], pb.ankle_flex[s], w);
    out->ankle_inv[s] = lerp(pa.ankle_inv[s], pb.ankle_inv[s], w);
    out->toe_flex[s] = lerp(pa.toe_flex[s], pb.toe_flex[s], w);
    out->shoulder_flex[s] = lerp(pa.shoulder_flex[s], pb.shoulder_flex[s], w);
    out->elbow_flex[s] = lerp(pa.elbow_flex[s], pb.elbow_flex[s], w);
  }

  // the common phase; A's own while w = 0 (same phase, same rounding)
  out->phase = w == 0.0 ? pa.phase : phi - floor(phi);
  return CT_OK;
}

ct_status ct_blend_pose_fn(const void* src, double t, ct_gait_pose* out) {
  return ct_blend_pose((const ct_blend*)src, t, out);
}
