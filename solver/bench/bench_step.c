// bench_step.c: the cost of one Coach-Trainee correction step on a 7-joint leg chain.
//
// Measures, in one run, on one leg chain at one stance pose (docs/benchmark.md):
//   - one site Jacobian from q through MuJoCo (mj_kinematics + mj_comPos + mj_jacSite), the
//     baseline every step needs, and its three parts;
//   - our scalar step (ctu_solve_scalar on the height row) and our 6-row step (ctu_solve on the
//     6 x 7 site Jacobian, for each SVD backend), each given the Jacobian ("step") and from q
//     ("full" = the baseline + the step);
//   - Orocos KDL's ChainIkSolverVel_pinv_nso::CartToJnt on the same chain and task (when the
//     build found KDL), which computes its own Jacobian: it is compared with the full steps.
// Before timing, it checks that the KDL chain is the MuJoCo chain (Jacobians equal to 1e-9)
// and that KDL and ctu_solve solve the same 6-row task (same dtheta, undamped, F = 1).
//
// Timing: every case runs in batches of N calls; the batches of all cases are interleaved
// (case 1, case 2, ..., case 1, ...) so that a slow phase of the shared machine hits every
// case alike; each case reports the median, min and max over the batches of the per-call
// thread CPU time (clock_gettime(CLOCK_THREAD_CPUTIME_ID): time spent waiting for a
// processor is not counted) and the median wall time (CLOCK_MONOTONIC).
// Ratios are ratios of medians. No timing is asserted: the exit status is 1 only when a
// check fails, 2 on a usage error.
//
// The parts (solver/bench/step_*.c, compiled into this executable; step_bench.h): the leg
// chain, the task and the set-up (step_leg.c), the checks (step_check.c), the timed cases
// (step_cases.c), the timing harness (step_time.c), the report (step_report.c). This file:
// the options and the order of the run.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "step_bench.h"

static volatile double g_sink;

static void usage(FILE* fp) {
  fprintf(fp,
          "usage: bench_step [--reps N] [--batches B] [--csv FILE]\n"
          "  --reps N     calls per batch for every case (default: calibrated to ~%.0f ms)\n"
          "  --batches B  timed batches per case, 1..%d (default 7); times are their median\n"
          "  --csv FILE   also write the table of times as CSV\n"
          "exit status: 0 done (targets are reported, not asserted), 1 a check failed,\n"
          "2 usage error\n",
          BATCH_TARGET_NS / 1e6, NB_MAX);
}

// the options into csv, reps and nbatch: -1 to go on, else the exit status
static int parse_args(int argc, char** argv, const char** csv, long* reps, int* nbatch) {
  int i;
  for (i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(argv[i], "--reps") && i + 1 < argc) {
      *reps = strtol(argv[++i], NULL, 10);
      if (*reps < 1) {
        fprintf(stderr, "bench_step: --reps must be >= 1\n");
        return 2;
      }
    } else if (!strcmp(argv[i], "--batches") && i + 1 < argc) {
      *nbatch = (int)strtol(argv[++i], NULL, 10);
      if (*nbatch < 1 || *nbatch > NB_MAX) {
        fprintf(stderr, "bench_step: --batches must be in 1..%d\n", NB_MAX);
        return 2;
      }
    } else if (!strcmp(argv[i], "--csv") && i + 1 < argc) {
      *csv = argv[++i];
    } else {
      fprintf(stderr, "bench_step: unknown or incomplete option '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }
  return -1;
}

int main(int argc, char** argv) {
  bench b;
  char err[1000] = "";
  const char* csv = NULL;
  long reps = 0;
  int nbatch = 7, fails = 0, rc;

  // options
  if ((rc = parse_args(argc, argv, &csv, &reps, &nbatch)) >= 0) return rc;

  // the chain, the checks
  if (step_init(&b, err, (int)sizeof(err))) {
    fprintf(stderr, "bench_step: %s\n", err);
    step_free(&b);
    return 1;
  }
  printf("bench_step: 7-joint leg chain (hip flex/abd/rot, knee, ankle flex/inv, toe), site "
         "toe_tip, knee %.1f deg; MuJoCo %s",
         LEG_POSE[3] * 180.0 / mjPI, mj_versionString());
#ifdef CT_HAVE_KDL
  printf(", Orocos KDL %s\n", ctb_kdl_version());
#else
  printf(", Orocos KDL not built in (pkg-config orocos-kdl not found or CT_BENCH_KDL=OFF)\n");
#endif
#if !defined(NDEBUG) || defined(__SANITIZE_ADDRESS__)
  printf("warning: not an optimised build (no NDEBUG, or sanitizers): the times mean nothing\n");
#endif
  fails += step_check_solver(&b);
#ifdef CT_HAVE_KDL
  fails += step_check_kdl(&b, err, (int)sizeof(err));
#endif
  if (fails) {
    fprintf(stderr, "bench_step: %d check(s) failed, no timing\n", fails);
    step_free(&b);
    return 1;
  }

  // the measurements
  step_run_all(&b, nbatch, reps);
  if (b.bad) {
    fprintf(stderr, "bench_step: a timed call returned an error\n");
    step_free(&b);
    return 1;
  }
  step_print_table(nbatch);
  step_print_ratios();

  if (csv && step_write_csv(csv, nbatch)) {
    fprintf(stderr, "bench_step: cannot write %s\n", csv);
    step_free(&b);
    return 1;
  }
  g_sink = b.sink;  // the results stay observable
  step_free(&b);
  return 0;
}
