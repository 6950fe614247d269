// ct_bvhskel.c: the humanoid skeleton of a BVH clip found by its shape (ct_bvhskel.h): the
// legs (the pair of long chains below one joint that point the same way, away from the rest of
// the body), the up axis (against the legs), the sides (the left hip on the left of where the
// feet point), the arms (the longest pair of chains elsewhere), the roles along each chain
// (thigh and shank: the two longest consecutive bones; the forearm: the last long bone of the
// arm), then the map's names. The reference-pose frames and the unit: ct_bvhskel_ref.c; the
// warnings of a skeleton that looks like no humanoid: ct_bvhskel_warn.c.
#include "ct/math/ct_mat3.h"
#include "ct_bvhskel_int.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_clock.h"

#define CT_BVHROLE_NAME_(id, name, req) name,
const char* const ct_bvhrole_names[] = {CT_BVHROLE_LIST(CT_BVHROLE_NAME_) NULL};
#undef CT_BVHROLE_NAME_
#define CT_BVHROLE_REQ_(id, name, req) req,
static const int role_required[] = {CT_BVHROLE_LIST(CT_BVHROLE_REQ_) 0};
#undef CT_BVHROLE_REQ_

int ct_bvhrole_find(const char* name) {
  for (int r = 0; name && r < CT_BVHROLE_N; r++)
    if (!strcmp(name, ct_bvhrole_names[r])) return r;
  return -1;
}

ct_bvhskel_def ct_default_bvhskel_def(void) {
  ct_bvhskel_def d;
  memset(&d, 0, sizeof(d));
  return d;
}

const char* ct_bvhskel_axis_name(int axis, int sign) {
  static const char* const names[2][3] = {{"-X", "-Y", "-Z"}, {"+X", "+Y", "+Z"}};
  return axis >= 0 && axis < 3 ? names[sign > 0][axis] : "?";
}

// ---------------------------------------------------------------- the detection's state


static ct_status failf(const ct_bvh* b, char* err, int err_sz, ct_status s, const char* fmt, ...)
    __attribute__((format(printf, 5, 6)));

static ct_status failf(const ct_bvh* b, char* err, int err_sz, ct_status s, const char* fmt, ...) {
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof(msg), fmt, ap);
  va_end(ap);
  if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "%s: %s", b->file, msg);
  return s;
}

static const char* jname(const ct_sk_det* d, int j) {
  return j >= 0 && j < d->g.nj ? d->g.b->joint[j].name : "(none)";
}

// the unit direction of a vector minus its component along the unit up
static int horizontal(double out[3], const double v[3], const double up[3]) {
  double k = ctu_vec3_dot(v, up), n;
  for (int i = 0; i < 3; i++) out[i] = v[i] - k * up[i];
  n = ctu_vec3_norm(out);
  if (!(n > 1e-12)) return 0;
  for (int i = 0; i < 3; i++) out[i] /= n;
  return 1;
}

// ---------------------------------------------------------------- the legs

// the leaf at the end of the longest chain from point k
static int tip_of(const ct_sk_geom* g, int k) {
  while (k < g->nj && g->deep[k] >= 0) k = g->deep[k];
  return k;
}

// the point halfway along the longest chain from J through a (the knee of a leg)
static int halfway(const ct_sk_geom* g, int a) {
  double total = g->len[a] + (a < g->nj ? g->reach[a] : 0), run = g->len[a];
  int k = a;
  while (k < g->nj && g->deep[k] >= 0 && run < 0.5 * total) {
    k = g->deep[k];
    run += g->len[k];
  }
  return k;
}

// a pair of limbs a, b below J: |m| (m the mean of the two unit directions from J to their
// tips: 1 when parallel, 0 when opposite) times how much of the rest of the body lies behind
// them: 2 f - 1 (0 when negative), f the share of the rest's bone length whose midpoints lie
// behind the limbs' halfway points (the knees of legs) along m, over the frames. A share, not
// a centroid, so a few bones far away (a game rig's IK bones at the feet) cannot outweigh the
// trunk; the halfway points, not J, so hands hanging by the hips are behind legs. The bones
// of the two limbs and those from the root down to J are left out (a root on the ground below
// the hips is no part of the body). |m| alone when there is no other bone.
static double pair_score(const ct_sk_geom* g, int J, int a, int b) {
  unsigned char out[CT_SK_MAXPT];
  int ta = tip_of(g, a), tb = tip_of(g, b), ha = halfway(g, a), hb = halfway(g, b), nout = 0;
  double m[3] = {0, 0, 0}, nm, behind = 0, total = 0;
  for (int k = 0; k < g->np; k++) {
    int pa = ct_sk_parent_pt(g, k);
    out[k] = g->has_pt[k] && pa >= 0 && !ct_sk_in_subtree(g, J, k) && !ct_sk_in_subtree(g, k, a) &&
             !ct_sk_in_subtree(g, k, b) && g->len[k] > 0;
    nout += out[k];
  }
  for (int s = 0; s < g->ns; s++) {
    const double* pj = ct_sk_pos(g, s, J);
    double da[3], db[3], na, nb;
    for (int i = 0; i < 3; i++) {
      da[i] = ct_sk_pos(g, s, ta)[i] - pj[i];
      db[i] = ct_sk_pos(g, s, tb)[i] - pj[i];
    }
    na = ctu_vec3_norm(da);
    nb = ctu_vec3_norm(db);
    if (!(na > 0 && nb > 0)) continue;
    for (int i = 0; i < 3; i++) m[i] += 0.5 * (da[i] / na + db[i] / nb) / g->ns;
  }
  nm = ctu_vec3_norm(m);
  if (nout == 0 || !(nm > 1e-9)) return nm;  // nothing but the two limbs: how parallel they are
  for (int s = 0; s < g->ns; s++) {
    double c[3];
    for (int i = 0; i < 3; i++) c[i] = 0.5 * (ct_sk_pos(g, s, ha)[i] + ct_sk_pos(g, s, hb)[i]);
    for (int k = 0; k < g->np; k++)
      if (out[k]) {
        const double *x = ct_sk_pos(g, s, k), *y = ct_sk_pos(g, s, ct_sk_parent_pt(g, k));
        double d = 0;
        for (int i = 0; i < 3; i++) d += (0.5 * (x[i] + y[i]) - c[i]) * m[i];
        total += g->len[k];
        if (d < 0) behind += g->len[k];
      }
  }
  return total > 0 ? nm * fmax(0, 2 * behind / total - 1) : nm;
}

typedef struct cand_ {
  int J, a, b;
  double score, len;
} cand;

// the joints of the two chains whose names say they are legs
static int leg_names(const ct_sk_det* d, const cand* c) {
  int n = 0;
  for (int k = 0; k < 2; k++)
    for (int j = k ? c->b : c->a; j >= 0 && j < d->g.nj; j = d->g.deep[j])
      for (int r = 0; r < 4; r++) n += ct_sk_name_role(d->g.b->joint[j].name, CT_BVHROLE_R_THIGH + r);
  return n;
}

static int better(const cand* x, const cand* y) { return x->score > y->score; }

// every pair of children of a joint with chains of similar length, long enough for legs
static int leg_candidates(const ct_sk_det* d, cand* out, int max) {
  const ct_sk_geom* g = &d->g;
  int n = 0;
  for (int J = 0; J < g->nj; J++)
    for (int a = J + 1; a < g->nj; a++) {
      if (g->b->joint[a].parent != J) continue;
      for (int b = a + 1; b < g->nj; b++) {
        double la = g->len[a] + g->reach[a], lb = g->len[b] + g->reach[b];
        if (g->b->joint[b].parent != J || !(fmin(la, lb) >= CT_SK_SYMMETRY * fmax(la, lb)) ||
            !(fmin(la, lb) >= CT_SK_LEG_MIN * g->diameter) || !ct_sk_mirrored(g, J, a, b))
          continue;
        cand c = {J, a, b, pair_score(g, J, a, b), fmin(la, lb)};
        int i = n < max ? n++ : max - 1;
        if (i == max - 1 && n == max && !better(&c, &out[i])) continue;
        out[i] = c;
        for (; i > 0 && better(&out[i], &out[i - 1]); i--) {
          cand t = out[i];
          out[i] = out[i - 1];
          out[i - 1] = t;
        }
      }
    }
  return n;
}

static void list_candidates(const ct_sk_det* d, const cand* c, int n, char* out, int out_sz) {
  int len = 0;
  out[0] = 0;
  for (int i = 0; i < n && i < 4 && len < out_sz; i++)
    len += snprintf(out + len, (size_t)(out_sz - len), "%s'%s' and '%s' below '%s' (score %.2f)",
                    i ? ", " : "", jname(d, c[i].a), jname(d, c[i].b), jname(d, c[i].J), c[i].score);
}

// the child of J on the way to joint j (j below J)
static int child_towards(const ct_sk_geom* g, int J, int j) {
  while (j >= 0 && g->b->joint[j].parent != J) j = g->b->joint[j].parent;
  return j;
}

static ct_status find_legs(ct_sk_det* d, char* err, int err_sz) {
  const ct_bvh* b = d->g.b;
  cand c[8];
  char list[600];
  int n, t0 = d->named[CT_BVHROLE_R_THIGH], t1 = d->named[CT_BVHROLE_L_THIGH];
  if (t0 >= 0 && t1 >= 0) {  // both thighs named: the legs are theirs
    d->J = d->named[CT_BVHROLE_PELVIS] >= 0 ? d->named[CT_BVHROLE_PELVIS] : ct_sk_nca(&d->g, t0, t1);
    if (d->J < 0 || d->J == t0 || d->J == t1 || !ct_sk_in_subtree(&d->g, t0, d->J) ||
        !ct_sk_in_subtree(&d->g, t1, d->J) ||
        child_towards(&d->g, d->J, t0) == child_towards(&d->g, d->J, t1))
      return failf(b, err, err_sz, CT_ERR_CONFIG,
                   "bvh_map: the thighs '%s' and '%s' are not two legs below the pelvis '%s'",
                   jname(d, t0), jname(d, t1), jname(d, d->J));
    ct_sk_chain_build(&d->g, d->J, t0, &d->leg[0]);
    ct_sk_chain_build(&d->g, d->J, t1, &d->leg[1]);
    d->leg_score = -1;
    return CT_OK;
  }
  n = leg_candidates(d, c, 8);
  list_candidates(d, c, n, list, (int)sizeof(list));
  if (n == 0 || !(c[0].score >= CT_SK_LEG_SCORE))
    return failf(b, err, err_sz, CT_ERR_MODEL,
                 "right_thigh, left_thigh: no pair of legs (two chains of similar length below one "
                 "joint, pointing the same way, away from the rest of the body)%s%s; name them in "
                 "coach.bvh_map, e.g. {\"right_thigh\": \"...\", \"left_thigh\": \"...\"}",
                 n ? "; candidates: " : "", list);
  if (n > 1 && c[1].score >= CT_SK_AMBIGUOUS * c[0].score) {
    int h0 = leg_names(d, &c[0]), h1 = leg_names(d, &c[1]);
    if (h1 > h0) c[0] = c[1];
    else if (h1 == h0)
      return failf(b, err, err_sz, CT_ERR_MODEL,
                   "right_thigh, left_thigh: the legs are ambiguous: %s; name them in "
                   "coach.bvh_map, e.g. {\"right_thigh\": \"...\", \"left_thigh\": \"...\"}", list);
  }
  d->J = c[0].J;
  d->leg_score = c[0].score;
  ct_sk_chain_build(&d->g, d->J, c[0].a, &d->leg[0]);
  ct_sk_chain_build(&d->g, d->J, c[0].b, &d->leg[1]);
  return CT_OK;
}

// the hip site of a leg's chain: thigh and shank are the two longest consecutive segments
static ct_status leg_sites(ct_sk_det* d, int k, char* err, int err_sz) {
  const ct_sk_chain* c = &d->leg[k];
  int best = -1, nseg = c->nsite - 1;
  for (int i = 0; i + 1 < nseg; i++)
    if (best < 0 || c->seg[i] + c->seg[i + 1] > c->seg[best] + c->seg[best + 1]) best = i;
  if (best < 0 || best + 2 >= nseg)
    return failf(d->g.b, err, err_sz, CT_ERR_MODEL,
                 "%s: the chain below '%s' through '%s' has %d bone%s: a leg needs a thigh, a "
                 "shank and a foot; name the leg's joints in coach.bvh_map",
                 best < 0 ? "knee" : "ankle", jname(d, d->J), jname(d, c->n > 1 ? c->node[1] : -1),
                 nseg, nseg == 1 ? "" : "s");
  d->hip[k] = best;
  return CT_OK;
}

// up: against the mean direction from hip to ankle, snapped to the nearest axis of the file
static void find_up(ct_sk_det* d) {
  ct_bvhskel* sk = d->sk;
  double m[3] = {0, 0, 0}, best = -1, nm;
  for (int k = 0; k < 2; k++) {
    int hp = ct_sk_site_point(&d->leg[k], d->hip[k]), an = ct_sk_site_point(&d->leg[k], d->hip[k] + 2);
    for (int s = 0; s < d->g.ns; s++) {
      double v[3], n;
      for (int i = 0; i < 3; i++) v[i] = ct_sk_pos(&d->g, s, hp)[i] - ct_sk_pos(&d->g, s, an)[i];
      n = ctu_vec3_norm(v);
      if (n > 0)
        for (int i = 0; i < 3; i++) m[i] += v[i] / n;
    }
  }
  for (int i = 0; i < 3; i++)
    if (fabs(m[i]) > best) {
      best = fabs(m[i]);
      sk->up_axis = i;
      sk->up_sign = m[i] >= 0 ? 1 : -1;
    }
  memset(sk->up, 0, sizeof(sk->up));
  sk->up[sk->up_axis] = sk->up_sign;
  nm = ctu_vec3_norm(m);
  sk->up_deviation = nm > 0 ? acos(fmin(1, best / nm)) : CT_PI / 2;
}

// the left direction at sample s: up x where the two feet point (ankle to toe or foot tip)
static int left_at(const ct_sk_det* d, int s, double left[3]) {
  double f[3] = {0, 0, 0}, h[3];
  for (int k = 0; k < 2; k++) {
    int an = ct_sk_site_point(&d->leg[k], d->hip[k] + 2), tp = ct_sk_site_point(&d->leg[k], d->hip[k] + 3);
    for (int i = 0; i < 3; i++) f[i] += ct_sk_pos(&d->g, s, tp)[i] - ct_sk_pos(&d->g, s, an)[i];
  }
  if (!horizontal(h, f, d->sk->up)) return 0;
  ctu_vec3_cross(left, d->sk->up, h);
  return 1;
}

// the share of samples where point a is on the left of point b
static double left_share(const ct_sk_det* d, int a, int b) {
  int n = 0, on = 0;
  for (int s = 0; s < d->g.ns; s++) {
    double left[3], v[3];
    if (!left_at(d, s, left)) continue;
    for (int i = 0; i < 3; i++) v[i] = ct_sk_pos(&d->g, s, a)[i] - ct_sk_pos(&d->g, s, b)[i];
    n++;
    on += ctu_vec3_dot(v, left) > 0;
  }
  return n ? (double)on / n : 0.5;
}

// the chain (0 or 1) that holds a named joint of side `side`, -1 none
static int named_chain(const ct_sk_det* d, const ct_sk_chain* ch, int first_role, int nroles, int side) {
  for (int r = 0; r < nroles; r++) {
    int j = d->named[first_role + side * nroles + r];
    for (int k = 0; j >= 0 && k < 2; k++)
      for (int i = 1; i < ch[k].n; i++)
        if (ch[k].node[i] == j) return k;
  }
  return -1;
}

// chains 0 and 1 ordered right, left: by the map where it names a side, else by the geometry
static double order_sides(ct_sk_det* d, ct_sk_chain* ch, int* site, int first_role, int nroles) {
  int p0 = ct_sk_site_point(&ch[0], site[0]), p1 = ct_sk_site_point(&ch[1], site[1]);
  double share = left_share(d, p1, p0);  // chain 1 on the left of chain 0
  int swap = share < 0.5, nr = named_chain(d, ch, first_role, nroles, 0);
  int nl = named_chain(d, ch, first_role, nroles, 1);
  if (nr >= 0) swap = nr == 1;
  else if (nl >= 0) swap = nl == 0;
  if (swap) {
    ct_sk_chain t = ch[0];
    int ts = site[0];
    ch[0] = ch[1];
    ch[1] = t;
    site[0] = site[1];
    site[1] = ts;
    share = 1 - share;
  }
  return share;
}

// ---------------------------------------------------------------- roles, carriers, map

static void leg_roles(ct_sk_det* d, double share) {
  static const char* const side_name[2] = {"right", "left"};
  for (int k = 0; k < 2; k++) {
    const ct_sk_chain* c = &d->leg[k];
    int h = d->hip[k], toe = ct_sk_site_joint(&d->g, c, h + 3), tp = ct_sk_site_point(c, h + 3);
    double sh = share;
    ct_sk_set_role(d, CT_BVHROLE_LEG(k, 0), ct_sk_site_joint(&d->g, c, h),
             "start of the thigh (%.4g units; thigh and shank: the longest two consecutive bones "
             "below '%s'); %s in %.0f %% of the frames", c->seg[h], jname(d, d->J), side_name[k], 100 * sh);
    ct_sk_set_role(d, CT_BVHROLE_LEG(k, 1), ct_sk_site_joint(&d->g, c, h + 1),
             "between the thigh (%.4g units) and the shank (%.4g)", c->seg[h], c->seg[h + 1]);
    ct_sk_set_role(d, CT_BVHROLE_LEG(k, 2), ct_sk_site_joint(&d->g, c, h + 2),
             "end of the shank; the foot runs %.4g units to '%s'%s", c->seg[h + 2],
             tp < d->g.nj ? jname(d, tp) : jname(d, tp - d->g.nj), tp < d->g.nj ? "" : "'s End Site");
    ct_sk_set_role(d, CT_BVHROLE_LEG(k, 3), toe,
             toe >= 0 ? "the joint at the end of the foot" : "none: the foot ends in an End Site");
    d->sk->tip[k].joint = tp < d->g.nj ? tp : tp - d->g.nj;
    d->sk->tip[k].end = tp >= d->g.nj;
  }
}

// the role before role r in its chain (the pelvis before a thigh, the thigh before the knee,
// ..., the trunk before a shoulder), -1 for the pelvis and the trunk
static int role_before(int r) {
  if (r == CT_BVHROLE_R_THIGH || r == CT_BVHROLE_L_THIGH) return CT_BVHROLE_PELVIS;
  if (r > CT_BVHROLE_PELVIS && r < CT_BVHROLE_TRUNK) return r - 1;
  if (r > CT_BVHROLE_TRUNK && (r - CT_BVHROLE_R_SHOULDER) % 3) return r - 1;
  if (r > CT_BVHROLE_TRUNK) return CT_BVHROLE_TRUNK;
  return -1;
}

// 1 when role r's joint is strictly below the joint of the role before it (or either is absent)
static int below_before(const ct_sk_det* d, int r) {
  int q = role_before(r), j = d->sk->joint[r], before = q >= 0 ? d->sk->joint[q] : -1;
  return j < 0 || before < 0 || (j != before && ct_sk_in_subtree(&d->g, j, before));
}

// a found role that is not below a named one: the map entry that moved the role before it is
// at fault. The pair of thighs (shoulders) below a named pelvis (trunk) in one message.
static ct_status found_not_below(const ct_sk_det* d, int r, char* err, int err_sz) {
  const ct_bvhskel* sk = d->sk;
  int q = role_before(r), pair = q == CT_BVHROLE_PELVIS || q == CT_BVHROLE_TRUNK;
  int r0 = q == CT_BVHROLE_PELVIS ? CT_BVHROLE_R_THIGH : CT_BVHROLE_R_SHOULDER;
  int r1 = q == CT_BVHROLE_PELVIS ? CT_BVHROLE_L_THIGH : CT_BVHROLE_L_SHOULDER;
  const char* what = q == CT_BVHROLE_PELVIS ? "thigh" : "shoulder";
  if (pair && !sk->named[r0] && !sk->named[r1] && !below_before(d, r0) && !below_before(d, r1))
    return failf(d->g.b, err, err_sz, CT_ERR_CONFIG,
                 "bvh_map.%s: the %ss '%s' and '%s' (found by shape) are not below '%s': each role "
                 "must be below the role before it; name a %s above both %ss, or name the %ss "
                 "too", ct_bvhrole_names[q], what, jname(d, sk->joint[r0]), jname(d, sk->joint[r1]),
                 jname(d, sk->joint[q]), ct_bvhrole_names[q], what, what);
  return failf(d->g.b, err, err_sz, CT_ERR_CONFIG,
               "bvh_map.%s: the %s '%s' (found by shape) is not below '%s': each role must be "
               "below the role before it; name a %s above it, or name %s too",
               ct_bvhrole_names[q], ct_bvhrole_names[r], jname(d, sk->joint[r]),
               jname(d, sk->joint[q]), ct_bvhrole_names[q], ct_bvhrole_names[r]);
}

// the map's roles over the found ones; then every role, named or found, must be below the
// role before it: a named role below the one before it (that entry is at fault), a found role
// below a named one before it (the named one is)
static ct_status apply_map(ct_sk_det* d, char* err, int err_sz) {
  ct_bvhskel* sk = d->sk;
  for (int r = 0; r < CT_BVHROLE_N; r++) {
    int j = d->named[r], q = role_before(r), before = q >= 0 ? sk->joint[q] : -1;
    if (j < 0) continue;
    if (before >= 0 && (before == j || !ct_sk_in_subtree(&d->g, j, before)))
      return failf(d->g.b, err, err_sz, CT_ERR_CONFIG,
                   "bvh_map.%s: '%s' is not below the %s '%s'", ct_bvhrole_names[r], jname(d, j),
                   q == CT_BVHROLE_PELVIS ? "pelvis" : "role before it", jname(d, before));
    sk->joint[r] = j;
    sk->named[r] = 1;
    sk->name_agrees[r] = ct_sk_name_role(d->g.b->joint[j].name, r);
    snprintf(sk->why[r], sizeof(sk->why[r]), "named in coach.bvh_map");
  }
  for (int r = 0; r < CT_BVHROLE_N; r++) {
    int q = role_before(r);
    if (below_before(d, r)) continue;
    if (q >= 0 && sk->named[q] && !sk->named[r]) return found_not_below(d, r, err, err_sz);
    return failf(d->g.b, err, err_sz, CT_ERR_MODEL, "%s: '%s' is not below the %s '%s'; name "
                 "the roles of this chain in coach.bvh_map", ct_bvhrole_names[r],
                 jname(d, sk->joint[r]), ct_bvhrole_names[q], jname(d, sk->joint[q]));
  }
  return CT_OK;
}

// the carriers: the joint before the next role's (composing what lies between), the foot's
// before its toe or the joint of its tip, the toe's and the others' their own
static void carriers(ct_sk_det* d) {
  ct_bvhskel* sk = d->sk;
  const ct_bvh* b = d->g.b;
  for (int r = 0; r < CT_BVHROLE_N; r++) sk->carrier[r] = sk->joint[r];
  for (int s = 0; s < 2; s++) {
    int toe = sk->joint[CT_BVHROLE_LEG(s, 3)];
    for (int k = 0; k < 2; k++) sk->carrier[CT_BVHROLE_LEG(s, k)] = b->joint[sk->joint[CT_BVHROLE_LEG(s, k + 1)]].parent;
    sk->has_toe[s] = toe >= 0;
    if (toe >= 0) {
      sk->carrier[CT_BVHROLE_LEG(s, 2)] = b->joint[toe].parent;
      sk->tip[s].joint = toe;
      sk->tip[s].end = 0;
    } else {
      ct_bvhpoint* t = &sk->tip[s];
      if (!ct_sk_in_subtree(&d->g, t->joint, sk->joint[CT_BVHROLE_LEG(s, 2)]) ||
          (t->joint == sk->joint[CT_BVHROLE_LEG(s, 2)] && !t->end)) {
        int tp = tip_of(&d->g, sk->joint[CT_BVHROLE_LEG(s, 2)]);  // the map moved the ankle
        t->joint = tp < d->g.nj ? tp : tp - d->g.nj;
        t->end = tp >= d->g.nj;
      }
      sk->carrier[CT_BVHROLE_LEG(s, 2)] = t->end ? t->joint : b->joint[t->joint].parent;
    }
    if (sk->has_upper)
      for (int k = 0; k < 2; k++)
        sk->carrier[CT_BVHROLE_ARM(s, k)] = b->joint[sk->joint[CT_BVHROLE_ARM(s, k + 1)]].parent;
  }
}

// ---------------------------------------------------------------- the whole


static ct_status resolve_map(ct_sk_det* d, const ct_bvhskel_def* def, char* err, int err_sz) {
  for (int r = 0; r < CT_BVHROLE_N; r++) {
    d->named[r] = -1;
    if (!def || !def->map[r][0]) continue;
    if ((d->named[r] = ct_bvh_find(d->g.b, def->map[r])) < 0)
      return failf(d->g.b, err, err_sz, CT_ERR_CONFIG, "bvh_map.%s: no joint '%s' in the file",
                   ct_bvhrole_names[r], def->map[r]);
  }
  return CT_OK;
}

static ct_status detect(ct_sk_det* d, const ct_bvhskel_def* def, char* err, int err_sz) {
  ct_bvhskel* sk = d->sk;
  double share;
  ct_status s;
  if ((s = resolve_map(d, def, err, err_sz)) != CT_OK || (s = find_legs(d, err, err_sz)) != CT_OK ||
      (s = leg_sites(d, 0, err, err_sz)) != CT_OK || (s = leg_sites(d, 1, err, err_sz)) != CT_OK)
    return s;
  find_up(d);
  share = order_sides(d, d->leg, d->hip, CT_BVHROLE_R_THIGH, 4);
  ct_sk_set_role(d, CT_BVHROLE_PELVIS, d->J, d->leg_score >= 0 ? "where the legs branch (score %.2f: "
           "parallel, pointing away from the rest of the body)" : "where the named thighs branch",
           d->leg_score);
  leg_roles(d, share);
  sk->lr_agreement = share;
  if ((s = ct_sk_find_arms(d)) == CT_OK && ct_sk_arm_sites(d)) {
    share = order_sides(d, d->arm, d->fore, CT_BVHROLE_R_SHOULDER, 3);
    ct_sk_arm_roles(d, share);
  } else if (s == CT_ERR_CONFIG) {
    return failf(d->g.b, err, err_sz, CT_ERR_CONFIG, "bvh_map: the shoulders '%s' and '%s' are "
                 "not two arms below the trunk", jname(d, d->named[CT_BVHROLE_R_SHOULDER]),
                 jname(d, d->named[CT_BVHROLE_L_SHOULDER]));
  } else {
    for (int r = CT_BVHROLE_TRUNK; r < CT_BVHROLE_N; r++)
      ct_sk_set_role(d, r, -1, "none: no pair of arms (two chains of similar length, at least %.0f %% "
               "of a leg's, above the pelvis)", 100 * CT_SK_ARM_MIN);
  }
  if ((s = apply_map(d, err, err_sz)) != CT_OK) return s;
  sk->has_upper = 1;
  for (int r = CT_BVHROLE_TRUNK; r < CT_BVHROLE_N; r++) sk->has_upper &= sk->joint[r] >= 0;
  carriers(d);
  return CT_OK;
}

ct_status ct_bvhskel_find(ct_bvhskel* sk, const ct_bvh* b, const ct_bvhskel_def* def, char* err,
                          int err_sz) {
  ct_sk_det* d;
  ct_status s;
  if (!sk || !b || !b->data || b->njoint < 1) return CT_ERR_ARG;
  memset(sk, 0, sizeof(*sk));
  for (int r = 0; r < CT_BVHROLE_N; r++) sk->joint[r] = sk->carrier[r] = -1;
  if (!(d = (ct_sk_det*)calloc(1, sizeof(*d)))) return CT_ERR_NOMEM;
  d->sk = sk;
  if ((s = ct_sk_geom_init(&d->g, b)) != CT_OK) {
    free(d);
    return s;
  }
  s = detect(d, def, err, err_sz);
  if (s == CT_OK) {
    const ct_bvh_joint* root = &b->joint[0];
    int npos = 0;
    for (int k = 0; k < root->nchannel; k++) npos += root->channel[k] < CT_BVH_XROT;
    if (npos == 0)
      s = failf(b, err, err_sz, CT_ERR_MODEL, "pelvis: the root '%s' has no position channels: a "
                "walking coach needs the body's translation", root->name);
  }
  for (int r = 0; s == CT_OK && r < CT_BVHROLE_N; r++)
    if (role_required[r] && sk->joint[r] < 0)
      s = failf(b, err, err_sz, CT_ERR_MODEL, "%s: not found; name it in coach.bvh_map",
                ct_bvhrole_names[r]);
  if (s == CT_OK) {
    sk->leg = 0;
    for (int k = 0; k < 2; k++)
      for (int q = 0; q < 2; q++) {
        int a = sk->joint[CT_BVHROLE_LEG(k, q)], c = sk->joint[CT_BVHROLE_LEG(k, q + 1)];
        for (int t = 0; t < d->g.ns; t++) {
          double v[3];
          for (int i = 0; i < 3; i++) v[i] = ct_sk_pos(&d->g, t, c)[i] - ct_sk_pos(&d->g, t, a)[i];
          sk->leg += 0.5 * ctu_vec3_norm(v) / d->g.ns;
        }
      }
    s = ct_bvhskel_ref_frames(sk, b);
  }
  if (s == CT_OK) {
    ct_bvhskel_finish(sk, b);
    ct_sk_warnings(d);
  }
  ct_sk_geom_free(&d->g);
  free(d);
  return s;
}
