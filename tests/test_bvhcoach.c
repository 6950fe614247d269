// test_bvhcoach.c: the BVH coach's retargeting (ct_bvhcoach.h, docs/coach-bvh.md) on small
// synthetic clips whose answers are known by hand (tests/test_bvh.c covers the CMU clip,
// tests/test_bvhskel.c the skeleton in many layouts). Each clip stands still in its rest pose
// (soles flat) for half a second, then goes to a pose while walking forward and holds it: the
// standing frames calibrate the anatomical frames, so the rest pose gives zero angles; one
// joint turned gives that angle, with the signs of ct_gait_pose.h (hip forward, knee flexion,
// dorsiflexion, toes lifted, anterior pelvis tilt); mirrored abduction and rotation of both
// hips give equal angles; a pelvis turn alone leaves the legs' angles at 0 (they are relative
// to the pelvis); a clip turned about the vertical gives the same poses (its heading goes onto
// +x); the translation is scaled by leg_length over the file's leg, the angles are not; t is
// clamped to [0, duration]; the calibration's frames are counted; every init error names the
// file and the role, or the bad start or leg length; a hip flexion past 180 deg stays
// continuous (no wrap to -180).
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/motion/ct_bvhcoach.h"
#include "ct_test.h"

#define DEG (3.14159265358979323846 / 180.0)
#define NCH 33  // 6 root channels + 9 joints x 3
#define NAME "synthetic.bvh"
#define NF 25   // frames, 0.05 s apart: 0-9 standing, 10-19 to the pose, 20-24 holding it
#define T_POSE 1.1

// file axes: Y up, facing +Z, +X the skeleton's left. Thigh and shank 4 units each.
static const char* const hierarchy =
    "HIERARCHY\n"
    "ROOT Hips\n{\n  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT RightHip\n  {\n    OFFSET -1 0 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    JOINT RightKnee\n    {\n      OFFSET 0 -4 0\n      CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "      JOINT RightAnkle\n      {\n        OFFSET 0 -4 0\n"
    "        CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "        JOINT RightToe\n        {\n          OFFSET 0 -0.5 1.5\n"
    "          CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "          End Site\n          {\n            OFFSET 0 0 1\n          }\n"
    "        }\n      }\n    }\n  }\n"
    "  JOINT LeftHip\n  {\n    OFFSET 1 0 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    JOINT LeftKnee\n    {\n      OFFSET 0 -4 0\n      CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "      JOINT LeftAnkle\n      {\n        OFFSET 0 -4 0\n"
    "        CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "        JOINT LeftToe\n        {\n          OFFSET 0 -0.5 1.5\n"
    "          CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "          End Site\n          {\n            OFFSET 0 0 1\n          }\n"
    "        }\n      }\n    }\n  }\n"
    "  JOINT Chest\n  {\n    OFFSET 0 3 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n    {\n      OFFSET 0 2 0\n    }\n  }\n"
    "}\n";

// channel indices: the root's, and joint k's (1 RightHip .. 4 RightToe, 5 LeftHip .. 8 LeftToe)
enum { XP = 0, YP, ZP, RZ, RY, RX };
#define CH(k, axis) (6 + 3 * ((k)-1) + (axis))  // axis 0 Z, 1 Y, 2 X
enum { R_HIP = 1, R_KNEE, R_ANKLE, R_TOE, L_HIP, L_KNEE, L_ANKLE, L_TOE };
enum { AZ = 0, AY = 1, AX = 2 };

// the channel values `pose` (deg; root translation in units on top of (0, 8, walk)), reached
// from the rest pose by a smoothstep over frames 10-19 and held; the root walks 4 units a
// second along +Z from frame 10; everything turned by `turn` deg about the vertical (Y)
typedef struct {
  double pose[NCH];
  double turn;
} clip_spec;

static char text[32768];

static void build(const clip_spec* c, const char* from, const char* to) {
  const double s = sin(c->turn * DEG), co = cos(c->turn * DEG);
  char hier[8192];
  const char* p = from ? strstr(hierarchy, from) : NULL;
  int n;
  if (p)
    snprintf(hier, sizeof(hier), "%.*s%s%s", (int)(p - hierarchy), hierarchy, to, p + strlen(from));
  else
    snprintf(hier, sizeof(hier), "%s", hierarchy);
  n = snprintf(text, sizeof(text), "%sMOTION\nFrames: %d\nFrame Time: 0.05\n", hier, NF);
  for (int f = 0; f < NF; f++) {
    double v[NCH], u = f <= 10 ? 0 : f >= 19 ? 1 : (f - 10) / 9.0, w = u * u * (3 - 2 * u);
    for (int i = 0; i < NCH; i++) v[i] = w * c->pose[i];
    v[YP] = 8.0 + w * c->pose[YP];
    v[ZP] = f > 10 ? 0.2 * (f - 10) : 0.0;  // forward, 4 units a second
    {
      const double x = v[XP], z = v[ZP];  // turned: Ry(turn) applied to the root position
      v[XP] = co * x + s * z;
      v[ZP] = -s * x + co * z;
    }
    v[RY] += c->turn;  // Rz Ry Rx with Rz = 0 in these clips: Ry(turn) first
    for (int i = 0; i < NCH; i++) n += snprintf(text + n, sizeof(text) - (size_t)n, "%s%.12g", i ? " " : "", v[i]);
    n += snprintf(text + n, sizeof(text) - (size_t)n, "\n");
  }
}

static ct_bvhcoach_def synth_def(void) {
  ct_bvhcoach_def d = ct_default_bvhcoach_def();
  d.leg_length = 0.8;  // 0.1 m per unit
  return d;
}

// load the clip and init the coach; 0 on failure (reported)
static int setup(ct_bvh* b, ct_bvhcoach* bc, const clip_spec* c, const ct_bvhcoach_def* def) {
  char err[2048] = "";
  build(c, NULL, NULL);
  if (ct_bvh_parse(b, text, NAME, err, (int)sizeof(err)) != CT_OK ||
      ct_bvhcoach_init(bc, b, def, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "setup: %s\n", err);
    CT_CHECK(0);
    ct_bvh_free(b);
    return 0;
  }
  return 1;
}

// the pose at t of a clip
static int pose_of(const clip_spec* c, const ct_bvhcoach_def* def, double t, ct_gait_pose* pose) {
  static ct_bvh b;
  static ct_bvhcoach bc;
  int ok;
  if (!setup(&b, &bc, c, def)) return 0;
  ok = ct_bvhcoach_pose(&bc, t, pose) == CT_OK;
  CT_CHECK(ok);
  ct_bvh_free(&b);
  return ok;
}

// the angle fields of a pose, as one list
static int angles(const ct_gait_pose* p, double* a) {
  int n = 0;
  a[n++] = p->pelvis_tilt;
  a[n++] = p->pelvis_list;
  a[n++] = p->pelvis_torsion;
  a[n++] = p->trunk_tilt;
  for (int s = 0; s < 2; s++) {
    a[n++] = p->hip_flex[s];
    a[n++] = p->hip_abd[s];
    a[n++] = p->hip_rot[s];
    a[n++] = p->knee_flex[s];
    a[n++] = p->ankle_flex[s];
    a[n++] = p->ankle_inv[s];
    a[n++] = p->toe_flex[s];
  }
  return n;
}

// the largest angle of a pose apart from those listed (field pointers)
static double others(const ct_gait_pose* p, const double* const* skip, int nskip) {
  const double* f[] = {&p->pelvis_tilt, &p->pelvis_list, &p->pelvis_torsion, &p->trunk_tilt,
                       &p->hip_flex[0], &p->hip_flex[1], &p->hip_abd[0], &p->hip_abd[1],
                       &p->hip_rot[0], &p->hip_rot[1], &p->knee_flex[0], &p->knee_flex[1],
                       &p->ankle_flex[0], &p->ankle_flex[1], &p->ankle_inv[0], &p->ankle_inv[1],
                       &p->toe_flex[0], &p->toe_flex[1]};
  double worst = 0;
  for (int i = 0; i < (int)(sizeof(f) / sizeof(f[0])); i++) {
    int skipped = 0;
    for (int k = 0; k < nskip; k++) skipped |= f[i] == skip[k];
    if (!skipped) worst = fmax(worst, fabs(*f[i]));
  }
  return worst;
}

static void test_rest_and_scale(void) {
  static ct_bvh b;
  static ct_bvhcoach bc;
  clip_spec c;
  ct_bvhcoach_def def = synth_def();
  ct_gait_pose p;
  memset(&c, 0, sizeof(c));
  if (!setup(&b, &bc, &c, &def)) return;
  CT_CHECK_NEAR(bc.bvh_leg, 8.0, 1e-9);
  CT_CHECK_NEAR(bc.scale, 0.1, 1e-9);
  CT_CHECK_NEAR(bc.heading, 0.0, 1e-12);
  CT_CHECK_NEAR(bc.duration, 1.2, 1e-12);
  CT_CHECK_NEAR(bc.t0, 0.0, 0);  // no reference pose: the whole clip
  // the standing frames calibrate the feet (the still frames but the first and last, whose
  // speed is one-sided), the knees never bend: the hip line gives their axis
  CT_CHECK(bc.n_stance[0] >= 8 && bc.n_stance[1] >= 8 && !bc.stance_fallback[0]);
  CT_CHECK(bc.n_knee[0] == 0 && bc.n_knee[1] == 0);
  for (int k = 0; k <= 12; k++) {
    double t = 0.1 * k;
    CT_CHECK(ct_bvhcoach_pose(&bc, t, &p) == CT_OK);
    CT_CHECK(others(&p, NULL, 0) < 1e-9);       // the rest pose: every angle 0
    CT_CHECK_NEAR(p.pelvis_pos[0], t > 0.5 ? 0.1 * 4 * (t - 0.5) : 0, 1e-9);  // 4 units a second
    CT_CHECK_NEAR(p.pelvis_pos[1], 0.0, 1e-12);
    CT_CHECK_NEAR(p.pelvis_pos[2], 0.0, 1e-12);
    CT_CHECK(p.phase == 0);
  }
  // clamped: before 0 is 0, after the end is the end; NaN and NULL are errors
  {
    ct_gait_pose q;
    ct_bvhcoach_pose(&bc, -3.0, &p);
    ct_bvhcoach_pose(&bc, 0.0, &q);
    CT_CHECK(memcmp(&p, &q, sizeof(p)) == 0);
    ct_bvhcoach_pose(&bc, 7.0, &p);
    ct_bvhcoach_pose(&bc, bc.duration, &q);
    CT_CHECK(memcmp(&p, &q, sizeof(p)) == 0);
    CT_CHECK_NEAR(p.pelvis_pos[0], 0.28, 1e-9);
    CT_CHECK(ct_bvhcoach_pose(&bc, NAN, &p) == CT_ERR_NUMERIC);
    CT_CHECK(ct_bvhcoach_pose(NULL, 0.5, &p) == CT_ERR_ARG);
    CT_CHECK(ct_bvhcoach_pose(&bc, 0.5, NULL) == CT_ERR_ARG);
    // the ct_pose_fn is the same function
    CT_CHECK(ct_bvhcoach_pose_fn(&bc, 0.6, &p) == CT_OK);
    ct_bvhcoach_pose(&bc, 0.6, &q);
    CT_CHECK(memcmp(&p, &q, sizeof(p)) == 0);
  }
  ct_bvh_free(&b);
}

static void test_single_joints(void) {
  ct_bvhcoach_def def = synth_def();
  ct_gait_pose p;
  clip_spec c;
  // both knees flexed 30 deg (about the file's X, the skeleton's left: the shank goes back)
  memset(&c, 0, sizeof(c));
  c.pose[CH(R_KNEE, AX)] = 30;
  c.pose[CH(L_KNEE, AX)] = 30;
  if (pose_of(&c, &def, T_POSE, &p)) {
    const double* skip[2] = {&p.knee_flex[0], &p.knee_flex[1]};
    CT_CHECK_NEAR(p.knee_flex[0], 30 * DEG, 1e-9);
    CT_CHECK_NEAR(p.knee_flex[1], 30 * DEG, 1e-9);
    CT_CHECK(others(&p, skip, 2) < 1e-9);  // the foot turned with the shank: ankle still 0
  }
  // right thigh forward 20 deg, left back 15 deg
  memset(&c, 0, sizeof(c));
  c.pose[CH(R_HIP, AX)] = -20;
  c.pose[CH(L_HIP, AX)] = 15;
  if (pose_of(&c, &def, T_POSE, &p)) {
    const double* skip[2] = {&p.hip_flex[0], &p.hip_flex[1]};
    CT_CHECK_NEAR(p.hip_flex[0], 20 * DEG, 1e-9);
    CT_CHECK_NEAR(p.hip_flex[1], -15 * DEG, 1e-9);
    CT_CHECK(others(&p, skip, 2) < 1e-9);
  }
  // mirrored hips: each thigh 10 deg away from the midline and each foot turned 8 deg outwards
  memset(&c, 0, sizeof(c));
  c.pose[CH(R_HIP, AZ)] = -10;
  c.pose[CH(L_HIP, AZ)] = 10;
  c.pose[CH(R_HIP, AY)] = -8;
  c.pose[CH(L_HIP, AY)] = 8;
  if (pose_of(&c, &def, T_POSE, &p)) {
    const double* skip[4] = {&p.hip_abd[0], &p.hip_abd[1], &p.hip_rot[0], &p.hip_rot[1]};
    CT_CHECK_NEAR(p.hip_abd[0], 10 * DEG, 1e-9);
    CT_CHECK_NEAR(p.hip_abd[1], 10 * DEG, 1e-9);
    CT_CHECK_NEAR(p.hip_rot[0], 8 * DEG, 1e-9);
    CT_CHECK_NEAR(p.hip_rot[1], 8 * DEG, 1e-9);
    CT_CHECK(others(&p, skip, 4) < 1e-9);
  }
  // right ankle dorsiflexed 15 deg, left toes lifted 25 deg
  memset(&c, 0, sizeof(c));
  c.pose[CH(R_ANKLE, AX)] = -15;
  c.pose[CH(L_TOE, AX)] = -25;
  if (pose_of(&c, &def, T_POSE, &p)) {
    const double* skip[2] = {&p.ankle_flex[0], &p.toe_flex[1]};
    CT_CHECK_NEAR(p.ankle_flex[0], 15 * DEG, 1e-9);
    CT_CHECK_NEAR(p.toe_flex[1], 25 * DEG, 1e-9);
    CT_CHECK(others(&p, skip, 2) < 1e-9);
  }
  // the pelvis tilted 12 deg forward, and lowered by 0.5 unit: the legs' angles stay 0
  memset(&c, 0, sizeof(c));
  c.pose[RX] = 12;
  c.pose[YP] = -0.5;
  if (pose_of(&c, &def, T_POSE, &p)) {
    const double* skip[2] = {&p.pelvis_tilt, &p.trunk_tilt};
    CT_CHECK_NEAR(p.pelvis_tilt, 12 * DEG, 1e-9);
    CT_CHECK_NEAR(p.trunk_tilt, -12 * DEG, 1e-9);  // no arms: the upper body kept upright
    CT_CHECK(others(&p, skip, 2) < 1e-9);
    CT_CHECK_NEAR(p.pelvis_pos[2], -0.05, 1e-9);
  }
  // the pelvis turned about the vertical: a torsion of that size, legs still 0
  memset(&c, 0, sizeof(c));
  c.pose[RY] = 9;
  if (pose_of(&c, &def, T_POSE, &p)) {
    const double* skip[1] = {&p.pelvis_torsion};
    CT_CHECK_NEAR(fabs(p.pelvis_torsion), 9 * DEG, 1e-9);
    CT_CHECK(others(&p, skip, 1) < 1e-9);
  }
}

// a mixed pose (the knees bent past the calibration's 20 deg, so their axis comes from their
// bending), its clip turned about the vertical, and the leg length changed
static void test_invariance(void) {
  ct_bvhcoach_def def = synth_def();
  clip_spec c;
  ct_gait_pose ref[3], p;
  double a[32], b[32];
  memset(&c, 0, sizeof(c));
  c.pose[CH(R_KNEE, AX)] = 35;
  c.pose[CH(L_KNEE, AX)] = 25;
  c.pose[CH(R_HIP, AX)] = -25;
  c.pose[CH(L_HIP, AZ)] = 6;
  c.pose[CH(L_HIP, AX)] = 10;
  c.pose[CH(R_ANKLE, AX)] = 12;
  c.pose[CH(L_TOE, AX)] = -20;
  c.pose[RX] = 7;
  c.pose[YP] = 0.3;
  c.pose[XP] = 0.2;  // a little sideways drift
  for (int k = 0; k < 3; k++) CT_CHECK(pose_of(&c, &def, 0.8 + 0.2 * k, &ref[k]));
  CT_CHECK_NEAR(ref[2].knee_flex[0], 35 * DEG, 1e-9);
  CT_CHECK_NEAR(ref[2].knee_flex[1], 25 * DEG, 1e-9);
  // turned by 90 and 37 deg about the vertical: the same poses, the heading measured
  for (int turn = 0; turn < 2; turn++) {
    static ct_bvh bv;
    static ct_bvhcoach bc;
    double worst = 0;
    c.turn = turn ? 37.0 : 90.0;
    if (!setup(&bv, &bc, &c, &def)) continue;
    CT_CHECK(bc.n_knee[0] > 0 && bc.n_knee[1] > 0);
    // the hips' midpoint goes from (0, 8, 0) to (0.2, 8.3, 2.8) before the turn, from +Z
    CT_CHECK_NEAR(bc.heading, c.turn * DEG + atan2(0.2, 2.8) - (turn ? 0 : 90 * DEG), 1e-9);
    for (int k = 0; k < 3; k++) {
      int n;
      ct_bvhcoach_pose(&bc, 0.8 + 0.2 * k, &p);
      n = angles(&p, a);
      angles(&ref[k], b);
      for (int i = 0; i < n; i++) worst = fmax(worst, fabs(a[i] - b[i]));
      for (int i = 0; i < 3; i++) worst = fmax(worst, fabs(p.pelvis_pos[i] - ref[k].pelvis_pos[i]));
    }
    printf("clip turned by %.0f deg: largest pose difference %.3g\n", c.turn, worst);
    CT_CHECK(worst < 1e-9);  // the clip's text holds 12 digits
    ct_bvh_free(&bv);
  }
  // along the mean direction: the end of the clip is on +x
  CT_CHECK(pose_of(&c, &def, 1.2, &p));
  CT_CHECK(p.pelvis_pos[0] > 0.28 && fabs(p.pelvis_pos[1]) < 1e-12);
  // twice the leg length: twice the translation, the same angles
  c.turn = 0;
  def.leg_length = 1.6;
  for (int k = 0; k < 3; k++) {
    double worst = 0;
    int n;
    CT_CHECK(pose_of(&c, &def, 0.8 + 0.2 * k, &p));
    n = angles(&p, a);
    angles(&ref[k], b);
    for (int i = 0; i < n; i++) worst = fmax(worst, fabs(a[i] - b[i]));
    CT_CHECK(worst < 1e-12);
    for (int i = 0; i < 3; i++) CT_CHECK_NEAR(p.pelvis_pos[i], 2 * ref[k].pelvis_pos[i], 1e-12);
  }
}

// the start: mapped to t = 0 (the origin of the translation), the duration what remains
static void test_start(void) {
  static ct_bvh b;
  static ct_bvhcoach bc;
  ct_bvhcoach_def def = synth_def();
  clip_spec c;
  ct_gait_pose p;
  memset(&c, 0, sizeof(c));
  def.start = 0.75;
  if (!setup(&b, &bc, &c, &def)) return;
  CT_CHECK_NEAR(bc.t0, 0.75, 0);
  CT_CHECK_NEAR(bc.duration, 0.45, 1e-12);
  ct_bvhcoach_pose(&bc, 0.0, &p);
  CT_CHECK(fabs(p.pelvis_pos[0]) + fabs(p.pelvis_pos[1]) + fabs(p.pelvis_pos[2]) < 1e-12);
  ct_bvhcoach_pose(&bc, 0.45, &p);
  CT_CHECK_NEAR(p.pelvis_pos[0], 0.1 * 1.8, 1e-9);  // 2.8 - 1.0 units
  // calibrated after the start: no still frame, so the feet's slowest frames
  CT_CHECK(bc.stance_fallback[0] && bc.stance_fallback[1]);
  ct_bvh_free(&b);
}

// init fails with the status and a message naming the file and what
static void expect_init_error(const char* from, const char* to, const ct_bvhcoach_def* def,
                              ct_status want, const char* says) {
  static ct_bvh b;
  static ct_bvhcoach bc;
  clip_spec c;
  char err[2048] = "";
  memset(&c, 0, sizeof(c));
  build(&c, from, to);
  if (from && !strstr(hierarchy, from)) CT_CHECK(0);
  if (ct_bvh_parse(&b, text, NAME, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "parse: %s\n", err);
    CT_CHECK(0);
    return;
  }
  CT_CHECK(ct_bvhcoach_init(&bc, &b, def, err, (int)sizeof(err)) == want);
  if (!strstr(err, says) || (want != CT_ERR_RANGE && !strstr(err, NAME))) {
    fprintf(stderr, "init error '%s' lacks '%s' (or the file)\n", err, says);
    CT_CHECK(0);
  }
  ct_bvh_free(&b);
}

static void test_init_errors(void) {
  ct_bvhcoach_def def = synth_def(), d;
  d = def;
  snprintf(d.skel.map[CT_BVHROLE_PELVIS], CT_BVH_NAME_MAX, "Pelvis");
  expect_init_error(NULL, NULL, &d, CT_ERR_CONFIG, "bvh_map.pelvis: no joint 'Pelvis'");
  d = def;  // the right ankle above the right knee
  snprintf(d.skel.map[CT_BVHROLE_R_ANKLE], CT_BVH_NAME_MAX, "RightHip");
  expect_init_error(NULL, NULL, &d, CT_ERR_CONFIG, "bvh_map.right_ankle: 'RightHip' is not below");
  // start outside the clip [0, 1.2) s: names the file
  {
    const double bad[4] = {1.25, 2.5, -0.01, NAN};
    for (int i = 0; i < 4; i++) {
      d = def;
      d.start = bad[i];
      expect_init_error(NULL, NULL, &d, CT_ERR_RANGE, NAME ": start = ");
    }
  }
  {
    const double bad[3] = {0.0, -0.9, NAN};
    for (int i = 0; i < 3; i++) {
      d = def;
      d.leg_length = bad[i];
      expect_init_error(NULL, NULL, &d, CT_ERR_RANGE, "leg_length");
    }
  }
  // degenerate skeletons: feet pointing straight down have no direction to be flat along
  expect_init_error("OFFSET 0 -0.5 1.5", "OFFSET 0 -1.5 0", &def, CT_ERR_MODEL,
                    "joint 'RightAnkle': the foot has no direction");
  {
    static ct_bvh b;
    static ct_bvhcoach bc;
    char err[512] = "";
    clip_spec c;
    memset(&c, 0, sizeof(c));
    build(&c, NULL, NULL);
    CT_CHECK(ct_bvhcoach_init(NULL, &b, &def, err, (int)sizeof(err)) == CT_ERR_ARG);
    memset(&b, 0, sizeof(b));  // no frame data
    CT_CHECK(ct_bvhcoach_init(&bc, &b, &def, err, (int)sizeof(err)) == CT_ERR_ARG);
    CT_CHECK(ct_bvhcoach_init(&bc, NULL, &def, err, (int)sizeof(err)) == CT_ERR_ARG);
    CT_CHECK(ct_bvh_parse(&b, text, NAME, err, (int)sizeof(err)) == CT_OK);
    CT_CHECK(ct_bvhcoach_init(&bc, &b, NULL, err, (int)sizeof(err)) == CT_ERR_ARG);
    ct_bvh_free(&b);
  }
}

// the right thigh swung forward 200 deg (a kick over the head): its flexion passes 180 deg,
// where the hip's decomposition wraps to -180; the pose stays continuous (at most the clip's
// own step between samples 10 ms apart) and ends at 200 deg, not -160
static void test_wrap(void) {
  ct_bvhcoach_def def = synth_def();
  static ct_bvh b;
  static ct_bvhcoach bc;
  clip_spec c;
  ct_gait_pose p;
  double prev = 0, step = 0;
  memset(&c, 0, sizeof(c));
  c.pose[CH(R_HIP, AX)] = -200;
  if (!setup(&b, &bc, &c, &def)) return;
  for (int k = 0; 0.01 * k <= bc.duration + 1e-9; k++) {
    CT_CHECK(ct_bvhcoach_pose(&bc, 0.01 * k, &p) == CT_OK);
    if (k) step = fmax(step, fabs(p.hip_flex[0] - prev));
    prev = p.hip_flex[0];
  }
  // the smoothstep's steepest 10 ms: 200 deg x 1.5 / 0.45 s x 0.01 s = 6.7 deg
  CT_CHECK(step < 7.0 * DEG);
  CT_CHECK_NEAR(p.hip_flex[0], 200 * DEG, 1e-9);
  CT_CHECK(fabs(p.hip_flex[1]) < 1e-9);
  printf("wrap: hip flexion 0 to %.1f deg, largest step %.2f deg in 10 ms\n", p.hip_flex[0] / DEG,
         step / DEG);
  ct_bvh_free(&b);
}

int main(void) {
  test_rest_and_scale();
  test_wrap();
  test_single_joints();
  test_invariance();
  test_start();
  test_init_errors();
  return ct_test_finish("test_bvhcoach");
}
