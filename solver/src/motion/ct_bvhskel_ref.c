// ct_bvhskel_ref.c: what the skeleton detection (ct_bvhskel.h) reads off the roles once they
// are found: the leading frames that are a reference pose (a T or A pose, or a pose the next
// frame jumps away from) and the frames where the body settles from it; the file's unit; where
// the feet point at the first frame played.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/motion/ct_gait_pose.h"
#include "ct/math/ct_mat3.h"
#include "ct/math/ct_sort.h"
#include "ct_bvhskel_int.h"

#define REF_MAX_S 0.5        // s: the longest run of reference frames skipped
#define REF_FAST 2.0         // a frame moving this many times the clip's 95th percentile of
                             // speed: a jump from a reference pose, or settling from it
#define REF_ARM_DEG 35.0     // a T or A pose: both upper arms this far from hanging, ...
#define REF_KNEE_DEG 15.0    // ... and both knees straighter than this
#define REF_PAIRS 100        // frame pairs of the speed percentile

const ct_bvhskel_unit ct_bvhskel_units[] = {
    {"metres", 1.0},    {"centimetres", 0.01}, {"millimetres", 0.001}, {"inches", 0.0254},
    {"feet", 0.3048},   {"CMU units", 0.056444},  // (1 / 0.45) x 2.54 cm, the database's FAQ
    {NULL, 0}};

// the joints whose motion relative to the pelvis measures the pose's speed
static int moving_joints(const ct_bvhskel* sk, int* out) {
  int n = 0;
  for (int r = CT_BVHROLE_R_KNEE; r < CT_BVHROLE_N; r++)
    if (r != CT_BVHROLE_TRUNK && r != CT_BVHROLE_L_THIGH && sk->joint[r] >= 0) out[n++] = sk->joint[r];
  return n;
}

// positions relative to the pelvis of the moving joints at frame f (file units)
static void rel_pos(const ct_bvhskel* sk, const ct_bvh* b, int f, const int* js, int n,
                    double R[][9], double p[][3], double* out) {
  const double* pel = NULL;
  ct_sk_world(b, f, R, p);
  pel = p[sk->joint[CT_BVHROLE_PELVIS]];
  for (int k = 0; k < n; k++)
    for (int i = 0; i < 3; i++) out[3 * k + i] = p[js[k]][i] - pel[i];
}

// leg lengths per second of the fastest moving joint from frame f to f + 1
static double speed(const ct_bvhskel* sk, const ct_bvh* b, int f, const int* js, int n,
                    double R[][9], double p[][3]) {
  double a[3 * CT_BVHROLE_N], c[3 * CT_BVHROLE_N], worst = 0;
  rel_pos(sk, b, f, js, n, R, p, a);
  rel_pos(sk, b, f + 1, js, n, R, p, c);
  for (int k = 0; k < n; k++) {
    double v[3] = {c[3 * k] - a[3 * k], c[3 * k + 1] - a[3 * k + 1], c[3 * k + 2] - a[3 * k + 2]};
    worst = fmax(worst, ctu_vec3_norm(v));
  }
  return worst / (b->frame_time * sk->leg);
}

static double angle_deg(const double a[3], const double c[3]) {
  double na = ctu_vec3_norm(a), nc = ctu_vec3_norm(c), cs;
  if (!(na > 0 && nc > 0)) return 0;
  cs = ctu_vec3_dot(a, c) / (na * nc);
  return acos(cs > 1 ? 1 : cs < -1 ? -1 : cs) * 180 / CT_PI;
}

// a T or A pose at frame f: both upper arms far from hanging, both knees straight; *arm the
// smaller arm angle (deg)
static int tpose(const ct_bvhskel* sk, const ct_bvh* b, int f, double R[][9], double p[][3],
                 double* arm) {
  const double down[3] = {-sk->up[0], -sk->up[1], -sk->up[2]};
  double knee = 0;
  *arm = 180;
  if (!sk->has_upper) return 0;
  ct_sk_world(b, f, R, p);
  for (int s = 0; s < 2; s++) {
    const double *sh = p[sk->joint[CT_BVHROLE_ARM(s, 0)]], *el = p[sk->joint[CT_BVHROLE_ARM(s, 1)]];
    const double *hp = p[sk->joint[CT_BVHROLE_LEG(s, 0)]], *kn = p[sk->joint[CT_BVHROLE_LEG(s, 1)]];
    const double* an = p[sk->joint[CT_BVHROLE_LEG(s, 2)]];
    double u[3], t[3], h[3];
    for (int i = 0; i < 3; i++) {
      u[i] = el[i] - sh[i];
      t[i] = kn[i] - hp[i];
      h[i] = an[i] - kn[i];
    }
    *arm = fmin(*arm, angle_deg(u, down));
    knee = fmax(knee, angle_deg(t, h));
  }
  return *arm > REF_ARM_DEG && knee < REF_KNEE_DEG;
}

ct_status ct_bvhskel_ref_frames(ct_bvhskel* sk, const ct_bvh* b) {
  int js[CT_BVHROLE_N], n = moving_joints(sk, js), np = b->nframe - 1, k = 0, shape;
  // frames in REF_MAX_S, at most the clip's (a frame time of a clip made in memory is not
  // bounded by the reader's check)
  int kmax = b->frame_time > REF_MAX_S / b->nframe ? (int)ceil(REF_MAX_S / b->frame_time) : b->nframe;
  double(*R)[9] = malloc(sizeof(double[9]) * (size_t)b->njoint);
  double(*p)[3] = malloc(sizeof(double[3]) * (size_t)b->njoint);
  double med[REF_PAIRS], v0, arm, fast;
  int m = 0;
  sk->ref_frames = 0;
  if (!R || !p) {
    free(R);
    free(p);
    return CT_ERR_NOMEM;
  }
  if (np < 2 || !(sk->leg > 0)) {
    snprintf(sk->ref_why, sizeof(sk->ref_why), "none: the clip has %d frames", b->nframe);
    goto end;
  }
  // the clip's speeds over pairs of frames spread over it, after the first REF_MAX_S where a
  // reference pose could be (over all of a clip shorter than twice that)
  {
    int f0 = np > 2 * kmax ? kmax : 0;
    m = np - f0 < REF_PAIRS ? np - f0 : REF_PAIRS;
    for (int i = 0; i < m; i++)
      med[i] = speed(sk, b, f0 + (m > 1 ? (int)((long long)i * (np - 1 - f0) / (m - 1)) : 0), js, n, R, p);
  }
  ctu_sort(med, m);
  fast = REF_FAST * med[(int)(0.95 * (m - 1))];
  v0 = speed(sk, b, 0, js, n, R, p);
  shape = tpose(sk, b, 0, R, p, &arm);
  if (!(fast > 0) || !(shape || v0 > fast)) {
    char arms[64];
    if (sk->has_upper) snprintf(arms, sizeof(arms), "arms %.0f deg from hanging", arm);
    else snprintf(arms, sizeof(arms), "no arms found");
    snprintf(sk->ref_why, sizeof(sk->ref_why),
             "none: frame 0 is no T or A pose (%s) and moves at %.2g times the clip's 95th "
             "percentile of speed", arms, fast > 0 ? REF_FAST * v0 / fast : 0);
    goto end;
  }
  // the reference pose, then the frames that still hold it or move faster than the clip does
  for (k = 1; k < kmax && k < np - 1; k++) {
    double a;
    if (!(speed(sk, b, k, js, n, R, p) > fast) && !tpose(sk, b, k, R, p, &a)) break;
  }
  sk->ref_frames = k;
  snprintf(sk->ref_why, sizeof(sk->ref_why),
           "frame 0 is %s (it moves at %.2g times the clip's 95th percentile of speed); %d "
           "frame%s skipped, to the first that holds no such pose and moves less than %.0f times "
           "that percentile", shape ? "a T or A pose" : "a pose the next frame jumps from",
           REF_FAST * v0 / fast, k, k == 1 ? "" : "s", REF_FAST);
end:
  free(R);
  free(p);
  return CT_OK;
}

// the unit whose leg is nearest (in ratio) to the nominal adult leg, 0.491 x 1.75 m; where the
// feet point at the first frame played
void ct_bvhskel_finish(ct_bvhskel* sk, const ct_bvh* b) {
  const double nominal = CT_GAIT_HT_RATIO * 1.75;
  double best = INFINITY, f[3] = {0, 0, 0}, k;
  double(*R)[9] = malloc(sizeof(double[9]) * (size_t)b->njoint);
  double(*p)[3] = malloc(sizeof(double[3]) * (size_t)b->njoint);
  for (int u = 0; ct_bvhskel_units[u].name; u++) {
    double e = fabs(log(sk->leg * ct_bvhskel_units[u].metres / nominal));
    if (e < best) {
      best = e;
      sk->unit = u;
    }
  }
  if (!R || !p) goto end;
  ct_sk_world(b, sk->ref_frames, R, p);
  for (int s = 0; s < 2; s++) {
    double tip[3];
    ct_bvhskel_point(b, sk->tip[s], (const double(*)[9])R, (const double(*)[3])p, tip);
    for (int i = 0; i < 3; i++) f[i] += tip[i] - p[sk->joint[CT_BVHROLE_LEG(s, 2)]][i];
  }
  k = ctu_vec3_dot(f, sk->up);
  for (int i = 0; i < 3; i++) f[i] -= k * sk->up[i];
  k = ctu_vec3_norm(f);
  for (int i = 0; i < 3; i++) sk->facing[i] = k > 0 ? f[i] / k : 0;
end:
  free(R);
  free(p);
}
