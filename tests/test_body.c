// test_body.c: the walker is the clip's body (walker.body "clip", ct_body.h). For each shared
// clip, the walker the config builds has the clip's own bone lengths, computed here from the
// BVH OFFSETs (the OFFSET norms summed along each role's chain, times the unit's metres; the
// two sides averaged), not by the module; the coach's scale is the unit's metres; a caricature
// scales the clip's lengths; "model" keeps the height's fractions; the effective config reads
// back to the same body; the errors name their key.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/exp/ct_walkexp.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct/walk/ct_body.h"
#include "ct_test.h"
#include "ct_test_walk.h"

#define MOCAP CT_SOURCE_DIR "/../shared/data/mocap/"
static const char* const clips[] = {"cmu_02_01_walk_mb.bvh", "cmu_02_03_run_jog_daz.bvh",
                                    "cmu_07_04_slow_walk_ccrig.bvh",
                                    "cmu_131_01_start_walk_stop.bvh", "cmu_49_04_run_leap_mb.bvh"};

// file units: the OFFSET norms from joint top down to joint j (the test's own walk)
static double offsets(const ct_bvh* b, int top, int j) {
  double s = 0;
  for (; j != top; j = b->joint[j].parent) {
    const double* o = b->joint[j].offset;
    CT_CHECK(j >= 0);
    if (j < 0) return 0;
    s += sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
  }
  return s;
}

// metres: the mean over both sides of the chain from role r0 to role r1 (r0, r1 of side 0;
// side 1's are step roles further)
static double both(const ct_bvh* b, const ct_bvhskel* sk, int r0, int r1, int step, double mpu) {
  return 0.5 * mpu * (offsets(b, sk->joint[r0], sk->joint[r1]) +
                      offsets(b, sk->joint[r0 + step], sk->joint[r1 + step]));
}

static int read_cfg(const char* clip, const char* walker, ct_walkexp_def* def) {
  char text[1024], err[1024];
  int ok;
  snprintf(text, sizeof(text), "{\"walker\": {%s}, \"coach\": {\"source\": \"bvh\", \"bvh\": \"%s%s\"}}",
           walker, MOCAP, clip);
  ok = ct_test_walk_read(text, def, err, sizeof(err));
  if (!ok) fprintf(stderr, "%s\n", err);
  return ok;
}

static void test_clip(const char* name) {
  char path[512], err[1024];
  ct_bvh b;
  ct_bvhskel sk;
  ct_bvhskel_def sd = ct_default_bvhskel_def();
  ct_bvhcoach bc;
  ct_bvhcoach_def bd;
  ct_walkexp_def def, car;
  ct_walker_dims d, dc;
  double mpu, thigh, shank, fwd, toes, tsum[2], ua, fa, torso, hips[2][3], sh[2][3];
  memset(&b, 0, sizeof(b));
  snprintf(path, sizeof(path), "%s%s", MOCAP, name);
  CT_CHECK(ct_bvh_load(&b, path, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_bvhskel_find(&sk, &b, &sd, err, sizeof(err)) == CT_OK);
  mpu = ct_bvhskel_units[sk.unit].metres;
  thigh = both(&b, &sk, CT_BVHROLE_R_THIGH, CT_BVHROLE_R_KNEE, 4, mpu);
  shank = both(&b, &sk, CT_BVHROLE_R_KNEE, CT_BVHROLE_R_ANKLE, 4, mpu);
  ua = both(&b, &sk, CT_BVHROLE_R_SHOULDER, CT_BVHROLE_R_ELBOW, 3, mpu);
  fa = both(&b, &sk, CT_BVHROLE_R_ELBOW, CT_BVHROLE_R_WRIST, 3, mpu);
  // the foot: ankle to the toe joint, toe joint to the tip (its End Site when it ends in one);
  // a tip at the toe joint gives no toes: the model's 0.27 : 0.53 of the foot ahead
  fwd = toes = 0;
  for (int s = 0; s < 2; s++) {
    const ct_bvh_joint* t = &b.joint[sk.tip[s].joint];
    int ja = sk.joint[CT_BVHROLE_LEG(s, CT_BVHLEG_ANKLE)], jt = sk.joint[CT_BVHROLE_LEG(s, CT_BVHLEG_TOE)];
    double tip = (sk.tip[s].end ? sqrt(t->end[0] * t->end[0] + t->end[1] * t->end[1] +
                                       t->end[2] * t->end[2]) : 0);
    if (!sk.has_toe[s] || jt < 0) {
      // no toe joint: ankle to the tip, split at the model's toe joint (0.53 : 0.27)
      double foot = (tip + offsets(&b, ja, sk.tip[s].joint)) * mpu;
      fwd += 0.5 * foot * 0.53 / 0.80;
      tsum[s] = foot - foot * 0.53 / 0.80;
      continue;
    }
    fwd += 0.5 * mpu * offsets(&b, ja, jt);
    tip += offsets(&b, jt, sk.tip[s].joint);
    tsum[s] = tip * mpu;
  }
  toes = tsum[0] > 0 && tsum[1] > 0 ? 0.5 * (tsum[0] + tsum[1]) : tsum[0] > 0 ? tsum[0] : tsum[1];
  if (!(toes > 0)) toes = fwd * 0.27 / 0.53;
  // the torso: hips' midpoint to the shoulders' in the rest pose (OFFSETs from the root)
  for (int s = 0; s < 2; s++) {
    int jh = sk.joint[CT_BVHROLE_LEG(s, CT_BVHLEG_THIGH)], js = sk.joint[CT_BVHROLE_ARM(s, 0)];
    memset(hips[s], 0, sizeof(hips[s]));
    memset(sh[s], 0, sizeof(sh[s]));
    for (; jh >= 0; jh = b.joint[jh].parent)
      for (int i = 0; i < 3; i++) hips[s][i] += b.joint[jh].offset[i];
    for (; js >= 0; js = b.joint[js].parent)
      for (int i = 0; i < 3; i++) sh[s][i] += b.joint[js].offset[i];
  }
  torso = 0;
  for (int i = 0; i < 3; i++)
    torso += pow(0.5 * (sh[0][i] + sh[1][i] - hips[0][i] - hips[1][i]), 2);
  torso = sqrt(torso) * mpu;

  CT_CHECK(read_cfg(name, "", &def));
  CT_CHECK(def.walker.body == CT_WALKER_BODY_CLIP);   // the default for a BVH coach
  ct_walker_dimensions(&def.walker, &d);
  CT_CHECK_NEAR(d.thigh, thigh, 1e-9);
  CT_CHECK_NEAR(d.shank, shank, 1e-9);
  CT_CHECK_NEAR(d.foot_forward, fwd, 1e-9);
  CT_CHECK_NEAR(d.toes, toes, 1e-9);
  CT_CHECK_NEAR(d.heel_back, 0.20 / 0.80 * (fwd + toes), 1e-9);   // no heel in a clip: the model's
  CT_CHECK_NEAR(d.upper_arm, ua, 1e-9);
  CT_CHECK_NEAR(d.forearm, fa, 1e-9);
  CT_CHECK_NEAR(d.torso, torso, 1e-9);
  CT_CHECK_NEAR(def.walker.height, (thigh + shank) / 0.491, 1e-9);
  printf("%-32s unit %-12s stature %.4f m: thigh %.4f shank %.4f foot_forward %.4f toes %.4f torso "
         "%.4f upper_arm %.4f forearm %.4f hip_half %.4f shoulder_half %.4f\n",
         name, ct_bvhskel_units[sk.unit].name, def.walker.height, thigh, shank, fwd, toes, torso, ua,
         fa, d.hip_half_width, d.shoulder_half_width);

  // the coach at the clip's own size: metres per unit of the clip's unit
  bd = ct_walkexp_bvhcoach_def(&def);
  CT_CHECK(ct_bvhcoach_init(&bc, &b, &bd, err, sizeof(err)) == CT_OK);
  CT_CHECK(bc.scale == mpu);

  // a caricature is a change of that body
  CT_CHECK(read_cfg(name, "\"leg_scale\": 1.1", &car));
  ct_walker_dimensions(&car.walker, &dc);
  CT_CHECK_NEAR(dc.thigh, 1.1 * thigh, 1e-9);
  CT_CHECK_NEAR(dc.shank, 1.1 * shank, 1e-9);
  CT_CHECK_NEAR(dc.torso, torso, 1e-9);
  CT_CHECK(car.walker.height == def.walker.height);

  // "model": the height's fractions, the coach scaled to the walker's leg as before
  CT_CHECK(read_cfg(name, "\"body\": \"model\"", &car));
  ct_walker_dimensions(&car.walker, &dc);
  CT_CHECK(!ct_walker_segments_given(&car.walker.segments) && car.walker.height == 1.75);
  CT_CHECK_NEAR(dc.thigh, 0.245 * 1.75, 1e-12);
  bd = ct_walkexp_bvhcoach_def(&car);
  CT_CHECK(!bd.own_size && bd.leg_length == CT_WALKER_F_LEG * 1.75);
  ct_bvh_free(&b);
}

// the effective config reads back to the same body (height and segments given, recomputed)
static void test_round_trip(void) {
  ct_walkexp_def def, back;
  char err[1024];
  char* text;
  cJSON* eff;
  CT_CHECK(read_cfg(clips[0], "", &def));
  eff = ct_walkexp_config_json(&def);
  CT_CHECK(cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "walker"), "segments") != NULL);
  CT_CHECK(!strcmp(cJSON_GetObjectItem(cJSON_GetObjectItem(eff, "walker"), "body")->valuestring, "clip"));
  text = cJSON_PrintUnformatted(eff);
  CT_CHECK(ct_test_walk_read(text, &back, err, sizeof(err)));
  CT_CHECK(!memcmp(&back.walker, &def.walker, sizeof(def.walker)));
  cJSON_free(text);
  cJSON_Delete(eff);
  {
    // the calibration key sees the body
    char* k1 = ct_walkexp_calibration_key(&def);
    char* k2;
    back.walker.segments.thigh += 1e-3;
    k2 = ct_walkexp_calibration_key(&back);
    CT_CHECK(k1 && k2 && strcmp(k1, k2) != 0);
    free(k1);
    free(k2);
  }
}

static void test_errors(void) {
  static const char* const bad[][2] = {
      {"{\"walker\": {\"body\": \"clip\"}}", "$.walker.body"},   // a Boulic coach
      {"{\"walker\": {\"body\": \"model\", \"segments\": {}}, \"coach\": {\"source\": \"bvh\", "
       "\"bvh\": \"" MOCAP "cmu_02_01_walk_mb.bvh\"}}", "$.walker.segments"},
      {"{\"walker\": {\"height\": 1.8}, \"coach\": {\"source\": \"bvh\", "
       "\"bvh\": \"" MOCAP "cmu_02_01_walk_mb.bvh\"}}", "$.walker.height"},
  };
  for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
    ct_walkexp_def def;
    char err[1024];
    CT_CHECK(!ct_test_walk_read(bad[i][0], &def, err, sizeof(err)));
    CT_CHECK(strstr(err, bad[i][1]) != NULL);
    if (!strstr(err, bad[i][1])) fprintf(stderr, "%s: %s\n", bad[i][0], err);
  }
}

// the module on lengths of no clip: one side alone, a foot without a toe joint, the model's
// fractions for what is not given, a stature out of range refused
static void test_lengths(void) {
  ct_body_lengths L;
  ct_walker_def w = ct_default_walker_def();
  char err[256];
  memset(&L, 0, sizeof(L));
  L.thigh[0] = 0.40;
  L.thigh[1] = 0.42;
  L.shank[1] = 0.43;
  L.foot[0] = L.foot[1] = 0.16;
  CT_CHECK(ct_body_walker(&L, &w, err, sizeof(err)) == CT_OK);
  CT_CHECK_NEAR(w.segments.thigh, 0.41, 1e-15);
  CT_CHECK_NEAR(w.segments.shank, 0.43, 1e-15);
  CT_CHECK_NEAR(w.height, 0.84 / 0.491, 1e-12);
  CT_CHECK_NEAR(w.segments.foot_forward, 0.16 * 0.53 / 0.80, 1e-12);
  CT_CHECK_NEAR(w.segments.toes, 0.16 * 0.27 / 0.80, 1e-12);
  CT_CHECK_NEAR(w.segments.heel_back, 0.04, 1e-12);
  CT_CHECK_NEAR(w.segments.ankle_height, 0.039 * w.height, 1e-12);
  CT_CHECK_NEAR(w.segments.upper_arm, 0.188 * w.height, 1e-12);
  CT_CHECK(ct_walker_check(&w, err, sizeof(err)) == CT_OK);
  L.thigh[0] = L.thigh[1] = 4.0;
  CT_CHECK(ct_body_walker(&L, &w, err, sizeof(err)) == CT_ERR_RANGE && strstr(err, "stature"));
}

int main(void) {
  for (size_t i = 0; i < sizeof(clips) / sizeof(clips[0]); i++) test_clip(clips[i]);
  test_round_trip();
  test_errors();
  test_lengths();
  return ct_test_finish("test_body");
}
