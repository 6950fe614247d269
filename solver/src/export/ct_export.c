// ct_export.c: a walk run's motion as BVH (ct_export.h, docs/export.md): the run directory
// read (run.json's config and coach height, trajectory.csv's qpos columns), the walker's
// skeleton (ct_walkbvh) or the clip's hierarchy through the inverse of the retargeting
// (ct_bvhcoach_invert), written atomically (ct_bvh_write).
#define _POSIX_C_SOURCE 200809L
#include "ct/export/ct_export.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct/exp/ct_walktraj.h"
#include "ct/kin/ct_model.h"
#include "ct/motion/ct_bvhwrite.h"
#include "ct/walk/ct_walkbvh.h"

const char* const ct_export_structure_names[] = {
#define CT_EXPORT_STRUCTURE_NAME_(id, name) name,
    CT_EXPORT_STRUCTURE_LIST(CT_EXPORT_STRUCTURE_NAME_)
#undef CT_EXPORT_STRUCTURE_NAME_
    NULL};

int ct_export_structure_find(const char* name) {
  for (int i = 0; name && ct_export_structure_names[i]; i++)
    if (!strcmp(name, ct_export_structure_names[i])) return i;
  return -1;
}

// ---------------------------------------------------------------- the walker's skeleton

ct_status ct_export_walker(const mjModel* m, const mjtNum* qpos, int nframes, double fps,
                           ct_bvh* out, char* err, int err_sz) {
  ct_walkbvh* wb;
  ct_status s;
  if (!m || !qpos || !out || nframes < 1 || !(fps > 0)) return CT_ERR_ARG;
  memset(out, 0, sizeof(*out));
  if (!(wb = (ct_walkbvh*)calloc(1, sizeof(*wb)))) return CT_ERR_NOMEM;
  if ((s = ct_walkbvh_init(wb, m, err, err_sz)) != CT_OK) {
    free(wb);
    return s;
  }
  *out = wb->bvh;
  out->nframe = nframes;
  out->frame_time = 1.0 / fps;
  out->data = (double*)malloc((size_t)nframes * (size_t)out->nchannel * sizeof(double));
  if (!out->data) {
    free(wb);
    return CT_ERR_NOMEM;
  }
  for (int k = 0; k < nframes; k++) {
    double* row = out->data + (size_t)k * (size_t)out->nchannel;
    ct_walkbvh_row(wb, qpos + (size_t)k * (size_t)m->nq, k ? row - out->nchannel : NULL, row);
  }
  free(wb);
  return CT_OK;
}

// ---------------------------------------------------------------- the clip's hierarchy

// the walking pose of a walker qpos (the inverse of ct_walker_pose_qpos): the root's
// position less pelvis_z, R = Rz(-torsion) Rx(list) Ry(tilt), the leg angles
static void qpos_pose(const ct_walker_map* map, const mjtNum* qpos, double pelvis_z,
                      ct_gait_pose* pose) {
  const mjtNum* r = qpos + map->root_qadr;
  mjtNum quat[4], R[9];
  memset(pose, 0, sizeof(*pose));
  for (int i = 0; i < 3; i++) pose->pelvis_pos[i] = r[i];
  pose->pelvis_pos[2] -= pelvis_z;
  mju_copy4(quat, r + 3);
  mju_normalize4(quat);
  mju_quat2Mat(R, quat);
  {
    double s = R[7];
    pose->pelvis_list = asin(s > 1 ? 1 : s < -1 ? -1 : s);
    pose->pelvis_torsion = -atan2(-R[1], R[4]);
    pose->pelvis_tilt = atan2(-R[6], R[8]);
  }
  for (int s = 0; s < 2; s++) {
    pose->hip_flex[s] = qpos[map->hip_flex_qadr[s]];
    pose->hip_abd[s] = qpos[map->hip_abd_qadr[s]];
    pose->hip_rot[s] = qpos[map->hip_rot_qadr[s]];
    pose->knee_flex[s] = qpos[map->knee_qadr[s]];
    pose->ankle_flex[s] = qpos[map->ankle_flex_qadr[s]];
    pose->ankle_inv[s] = qpos[map->ankle_inv_qadr[s]];
    pose->toe_flex[s] = qpos[map->toe_qadr[s]];
  }
}

// the clip's channel values at clip time tc, interpolated linearly between its frames (rad)
static void clip_channels(const ct_bvh* b, double tc, double* v) {
  double u = tc / b->frame_time, a;
  int i;
  const double *r0, *r1;
  if (!(u > 0)) u = 0;
  i = (int)floor(u);
  if (i > b->nframe - 2) i = b->nframe - 2;
  if (i < 0) i = 0;
  a = b->nframe > 1 ? u - i : 0;
  if (a > 1) a = 1;
  r0 = b->data + (size_t)i * (size_t)b->nchannel;
  r1 = b->nframe > 1 ? r0 + b->nchannel : r0;
  for (int k = 0; k < b->nchannel; k++) v[k] = (1 - a) * r0[k] + a * r1[k];
}

// scale the OFFSETs of the joints from `from` (excluded) down to `to` (included) by k
static void scale_path(ct_bvh* out, int from, int to, double k) {
  for (int j = to; j >= 0 && j != from; j = out->joint[j].parent)
    for (int i = 0; i < 3; i++) out->joint[j].offset[i] *= k;
}

// the hierarchy of the clip with the caricature's OFFSETs: the thigh (the OFFSETs from the
// thigh's joint to the knee's), the shank (knee to ankle) and the foot (ankle to the toe joint,
// and the toe's or the foot's End Site) times the walker's length over the nominal body's of
// the same height
static void clip_hierarchy(const ct_bvhcoach* bc, const ct_walker_def* walker, ct_bvh* out) {
  ct_walker_def nom = ct_walker_nominal_def(walker);   // the same body (a clip's), no caricature
  ct_walker_dims d, dn;
  *out = *bc->bvh;
  out->data = NULL;
  ct_walker_dimensions(walker, &d);
  ct_walker_dimensions(&nom, &dn);
  for (int s = 0; s < 2; s++) {
    const ct_bvhpoint tip = bc->skel.tip[s];
    int foot_end = bc->j_toe[s] >= 0 ? bc->j_toe[s] : tip.joint;
    scale_path(out, bc->j_thigh[s], bc->j_knee[s], d.thigh / dn.thigh);
    scale_path(out, bc->j_knee[s], bc->j_ankle[s], d.shank / dn.shank);
    scale_path(out, bc->j_ankle[s], foot_end, d.foot / dn.foot);
    if (out->joint[foot_end].has_end)
      for (int i = 0; i < 3; i++) out->joint[foot_end].end[i] *= d.foot / dn.foot;
  }
}

// one frame's channel values from the inverse's local rotations R and root origin: rotation
// channels the Euler angles nearest to the clip's own (ref), position channels the root's
// from its origin, any other joint's the clip's (moved with its OFFSET where the channels
// replace it: ct_bvh_joint.pos_abs)
static void clip_row(const ct_bvh* h, const ct_bvh* clip, const double R[][9],
                     const double root[3], const double* ref, double* row) {
  for (int j = 0; j < h->njoint; j++) {
    const ct_bvh_joint* jt = &h->joint[j];
    double rref[3] = {0, 0, 0}, ang[3];
    int nr = 0;
    for (int k = 0; k < jt->nchannel; k++) {
      int c = (int)jt->channel[k];
      row[jt->first + k] = ref[jt->first + k];
      if (c < CT_BVH_XROT && jt->parent < 0)
        row[jt->first + k] = jt->pos_abs ? root[c] : root[c] - jt->offset[c];
      else if (c < CT_BVH_XROT && jt->pos_abs)
        row[jt->first + k] += jt->offset[c] - clip->joint[j].offset[c];
      if (c >= CT_BVH_XROT && nr < 3) rref[nr++] = ref[jt->first + k];
    }
    if (nr != 3 || ct_bvh_euler(jt, R[j], rref, ang) != CT_OK) continue;  // kept: the clip's
    nr = 0;
    for (int k = 0; k < jt->nchannel; k++)
      if (jt->channel[k] >= CT_BVH_XROT) row[jt->first + k] = ang[nr++];
  }
}

ct_status ct_export_clip(const ct_bvhcoach* bc, const ct_walker_def* walker,
                         const ct_walker_map* map, const mjModel* m, const mjtNum* qpos,
                         int nframes, double fps, double pelvis_z, ct_bvh* out, char* err,
                         int err_sz) {
  const ct_bvh* b;
  double R[CT_BVH_MAX_JOINTS][9], off[CT_BVH_MAX_JOINTS][3], root[3];
  double* ref;
  ct_status s;
  if (!bc || !bc->bvh || !walker || !map || !m || !qpos || !out || nframes < 1 || !(fps > 0))
    return CT_ERR_ARG;
  b = bc->bvh;
  memset(out, 0, sizeof(*out));
  // every joint whose rotation the inverse sets needs three rotation channels: the root,
  // and per side the thigh, knee, ankle and toe joints
  {
    const int set[9] = {0,              bc->j_thigh[0], bc->j_thigh[1],
                        bc->j_knee[0],  bc->j_knee[1],  bc->j_ankle[0],
                        bc->j_ankle[1], bc->j_toe[0],   bc->j_toe[1]};
    for (int i = 0; i < 9; i++) {
      int nr = 0;
      const ct_bvh_joint* jt;
      if (set[i] < 0) continue;
      jt = &b->joint[set[i]];
      for (int k = 0; k < jt->nchannel; k++) nr += jt->channel[k] >= CT_BVH_XROT;
      if (nr != 3) {
        snprintf(err, (size_t)err_sz, "%s: joint '%s': the export needs three rotation channels",
                 b->file, jt->name);
        return CT_ERR_MODEL;
      }
    }
  }
  clip_hierarchy(bc, walker, out);
  for (int j = 0; j < out->njoint; j++) memcpy(off[j], out->joint[j].offset, sizeof(off[j]));
  out->nframe = nframes;
  out->frame_time = 1.0 / fps;
  out->data = (double*)malloc((size_t)nframes * (size_t)out->nchannel * sizeof(double));
  ref = (double*)malloc((size_t)out->nchannel * sizeof(double));
  if (!out->data || !ref) {
    free(ref);
    ct_bvh_free(out);
    return CT_ERR_NOMEM;
  }
  for (int k = 0; k < nframes; k++) {
    double t = (double)k / fps, tc = t < bc->duration ? t : bc->duration;
    ct_gait_pose pose;
    qpos_pose(map, qpos + (size_t)k * (size_t)m->nq, pelvis_z, &pose);
    if ((s = ct_bvhcoach_invert(bc, t, &pose, (const double(*)[3])off, R, root)) != CT_OK) {
      snprintf(err, (size_t)err_sz, "%s: frame %d: the inverse of the retargeting: %s", b->file,
               k, ct_strerror(s));
      free(ref);
      ct_bvh_free(out);
      return s;
    }
    clip_channels(b, bc->t0 + (tc > 0 ? tc : 0), ref);
    clip_row(out, b, (const double(*)[9])R, root, ref, out->data + (size_t)k * (size_t)out->nchannel);
  }
  free(ref);
  return CT_OK;
}

// ---------------------------------------------------------------- the run directory

typedef struct run_in_ {
  char run_path[4096], traj_path[4096];
  ct_walkexp_def def;
  double pelvis_z;        // m, diagnostics.coach_pelvis_z_m (NAN if absent)
  mjModel* m;
  ct_walker_map map;
  int nframes;
  mjtNum* qpos;           // (nframes x nq) of the structure
} run_in;

static void run_in_free(run_in* r) {
  if (r->m) mj_deleteModel(r->m);
  free(r->qpos);
}

// run.json: a walk run's effective config, and the coach's pelvis height
static ct_status read_run(run_in* r, char* err, int err_sz) {
  cJSON* run = ct_json_load(r->run_path, NULL, err, err_sz);
  const cJSON *exp, *config, *dg, *pz;
  ct_cfg c;
  ct_cfg_obj root;
  char src[4200];
  if (!run) return CT_ERR_IO;
  exp = cJSON_GetObjectItemCaseSensitive(run, "experiment");
  config = cJSON_GetObjectItemCaseSensitive(run, "config");
  if (!cJSON_IsString(exp) || !cJSON_IsObject(config) || strcmp(exp->valuestring, "walk")) {
    snprintf(err, (size_t)err_sz, "%s: not a walk run (no \"experiment\": \"walk\" and "
             "\"config\"): nothing to export", r->run_path);
    cJSON_Delete(run);
    return CT_ERR_CONFIG;
  }
  snprintf(src, sizeof(src), "%s (config)", r->run_path);
  r->def = ct_default_walkexp_def();
  ct_cfg_begin(&c, src, err, err_sz);
  if (ct_cfg_root(&c, config, &root)) {
    ct_cfg_accept(&root, "experiment");
    ct_walkexp_read(&c, &root, &r->def);
    ct_cfg_finish(&c, &root);
  }
  dg = cJSON_GetObjectItemCaseSensitive(run, "diagnostics");
  pz = cJSON_GetObjectItemCaseSensitive(dg, "coach_pelvis_z_m");
  r->pelvis_z = cJSON_IsNumber(pz) ? pz->valuedouble : NAN;
  cJSON_Delete(run);
  return c.failed ? CT_ERR_CONFIG : CT_OK;
}

// the values of one CSV line (up to '\n' or the end) into v; their number (-1: not numbers)
static int csv_values(const char* p, double* v, int nmax) {
  int n = 0;
  for (;;) {
    char* end;
    double x = strtod(p, &end);
    if (end == p) return -1;
    if (n < nmax) v[n] = x;
    n++;
    if (*end != ',') return (*end == '\n' || *end == 0 || *end == '\r') ? n : -1;
    p = end + 1;
  }
}

// the header's columns: the index of t and of every qpos column of the structure
static ct_status traj_columns(const run_in* r, const char* text, int body, int* ncol, int* it,
                              int col[CT_WALKTRAJ_NQPOS], char* err, int err_sz) {
  const char* p = text;
  int n = 0;
  *it = -1;
  for (int i = 0; i < CT_WALKTRAJ_NQPOS; i++) col[i] = -1;
  while (*p && *p != '\n') {
    const char* e = p;
    char name[64];
    size_t len;
    while (*e && *e != ',' && *e != '\n' && *e != '\r') e++;
    len = (size_t)(e - p) < sizeof(name) - 1 ? (size_t)(e - p) : sizeof(name) - 1;
    memcpy(name, p, len);
    name[len] = 0;
    if (!strcmp(name, "t")) *it = n;
    for (int i = 0; i < CT_WALKTRAJ_NQPOS; i++) {
      char want[64];
      snprintf(want, sizeof(want), "qpos_%s_%s", body ? "c" : "t", ct_walktraj_qpos_name(i));
      if (!strcmp(name, want)) col[i] = n;
    }
    n++;
    p = *e == ',' ? e + 1 : e + (*e == '\r');
    if (*e != ',') break;
  }
  *ncol = n;
  for (int i = 0; i < CT_WALKTRAJ_NQPOS; i++)
    if (col[i] < 0 || *it < 0) {
      snprintf(err, (size_t)err_sz, "%s: no column '%s%s' (the qpos columns: a trajectory "
               "written by an older ct? run the config again)", r->traj_path,
               *it < 0 ? "" : body ? "qpos_c_" : "qpos_t_",
               *it < 0 ? "t" : ct_walktraj_qpos_name(i));
      return CT_ERR_CONFIG;
    }
  return CT_OK;
}

// trajectory.csv: the structure's qpos at every frame, rows at k / fps
static ct_status read_traj(run_in* r, int body, char* err, int err_sz) {
  char* text = ct_read_file(r->traj_path, NULL, err, err_sz);
  int ncol, it, col[CT_WALKTRAJ_NQPOS], line = 1, k = 0, expect;
  double* v = NULL;
  const char* p;
  ct_status s;
  if (!text) {
    snprintf(err, (size_t)err_sz, "%s: no trajectory (run the config with \"output\": "
             "{\"trajectory\": true})", r->traj_path);
    return CT_ERR_IO;
  }
  if ((s = traj_columns(r, text, body, &ncol, &it, col, err, err_sz)) != CT_OK) goto end;
  expect = (int)llround(r->def.duration * r->def.fps);
  r->qpos = (mjtNum*)malloc((size_t)(expect > 0 ? expect : 1) * (size_t)r->m->nq * sizeof(mjtNum));
  v = (double*)malloc((size_t)ncol * sizeof(double));
  if (!r->qpos || !v) {
    s = CT_ERR_NOMEM;
    goto end;
  }
  s = CT_ERR_CONFIG;
  for (p = strchr(text, '\n'); p && p[1]; p = strchr(p + 1, '\n')) {
    mjtNum* q;
    line++;
    if (csv_values(p + 1, v, ncol) != ncol) {
      snprintf(err, (size_t)err_sz, "%s:%d: not %d numbers (a damaged trajectory)",
               r->traj_path, line, ncol);
      goto end;
    }
    if (k >= expect || fabs(v[it] - (double)k / r->def.fps) > 1e-5) {
      snprintf(err, (size_t)err_sz, "%s:%d: t = %g s, expected frame %d of %d at %g s",
               r->traj_path, line, v[it], k, expect, (double)k / r->def.fps);
      goto end;
    }
    q = r->qpos + (size_t)k * (size_t)r->m->nq;
    mju_copy(q, r->m->qpos0, r->m->nq);
    for (int i = 0; i < CT_WALKTRAJ_NQPOS; i++) {
      int adr = ct_walktraj_qpos_adr(&r->map, i);
      if (adr >= 0 && adr < r->m->nq) q[adr] = v[col[i]];
    }
    k++;
  }
  if (k != expect) {
    snprintf(err, (size_t)err_sz, "%s: %d rows, the run has %d frames (cut short?)",
             r->traj_path, k, expect);
    goto end;
  }
  r->nframes = k;
  s = CT_OK;
end:
  free(v);
  free(text);
  return s;
}

// the clip's coach as the run made it (ct_walkrun.c: bvh_source), then its export
static ct_status export_clip_run(const run_in* r, ct_bvh* out, char* err, int err_sz) {
  ct_bvhcoach_def bd = ct_walkexp_bvhcoach_def(&r->def);
  ct_bvh* clip = (ct_bvh*)calloc(1, sizeof(*clip));
  ct_bvhcoach bc;
  ct_status s;
  if (!clip) return CT_ERR_NOMEM;
  if (!isfinite(r->pelvis_z)) {
    snprintf(err, (size_t)err_sz, "%s: no diagnostics.coach_pelvis_z_m (the coach's pelvis "
             "height)", r->run_path);
    s = CT_ERR_CONFIG;
  } else if ((s = ct_bvh_load(clip, r->def.bvh, err, err_sz)) == CT_OK &&
             (s = ct_bvhcoach_init(&bc, clip, &bd, err, err_sz)) == CT_OK) {
    s = ct_export_clip(&bc, &r->def.walker, &r->map, r->m, r->qpos, r->nframes, r->def.fps,
                       r->pelvis_z, out, err, err_sz);
  }
  ct_bvh_free(clip);
  free(clip);
  return s;
}

ct_status ct_export_run(const char* run_dir, ct_export_structure structure,
                        const char* out_path, ct_export_info* info, char* err, int err_sz) {
  run_in r;
  ct_bvh out;
  ct_status s;
  int clip;
  if (!run_dir || !out_path) return CT_ERR_ARG;
  memset(&r, 0, sizeof(r));
  memset(&out, 0, sizeof(out));
  if ((int)structure < 0 || structure >= CT_EXPORT_NSTRUCTURES) {
    snprintf(err, (size_t)err_sz, "%s: not written: unknown structure %d", out_path,
             (int)structure);
    return CT_ERR_ARG;
  }
  if (snprintf(r.run_path, sizeof(r.run_path), "%s/run.json", run_dir) >=
          (int)sizeof(r.run_path) ||
      snprintf(r.traj_path, sizeof(r.traj_path), "%s/trajectory.csv", run_dir) >=
          (int)sizeof(r.traj_path)) {
    snprintf(err, (size_t)err_sz, "%s: run directory name too long", run_dir);
    return CT_ERR_ARG;
  }
  if ((s = read_run(&r, err, err_sz)) != CT_OK) return s;
  r.m = r.def.model[0] ? ct_model_from_file(r.def.model, err, err_sz)
                       : ct_walker_load(&r.def.walker, err, err_sz);
  if (!r.m) return CT_ERR_MODEL;
  if ((s = ct_walker_map_init(&r.map, r.m, err, err_sz)) == CT_OK &&
      (s = read_traj(&r, structure == CT_EXPORT_COACH, err, err_sz)) == CT_OK) {
    clip = r.def.source == CT_COACH_BVH;
    s = clip ? export_clip_run(&r, &out, err, err_sz)
             : ct_export_walker(r.m, r.qpos, r.nframes, r.def.fps, &out, err, err_sz);
    if (s == CT_OK) s = ct_bvh_write(&out, out_path, err, err_sz);
    if (s == CT_OK && info) {
      info->frames = out.nframe;
      info->fps = r.def.fps;
      info->clip = clip;
      info->joints = out.njoint;
      info->channels = out.nchannel;
    }
  }
  ct_bvh_free(&out);
  run_in_free(&r);
  return s;
}
