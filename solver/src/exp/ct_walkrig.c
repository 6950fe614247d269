// ct_walkrig.c: the rig check of a clip run (ct_walkrig.h, docs/export.md): the trainee's
// export at the clip's rate and the clip as it came, measured on the clip's foot joints.
#include "ct/exp/ct_walkrig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/walk/ct_walkexport.h"
#include "ct/math/ct_sort.h"

const ct_walk_metric_info ct_rig_metric_table[CT_RIG_NMETRICS] = {
#define CT_RIG_INFO_(field, key, label, unit) {#key, label, unit},
    CT_RIG_METRIC_LIST(CT_RIG_INFO_)
#undef CT_RIG_INFO_
};

void ct_rig_points(const ct_bvhcoach* bc, ct_bvhpoint pts[CT_RIG_NJOINT]) {
  for (int s = 0; s < 2; s++) {
    pts[2 * s].joint = bc->j_ankle[s];
    pts[2 * s].end = 0;
    if (bc->j_toe[s] >= 0) {
      pts[2 * s + 1].joint = bc->j_toe[s];
      pts[2 * s + 1].end = 0;
    } else {
      pts[2 * s + 1] = bc->skel.tip[s];
    }
  }
}

void ct_rig_points_xyz(const ct_bvhcoach* bc, const ct_bvh* motion, double t_from, int n,
                       double pelvis_z, double* xyz) {
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];  // large: not on the stack
  ct_bvhpoint pts[CT_RIG_NJOINT];
  ct_rig_points(bc, pts);
  for (int k = 0; k < n; k++) {
    ct_bvh_global(motion, t_from + k * motion->frame_time, CT_BVH_SLERP, R, p);
    for (int j = 0; j < CT_RIG_NJOINT; j++) {
      const ct_bvhpoint* q = &pts[j];
      double x[3], d[3];
      double* o = xyz + ((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3;
      for (int i = 0; i < 3; i++) x[i] = p[q->joint][i];
      if (q->end) {
        const double* e = motion->joint[q->joint].end;
        for (int i = 0; i < 3; i++)
          x[i] += R[q->joint][3 * i] * e[0] + R[q->joint][3 * i + 1] * e[1] +
                  R[q->joint][3 * i + 2] * e[2];
      }
      // the walker's world: world (x - origin) scale, the floor pelvis_z below the hips
      for (int i = 0; i < 3; i++) d[i] = x[i] - bc->origin[i];
      for (int i = 0; i < 3; i++)
        o[i] = bc->scale * (bc->world[3 * i] * d[0] + bc->world[3 * i + 1] * d[1] +
                            bc->world[3 * i + 2] * d[2]);
      o[2] += pelvis_z;
    }
  }
}

ct_status ct_walkrig_init(ct_walkrig* r, const mjModel* m, int nframes) {
  memset(r, 0, sizeof(*r));
  r->nq = m->nq;
  if (!(r->qpos = (mjtNum*)malloc((size_t)nframes * (size_t)m->nq * sizeof(mjtNum))))
    return CT_ERR_NOMEM;
  r->n = nframes;
  return CT_OK;
}

void ct_walkrig_frame(ct_walkrig* r, int k, const mjtNum* qpos) {
  if (r->qpos && k >= 0 && k < r->n) mju_copy(r->qpos + (size_t)k * (size_t)r->nq, qpos, r->nq);
}

void ct_walkrig_free(ct_walkrig* r) {
  free(r->qpos);
  cJSON_Delete(r->warnings);
  memset(r, 0, sizeof(*r));
}

// each joint's lowest height over n frames
static void lowest(const double* xyz, int n, double low[CT_RIG_NJOINT]) {
  for (int j = 0; j < CT_RIG_NJOINT; j++) {
    low[j] = INFINITY;
    for (int k = 0; k < n; k++) {
      double z = xyz[((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3 + 2];
      if (z < low[j]) low[j] = z;
    }
  }
}

// each joint's standing height: the median of its heights over its stance frames (within
// CT_RIG_BAND_M of its lowest) in the clip as it came; tmp: n doubles
static void standing(const double* xyz, int n, double* tmp, double stand[CT_RIG_NJOINT]) {
  double low[CT_RIG_NJOINT];
  lowest(xyz, n, low);
  for (int j = 0; j < CT_RIG_NJOINT; j++) {
    int m = 0;
    for (int k = 0; k < n; k++) {
      double z = xyz[((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3 + 2];
      if (z <= low[j] + CT_RIG_BAND_M) tmp[m++] = z;
    }
    ctu_sort(tmp, m);
    stand[j] = m % 2 ? tmp[m / 2] : 0.5 * (tmp[m / 2 - 1] + tmp[m / 2]);
  }
}

// penetration, float and skate of one structure's foot points (n frames, frame time ft)
static void contact(const double* xyz, int n, double ft, const double stand[CT_RIG_NJOINT],
                    double* pen_max, double* float_mean, double* skate_frame) {
  double low[CT_RIG_NJOINT], fl = 0, sk = 0;
  long nfl = 0, nsk = 0;
  lowest(xyz, n, low);
  *pen_max = 0;
  for (int j = 0; j < CT_RIG_NJOINT; j++)
    for (int k = 0; k < n; k++) {
      const double* a = xyz + ((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3;
      int down = a[2] <= low[j] + CT_RIG_BAND_M;
      if (stand[j] - a[2] > *pen_max) *pen_max = stand[j] - a[2];
      if (down) fl += a[2] > stand[j] ? a[2] - stand[j] : 0, nfl++;
      if (down && k + 1 < n) {
        const double* b = a + 3 * CT_RIG_NJOINT;
        if (b[2] <= low[j] + CT_RIG_BAND_M) sk += hypot(b[0] - a[0], b[1] - a[1]), nsk++;
      }
    }
  (void)ft;
  *pen_max *= 1e3;
  *float_mean = nfl ? 1e3 * fl / (double)nfl : 0;
  *skate_frame = nsk ? 1e3 * sk / (double)nsk : 0;
}

// RMS of the rotation channels of the joints the inverse sets (the root, the legs' role
// joints), trainee - the clip as it came at the same times, wrapped to [-180, 180) deg (the data are in radians)
static double joint_change(const ct_bvhcoach* bc, const ct_bvh* out) {
  const ct_bvh* b = bc->bvh;
  const int set[9] = {0,              bc->j_thigh[0], bc->j_thigh[1], bc->j_knee[0],
                      bc->j_knee[1],  bc->j_ankle[0], bc->j_ankle[1], bc->j_toe[0],
                      bc->j_toe[1]};
  double sum = 0;
  long cnt = 0;
  for (int k = 0; k < out->nframe; k++) {
    double u = (bc->t0 + k * out->frame_time) / b->frame_time, a;
    int i = (int)floor(u);
    if (i > b->nframe - 2) i = b->nframe - 2;
    if (i < 0) i = 0;
    a = b->nframe > 1 ? u - i : 0;
    a = a < 0 ? 0 : a > 1 ? 1 : a;
    for (int q = 0; q < 9; q++) {
      const ct_bvh_joint* jt;
      if (set[q] < 0) continue;
      jt = &out->joint[set[q]];
      for (int c = 0; c < jt->nchannel; c++) {
        int ch = jt->first + c;
        double v0, d;
        if (jt->channel[c] < CT_BVH_XROT) continue;
        v0 = (1 - a) * b->data[(size_t)i * (size_t)b->nchannel + (size_t)ch] +
             a * b->data[(size_t)(i + (b->nframe > 1)) * (size_t)b->nchannel + (size_t)ch];
        d = out->data[(size_t)k * (size_t)out->nchannel + (size_t)ch] - v0;   // rad
        d = fmod(d + CT_PI, 2 * CT_PI);
        d = ((d < 0 ? d + 2 * CT_PI : d) - CT_PI) * 180.0 / CT_PI;
        sum += d * d;
        cnt++;
      }
    }
  }
  return cnt ? sqrt(sum / (double)cnt) : 0;
}

// a warning when the walker's value and the rig's differ by more than CT_RIG_AGREE_MM
static void agree(ct_walkrig* r, const char* what, double walker_mm, double rig_mm, int quiet) {
  char msg[256];
  if (!(fabs(walker_mm - rig_mm) > CT_RIG_AGREE_MM)) return;
  snprintf(msg, sizeof(msg), "rig: %s %.3g mm on the clip's skeleton against %.3g mm on the "
           "walker (they differ by more than %g mm)", what, rig_mm, walker_mm, CT_RIG_AGREE_MM);
  cJSON_AddItemToArray(r->warnings, cJSON_CreateString(msg));
  if (!quiet) fprintf(stderr, "walk: warning: %s\n", msg);
}

// the points of the export and of the clip as it came, their standing heights, the metrics
static void measure(ct_walkrig* r, const ct_bvhcoach* bc, const ct_bvh* out, double pelvis_z,
                    double* xt, double* xc, double* tmp) {
  ct_rig_metrics* mt = &r->mt;
  int n = out->nframe;
  double ft = out->frame_time;
  ct_rig_points_xyz(bc, out, 0, n, pelvis_z, xt);
  ct_rig_points_xyz(bc, bc->bvh, bc->t0, n, pelvis_z, xc);   // the clip's own Frame Time
  standing(xc, n, tmp, r->stand_m);
  contact(xt, n, ft, r->stand_m, &mt->pen_max_mm, &mt->float_mean_mm, &mt->skate_mm_frame);
  contact(xc, n, ft, r->stand_m, &mt->c_pen_max_mm, &mt->c_float_mean_mm, &mt->c_skate_mm_frame);
  mt->skate_mm_s = mt->skate_mm_frame / ft;
  mt->c_skate_mm_s = mt->c_skate_mm_frame / ft;
  mt->skate_ratio = mt->c_skate_mm_s > 0 ? mt->skate_mm_s / mt->c_skate_mm_s : 0;
  mt->joint_change_deg = joint_change(bc, out);
  mt->frames = n;
  mt->fps = 1.0 / ft;
}

ct_status ct_walkrig_compute(ct_walkrig* r, const ct_bvhcoach* bc, const ct_walker_def* walker,
                             const ct_walker_map* map, const mjModel* m, double fps,
                             double pelvis_z, const ct_walk_metrics* wm, int quiet, char* err,
                             int err_sz) {
  mjtNum* q = NULL;
  double *xt = NULL, *xc = NULL, *tmp = NULL;
  ct_bvh out;
  int n = 0;
  ct_status s;
  memset(&out, 0, sizeof(out));
  if (!r->qpos || !bc || !bc->bvh) return CT_ERR_ARG;
  if ((s = ct_export_resample(m, map, r->qpos, r->n, fps, bc->bvh->frame_time, &q, &n)) != CT_OK)
    return s;
  if ((s = ct_export_clip(bc, walker, map, m, q, n, 1.0 / bc->bvh->frame_time, pelvis_z, &out,
                          err, err_sz)) != CT_OK)
    goto end;
  out.frame_time = bc->bvh->frame_time;
  xt = (double*)malloc((size_t)n * CT_RIG_NJOINT * 3 * sizeof(double));
  xc = (double*)malloc((size_t)n * CT_RIG_NJOINT * 3 * sizeof(double));
  tmp = (double*)malloc((size_t)n * sizeof(double));
  if (!xt || !xc || !tmp || !(r->warnings = cJSON_CreateArray())) {
    s = CT_ERR_NOMEM;
    goto end;
  }
  measure(r, bc, &out, pelvis_z, xt, xc, tmp);
  // the walker's contact metrics against the rig's (skate per frame at the clip's rate)
  agree(r, "penetration", wm->penetration_max_mm, r->mt.pen_max_mm, quiet);
  agree(r, "float", wm->float_mean_mm, r->mt.float_mean_mm, quiet);
  agree(r, "skate per frame", wm->skate_mean_mm * fps * out.frame_time, r->mt.skate_mm_frame,
        quiet);
  r->done = 1;
end:
  if (s != CT_OK) snprintf(err, (size_t)err_sz, "the rig check: %s", ct_strerror(s));
  free(q), free(xt), free(xc), free(tmp);
  ct_bvh_free(&out);
  return s;
}

void ct_walkrig_json(const ct_walkrig* r, cJSON* metrics, cJSON* diag) {
  static const char* const names[CT_RIG_NJOINT] = {"right_ankle", "right_toe", "left_ankle",
                                                   "left_toe"};
  cJSON *o, *st;
  if (!r->done) return;
#define CT_RIG_ADD_(field, key, label, unit) cJSON_AddNumberToObject(metrics, #key, r->mt.field);
  CT_RIG_METRIC_LIST(CT_RIG_ADD_)
#undef CT_RIG_ADD_
  o = cJSON_AddObjectToObject(diag, "rig");
  st = cJSON_AddObjectToObject(o, "standing_height_m");
  for (int j = 0; j < CT_RIG_NJOINT; j++) cJSON_AddNumberToObject(st, names[j], r->stand_m[j]);
  cJSON_AddNumberToObject(o, "band_m", CT_RIG_BAND_M);
  cJSON_AddItemToObject(o, "warnings", cJSON_Duplicate(r->warnings, 1));
}

#ifndef CT_SOURCE_DIR
#define CT_SOURCE_DIR "."
#endif

const char* ct_rig_clip_default_path(void) { return CT_SOURCE_DIR "/experiments/clip.json"; }
