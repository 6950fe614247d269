// fuzz_files.c: what the config targets put in place of file access. Validating a walk config
// opens files: the MJCF model of $.model (compiled by MuJoCo, milliseconds per input) and the
// BVH clip of $.coach.bvh (the shared CMU clip by default, 700 kB). The targets are linked
// with -Wl,--wrap=ct_model_from_file,--wrap=ct_bvh_load, so the library's calls land here:
// no model is compiled (the path of the walker's names check is not fuzzed), and every clip
// is a small humanoid held in memory (3 s, so the skeleton is found and the duration and
// bvh_start checks still decide). A clip path holding "frame_time=" takes the rest of the path
// as the text of the clip's Frame Time line ("coach": {"bvh": "frame_time=1e6"}: 31 frames of
// 1e6 s), so the config targets reach the clip-length checks ("duration": "clip", bvh_start)
// with extreme frame times; any other path gets the 0.1 s clip, as before.
// The BVH reader itself is the target fuzz_bvh.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/kin/ct_model.h"
#include "ct/motion/ct_bvh.h"
#include "ct_fuzz.h"

mjModel* __wrap_ct_model_from_file(const char* path, char* err, int err_sz);
ct_status __wrap_ct_bvh_load(ct_bvh* b, const char* path, char* err, int err_sz);

void ct_fuzz_fail_(const char* file, int line, const char* what) {
  fprintf(stderr, "%s:%d: fuzz property broken: %s\n", file, line, what);
  abort();
}

mjModel* __wrap_ct_model_from_file(const char* path, char* err, int err_sz) {
  snprintf(err, (size_t)err_sz, "%s: model files are not loaded by the fuzz targets", path);
  return NULL;
}

// a clip of 31 frames of the Frame Time text ft (0.1: 3 s) of a small humanoid (hips, two legs
// with toes, a chest) that stands for 1 s, then walks forward bending its knees, so that its
// skeleton is found and the duration and bvh_start checks decide
static const char* clip_text(const char* ft) {
  static char text[16384], dflt[16384];
  static const char* const leg =
      " JOINT %sHip\n {\n  OFFSET %d 0 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  JOINT %sKnee\n  {\n   OFFSET 0 -4 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "   JOINT %sAnkle\n   {\n    OFFSET 0 -4 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "    JOINT %sToe\n    {\n     OFFSET 0 -0.5 1.5\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "     End Site\n     {\n      OFFSET 0 0 1\n     }\n    }\n   }\n  }\n }\n";
  const int is_default = !strcmp(ft, "0.1");
  char* out = is_default ? dflt : text;
  int n;
  if (is_default && dflt[0]) return dflt;
  n = snprintf(out, sizeof(text), "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n"
               " CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n");
  n += snprintf(out + n, sizeof(text) - (size_t)n, leg, "Right", -1, "Right", "Right", "Right");
  n += snprintf(out + n, sizeof(text) - (size_t)n, leg, "Left", 1, "Left", "Left", "Left");
  n += snprintf(out + n, sizeof(text) - (size_t)n,
                " JOINT Chest\n {\n  OFFSET 0 3 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
                "  End Site\n  {\n   OFFSET 0 2 0\n  }\n }\n}\nMOTION\nFrames: 31\nFrame Time: %.64s\n",
                ft);
  for (int f = 0; f < 31 && n < (int)sizeof(text) - 256; f++) {
    int w = f < 10 ? 0 : f - 9;  // walking from frame 10
    double kr = w ? 20 + 20 * (w % 2) : 0, kl = w ? 40 - 20 * (w % 2) : 0;
    n += snprintf(out + n, sizeof(text) - (size_t)n, "0 8 %g 0 0 0", 0.4 * w);
    n += snprintf(out + n, sizeof(text) - (size_t)n, " 0 0 %g 0 0 %g 0 0 0 0 0 0", -0.5 * kr, kr);
    n += snprintf(out + n, sizeof(text) - (size_t)n, " 0 0 %g 0 0 %g 0 0 0 0 0 0", -0.5 * kl, kl);
    n += snprintf(out + n, sizeof(text) - (size_t)n, " 0 0 0\n");
  }
  return out;
}

ct_status __wrap_ct_bvh_load(ct_bvh* b, const char* path, char* err, int err_sz) {
  const char* ft;
  if (!b || !path) return CT_ERR_ARG;
  ft = strstr(path, "frame_time=");
  return ct_bvh_parse(b, clip_text(ft ? ft + strlen("frame_time=") : "0.1"), path, err, err_sz);
}
