// ct_bvhskel_warn.c: the warnings of the skeleton detection (ct_bvhskel.h): a skeleton found
// whose other limbs or spine say it is no humanoid, measured on the sampled frames.
//   - four_legs: a second pair of children of one joint, outside the legs, mirrored, whose
//     chains are of similar length to each other and to the legs (CT_SK_SYMMETRY) and whose
//     tips lie as low as the feet (within CT_SK_LOW of a leg above them, on average);
//   - spine_not_upright: from the pelvis to the shoulders' midpoint (the rest of the body's
//     centroid when no arms were found), on average, more than CT_SK_SPINE_DEG from the up
//     found from the legs.
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "ct/base/ct_clock.h"
#include "ct/math/ct_mat3.h"
#include "ct_bvhskel_int.h"

#define CT_BVHWARN_CODE_(id, code) code,
const char* const ct_bvhwarn_codes[] = {CT_BVHWARN_LIST(CT_BVHWARN_CODE_) NULL};
#undef CT_BVHWARN_CODE_

static const char* name_of(const ct_sk_geom* g, int j) {
  return j >= 0 && j < g->nj ? g->b->joint[j].name : "(none)";
}

static double height(const ct_sk_det* d, int s, int pt) {
  return ctu_vec3_dot(ct_sk_pos(&d->g, s, pt), d->sk->up);
}

// the leaf at the end of the longest chain from joint k
static int deepest(const ct_sk_geom* g, int k) {
  while (k < g->nj && g->deep[k] >= 0) k = g->deep[k];
  return k;
}

// 1 when joint j holds a leg, or lies in one
static int touches_leg(const ct_sk_det* d, int j) {
  for (int k = 0; k < 2; k++)
    if (ct_sk_in_subtree(&d->g, d->leg[k].node[1], j) || ct_sk_in_subtree(&d->g, j, d->leg[k].node[1]))
      return 1;
  return 0;
}

// the mean height of the tips of the chains through a and b above the feet, in legs
static double above_feet(const ct_sk_det* d, int a, int b) {
  const ct_bvhskel* sk = d->sk;
  int ta = deepest(&d->g, a), tb = deepest(&d->g, b), f[2];
  double sum = 0;
  for (int k = 0; k < 2; k++) f[k] = sk->tip[k].end ? d->g.nj + sk->tip[k].joint : sk->tip[k].joint;
  for (int s = 0; s < d->g.ns; s++)
    sum += fmax(height(d, s, ta), height(d, s, tb)) - 0.5 * (height(d, s, f[0]) + height(d, s, f[1]));
  return sum / d->g.ns / sk->leg;
}

static void warn(ct_bvhskel* sk, ct_bvhwarn w, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void warn(ct_bvhskel* sk, ct_bvhwarn w, const char* fmt, ...) {
  va_list ap;
  sk->warnings |= 1u << w;
  va_start(ap, fmt);
  vsnprintf(sk->warning[w], sizeof(sk->warning[w]), fmt, ap);
  va_end(ap);
}

// four legs: the lowest second pair of leg-like chains
static void four_legs(ct_sk_det* d) {
  const ct_sk_geom* g = &d->g;
  double legs = 0.5 * (d->leg[0].total + d->leg[1].total), best = CT_SK_LOW, blen = 0;
  int bJ = -1, ba = -1, bb = -1;
  for (int J = 0; J < g->nj; J++)
    for (int a = J + 1; a < g->nj; a++) {
      if (g->b->joint[a].parent != J || touches_leg(d, a)) continue;
      for (int b = a + 1; b < g->nj; b++) {
        double la = g->len[a] + g->reach[a], lb = g->len[b] + g->reach[b], l = fmin(la, lb), h;
        if (g->b->joint[b].parent != J || touches_leg(d, b) ||
            !(l >= CT_SK_SYMMETRY * fmax(la, lb)) || !(fmin(l, legs) >= CT_SK_SYMMETRY * fmax(l, legs)) ||
            !ct_sk_mirrored(g, J, a, b))
          continue;
        if (!((h = above_feet(d, a, b)) < best)) continue;
        best = h;
        blen = l;
        bJ = J;
        ba = a;
        bb = b;
      }
    }
  if (bJ < 0) return;
  warn(d->sk, CT_BVHWARN_FOUR_LEGS,
       "besides the legs ('%s' and '%s' below '%s'), the chains through '%s' and '%s' "
       "below '%s' are as long (%.4g units, the legs %.4g) and reach as low as the feet (%.2f "
       "legs above them on average): the skeleton looks like a quadruped's, and the coach follows "
       "one pair as a human's legs; name the legs in coach.bvh_map to choose the pair",
       name_of(g, d->leg[0].node[1]), name_of(g, d->leg[1].node[1]), name_of(g, d->J),
       name_of(g, ba), name_of(g, bb), name_of(g, bJ), blen, legs, best);
}

// where the spine leads at sample s: the shoulders' midpoint, or the rest of the body's
// centroid (the bones outside the legs, leaving out those from the root down to the pelvis)
static int spine_point(const ct_sk_det* d, int s, double out[3]) {
  const ct_bvhskel* sk = d->sk;
  const ct_sk_geom* g = &d->g;
  int r = sk->joint[CT_BVHROLE_R_SHOULDER], l = sk->joint[CT_BVHROLE_L_SHOULDER];
  double w = 0;
  if (r >= 0 && l >= 0) {
    for (int i = 0; i < 3; i++) out[i] = 0.5 * (ct_sk_pos(g, s, r)[i] + ct_sk_pos(g, s, l)[i]);
    return 1;
  }
  memset(out, 0, sizeof(double[3]));
  for (int k = 0; k < g->np; k++) {
    int pa = ct_sk_parent_pt(g, k), in_leg = 0;
    for (int q = 0; q < 2; q++) in_leg |= ct_sk_in_subtree(g, k, d->leg[q].node[1]);
    if (!g->has_pt[k] || pa < 0 || in_leg || ct_sk_in_subtree(g, sk->joint[CT_BVHROLE_PELVIS], k) ||
        !(g->len[k] > 0))
      continue;
    for (int i = 0; i < 3; i++) out[i] += g->len[k] * 0.5 * (ct_sk_pos(g, s, k)[i] + ct_sk_pos(g, s, pa)[i]);
    w += g->len[k];
  }
  if (!(w > 0)) return 0;
  for (int i = 0; i < 3; i++) out[i] /= w;
  return 1;
}

// the spine: the mean direction from the pelvis to spine_point against up
static void spine(ct_sk_det* d) {
  ct_bvhskel* sk = d->sk;
  const ct_sk_geom* g = &d->g;
  int pel = sk->joint[CT_BVHROLE_PELVIS], arms = sk->joint[CT_BVHROLE_R_SHOULDER] >= 0 &&
                                                 sk->joint[CT_BVHROLE_L_SHOULDER] >= 0;
  double m[3] = {0, 0, 0}, nm, deg;
  for (int s = 0; s < g->ns; s++) {
    double p[3], v[3], n;
    if (!spine_point(d, s, p)) return;
    for (int i = 0; i < 3; i++) v[i] = p[i] - ct_sk_pos(g, s, pel)[i];
    if (!((n = ctu_vec3_norm(v)) > 0)) continue;
    for (int i = 0; i < 3; i++) m[i] += v[i] / n;
  }
  if (!((nm = ctu_vec3_norm(m)) > 1e-9)) return;
  deg = acos(fmax(-1, fmin(1, ctu_vec3_dot(m, sk->up) / nm))) * 180 / CT_PI;
  if (!(deg > CT_SK_SPINE_DEG)) return;
  warn(sk, CT_BVHWARN_SPINE_TILTED,
       "from the pelvis '%s' to %s%s%s%s%s is %.0f deg from up (%c%c, found "
       "from the legs) on average, more than %.0f: the figure lies, bends over or walks on four "
       "legs, and the coach is made for a human walking upright",
       name_of(g, pel), arms ? "the shoulders ('" : "the rest of the body",
       arms ? name_of(g, sk->joint[CT_BVHROLE_R_SHOULDER]) : "", arms ? "' and '" : "",
       arms ? name_of(g, sk->joint[CT_BVHROLE_L_SHOULDER]) : "", arms ? "')" : "", deg,
       sk->up_sign > 0 ? '+' : '-', "XYZ"[sk->up_axis], CT_SK_SPINE_DEG);
}

void ct_sk_warnings(ct_sk_det* d) {
  d->sk->warnings = 0;
  memset(d->sk->warning, 0, sizeof(d->sk->warning));
  if (!(d->sk->leg > 0)) return;
  four_legs(d);
  spine(d);
}
