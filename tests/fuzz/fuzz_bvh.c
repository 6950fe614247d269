// fuzz_bvh.c: the BVH reader (ct_bvh_parse, the text of ct_bvh_load) on any bytes, the
// evaluation of every clip it accepts (local and global frames at times inside, at the ends
// of and outside the clip, both interpolations), and the skeleton detection and the BVH
// coach on it. Properties: an accepted clip is consistent (joints, parents before children,
// channel slices, frame count); a refused one names the input and leaves no data; every frame
// evaluated from finite data is finite; the detection either finds every required role on a
// joint of the clip (each carrier at or below its role, up a unit axis) or names the input;
// a coach found on finite data poses finitely.
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct/motion/ct_bvh.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct_fuzz.h"

// the clip's structure is what the header promises
static void check_clip(const ct_bvh* b) {
  int nch = 0;
  CT_FUZZ_ASSERT(b->njoint >= 1 && b->njoint <= CT_BVH_MAX_JOINTS);
  CT_FUZZ_ASSERT(b->nframe >= 1 && b->frame_time > 0 && isfinite(b->frame_time));
  CT_FUZZ_ASSERT(b->data != NULL && b->nchannel >= 1);
  for (int j = 0; j < b->njoint; j++) {
    const ct_bvh_joint* jt = &b->joint[j];
    CT_FUZZ_ASSERT(j == 0 ? jt->parent == -1 : (jt->parent >= 0 && jt->parent < j));
    CT_FUZZ_ASSERT(jt->nchannel >= 0 && jt->nchannel <= 6 && jt->first == nch);
    CT_FUZZ_ASSERT(memchr(jt->name, 0, CT_BVH_NAME_MAX) != NULL);
    CT_FUZZ_ASSERT(ct_bvh_find(b, jt->name) == j);
    nch += jt->nchannel;
  }
  CT_FUZZ_ASSERT(nch == b->nchannel);
  for (size_t i = 0; i < (size_t)b->nframe * (size_t)b->nchannel; i++)
    CT_FUZZ_ASSERT(isfinite(b->data[i]));
}

// frames at t: finite when the offsets and the data are not too large to compose
static void evaluate(const ct_bvh* b, double t, ct_bvh_interp interp, int finite) {
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  ct_bvh_global(b, t, interp, R, p);
  if (!finite) return;
  for (int j = 0; j < b->njoint; j++)
    for (int k = 0; k < 9; k++) CT_FUZZ_ASSERT(isfinite(R[j][k]) && (k >= 3 || isfinite(p[j][k])));
}

// every value (offsets, End Sites, positions) small enough that sums of them stay finite
static int moderate(const ct_bvh* b) {
  for (int j = 0; j < b->njoint; j++)
    for (int k = 0; k < 3; k++)
      if (fabs(b->joint[j].offset[k]) > 1e100 || fabs(b->joint[j].end[k]) > 1e100) return 0;
  for (size_t i = 0; i < (size_t)b->nframe * (size_t)b->nchannel; i++)
    if (fabs(b->data[i]) > 1e100) return 0;
  return 1;
}

// the skeleton and the coach of an accepted clip
static void skeleton(const ct_bvh* b, int finite) {
  static ct_bvhcoach bc;  // its skeleton's explanations: not on the stack
  ct_bvhcoach_def def = ct_default_bvhcoach_def();
  char err[2048] = "";
  ct_status st = ct_bvhcoach_init(&bc, b, &def, err, (int)sizeof(err));
  if (st != CT_OK) {
    CT_FUZZ_ASSERT(!strncmp(err, "fuzz.bvh", 8) || !strncmp(err, "bvh coach", 9));
    return;
  }
  for (int r = 0; r < CT_BVHROLE_N; r++) {
    int j = bc.skel.joint[r], c = bc.skel.carrier[r];
    CT_FUZZ_ASSERT(j >= -1 && j < b->njoint && c >= -1 && c < b->njoint && (j < 0) == (c < 0));
    if (j < 0) continue;
    for (; c >= 0 && c != j; c = b->joint[c].parent) {}
    CT_FUZZ_ASSERT(c == j);  // the carrier at or below its role
  }
  CT_FUZZ_ASSERT(bc.skel.up_axis >= 0 && bc.skel.up_axis < 3 && abs(bc.skel.up_sign) == 1);
  CT_FUZZ_ASSERT(bc.t0 >= 0 && bc.duration > 0);
  if (finite) {
    for (int k = 0; k <= 4; k++) {
      ct_gait_pose p;
      CT_FUZZ_ASSERT(ct_bvhcoach_pose(&bc, 0.25 * k * bc.duration, &p) == CT_OK);
      CT_FUZZ_ASSERT(isfinite(p.hip_flex[0]) && isfinite(p.knee_flex[1]) && isfinite(p.pelvis_pos[2]));
    }
  }
}

int ct_fuzz_bvh(const uint8_t* data, size_t size) {
  static ct_bvh b;  // 20 kB of joints: not on the stack
  char err[512] = "";
  char* text = (char*)malloc(size + 1);
  ct_status st;
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = 0;  // a NUL inside ends the text early, as strings do
  st = ct_bvh_parse(&b, text, "fuzz.bvh", err, (int)sizeof(err));
  free(text);
  if (st != CT_OK) {
    CT_FUZZ_ASSERT(b.data == NULL);
    CT_FUZZ_ASSERT(!strncmp(err, "fuzz.bvh", 8));
    return 0;
  }
  check_clip(&b);
  {
    const double d = ct_bvh_duration(&b);
    const double ts[] = {-1.0, 0.0, 0.5 * b.frame_time, 0.5 * d, d, d + b.frame_time, 1e300,
                         NAN, INFINITY};
    const int finite = moderate(&b);
    for (size_t i = 0; i < sizeof(ts) / sizeof(ts[0]); i++) {
      evaluate(&b, ts[i], CT_BVH_SLERP, finite);
      evaluate(&b, ts[i], CT_BVH_LINEAR, finite);
    }
    skeleton(&b, finite);
  }
  ct_bvh_free(&b);
  CT_FUZZ_ASSERT(b.data == NULL);
  return 0;
}

#ifndef CT_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return ct_fuzz_bvh(data, size); }
#endif
