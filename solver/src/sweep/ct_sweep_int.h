// ct_sweep_int.h: private to the sweep's files (ct_sweep_pool.c, ct_sweep_results.c): the
// state of one call of ct_sweep_execute or ct_sweep_merge, shared by the worker pool that
// runs the runs and the result files that collect them. Not a public header.
#ifndef CT_SWEEP_INT_H
#define CT_SWEEP_INT_H

#include <signal.h>
#include <stddef.h>
#include <sys/types.h>

#include "ct/base/ct_hash.h"
#include "ct/sweep/ct_sweep.h"

// the state of a run; RUN_OTHER: a run of another shard, not touched; RUN_OTHER_DONE: one
// found finished
enum { RUN_PENDING = 0, RUN_RUNNING, RUN_SKIPPED, RUN_DONE, RUN_FAILED, RUN_OTHER, RUN_OTHER_DONE };

// what a run's directory holds (ct_sweep_run_verdict): no complete run.json (unfinished), a
// result this sweep keeps, or one of another version, config or model (ct_sweep_stale >= 0)
#define CT_SWEEP_ABSENT (-2)
#define CT_SWEEP_MATCH (-1)

#define CT_SWEEP_STALE_LISTED 4  // stale runs named in messages

typedef struct ct_sweep_ctx_ {
  const ct_sweep* sw;
  const ct_sweep_exec_opts* opts;
  const char* outdir;
  int ncall;         // runs of this call (the whole sweep or the shard's)
  int* state;        // (nruns) RUN_*
  char** error;      // (nruns) error message of failed runs (malloc'd) or NULL
  int nfinished, nskipped, nfailed, ndone, nrunning;
  double t0, t_first;  // start of the call, start of the first executed run (s, ct_clock_s)
  int nstale[CT_SWEEP_NSTALE];            // runs of the call found finished but stale, by why
  int stale_run[CT_SWEEP_STALE_LISTED];   // the first of them (index) and why
  int stale_why[CT_SWEEP_STALE_LISTED];
  long parent;                            // pid of the process that runs the workers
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

// What run i's directory holds: CT_SWEEP_ABSENT (no run.json that parses into an object with
// its metrics: not finished), CT_SWEEP_MATCH (finished by this program version, with the
// config this sweep gives the run: request.json equal, and config_hash and model_hash equal
// to ct_run_provenance_of), else why it is stale (ct_sweep_stale; the first that differs of
// version, config, model; a run.json without provenance counts as another version).
int ct_sweep_run_verdict(const ct_sweep_ctx* x, int i);

// Has an earlier sweep finished run i as this sweep would (verdict CT_SWEEP_MATCH)?
int ct_sweep_run_finished(const ct_sweep_ctx* x, int i);

// Remove the results of run dir (run.json first, then every file but request.json and the
// temporary files), before it is run again; 0 with msg set when one cannot be removed.
int ct_sweep_remove_results(const char* dir, char* msg, size_t msg_sz);

// Count a stale run i of the call (verdict why >= 0) in x->nstale and the listed ones.
void ct_sweep_note_stale(ct_sweep_ctx* x, int i, int why);

// --resume=strict: CT_ERR_CONFIG with a message naming the stale runs when there are any.
ct_status ct_sweep_check_strict(const ct_sweep_ctx* x, char* err, int err_sz);

// Number of runs of the whole sweep not finished in outdir; runs of other shards are checked
// on disk now (RUN_OTHER_DONE when finished); the first missing_sz indices go to missing.
int ct_sweep_find_missing(ct_sweep_ctx* x, int* missing, int missing_sz);

// outdir/metrics.json and outdir/summary.csv; strict: every run must have its result (a
// run.json that cannot be read then writes nothing and returns CT_ERR_IO), else such a run
// is counted failed.
ct_status ct_sweep_write_results(ct_sweep_ctx* x, int strict, char* err, int err_sz);

// ---------------------------------------------------------------- the locks (ct_sweep_lock.c)
typedef struct ct_sweep_lock_ {
  int fd;              // the member file, flock'ed for the call; -1: none
  char path[4200];     // its path: DIR/.lock.all or DIR/.lock.shard-K
} ct_sweep_lock;

// The plan hash of a sweep: ct_hash_text of its config printed unformatted.
void ct_sweep_plan_hash(const ct_sweep* sw, char out[CT_HASH_TEXT_SZ]);

// Take DIR/.lock (created with DIR when missing), waiting for its brief holders (at most
// 600 s); release with ct_sweep_unlock_dir. optional: a file system without flock gives CT_OK
// and *fd = -1 (no lock) instead of an error.
ct_status ct_sweep_lock_dir(const char* outdir, int optional, int* fd, char* err, int err_sz);
void ct_sweep_unlock_dir(int fd);

// Join outdir as a writer, a whole sweep (shard 0) or shard K of nshards, under the directory
// lock: refused (CT_ERR_IO, err naming the directory, the holder's pid, host and command, and
// why) when a live member is a whole sweep, or when this is a whole sweep and any member is
// live, or when a shard member runs another plan, another N, another program version or
// the same K. Stale member files are removed.
ct_status ct_sweep_lock_join(ct_sweep_lock* l, const ct_sweep* sw, const char* outdir, int shard,
                             int nshards, char* err, int err_sz);

// In a worker (x->parent its parent): die with the parent (Linux: PR_SET_PDEATHSIG), so that
// a sweep killed with SIGKILL leaves no worker behind that still writes into outdir and holds
// the lock it inherited; _exit(1) when the parent is already gone.
void ct_sweep_worker_orphan_guard(const ct_sweep_ctx* x);

// Leave outdir: the member file removed, its lock released (no-op when not joined).
void ct_sweep_lock_leave(ct_sweep_lock* l);

// A merge: the directory lock taken (kept in *dfd, -1 without flock) and refused like a
// join when a whole sweep or a shard of another plan is a live member.
ct_status ct_sweep_lock_merge(const ct_sweep* sw, const char* outdir, int* dfd, char* err,
                              int err_sz);

// ---------------------------------------------------------------- the workers (ct_sweep_worker.c)
#define CT_SWEEP_ANSWER_SZ 1024  // bytes of a worker's error message, NUL included

// A slot of the pool and its worker process, kept for many runs (ct_sweep_worker.c).
typedef struct ct_sweep_worker_ {
  pid_t pid;   // 0: no worker in the slot
  int fd;      // read end of its answer pipe; -1: none, or it failed
  int req;     // write end of its request pipe; -1: none
  int index;   // the run it has; -1: idle
} ct_sweep_worker;

// Send run i to the worker of slot s (of x->opts->jobs slots), started first when the slot
// has none or its worker died idle (a new worker takes oldmask, the caller's signal mask); 0
// with msg set when no worker takes it. SIGPIPE must be ignored meanwhile.
int ct_sweep_worker_send(ct_sweep_ctx* x, int i, ct_sweep_worker* slots, int s,
                         const sigset_t* oldmask, char* msg, size_t msg_sz);

// The answer of busy worker w when it has sent one: 1, *st its run's ct_status and msg its
// message (msg_sz >= CT_SWEEP_ANSWER_SZ); 0 when none yet, or when its answer pipe failed
// (the worker is then killed, and its end, seen by waitpid, fails the run).
int ct_sweep_worker_answer(ct_sweep_worker* w, int* st, char* msg, size_t msg_sz);

// Close the pipes of slot w, whose worker has been reaped, and free the slot.
void ct_sweep_worker_close(ct_sweep_worker* w);

// End the workers of the slots (none busy): end of file on their requests, then reaped.
void ct_sweep_workers_stop(ct_sweep_worker* slots, int jobs);

#endif
