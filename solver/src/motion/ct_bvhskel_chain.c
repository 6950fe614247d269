// ct_bvhskel_chain.c: a limb's chain for the skeleton detection (ct_bvhskel_int.h): the path
// from a junction to its deepest leaf, grouped into sites (points at one place: a joint and
// its zero-length helpers) joined by segments (one bone; the pieces of a bone split by a roll
// or twist joint that never bends are merged), the name hints, and the setting of a role
// with its explanation (ct_sk_set_role).
#include "ct/math/ct_mat3.h"
#include "ct_bvhskel_int.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <math.h>
#include <string.h>

#include "ct/base/ct_clock.h"

// the direction of piece i of the path (from node i - 1 to node i) at sample s
static void piece(const ct_sk_geom* g, const ct_sk_chain* c, int i, int s, double d[3]) {
  const double *a = ct_sk_pos(g, s, c->node[i - 1]), *b = ct_sk_pos(g, s, c->node[i]);
  for (int k = 0; k < 3; k++) d[k] = b[k] - a[k];
}

// the largest and smallest angle (deg) between pieces i1 and i2 over the samples
static void bend_range(const ct_sk_geom* g, const ct_sk_chain* c, int i1, int i2, double* lo,
                       double* hi) {
  *lo = 180;
  *hi = 0;
  for (int s = 0; s < g->ns; s++) {
    double a[3], b[3], na, nb, cs, ang;
    piece(g, c, i1, s, a);
    piece(g, c, i2, s, b);
    na = ctu_vec3_norm(a);
    nb = ctu_vec3_norm(b);
    if (!(na > 0 && nb > 0)) continue;
    cs = ctu_vec3_dot(a, b) / (na * nb);
    ang = acos(cs > 1 ? 1 : cs < -1 ? -1 : cs) * 180 / CT_PI;
    *lo = fmin(*lo, ang);
    *hi = fmax(*hi, ang);
  }
}

static int word_of(const char* name);

// is the joint at node i - 1, between pieces last and i, a roll joint inside one bone? The
// two pieces never bend more than CT_SK_ROLL_DEG, and the joint's name does not say it
// starts another role than the joint before it (a straight knee named as one stays a knee)
static int is_roll(const ct_sk_geom* g, const ct_sk_chain* c, int last, int i) {
  double lo, hi;
  int here = c->node[i - 1], before = c->node[last - 1], wh, wb;
  bend_range(g, c, last, i, &lo, &hi);
  if (!(hi < CT_SK_ROLL_DEG)) return 0;
  wh = here < g->nj ? word_of(g->b->joint[here].name) : -1;
  wb = before < g->nj ? word_of(g->b->joint[before].name) : -1;
  return wh < 0 || wh == wb;
}

void ct_sk_chain_build(const ct_sk_geom* g, int junction, int through, ct_sk_chain* c) {
  double eps, moves = 0;
  int last = -1, roll, depth = 0;
  memset(c, 0, sizeof(*c));
  // the path: the junction, the joints down to `through`, then the deepest child each time
  {
    int k = through;
    for (; k >= 0 && k != junction && depth < CT_SK_MAXPATH - 1; k = ct_sk_parent_pt(g, k)) depth++;
    c->node[c->n++] = junction;
    if (k != junction) return;  // not below the junction: the junction alone
  }
  c->n += depth;
  for (int k = through, i = depth; i >= 1; k = ct_sk_parent_pt(g, k), i--) c->node[i] = k;
  for (int i = 1; i <= depth; i++) c->total += g->len[c->node[i]];
  for (int k = through < g->nj ? g->deep[through] : -1; k >= 0 && c->n < CT_SK_MAXPATH;) {
    c->node[c->n++] = k;
    c->total += g->len[k];
    k = k < g->nj ? g->deep[k] : -1;
  }
  eps = CT_SK_ZERO * c->total;
  // does any joint of the chain bend? (in a clip that never moves the limb, nothing merges)
  for (int i = 1; i < c->n; i++) {
    double lo, hi;
    if (!(g->len[c->node[i]] >= eps)) continue;
    if (last >= 0) {
      bend_range(g, c, last, i, &lo, &hi);
      moves = fmax(moves, hi - lo);
    }
    last = i;
  }
  roll = moves > CT_SK_BEND_DEG;
  // the sites and segments
  last = -1;
  c->nsite = 1;
  c->site_first[0] = c->site_last[0] = 0;
  for (int i = 1; i < c->n; i++) {
    double l = g->len[c->node[i]];
    if (!(l >= eps)) {
      c->site_last[c->nsite - 1] = i;  // at the same place: the same site
      continue;
    }
    if (roll && last >= 0 && c->nsite >= 2 && is_roll(g, c, last, i)) {
      // the site before was a roll joint inside one bone: the segment goes on
      c->seg[c->nsite - 2] += l;
      c->site_first[c->nsite - 1] = c->site_last[c->nsite - 1] = i;
    } else {
      c->seg[c->nsite - 1] = l;
      c->site_first[c->nsite] = c->site_last[c->nsite] = i;
      c->nsite++;
    }
    last = i;
  }
}

int ct_sk_site_joint(const ct_sk_geom* g, const ct_sk_chain* c, int site) {
  if (site < 0 || site >= c->nsite) return -1;
  for (int i = c->site_first[site]; i <= c->site_last[site]; i++)
    if (c->node[i] < g->nj) return c->node[i];
  return -1;
}

int ct_sk_site_point(const ct_sk_chain* c, int site) {
  return site >= 0 && site < c->nsite ? c->node[c->site_first[site]] : -1;
}

int ct_sk_before_site(const ct_sk_chain* c, int site) {
  return site > 0 && site < c->nsite ? c->node[c->site_first[site] - 1] : -1;
}

// the longest two consecutive segments of a chain (a leg's thigh and shank, an arm's upper
// arm and forearm)
static double longest_pair(const ct_sk_chain* c) {
  double best = 0;
  for (int i = 0; i + 2 < c->nsite; i++) best = fmax(best, c->seg[i] + c->seg[i + 1]);
  return best;
}

// are the chains below J through a and b mirror images: their longest two consecutive
// segments of similar length (a leg and an arm hanging on the spine are not)
int ct_sk_mirrored(const ct_sk_geom* g, int J, int a, int b) {
  ct_sk_chain ca, cb;  // 21 kB on the stack: the library keeps no state between calls
  double la, lb;
  ct_sk_chain_build(g, J, a, &ca);
  ct_sk_chain_build(g, J, b, &cb);
  la = longest_pair(&ca);
  lb = longest_pair(&cb);
  return la > 0 && lb > 0 && fmin(la, lb) >= CT_SK_SYMMETRY * fmax(la, lb);
}

// ---------------------------------------------------------------- name hints

// the name lower-cased, without a namespace prefix ("mixamorig:", "Armature|")
static void base_name(const char* name, char* out, int out_sz) {
  const char* p = name;
  int n = 0;
  for (const char* q = name; *q; q++)
    if (*q == ':' || *q == '|') p = q + 1;
  for (; *p && n < out_sz - 1; p++) out[n++] = (char)tolower((unsigned char)*p);
  out[n] = 0;
}

int ct_sk_name_side(const char* name) {
  char low[CT_BVH_NAME_MAX];
  const char* p = name;
  size_t n;
  for (const char* q = name; *q; q++)
    if (*q == ':' || *q == '|') p = q + 1;
  base_name(name, low, (int)sizeof(low));
  n = strlen(p);
  if (strstr(low, "left")) return 1;
  if (strstr(low, "right")) return -1;
  if (n < 2) return 0;
  // a prefix L / l / R / r before a capital, '_' or '.': LHipJoint, lThigh, R_Foot
  if (strchr("LlRr", p[0]) && (isupper((unsigned char)p[1]) || p[1] == '_' || p[1] == '.'))
    return tolower((unsigned char)p[0]) == 'l' ? 1 : -1;
  // a suffix _L / .L / -l / " r", or a capital L / R after a lower-case letter: Foot_L, footL
  if (strchr("LlRr", p[n - 1]) &&
      (strchr("_.- ", p[n - 2]) || (isupper((unsigned char)p[n - 1]) && islower((unsigned char)p[n - 2]))))
    return tolower((unsigned char)p[n - 1]) == 'l' ? 1 : -1;
  // a marker in the middle: CC_Base_L_Thigh, Bip01.L.Foot, Bip01 L Thigh
  for (size_t i = 1; i + 1 < n; i++)
    if (strchr("_. ", p[i - 1]) && strchr("LlRr", p[i]) && strchr("_. ", p[i + 1]))
      return tolower((unsigned char)p[i]) == 'l' ? 1 : -1;
  return 0;
}

// the vocabulary of each role, tried in order (the first role whose word the name holds wins,
// so "forearm" is an elbow before "arm" is a shoulder, "upleg" a thigh before "leg" a knee)
typedef struct {
  int role;  // a leg role (CT_BVHLEG_*) + 0, an arm role + 10, 20 pelvis, 21 trunk
  const char* word;
} vocab;

static const vocab words[] = {
    {10 + CT_BVHARM_ELBOW, "forearm"}, {10 + CT_BVHARM_ELBOW, "lowerarm"},
    {10 + CT_BVHARM_ELBOW, "elbow"},   {10 + CT_BVHARM_SHOULDER, "upperarm"},
    {10 + CT_BVHARM_SHOULDER, "shoulder"}, {10 + CT_BVHARM_SHOULDER, "shldr"},
    {10 + CT_BVHARM_SHOULDER, "humerus"},  {10 + CT_BVHARM_SHOULDER, "arm"},
    {10 + CT_BVHARM_WRIST, "wrist"},   {10 + CT_BVHARM_WRIST, "hand"},
    {CT_BVHLEG_TOE, "toe"},            {CT_BVHLEG_THIGH, "upleg"},
    {CT_BVHLEG_THIGH, "upperleg"},     {CT_BVHLEG_THIGH, "thigh"},
    {CT_BVHLEG_THIGH, "femur"},        {CT_BVHLEG_KNEE, "lowerleg"},
    {CT_BVHLEG_KNEE, "knee"},          {CT_BVHLEG_KNEE, "calf"},
    {CT_BVHLEG_KNEE, "shin"},          {CT_BVHLEG_KNEE, "tibia"},
    {CT_BVHLEG_KNEE, "leg"},           {CT_BVHLEG_ANKLE, "ankle"},
    {CT_BVHLEG_ANKLE, "foot"},         {20, "pelvis"},
    {20, "hips"},                      {CT_BVHLEG_THIGH, "hip"},
    {21, "chest"},                     {21, "spine"},
    {21, "torso"},                     {21, "thorax"},
};

// the vocabulary's role code of a name, -1 when it names none
static int word_of(const char* name) {
  char low[CT_BVH_NAME_MAX];
  base_name(name, low, (int)sizeof(low));
  for (size_t i = 0; i < sizeof(words) / sizeof(words[0]); i++)
    if (strstr(low, words[i].word)) return words[i].role;
  return -1;
}

int ct_sk_name_role(const char* name, int role) {
  char low[CT_BVH_NAME_MAX];
  int want;
  base_name(name, low, (int)sizeof(low));
  if (role == CT_BVHROLE_PELVIS) want = 20;
  else if (role == CT_BVHROLE_TRUNK) want = 21;
  else if (role >= CT_BVHROLE_R_SHOULDER) want = 10 + (role - CT_BVHROLE_R_SHOULDER) % 3;
  else want = (role - CT_BVHROLE_R_THIGH) % 4;
  for (size_t i = 0; i < sizeof(words) / sizeof(words[0]); i++)
    if (strstr(low, words[i].word)) return words[i].role == want;
  return 0;
}

void ct_sk_set_role(ct_sk_det* d, int role, int joint, const char* fmt, ...) {
  ct_bvhskel* sk = d->sk;
  va_list ap;
  size_t n;
  sk->joint[role] = joint;
  sk->name_agrees[role] = 0;
  va_start(ap, fmt);
  vsnprintf(sk->why[role], sizeof(sk->why[role]), fmt, ap);
  va_end(ap);
  if (joint < 0) return;
  n = strlen(sk->why[role]);
  sk->name_agrees[role] = ct_sk_name_role(d->g.b->joint[joint].name, role);
  snprintf(sk->why[role] + n, sizeof(sk->why[role]) - n, "%s",
           sk->name_agrees[role] ? "; the name agrees" : "");
}
