// ct_sweep_events.c: what an executing sweep shares (ct_sweep.h, ct_sweep_int.h): its
// default options, the shard a run belongs to, the progress events and the failure of a run.
// The pool (ct_sweep_pool.c) and the result files (ct_sweep_results.c) call it; it calls
// neither.
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/base/ct_clock.h"
#include "ct/sweep/ct_sweep.h"
#include "ct_sweep_int.h"

// ---------------------------------------------------------------- options
ct_sweep_exec_opts ct_default_sweep_exec_opts(void) {
  ct_sweep_exec_opts o;
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  o.jobs = n > 0 ? (int)n : 1;
  o.handle_signals = 1;
  o.tick_s = 0.5;
  o.progress = NULL;
  o.user = NULL;
  o.shard = 0;
  o.nshards = 1;
  o.resume = CT_SWEEP_RESUME_RERUN;
  o.lock = 1;
  return o;
}

int ct_sweep_in_shard(int i, int k, int n) { return n >= 1 && i % n == k - 1; }

// ---------------------------------------------------------------- events and failures
void ct_sweep_emit(ct_sweep_ctx* x, ct_sweep_event_kind kind, int index, const char* error) {
  ct_sweep_event ev;
  char id[CT_SWEEP_ID_SZ];
  double t;
  int remaining;
  if (!x->opts->progress) return;
  t = ct_clock_s();
  ev.kind = kind;
  ev.index = index;
  ev.id = NULL;
  if (index >= 0) {
    ct_sweep_run_id(x->sw, index, id, (int)sizeof(id));
    ev.id = id;
  }
  ev.error = error;
  ev.nruns = x->ncall;
  ev.nfinished = x->nfinished;
  ev.nskipped = x->nskipped;
  ev.nstale = x->nstale[0] + x->nstale[1] + x->nstale[2];
  ev.nfailed = x->nfailed;
  ev.nrunning = x->nrunning;
  ev.elapsed_s = t - x->t0;
  // executed runs so far give the rate (wall time per run, workers included)
  remaining = x->ncall - x->nfinished;
  if (remaining == 0)
    ev.eta_s = 0;
  else if (x->ndone + x->nfailed > 0)
    ev.eta_s = (t - x->t_first) / (double)(x->ndone + x->nfailed) * (double)remaining;
  else
    ev.eta_s = -1;
  x->opts->progress(&ev, x->opts->user);
}

void ct_sweep_set_failed(ct_sweep_ctx* x, int i, const char* msg) {
  x->state[i] = RUN_FAILED;
  free(x->error[i]);
  x->error[i] = strdup(msg && msg[0] ? msg : "failed");
  x->nfailed++;
  x->nfinished++;
  ct_sweep_emit(x, CT_SWEEP_EV_FAIL, i, x->error[i]);
}
