// ct_bvhskel_arms.c: the arms of the skeleton detection (ct_bvhskel_int.h): the longest pair
// of mirrored chains outside the legs, branching above the pelvis; along each, the forearm is
// the last bone at least CT_SK_FOREARM of the arm's longest that ends at a joint, the upper arm
// the bone before it.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct_bvhskel_int.h"

// 1 when a leg starts at or below joint j
static int holds_leg(const ct_sk_det* d, int j) {
  return ct_sk_in_subtree(&d->g, d->leg[0].node[1], j) || ct_sk_in_subtree(&d->g, d->leg[1].node[1], j);
}

ct_status ct_sk_find_arms(ct_sk_det* d) {
  const ct_sk_geom* g = &d->g;
  double need = CT_SK_ARM_MIN * 0.5 * (d->leg[0].total + d->leg[1].total), best = 0;
  int a0 = d->named[CT_BVHROLE_R_SHOULDER], a1 = d->named[CT_BVHROLE_L_SHOULDER], ba = -1, bb = -1;
  d->K = -1;
  if (a0 >= 0 && a1 >= 0) {
    d->K = d->named[CT_BVHROLE_TRUNK] >= 0 ? d->named[CT_BVHROLE_TRUNK] : ct_sk_nca(g, a0, a1);
    if (d->K < 0 || !ct_sk_in_subtree(g, a0, d->K) || !ct_sk_in_subtree(g, a1, d->K)) return CT_ERR_CONFIG;
    ct_sk_chain_build(g, d->K, a0, &d->arm[0]);
    ct_sk_chain_build(g, d->K, a1, &d->arm[1]);
    return CT_OK;
  }
  for (int K = 0; K < g->nj; K++) {
    double above = 0;
    if (ct_sk_in_subtree(g, K, d->leg[0].node[1]) || ct_sk_in_subtree(g, K, d->leg[1].node[1])) continue;
    for (int s = 0; s < g->ns; s++)
      for (int i = 0; i < 3; i++)
        above += (ct_sk_pos(g, s, K)[i] - ct_sk_pos(g, s, d->J)[i]) * d->sk->up[i];
    if (!(above > 0)) continue;
    for (int a = K + 1; a < g->nj; a++)
      for (int b = a + 1; b < g->nj && g->b->joint[a].parent == K; b++) {
        double la = g->len[a] + g->reach[a], lb = g->len[b] + g->reach[b];
        if (g->b->joint[b].parent != K || holds_leg(d, a) || holds_leg(d, b) ||
            !(fmin(la, lb) >= CT_SK_SYMMETRY * fmax(la, lb)) || !(fmin(la, lb) >= need) ||
            !(fmin(la, lb) > best) || !ct_sk_mirrored(g, K, a, b))
          continue;
        best = fmin(la, lb);
        d->K = K;
        ba = a;
        bb = b;
      }
  }
  if (d->K < 0) return CT_ERR_MODEL;
  ct_sk_chain_build(g, d->K, ba, &d->arm[0]);
  ct_sk_chain_build(g, d->K, bb, &d->arm[1]);
  return CT_OK;
}

// the forearm of chain c: the last segment at least CT_SK_FOREARM of the arm's longest that
// ends at a joint (the wrist), or -1; *later: 1 when a later segment that long ends at an End
// Site (a hand whose End Site is at the fingertips, 19 of an upper arm's 31: it was taken for
// the forearm, with no wrist after it, and the arms were refused)
static int forearm_of(const ct_sk_geom* g, const ct_sk_chain* c, int* later) {
  double longest = 0;
  int f = -1;
  *later = 0;
  for (int i = 0; i + 1 < c->nsite; i++) longest = fmax(longest, c->seg[i]);
  for (int i = 0; i + 1 < c->nsite; i++) {
    if (!(c->seg[i] >= CT_SK_FOREARM * longest)) continue;
    if (ct_sk_site_joint(g, c, i + 1) >= 0) {
      f = i;
      *later = 0;
    } else {
      *later = 1;
    }
  }
  return f;
}

// each arm's forearm (forearm_of), with an upper arm before it that does not start at the trunk
int ct_sk_arm_sites(ct_sk_det* d) {
  for (int k = 0; k < 2; k++) {
    int later, f = forearm_of(&d->g, &d->arm[k], &later);
    if (f < 2) return 0;
    d->fore[k] = f;
  }
  return 1;
}

void ct_sk_arm_roles(ct_sk_det* d, double share) {
  static const char* const side_name[2] = {"right", "left"};
  for (int k = 0; k < 2; k++) {
    const ct_sk_chain* c = &d->arm[k];
    int later, f = d->fore[k];
    double sh = share;
    forearm_of(&d->g, c, &later);
    ct_sk_set_role(d, CT_BVHROLE_ARM(k, 0), ct_sk_site_joint(&d->g, c, f - 1),
             "start of the upper arm (%.4g units), the bone before the forearm; %s in %.0f %% of "
             "the frames", c->seg[f - 1], side_name[k], 100 * sh);
    ct_sk_set_role(d, CT_BVHROLE_ARM(k, 1), ct_sk_site_joint(&d->g, c, f),
             "start of the forearm (%.4g units): the last bone of the arm at least half its longest%s",
             c->seg[f], later ? " that ends at a joint (the hand's End Site is that long too)" : "");
    ct_sk_set_role(d, CT_BVHROLE_ARM(k, 2), ct_sk_site_joint(&d->g, c, f + 1), "end of the forearm");
  }
  ct_sk_set_role(d, CT_BVHROLE_TRUNK, d->K, "where the two arms branch");
}

