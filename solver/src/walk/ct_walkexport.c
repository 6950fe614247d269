// ct_walkexport.c: a walker's motion as BVH in memory (ct_walkexport.h, docs/export.md): the
// walker's skeleton (ct_walkbvh) or the clip's hierarchy through the inverse of the
// retargeting (ct_bvhcoach_invert), and the run's frames resampled at the clip's rate.
#include "ct/walk/ct_walkexport.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/motion/ct_bvhwrite.h"
#include "ct/walk/ct_walkbvh.h"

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

// ---------------------------------------------------------------- the clip's frame rate

ct_status ct_export_resample(const mjModel* m, const ct_walker_map* map, const mjtNum* qpos,
                             int nframes, double fps, double frame_time, mjtNum** out_q,
                             int* out_n) {
  double span;
  int n, nq;
  mjtNum* q;
  if (!m || !map || !qpos || !out_q || !out_n || nframes < 1 || !(fps > 0) || !(frame_time > 0))
    return CT_ERR_ARG;
  nq = m->nq;
  span = (nframes - 1) / fps;
  n = (int)floor(span / frame_time + 1e-9) + 1;
  if (!(q = (mjtNum*)malloc((size_t)n * (size_t)nq * sizeof(mjtNum)))) return CT_ERR_NOMEM;
  for (int k = 0; k < n; k++) {
    double u = k * frame_time * fps, a;
    int i = (int)floor(u);
    const mjtNum *q0, *q1;
    mjtNum* row = q + (size_t)k * (size_t)nq;
    if (i > nframes - 2) i = nframes - 2;
    if (i < 0) i = 0;
    a = nframes > 1 ? u - i : 0;
    if (a > 1) a = 1;
    q0 = qpos + (size_t)i * (size_t)nq;
    q1 = nframes > 1 ? q0 + nq : q0;
    for (int c = 0; c < nq; c++) row[c] = (1 - a) * q0[c] + a * q1[c];
    // the root's quaternion: slerp (the shorter way)
    {
      const mjtNum* p0 = q0 + map->root_qadr + 3;
      const mjtNum* p1 = q1 + map->root_qadr + 3;
      mjtNum* o = row + map->root_qadr + 3;
      double dot = p0[0] * p1[0] + p0[1] * p1[1] + p0[2] * p1[2] + p0[3] * p1[3], sg = 1;
      double w0 = 1 - a, w1 = a;
      if (dot < 0) dot = -dot, sg = -1;
      if (dot < 1 - 1e-12) {
        double th = acos(dot > 1 ? 1 : dot), st = sin(th);
        w0 = sin((1 - a) * th) / st;
        w1 = sin(a * th) / st;
      }
      for (int c = 0; c < 4; c++) o[c] = w0 * p0[c] + sg * w1 * p1[c];
      mju_normalize4(o);
    }
  }
  *out_q = q;
  *out_n = n;
  return CT_OK;
}
