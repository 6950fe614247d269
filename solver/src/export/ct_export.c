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

const char* const ct_export_structure_names[] = {
#define CT_EXPORT_STRUCTURE_NAME_(id, name) name,
    CT_EXPORT_STRUCTURE_LIST(CT_EXPORT_STRUCTURE_NAME_)
#undef CT_EXPORT_STRUCTURE_NAME_
    NULL};

// the index of name in a NULL-terminated list of names, or -1
static int name_index(const char* const* names, const char* name) {
  for (int i = 0; name && names[i]; i++)
    if (!strcmp(name, names[i])) return i;
  return -1;
}

int ct_export_structure_find(const char* name) {
  return name_index(ct_export_structure_names, name);
}

const char* const ct_export_skeleton_names[] = {
#define CT_EXPORT_SKELETON_NAME_(id, name) name,
    CT_EXPORT_SKELETON_LIST(CT_EXPORT_SKELETON_NAME_)
#undef CT_EXPORT_SKELETON_NAME_
    NULL};

int ct_export_skeleton_find(const char* name) {
  return name_index(ct_export_skeleton_names, name);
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

// the export in memory: a clip run's coach made again as the run made it (ct_walkrun.c:
// bvh_source) and its frames resampled at the clip's Frame Time unless def->run_rate; the
// clip's hierarchy through the inverse of the retargeting, or the walker's skeleton
static ct_status export_motion(const run_in* r, const ct_export_def* def, ct_bvh* out,
                               double* fps, char* err, int err_sz) {
  ct_bvhcoach_def bd = ct_walkexp_bvhcoach_def(&r->def);
  int clip = r->def.source == CT_COACH_BVH, as_clip, n = r->nframes;
  ct_bvh* b = NULL;
  ct_bvhcoach bc;
  mjtNum* q = NULL;
  ct_status s = CT_OK;
  as_clip = def->skeleton == CT_EXPORT_SKEL_CLIP || (clip && def->skeleton == CT_EXPORT_SKEL_AUTO);
  *fps = r->def.fps;
  if (as_clip && !clip) {
    snprintf(err, (size_t)err_sz, "%s: not a clip run (coach.source is not bvh): no clip "
             "skeleton to write (--skeleton walker or auto)", r->run_path);
    return CT_ERR_CONFIG;
  }
  if (!clip) return ct_export_walker(r->m, r->qpos, n, *fps, out, err, err_sz);
  if (!(b = (ct_bvh*)calloc(1, sizeof(*b)))) return CT_ERR_NOMEM;
  if (as_clip && !isfinite(r->pelvis_z)) {
    snprintf(err, (size_t)err_sz, "%s: no diagnostics.coach_pelvis_z_m (the coach's pelvis "
             "height)", r->run_path);
    s = CT_ERR_CONFIG;
  } else if ((s = ct_bvh_load(b, r->def.bvh, err, err_sz)) == CT_OK &&
             (s = ct_bvhcoach_init(&bc, b, &bd, err, err_sz)) == CT_OK && !def->run_rate &&
             (s = ct_export_resample(r->m, &r->map, r->qpos, r->nframes, r->def.fps,
                                     b->frame_time, &q, &n)) == CT_OK)
    *fps = 1.0 / b->frame_time;
  if (s == CT_OK) {
    const mjtNum* rows = q ? q : r->qpos;
    s = as_clip ? ct_export_clip(&bc, &r->def.walker, &r->map, r->m, rows, n, *fps,
                                 r->pelvis_z, out, err, err_sz)
                : ct_export_walker(r->m, rows, n, *fps, out, err, err_sz);
    if (s == CT_OK && q) out->frame_time = b->frame_time;   // the file's own, to the bit
  }
  free(q);
  ct_bvh_free(b);
  free(b);
  return s;
}

ct_export_def ct_default_export_def(void) {
  ct_export_def d;
  memset(&d, 0, sizeof(d));
  d.structure = CT_EXPORT_TRAINEE;
  d.skeleton = CT_EXPORT_SKEL_AUTO;
  return d;
}

ct_status ct_export_run(const char* run_dir, ct_export_structure structure,
                        const char* out_path, ct_export_info* info, char* err, int err_sz) {
  ct_export_def d = ct_default_export_def();
  d.structure = structure;
  return ct_export_run_def(run_dir, &d, out_path, info, err, err_sz);
}

ct_status ct_export_run_def(const char* run_dir, const ct_export_def* def,
                            const char* out_path, ct_export_info* info, char* err, int err_sz) {
  run_in r;
  ct_bvh out;
  ct_status s;
  double fps;
  if (!run_dir || !out_path || !def) return CT_ERR_ARG;
  memset(&r, 0, sizeof(r));
  memset(&out, 0, sizeof(out));
  if ((int)def->structure < 0 || def->structure >= CT_EXPORT_NSTRUCTURES ||
      (int)def->skeleton < 0 || def->skeleton >= CT_EXPORT_NSKELETONS) {
    snprintf(err, (size_t)err_sz, "%s: not written: unknown structure %d or skeleton %d",
             out_path, (int)def->structure, (int)def->skeleton);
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
      (s = read_traj(&r, def->structure == CT_EXPORT_COACH, err, err_sz)) == CT_OK) {
    s = export_motion(&r, def, &out, &fps, err, err_sz);
    if (s == CT_OK) s = ct_bvh_write(&out, out_path, err, err_sz);
    if (s == CT_OK && info) {
      info->frames = out.nframe;
      info->fps = fps;
      info->clip = r.def.source == CT_COACH_BVH && def->skeleton != CT_EXPORT_SKEL_WALKER;
      info->joints = out.njoint;
      info->channels = out.nchannel;
    }
  }
  ct_bvh_free(&out);
  run_in_free(&r);
  return s;
}
