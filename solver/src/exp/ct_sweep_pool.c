// ct_sweep_pool.c: the worker pool of a sweep (ct_sweep.h): each run forked into a worker
// process that writes its run.json, SIGINT and SIGTERM taken with sigtimedwait and forwarded
// to the workers, progress events, and ct_sweep_execute around them. The plan is ct_sweep.c,
// the result files ct_sweep_results.c.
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
#include "ct/exp/ct_sweep.h"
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

// ---------------------------------------------------------------- the workers
typedef struct {
  pid_t pid;   // 0: free slot
  int fd;      // read end of the pipe carrying the worker's error message
  int index;   // run index
} worker;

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

// the worker: run i into dir, send the error through fd, exit 0 on success
static void worker_main(ct_sweep_ctx* x, int i, const char* dir, int fd, worker* slots,
                        const sigset_t* oldmask) {
  char msg[1024];
  ct_status st;
  ct_run_opts o = ct_default_run_opts();
  cJSON* cfg;
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  signal(SIGCHLD, SIG_DFL);
  sigprocmask(SIG_SETMASK, oldmask, NULL);
  for (int s = 0; s < x->opts->jobs; s++)
    if (slots[s].pid > 0) close(slots[s].fd);
  o.source = x->sw->source;
  o.quiet = 1;
  cfg = ct_sweep_run_config(x->sw, i);
  st = cfg ? ct_run_experiment(cfg, &o, dir, msg, (int)sizeof(msg)) : CT_ERR_NOMEM;
  if (!cfg) snprintf(msg, sizeof(msg), "out of memory");
  if (st != CT_OK) {
    size_t n = strlen(msg);
    if (write(fd, msg, n) != (ssize_t)n) {
      // the parent reports the exit status alone
    }
  }
  close(fd);
  _exit(st == CT_OK ? 0 : 1);
}

// prepare run i (directory, request.json) and fork its worker into slot s
static void start_run(ct_sweep_ctx* x, int i, worker* slots, int s, const sigset_t* oldmask) {
  char dir[4096], path[4200], msg[4400];
  int fds[2];
  pid_t pid;
  cJSON* cfg;
  ct_status st;
  ct_sweep_run_dir(x, i, dir, sizeof(dir));
  if ((st = ct_mkdir_p(dir, msg, (int)sizeof(msg))) != CT_OK) {
    ct_sweep_set_failed(x, i, msg);
    return;
  }
  // a stale result must not survive a new request: remove it before writing the request
  remove_tmp_files(dir, 0);
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (unlink(path) != 0 && errno != ENOENT) {
    snprintf(msg, sizeof(msg), "%s: cannot remove: %s", path, strerror(errno));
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
  if (pipe(fds) != 0) {
    snprintf(msg, sizeof(msg), "cannot create a pipe: %s", strerror(errno));
    ct_sweep_set_failed(x, i, msg);
    return;
  }
  fflush(NULL);
  pid = fork();
  if (pid < 0) {
    snprintf(msg, sizeof(msg), "cannot fork: %s", strerror(errno));
    close(fds[0]);
    close(fds[1]);
    ct_sweep_set_failed(x, i, msg);
    return;
  }
  if (pid == 0) {
    close(fds[0]);
    worker_main(x, i, dir, fds[1], slots, oldmask);
  }
  close(fds[1]);
  slots[s].pid = pid;
  slots[s].fd = fds[0];
  slots[s].index = i;
  x->state[i] = RUN_RUNNING;
  x->nrunning++;
  if (x->t_first == 0) x->t_first = ct_clock_s();
  ct_sweep_emit(x, CT_SWEEP_EV_START, i, NULL);
}

// collect a finished worker; stopping: a worker killed by the signal goes back to pending
static void finish_run(ct_sweep_ctx* x, worker* w, int status, int stopping) {
  char msg[4400], dir[4096], path[4200];
  ssize_t n, got = 0;
  int i = w->index;
  // the message (the worker has exited: read until end of file)
  while (got < (ssize_t)sizeof(msg) - 1 &&
         ((n = read(w->fd, msg + got, sizeof(msg) - 1 - (size_t)got)) > 0 ||
          (n < 0 && errno == EINTR)))
    if (n > 0) got += n;
  msg[got] = 0;
  close(w->fd);
  ct_sweep_run_dir(x, i, dir, sizeof(dir));
  remove_tmp_files(dir, w->pid);
  w->pid = 0;
  x->nrunning--;
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && ct_sweep_file_exists(path)) {
    x->state[i] = RUN_DONE;
    x->ndone++;
    x->nfinished++;
    ct_sweep_emit(x, CT_SWEEP_EV_DONE, i, NULL);
    return;
  }
  if (stopping && WIFSIGNALED(status)) {
    x->state[i] = RUN_PENDING;
    return;
  }
  if (!msg[0]) {
    if (WIFSIGNALED(status))
      snprintf(msg, sizeof(msg), "worker killed by signal %d", WTERMSIG(status));
    else if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
      snprintf(msg, sizeof(msg), "%s: not written", path);
    else
      snprintf(msg, sizeof(msg), "worker exited with status %d", WEXITSTATUS(status));
  }
  ct_sweep_set_failed(x, i, msg);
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
      while (slots[s].pid > 0) s++;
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
    for (int s = 0; s < jobs; s++) {
      int status;
      if (slots[s].pid > 0 && waitpid(slots[s].pid, &status, WNOHANG) == slots[s].pid)
        finish_run(x, &slots[s], status, stop != 0);
    }
    if (sig < 0 && errno == EAGAIN) ct_sweep_emit(x, CT_SWEEP_EV_TICK, -1, NULL);
  }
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
// requested config are skipped
static void classify_runs(ct_sweep_ctx* x) {
  const ct_sweep_exec_opts* o = x->opts;
  for (int i = 0; i < x->sw->nruns; i++) {
    if (o->shard > 0 && !ct_sweep_in_shard(i, o->shard, o->nshards)) {
      x->state[i] = RUN_OTHER;
      continue;
    }
    x->ncall++;
    if (ct_sweep_run_finished(x, i)) {
      x->state[i] = RUN_SKIPPED;
      x->nskipped++;
      x->nfinished++;
    }
  }
}

// the signal dispositions and mask of the caller, restored after the workers
typedef struct {
  sigset_t waitset, oldmask;
  struct sigaction old_int, old_term, old_chld;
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
  if (handle) {
    // a handler (never called while blocked) so that an inherited SIG_IGN cannot drop them
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, &g->old_int);
    sigaction(SIGTERM, &sa, &g->old_term);
  }
}

static void signals_restore(const signal_state* g) {
  sigaction(SIGCHLD, &g->old_chld, NULL);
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
  x.sw = sw;
  x.opts = &o;
  x.outdir = outdir;
  x.t0 = ct_clock_s();
  x.state = (int*)calloc((size_t)sw->nruns, sizeof(int));
  x.error = (char**)calloc((size_t)sw->nruns, sizeof(char*));
  slots = (worker*)calloc((size_t)o.jobs, sizeof(worker));
  if (!x.state || !x.error || !slots) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", outdir);
    st = CT_ERR_NOMEM;
    goto end;
  }
  if ((st = prepare_outdir(sw, outdir, err, err_sz)) != CT_OK) goto end;
  classify_runs(&x);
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
  stats->wall_s = ct_clock_s() - x.t0;
  if (x.error)
    for (int i = 0; i < sw->nruns; i++) free(x.error[i]);
  free(x.error);
  free(x.state);
  free(slots);
  return st;
}
