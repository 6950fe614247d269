// ct_bvhcalib.c: the anatomical frames of the BVH coach (ct_bvhcoach_int.h), each a constant
// rotation C_s in the frame of the joint that carries segment s, calibrated on the clip's own
// frames after its start, so that no rest pose, standing frame or joint axis convention of the
// file is assumed (docs/coach-bvh.md, "Anatomical frames"):
//   - feet and toes: x along the foot (ankle to toe), z up, at the frames where the foot is
//     still and flat (the clip's stance frames);
//   - pelvis and thorax: y along the hip (shoulder) line, z the file's up made orthogonal to
//     it, at the same frames (both feet's);
//   - thigh and shank: z along the bone, y the knee's axis (thigh x shank) at the frames where
//     the knee is flexed.
// A mean of rotations is the normalised mean of their quaternions (ctu_mat3_quat_accumulate).
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/math/ct_mat3.h"
#include "ct/math/ct_sort.h"
#include "ct_bvhcoach_int.h"

static void sub3(double o[3], const double a[3], const double b[3]) {
  for (int i = 0; i < 3; i++) o[i] = a[i] - b[i];
}

static int unit3(double v[3]) {
  double n = ctu_vec3_norm(v);
  if (!(n > 1e-12)) return 0;
  for (int i = 0; i < 3; i++) v[i] /= n;
  return 1;
}

int ct_bvhcoach_frame_from(double out[9], const double x_in[3], const double z_in[3]) {
  double z[3], x[3], y[3], d;
  memcpy(z, z_in, sizeof(z));
  if (!unit3(z)) return 0;
  d = ctu_vec3_dot(x_in, z);
  for (int i = 0; i < 3; i++) x[i] = x_in[i] - d * z[i];
  if (!unit3(x)) return 0;
  ctu_vec3_cross(y, z, x);
  for (int i = 0; i < 3; i++) {
    out[3 * i] = x[i];
    out[3 * i + 1] = y[i];
    out[3 * i + 2] = z[i];
  }
  return 1;
}

// ---------------------------------------------------------------- the frames of the clip

// per frame after t0: the sites of each leg and the shoulders (file units)
typedef struct calib_ {
  int f0, nf;
  double (*hip)[2][3], (*knee)[2][3], (*ankle)[2][3], (*tip)[2][3], (*sh)[2][3];
  unsigned char *flat[2], *bent[2];
} calib;

static void calib_free(calib* c) {
  free(c->hip);
  free(c->knee);
  free(c->ankle);
  free(c->tip);
  free(c->sh);
  for (int s = 0; s < 2; s++) {
    free(c->flat[s]);
    free(c->bent[s]);
  }
}

static ct_status calib_alloc(calib* c, int nf) {
  size_t n = (size_t)nf;
  memset(c, 0, sizeof(*c));
  c->nf = nf;
  c->hip = malloc(n * sizeof(*c->hip));
  c->knee = malloc(n * sizeof(*c->knee));
  c->ankle = malloc(n * sizeof(*c->ankle));
  c->tip = malloc(n * sizeof(*c->tip));
  c->sh = malloc(n * sizeof(*c->sh));
  for (int s = 0; s < 2; s++) {
    c->flat[s] = calloc(n, 1);
    c->bent[s] = calloc(n, 1);
  }
  if (!c->hip || !c->knee || !c->ankle || !c->tip || !c->sh || !c->flat[0] || !c->flat[1] ||
      !c->bent[0] || !c->bent[1]) {
    calib_free(c);
    return CT_ERR_NOMEM;
  }
  return CT_OK;
}

// the sites at every frame
static void sites(const ct_bvhcoach* bc, calib* c, double R[][9], double p[][3]) {
  const ct_bvh* b = bc->bvh;
  const ct_bvhskel* sk = &bc->skel;
  for (int k = 0; k < c->nf; k++) {
    ct_bvh_global(b, (c->f0 + k) * b->frame_time, CT_BVH_LINEAR, R, p);
    for (int s = 0; s < 2; s++) {
      memcpy(c->hip[k][s], p[bc->j_thigh[s]], sizeof(double[3]));
      memcpy(c->knee[k][s], p[bc->j_knee[s]], sizeof(double[3]));
      memcpy(c->ankle[k][s], p[bc->j_ankle[s]], sizeof(double[3]));
      ct_bvhskel_point(b, sk->tip[s], (const double(*)[9])R, (const double(*)[3])p, c->tip[k][s]);
      if (bc->has_upper) memcpy(c->sh[k][s], p[bc->j_shoulder[s]], sizeof(double[3]));
    }
  }
}

// the pitch of the foot (deg, the ankle above the toe positive) and its speed (leg lengths
// per s: the faster of ankle and tip over a central window) at frame k
static void foot_state(const ct_bvhcoach* bc, const calib* c, int s, int k, double* pitch,
                       double* speed) {
  const double dt = bc->bvh->frame_time;
  int h = (int)lround(CT_BVHCALIB_WINDOW / dt), a, z;
  double d[3], v1[3], v2[3], len;
  if (h < 1) h = 1;
  a = k - h < 0 ? 0 : k - h;
  z = k + h >= c->nf ? c->nf - 1 : k + h;
  sub3(d, c->ankle[k][s], c->tip[k][s]);
  len = sqrt(ctu_vec3_dot(d, d));
  *pitch = len > 0 ? asin(fmax(-1, fmin(1, ctu_vec3_dot(d, bc->up) / len))) * 180 / CT_PI : 0;
  sub3(v1, c->ankle[z][s], c->ankle[a][s]);
  sub3(v2, c->tip[z][s], c->tip[a][s]);
  *speed = z > a ? fmax(sqrt(ctu_vec3_dot(v1, v1)), sqrt(ctu_vec3_dot(v2, v2))) / ((z - a) * dt * bc->bvh_leg) : 0;
}

// the flat frames of foot s: still, and within CT_BVHCALIB_PITCH of the still frames' median
// pitch; with no still frame, the slowest frames. Returns the count.
static int flat_frames(ct_bvhcoach* bc, calib* c, int s) {
  double* pitch = malloc(sizeof(double) * (size_t)c->nf);
  double* speed = malloc(sizeof(double) * (size_t)c->nf);
  double* tmp = malloc(sizeof(double) * (size_t)c->nf);
  double cut = CT_BVHCALIB_STILL, med;
  int n = 0, m = 0;
  if (!pitch || !speed || !tmp) goto end;
  for (int k = 0; k < c->nf; k++) foot_state(bc, c, s, k, &pitch[k], &speed[k]);
  for (int k = 0; k < c->nf; k++) m += speed[k] <= cut;
  bc->stance_fallback[s] = m < 3;
  if (m < 3) {  // no still foot: the slowest frames
    int want = (int)ceil(CT_BVHCALIB_SLOWEST * c->nf);
    memcpy(tmp, speed, sizeof(double) * (size_t)c->nf);
    ctu_sort(tmp, c->nf);
    cut = tmp[(want < 3 ? 3 : want) > c->nf ? c->nf - 1 : (want < 3 ? 3 : want) - 1];
  }
  m = 0;
  for (int k = 0; k < c->nf; k++)
    if (speed[k] <= cut) tmp[m++] = pitch[k];
  ctu_sort(tmp, m);
  med = m ? tmp[m / 2] : 0;
  for (int k = 0; k < c->nf; k++) {
    c->flat[s][k] = speed[k] <= cut && fabs(pitch[k] - med) <= CT_BVHCALIB_PITCH;
    n += c->flat[s][k];
  }
end:
  free(pitch);
  free(speed);
  free(tmp);
  return n;
}

// the frames where knee s is flexed more than CT_BVHCALIB_KNEE
static int bent_frames(calib* c, int s) {
  int n = 0;
  for (int k = 0; k < c->nf; k++) {
    double t[3], h[3], cs;
    sub3(t, c->knee[k][s], c->hip[k][s]);
    sub3(h, c->ankle[k][s], c->knee[k][s]);
    cs = ctu_vec3_dot(t, h) / (sqrt(ctu_vec3_dot(t, t) * ctu_vec3_dot(h, h)) + 1e-300);
    c->bent[s][k] = acos(fmax(-1, fmin(1, cs))) * 180 / CT_PI > CT_BVHCALIB_KNEE;
    n += c->bent[s][k];
  }
  return n;
}

// ---------------------------------------------------------------- the means

typedef struct sums_ {
  double pelvis[4], torso[4], foot[2][4], toe[2][4];  // quaternion sums
  int npelvis, ntorso, nfoot[2];
  double zt[2][3], zs[2][3], yt[2][3], ys[2][3], lt[2][3], ls[2][3];  // vectors in carriers
  double yref[2][3];   // the knee's axis in the thigh's carrier at its first bent frame
  int nway[2][2];      // bent frames whose axis agrees with yref (0), is opposite to it (1)
} sums;

// v (world) in the frame R, added to acc
static void add_local(double acc[3], const double R[9], const double v[3]) {
  double l[3];
  ctu_mat3_mul_tv(l, R, v);
  for (int i = 0; i < 3; i++) acc[i] += l[i];
}

// the level frame of a left-right line (right point a, left point b): y along it, z up
static int level_frame(double A[9], const double a[3], const double b[3], const double up[3]) {
  double y[3], z[3], x[3], k;
  sub3(y, b, a);
  if (!unit3(y)) return 0;
  k = ctu_vec3_dot(up, y);
  for (int i = 0; i < 3; i++) z[i] = up[i] - k * y[i];
  ctu_vec3_cross(x, y, z);
  return ct_bvhcoach_frame_from(A, x, z);
}

static void accumulate(const ct_bvhcoach* bc, const calib* c, int k, const double R[][9],
                       sums* m) {
  const double* up = bc->up;
  double A[9], L[9], v[3], x[3], n[3], t[3], h[3];
  int flat = c->flat[0][k] || c->flat[1][k];
  if (flat && level_frame(A, c->hip[k][0], c->hip[k][1], up)) {
    ctu_mat3_mul_tn(L, R[bc->j_pelvis], A);
    m->npelvis = ctu_mat3_quat_accumulate(m->pelvis, L, m->npelvis);
  }
  if (flat && bc->has_upper && level_frame(A, c->sh[k][0], c->sh[k][1], up)) {
    ctu_mat3_mul_tn(L, R[bc->j_torso], A);
    m->ntorso = ctu_mat3_quat_accumulate(m->torso, L, m->ntorso);
  }
  sub3(v, c->hip[k][1], c->hip[k][0]);
  unit3(v);
  for (int s = 0; s < 2; s++) {
    sub3(t, c->knee[k][s], c->hip[k][s]);
    sub3(h, c->ankle[k][s], c->knee[k][s]);
    ctu_vec3_cross(n, t, h);
    for (int i = 0; i < 3; i++) {
      t[i] = -t[i];
      h[i] = -h[i];
    }
    if (unit3(t)) add_local(m->zt[s], R[bc->c_thigh[s]], t);
    if (unit3(h)) add_local(m->zs[s], R[bc->c_shank[s]], h);
    if (c->flat[s][k]) {  // the hip line while the foot is flat: the fallback knee axis
      add_local(m->lt[s], R[bc->c_thigh[s]], v);
      add_local(m->ls[s], R[bc->c_shank[s]], v);
    }
    if (c->bent[s][k] && unit3(n)) {
      double l[3];
      ctu_mat3_mul_tv(l, R[bc->c_thigh[s]], n);
      if (m->nway[s][0] + m->nway[s][1] == 0) memcpy(m->yref[s], l, sizeof(l));
      m->nway[s][ctu_vec3_dot(l, m->yref[s]) < 0]++;
      add_local(m->yt[s], R[bc->c_thigh[s]], n);
      add_local(m->ys[s], R[bc->c_shank[s]], n);
    }
    if (c->flat[s][k]) {
      sub3(x, c->tip[k][s], c->ankle[k][s]);
      if (!ct_bvhcoach_frame_from(A, x, up)) continue;
      ctu_mat3_mul_tn(L, R[bc->c_foot[s]], A);
      m->nfoot[s] = ctu_mat3_quat_accumulate(m->foot[s], L, m->nfoot[s]);
      if (bc->j_toe[s] >= 0) {
        ctu_mat3_mul_tn(L, R[bc->j_toe[s]], A);
        ctu_mat3_quat_accumulate(m->toe[s], L, 0);
      }
    }
  }
}

// z along the mean bone, y the mean knee axis (or the hip line), x = y cross z
static int bone_frame(double C[9], const double z[3], const double y[3]) {
  double x[3];
  ctu_vec3_cross(x, y, z);
  return ct_bvhcoach_frame_from(C, x, z);
}

// why the thigh's or shank's frame of side k could not be built: a bone with no direction, a
// knee that bends both ways (its axes cancel: no human knee, often a quadruped's leg), or a
// straight knee whose fallback axis, the hip line, has none either
static void knee_error(const ct_bvhcoach* bc, const sums* m, int k, char* err, int err_sz) {
  const ct_bvh* b = bc->bvh;
  const char* role = ct_bvhrole_names[CT_BVHROLE_LEG(k, CT_BVHLEG_KNEE)];
  const char *hip = b->joint[bc->j_thigh[k]].name, *knee = b->joint[bc->j_knee[k]].name;
  const char* ankle = b->joint[bc->j_ankle[k]].name;
  if (!(ctu_vec3_norm(m->zt[k]) > 1e-12) || !(ctu_vec3_norm(m->zs[k]) > 1e-12))
    snprintf(err, (size_t)err_sz, "%s: %s '%s': the thigh ('%s' to '%s') or the shank ('%s' to "
             "'%s') has no direction: its two joints are at one place; name the leg's joints in "
             "coach.bvh_map", b->file, role, knee, hip, knee, knee, ankle);
  else if (bc->n_knee[k] > 0)
    snprintf(err, (size_t)err_sz, "%s: %s '%s' bends both ways: of the %d frames where it bends "
             "more than %.0f deg, %d bend one way and %d the other (about its axis in the thigh "
             "'%s'), so the knee has no axis; a human knee bends one way only%s: if the legs found "
             "('%s' and '%s') are not the ones to follow, name the legs' joints in coach.bvh_map "
             "(right_thigh, right_knee, right_ankle, left_...)", b->file, role, knee,
             m->nway[k][0] + m->nway[k][1], CT_BVHCALIB_KNEE, m->nway[k][0], m->nway[k][1], hip,
             bc->skel.warnings & (1u << CT_BVHWARN_FOUR_LEGS)
                 ? " (and the skeleton looks like a quadruped's: warning four_legs)" : "",
             b->joint[bc->j_thigh[0]].name, b->joint[bc->j_thigh[1]].name);
  else
    snprintf(err, (size_t)err_sz, "%s: %s '%s' never bends more than %.0f deg and the hip line "
             "at the flat frames gives the thigh and shank no axis either; name the leg's joints "
             "in coach.bvh_map", b->file, role, knee, CT_BVHCALIB_KNEE);
}

ct_status ct_bvhcoach_calibrate(ct_bvhcoach* bc, char* err, int err_sz) {
  const ct_bvh* b = bc->bvh;
  double(*R)[9] = malloc(sizeof(double[9]) * (size_t)b->njoint);
  double(*p)[3] = malloc(sizeof(double[3]) * (size_t)b->njoint);
  int f0 = (int)ceil(bc->t0 / b->frame_time - 1e-9);
  calib c;
  sums m;
  ct_status s = CT_ERR_NOMEM;
  if (f0 > b->nframe - 1) f0 = b->nframe - 1;
  if (!R || !p || calib_alloc(&c, b->nframe - f0) != CT_OK) {
    free(R);
    free(p);
    return CT_ERR_NOMEM;
  }
  c.f0 = f0;
  memset(&m, 0, sizeof(m));
  sites(bc, &c, R, p);
  for (int k = 0; k < 2; k++) {
    bc->n_stance[k] = flat_frames(bc, &c, k);
    bc->n_knee[k] = bent_frames(&c, k);
  }
  for (int k = 0; k < c.nf; k++) {
    ct_bvh_global(b, (f0 + k) * b->frame_time, CT_BVH_LINEAR, R, p);
    accumulate(bc, &c, k, (const double(*)[9])R, &m);
  }
  ctu_mat3_from_quat(bc->C_pelvis, m.pelvis);
  ctu_mat3_from_quat(bc->C_torso, m.torso);
  s = CT_OK;
  for (int k = 0; k < 2 && s == CT_OK; k++) {
    ctu_mat3_from_quat(bc->C_foot[k], m.foot[k]);
    ctu_mat3_from_quat(bc->C_toe[k], m.toe[k]);
    if (!bone_frame(bc->C_thigh[k], m.zt[k], bc->n_knee[k] ? m.yt[k] : m.lt[k]) ||
        !bone_frame(bc->C_shank[k], m.zs[k], bc->n_knee[k] ? m.ys[k] : m.ls[k])) {
      knee_error(bc, &m, k, err, err_sz);
      s = CT_ERR_MODEL;
    }
    if (s == CT_OK && (m.nfoot[k] == 0 || m.npelvis == 0)) {
      snprintf(err, (size_t)err_sz, "%s: joint '%s': the foot has no direction at its stance "
               "frames", b->file, b->joint[bc->j_ankle[k]].name);
      s = CT_ERR_MODEL;
    }
  }
  calib_free(&c);
  free(R);
  free(p);
  return s;
}

int ct_bvhcoach_flat_frames(const ct_bvhcoach* bc, int side, unsigned char* flat, int n) {
  const ct_bvh* b;
  double(*R)[9], (*p)[3];
  int f0, count = -1;
  ct_bvhcoach tmp;
  calib c;
  if (!bc || !bc->bvh || side < 0 || side > 1 || !flat) return -1;
  b = bc->bvh;
  f0 = (int)ceil(bc->t0 / b->frame_time - 1e-9);
  if (f0 > b->nframe - 1) f0 = b->nframe - 1;
  if (n < b->nframe - f0) return -1;
  R = malloc(sizeof(double[9]) * (size_t)b->njoint);
  p = malloc(sizeof(double[3]) * (size_t)b->njoint);
  if (R && p && calib_alloc(&c, b->nframe - f0) == CT_OK) {
    c.f0 = f0;
    tmp = *bc;  // flat_frames records its fallback in the coach
    sites(&tmp, &c, R, p);
    count = flat_frames(&tmp, &c, side);
    memcpy(flat, c.flat[side], (size_t)c.nf);
    calib_free(&c);
  }
  free(R);
  free(p);
  return count;
}

int ct_bvhcoach_fit_ground(ct_bvhcoach* bc) {
  const ct_bvh* b = bc->bvh;
  const double* u = bc->skel.up;
  double e1[3] = {0, 0, 0}, e2[3], m[2] = {0, 0}, S[3] = {0, 0, 0}, dir[2], md[4] = {0},
         mh[4] = {0}, sdh = 0, sdd = 0, alpha, lo = INFINITY, hi = -INFINITY, n[3], nn;
  int first = (int)ceil(bc->t0 / b->frame_time - 1e-9), nf = b->nframe - first, np = 0,
      cnt[4] = {0};
  unsigned char* flat = NULL;
  double(*R)[9] = malloc(sizeof(double[9]) * (size_t)b->njoint);
  double(*p)[3] = malloc(sizeof(double[3]) * (size_t)b->njoint);
  double(*pt)[4] = nf > 0 ? malloc(sizeof(double[4]) * (size_t)(4 * nf)) : NULL;  // a, b, h, kind
  if (nf < 1 || !R || !p || !pt || !(flat = (unsigned char*)malloc((size_t)nf))) {
    free(R), free(p), free(pt);
    return 0;
  }
  e1[(bc->skel.up_axis + 1) % 3] = 1;  // the file's horizontal axes
  ctu_vec3_cross(e2, u, e1);
  for (int s = 0; s < 2; s++) {
    if (ct_bvhcoach_flat_frames(bc, s, flat, nf) <= 0) continue;
    for (int k = 0; k < nf; k++) {
      double q[2][3];
      if (!flat[k]) continue;
      ct_bvh_global(b, (first + k) * b->frame_time, CT_BVH_LINEAR, R, p);
      memcpy(q[0], p[bc->j_ankle[s]], sizeof(q[0]));
      if (bc->j_toe[s] >= 0) memcpy(q[1], p[bc->j_toe[s]], sizeof(q[1]));
      else ct_bvhskel_point(b, bc->skel.tip[s], (const double(*)[9])R, (const double(*)[3])p, q[1]);
      for (int j = 0; j < 2; j++) {
        pt[np][0] = ctu_vec3_dot(q[j], e1), pt[np][1] = ctu_vec3_dot(q[j], e2);
        pt[np][2] = ctu_vec3_dot(q[j], u), pt[np][3] = 2 * s + j;
        m[0] += pt[np][0], m[1] += pt[np][1];
        np++;
      }
    }
  }
  free(R), free(p), free(flat);
  if (np < 40) {
    free(pt);
    return 0;
  }
  // the tilt along the stance points' widest direction only: across a straight walk they
  // spread a few centimetres, too little to tell a tilt from a foot's roll
  m[0] /= np, m[1] /= np;
  for (int k = 0; k < np; k++) {
    double da = pt[k][0] - m[0], db = pt[k][1] - m[1];
    S[0] += da * da, S[1] += da * db, S[2] += db * db;
  }
  {
    double th = 0.5 * atan2(2 * S[1], S[0] - S[2]);
    dir[0] = cos(th), dir[1] = sin(th);
  }
  // h = alpha d + gamma_{side, joint}: alpha is the slope pooled within the four groups,
  // sum (d - mean_g d)(h - mean_g h) / sum (d - mean_g d)^2 (each group's own height removed)
  for (int k = 0; k < np; k++) {
    int g = (int)pt[k][3];
    pt[k][0] = dir[0] * pt[k][0] + dir[1] * pt[k][1];  // a: the position along dir
    lo = fmin(lo, pt[k][0]), hi = fmax(hi, pt[k][0]);
    cnt[g]++, md[g] += pt[k][0], mh[g] += pt[k][2];
  }
  for (int g = 0; g < 4; g++) {
    if (cnt[g] == 0) {  // a side without stance frames: no fit
      free(pt);
      return 0;
    }
    md[g] /= cnt[g], mh[g] /= cnt[g];
  }
  for (int k = 0; k < np; k++) {
    int g = (int)pt[k][3];
    sdh += (pt[k][0] - md[g]) * (pt[k][2] - mh[g]);
    sdd += (pt[k][0] - md[g]) * (pt[k][0] - md[g]);
  }
  free(pt);
  if (!(hi - lo >= bc->bvh_leg) || !(sdd > 0)) return 0;
  alpha = sdh / sdd;
  for (int i = 0; i < 3; i++) n[i] = u[i] - alpha * (dir[0] * e1[i] + dir[1] * e2[i]);
  nn = ctu_vec3_norm(n);
  if (!(nn > 0) || acos(fmin(1, 1 / nn)) * 180 / CT_PI > CT_BVHCOACH_GROUND_MAX_DEG) return 0;
  for (int i = 0; i < 3; i++) bc->up[i] = n[i] / nn;
  bc->ground_tilt_deg = acos(fmin(1, ctu_vec3_dot(bc->up, u))) * 180 / CT_PI;
  return 1;
}
