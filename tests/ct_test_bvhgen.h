// ct_test_bvhgen.h: the same motion in another skeleton layout, for the tests of the skeleton
// detection, the retargeting and the export (test_bvhskel.c, test_export.c). A layout is a new
// hierarchy whose joints follow joints of a source clip: each new joint's world frame is its
// source joint's times a constant rotation B (so its local axes, and where its bones point,
// can be anything), in a world turned by Q (Y up to Z up) and scaled (units); joints can be
// dropped (their children hang on the joint above), renamed, reordered, given six channels
// whose positions are their OFFSETs (replacing them, as research datasets write them), split
// mid-bone by a joint that rolls about the bone, given side branches (twist bones), or a root
// on the ground below the hips (with Unreal's IK bones); the frames can be resampled and cut.
// The source's motion is unchanged by construction (a dropped joint's children get position
// channels where it moved them): only its description is, so the coach read from any layout
// must be the source's.
// A figure can also be written joint by joint, with a motion given by a function
// (gen_figure_text: a quadruped, a figure leaning over), its geometry known from its table.
#ifndef CT_TEST_BVHGEN_H
#define CT_TEST_BVHGEN_H

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/math/ct_mat3.h"
#include "ct/motion/ct_bvhwrite.h"

enum { GEN_FOLLOW = 0, GEN_MID, GEN_GROUND, GEN_TWIST };

typedef struct gen_joint_ {
  char name[CT_BVH_NAME_MAX];
  int parent;       // new index, -1 the root
  int kind;         // GEN_FOLLOW: the source joint src; GEN_MID: midway from src to its child
                    // src2, rolling about that bone; GEN_GROUND: src on the ground, unturned;
                    // GEN_TWIST: a leaf fixed to src, halfway along the bone to src2
  int src, src2;
  double B[9];      // the new frame = the source's frame B (GEN_FOLLOW, GEN_TWIST)
  double roll;      // rad: GEN_FOLLOW, a roll about its bone to src2 of this amplitude
                    // (sin of 2 pi t) that the GEN_MID below it takes back, as a rig whose
                    // bone is split into two joints shares its axial rotation
  int six;          // 1: six channels, the positions its OFFSET (replacing it)
  int end_src;      // the source point of its End Site: a joint (its origin), or -2 - j (the
                    // End Site of source joint j); -1 none
} gen_joint;

typedef struct gen_layout_ {
  int n;
  gen_joint j[CT_BVH_MAX_JOINTS];
  double Q[9];      // the world turned: new = Q source (rows)
  double scale;     // new units per source unit
  double fps;       // frames per second written
  double t_first;   // s of the source's first frame written
  double t_last;    // s of the source's last (clamped to the clip)
  char order[4];    // the rotation channels' order, "ZYX" (the default) or "XYZ", ...
  int no_root_pos;  // 1: the root has rotation channels only
} gen_layout;

// the source point p of a gen_joint's end_src at the source's global frames
static void gen_src_point(const ct_bvh* b, int pt, double R[][9], double p[][3], double out[3]) {
  if (pt >= 0) {
    memcpy(out, p[pt], sizeof(double[3]));
  } else {
    int j = -2 - pt;
    ctu_mat3_mul_v(out, R[j], b->joint[j].end);
    for (int i = 0; i < 3; i++) out[i] += p[j][i];
  }
}

// a rotation with its x axis along d (unit)
static void gen_x_along(double B[9], const double d_in[3]) {
  double d[3], y[3], z[3], n = sqrt(d_in[0] * d_in[0] + d_in[1] * d_in[1] + d_in[2] * d_in[2]);
  const double ref[3] = {0.3, 0.9, 0.3};
  for (int i = 0; i < 3; i++) d[i] = n > 0 ? d_in[i] / n : (i == 0);
  z[0] = d[1] * ref[2] - d[2] * ref[1];
  z[1] = d[2] * ref[0] - d[0] * ref[2];
  z[2] = d[0] * ref[1] - d[1] * ref[0];
  n = sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
  for (int i = 0; i < 3; i++) z[i] /= n;
  y[0] = z[1] * d[2] - z[2] * d[1];
  y[1] = z[2] * d[0] - z[0] * d[2];
  y[2] = z[0] * d[1] - z[1] * d[0];
  for (int i = 0; i < 3; i++) {
    B[3 * i] = d[i];
    B[3 * i + 1] = y[i];
    B[3 * i + 2] = z[i];
  }
}

// the world frame (R, origin) of new joint k at source time t (the source's frames given)
static void gen_frame(const ct_bvh* b, const gen_layout* L, int k, double t, double Rs[][9],
                      double ps[][3], double R[9], double o[3]) {
  const gen_joint* g = &L->j[k];
  double v[3];
  if (g->kind == GEN_GROUND) {  // the source point on the ground (the new world's up), unturned
    double up[3] = {L->Q[1], L->Q[4], L->Q[7]}, h;  // Q e_Y: the source's up in the new world
    ctu_mat3_mul_v(v, L->Q, ps[g->src]);
    h = v[0] * up[0] + v[1] * up[1] + v[2] * up[2];
    for (int i = 0; i < 3; i++) o[i] = L->scale * (v[i] - h * up[i]);
    for (int i = 0; i < 9; i++) R[i] = i % 4 == 0;
    return;
  }
  if (g->kind == GEN_MID) {  // midway along the bone, in the source joint's frame
    for (int i = 0; i < 3; i++) v[i] = 0.5 * (ps[g->src][i] + ps[g->src2][i]);
    ctu_mat3_mul(R, L->Q, Rs[g->src]);
    ctu_mat3_mul_v(o, L->Q, v);
    for (int i = 0; i < 3; i++) o[i] *= L->scale;
    return;
  }
  if (g->kind == GEN_FOLLOW && g->roll != 0) {  // rolled about its bone by -a
    double ax[3], n, Rr[9], c, s, a;
    const double* off = b->joint[g->src2].offset;
    n = sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]);
    for (int i = 0; i < 3; i++) ax[i] = off[i] / n;
    a = -g->roll * sin(2 * 3.14159265358979323846 * t);
    c = cos(a);
    s = sin(a);
    {
      const double K[9] = {0, -ax[2], ax[1], ax[2], 0, -ax[0], -ax[1], ax[0], 0};
      double K2[9];
      ctu_mat3_mul(K2, K, K);
      for (int i = 0; i < 9; i++) Rr[i] = (i % 4 == 0) + s * K[i] + (1 - c) * K2[i];
    }
    ctu_mat3_mul(R, Rs[g->src], Rr);
    ctu_mat3_mul(R, L->Q, R);
    ctu_mat3_mul_v(o, L->Q, ps[g->src]);
    for (int i = 0; i < 3; i++) o[i] *= L->scale;
    return;
  }
  if (g->kind == GEN_TWIST) {
    for (int i = 0; i < 3; i++) v[i] = 0.5 * (ps[g->src][i] + ps[g->src2][i]);
  } else {
    memcpy(v, ps[g->src], sizeof(v));
  }
  ctu_mat3_mul(R, Rs[g->src], g->B);
  ctu_mat3_mul(R, L->Q, R);
  ctu_mat3_mul_v(o, L->Q, v);
  for (int i = 0; i < 3; i++) o[i] *= L->scale;
}

static ct_bvh_channel gen_axis(char c) {
  return c == 'X' ? CT_BVH_XROT : c == 'Y' ? CT_BVH_YROT : CT_BVH_ZROT;
}

// the layout written as BVH text (malloc'd, caller frees; NULL on failure), the source's
// motion over [t_first, t_last] at L->fps
static char* gen_text(const ct_bvh* src, const gen_layout* L) {
  static double Rs[CT_BVH_MAX_JOINTS][9], ps[CT_BVH_MAX_JOINTS][3];
  static double R[CT_BVH_MAX_JOINTS][9], o[CT_BVH_MAX_JOINTS][3];
  static ct_bvh out;
  double t_last = L->t_last < ct_bvh_duration(src) ? L->t_last : ct_bvh_duration(src);
  int nf = (int)floor((t_last - L->t_first) * L->fps + 1e-9) + 1;
  char* text;
  size_t len;
  memset(&out, 0, sizeof(out));
  snprintf(out.file, sizeof(out.file), "generated");
  out.njoint = L->n;
  for (int k = 0; k < L->n; k++) {
    ct_bvh_joint* jt = &out.joint[k];
    int nc = 0;
    snprintf(jt->name, sizeof(jt->name), "%s", L->j[k].name);
    jt->parent = L->j[k].parent;
    jt->first = out.nchannel;
    if ((jt->parent < 0 && !L->no_root_pos) || L->j[k].six) {
      jt->channel[nc++] = CT_BVH_XPOS;
      jt->channel[nc++] = CT_BVH_YPOS;
      jt->channel[nc++] = CT_BVH_ZPOS;
      jt->pos_abs = jt->parent >= 0;
    }
    for (int i = 0; i < 3; i++) jt->channel[nc++] = gen_axis(L->order[0] ? L->order[i] : "ZYX"[i]);
    jt->nchannel = nc;
    out.nchannel += nc;
  }
  out.nframe = nf;
  out.frame_time = 1.0 / L->fps;
  out.data = (double*)calloc((size_t)nf * (size_t)out.nchannel, sizeof(double));
  if (!out.data) return NULL;
  for (int f = 0; f < nf; f++) {
    double t = L->t_first + f / L->fps;
    double* row = out.data + (size_t)f * (size_t)out.nchannel;
    if (t > t_last) t = t_last;
    ct_bvh_global(src, t, CT_BVH_SLERP, Rs, ps);
    for (int k = 0; k < L->n; k++) gen_frame(src, L, k, t, Rs, ps, R[k], o[k]);
    for (int k = 0; k < L->n; k++) {
      ct_bvh_joint* jt = &out.joint[k];
      int pa = jt->parent, nr = 0;
      double loc[9], lp[3], d[3], ang[3];
      if (pa >= 0) {
        for (int i = 0; i < 3; i++) d[i] = o[k][i] - o[pa][i];
        ctu_mat3_mul_tv(lp, R[pa], d);
        ctu_mat3_mul_tn(loc, R[pa], R[k]);
      } else {
        memcpy(lp, o[k], sizeof(lp));
        memcpy(loc, R[k], sizeof(loc));
      }
      if (f == 0) {  // the OFFSETs and End Sites from the first frame (rigid bones)
        if (pa >= 0) memcpy(jt->offset, lp, sizeof(lp));
        if (L->j[k].end_src != -1) {
          double e[3];
          gen_src_point(src, L->j[k].end_src, Rs, ps, e);
          ctu_mat3_mul_v(e, L->Q, e);
          for (int i = 0; i < 3; i++) d[i] = L->scale * e[i] - o[k][i];
          ctu_mat3_mul_tv(jt->end, R[k], d);
          jt->has_end = 1;
        }
      }
      for (int c = 0; c < jt->nchannel; c++)
        if (jt->channel[c] < CT_BVH_XROT) row[jt->first + c] = lp[c];
      ct_bvh_euler(jt, loc, f ? row - out.nchannel + jt->first + (jt->nchannel - 3) : NULL, ang);
      for (int c = 0; c < jt->nchannel; c++)
        if (jt->channel[c] >= CT_BVH_XROT) row[jt->first + c] = ang[nr++];
    }
  }
  text = ct_bvh_format(&out, &len);
  free(out.data);
  out.data = NULL;
  return text;
}

// ---------------------------------------------------------------- other vocabularies

// MotionBuilder names (LeftUpLeg, RightForeArm, ...) in another vocabulary: each suffix after
// Left / Right has a word, written with the side letter by fmt (word then side, or side then
// word when side_first); other names kept, with `other` before them ("%s" to keep them as is)
typedef struct gen_word_ {
  const char* mb;
  const char* word;
} gen_word;

static const char* gen_rename_mb(const char* name, const gen_word* map, int n, const char* fmt,
                                 int side_first, const char* other, char* buf, int sz) {
  for (int side = 0; side < 2; side++) {
    const char* pre = side ? "Left" : "Right";
    char lr = side ? 'L' : 'R';
    if (strncmp(name, pre, strlen(pre))) continue;
    for (int i = 0; i < n; i++)
      if (!strcmp(name + strlen(pre), map[i].mb)) {
        if (side_first) snprintf(buf, (size_t)sz, fmt, lr, map[i].word);
        else snprintf(buf, (size_t)sz, fmt, map[i].word, lr);
        return buf;
      }
  }
  snprintf(buf, (size_t)sz, other, name);
  return buf;
}

// the research datasets' names (UpperLeg_L, LowerLeg_R, Toes_L, UpperArm_R, ...)
static inline const char* gen_research_names(const char* name, char* buf, int sz) {
  static const gen_word map[] = {{"UpLeg", "UpperLeg"}, {"Leg", "LowerLeg"},  {"Foot", "Foot"},
                                 {"ToeBase", "Toes"},   {"Arm", "UpperArm"}, {"ForeArm", "LowerArm"},
                                 {"Hand", "Hand"},      {"Shoulder", "Shoulder"}};
  return gen_rename_mb(name, map, (int)(sizeof(map) / sizeof(map[0])), "%s_%c", 0, "%s", buf, sz);
}

// MakeHuman's (upperleg01.L, lowerleg01.R, foot.L, toe1-1.L)
static inline const char* gen_makehuman_names(const char* name, char* buf, int sz) {
  static const gen_word map[] = {{"UpLeg", "upperleg01"}, {"Leg", "lowerleg01"}, {"Foot", "foot"},
                                 {"ToeBase", "toe1-1"}};
  return gen_rename_mb(name, map, (int)(sizeof(map) / sizeof(map[0])), "%s.%c", 0, "%s", buf, sz);
}

// 3ds Max Biped's, with spaces (Bip01 L Thigh, Bip01 R Calf, Bip01 Hips, ...)
static inline const char* gen_biped_names(const char* name, char* buf, int sz) {
  static const gen_word map[] = {{"UpLeg", "Thigh"},   {"Leg", "Calf"},         {"Foot", "Foot"},
                                 {"ToeBase", "Toe0"},  {"Arm", "UpperArm"},     {"ForeArm", "Forearm"},
                                 {"Hand", "Hand"},     {"Shoulder", "Clavicle"}};
  return gen_rename_mb(name, map, (int)(sizeof(map) / sizeof(map[0])), "Bip01 %c %s", 1, "Bip01 %s",
                       buf, sz);
}

// Unreal's mannequin (thigh_l, calf_r, foot_l, ball_r, clavicle_l, upperarm_r, lowerarm_l,
// hand_r; pelvis, spine_01, ...)
static inline const char* gen_unreal_names(const char* name, char* buf, int sz) {
  static const gen_word map[] = {{"UpLeg", "thigh"},       {"Leg", "calf"},          {"Foot", "foot"},
                                 {"ToeBase", "ball"},      {"Arm", "upperarm"},      {"ForeArm", "lowerarm"},
                                 {"Hand", "hand"},         {"Shoulder", "clavicle"}, {"HipJoint", "hipjoint"}};
  static const char* const spine[][2] = {{"Hips", "pelvis"}, {"LowerBack", "spine_01"}, {"Spine", "spine_02"},
                                         {"Spine1", "spine_03"}, {"Neck", "neck_01"}, {"Head", "head"}};
  char lr[CT_BVH_NAME_MAX];
  for (size_t i = 0; i < sizeof(spine) / sizeof(spine[0]); i++)
    if (!strcmp(name, spine[i][0])) {
      snprintf(buf, (size_t)sz, "%s", spine[i][1]);
      return buf;
    }
  gen_rename_mb(name, map, (int)(sizeof(map) / sizeof(map[0])), "%s_%c", 0, "%s", lr, (int)sizeof(lr));
  for (int i = 0; lr[i]; i++) lr[i] = (char)tolower((unsigned char)lr[i]);
  snprintf(buf, (size_t)sz, "%s", lr);
  return buf;
}

// names that say nothing: j00, j01, ...
static inline const char* gen_no_names(const char* name, char* buf, int sz) {
  static int n;
  (void)name;
  snprintf(buf, (size_t)sz, "j%02d", n++ % 100);
  return buf;
}

// ---------------------------------------------------------------- layouts from a source

typedef struct gen_opts_ {
  const char* (*rename)(const char* name, char* buf, int buf_sz);  // NULL: the source's names
  int reverse;        // 1: every joint's children in reverse order
  int along_x;        // 1: each joint's frame turned so its main bone lies along its +X
  int six;            // 1: every joint with six channels (positions = OFFSETs)
  int z_up;           // 1: the world turned so the source's +Y is +Z
  int upside_down;    // 1: the world turned by 180 deg about X (a handstand)
  double scale;       // units (0: 1)
  int ground_root;    // 1: a root on the ground below the source's root
  int drop_toes;      // 1: no toe joints (the foot ends in an End Site at the toe)
  int split_legs;     // 1: thigh and shank each split mid-bone by a rolling joint
  int twist;          // 1: a twist leaf joint on each thigh and shank
  const char* drop;   // a name whose joints are dropped when it appears in them ("HipJoint")
  const char* prune;  // the joints whose names hold this are left out with their subtrees
  int no_root_pos;    // 1: the root without position channels
  int ik_feet;        // 1 (with ground_root): Unreal's IK bones, ik_foot_root on the root with
                      // ik_foot_l / ik_foot_r following the feet (six channels)
  double fps;         // 0: the source's
  double t_first;     // s
  char order[4];
} gen_opts;

// the source joint's child along its longest bone, or -1
static int gen_main_child(const ct_bvh* b, int j) {
  int best = -1;
  double bl = -1;
  for (int c = j + 1; c < b->njoint; c++)
    if (b->joint[c].parent == j) {
      double n = sqrt(b->joint[c].offset[0] * b->joint[c].offset[0] +
                      b->joint[c].offset[1] * b->joint[c].offset[1] +
                      b->joint[c].offset[2] * b->joint[c].offset[2]);
      if (n > bl) {
        bl = n;
        best = c;
      }
    }
  return best;
}

static int gen_has(const char* name, const char* word) {
  char a[CT_BVH_NAME_MAX], w[32];
  int i;
  for (i = 0; name[i] && i < CT_BVH_NAME_MAX - 1; i++) a[i] = (char)tolower((unsigned char)name[i]);
  a[i] = 0;
  for (i = 0; word[i] && i < 31; i++) w[i] = (char)tolower((unsigned char)word[i]);
  w[i] = 0;
  return strstr(a, w) != NULL;
}

static void gen_add(const ct_bvh* b, const gen_opts* o, gen_layout* L, int j, int parent);

static void gen_children(const ct_bvh* b, const gen_opts* o, gen_layout* L, int j, int parent) {
  int kids[CT_BVH_MAX_JOINTS], n = 0;
  for (int c = j + 1; c < b->njoint; c++)
    if (b->joint[c].parent == j) kids[n++] = c;
  for (int i = 0; i < n; i++) gen_add(b, o, L, kids[o->reverse ? n - 1 - i : i], parent);
}

static int gen_push(gen_layout* L, const char* name, int parent, int kind, int src, int src2) {
  gen_joint* g = &L->j[L->n];
  memset(g, 0, sizeof(*g));
  snprintf(g->name, sizeof(g->name), "%s", name);
  g->parent = parent;
  g->kind = kind;
  g->src = src;
  g->src2 = src2;
  g->end_src = -1;
  for (int i = 0; i < 9; i++) g->B[i] = i % 4 == 0;
  return L->n++;
}

static void gen_add(const ct_bvh* b, const gen_opts* o, gen_layout* L, int j, int parent) {
  const char* nm = b->joint[j].name;
  char buf[CT_BVH_NAME_MAX];
  int leg_bone = gen_has(nm, "UpLeg") || gen_has(nm, "Hip") || gen_has(nm, "Thigh") ||
                 gen_has(nm, "Leg") || gen_has(nm, "Knee") || gen_has(nm, "Shin");
  int k, mc = gen_main_child(b, j);
  if (gen_has(nm, "HipJoint") || gen_has(nm, "Hips") || gen_has(nm, "Collar")) leg_bone = 0;
  if (o->prune && strstr(nm, o->prune)) return;
  if ((o->drop && gen_has(nm, o->drop)) || (o->drop_toes && gen_has(nm, "Toe"))) {
    if (!(o->drop_toes && gen_has(nm, "Toe"))) {
      // the children hang on the joint above: where the dropped joint rotated (MotionBuilder's
      // LHipJoint does), their positions there move, so they get position channels
      int first = L->n;
      gen_children(b, o, L, j, parent);
      for (int c = first; c < L->n; c++)
        if (L->j[c].parent == parent) L->j[c].six = 1;
    }
    return;
  }
  k = gen_push(L, o->rename ? o->rename(nm, buf, (int)sizeof(buf)) : nm, parent, GEN_FOLLOW, j, -1);
  L->j[k].six = o->six;
  if (o->along_x) {
    double d[3] = {1, 0, 0};
    if (mc >= 0) memcpy(d, b->joint[mc].offset, sizeof(d));
    else if (b->joint[j].has_end) memcpy(d, b->joint[j].end, sizeof(d));
    gen_x_along(L->j[k].B, d);
  }
  if (b->joint[j].has_end) L->j[k].end_src = -2 - j;
  if (o->drop_toes && mc >= 0 && gen_has(b->joint[mc].name, "Toe")) L->j[k].end_src = mc;
  if (o->twist && leg_bone && mc >= 0) {
    char tw[CT_BVH_NAME_MAX];
    int t;
    snprintf(tw, sizeof(tw), "%.56sTwist", L->j[k].name);
    t = gen_push(L, tw, k, GEN_TWIST, j, mc);
    L->j[t].six = o->six;
    L->j[t].end_src = mc;  // its End Site at the joint below: a bone as long as half the real one
  }
  if (o->split_legs && leg_bone && mc >= 0) {
    char mid[CT_BVH_NAME_MAX];
    int m;
    snprintf(mid, sizeof(mid), "%.56s02", L->j[k].name);
    m = gen_push(L, mid, k, GEN_MID, j, mc);
    L->j[k].roll = 0.3;
    L->j[k].src2 = mc;
    L->j[m].six = o->six;
    // the rolling joint carries the bone's child; the other children stay on k
    gen_add(b, o, L, mc, m);
    for (int c = j + 1; c < b->njoint; c++)
      if (b->joint[c].parent == j && c != mc) gen_add(b, o, L, c, k);
    return;
  }
  gen_children(b, o, L, j, k);
}

// the layout of source b with options o
static void gen_layout_of(const ct_bvh* b, const gen_opts* o, gen_layout* L) {
  memset(L, 0, sizeof(*L));
  for (int i = 0; i < 9; i++) L->Q[i] = i % 4 == 0;
  if (o->z_up) {  // Rx(+90): Y -> Z, Z -> -Y
    const double Q[9] = {1, 0, 0, 0, 0, -1, 0, 1, 0};
    memcpy(L->Q, Q, sizeof(Q));
  }
  if (o->upside_down) {  // Rx(180)
    const double Q[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    memcpy(L->Q, Q, sizeof(Q));
  }
  L->scale = o->scale > 0 ? o->scale : 1;
  L->fps = o->fps > 0 ? o->fps : 1.0 / b->frame_time;
  L->t_first = o->t_first;
  L->t_last = ct_bvh_duration(b);
  snprintf(L->order, sizeof(L->order), "%s", o->order[0] ? o->order : "ZYX");
  L->no_root_pos = o->no_root_pos;
  if (o->ground_root) {
    int r = gen_push(L, o->rename ? "joint_Root" : "Root", -1, GEN_GROUND, 0, -1);
    L->j[r].six = 1;
    gen_add(b, o, L, 0, r);
    L->j[r + 1].six = 1;  // the hips move above the root: their position channels
    if (o->ik_feet) {
      int ik = gen_push(L, "ik_foot_root", r, GEN_GROUND, 0, -1);
      for (int side = 0; side < 2; side++) {
        int foot = ct_bvh_find(b, side ? "LeftFoot" : "RightFoot"), k;
        if (foot < 0) continue;
        k = gen_push(L, side ? "ik_foot_l" : "ik_foot_r", ik, GEN_FOLLOW, foot, -1);
        L->j[k].six = 1;
      }
    }
  } else {
    gen_add(b, o, L, 0, -1);
  }
}

// ---------------------------------------------------------------- figures by hand

// A skeleton written joint by joint (a quadruped, a figure leaning over), with a motion given
// by a function: the root's position and every joint's rotation about its own X, Y and Z
// (deg, composed Rz Ry Rx: the channels "Zrotation Yrotation Xrotation"). The geometry is the
// table's, so a test knows every length and direction without reading the clip back.
typedef struct gen_bone_ {
  const char* name;
  int parent;        // index in the table, -1 the root (first)
  double offset[3];  // file units, in the parent's frame
  double end[3];     // the End Site (all zero: none)
} gen_bone;

// root_pos (file units) and ang[j] = {x, y, z} (deg) of every joint at frame f, time t (s)
typedef void (*gen_pose_fn)(int f, double t, double root_pos[3], double (*ang)[3], void* user);

// the figure's BVH text (malloc'd, caller frees; NULL on failure): nframe frames at fps
static inline char* gen_figure_text(const gen_bone* bones, int n, int nframe, double fps,
                                    gen_pose_fn pose, void* user) {
  static ct_bvh out;
  static double ang[CT_BVH_MAX_JOINTS][3];
  size_t len;
  char* text;
  memset(&out, 0, sizeof(out));
  snprintf(out.file, sizeof(out.file), "figure");
  out.njoint = n;
  for (int k = 0; k < n; k++) {
    ct_bvh_joint* jt = &out.joint[k];
    int nc = 0;
    snprintf(jt->name, sizeof(jt->name), "%s", bones[k].name);
    jt->parent = bones[k].parent;
    jt->first = out.nchannel;
    memcpy(jt->offset, bones[k].offset, sizeof(jt->offset));
    memcpy(jt->end, bones[k].end, sizeof(jt->end));
    jt->has_end = bones[k].end[0] != 0 || bones[k].end[1] != 0 || bones[k].end[2] != 0;
    if (jt->parent < 0) {
      jt->channel[nc++] = CT_BVH_XPOS;
      jt->channel[nc++] = CT_BVH_YPOS;
      jt->channel[nc++] = CT_BVH_ZPOS;
    }
    jt->channel[nc++] = CT_BVH_ZROT;
    jt->channel[nc++] = CT_BVH_YROT;
    jt->channel[nc++] = CT_BVH_XROT;
    jt->nchannel = nc;
    out.nchannel += nc;
  }
  out.nframe = nframe;
  out.frame_time = 1.0 / fps;
  if (!(out.data = (double*)calloc((size_t)nframe * (size_t)out.nchannel, sizeof(double)))) return NULL;
  for (int f = 0; f < nframe; f++) {
    double* row = out.data + (size_t)f * (size_t)out.nchannel, root[3] = {0, 0, 0};
    memset(ang, 0, sizeof(ang));
    pose(f, f / fps, root, ang, user);
    for (int k = 0; k < n; k++) {
      double* v = row + out.joint[k].first;
      if (out.joint[k].parent < 0)
        for (int i = 0; i < 3; i++) *v++ = root[i];
      for (int i = 0; i < 3; i++) v[i] = ang[k][2 - i] * 3.14159265358979323846 / 180;
    }
  }
  text = ct_bvh_format(&out, &len);
  free(out.data);
  out.data = NULL;
  return text;
}

#endif
