#include "ct/motion/ct_bvhcoach.h"

#include "ct_bvhcoach_int.h"

#include "ct/base/ct_clock.h"
#include "ct/math/ct_mat3.h"
#include "ct/math/ct_sort.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

ct_bvhcoach_def ct_default_bvhcoach_def(void) {
  ct_bvhcoach_def d;
  memset(&d, 0, sizeof(d));
  d.start = CT_BVHCOACH_START_AUTO;
  d.leg_length = CT_GAIT_HT_RATIO * 1.75;
  d.interp = CT_BVH_SLERP;
  d.skel = ct_default_bvhskel_def();
  return d;
}

// ---------------------------------------------------------------- small 3x3 helpers (row major;
// the products are ct_mat3's)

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

// R = Ry(a) Rz(b) Rx(c)
static void euler_yzx(const double R[9], double* a, double* b, double* c) {
  double s = R[3];
  *b = asin(s > 1 ? 1 : s < -1 ? -1 : s);
  *a = atan2(-R[6], R[0]);
  *c = atan2(-R[5], R[4]);
}

// out = R_a1(x1) R_a2(x2) R_a3(x3)
static void compose3(double out[9], int a1, double x1, int a2, double x2, int a3, double x3) {
  double A[9], B[9];
  ctu_mat3_axis(out, a1, x1);
  ctu_mat3_axis(A, a2, x2);
  ctu_mat3_axis(B, a3, x3);
  ctu_mat3_mul(out, out, A);
  ctu_mat3_mul(out, out, B);
}

// the upper body's angles from the clip's global frames R and positions p and the pelvis's
// anatomical frame Ap (both in the file's world): the thorax relative to the pelvis,
// Ry(lumbar) Rz(-thorax) Rx(lateral bend, dropped); each shoulder's flexion, the upper arm's
// direction projected on the thorax's sagittal plane; each elbow's flexion, the angle between
// the two arm bones (shoulder to elbow, elbow to wrist: joints in between are composed in)
static void upper_pose(const ct_bvhcoach* bc, const double R[][9], const double p[][3],
                       const double Ap[9], ct_gait_pose* pose) {
  double At[9], rel[9], a, bb, c;
  ctu_mat3_mul(At, R[bc->j_torso], bc->C_torso);
  ctu_mat3_mul_tn(rel, Ap, At);
  euler_yzx(rel, &a, &bb, &c);
  pose->trunk_tilt = a;
  pose->thorax_torsion = -bb;
  for (int s = 0; s < 2; s++) {
    double u[3], f[3], ut[3], d;
    for (int i = 0; i < 3; i++) {
      u[i] = p[bc->j_elbow[s]][i] - p[bc->j_shoulder[s]][i];
      f[i] = p[bc->j_wrist[s]][i] - p[bc->j_elbow[s]][i];
    }
    ctu_mat3_mul_tv(ut, At, u);  // in the thorax's frame
    pose->shoulder_flex[s] = atan2(ut[0], -ut[2]);
    d = (u[0] * f[0] + u[1] * f[1] + u[2] * f[2]) / (ctu_vec3_norm(u) * ctu_vec3_norm(f));
    pose->elbow_flex[s] = acos(d > 1 ? 1 : d < -1 ? -1 : d);
  }
}

// ---------------------------------------------------------------- init

// the roles of the skeleton into the coach's joint indices
static void take_roles(ct_bvhcoach* bc) {
  const ct_bvhskel* sk = &bc->skel;
  bc->j_pelvis = sk->joint[CT_BVHROLE_PELVIS];
  for (int s = 0; s < 2; s++) {
    bc->j_thigh[s] = sk->joint[CT_BVHROLE_LEG(s, CT_BVHLEG_THIGH)];
    bc->j_knee[s] = sk->joint[CT_BVHROLE_LEG(s, CT_BVHLEG_KNEE)];
    bc->j_ankle[s] = sk->joint[CT_BVHROLE_LEG(s, CT_BVHLEG_ANKLE)];
    bc->j_toe[s] = sk->joint[CT_BVHROLE_LEG(s, CT_BVHLEG_TOE)];
    bc->c_thigh[s] = sk->carrier[CT_BVHROLE_LEG(s, CT_BVHLEG_THIGH)];
    bc->c_shank[s] = sk->carrier[CT_BVHROLE_LEG(s, CT_BVHLEG_KNEE)];
    bc->c_foot[s] = sk->carrier[CT_BVHROLE_LEG(s, CT_BVHLEG_ANKLE)];
    bc->j_shoulder[s] = sk->joint[CT_BVHROLE_ARM(s, CT_BVHARM_SHOULDER)];
    bc->j_elbow[s] = sk->joint[CT_BVHROLE_ARM(s, CT_BVHARM_ELBOW)];
    bc->j_wrist[s] = sk->joint[CT_BVHROLE_ARM(s, CT_BVHARM_WRIST)];
  }
  bc->j_torso = sk->joint[CT_BVHROLE_TRUNK];
  bc->has_upper = sk->has_upper;
}

// the world: z the file's up, x the mean walking direction (the hip joints' midpoint from t0
// to the end of the clip, made horizontal), else where the feet point at t0; y = z x x
static void init_world(ct_bvhcoach* bc) {
  const ct_bvh* b = bc->bvh;
  const double* up = bc->up;
  double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3], end[3], x[3], y[3], k, n;
  ct_bvh_global(b, ct_bvh_duration(b), bc->def.interp, R, p);
  for (int i = 0; i < 3; i++) end[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]);
  ct_bvh_global(b, bc->t0, bc->def.interp, R, p);
  for (int i = 0; i < 3; i++) {
    bc->origin[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]);
    x[i] = end[i] - bc->origin[i];
  }
  k = ctu_vec3_dot(x, up);
  for (int i = 0; i < 3; i++) x[i] -= k * up[i];
  n = ctu_vec3_norm(x);
  if (!(n > 0.1 * bc->bvh_leg)) {  // hardly any progression: the feet's direction
    memcpy(x, bc->skel.facing, sizeof(x));
    n = ctu_vec3_norm(x);
  }
  for (int i = 0; i < 3; i++) x[i] = n > 0 ? x[i] / n : (i == (bc->skel.up_axis + 1) % 3);
  ctu_vec3_cross(y, up, x);
  for (int i = 0; i < 3; i++) {
    bc->world[i] = x[i];
    bc->world[3 + i] = y[i];
    bc->world[6 + i] = up[i];
  }
  // the heading: the walking direction's angle about up from the file's horizontal axis
  // nearest to where the feet point at t0 (+Z for the CMU conversions)
  {
    const double* fa = bc->skel.facing;
    double f[3] = {0, 0, 0}, fx[3];
    int a = bc->skel.up_axis == 0 ? 1 : 0;
    for (int i = 0; i < 3; i++)
      if (i != bc->skel.up_axis && fabs(fa[i]) > fabs(fa[a])) a = i;
    f[a] = fa[a] >= 0 ? 1 : -1;
    ctu_vec3_cross(fx, f, x);
    bc->heading = atan2(ctu_vec3_dot(fx, up), ctu_vec3_dot(x, f));
  }
}

static void angle_refs(ct_bvhcoach* bc);  // below, with the pose

ct_status ct_bvhcoach_init(ct_bvhcoach* bc, const ct_bvh* bvh, const ct_bvhcoach_def* def,
                           char* err, int err_sz) {
  ct_status s;
  if (!bc || !bvh || !def || !bvh->data) return CT_ERR_ARG;
  memset(bc, 0, sizeof(*bc));
  bc->bvh = bvh;
  bc->def = *def;
  if (!(def->leg_length > 0)) {
    snprintf(err, (size_t)err_sz, "bvh coach: leg_length = %g must be positive", def->leg_length);
    return CT_ERR_RANGE;
  }
  if ((s = ct_bvhskel_find(&bc->skel, bvh, &def->skel, err, err_sz)) != CT_OK) return s;
  bc->t0 = def->start == CT_BVHCOACH_START_AUTO ? bc->skel.ref_frames * bvh->frame_time : def->start;
  bc->duration = ct_bvh_duration(bvh) - bc->t0;
  if (!(bc->t0 >= 0) || !(bc->duration > 0)) {
    snprintf(err, (size_t)err_sz, "%s: start = %g s is outside the clip [0, %g) s", bvh->file,
             bc->t0, ct_bvh_duration(bvh));
    return CT_ERR_RANGE;
  }
  take_roles(bc);
  bc->bvh_leg = bc->skel.leg;
  if (!(bc->bvh_leg > 0)) {
    snprintf(err, (size_t)err_sz, "%s: the legs have zero length", bvh->file);
    return CT_ERR_MODEL;
  }
  bc->scale = def->own_size ? ct_bvhskel_units[bc->skel.unit].metres
                            : def->leg_length / bc->bvh_leg;
  memcpy(bc->up, bc->skel.up, sizeof(bc->up));
  init_world(bc);
  if ((s = ct_bvhcoach_calibrate(bc, err, err_sz)) != CT_OK) return s;
  // a capture floor tilted in the file: the world and the frames again on its plane
  if (def->ground == CT_BVHCOACH_GROUND_FIT && ct_bvhcoach_fit_ground(bc)) {
    init_world(bc);
    if ((s = ct_bvhcoach_calibrate(bc, err, err_sz)) != CT_OK) return s;
  }
  angle_refs(bc);
  return CT_OK;
}

// ---------------------------------------------------------------- the pose

// the pose's angle fields, as one list (CT_BVHCOACH_NANGLE)
static int angle_fields(ct_gait_pose* p, double** f) {
  int n = 0;
  f[n++] = &p->pelvis_tilt;
  f[n++] = &p->pelvis_list;
  f[n++] = &p->pelvis_torsion;
  f[n++] = &p->trunk_tilt;
  f[n++] = &p->thorax_torsion;
  for (int s = 0; s < 2; s++) {
    f[n++] = &p->hip_flex[s];
    f[n++] = &p->hip_abd[s];
    f[n++] = &p->hip_rot[s];
    f[n++] = &p->knee_flex[s];
    f[n++] = &p->ankle_flex[s];
    f[n++] = &p->ankle_inv[s];
    f[n++] = &p->toe_flex[s];
    f[n++] = &p->shoulder_flex[s];
    f[n++] = &p->elbow_flex[s];
  }
  return n;
}

// the pose at t (clamped) with each angle as its decomposition gives it, in (-pi, pi]
static void raw_pose(const ct_bvhcoach* bc, double t, ct_gait_pose* pose) {
  double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  double Ap[9], A[5][9], rel[9], mid[3], a, b, c;
  if (t < 0) t = 0;
  if (t > bc->duration) t = bc->duration;
  ct_bvh_global(bc->bvh, bc->t0 + t, bc->def.interp, R, p);
  memset(pose, 0, sizeof(*pose));

  // the pelvis: the hip joints' midpoint, scaled, in our world
  for (int i = 0; i < 3; i++)
    mid[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]) - bc->origin[i];
  ctu_mat3_mul_v(pose->pelvis_pos, bc->world, mid);
  for (int i = 0; i < 3; i++) pose->pelvis_pos[i] *= bc->scale;
  ctu_mat3_mul(Ap, R[bc->j_pelvis], bc->C_pelvis);
  ctu_mat3_mul(A[0], bc->world, Ap);
  // R_pelvis = Rz(-torsion) Rx(list) Ry(tilt)
  euler_zxy(A[0], &a, &b, &c);
  pose->pelvis_torsion = -a;
  pose->pelvis_list = b;
  pose->pelvis_tilt = c;
  if (bc->has_upper) upper_pose(bc, (const double(*)[9])R, (const double(*)[3])p, Ap, pose);
  else pose->trunk_tilt = -pose->pelvis_tilt;  // no upper body in the clip: kept upright

  for (int s = 0; s < 2; s++) {
    const double sg = s == CT_RIGHT ? -1.0 : 1.0;  // mirrored axes: -x / +x, -z / +z
    // the segments' anatomical frames in the file's world (the world rotation cancels)
    memcpy(A[0], Ap, sizeof(A[0]));
    ctu_mat3_mul(A[1], R[bc->c_thigh[s]], bc->C_thigh[s]);
    ctu_mat3_mul(A[2], R[bc->c_shank[s]], bc->C_shank[s]);
    ctu_mat3_mul(A[3], R[bc->c_foot[s]], bc->C_foot[s]);
    // hip: R_thigh/pelvis = Ry(-flex) Rx(sg abd) Rz(sg rot)
    ctu_mat3_mul_tn(rel, A[0], A[1]);
    euler_yxz(rel, &a, &b, &c);
    pose->hip_flex[s] = -a;
    pose->hip_abd[s] = sg * b;
    pose->hip_rot[s] = sg * c;
    // knee: R_shank/thigh = Ry(+knee) (its other two angles are dropped)
    ctu_mat3_mul_tn(rel, A[1], A[2]);
    euler_yxz(rel, &a, &b, &c);
    pose->knee_flex[s] = a;
    // ankle: R_foot/shank = Ry(-flex) Rx(-sg inv) (the rotation about the leg is dropped)
    ctu_mat3_mul_tn(rel, A[2], A[3]);
    euler_yxz(rel, &a, &b, &c);
    pose->ankle_flex[s] = -a;
    pose->ankle_inv[s] = -sg * b;
    // toes: R_toes/foot = Ry(-toe); a foot without a toe joint keeps the toes at 0
    if (bc->j_toe[s] >= 0) {
      ctu_mat3_mul(A[4], R[bc->j_toe[s]], bc->C_toe[s]);
      ctu_mat3_mul_tn(rel, A[3], A[4]);
      euler_yxz(rel, &a, &b, &c);
      pose->toe_flex[s] = -a;
    }
  }
  pose->phase = 0;  // a clip has no gait cycle
}

// each angle's reference: the middle of the arc its values cover over the clip's frames after
// t0, the opposite of the middle of the widest gap between them on the circle, so that the
// cut at reference +- pi lies where the clip never goes (a hip flexed from -178.8 to 175.2 deg
// is taken at 181.2, not cut); 0 when the clip's frames cannot be held (no memory)
static void angle_refs(ct_bvhcoach* bc) {
  const double dt = bc->bvh->frame_time;
  const int nf = (int)floor(bc->duration / dt + 1e-9) + 1;
  double* v = malloc(sizeof(double) * CT_BVHCOACH_NANGLE * (size_t)nf);
  double* f[CT_BVHCOACH_NANGLE];
  ct_gait_pose p;
  int n = angle_fields(&p, f);
  if (!v) return;
  for (int k = 0; k < nf; k++) {
    raw_pose(bc, k * dt, &p);
    for (int i = 0; i < n; i++) v[(size_t)i * (size_t)nf + (size_t)k] = *f[i];
  }
  for (int i = 0; i < n; i++) {
    double* a = v + (size_t)i * (size_t)nf;
    double gap, cut;
    ctu_sort(a, nf);
    gap = a[0] + 2 * CT_PI - a[nf - 1];  // the gap across +-pi
    cut = a[nf - 1] + 0.5 * gap;
    for (int k = 1; k < nf; k++)
      if (a[k] - a[k - 1] > gap) {
        gap = a[k] - a[k - 1];
        cut = a[k - 1] + 0.5 * gap;
      }
    bc->angle_ref[i] = remainder(cut + CT_PI, 2 * CT_PI);
  }
  free(v);
}

ct_status ct_bvhcoach_pose(const ct_bvhcoach* bc, double t, ct_gait_pose* pose) {
  double* f[CT_BVHCOACH_NANGLE];
  int n;
  if (!bc || !pose || !bc->bvh) return CT_ERR_ARG;
  if (!isfinite(t)) return CT_ERR_NUMERIC;
  raw_pose(bc, t, pose);
  // each angle within pi of its reference: continuous over the clip (an angle whose
  // decomposition wraps at +-pi is unwrapped), unchanged where it is already within pi
  n = angle_fields(pose, f);
  for (int i = 0; i < n; i++) {
    if (*f[i] - bc->angle_ref[i] > CT_PI) *f[i] -= 2 * CT_PI;
    else if (*f[i] - bc->angle_ref[i] < -CT_PI) *f[i] += 2 * CT_PI;
  }
  return CT_OK;
}

ct_status ct_bvhcoach_pose_fn(const void* src, double t, ct_gait_pose* pose) {
  return ct_bvhcoach_pose((const ct_bvhcoach*)src, t, pose);
}

// ---------------------------------------------------------------- the inverse

// the global frame the role joint `role` must have so that its segment's carrier has the
// frame G, the local rotations L of the joints in between (the clip's) kept:
// G = G_role L_1 ... L_carrier, so G_role = G (L_1 ... L_carrier)^T
static void role_frame(const ct_bvh* b, int role, int carrier, const double L[][9],
                       const double G[9], double out[9]) {
  double P[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int j = carrier; j != role && j >= 0; j = b->joint[j].parent) ctu_mat3_mul(P, L[j], P);
  ctu_mat3_mul_nt(out, G, P);
}

// the carriers' new global frames of one leg (thigh, shank, foot, toes) from the pelvis's
// anatomical frame Ap (file world), the pose's angles of side s and the angles the retargeting
// drops, read from the clip's global frames Rg
static void invert_leg(const ct_bvhcoach* bc, int s, const ct_gait_pose* pose,
                       const double Rg[][9], const double Ap[9], double Gc[4][9]) {
  const double sg = s == CT_RIGHT ? -1.0 : 1.0;
  const int toe = bc->j_toe[s] >= 0;
  const int j[4] = {bc->c_thigh[s], bc->c_shank[s], bc->c_foot[s], toe ? bc->j_toe[s] : bc->c_foot[s]};
  const double* C[4] = {bc->C_thigh[s], bc->C_shank[s], bc->C_foot[s], bc->C_toe[s]};
  double A[5][9], An[5][9], rel[9], a, b, c;
  ctu_mat3_mul(A[0], Rg[bc->j_pelvis], bc->C_pelvis);
  for (int k = 0; k < 4; k++) ctu_mat3_mul(A[k + 1], Rg[j[k]], C[k]);
  memcpy(An[0], Ap, sizeof(An[0]));
  // hip: exact, 3 dof
  compose3(rel, 1, -pose->hip_flex[s], 0, sg * pose->hip_abd[s], 2, sg * pose->hip_rot[s]);
  ctu_mat3_mul(An[1], An[0], rel);
  // knee: the clip's off-axis angles b and c kept
  ctu_mat3_mul_tn(rel, A[1], A[2]);
  euler_yxz(rel, &a, &b, &c);
  compose3(rel, 1, pose->knee_flex[s], 0, b, 2, c);
  ctu_mat3_mul(An[2], An[1], rel);
  // ankle: the clip's rotation about the sole normal c kept
  ctu_mat3_mul_tn(rel, A[2], A[3]);
  euler_yxz(rel, &a, &b, &c);
  compose3(rel, 1, -pose->ankle_flex[s], 0, -sg * pose->ankle_inv[s], 2, c);
  ctu_mat3_mul(An[3], An[2], rel);
  // toes: the clip's b and c kept
  ctu_mat3_mul_tn(rel, A[3], A[4]);
  euler_yxz(rel, &a, &b, &c);
  compose3(rel, 1, -pose->toe_flex[s], 0, b, 2, c);
  ctu_mat3_mul(An[4], An[3], rel);
  for (int k = 0; k < 4; k++) ctu_mat3_mul_nt(Gc[k], An[k + 1], C[k]);
}

ct_status ct_bvhcoach_invert(const ct_bvhcoach* bc, double t, const ct_gait_pose* pose,
                             const double (*offset)[3], double R[][9], double root[3]) {
  const ct_bvh* b;
  double Rg[CT_BVH_MAX_JOINTS][9], pg[CT_BVH_MAX_JOINTS][3], pl[CT_BVH_MAX_JOINTS][3];
  double Rn[CT_BVH_MAX_JOINTS][9], q[CT_BVH_MAX_JOINTS][3], Wp[9], Ap[9], mid[3], v[3], G[9];
  signed char set[CT_BVH_MAX_JOINTS];
  if (!bc || !pose || !R || !root || !bc->bvh) return CT_ERR_ARG;
  b = bc->bvh;
  if (!isfinite(t)) return CT_ERR_NUMERIC;
  if (t < 0) t = 0;
  if (t > bc->duration) t = bc->duration;
  ct_bvh_local(b, bc->t0 + t, bc->def.interp, R, pl);  // R: the clip's, kept or replaced
  ct_bvh_global(b, bc->t0 + t, bc->def.interp, Rg, pg);
  memset(set, 0, sizeof(set));

  // the pelvis: its new frame, set on the root (the joints between them kept)
  compose3(Wp, 2, -pose->pelvis_torsion, 0, pose->pelvis_list, 1, pose->pelvis_tilt);
  ctu_mat3_mul_tn(Ap, bc->world, Wp);  // world^T Wp: the pelvis's anatomical frame in the file's world
  ctu_mat3_mul_nt(G, Ap, bc->C_pelvis);
  role_frame(b, 0, bc->j_pelvis, (const double(*)[9])R, G, Rn[0]);
  set[0] = 1;
  // the legs: each role joint's frame from its carrier's (thigh, knee, ankle, toes)
  for (int s = 0; s < 2; s++) {
    double Gc[4][9];
    const int role[4] = {bc->j_thigh[s], bc->j_knee[s], bc->j_ankle[s], bc->j_toe[s]};
    const int carrier[4] = {bc->c_thigh[s], bc->c_shank[s], bc->c_foot[s], bc->j_toe[s]};
    invert_leg(bc, s, pose, (const double(*)[9])Rg, Ap, Gc);
    for (int k = 0; k < 4; k++) {
      if (role[k] < 0) continue;  // no toe joint
      role_frame(b, role[k], carrier[k], (const double(*)[9])R, Gc[k], Rn[role[k]]);
      set[role[k]] = 1;
    }
  }

  // the local rotations, parents first: the set joints' from their new frames, the others
  // kept; then the joints' origins relative to the root's with the given offsets
  for (int j = 0; j < b->njoint; j++) {
    int pa = b->joint[j].parent;
    const double* off = offset ? offset[j] : b->joint[j].offset;
    if (set[j] && pa >= 0) ctu_mat3_mul_tn(R[j], Rn[pa], Rn[j]);
    else if (set[j]) memcpy(R[j], Rn[j], sizeof(R[j]));
    else if (pa >= 0) ctu_mat3_mul(Rn[j], Rn[pa], R[j]);
    else memcpy(Rn[j], R[j], sizeof(Rn[j]));
    if (pa < 0) {
      q[j][0] = q[j][1] = q[j][2] = 0;
      continue;
    }
    for (int i = 0; i < 3; i++) v[i] = off[i] + pl[j][i] - b->joint[j].offset[i];
    ctu_mat3_mul_v(q[j], Rn[pa], v);
    for (int i = 0; i < 3; i++) q[j][i] += q[pa][i];
  }

  // the root: the hip joints' midpoint where the pose puts it
  ctu_mat3_mul_tv(mid, bc->world, pose->pelvis_pos);
  for (int i = 0; i < 3; i++)
    root[i] = bc->origin[i] + mid[i] / bc->scale -
              0.5 * (q[bc->j_thigh[0]][i] + q[bc->j_thigh[1]][i]);
  return CT_OK;
}
