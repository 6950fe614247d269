// ct_sweep_int.h: private to the sweep's files (ct_sweep_pool.c, ct_sweep_results.c): the
// state of one call of ct_sweep_execute or ct_sweep_merge, shared by the worker pool that
// runs the runs and the result files that collect them. Not a public header.
#ifndef CT_SWEEP_INT_H
#define CT_SWEEP_INT_H

#include <stddef.h>

#include "ct/exp/ct_sweep.h"

// the state of a run; RUN_OTHER: a run of another shard, not touched; RUN_OTHER_DONE: one
// found finished
enum { RUN_PENDING = 0, RUN_RUNNING, RUN_SKIPPED, RUN_DONE, RUN_FAILED, RUN_OTHER, RUN_OTHER_DONE };

typedef struct ct_sweep_ctx_ {
  const ct_sweep* sw;
  const ct_sweep_exec_opts* opts;
  const char* outdir;
  int ncall;         // runs of this call (the whole sweep or the shard's)
  int* state;        // (nruns) RUN_*
  char** error;      // (nruns) error message of failed runs (malloc'd) or NULL
  int nfinished, nskipped, nfailed, ndone, nrunning;
  double t0, t_first;  // start of the call, start of the first executed run (s, ct_clock_s)
} ct_sweep_ctx;

// ---------------------------------------------------------------- the pool (ct_sweep_pool.c)
// Call the progress callback (when set) with an event of the current counts.
void ct_sweep_emit(ct_sweep_ctx* x, ct_sweep_event_kind kind, int index, const char* error);

// Mark run i failed with msg (copied; "failed" when empty) and emit CT_SWEEP_EV_FAIL.
void ct_sweep_set_failed(ct_sweep_ctx* x, int i, const char* msg);

// ---------------------------------------------------------------- runs on disk (ct_sweep_results.c)
// outdir/runs/<id> of run i into out (out_sz bytes).
void ct_sweep_run_dir(const ct_sweep_ctx* x, int i, char* out, size_t out_sz);

// Is path a regular file?
int ct_sweep_file_exists(const char* path);

// Has an earlier sweep finished run i with the same requested config (run.json parses and
// request.json equals the run's config)?
int ct_sweep_run_finished(const ct_sweep_ctx* x, int i);

// Number of runs of the whole sweep not finished in outdir; runs of other shards are checked
// on disk now (RUN_OTHER_DONE when finished); the first missing_sz indices go to missing.
int ct_sweep_find_missing(ct_sweep_ctx* x, int* missing, int missing_sz);

// outdir/metrics.json and outdir/summary.csv; strict: every run must have its result (a
// run.json that cannot be read then writes nothing and returns CT_ERR_IO), else such a run
// is counted failed.
ct_status ct_sweep_write_results(ct_sweep_ctx* x, int strict, char* err, int err_sz);

#endif
