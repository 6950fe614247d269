// ct_sweep_pool.c: the worker pool of a sweep (ct_sweep.h): the runs sent to worker
// processes kept for many runs (ct_sweep_worker.c), each writing its runs' run.json, SIGINT
// and SIGTERM taken with sigtimedwait and forwarded to the workers, progress events, and
// ct_sweep_execute around them. The plan is ct_sweep.c, the result files ct_sweep_results.c,
// the execution's options, shards, events and failures ct_sweep_events.c.
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "ct/base/ct_clock.h"
#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct/exp/ct_run.h"
#include "ct/sweep/ct_sweep.h"
#include "ct_sweep_int.h"

// ---------------------------------------------------------------- the workers
typedef ct_sweep_worker worker;  // a slot: its worker process and the run it has

// remove the temporary files (ct_write_atomic's "*.tmp.*") left in dir; pid > 0: only
// those of that process
static void remove_tmp_files(const char* dir, pid_t pid) {
  char suffix[32], path[4400];
  DIR* d = opendir(dir);
  struct dirent* e;
  if (!d) return;
  snprintf(suffix, sizeof(suffix), ".tmp.%ld", (long)pid);
  while ((e = readdir(d)) != NULL) {
    const char* name = e->d_name;
    size_t n = strlen(name), s = strlen(suffix);
    int match = pid > 0 ? (n > s && !strcmp(name + n - s, suffix)) : strstr(name, ".tmp.") != NULL;
    if (match) {
      snprintf(path, sizeof(path), "%s/%s", dir, name);
      unlink(path);
    }
  }
  closedir(d);
}

// prepare run i (directory, request.json) and send it to the worker of slot s
static void start_run(ct_sweep_ctx* x, int i, worker* slots, int s, const sigset_t* oldmask) {
  char dir[4096], path[4200], msg[4400];
  cJSON* cfg;
  ct_status st;
  ct_sweep_run_dir(x, i, dir, sizeof(dir));
  if ((st = ct_mkdir_p(dir, msg, (int)sizeof(msg))) != CT_OK) {
    ct_sweep_set_failed(x, i, msg);
    return;
  }
  // a stale result must not survive a new request: remove it (run.json first, the mark of
  // a finished run) before writing the request
  remove_tmp_files(dir, 0);
  if (!ct_sweep_remove_results(dir, msg, sizeof(msg))) {
    ct_sweep_set_failed(x, i, msg);
    return;
  }
  cfg = ct_sweep_run_config(x->sw, i);
  snprintf(path, sizeof(path), "%s/request.json", dir);
  st = cfg ? ct_json_write(path, cfg, 0, msg, (int)sizeof(msg)) : CT_ERR_NOMEM;
  cJSON_Delete(cfg);
  if (st != CT_OK) {
    ct_sweep_set_failed(x, i, cfg ? msg : "out of memory");
    return;
  }
  if (!ct_sweep_worker_send(x, i, slots, s, oldmask, msg, sizeof(msg))) {
    ct_sweep_set_failed(x, i, msg);
    return;
  }
  slots[s].index = i;
  x->state[i] = RUN_RUNNING;
  x->nrunning++;
  if (x->t_first == 0) x->t_first = ct_clock_s();
  ct_sweep_emit(x, CT_SWEEP_EV_START, i, NULL);
}

// the run of worker w ended: answered with st and msg_in, or not (the worker ended with
// status); done when st is CT_OK and run.json is there, else failed; stopping: a worker
// killed by the signal puts its run back to pending
static void finish_run(ct_sweep_ctx* x, worker* w, int answered, int st, const char* msg_in,
                       int status, int stopping) {
  char msg[4400], dir[4096], path[4200];
  int i = w->index;
  snprintf(msg, sizeof(msg), "%s", answered ? msg_in : "");
  ct_sweep_run_dir(x, i, dir, sizeof(dir));
  remove_tmp_files(dir, w->pid);
  w->index = -1;
  x->nrunning--;
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (answered && st == CT_OK && ct_sweep_file_exists(path)) {
    x->state[i] = RUN_DONE;
    x->ndone++;
    x->nfinished++;
    ct_sweep_emit(x, CT_SWEEP_EV_DONE, i, NULL);
    return;
  }
  if (!answered && stopping && WIFSIGNALED(status)) {
    x->state[i] = RUN_PENDING;
    return;
  }
  if (!msg[0] && answered)
    snprintf(msg, sizeof(msg), "%s: not written (%s)", path, ct_strerror((ct_status)st));
  else if (!msg[0] && WIFEXITED(status) && WEXITSTATUS(status) == 0)
    snprintf(msg, sizeof(msg), "%s: not written", path);
  else if (!msg[0] && WIFSIGNALED(status))
    snprintf(msg, sizeof(msg), "worker killed by signal %d", WTERMSIG(status));
  else if (!msg[0])
    snprintf(msg, sizeof(msg), "worker exited with status %d", WEXITSTATUS(status));
  ct_sweep_set_failed(x, i, msg);
}

// the answer of worker w, when it has sent one: its run finished, 1
static int take_answer(ct_sweep_ctx* x, worker* w) {
  char msg[CT_SWEEP_ANSWER_SZ];
  int st;
  if (!ct_sweep_worker_answer(w, &st, msg, sizeof(msg))) return 0;
  finish_run(x, w, 1, st, msg, 0, 0);
  return 1;
}

// worker w has ended with status: the run it had ends too (with the answer it sent first,
// if any), the slot is free
static void worker_ended(ct_sweep_ctx* x, worker* w, int status, int stopping) {
  if (w->index >= 0 && !take_answer(x, w)) finish_run(x, w, 0, 0, NULL, status, stopping);
  ct_sweep_worker_close(w);
}

static void on_signal(int sig) { (void)sig; }  // never runs: the signals are blocked

// run the pending runs on the workers; returns the signal that stopped it, or 0
static int run_workers(ct_sweep_ctx* x, worker* slots, const sigset_t* waitset,
                       const sigset_t* oldmask) {
  const ct_sweep* sw = x->sw;
  int jobs = x->opts->jobs, next = 0, stop = 0;
  struct timespec tick;
  double tick_s = x->opts->tick_s > 0.01 ? x->opts->tick_s : 0.01;
  tick.tv_sec = (time_t)tick_s;
  tick.tv_nsec = (long)((tick_s - (double)tick.tv_sec) * 1e9);
  for (;;) {
    int sig;
    // keep every worker busy
    while (!stop && x->nrunning < jobs && next < sw->nruns) {
      int s = 0;
      if (x->state[next] != RUN_PENDING) {
        next++;
        continue;
      }
      while (slots[s].index >= 0) s++;
      start_run(x, next++, slots, s, oldmask);
    }
    if (x->nrunning == 0 && (stop || next >= sw->nruns)) break;
    // wait for a worker to end, a signal or the next tick
    sig = sigtimedwait(waitset, NULL, &tick);
    if ((sig == SIGINT || sig == SIGTERM) && x->opts->handle_signals) {
      int fwd = stop ? SIGKILL : sig;  // a second signal kills the workers
      if (!stop) stop = sig;
      for (int s = 0; s < jobs; s++)
        if (slots[s].pid > 0) kill(slots[s].pid, fwd);
      ct_sweep_emit(x, CT_SWEEP_EV_STOP, -1, NULL);
    }
    // the answers first: a worker may have answered, then died
    for (int s = 0; s < jobs; s++) take_answer(x, &slots[s]);
    for (int s = 0; s < jobs; s++) {
      int status;
      if (slots[s].pid > 0 && waitpid(slots[s].pid, &status, WNOHANG) == slots[s].pid)
        worker_ended(x, &slots[s], status, stop != 0);
    }
    if (sig < 0 && errno == EAGAIN) ct_sweep_emit(x, CT_SWEEP_EV_TICK, -1, NULL);
  }
  ct_sweep_workers_stop(slots, jobs);
  return stop;
}

// ---------------------------------------------------------------- the sweep
// the output directory, this sweep's config (sweep.json), no stale summary
static ct_status prepare_outdir(const ct_sweep* sw, const char* outdir, char* err, int err_sz) {
  char path[4200];
  ct_status st;
  snprintf(path, sizeof(path), "%s/runs", outdir);
  if ((st = ct_mkdir_p(path, err, err_sz)) != CT_OK) return st;
  snprintf(path, sizeof(path), "%s/sweep.json", outdir);
  if (sw->text)
    st = ct_write_atomic_shared(path, sw->text, strlen(sw->text), err, err_sz);
  else
    st = ct_json_write(path, sw->json, 1, err, err_sz);
  if (st != CT_OK) return st;
  snprintf(path, sizeof(path), "%s/metrics.json", outdir);
  unlink(path);
  snprintf(path, sizeof(path), "%s/summary.csv", outdir);
  unlink(path);
  return CT_OK;
}

// runs of other shards are left alone; runs finished by an earlier sweep with the same
// provenance (ct_sweep_run_verdict) are skipped, stale ones counted
static void classify_runs(ct_sweep_ctx* x) {
  const ct_sweep_exec_opts* o = x->opts;
  int v;
  for (int i = 0; i < x->sw->nruns; i++) {
    if (o->shard > 0 && !ct_sweep_in_shard(i, o->shard, o->nshards)) {
      x->state[i] = RUN_OTHER;
      continue;
    }
    x->ncall++;
    v = ct_sweep_run_verdict(x, i);
    if (v == CT_SWEEP_MATCH) {
      x->state[i] = RUN_SKIPPED;
      x->nskipped++;
      x->nfinished++;
    } else if (v >= 0) {
      ct_sweep_note_stale(x, i, v);  // found finished, but by another version, config or model
    }
  }
}

// the signal dispositions and mask of the caller, restored after the workers
typedef struct {
  sigset_t waitset, oldmask;
  struct sigaction old_int, old_term, old_chld, old_pipe;
  int handle;  // SIGINT and SIGTERM taken too
} signal_state;

// signals: blocked and taken with sigtimedwait, so that none is lost between checks
static void signals_take(signal_state* g, int handle) {
  struct sigaction sa;
  g->handle = handle;
  sigemptyset(&g->waitset);
  sigaddset(&g->waitset, SIGCHLD);
  if (handle) {
    sigaddset(&g->waitset, SIGINT);
    sigaddset(&g->waitset, SIGTERM);
  }
  sigprocmask(SIG_BLOCK, &g->waitset, &g->oldmask);
  memset(&sa, 0, sizeof(sa));
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = SIG_DFL;
  sigaction(SIGCHLD, &sa, &g->old_chld);  // SIG_IGN would reap the workers behind our back
  sa.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &sa, &g->old_pipe);  // a request to a worker that died: EPIPE, not death
  if (handle) {
    // a handler (never called while blocked) so that an inherited SIG_IGN cannot drop them
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, &g->old_int);
    sigaction(SIGTERM, &sa, &g->old_term);
  }
}

static void signals_restore(const signal_state* g) {
  sigaction(SIGCHLD, &g->old_chld, NULL);
  sigaction(SIGPIPE, &g->old_pipe, NULL);
  if (g->handle) {
    sigaction(SIGINT, &g->old_int, NULL);
    sigaction(SIGTERM, &g->old_term, NULL);
  }
  sigprocmask(SIG_SETMASK, &g->oldmask, NULL);
}

// the results after the workers (stop: the signal that stopped them, or 0): a whole sweep
// writes them (failed runs included); a shard only when every run of the sweep is finished,
// which the last shard to finish sees
static ct_status finish_sweep(ct_sweep_ctx* x, int stop, ct_sweep_stats* stats, char* err,
                              int err_sz) {
  ct_status st = CT_OK;
  if (stop) {
    stats->interrupted = stop;
    stats->nremaining = ct_sweep_find_missing(x, NULL, 0);
  } else if (x->opts->shard == 0) {
    st = ct_sweep_write_results(x, 0, err, err_sz);
    stats->wrote_results = st == CT_OK;
    stats->nremaining = ct_sweep_find_missing(x, NULL, 0);
  } else {
    stats->nremaining = ct_sweep_find_missing(x, NULL, 0);
    if (stats->nremaining == 0) {
      st = ct_sweep_write_results(x, 1, err, err_sz);
      stats->wrote_results = st == CT_OK;
    }
  }
  return st;
}

ct_status ct_sweep_execute(const ct_sweep* sw, const ct_sweep_exec_opts* opts,
                           const char* outdir, ct_sweep_stats* stats, char* err, int err_sz) {
  ct_sweep_exec_opts o = opts ? *opts : ct_default_sweep_exec_opts();
  ct_sweep_ctx x;
  ct_sweep_lock lock = {-1, ""};
  worker* slots = NULL;
  ct_status st = CT_OK;
  signal_state sig;
  int stop;
  memset(&x, 0, sizeof(x));
  memset(stats, 0, sizeof(*stats));
  if (o.jobs < 1) o.jobs = 1;
  if (o.shard < 0 || (o.shard > 0 && (o.nshards < 1 || o.shard > o.nshards))) {
    snprintf(err, (size_t)err_sz, "shard %d of %d: expected 1 <= shard <= nshards", o.shard,
             o.nshards);
    return CT_ERR_ARG;
  }
  // the runs' files fit under outdir: "/runs/", an id, "/" and a run's own files
  if ((st = ct_outdir_check(outdir, 7 + CT_SWEEP_ID_SZ + CT_RUN_FILE_RESERVE, err, err_sz)) !=
      CT_OK)
    return st;
  x.sw = sw;
  x.opts = &o;
  x.outdir = outdir;
  x.parent = (long)getpid();
  x.t0 = ct_clock_s();
  x.state = (int*)calloc((size_t)sw->nruns, sizeof(int));
  x.error = (char**)calloc((size_t)sw->nruns, sizeof(char*));
  slots = (worker*)calloc((size_t)o.jobs, sizeof(worker));
  for (int s = 0; slots && s < o.jobs; s++) slots[s].fd = slots[s].req = slots[s].index = -1;
  if (!x.state || !x.error || !slots) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", outdir);
    st = CT_ERR_NOMEM;
    goto end;
  }
  // no other writer of the same files from here on (ct_sweep_lock.c)
  if (o.lock && (st = ct_sweep_lock_join(&lock, sw, outdir, o.shard, o.nshards, err, err_sz)) !=
                    CT_OK)
    goto end;
  classify_runs(&x);
  if (o.resume == CT_SWEEP_RESUME_STRICT && (st = ct_sweep_check_strict(&x, err, err_sz)) != CT_OK)
    goto end;
  // a whole sweep holding the lock alone: temporary files of killed writers go
  if (o.lock && o.shard == 0) remove_tmp_files(outdir, 0);
  if ((st = prepare_outdir(sw, outdir, err, err_sz)) != CT_OK) goto end;
  ct_sweep_emit(&x, CT_SWEEP_EV_BEGIN, -1, NULL);
  signals_take(&sig, o.handle_signals);
  stop = run_workers(&x, slots, &sig.waitset, &sig.oldmask);
  signals_restore(&sig);
  st = finish_sweep(&x, stop, stats, err, err_sz);

end:
  stats->nruns = x.ncall;
  stats->ndone = x.ndone;
  stats->nskipped = x.nskipped;
  stats->nfailed = x.nfailed;
  memcpy(stats->nstale, x.nstale, sizeof(stats->nstale));
  stats->wall_s = ct_clock_s() - x.t0;
  if (x.error)
    for (int i = 0; i < sw->nruns; i++) free(x.error[i]);
  free(x.error);
  free(x.state);
  free(slots);
  ct_sweep_lock_leave(&lock);
  return st;
}
