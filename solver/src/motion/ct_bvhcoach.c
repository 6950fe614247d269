#include "ct/motion/ct_bvhcoach.h"

#include "ct/math/ct_mat3.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

ct_bvhcoach_def ct_default_bvhcoach_def(void) {
  static const char* const side[2] = {"Right", "Left"};
  ct_bvhcoach_def d;
  memset(&d, 0, sizeof(d));
  d.start = 1.0 / 120.0;
  d.leg_length = CT_GAIT_HT_RATIO * 1.75;
  d.interp = CT_BVH_SLERP;
  snprintf(d.pelvis, sizeof(d.pelvis), "Hips");
  for (int s = 0; s < 2; s++) {
    snprintf(d.thigh[s], sizeof(d.thigh[s]), "%sHip", side[s]);
    snprintf(d.knee[s], sizeof(d.knee[s]), "%sKnee", side[s]);
    snprintf(d.ankle[s], sizeof(d.ankle[s]), "%sAnkle", side[s]);
    snprintf(d.toe[s], sizeof(d.toe[s]), "%sToe", side[s]);
  }
  return d;
}

// ---------------------------------------------------------------- small 3x3 helpers (row major)


// out = a^T b
static void mul_tn(double out[9], const double a[9], const double b[9]) {
  double t[9];
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      t[3 * i + k] = a[i] * b[k] + a[3 + i] * b[3 + k] + a[6 + i] * b[6 + k];
  memcpy(out, t, sizeof(t));
}

static void mul_v(double out[3], const double a[9], const double v[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
  memcpy(out, t, sizeof(t));
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// the frame whose columns are x, y = z cross x, z (x made orthogonal to z first)
static int frame_from(double out[9], const double x_in[3], const double z_in[3]) {
  double z[3], x[3], y[3], nz = norm3(z_in), d, nx;
  if (!(nz > 1e-12)) return 0;
  for (int i = 0; i < 3; i++) z[i] = z_in[i] / nz;
  d = x_in[0] * z[0] + x_in[1] * z[1] + x_in[2] * z[2];
  for (int i = 0; i < 3; i++) x[i] = x_in[i] - d * z[i];
  nx = norm3(x);
  if (!(nx > 1e-9)) return 0;
  for (int i = 0; i < 3; i++) x[i] /= nx;
  y[0] = z[1] * x[2] - z[2] * x[1];
  y[1] = z[2] * x[0] - z[0] * x[2];
  y[2] = z[0] * x[1] - z[1] * x[0];
  for (int i = 0; i < 3; i++) {
    out[3 * i] = x[i];
    out[3 * i + 1] = y[i];
    out[3 * i + 2] = z[i];
  }
  return 1;
}

// R = Ry(a) Rx(b) Rz(c)
static void euler_yxz(const double R[9], double* a, double* b, double* c) {
  double s = -R[5];
  *b = asin(s > 1 ? 1 : s < -1 ? -1 : s);
  *a = atan2(R[2], R[8]);
  *c = atan2(R[3], R[4]);
}

// R = Rz(a) Rx(b) Ry(c)
static void euler_zxy(const double R[9], double* a, double* b, double* c) {
  double s = R[7];
  *b = asin(s > 1 ? 1 : s < -1 ? -1 : s);
  *a = atan2(-R[1], R[4]);
  *c = atan2(-R[6], R[8]);
}

// ---------------------------------------------------------------- init

ct_status ct_bvhcoach_init(ct_bvhcoach* bc, const ct_bvh* bvh, const ct_bvhcoach_def* def,
                           char* err, int err_sz) {
  // the file's world (Y up, the skeleton facing +Z, +X its left) to ours (x forward, y left,
  // z up): x = Z, y = X, z = Y
  static const double W[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
  double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3], end[3], dx, dy;
  const double ez[3] = {0, 0, 1};
  if (!bc || !bvh || !def || !bvh->data) return CT_ERR_ARG;
  memset(bc, 0, sizeof(*bc));
  bc->bvh = bvh;
  bc->def = *def;
  if (!(def->leg_length > 0)) {
    snprintf(err, (size_t)err_sz, "bvh coach: leg_length = %g must be positive", def->leg_length);
    return CT_ERR_RANGE;
  }
  bc->duration = ct_bvh_duration(bvh) - def->start;
  if (!(def->start >= 0) || !(bc->duration > 0)) {
    snprintf(err, (size_t)err_sz, "%s: start = %g s is outside the clip [0, %g) s", bvh->file,
             def->start, ct_bvh_duration(bvh));
    return CT_ERR_RANGE;
  }

  // the joints, each with the child that gives its bone
  {
    const char* names[9] = {def->pelvis,   def->thigh[0], def->thigh[1],
                            def->knee[0],  def->knee[1],  def->ankle[0],
                            def->ankle[1], def->toe[0],   def->toe[1]};
    int* idx[9] = {&bc->j_pelvis,   &bc->j_thigh[0], &bc->j_thigh[1],
                   &bc->j_knee[0],  &bc->j_knee[1],  &bc->j_ankle[0],
                   &bc->j_ankle[1], &bc->j_toe[0],   &bc->j_toe[1]};
    for (int i = 0; i < 9; i++)
      if ((*idx[i] = ct_bvh_find(bvh, names[i])) < 0) {
        snprintf(err, (size_t)err_sz, "%s: no joint '%s'", bvh->file, names[i]);
        return CT_ERR_MODEL;
      }
    for (int s = 0; s < 2; s++) {
      const int chain[4] = {bc->j_thigh[s], bc->j_knee[s], bc->j_ankle[s], bc->j_toe[s]};
      for (int k = 1; k < 4; k++)
        if (bvh->joint[chain[k]].parent != chain[k - 1]) {
          snprintf(err, (size_t)err_sz, "%s: joint '%s' is not the child of '%s'", bvh->file,
                   bvh->joint[chain[k]].name, bvh->joint[chain[k - 1]].name);
          return CT_ERR_MODEL;
        }
    }
  }

  // the scale: the walker's thigh + shank over the file's hip-to-ankle bone lengths
  for (int s = 0; s < 2; s++)
    bc->bvh_leg += 0.5 * (norm3(bvh->joint[bc->j_knee[s]].offset) +
                          norm3(bvh->joint[bc->j_ankle[s]].offset));
  if (!(bc->bvh_leg > 0)) {
    snprintf(err, (size_t)err_sz, "%s: the legs have zero length", bvh->file);
    return CT_ERR_MODEL;
  }
  bc->scale = def->leg_length / bc->bvh_leg;

  // the heading: the hip joints' midpoint from start to the end of the clip, onto +x
  ct_bvh_global(bvh, ct_bvh_duration(bvh), def->interp, R, p);
  for (int i = 0; i < 3; i++) end[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]);
  ct_bvh_global(bvh, def->start, def->interp, R, p);
  for (int i = 0; i < 3; i++) bc->origin[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]);
  dx = end[2] - bc->origin[2];  // in our axes: x = Z, y = X
  dy = end[0] - bc->origin[0];
  bc->heading = (dx * dx + dy * dy > 1e-12) ? atan2(dy, dx) : 0.0;
  {
    double c = cos(bc->heading), s = sin(bc->heading);
    const double Hz[9] = {c, s, 0, -s, c, 0, 0, 0, 1};  // Rz(-heading)
    ctu_mat3_mul(bc->world, Hz, W);
  }

  // anatomical frames in each joint's local frame. Pelvis: the skeleton's rest axes.
  {
    const double x[3] = {0, 0, 1}, z[3] = {0, 1, 0};
    frame_from(bc->C_pelvis, x, z);
  }
  for (int s = 0; s < 2; s++) {
    double zt[3], zs[3], bone[3], xf[3], T[9];
    const double up[3] = {0, 1, 0};
    // thigh and shank: z along the bone upwards (joint to parent), x the rest pose's forward
    for (int i = 0; i < 3; i++) {
      zt[i] = -bvh->joint[bc->j_knee[s]].offset[i];
      zs[i] = -bvh->joint[bc->j_ankle[s]].offset[i];
    }
    if (!frame_from(bc->C_thigh[s], ez, zt) || !frame_from(bc->C_shank[s], ez, zs)) {
      snprintf(err, (size_t)err_sz, "%s: joint '%s' or '%s': the bone is along the forward axis",
               bvh->file, bvh->joint[bc->j_knee[s]].name, bvh->joint[bc->j_ankle[s]].name);
      return CT_ERR_MODEL;
    }
    // foot and toes: flat at start, the sole's x along the foot's horizontal direction
    mul_v(bone, R[bc->j_ankle[s]], bvh->joint[bc->j_toe[s]].offset);
    xf[0] = bone[0];
    xf[1] = 0;
    xf[2] = bone[2];
    if (!frame_from(T, xf, up)) {
      snprintf(err, (size_t)err_sz, "%s: joint '%s': the foot is vertical at start", bvh->file,
               bvh->joint[bc->j_ankle[s]].name);
      return CT_ERR_MODEL;
    }
    mul_tn(bc->C_foot[s], R[bc->j_ankle[s]], T);
    mul_tn(bc->C_toe[s], R[bc->j_toe[s]], T);
  }
  return CT_OK;
}

// ---------------------------------------------------------------- the pose

ct_status ct_bvhcoach_pose(const ct_bvhcoach* bc, double t, ct_gait_pose* pose) {
  double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  double Ap[9], A[5][9], rel[9], mid[3], a, b, c;
  if (!bc || !pose || !bc->bvh) return CT_ERR_ARG;
  if (!isfinite(t)) return CT_ERR_NUMERIC;
  if (t < 0) t = 0;
  if (t > bc->duration) t = bc->duration;
  ct_bvh_global(bc->bvh, bc->def.start + t, bc->def.interp, R, p);
  memset(pose, 0, sizeof(*pose));

  // the pelvis: the hip joints' midpoint, scaled, in our world
  for (int i = 0; i < 3; i++)
    mid[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]) - bc->origin[i];
  mul_v(pose->pelvis_pos, bc->world, mid);
  for (int i = 0; i < 3; i++) pose->pelvis_pos[i] *= bc->scale;
  ctu_mat3_mul(Ap, R[bc->j_pelvis], bc->C_pelvis);
  ctu_mat3_mul(Ap, bc->world, Ap);
  // R_pelvis = Rz(-torsion) Rx(list) Ry(tilt)
  euler_zxy(Ap, &a, &b, &c);
  pose->pelvis_torsion = -a;
  pose->pelvis_list = b;
  pose->pelvis_tilt = c;
  pose->trunk_tilt = -pose->pelvis_tilt;  // the upper body upright (not retargeted)

  for (int s = 0; s < 2; s++) {
    const double sg = s == CT_RIGHT ? -1.0 : 1.0;  // mirrored axes: -x / +x, -z / +z
    // the segments' anatomical frames in the file's world (the world rotation cancels)
    ctu_mat3_mul(A[0], R[bc->j_pelvis], bc->C_pelvis);
    ctu_mat3_mul(A[1], R[bc->j_thigh[s]], bc->C_thigh[s]);
    ctu_mat3_mul(A[2], R[bc->j_knee[s]], bc->C_shank[s]);
    ctu_mat3_mul(A[3], R[bc->j_ankle[s]], bc->C_foot[s]);
    ctu_mat3_mul(A[4], R[bc->j_toe[s]], bc->C_toe[s]);
    // hip: R_thigh/pelvis = Ry(-flex) Rx(sg abd) Rz(sg rot)
    mul_tn(rel, A[0], A[1]);
    euler_yxz(rel, &a, &b, &c);
    pose->hip_flex[s] = -a;
    pose->hip_abd[s] = sg * b;
    pose->hip_rot[s] = sg * c;
    // knee: R_shank/thigh = Ry(+knee) (its other two angles are dropped)
    mul_tn(rel, A[1], A[2]);
    euler_yxz(rel, &a, &b, &c);
    pose->knee_flex[s] = a;
    // ankle: R_foot/shank = Ry(-flex) Rx(-sg inv) (the rotation about the leg is dropped)
    mul_tn(rel, A[2], A[3]);
    euler_yxz(rel, &a, &b, &c);
    pose->ankle_flex[s] = -a;
    pose->ankle_inv[s] = -sg * b;
    // toes: R_toes/foot = Ry(-toe)
    mul_tn(rel, A[3], A[4]);
    euler_yxz(rel, &a, &b, &c);
    pose->toe_flex[s] = -a;
  }
  pose->phase = 0;  // a clip has no gait cycle
  return CT_OK;
}

ct_status ct_bvhcoach_pose_fn(const void* src, double t, ct_gait_pose* pose) {
  return ct_bvhcoach_pose((const ct_bvhcoach*)src, t, pose);
}
