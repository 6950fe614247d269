// test_bvhskel.c: the skeleton found by shape (ct_bvhskel.h, docs/coach-bvh.md):
//   - every shared clip (four layouts): the joint of each role, the up axis, the unit guessed,
//     the reference-pose frames skipped, the toes and the upper body;
//   - the same motion (the MotionBuilder walk 02_01) rewritten in other layouts by
//     ct_test_bvhgen.h: names without meaning, a namespace prefix, children reordered, Z up,
//     centimetres, inches and metres, six channels a joint, the research datasets' layout
//     (a root on the ground above the hips, six channels whose positions are the OFFSETs,
//     bones along each joint's +X, _L / _R names, XYZ order, 30 fps, starting mid-stride), a
//     MakeHuman-like leg split mid-bone by rolling joints with twist branches, no toe joints,
//     60 and 30 fps: each role found on the joint that follows the source's, and the coach's
//     pose the same as the source's (to 1e-5 rad where the frames are the same, 3 deg where
//     they are resampled or cut);
//   - the map: a role named overrides it, names the sides, a name not in the file and a role
//     out of chain order are errors at that role, and so is a named role that the roles found
//     after it are not below (a pelvis on a foot, a knee on the ankle, a trunk on a foot);
//   - what is no humanoid: one leg, no root translation, legs without feet, a single chain,
//     two pairs of legs (ambiguous, the candidates listed; resolved by the map): each refused
//     with the role named;
//   - what is found but looks like no humanoid (figures written joint by joint): a dog gets
//     the warnings four_legs and spine_not_upright (naming its other pair) and still runs, a
//     humanoid bent over at the waist spine_not_upright alone at its geometry's angle, the
//     same humanoid upright, every shared clip, every layout and the research fixture none;
//     a dog whose knees bend both ways is refused by the coach saying so, with the frames
//     bent each way counted from its pose;
//   - arms of 83 units whose hands end in an End Site at the fingertips: found, the forearm
//     the bone before the hand (they were "no pair of arms").
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_io.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/motion/ct_bvhskel.h"
#include "ct_test.h"
#include "ct_test_bvhgen.h"

#define MOCAP "../shared/data/mocap/"
#define DEG (3.14159265358979323846 / 180.0)

// ---------------------------------------------------------------- the shared clips

typedef struct {
  const char* file;
  const char* roles[CT_BVHROLE_N];  // in enum order, NULL: absent
  const char* unit;
  int ref_frames;
} clip_case;

static const clip_case clips[] = {
    {"cmu_131_01_start_walk_stop.bvh",
     {"Hips", "RightHip", "RightKnee", "RightAnkle", "RightToe", "LeftHip", "LeftKnee",
      "LeftAnkle", "LeftToe", "Chest2", "RightShoulder", "RightElbow", "RightWrist",
      "LeftShoulder", "LeftElbow", "LeftWrist"}, "CMU units", 0},
    {"cmu_02_01_walk_mb.bvh",
     {"Hips", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "LeftUpLeg", "LeftLeg",
      "LeftFoot", "LeftToeBase", "Spine1", "RightArm", "RightForeArm", "RightHand", "LeftArm",
      "LeftForeArm", "LeftHand"}, "CMU units", 0},
    {"cmu_49_04_run_leap_mb.bvh",
     {"Hips", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "LeftUpLeg", "LeftLeg",
      "LeftFoot", "LeftToeBase", "Spine1", "RightArm", "RightForeArm", "RightHand", "LeftArm",
      "LeftForeArm", "LeftHand"}, "CMU units", 1},
    {"cmu_02_03_run_jog_daz.bvh",
     {"hip", "rThigh", "rShin", "rFoot", NULL, "lThigh", "lShin", "lFoot", NULL, "chest",
      "rShldr", "rForeArm", "rHand", "lShldr", "lForeArm", "lHand"}, "centimetres", 5},
    {"cmu_07_04_slow_walk_ccrig.bvh",
     {"CC_Base_Pelvis", "CC_Base_R_Thigh", "CC_Base_R_Calf", "CC_Base_R_Foot",
      "CC_Base_R_ToeBase", "CC_Base_L_Thigh", "CC_Base_L_Calf", "CC_Base_L_Foot",
      "CC_Base_L_ToeBase", "CC_Base_Spine02", "CC_Base_R_Upperarm", "CC_Base_R_Forearm",
      "CC_Base_R_Hand", "CC_Base_L_Upperarm", "CC_Base_L_Forearm", "CC_Base_L_Hand"},
     "centimetres", 1},
};

// the codes of the JSON report's "warnings", joined by ","
static void json_warnings(const ct_bvhskel* sk, const ct_bvh* b, char* out, int out_sz) {
  cJSON* o = ct_bvhskel_json(sk, b);
  const cJSON *list = cJSON_GetObjectItemCaseSensitive(o, "warnings"), *e;
  int n = 0;
  out[0] = 0;
  CT_CHECK(cJSON_IsArray(list));
  cJSON_ArrayForEach(e, list) {
    const cJSON* code = cJSON_GetObjectItemCaseSensitive(e, "code");
    const cJSON* text = cJSON_GetObjectItemCaseSensitive(e, "text");
    CT_CHECK(cJSON_IsString(code) && cJSON_IsString(text) && text->valuestring[0]);
    if (cJSON_IsString(code)) n += snprintf(out + n, (size_t)(out_sz - n), "%s%s", n ? "," : "", code->valuestring);
  }
  cJSON_Delete(o);
}

static void test_shared_clips(void) {
  static ct_bvh b;
  for (size_t i = 0; i < sizeof(clips) / sizeof(clips[0]); i++) {
    const clip_case* c = &clips[i];
    char path[256], err[2048];
    ct_bvhskel sk;
    ct_bvhskel_def def = ct_default_bvhskel_def();
    snprintf(path, sizeof(path), MOCAP "%s", c->file);
    CT_CHECK(ct_bvh_load(&b, path, err, (int)sizeof(err)) == CT_OK);
    if (ct_bvhskel_find(&sk, &b, &def, err, (int)sizeof(err)) != CT_OK) {
      fprintf(stderr, "%s: %s\n", c->file, err);
      CT_CHECK(0);
      ct_bvh_free(&b);
      continue;
    }
    for (int r = 0; r < CT_BVHROLE_N; r++) {
      const char* got = sk.joint[r] >= 0 ? b.joint[sk.joint[r]].name : NULL;
      int ok = c->roles[r] ? got && !strcmp(got, c->roles[r]) : !got;
      if (!ok) fprintf(stderr, "%s: %s is %s, expected %s\n", c->file, ct_bvhrole_names[r],
                       got ? got : "(none)", c->roles[r] ? c->roles[r] : "(none)");
      CT_CHECK(ok);
    }
    CT_CHECK(sk.up_axis == 1 && sk.up_sign == 1);
    CT_CHECK(fabs(sk.facing[2]) > 0.9);  // they face +-Z at their start
    CT_CHECK(!strcmp(ct_bvhskel_units[sk.unit].name, c->unit));
    CT_CHECK(sk.ref_frames == c->ref_frames);
    CT_CHECK(sk.has_upper == 1 && sk.has_toe[0] == (c->roles[CT_BVHROLE_R_TOE] != NULL));
    CT_CHECK(sk.lr_agreement > 0.85);
    {  // a humanoid: no warning, and the report's list empty
      char codes[256];
      json_warnings(&sk, &b, codes, (int)sizeof(codes));
      if (sk.warnings) fprintf(stderr, "%s: warned: %s%s\n", c->file, sk.warning[0], sk.warning[1]);
      CT_CHECK(sk.warnings == 0 && !strcmp(codes, ""));
    }
    printf("%-32s up %s (legs %.1f deg off), %s (leg %.3g units), %d reference frame%s, L/R %.0f %%\n",
           c->file, ct_bvhskel_axis_name(sk.up_axis, sk.up_sign), sk.up_deviation / DEG,
           ct_bvhskel_units[sk.unit].name, sk.leg, sk.ref_frames, sk.ref_frames == 1 ? "" : "s",
           100 * sk.lr_agreement);
    ct_bvh_free(&b);
  }
}

// ---------------------------------------------------------------- the same motion, other layouts

static const char* mixamo(const char* name, char* buf, int sz) {
  snprintf(buf, (size_t)sz, "mixamorig:%s", name);
  return buf;
}

typedef struct {
  const char* name;
  gen_opts o;
  const char* unit;     // NULL: CMU units
  int same_frames;      // 1: the source's frames (the pose compared to 1e-9)
} variant;

static variant variants[] = {
    {"no meaning", {.rename = gen_no_names}, NULL, 1},
    {"Biped names with spaces", {.rename = gen_biped_names}, NULL, 1},
    {"namespace", {.rename = mixamo}, NULL, 1},
    {"reordered", {.reverse = 1}, NULL, 1},
    {"Z up", {.z_up = 1}, NULL, 1},
    {"centimetres", {.scale = 5.6444}, "centimetres", 1},
    {"inches", {.scale = 2.2222}, "inches", 1},
    {"metres", {.scale = 0.056444}, "metres", 1},
    {"six channels", {.six = 1}, NULL, 1},
    {"bones along +X", {.along_x = 1, .order = "XYZ"}, NULL, 1},
    {"research", {.rename = gen_research_names, .ground_root = 1, .six = 1, .along_x = 1, .drop = "HipJoint",
                  .fps = 30, .t_first = 0.5, .order = "XYZ", .scale = 0.056444}, "metres", 0},
    {"MakeHuman legs", {.rename = gen_makehuman_names, .split_legs = 1, .twist = 1}, NULL, 1},
    {"Unreal mannequin", {.rename = gen_unreal_names, .ground_root = 1, .twist = 1, .ik_feet = 1,
                          .z_up = 1, .scale = 5.6444, .drop = "HipJoint"}, "centimetres", 1},
    {"no toes", {.drop_toes = 1, .rename = gen_no_names}, NULL, 1},
    {"60 fps", {.fps = 60}, NULL, 0},
    {"30 fps, mid-stride", {.fps = 30, .t_first = 0.6}, NULL, 0},
};

// the angles of a pose as one list
static int pose_angles(const ct_gait_pose* p, double* a) {
  int n = 0;
  a[n++] = p->pelvis_tilt;
  a[n++] = p->pelvis_list;
  a[n++] = p->pelvis_torsion;
  a[n++] = p->trunk_tilt;
  a[n++] = p->thorax_torsion;
  for (int s = 0; s < 2; s++) {
    a[n++] = p->hip_flex[s];
    a[n++] = p->hip_abd[s];
    a[n++] = p->hip_rot[s];
    a[n++] = p->knee_flex[s];
    a[n++] = p->ankle_flex[s];
    a[n++] = p->ankle_inv[s];
    a[n++] = p->shoulder_flex[s];
    a[n++] = p->elbow_flex[s];
  }
  return n;
}

static double pose_diff(const ct_gait_pose* a, const ct_gait_pose* b, int toes) {
  double x[32], y[32], worst = 0;
  int n = pose_angles(a, x);
  pose_angles(b, y);
  for (int i = 0; i < n; i++) worst = fmax(worst, fabs(x[i] - y[i]));
  if (toes)
    for (int s = 0; s < 2; s++) worst = fmax(worst, fabs(a->toe_flex[s] - b->toe_flex[s]));
  return worst;
}

static void test_layouts(void) {
  static ct_bvh src, b;
  static gen_layout L;
  static ct_bvhcoach bs, bc;
  ct_bvhcoach_def cd = ct_default_bvhcoach_def();
  char err[2048];
  CT_CHECK(ct_bvh_load(&src, MOCAP "cmu_02_01_walk_mb.bvh", err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_bvhcoach_init(&bs, &src, &cd, err, (int)sizeof(err)) == CT_OK);
  if (!src.data) return;
  for (size_t v = 0; v < sizeof(variants) / sizeof(variants[0]); v++) {
    const variant* va = &variants[v];
    char* text;
    double worst = 0, tmax;
    int roles_ok = 1;
    gen_layout_of(&src, &va->o, &L);
    text = gen_text(&src, &L);
    CT_CHECK(text != NULL);
    if (!text || ct_bvh_parse(&b, text, va->name, err, (int)sizeof(err)) != CT_OK) {
      fprintf(stderr, "%s: %s\n", va->name, text ? err : "not written");
      CT_CHECK(0);
      free(text);
      continue;
    }
    free(text);
    if (ct_bvhcoach_init(&bc, &b, &cd, err, (int)sizeof(err)) != CT_OK) {
      fprintf(stderr, "%s: %s\n", va->name, err);
      CT_CHECK(0);
      ct_bvh_free(&b);
      continue;
    }
    // each role on the joint that follows the source's role joint
    for (int r = 0; r < CT_BVHROLE_N; r++) {
      int k = bc.skel.joint[r], want = bs.skel.joint[r];
      int drop = va->o.drop_toes && (r == CT_BVHROLE_R_TOE || r == CT_BVHROLE_L_TOE);
      int ok = drop ? k < 0 : (k >= 0 && L.j[k].kind == GEN_FOLLOW && L.j[k].src == want);
      if (!ok) fprintf(stderr, "%s: %s on '%s' (follows %d), expected the follower of '%s'\n",
                       va->name, ct_bvhrole_names[r], k >= 0 ? b.joint[k].name : "-",
                       k >= 0 ? L.j[k].src : -1, src.joint[want].name);
      roles_ok &= ok;
    }
    CT_CHECK(roles_ok);
    CT_CHECK(bc.skel.warnings == 0);
    CT_CHECK(bc.skel.up_axis == (va->o.z_up ? 2 : 1) && bc.skel.up_sign == 1);
    CT_CHECK(!strcmp(ct_bvhskel_units[bc.skel.unit].name, va->unit ? va->unit : "CMU units"));
    CT_CHECK(bc.skel.ref_frames == 0);
    // the coach: the same pose at the same instants of the motion
    tmax = fmin(bc.duration, bs.duration - va->o.t_first);
    for (double t = 0; t <= tmax; t += 0.05) {
      ct_gait_pose p, q;
      CT_CHECK(ct_bvhcoach_pose(&bc, t, &p) == CT_OK && ct_bvhcoach_pose(&bs, t + va->o.t_first, &q) == CT_OK);
      worst = fmax(worst, pose_diff(&p, &q, !va->o.drop_toes && va->same_frames));
    }
    if (!(worst < (va->same_frames ? 1e-5 : 3 * DEG))) {
      ct_gait_pose p, q;
      double x[32], y[32];
      int n;
      fprintf(stderr, "%s: the pose differs by %.3g deg:", va->name, worst / DEG);
      ct_bvhcoach_pose(&bc, 0.5, &p);
      ct_bvhcoach_pose(&bs, 0.5 + va->o.t_first, &q);
      n = pose_angles(&p, x);
      pose_angles(&q, y);
      for (int i = 0; i < n; i++) fprintf(stderr, " %.2f", (x[i] - y[i]) / DEG);
      fprintf(stderr, "\n");
    }
    CT_CHECK(worst < (va->same_frames ? 1e-5 : 3 * DEG));
    printf("layout %-20s %3d joints %3d channels: roles as the source's, pose within %.2g deg\n",
           va->name, b.njoint, b.nchannel, worst / DEG);
    ct_bvh_free(&b);
  }
  ct_bvh_free(&src);
}

// ---------------------------------------------------------------- the map

static int find_variant(const ct_bvh* src, const gen_opts* o, ct_bvh* b, const ct_bvhskel_def* def,
                        ct_bvhskel* sk, char* err, int err_sz) {
  static gen_layout L;
  char* text;
  ct_status s;
  gen_layout_of(src, o, &L);
  text = gen_text(src, &L);
  if (!text || ct_bvh_parse(b, text, "variant.bvh", err, err_sz) != CT_OK) {
    free(text);
    return -1;
  }
  free(text);
  s = ct_bvhskel_find(sk, b, def, err, err_sz);
  return (int)s;
}

static void test_map(void) {
  static ct_bvh src, b;
  ct_bvhskel sk, auto_sk;
  ct_bvhskel_def def = ct_default_bvhskel_def();
  gen_opts none = {0};
  char err[2048];
  CT_CHECK(ct_bvh_load(&src, MOCAP "cmu_02_01_walk_mb.bvh", err, (int)sizeof(err)) == CT_OK);
  if (!src.data) return;
  CT_CHECK(ct_bvhskel_find(&auto_sk, &src, &def, err, (int)sizeof(err)) == CT_OK);
  // the same as found, named: the same result, marked named
  snprintf(def.map[CT_BVHROLE_L_KNEE], CT_BVH_NAME_MAX, "LeftLeg");
  CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(!memcmp(sk.joint, auto_sk.joint, sizeof(sk.joint)) && sk.named[CT_BVHROLE_L_KNEE]);
  // the sides named the other way round: the chains follow the map
  def = ct_default_bvhskel_def();
  snprintf(def.map[CT_BVHROLE_R_THIGH], CT_BVH_NAME_MAX, "LeftUpLeg");
  snprintf(def.map[CT_BVHROLE_L_THIGH], CT_BVH_NAME_MAX, "RightUpLeg");
  CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(sk.joint[CT_BVHROLE_R_KNEE] == auto_sk.joint[CT_BVHROLE_L_KNEE]);
  CT_CHECK(sk.joint[CT_BVHROLE_L_ANKLE] == auto_sk.joint[CT_BVHROLE_R_ANKLE]);
  // a joint not in the file, a role out of chain order: errors naming the role
  def = ct_default_bvhskel_def();
  snprintf(def.map[CT_BVHROLE_R_ANKLE], CT_BVH_NAME_MAX, "RightFootX");
  CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  CT_CHECK(strstr(err, "bvh_map.right_ankle: no joint 'RightFootX'") != NULL);
  def = ct_default_bvhskel_def();
  snprintf(def.map[CT_BVHROLE_R_ANKLE], CT_BVH_NAME_MAX, "RightUpLeg");
  CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  CT_CHECK(strstr(err, "bvh_map.right_ankle: 'RightUpLeg' is not below the role before it 'RightLeg'") != NULL);
  // a named role that the found roles after it are not below: an error at that entry (the
  // hierarchy of 02_01 says where each joint is: the thighs are children of Hips, not of a
  // foot; RightFoot is the ankle, not above it)
  {
    static const char* const cases[][3] = {
        {"pelvis", "LeftFoot", "bvh_map.pelvis: the thighs 'RightUpLeg' and 'LeftUpLeg' (found by "
                               "shape) are not below 'LeftFoot'"},
        {"right_knee", "RightFoot", "bvh_map.right_knee: the right_ankle 'RightFoot' (found by "
                                    "shape) is not below 'RightFoot'"},
        {"right_knee", "LeftFoot", "bvh_map.right_knee: the right_ankle 'LeftFoot' (found by "
                                   "shape) is not below 'LeftFoot'"},
        {"right_ankle", "RightToeBase", "bvh_map.right_ankle: the right_toe 'RightToeBase'"},
        {"trunk", "LeftFoot", "bvh_map.trunk: the shoulders 'RightArm' and 'LeftArm' (found by "
                              "shape) are not below 'LeftFoot'"},
        {"trunk", "RightArm", "bvh_map.trunk: the shoulders 'RightArm' and 'LeftArm'"},
        {"right_shoulder", "RightHand", "bvh_map.right_shoulder: the right_elbow 'RightForeArm'"},
    };
    for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
      def = ct_default_bvhskel_def();
      snprintf(def.map[ct_bvhrole_find(cases[i][0])], CT_BVH_NAME_MAX, "%s", cases[i][1]);
      err[0] = 0;
      CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_ERR_CONFIG);
      if (!strstr(err, cases[i][2])) {
        fprintf(stderr, "map %s=%s: '%s' does not say '%s'\n", cases[i][0], cases[i][1], err, cases[i][2]);
        CT_CHECK(0);
      }
    }
  }
  // names that keep the chains' order: the same as found, or a pelvis above the legs' junction
  {
    static const char* const good[][2] = {{"pelvis", "Hips"}, {"trunk", "Spine"}, {"trunk", "LowerBack"},
                                          {"right_toe", "RightToeBase"}, {"left_shoulder", "LeftArm"}};
    for (size_t i = 0; i < sizeof(good) / sizeof(good[0]); i++) {
      def = ct_default_bvhskel_def();
      snprintf(def.map[ct_bvhrole_find(good[i][0])], CT_BVH_NAME_MAX, "%s", good[i][1]);
      CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_OK);
      CT_CHECK(sk.joint[ct_bvhrole_find(good[i][0])] == ct_bvh_find(&src, good[i][1]));
    }
  }
  // a knee named on the other leg: that leg is the right one
  def = ct_default_bvhskel_def();
  snprintf(def.map[CT_BVHROLE_R_KNEE], CT_BVH_NAME_MAX, "LeftLeg");
  CT_CHECK(ct_bvhskel_find(&sk, &src, &def, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(sk.joint[CT_BVHROLE_R_THIGH] == auto_sk.joint[CT_BVHROLE_L_THIGH]);
  // a name-less clip, its knees named: found on them
  def = ct_default_bvhskel_def();
  none.rename = gen_no_names;
  CT_CHECK(find_variant(&src, &none, &b, &def, &sk, err, (int)sizeof(err)) == CT_OK);
  ct_bvh_free(&b);
  ct_bvh_free(&src);
}

// ---------------------------------------------------------------- no humanoid

static void expect_refusal(const ct_bvh* src, const gen_opts* o, const char* what, const char* needle) {
  static ct_bvh b;
  ct_bvhskel sk;
  ct_bvhskel_def def = ct_default_bvhskel_def();
  char err[2048] = "";
  int s = find_variant(src, o, &b, &def, &sk, err, (int)sizeof(err));
  CT_CHECK(s != CT_OK && s != -1);
  if (!strstr(err, needle)) {
    fprintf(stderr, "%s: '%s' does not say '%s'\n", what, err, needle);
    CT_CHECK(0);
  }
  printf("refused, %s: %s\n", what, err);
  ct_bvh_free(&b);
}

// a figure whose arms (r, s, below b) are held straight up and are as long as its legs (p, q,
// below the root a), swaying
static const char* arms_up(void) {
  static char text[8192];
  const char* limb =
      "JOINT %s\n{\nOFFSET %g %d 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "JOINT %sk\n{\nOFFSET 0 %d 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "JOINT %sa\n{\nOFFSET 0 %d 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "End Site\n{\nOFFSET 0 %g 1.5\n}\n}\n}\n}\n";
  int n = snprintf(text, sizeof(text),
                   "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
                   "Zrotation Yrotation Xrotation\n");
  n += snprintf(text + n, sizeof(text) - (size_t)n, limb, "p", -1.0, -1, "p", -4, "p", -4, -0.5);
  n += snprintf(text + n, sizeof(text) - (size_t)n, limb, "q", 1.0, -1, "q", -4, "q", -4, -0.5);
  n += snprintf(text + n, sizeof(text) - (size_t)n,
                "JOINT b\n{\nOFFSET 0 4 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
                "JOINT h\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
                "End Site\n{\nOFFSET 0 1 0\n}\n}\n");
  n += snprintf(text + n, sizeof(text) - (size_t)n, limb, "r", -1.0, 1, "r", 4, "r", 4, 0.5);
  n += snprintf(text + n, sizeof(text) - (size_t)n, limb, "s", 1.0, 1, "s", 4, "s", 4, 0.5);
  n += snprintf(text + n, sizeof(text) - (size_t)n, "}\n}\nMOTION\nFrames: 20\nFrame Time: 0.05\n");
  for (int f = 0; f < 20; f++) {
    double a = 15 * sin(0.5 * f);
    n += snprintf(text + n, sizeof(text) - (size_t)n, "%d 9 0 0 0 0", f);
    // each limb's three joints bend about X, knees and elbows twice as much
    for (int k = 0; k < 2 * 9; k++)
      n += snprintf(text + n, sizeof(text) - (size_t)n, " %g", k % 3 == 2 ? (k % 9 == 5 ? 2 : 1) * (k < 9 ? a : -a) : 0.0);
    n += snprintf(text + n, sizeof(text) - (size_t)n, " 0 0 0 0 0 0");
    for (int k = 0; k < 2 * 9; k++)
      n += snprintf(text + n, sizeof(text) - (size_t)n, " %g", k % 3 == 2 ? (k % 9 == 5 ? 2 : 1) * (k < 9 ? -a : a) : 0.0);
    n += snprintf(text + n, sizeof(text) - (size_t)n, "\n");
  }
  return text;
}

static void test_refusals(void) {
  static ct_bvh src, b;
  gen_opts o;
  char err[2048] = "";
  ct_bvhskel sk;
  ct_bvhskel_def def = ct_default_bvhskel_def();
  CT_CHECK(ct_bvh_load(&src, MOCAP "cmu_02_01_walk_mb.bvh", err, (int)sizeof(err)) == CT_OK);
  if (!src.data) return;
  memset(&o, 0, sizeof(o));
  o.prune = "RHipJoint";
  expect_refusal(&src, &o, "one leg", "right_thigh, left_thigh: no pair of legs");
  memset(&o, 0, sizeof(o));
  o.no_root_pos = 1;
  expect_refusal(&src, &o, "no root translation", "pelvis: the root 'Hips' has no position channels");
  memset(&o, 0, sizeof(o));
  o.prune = "Foot";
  expect_refusal(&src, &o, "legs without feet", "needs a thigh, a shank and a foot");
  // a single chain (a snake): no pair of legs
  {
    static char text[4096];
    int n = snprintf(text, sizeof(text), "HIERARCHY\nROOT c0\n{\nOFFSET 0 0 0\nCHANNELS 6 "
                     "Xposition Yposition Zposition Zrotation Yrotation Xrotation\n");
    for (int k = 1; k < 6; k++)
      n += snprintf(text + n, sizeof(text) - (size_t)n, "JOINT c%d\n{\nOFFSET 0 -2 0\nCHANNELS "
                    "3 Zrotation Yrotation Xrotation\n", k);
    n += snprintf(text + n, sizeof(text) - (size_t)n, "End Site\n{\nOFFSET 0 -1 0\n}\n");
    for (int k = 0; k < 6; k++) n += snprintf(text + n, sizeof(text) - (size_t)n, "}\n");
    n += snprintf(text + n, sizeof(text) - (size_t)n, "MOTION\nFrames: 3\nFrame Time: 0.1\n");
    for (int f = 0; f < 3; f++) {
      n += snprintf(text + n, sizeof(text) - (size_t)n, "%d 10 0 0 0 0", f);
      for (int k = 1; k < 6; k++) n += snprintf(text + n, sizeof(text) - (size_t)n, " %d 0 0", 5 * f);
      n += snprintf(text + n, sizeof(text) - (size_t)n, "\n");
    }
    CT_CHECK(ct_bvh_parse(&b, text, "snake.bvh", err, (int)sizeof(err)) == CT_OK);
    CT_CHECK(ct_bvhskel_find(&sk, &b, &def, err, (int)sizeof(err)) == CT_ERR_MODEL);
    CT_CHECK(strstr(err, "snake.bvh: right_thigh, left_thigh: no pair of legs") != NULL);
    printf("refused, a single chain: %s\n", err);
    ct_bvh_free(&b);
  }
  // the clip turned upside down: the arms still hang along the trunk, towards the legs, so
  // the legs are found without names; up is where the legs are not
  memset(&o, 0, sizeof(o));
  o.upside_down = 1;
  o.rename = gen_no_names;
  {
    static gen_layout L;
    gen_layout_of(&src, &o, &L);
    CT_CHECK(find_variant(&src, &o, &b, &def, &sk, err, (int)sizeof(err)) == CT_OK);
    CT_CHECK(sk.joint[CT_BVHROLE_L_KNEE] >= 0 && L.j[sk.joint[CT_BVHROLE_L_KNEE]].src == ct_bvh_find(&src, "LeftLeg"));
    CT_CHECK(sk.up_axis == 1 && sk.up_sign == -1);
    ct_bvh_free(&b);
  }
  // arms held straight up, as long as the legs: two pairs of limbs point away from the rest
  // of the body; ambiguous without names, the candidates listed; the map decides
  CT_CHECK(ct_bvh_parse(&b, arms_up(), "arms_up.bvh", err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_bvhskel_find(&sk, &b, &def, err, (int)sizeof(err)) == CT_ERR_MODEL);
  CT_CHECK(strstr(err, "the legs are ambiguous") && strstr(err, "'p' and 'q' below 'a'") &&
           strstr(err, "'r' and 's' below 'b'"));
  printf("refused, arms up as long as the legs: %s\n", err);
  snprintf(def.map[CT_BVHROLE_R_THIGH], CT_BVH_NAME_MAX, "p");
  snprintf(def.map[CT_BVHROLE_L_THIGH], CT_BVH_NAME_MAX, "q");
  CT_CHECK(ct_bvhskel_find(&sk, &b, &def, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(sk.joint[CT_BVHROLE_PELVIS] == ct_bvh_find(&b, "a") &&
           sk.joint[CT_BVHROLE_R_ANKLE] == ct_bvh_find(&b, "pa") && sk.up_axis == 1 && sk.up_sign == 1);
  ct_bvh_free(&b);
  ct_bvh_free(&src);
}

// ---------------------------------------------------------------- figures that are no humanoid

// A dog (Y up, walking +Z, left +X, units ~cm): the pelvis 50 high with the hind legs (hip,
// stifle, hock, paw: 18 + 16 + 12 down to the ground), a tail behind, a horizontal spine of 40
// to the chest 52 high with the front legs (shoulder, elbow, wrist, paw: 4 + 21 + 20 + 6 down
// to the ground), the neck and head in front. Bones straight down at zero; the pose bends
// them. A walk at 1 Hz: each leg swings +-20 deg about X, a quarter period after the one before
// (left hind, left fore, right hind, right fore).
enum { DOG_HIPS = 0, DOG_TAIL = 1, DOG_LHIP = 4, DOG_RHIP = 8, DOG_SPINE = 12, DOG_CHEST = 14,
       DOG_LSH = 17, DOG_RSH = 21, DOG_N = 25 };
static const gen_bone dog_bones[DOG_N] = {
    {"Hips", -1, {0, 0, 0}, {0, 0, 0}},
    {"Tail1", 0, {0, 2, -6}, {0, 0, 0}},
    {"Tail2", 1, {0, -1, -10}, {0, 0, 0}},
    {"Tail3", 2, {0, -2, -10}, {0, -2, -8}},
    {"L_Hip", 0, {8, -3, 0}, {0, 0, 0}},
    {"L_Stifle", 4, {0, -18, 0}, {0, 0, 0}},
    {"L_Hock", 5, {0, -16, 0}, {0, 0, 0}},
    {"L_HindPaw", 6, {0, -11, 3}, {0, -1, 5}},
    {"R_Hip", 0, {-8, -3, 0}, {0, 0, 0}},
    {"R_Stifle", 8, {0, -18, 0}, {0, 0, 0}},
    {"R_Hock", 9, {0, -16, 0}, {0, 0, 0}},
    {"R_HindPaw", 10, {0, -11, 3}, {0, -1, 5}},
    {"Spine1", 0, {0, 2, 12}, {0, 0, 0}},
    {"Spine2", 12, {0, 0, 14}, {0, 0, 0}},
    {"Chest", 13, {0, 0, 14}, {0, 0, 0}},
    {"Neck", 14, {0, 6, 8}, {0, 0, 0}},
    {"Head", 15, {0, 6, 6}, {0, 0, 12}},
    {"L_Shoulder", 14, {8, -4, 2}, {0, 0, 0}},
    {"L_Elbow", 17, {0, -21, 0}, {0, 0, 0}},
    {"L_Wrist", 18, {0, -20, 0}, {0, 0, 0}},
    {"L_FrontPaw", 19, {0, -6, 2}, {0, -1, 5}},
    {"R_Shoulder", 14, {-8, -4, 2}, {0, 0, 0}},
    {"R_Elbow", 21, {0, -21, 0}, {0, 0, 0}},
    {"R_Wrist", 22, {0, -20, 0}, {0, 0, 0}},
    {"R_FrontPaw", 23, {0, -6, 2}, {0, -1, 5}},
};

typedef struct {
  int knees_both_ways;  // 1: the stifles straight at rest, bending +-35 deg (both ways)
} dog_opts;

static void dog_pose(int f, double t, double root[3], double (*ang)[3], void* user) {
  const dog_opts* o = (const dog_opts*)user;
  const double w = 2 * 3.14159265358979323846;
  const int hind[2] = {DOG_LHIP, DOG_RHIP}, fore[2] = {DOG_LSH, DOG_RSH};
  (void)f;
  root[0] = 0;
  root[1] = 50;
  root[2] = 40 * t;
  for (int s = 0; s < 2; s++) {
    double ph = w * (t - 0.5 * s), pf = w * (t - 0.5 * s - 0.25);
    int h = hind[s], fr = fore[s];
    if (o->knees_both_ways) {
      ang[h][0] = 20 * sin(ph);
      ang[h + 1][0] = 35 * sin(ph);
      ang[h + 2][0] = 10 * sin(ph);
    } else {  // the stifle bent forward (as a knee), the hock back
      ang[h][0] = -15 + 20 * sin(ph);
      ang[h + 1][0] = 35 + 10 * sin(ph);
      ang[h + 2][0] = -20 + 8 * sin(ph);
    }
    ang[fr][0] = 20 * sin(pf);
    ang[fr + 1][0] = o->knees_both_ways ? 35 * sin(pf) : -20 + 10 * sin(pf);  // the elbow back
    ang[fr + 2][0] = o->knees_both_ways ? 10 * sin(pf) : 20 + 8 * sin(pf);    // the wrist forward
  }
  ang[DOG_TAIL][0] = 10 * sin(2 * w * t);
}

// the dog's BVH text (caller frees)
static char* dog_text(const dog_opts* o) {
  return gen_figure_text(dog_bones, DOG_N, 120, 60, dog_pose, (void*)o);
}

// A stick humanoid (Y up, walking +Z, left +X, cm): hips 95 high, legs 5 + 42 + 42 + 6 down
// to the ground, a spine of 8 + 20 to the chest, the shoulders 17 to each side and 18 above
// it, arms 29 + 26 + 9 hanging, neck and head. A walk at 1 Hz; `lean` turns the spine 90 deg
// about X at its base, so the upper body is horizontal (bent over at the waist) while the
// legs walk as before.
enum { ST_HIPS = 0, ST_LHIP = 1, ST_RHIP = 5, ST_SPINE = 9, ST_LARM = 13, ST_RARM = 16, ST_N = 19 };
static const gen_bone stick_bones[ST_N] = {
    {"Hips", -1, {0, 0, 0}, {0, 0, 0}},
    {"LeftUpLeg", 0, {9, -5, 0}, {0, 0, 0}},
    {"LeftLeg", 1, {0, -42, 0}, {0, 0, 0}},
    {"LeftFoot", 2, {0, -42, 0}, {0, 0, 0}},
    {"LeftToe", 3, {0, -6, 12}, {0, 0, 6}},
    {"RightUpLeg", 0, {-9, -5, 0}, {0, 0, 0}},
    {"RightLeg", 5, {0, -42, 0}, {0, 0, 0}},
    {"RightFoot", 6, {0, -42, 0}, {0, 0, 0}},
    {"RightToe", 7, {0, -6, 12}, {0, 0, 6}},
    {"Spine", 0, {0, 8, 0}, {0, 0, 0}},
    {"Chest", 9, {0, 20, 0}, {0, 0, 0}},
    {"Neck", 10, {0, 22, 0}, {0, 0, 0}},
    {"Head", 11, {0, 8, 0}, {0, 18, 0}},
    {"LeftArm", 10, {17, 18, 0}, {0, 0, 0}},
    {"LeftForeArm", 13, {0, -29, 0}, {0, 0, 0}},
    {"LeftHand", 14, {0, -26, 0}, {0, -9, 0}},
    {"RightArm", 10, {-17, 18, 0}, {0, 0, 0}},
    {"RightForeArm", 16, {0, -29, 0}, {0, 0, 0}},
    {"RightHand", 17, {0, -26, 0}, {0, -9, 0}},
};

static void stick_pose(int f, double t, double root[3], double (*ang)[3], void* user) {
  const int lean = *(const int*)user;
  const double w = 2 * 3.14159265358979323846;
  (void)f;
  root[1] = 95;
  root[2] = 120 * t;
  for (int s = 0; s < 2; s++) {
    double ph = w * (t - 0.5 * s), k = sin(ph);
    int h = s ? ST_RHIP : ST_LHIP, a = s ? ST_RARM : ST_LARM;
    ang[h][0] = -25 * cos(ph);              // the hip swings, the knee bends one way only
    ang[h + 1][0] = 5 + 50 * (k > 0 ? k : 0);
    ang[h + 2][0] = -10 * cos(ph);
    ang[a][0] = 15 * cos(ph);               // the arm opposite to its side's leg
    ang[a + 1][0] = -15;
  }
  ang[ST_SPINE][0] = lean ? 90 : 0;
}

static char* stick_text(int lean) {
  return gen_figure_text(stick_bones, ST_N, 120, 60, stick_pose, &lean);
}

// find the skeleton of a figure's text (freed here)
static ct_status figure_find(char* text, const char* file, ct_bvh* b, ct_bvhskel* sk, char* err,
                             int err_sz) {
  ct_bvhskel_def def = ct_default_bvhskel_def();
  ct_status s = text ? ct_bvh_parse(b, text, file, err, err_sz) : CT_ERR_NOMEM;
  free(text);
  return s == CT_OK ? ct_bvhskel_find(sk, b, &def, err, err_sz) : s;
}

// the dog: found (its front or hind legs as the legs) with both warnings, whose texts name
// the other pair and the shoulders' or the rest's direction; the coach still runs on it
static void test_quadruped(void) {
  static ct_bvh b;
  static ct_bvhcoach bc;
  ct_bvhskel sk;
  ct_bvhcoach_def cd = ct_default_bvhcoach_def();
  dog_opts o = {0};
  char err[2048] = "", codes[256];
  int thigh, hind;
  CT_CHECK(figure_find(dog_text(&o), "dog.bvh", &b, &sk, err, (int)sizeof(err)) == CT_OK);
  if (!b.data) return;
  // the legs are one of the two pairs of the table; the warning names the other
  thigh = sk.joint[CT_BVHROLE_R_THIGH];
  hind = thigh == DOG_RHIP;
  CT_CHECK(hind || thigh == DOG_RSH);
  CT_CHECK(sk.joint[CT_BVHROLE_L_THIGH] == (hind ? DOG_LHIP : DOG_LSH));
  CT_CHECK(sk.warnings == (1u << CT_BVHWARN_FOUR_LEGS | 1u << CT_BVHWARN_SPINE_TILTED));
  {
    char want[256];
    snprintf(want, sizeof(want), "the chains through '%s' and '%s' below '%s' are as long",
             hind ? "L_Shoulder" : "L_Hip", hind ? "R_Shoulder" : "R_Hip", hind ? "Chest" : "Hips");
    if (!strstr(sk.warning[CT_BVHWARN_FOUR_LEGS], want)) {
      fprintf(stderr, "dog: '%s' does not say '%s'\n", sk.warning[CT_BVHWARN_FOUR_LEGS], want);
      CT_CHECK(0);
    }
  }
  CT_CHECK(strstr(sk.warning[CT_BVHWARN_SPINE_TILTED], "deg from up (+Y, found from the legs)") != NULL);
  json_warnings(&sk, &b, codes, (int)sizeof(codes));
  CT_CHECK(!strcmp(codes, "four_legs,spine_not_upright"));
  printf("dog: legs '%s' and '%s'; warning four_legs: %s\n", b.joint[thigh].name,
         b.joint[sk.joint[CT_BVHROLE_L_THIGH]].name, sk.warning[CT_BVHWARN_FOUR_LEGS]);
  printf("dog: warning spine_not_upright: %s\n", sk.warning[CT_BVHWARN_SPINE_TILTED]);
  CT_CHECK(ct_bvhcoach_init(&bc, &b, &cd, err, (int)sizeof(err)) == CT_OK);  // warned, not refused
  CT_CHECK(bc.skel.warnings == sk.warnings);
  ct_bvh_free(&b);
}

// a dog whose knees bend both ways (straight at rest, +-35 deg): the coach's refusal says so,
// with the counts of frames each way (from the pose: 35 sin of the leg's phase beyond 20 deg)
static void test_knees_both_ways(void) {
  static ct_bvh b;
  static ct_bvhcoach bc;
  ct_bvhskel sk;
  ct_bvhcoach_def cd = ct_default_bvhcoach_def();
  dog_opts o = {1};
  char err[2048] = "", want[256];
  int knee, n[2] = {0, 0}, first = -1;
  double lag;
  CT_CHECK(figure_find(dog_text(&o), "dog.bvh", &b, &sk, err, (int)sizeof(err)) == CT_OK);
  if (!b.data) return;
  knee = sk.joint[CT_BVHROLE_R_KNEE];
  CT_CHECK(knee == DOG_RHIP + 1 || knee == DOG_RSH + 1);
  lag = 0.5 + (knee == DOG_RSH + 1 ? 0.25 : 0);  // the right legs' phase lags (dog_pose)
  for (int f = 0; f < 120; f++) {
    double a = 35 * sin(2 * 3.14159265358979323846 * (f / 60.0 - lag));
    if (fabs(a) > 20) {
      if (first < 0) first = a < 0;
      n[(a < 0) != first]++;
    }
  }
  CT_CHECK(ct_bvhcoach_init(&bc, &b, &cd, err, (int)sizeof(err)) == CT_ERR_MODEL);
  snprintf(want, sizeof(want), "dog.bvh: right_knee '%s' bends both ways: of the %d frames where "
           "it bends more than 20 deg, %d bend one way and %d the other", b.joint[knee].name,
           n[0] + n[1], n[0], n[1]);
  if (!strstr(err, want) || !strstr(err, "coach.bvh_map") || !strstr(err, "warning four_legs")) {
    fprintf(stderr, "knees both ways: '%s' does not say '%s'\n", err, want);
    CT_CHECK(0);
  }
  printf("refused, a dog's knees bending both ways: %s\n", err);
  ct_bvh_free(&b);
}

// a humanoid walking, then bent over at the waist (spine horizontal, legs walking as before):
// no warning, then spine_not_upright alone, at the angle of the table's geometry (the
// shoulders' midpoint 8 + 0 up and 0 + 20 + 18 forward of the hips: atan2(38, 8)), the roles
// unchanged
static void test_leaning(void) {
  static ct_bvh b;
  ct_bvhskel up, lean;
  char err[2048] = "", codes[256], want[128];
  CT_CHECK(figure_find(stick_text(0), "stick.bvh", &b, &up, err, (int)sizeof(err)) == CT_OK);
  if (!b.data) return;
  CT_CHECK(up.warnings == 0 && up.has_upper && up.joint[CT_BVHROLE_R_KNEE] == ST_RHIP + 1);
  json_warnings(&up, &b, codes, (int)sizeof(codes));
  CT_CHECK(!strcmp(codes, ""));
  ct_bvh_free(&b);
  CT_CHECK(figure_find(stick_text(1), "lean.bvh", &b, &lean, err, (int)sizeof(err)) == CT_OK);
  if (!b.data) return;
  CT_CHECK(!memcmp(up.joint, lean.joint, sizeof(up.joint)));
  CT_CHECK(lean.warnings == 1u << CT_BVHWARN_SPINE_TILTED);
  snprintf(want, sizeof(want), "to the shoulders ('RightArm' and 'LeftArm') is %.0f deg from up",
           atan2(38, 8) * 180 / 3.14159265358979323846);
  if (!strstr(lean.warning[CT_BVHWARN_SPINE_TILTED], want)) {
    fprintf(stderr, "leaning: '%s' does not say '%s'\n", lean.warning[CT_BVHWARN_SPINE_TILTED], want);
    CT_CHECK(0);
  }
  json_warnings(&lean, &b, codes, (int)sizeof(codes));
  CT_CHECK(!strcmp(codes, "spine_not_upright"));
  printf("bent over: warning spine_not_upright: %s\n", lean.warning[CT_BVHWARN_SPINE_TILTED]);
  ct_bvh_free(&b);
}

// a fixture of tests/data for the command-line and Blender tests: CT_WRITE_FIXTURES=1 rewrites
// it from text, else it must hold what the generator writes (every value within 1e-6)
static void check_fixture(const char* path, const char* text) {
  static ct_bvh fix, gen;
  char err[2048];
  double worst = 0;
  CT_CHECK(text && ct_bvh_parse(&gen, text, "generated", err, (int)sizeof(err)) == CT_OK);
  if (getenv("CT_WRITE_FIXTURES") && !strcmp(getenv("CT_WRITE_FIXTURES"), "1")) {
    CT_CHECK(text && ct_write_atomic(path, text, strlen(text), err, (int)sizeof(err)) == CT_OK);
    printf("wrote %s\n", path);
  }
  if (ct_bvh_load(&fix, path, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "%s\n(regenerate: CT_WRITE_FIXTURES=1 <build>/tests/test_bvhskel)\n", err);
    CT_CHECK(0);
  } else {
    CT_CHECK(fix.njoint == gen.njoint && fix.nchannel == gen.nchannel && fix.nframe == gen.nframe);
    for (size_t i = 0; fix.nchannel == gen.nchannel && fix.nframe == gen.nframe &&
                       i < (size_t)fix.nframe * (size_t)fix.nchannel; i++)
      worst = fmax(worst, fabs(fix.data[i] - gen.data[i]));
    CT_CHECK(worst < 1e-6);
    ct_bvh_free(&fix);
  }
  ct_bvh_free(&gen);
}

// tests/data/research_layout.bvh: 02_01 in the research datasets' layout (as in test_layouts),
// found with no warning; tests/data/quadruped.bvh: the dog (test_quadruped)
static void test_fixture(void) {
  static ct_bvh src, fix;
  static gen_layout L;
  const char* path = CT_SOURCE_DIR "/tests/data/research_layout.bvh";
  const variant* va = NULL;
  dog_opts dog = {0};
  char err[2048], *text;
  ct_bvhskel sk;
  ct_bvhskel_def def = ct_default_bvhskel_def();
  for (size_t v = 0; v < sizeof(variants) / sizeof(variants[0]); v++)
    if (!strcmp(variants[v].name, "research")) va = &variants[v];
  CT_CHECK(va && ct_bvh_load(&src, MOCAP "cmu_02_01_walk_mb.bvh", err, (int)sizeof(err)) == CT_OK);
  if (!va || !src.data) return;
  gen_layout_of(&src, &va->o, &L);
  text = gen_text(&src, &L);
  check_fixture(path, text);
  free(text);
  text = dog_text(&dog);
  check_fixture(CT_SOURCE_DIR "/tests/data/quadruped.bvh", text);
  free(text);
  if (ct_bvh_load(&fix, path, err, (int)sizeof(err)) == CT_OK) {
    CT_CHECK(ct_bvhskel_find(&sk, &fix, &def, err, (int)sizeof(err)) == CT_OK && sk.warnings == 0);
    ct_bvh_free(&fix);
  }
  ct_bvh_free(&src);
}

// the stick humanoid with arms of 83 units (the shoulder 18.4 from the chest, upper arm 28,
// forearm 22) whose hands have no finger joints, their End Sites at the fingertips 14.6 away:
// the hand is as long as half the upper arm, so it was taken for the forearm, with no joint
// after it, and the walk had "no pair of arms"; now the forearm is the last such bone that
// ends at a joint
static void test_long_hands(void) {
  static ct_bvh b;
  static gen_bone bones[ST_N];
  ct_bvhskel sk;
  char err[2048] = "";
  int lean = 0;
  memcpy(bones, stick_bones, sizeof(bones));
  for (int s = 0; s < 2; s++) {
    const double sg = s ? -1 : 1;
    const int a = s ? ST_RARM : ST_LARM;
    bones[a].offset[0] = 12 * sg;
    bones[a].offset[1] = 14;
    bones[a + 1].offset[1] = -28;
    bones[a + 2].offset[1] = -22;
    bones[a + 2].end[1] = -(83 - sqrt(12 * 12 + 14 * 14) - 28 - 22);
  }
  CT_CHECK(figure_find(gen_figure_text(bones, ST_N, 120, 60, stick_pose, &lean), "hands.bvh", &b,
                       &sk, err, (int)sizeof(err)) == CT_OK);
  if (!b.data) return;
  CT_CHECK(sk.has_upper);
  for (int s = 0; s < 2; s++) {
    const int a = s ? ST_LARM : ST_RARM;  // roles: 0 right, 1 left
    CT_CHECK(sk.joint[CT_BVHROLE_ARM(s, CT_BVHARM_SHOULDER)] == a);
    CT_CHECK(sk.joint[CT_BVHROLE_ARM(s, CT_BVHARM_ELBOW)] == a + 1);
    CT_CHECK(sk.joint[CT_BVHROLE_ARM(s, CT_BVHARM_WRIST)] == a + 2);
    CT_CHECK(strstr(sk.why[CT_BVHROLE_ARM(s, CT_BVHARM_ELBOW)], "ends at a joint") != NULL);
  }
  CT_CHECK(sk.joint[CT_BVHROLE_TRUNK] == ST_SPINE + 1);
  printf("long hands: %s\n", sk.why[CT_BVHROLE_L_ELBOW]);
  ct_bvh_free(&b);
}

int main(void) {
  test_fixture();
  test_shared_clips();
  test_layouts();
  test_map();
  test_refusals();
  test_quadruped();
  test_knees_both_ways();
  test_leaning();
  test_long_hands();
  return ct_test_finish("test_bvhskel");
}
