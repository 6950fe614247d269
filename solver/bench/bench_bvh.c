// bench_bvh: what it costs to bring a motion-capture clip in (docs/benchmark.md, "Loading a
// clip"): reading the file's bytes (the baseline of the same run), parsing it (ct_bvh_load),
// finding its skeleton (ct_bvhskel_find), and the BVH coach's whole set-up (ct_bvhcoach_init:
// the skeleton, then the anatomical frames calibrated on every frame). The default clip is
// the shared CC-rig clip (100 joints, the largest layout) with its frames repeated to 1 MB.
//
//   build/bench_bvh [--clip FILE] [--reps N]
//
// Prints the minimum and median of each stage over N repetitions (ms), the ratios to the
// file read, and the target (load and detect a 1 MB clip in at most 50 ms), reported,
// not asserted. Exit status 0, 1 when the clip cannot be read or has no skeleton, 2 on usage.
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ct/motion/ct_bvhcoach.h"

#define TARGET_MS 50.0
#define DEFAULT_CLIP CT_SOURCE_DIR "/../shared/data/mocap/cmu_07_04_slow_walk_ccrig.bvh"

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

static int cmp(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

// the clip's text with its frame rows repeated until it holds `bytes` (NULL on failure)
static char* grow(const char* path, size_t bytes, size_t* len) {
  FILE* fp = fopen(path, "rb");
  char *text = NULL, *out = NULL, *motion, *rows, *frames;
  long n;
  size_t head, body, cap, k = 0;
  int nrows = 0;
  if (!fp || fseek(fp, 0, SEEK_END) != 0 || (n = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) != 0 ||
      !(text = malloc((size_t)n + 1)) || fread(text, 1, (size_t)n, fp) != (size_t)n)
    goto end;
  text[n] = 0;
  if (!(motion = strstr(text, "MOTION")) || !(frames = strstr(motion, "Frame Time:")) ||
      !(rows = strchr(frames, '\n')))
    goto end;
  rows++;
  head = (size_t)(motion - text);
  body = (size_t)n - (size_t)(rows - text);
  for (const char* p = rows; *p; p++) nrows += *p == '\n';
  cap = head + bytes + body + 256;
  if (!(out = malloc(cap))) goto end;
  memcpy(out, text, head);
  k = head;
  {
    // the rows again and again until the text holds `bytes`: count them first
    size_t want = bytes > head ? bytes - head : 0, per = body / (size_t)(nrows ? nrows : 1) + 1;
    int total = (int)(want / per) + 1;
    char frametime[64];
    const char* p = rows;
    sscanf(frames, "Frame Time: %63s", frametime);
    k += (size_t)snprintf(out + k, cap - k, "MOTION\nFrames: %d\nFrame Time: %s\n", total, frametime);
    for (int r = 0; r < total; r++) {
      const char* e = strchr(p, '\n');
      size_t l = e ? (size_t)(e - p) + 1 : strlen(p);
      if (k + l + 2 >= cap) break;
      memcpy(out + k, p, l);
      k += l;
      if (out[k - 1] != '\n') out[k++] = '\n';
      p = e && e[1] ? e + 1 : rows;
    }
  }
  out[k] = 0;
  *len = k;
end:
  if (fp) fclose(fp);
  free(text);
  return out;
}

static void report(const char* what, double* t, int n, double base) {
  qsort(t, (size_t)n, sizeof(double), cmp);
  printf("  %-34s min %8.3f ms  median %8.3f ms  %6.1f x the file read\n", what, t[0], t[n / 2],
         base > 0 ? t[n / 2] / base : 0);
}

int main(int argc, char** argv) {
  const char* clip = NULL;
  char path[256] = "/tmp/bench_bvh_XXXXXX", err[2048];
  int reps = 20, fd = -1, rc = 0;
  size_t len = 0;
  double *tread, *tparse, *tskel, *tinit, *tboth;
  static ct_bvh b;
  static ct_bvhskel sk;
  static ct_bvhcoach bc;
  ct_bvhcoach_def def = ct_default_bvhcoach_def();
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--clip") && i + 1 < argc) clip = argv[++i];
    else if (!strcmp(argv[i], "--reps") && i + 1 < argc) reps = atoi(argv[++i]);
    else {
      fprintf(stderr, "usage: bench_bvh [--clip FILE] [--reps N]\n");
      return 2;
    }
  }
  if (reps < 1) reps = 1;
  if (!clip) {  // the default: the CC rig's clip grown to 1 MB, in a temporary file
    char* text = grow(DEFAULT_CLIP, 1 << 20, &len);
    FILE* fp;
    if (!text || (fd = mkstemp(path)) < 0 || !(fp = fdopen(fd, "wb")) ||
        fwrite(text, 1, len, fp) != len || fclose(fp) != 0) {
      fprintf(stderr, "bench_bvh: cannot write the 1 MB clip from %s\n", DEFAULT_CLIP);
      free(text);
      return 1;
    }
    free(text);
    clip = path;
  }
  tread = calloc((size_t)reps, sizeof(double));
  tparse = calloc((size_t)reps, sizeof(double));
  tskel = calloc((size_t)reps, sizeof(double));
  tinit = calloc((size_t)reps, sizeof(double));
  tboth = calloc((size_t)reps, sizeof(double));
  for (int r = 0; r < reps && rc == 0; r++) {
    double t0 = now_ms(), t1, t2, t3, t4;
    FILE* fp = fopen(clip, "rb");
    char* bytes = malloc(64 << 20);
    size_t got = fp && bytes ? fread(bytes, 1, 64 << 20, fp) : 0;
    if (fp) fclose(fp);
    free(bytes);
    len = got;
    t1 = now_ms();
    if (ct_bvh_load(&b, clip, err, (int)sizeof(err)) != CT_OK) rc = 1;
    t2 = now_ms();
    if (!rc && ct_bvhskel_find(&sk, &b, &def.skel, err, (int)sizeof(err)) != CT_OK) rc = 1;
    t3 = now_ms();
    if (!rc && ct_bvhcoach_init(&bc, &b, &def, err, (int)sizeof(err)) != CT_OK) rc = 1;
    t4 = now_ms();
    tread[r] = t1 - t0;
    tparse[r] = t2 - t1;
    tskel[r] = t3 - t2;
    tinit[r] = t4 - t3;
    tboth[r] = t3 - t1;
    if (r < reps - 1 || rc) ct_bvh_free(&b);
  }
  if (rc) {
    fprintf(stderr, "bench_bvh: %s\n", err);
  } else {
    double base;
    qsort(tread, (size_t)reps, sizeof(double), cmp);
    base = tread[reps / 2];
    printf("bench_bvh: %s: %.2f MB, %d joints, %d channels, %d frames; %d repetitions\n", clip,
           len / 1048576.0, b.njoint, b.nchannel, b.nframe, reps);
    printf("  %-34s min %8.3f ms  median %8.3f ms\n", "read the file's bytes (baseline)", tread[0], base);
    report("parse (ct_bvh_load)", tparse, reps, base);
    report("find the skeleton (ct_bvhskel_find)", tskel, reps, base);
    report("load and find", tboth, reps, base);
    report("coach set-up (ct_bvhcoach_init)", tinit, reps, base);
    qsort(tboth, (size_t)reps, sizeof(double), cmp);
    printf("target: load and find the skeleton of a 1 MB clip in at most %.0f ms: median %.1f ms (%s)\n",
           TARGET_MS, tboth[reps / 2], tboth[reps / 2] <= TARGET_MS ? "met" : "missed");
    ct_bvh_free(&b);
  }
  if (fd >= 0) remove(path);
  free(tread);
  free(tparse);
  free(tskel);
  free(tinit);
  free(tboth);
  return rc;
}
