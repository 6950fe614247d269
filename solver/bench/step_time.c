// step_time.c: the step benchmark's timing harness: batches of calls timed in thread CPU time
// and wall time, calibrated, interleaved across the cases (step_bench.h, docs/benchmark.md:
// "How the timing works").
#define _POSIX_C_SOURCE 200809L
#include "step_bench.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

// ---------------------------------------------------------------- timing
static double clock_ns(clockid_t id) {
  struct timespec ts;
  clock_gettime(id, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

// one batch of c: per-call CPU and wall time (ns)
static void time_batch(bench* b, const bench_case* c, long iters, double* cpu, double* wall) {
  double w0 = clock_ns(CLOCK_MONOTONIC), c0 = clock_ns(CLOCK_THREAD_CPUTIME_ID), w1, c1;
  c->run(b, iters, c->arg);
  c1 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
  w1 = clock_ns(CLOCK_MONOTONIC);
  *cpu = (c1 - c0) / (double)iters;
  *wall = (w1 - w0) / (double)iters;
}

// calls per batch: doubled until a batch takes BATCH_TARGET_NS of CPU time
static long calibrate(bench* b, const bench_case* c) {
  long iters = 1;
  double cpu, wall;
  for (;;) {
    time_batch(b, c, iters, &cpu, &wall);
    if (cpu * (double)iters >= BATCH_TARGET_NS || iters >= (1L << 26)) break;
    iters *= 2;
  }
  return iters;
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double median(const double* v, int n) {
  double s[NB_MAX];
  memcpy(s, v, (size_t)n * sizeof(double));
  qsort(s, (size_t)n, sizeof(double), cmp_double);
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

void step_run_all(bench* b, int nbatch, long reps) {
  int i, k;
  double cpu, wall;
  // calls per batch, and one warm-up batch of each case
  for (i = 0; i < C_COUNT; i++) {
    step_cases[i].iters = reps > 0 ? reps : calibrate(b, &step_cases[i]);
    time_batch(b, &step_cases[i], step_cases[i].iters, &cpu, &wall);
  }
  // interleaved batches
  for (k = 0; k < nbatch; k++)
    for (i = 0; i < C_COUNT; i++) {
      bench_case* c = &step_cases[i];
      time_batch(b, c, c->iters, &c->cpu[k], &c->wall[k]);
    }
  for (i = 0; i < C_COUNT; i++) {
    bench_case* c = &step_cases[i];
    c->med = median(c->cpu, nbatch);
    c->wall_med = median(c->wall, nbatch);
    c->min = c->max = c->cpu[0];
    for (k = 1; k < nbatch; k++) {
      if (c->cpu[k] < c->min) c->min = c->cpu[k];
      if (c->cpu[k] > c->max) c->max = c->cpu[k];
    }
  }
}
