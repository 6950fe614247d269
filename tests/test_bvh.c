// test_bvh.c: the strict BVH reader (corrupt files name the file and the line), the evaluation
// between frames, the CMU clip, its retargeting onto the walker (the segments' frames match the
// clip's, the angles have the expected ranges and are continuous) and a walk run on it.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/math/ct_mat3.h"
#include <unistd.h>

#include "ct/motion/ct_bvh.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/walk/ct_walker.h"
#include "ct/exp/ct_walkexp.h"
#include "ct_test.h"

#define DEG (180.0 / 3.14159265358979323846)
#define CMU CT_SOURCE_DIR "/../shared/data/mocap/cmu_131_01_start_walk_stop.bvh"

// a small valid file: line numbers matter to the corrupt cases below
static const char* const tmpl[20] = {
    "HIERARCHY",
    "ROOT Hips",
    "{",
    "  OFFSET 0 0 0",
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",
    "  JOINT Leg",
    "  {",
    "    OFFSET 0 -1 0",
    "    CHANNELS 3 Zrotation Xrotation Yrotation",
    "    End Site",
    "    {",
    "      OFFSET 0 -1 0",
    "    }",
    "  }",
    "}",
    "MOTION",
    "Frames: 2",
    "Frame Time: 0.5",
    "0 1 0 0 0 0 0 0 90",
    "1 1 0 0 0 90 0 0 0",
};

// the template with line `line` (1-based) replaced by text (NULL deletes it) into path
static void write_case(const char* path, int line, const char* text) {
  FILE* fp = fopen(path, "w");
  if (!fp) return;
  for (int i = 0; i < 20; i++) {
    if (i + 1 == line) {
      if (text) fprintf(fp, "%s\n", text);
    } else {
      fprintf(fp, "%s\n", tmpl[i]);
    }
  }
  fclose(fp);
}

// what other exporters write: keywords and channel names in other cases, a brace on the
// joint's line, names with spaces (3ds Max Biped's "Bip01 L Thigh"); position channels that
// restate the OFFSET (research datasets: they replace it) or move from it (they add)
static void test_other_writers(void) {
  static const char* const text =
      "hierarchy\nroot Bip01 Pelvis {\n offset 0 10 0\n channels 6 XPOSITION yposition Zposition "
      "ZROTATION Xrotation yrotation\n joint Bip01 L Thigh {\n  Offset 1 -1 0\n  CHANNELS 6 "
      "Xposition Yposition Zposition Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET "
      "0 -4 0\n  }\n }\n}\nmotion\nframes: 2\nframe time: 0.5\n"
      "0 0.5 0 0 0 0 1 -1 0 0 0 0\n1 0.5 0 0 0 0 1.001 -1 0 0 0 0\n";
  ct_bvh b;
  double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  char err[512] = "";
  CT_CHECK(ct_bvh_parse(&b, text, "writers.bvh", err, sizeof(err)) == CT_OK);
  if (!b.data) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  CT_CHECK(b.njoint == 2 && !strcmp(b.joint[0].name, "Bip01 Pelvis") && !strcmp(b.joint[1].name, "Bip01 L Thigh"));
  CT_CHECK(ct_bvh_find(&b, "Bip01 L Thigh") == 1 && b.joint[1].has_end);
  CT_CHECK(b.joint[0].channel[0] == CT_BVH_XPOS && b.joint[0].channel[5] == CT_BVH_YROT);
  // the root's channels move from its OFFSET: added (y = 10 + 0.5); the thigh's restate it:
  // they replace it (the thigh 1 unit to the side, not 2)
  CT_CHECK(!b.joint[0].pos_abs && b.joint[1].pos_abs);
  ct_bvh_global(&b, 0, CT_BVH_LINEAR, R, p);
  CT_CHECK_NEAR(p[0][1], 10.5, 1e-12);
  CT_CHECK_NEAR(p[1][0], 1, 1e-12);
  CT_CHECK_NEAR(p[1][1], 9.5, 1e-12);
  ct_bvh_global(&b, 0.5, CT_BVH_LINEAR, R, p);
  CT_CHECK_NEAR(p[1][0], 1 + 1.001, 1e-12);  // the root moved by 1
  ct_bvh_free(&b);
}

static void test_small_file(void) {
  char path[256], err[512];
  ct_bvh b;
  double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  snprintf(path, sizeof(path), "/tmp/test_bvh_%ld_ok.bvh", (long)getpid());
  write_case(path, 0, NULL);
  CT_CHECK(ct_bvh_load(&b, path, err, sizeof(err)) == CT_OK);
  CT_CHECK(b.njoint == 2 && b.nchannel == 9 && b.nframe == 2);
  CT_CHECK_NEAR(b.frame_time, 0.5, 0);
  CT_CHECK(b.joint[1].parent == 0 && b.joint[1].has_end && b.joint[1].first == 6);
  CT_CHECK(b.joint[1].channel[1] == CT_BVH_XROT);
  CT_CHECK_NEAR(ct_bvh_duration(&b), 0.5, 1e-15);
  // frame 1: root at (1,1,0) turned 90 deg about x: the leg's origin goes to (1, 1, -1)
  ct_bvh_global(&b, 0.5, CT_BVH_SLERP, R, p);
  CT_CHECK_NEAR(p[1][0], 1, 1e-12);
  CT_CHECK_NEAR(p[1][1], 1, 1e-12);
  CT_CHECK_NEAR(p[1][2], -1, 1e-12);
  // halfway: 45 deg about x for the root, by slerp and linearly; position halfway
  for (int k = 0; k < 2; k++) {
    ct_bvh_local(&b, 0.25, k ? CT_BVH_LINEAR : CT_BVH_SLERP, R, p);
    CT_CHECK_NEAR(p[0][0], 0.5, 1e-12);
    CT_CHECK_NEAR(R[0][8], cos(45 / DEG), 1e-12);
    CT_CHECK_NEAR(R[0][7], sin(45 / DEG), 1e-12);
    CT_CHECK_NEAR(R[1][0], cos(45 / DEG), 1e-12);  // the leg: 90 -> 0 about y
  }
  // outside the clip: clamped
  ct_bvh_local(&b, 7.0, CT_BVH_SLERP, R, p);
  CT_CHECK_NEAR(p[0][0], 1, 1e-12);
  ct_bvh_free(&b);
  remove(path);
}

// every corrupt case names the file and the line
static void test_corrupt_files(void) {
  static const struct {
    int line;
    const char* text;
    int err_line;
    const char* says;
  } cases[] = {
      {10, "    Ending Site", 10, "unknown keyword 'Ending' in joint 'Leg'"},
      {9, "    CHANNELS 3 Zrotation Xrotation Wrotation", 9, "unknown channel 'Wrotation'"},
      {9, "    CHANNELS 7 Zrotation Xrotation Yrotation", 9, "CHANNELS of joint 'Leg'"},
      {8, "    OFFSET 0 -1 abc", 8, "OFFSET of joint 'Leg': 'abc' is not a number"},
      {14, NULL, 15, "unbalanced braces: MOTION inside joint 'Hips'"},
      {15, "} }", 15, "unbalanced braces"},
      {17, "Frame: 2", 17, "missing 'Frames:'"},
      {17, "Frames: 2.5", 17, "not a positive integer"},
      {18, "FrameTime: 0.5", 18, "missing 'Frame Time:'"},
      {18, "Frame Time: -1", 18, "not a positive number"},
      {20, "1 1 0 0 0 90 0 0", 20, "frame 2 has 8 values, expected 9"},
      {20, "1 1 0 0 0 90 0 0 0 4", 20, "frame 2 has more than 9 values"},
      {19, "0 1 0 0 0 0 0 x 90", 19, "frame 1, value 8 (joint 'Leg' Xrotation): 'x' is not a number"},
      {20, NULL, 20, "truncated motion: 1 of 2 frames"},
      {20, "1 1 0 0 0 90 0 0 0\n1 1 0 0 0 0 0 0 0", 21, "more frame rows than Frames: 2"},
      {1, "HIERARCH", 1, "expected 'HIERARCHY'"},
      // a frame time outside [1e-5, 60] s: a frame count over any span overflowed below 2.3e-10
      {18, "Frame Time: 1e-10", 18, "Frame Time: 1e-10 s is out of range [1e-05, 60] s"},
      {18, "Frame Time: 9.99e-6", 18, "Frame Time: 9.99e-06 s is out of range"},
      {18, "Frame Time: 60.001", 18, "it is the time between two frames, not a frame rate"},
      {18, "Frame Time: 1e300", 18, "Frame Time: 1e+300 s is out of range"},
  };
  const int n = (int)(sizeof(cases) / sizeof(cases[0]));
  for (int i = 0; i < n; i++) {
    char path[256], err[512] = "", where[300];
    ct_bvh b;
    snprintf(path, sizeof(path), "/tmp/test_bvh_%ld_case%d.bvh", (long)getpid(), i);
    write_case(path, cases[i].line, cases[i].text);
    snprintf(where, sizeof(where), "%s:%d: ", path, cases[i].err_line);
    CT_CHECK(ct_bvh_load(&b, path, err, sizeof(err)) != CT_OK);
    CT_CHECK(b.data == NULL);
    if (!strstr(err, where) || !strstr(err, cases[i].says)) {
      fprintf(stderr, "case %d: '%s' lacks '%s' or '%s'\n", i, err, where, cases[i].says);
      CT_CHECK(0);
    }
    remove(path);
  }
  {
    char err[512] = "";
    ct_bvh b;
    CT_CHECK(ct_bvh_load(&b, "/nonexistent/x.bvh", err, sizeof(err)) == CT_ERR_IO);
    CT_CHECK(strstr(err, "/nonexistent/x.bvh") != NULL);
  }
}

// the same clip in other encodings: a UTF-8 byte order mark, CR LF and CR-only line ends; and
// the frame time's bounds themselves, which are read
static void test_encodings(void) {
  char lf[1024], other[1100], err[512] = "";
  ct_bvh a, b;
  int n = 0;
  for (int i = 0; i < 20; i++) n += snprintf(lf + n, sizeof(lf) - (size_t)n, "%s\n", tmpl[i]);
  CT_CHECK(ct_bvh_parse(&a, lf, "lf.bvh", err, sizeof(err)) == CT_OK);
  for (int k = 0; k < 3; k++) {
    int m = 0;
    if (k == 0) m = snprintf(other, sizeof(other), "\xEF\xBB\xBF%s", lf);
    for (int i = 0; k > 0 && i < 20; i++)
      m += snprintf(other + m, sizeof(other) - (size_t)m, "%s%s", tmpl[i], k == 1 ? "\r\n" : "\r");
    CT_CHECK(m < (int)sizeof(other));
    err[0] = 0;
    CT_CHECK(ct_bvh_parse(&b, other, "other.bvh", err, sizeof(err)) == CT_OK);
    if (!b.data) {
      fprintf(stderr, "encoding %d: %s\n", k, err);
      continue;
    }
    CT_CHECK(b.njoint == a.njoint && b.nframe == a.nframe && b.nchannel == a.nchannel);
    CT_CHECK(!memcmp(b.data, a.data, sizeof(double) * (size_t)(a.nframe * a.nchannel)));
    ct_bvh_free(&b);
  }
  // an error in a CR-only file still names its line
  snprintf(other, sizeof(other), "HIERARCHY\rROOT Hips\r{\r  OFFSET 0 0 x\r");
  CT_CHECK(ct_bvh_parse(&b, other, "cr.bvh", err, sizeof(err)) != CT_OK);
  CT_CHECK(strstr(err, "cr.bvh:4: OFFSET of joint 'Hips': 'x' is not a number") != NULL);
  ct_bvh_free(&a);
  {  // the bounds are inside the range
    char path[256];
    snprintf(path, sizeof(path), "/tmp/test_bvh_%ld_ft.bvh", (long)getpid());
    write_case(path, 18, "Frame Time: 1e-5");
    CT_CHECK(ct_bvh_load(&b, path, err, sizeof(err)) == CT_OK && b.frame_time == 1e-5);
    ct_bvh_free(&b);
    write_case(path, 18, "Frame Time: 60");
    CT_CHECK(ct_bvh_load(&b, path, err, sizeof(err)) == CT_OK && b.frame_time == 60);
    ct_bvh_free(&b);
    remove(path);
  }
}

// found by fuzzing (docs/reliability.md): a short file claiming many frames of many channels
// is truncated, not a request for their memory (61 GB here), and any time is clamped, 1e300
// and infinity too (they overflowed the int of the frame index: undefined, in practice the
// first frames)
static void test_fuzz_findings(void) {
  static char text[512 * 1024];
  static ct_bvh b;
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  static const char* const six = "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation";
  char err[512] = "";
  int n = snprintf(text, sizeof(text), "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n%s\n", six);
  for (int j = 1; j < CT_BVH_MAX_JOINTS; j++)
    n += snprintf(text + n, sizeof(text) - (size_t)n, "JOINT j%d\n{\nOFFSET 0 1 0\n%s\n", j, six);
  for (int j = 0; j < CT_BVH_MAX_JOINTS; j++) n += snprintf(text + n, sizeof(text) - (size_t)n, "}\n");
  n += snprintf(text + n, sizeof(text) - (size_t)n, "MOTION\nFrames: 10000000\nFrame Time: 0.01\n");
  for (int f = 0; f < 3; f++) {  // the root's x = the frame's index
    n += snprintf(text + n, sizeof(text) - (size_t)n, "%d", f);
    for (int k = 1; k < 6 * CT_BVH_MAX_JOINTS; k++) n += snprintf(text + n, sizeof(text) - (size_t)n, " 0");
    n += snprintf(text + n, sizeof(text) - (size_t)n, "\n");
  }
  CT_CHECK(n < (int)sizeof(text));
  CT_CHECK(ct_bvh_parse(&b, text, "many.bvh", err, sizeof(err)) == CT_ERR_CONFIG);
  CT_CHECK(strstr(err, "truncated motion: 3 of 10000000 frames") != NULL);
  CT_CHECK(b.data == NULL);
  // the same with its 3 frames: read, and evaluated at any time (the last frame after the clip)
  n = (int)(strstr(text, "Frames: ") - text);
  memcpy(text + n, "Frames: 3       ", 16);
  CT_CHECK(ct_bvh_parse(&b, text, "many.bvh", err, sizeof(err)) == CT_OK);
  ct_bvh_global(&b, 1e300, CT_BVH_SLERP, R, p);
  CT_CHECK_NEAR(p[0][0], 2, 1e-12);
  CT_CHECK_NEAR(p[CT_BVH_MAX_JOINTS - 1][1], CT_BVH_MAX_JOINTS - 1, 1e-9);
  ct_bvh_local(&b, INFINITY, CT_BVH_LINEAR, R, p);
  CT_CHECK_NEAR(p[0][0], 2, 1e-12);
  CT_CHECK_NEAR(R[0][0], 1, 1e-12);
  ct_bvh_free(&b);
}

static void test_cmu_file(void) {
  static ct_bvh b;
  char err[512];
  static const char* const legs[2][5] = {
      {"RHipJoint", "RightHip", "RightKnee", "RightAnkle", "RightToe"},
      {"LHipJoint", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe"}};
  CT_CHECK(ct_bvh_load(&b, CMU, err, sizeof(err)) == CT_OK);
  CT_CHECK(b.njoint == 31);
  CT_CHECK(b.nchannel == 6 + 3 * 30);
  CT_CHECK(b.nframe == 994);
  CT_CHECK_NEAR(b.frame_time, 1.0 / 120, 1e-6);
  CT_CHECK(strcmp(b.joint[0].name, "Hips") == 0);
  for (int s = 0; s < 2; s++)
    for (int k = 0; k < 5; k++) {
      int j = ct_bvh_find(&b, legs[s][k]);
      CT_CHECK(j >= 0);
      if (j >= 0 && k > 0) CT_CHECK(b.joint[j].parent == ct_bvh_find(&b, legs[s][k - 1]));
    }
  CT_CHECK(b.joint[ct_bvh_find(&b, "LeftToe")].has_end);
  ct_bvh_free(&b);
}

// angle between two rotations (deg), and between their z axes (deg)
static double rot_angle(const double a[9], const double c[9]) {
  double tr = 0, x;
  for (int i = 0; i < 9; i++) tr += a[i] * c[i];
  x = (tr - 1) / 2;
  return acos(x > 1 ? 1 : x < -1 ? -1 : x) * DEG;
}
static double z_angle(const double a[9], const double c[9]) {
  double x = a[2] * c[2] + a[5] * c[5] + a[8] * c[8];
  return acos(x > 1 ? 1 : x < -1 ? -1 : x) * DEG;
}

// the retargeted pose drives the walker's segments to the clip's own orientations: exactly
// for the pelvis, thighs and shanks; for the feet and toes, exactly for the sole's normal
// (the foot's rotation about it is dropped: the walker's ankle has no such joint)
static void test_retarget(void) {
  static ct_bvh b;
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  static const char* const bodies[2][4] = {{"r_thigh", "r_shank", "r_foot", "r_toes"},
                                           {"l_thigh", "l_shank", "l_foot", "l_toes"}};
  char err[512];
  ct_bvhcoach bc;
  ct_bvhcoach_def def = ct_default_bvhcoach_def();
  ct_walker_def wd = ct_default_walker_def();
  ct_walker_map map;
  mjModel* m;
  mjData* d;
  double frame_err = 0, sole_err = 0, yaw_dropped = 0;
  double hip_min[2] = {1e9, 1e9}, hip_max[2] = {-1e9, -1e9}, knee_max[2] = {0, 0};
  double knee_min[2] = {1e9, 1e9}, x_walk0 = 0, x_walk1 = 0, jump = 0, interp_gap = 0;
  ct_gait_pose prev, pose, lin;
  if (ct_bvh_load(&b, CMU, err, sizeof(err)) != CT_OK ||
      ct_bvhcoach_init(&bc, &b, &def, err, sizeof(err)) != CT_OK) {
    fprintf(stderr, "%s\n", err);
    CT_CHECK(0);
    return;
  }
  printf("clip: leg %.3f units, %.5f m/unit (CMU: 0.0564), heading %.2f deg, %.3f s\n", bc.bvh_leg,
         bc.scale, bc.heading * DEG, bc.duration);
  CT_CHECK(bc.bvh_leg > 14 && bc.bvh_leg < 14.5);
  CT_CHECK(bc.scale > 0.055 && bc.scale < 0.065);
  CT_CHECK(fabs(bc.heading) < 10 / DEG);
  CT_CHECK_NEAR(bc.duration, 993.0 / 120, 1e-3);  // no reference frame: from frame 0
  m = ct_walker_load(&wd, err, sizeof(err));
  CT_CHECK(m != NULL);
  if (!m) return;
  d = mj_makeData(m);
  CT_CHECK(ct_walker_map_init(&map, m, err, sizeof(err)) == CT_OK);
  ct_bvhcoach_pose(&bc, 0, &prev);
  for (int k = 0; k * 0.02 <= bc.duration; k++) {
    double t = k * 0.02, A[9], W[9];
    const double* C[4];
    CT_CHECK(ct_bvhcoach_pose(&bc, t, &pose) == CT_OK);
    ct_walker_pose_qpos(&map, m, &pose, 0.9, d->qpos);
    mj_kinematics(m, d);
    ct_bvh_global(&b, bc.t0 + t, def.interp, R, p);
    ctu_mat3_mul(A, R[bc.j_pelvis], bc.C_pelvis);
    ctu_mat3_mul(A, bc.world, A);
    frame_err = fmax(frame_err, rot_angle(A, d->xmat + 9 * mj_name2id(m, mjOBJ_BODY, "pelvis")));
    for (int s = 0; s < 2; s++) {
      const int j[4] = {bc.j_thigh[s], bc.j_knee[s], bc.j_ankle[s], bc.j_toe[s]};
      C[0] = bc.C_thigh[s];
      C[1] = bc.C_shank[s];
      C[2] = bc.C_foot[s];
      C[3] = bc.C_toe[s];
      for (int q = 0; q < 4; q++) {
        ctu_mat3_mul(A, R[j[q]], C[q]);
        ctu_mat3_mul(A, bc.world, A);
        memcpy(W, d->xmat + 9 * mj_name2id(m, mjOBJ_BODY, bodies[s][q]), sizeof(W));
        if (q < 2) frame_err = fmax(frame_err, rot_angle(A, W));
        if (q == 2) sole_err = fmax(sole_err, z_angle(A, W));
        if (q == 2) yaw_dropped = fmax(yaw_dropped, rot_angle(A, W));
      }
      // the walking part of the clip (about 4 to 6 s: start, walk; then the stop)
      if (t >= 4.0 && t <= 6.0) {
        hip_min[s] = fmin(hip_min[s], pose.hip_flex[s] * DEG);
        hip_max[s] = fmax(hip_max[s], pose.hip_flex[s] * DEG);
        knee_min[s] = fmin(knee_min[s], pose.knee_flex[s] * DEG);
        knee_max[s] = fmax(knee_max[s], pose.knee_flex[s] * DEG);
      }
      // continuity: 20 ms apart, no joint moves more than 30 deg (600 deg/s)
      jump = fmax(jump, fabs(pose.hip_flex[s] - prev.hip_flex[s]) * DEG);
      jump = fmax(jump, fabs(pose.hip_abd[s] - prev.hip_abd[s]) * DEG);
      jump = fmax(jump, fabs(pose.knee_flex[s] - prev.knee_flex[s]) * DEG);
      jump = fmax(jump, fabs(pose.ankle_flex[s] - prev.ankle_flex[s]) * DEG);
      jump = fmax(jump, fabs(pose.ankle_inv[s] - prev.ankle_inv[s]) * DEG);
    }
    jump = fmax(jump, fabs(pose.pelvis_torsion - prev.pelvis_torsion) * DEG);
    jump = fmax(jump, fabs(pose.pelvis_tilt - prev.pelvis_tilt) * DEG);
    if (fabs(t - 4.0) < 1e-9) x_walk0 = pose.pelvis_pos[0];
    if (fabs(t - 6.0) < 1e-9) x_walk1 = pose.pelvis_pos[0];
    prev = pose;
  }
  // between two frames, slerp and linear interpolation of the channels nearly agree
  {
    ct_bvhcoach lc = bc;
    lc.def.interp = CT_BVH_LINEAR;
    for (int k = 0; k < 900; k++) {
      double t = (k + 0.5) / 120;
      ct_bvhcoach_pose(&bc, t, &pose);
      ct_bvhcoach_pose(&lc, t, &lin);
      for (int s = 0; s < 2; s++)
        interp_gap = fmax(interp_gap, fabs(pose.knee_flex[s] - lin.knee_flex[s]) * DEG);
    }
  }
  printf("segment frames vs clip: %.2g deg (pelvis, thighs, shanks), soles' normals %.2g deg, "
         "feet's rotation about the normal dropped up to %.1f deg\n",
         frame_err, sole_err, yaw_dropped);
  printf("walking 4-6 s: hip flex R %.1f..%.1f L %.1f..%.1f deg, knee R %.1f..%.1f L %.1f..%.1f "
         "deg, pelvis %.2f m/s; largest 20 ms change %.1f deg; slerp vs linear knee %.3f deg\n",
         hip_min[0], hip_max[0], hip_min[1], hip_max[1], knee_min[0], knee_max[0], knee_min[1],
         knee_max[1], (x_walk1 - x_walk0) / 2, jump, interp_gap);
  CT_CHECK(frame_err < 0.01);
  CT_CHECK(sole_err < 0.01);
  for (int s = 0; s < 2; s++) {
    CT_CHECK(hip_min[s] < 5 && hip_max[s] > 30);    // the thigh swings back and forth
    CT_CHECK(knee_min[s] < 20 && knee_max[s] > 50);  // less flexed in stance, flexed in swing
  }
  CT_CHECK((x_walk1 - x_walk0) / 2 > 0.8 && (x_walk1 - x_walk0) / 2 < 1.6);
  CT_CHECK(jump < 30);
  CT_CHECK(interp_gap < 1);
  // the whole clip: forward along +x, the lateral end close to the start
  ct_bvhcoach_pose(&bc, bc.duration, &pose);
  printf("end of clip: pelvis at x %.2f m, y %.2f m\n", pose.pelvis_pos[0], pose.pelvis_pos[1]);
  CT_CHECK(pose.pelvis_pos[0] > 2 && fabs(pose.pelvis_pos[1]) < 0.05);
  // at the frames the feet are calibrated on (still and flat), the walker's soles are level
  // on average: heel and foot_base at one height, within 5 mm (the frames scatter within the
  // calibration's 5 deg band of pitch, and the ankle's rotation about the sole normal, which
  // the walker drops, turns the heel-to-foot_base line within a tilted sole)
  for (int s = 0; s < 2; s++) {
    static unsigned char flat[1000];
    int nf = ct_bvhcoach_flat_frames(&bc, s, flat, 1000), n = 0;
    double mean = 0, spread = 0;
    CT_CHECK(nf > 100);
    for (int k = 0; k < b.nframe && nf > 0; k++) {
      double dz;
      if (!flat[k]) continue;
      ct_bvhcoach_pose(&bc, k * b.frame_time - bc.t0, &pose);
      ct_walker_pose_qpos(&map, m, &pose, 0.9, d->qpos);
      mj_kinematics(m, d);
      dz = d->site_xpos[3 * map.site[s][0] + 2] - d->site_xpos[3 * map.site[s][1] + 2];
      mean += dz;
      spread = fmax(spread, fabs(dz));
      n++;
    }
    mean /= n > 0 ? n : 1;
    printf("%s foot: %d frames calibrate it; there heel - foot_base %.2f mm on average, up to %.1f mm\n",
           s ? "left" : "right", nf, 1e3 * mean, 1e3 * spread);
    CT_CHECK(fabs(mean) < 5e-3);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  ct_bvh_free(&b);
}

// a walk run on the clip: the four points stay on the floor while the coach goes through it
static void test_walk_run(void) {
  ct_walkexp_def def = ct_default_walkexp_def();
  cJSON *m = NULL, *d = NULL;
  char err[1024] = "";
  def.source = CT_COACH_BVH;
  def.duration = 8.0;
  def.walker.leg_scale = 1.05;
  CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) == CT_OK);
  if (m && d) {
    double pts = cJSON_GetObjectItem(m, "points_penetration_max_mm")->valuedouble;
    double coach = cJSON_GetObjectItem(m, "coach_penetration_max_mm")->valuedouble;
    double cfl = cJSON_GetObjectItem(m, "coach_float_mean_mm")->valuedouble;
    printf("walk on the clip (8 s, legs x1.05, dissymmetric): points %.3f mm, coach %.1f mm "
           "(float %.1f mm), geometry %.2f mm, pelvis z %.4f m\n",
           pts, coach, cfl, cJSON_GetObjectItem(m, "penetration_max_mm")->valuedouble,
           cJSON_GetObjectItem(d, "coach_pelvis_z_m")->valuedouble);
    CT_CHECK(pts < 0.5);
    CT_CHECK(coach > 10);
    CT_CHECK(cJSON_GetObjectItem(m, "unresolved_steps")->valuedouble == 0);
    CT_CHECK(cJSON_GetObjectItem(d, "mujoco_warnings")->valuedouble == 0);
  } else {
    fprintf(stderr, "%s\n", err);
  }
  cJSON_Delete(m);
  cJSON_Delete(d);
  // the clip is not periodic: a run longer than it is refused
  def.duration = 9.0;
  CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) != CT_OK);
  CT_CHECK(strstr(err, "$.duration") != NULL);
}

// the config keys: the clip's checks name their JSON path
static void test_config(void) {
  static const char* const cases[][2] = {
      {"{\"duration\": 9, \"coach\": {\"source\": \"bvh\"}}", "$.duration"},
      {"{\"duration\": 2, \"coach\": {\"source\": \"bvh\", \"bvh\": \"/nonexistent.bvh\"}}",
       "$.coach.bvh"},
      {"{\"duration\": 2, \"coach\": {\"source\": \"bvh\", \"bvh_start\": 20}}", "$.coach.bvh_start"},
  };
  for (int i = 0; i < 3; i++) {
    ct_walkexp_def def = ct_default_walkexp_def();
    char err[1024] = "";
    ct_cfg c;
    ct_cfg_obj root;
    cJSON* j = cJSON_Parse(cases[i][0]);
    ct_cfg_begin(&c, "exp.json", err, sizeof(err));
    ct_cfg_root(&c, j, &root);
    CT_CHECK(!ct_walkexp_read(&c, &root, &def));
    if (!strstr(err, cases[i][1]) || !strstr(err, "exp.json")) {
      fprintf(stderr, "config case %d: '%s'\n", i, err);
      CT_CHECK(0);
    }
    cJSON_Delete(j);
  }
  {
    ct_walkexp_def def = ct_default_walkexp_def();
    char err[1024] = "";
    ct_cfg c;
    ct_cfg_obj root;
    cJSON* j = cJSON_Parse("{\"duration\": 3, \"coach\": {\"source\": \"bvh\", \"bvh_start\": 0.5}}");
    cJSON* eff;
    ct_cfg_begin(&c, "exp.json", err, sizeof(err));
    ct_cfg_root(&c, j, &root);
    CT_CHECK(ct_walkexp_read(&c, &root, &def) && ct_cfg_finish(&c, &root));
    CT_CHECK(def.source == CT_COACH_BVH && def.bvh_start == 0.5);
    eff = ct_walkexp_config_json(&def);
    CT_CHECK(strcmp(cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "coach"), "source")->valuestring,
                    "bvh") == 0);
    CT_CHECK(cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "coach"), "bvh_start")->valuedouble ==
             0.5);
    cJSON_Delete(eff);
    cJSON_Delete(j);
  }
}

int main(void) {
  test_other_writers();
  test_small_file();
  test_corrupt_files();
  test_fuzz_findings();
  test_encodings();
  test_cmu_file();
  test_retarget();
  test_walk_run();
  test_config();
  return ct_test_finish("test_bvh");
}
