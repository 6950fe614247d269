// ct_sweep.h: parameter sweeps, the Cartesian product of lists of values over a base run
// config (ct_run.h), run on worker processes with resume. Format and output layout:
// docs/experiments.md.
//
// A sweep config is a JSON object
//   {"name": "speeds", "description": "...", "base": {run config},
//    "sweep": {"coach.speed": [0.5, 1.0], "correction.mode": ["none", "dissymmetric"]}}
// Each sweep key is a dotted path into the base config (intermediate objects are created as
// needed), its value a non-empty list. Run i of the product takes, for the first key, the
// value that changes slowest (first key outermost, last key fastest). Run ids read
// "0007-speed=1.4-mode=none": the index zero-padded to at least 4 digits, then short key
// name = value for every sweep key, sanitised for file names.
//
//   ct_sweep sw;
//   if (ct_sweep_load(&sw, "exp.json", err, sizeof err) != CT_OK) ...
//   if (ct_sweep_validate(&sw, err, sizeof err) != CT_OK) ...   // every run, before any runs
//   ct_sweep_exec_opts o = ct_default_sweep_exec_opts(); o.jobs = 2;
//   ct_sweep_stats stats;
//   ct_sweep_execute(&sw, &o, "out/", &stats, err, sizeof err);
//   ct_sweep_free(&sw);
//
// Four files: the plan (ct_sweep.c: the config, the product, run ids, validation), the
// worker pool (ct_sweep_pool.c: fork, signals, progress, ct_sweep_execute), the result
// files (ct_sweep_results.c: runs finished on disk, metrics.json, summary.csv, merge) and the
// locks of the output directory (ct_sweep_lock.c).
#ifndef CT_SWEEP_H
#define CT_SWEEP_H

#include <cjson/cJSON.h>
#include "ct/base/ct_json.h"    // ct_json_load: sweep configs and run.json are read with it
#include "ct/base/ct_opt.h"
#include "ct/base/ct_status.h"

// The keys of a sweep config (ct_opt.h; read by ct_sweep_load, every one its own kind).
extern const ct_opt ct_sweep_options[];
extern const int ct_sweep_noptions;

// ---------------------------------------------------------------- the plan (ct_sweep.c)
#define CT_SWEEP_MAX_KEYS 16        // sweep keys per config
#define CT_SWEEP_MAX_RUNS 100000    // runs per sweep (size of the product)
#define CT_SWEEP_ID_SZ 256          // bytes of a run id, NUL included

typedef struct ct_sweep_ {
  char source[256];                         // file name used in messages
  char name[128];                           // "name" of the config (default: file stem)
  cJSON* json;                              // the whole sweep config (owned)
  char* text;                               // its raw text when loaded from a file (owned), or NULL
  const cJSON* base;                        // $.base inside json (NULL: empty base)
  int nkeys;                                // number of sweep keys
  const char* key[CT_SWEEP_MAX_KEYS];       // dotted paths, in config order (inside json)
  const cJSON* list[CT_SWEEP_MAX_KEYS];     // their lists of values (inside json)
  int nvalues[CT_SWEEP_MAX_KEYS];           // list lengths (>= 1)
  char label[CT_SWEEP_MAX_KEYS][64];        // short key names used in run ids
  int nruns;                                // size of the product (>= 1)
  int id_digits;                            // digits of the zero-padded index (>= 4)
} ct_sweep;

// Read a sweep config from a file (syntax and structure checked; runs not validated yet).
ct_status ct_sweep_load(ct_sweep* sw, const char* path, char* err, int err_sz);

// Same from parsed JSON (copied; source names it in messages).
ct_status ct_sweep_parse(ct_sweep* sw, const cJSON* json, const char* source, char* err,
                         int err_sz);

// Release what load/parse allocated (safe on a zeroed or failed sweep).
void ct_sweep_free(ct_sweep* sw);

// Index of the value of key k in run i (0 <= i < nruns, 0 <= k < nkeys).
int ct_sweep_value_index(const ct_sweep* sw, int i, int k);

// Id of run i into id (id_sz bytes, CT_SWEEP_ID_SZ is enough).
void ct_sweep_run_id(const ct_sweep* sw, int i, char* id, int id_sz);

// Full config of run i: a copy of base with every sweep key set (caller frees), NULL when
// out of memory.
cJSON* ct_sweep_run_config(const ct_sweep* sw, int i);

// {"key": value, ...} of run i, in sweep key order (caller frees).
cJSON* ct_sweep_run_params(const ct_sweep* sw, int i);

// Validate every run config with ct_run_validate. The first problem is reported against the
// sweep file: "exp.json: $.sweep.coach.speed[2]: ..." for a value of a list,
// "exp.json: $.base.x: ..." for the base.
ct_status ct_sweep_validate(const ct_sweep* sw, char* err, int err_sz);

// The same in a child process, so that a defect that crashes the check (a signal) is an
// error naming the run whose config was being checked, not the end of the sweep's process.
ct_status ct_sweep_validate_isolated(const ct_sweep* sw, char* err, int err_sz);

// ---------------------------------------------------------------- execution (ct_sweep_pool.c)
typedef enum ct_sweep_event_kind_ {
  CT_SWEEP_EV_BEGIN = 0,  // finished runs found, about to start the others
  CT_SWEEP_EV_START,      // a run was started on a worker
  CT_SWEEP_EV_DONE,       // a run finished and wrote its run.json
  CT_SWEEP_EV_FAIL,       // a run failed (error says why)
  CT_SWEEP_EV_TICK,       // nothing happened for a while (refresh an estimate)
  CT_SWEEP_EV_STOP        // a signal arrived: the running runs are being stopped
} ct_sweep_event_kind;

// Why a result found on disk is not kept on resume: the provenance in its run.json
// (ct_run_provenance) differs from what this sweep would record.
typedef enum ct_sweep_stale_ {
  CT_SWEEP_STALE_VERSION = 0,  // another program version (or a run.json without provenance)
  CT_SWEEP_STALE_CONFIG,       // another config: request.json or config_hash differs
  CT_SWEEP_STALE_MODEL,        // another model: model_hash differs
  CT_SWEEP_NSTALE
} ct_sweep_stale;

// What a resume does with stale results.
typedef enum ct_sweep_resume_ {
  CT_SWEEP_RESUME_RERUN = 0,   // rerun them (the default: the directory ends up holding only
                               // results of this program, config and model)
  CT_SWEEP_RESUME_STRICT       // refuse to run anything while there are any (CT_ERR_CONFIG,
                               // naming them): nothing is overwritten by surprise
} ct_sweep_resume;

typedef struct ct_sweep_event_ {
  ct_sweep_event_kind kind;
  int index;             // run index (START, DONE, FAIL), else -1
  const char* id;        // run id (START, DONE, FAIL), else NULL
  const char* error;     // FAIL: the run's error message, else NULL
  int nruns;             // runs in the sweep
  int nfinished;         // runs finished so far, skipped ones included
  int nskipped;          // runs found finished by an earlier sweep
  int nstale;            // runs found finished but stale (ct_sweep_stale), to be rerun
  int nfailed;           // failed runs so far
  int nrunning;          // runs on workers now
  double elapsed_s;      // wall time since the start of ct_sweep_execute (s)
  double eta_s;          // estimated remaining wall time (s), -1 while unknown
} ct_sweep_event;

typedef void (*ct_sweep_progress_fn)(const ct_sweep_event* ev, void* user);

typedef struct ct_sweep_exec_opts_ {
  int jobs;                       // worker processes (>= 1); default: online cores
  int handle_signals;             // 1: SIGINT/SIGTERM stop the sweep cleanly (forwarded to
                                  // the workers); default 1
  double tick_s;                  // period of TICK events (s); default 0.5
  ct_sweep_progress_fn progress;  // called in the parent on every event; default NULL
  void* user;                     // passed to progress
  int shard;                      // 1..nshards: run only shard K of N (ct_sweep_in_shard),
                                  // and write the results only when every run of the whole
                                  // sweep is finished in outdir; 0: the whole sweep (default)
  int nshards;                    // N, the number of shards (>= 1) when shard > 0; default 1
  ct_sweep_resume resume;         // stale results on resume; default CT_SWEEP_RESUME_RERUN
  int lock;                       // 1: lock outdir against other writers (ct_sweep_execute);
                                  // 0: no lock (a file system without flock); default 1
} ct_sweep_exec_opts;

// Default options.
ct_sweep_exec_opts ct_default_sweep_exec_opts(void);

typedef struct ct_sweep_stats_ {
  int nruns;        // runs of this call: the whole sweep, or the runs of the shard
  int ndone;        // runs executed successfully by this call
  int nskipped;     // runs skipped, finished by an earlier sweep with the same config
  int nstale[CT_SWEEP_NSTALE];  // runs found finished but stale, by why (rerun, or refused
                                // under CT_SWEEP_RESUME_STRICT)
  int nfailed;      // runs that failed
  int interrupted;  // signal number that stopped the sweep, 0 when it ran to the end
  int nremaining;   // runs of the whole sweep not finished in outdir at the end (failed, not
                    // run, or runs of other shards still missing)
  int wrote_results;  // 1: metrics.json and summary.csv were written
  double wall_s;    // wall time (s)
} ct_sweep_stats;

// Is run i in shard k of n (1 <= k <= n)? Runs are dealt round-robin: i % n == k - 1, so the
// shards are disjoint, cover the sweep and differ in size by one run at most.
int ct_sweep_in_shard(int i, int k, int n);

// Run every run not already finished into outdir/runs/<id>/ (request.json, then run.json)
// on opts->jobs forked workers, then write outdir/metrics.json, outdir/summary.csv and
// outdir/sweep.json atomically. A failed run is counted in stats and does not stop the
// others (metrics.json holds its error). When interrupted, the workers get the signal, their
// temporary files are removed, metrics.json and summary.csv are not written and the call
// returns CT_OK with stats->interrupted set. Errors of the sweep itself (directories, output
// files, fork) return a status with a message. The sweep should have been validated.
//
// With opts->shard = K > 0 only the runs of shard K of opts->nshards are run (the others are
// left alone, so shards of one sweep may share outdir, even from several machines); at the
// end every run of the whole sweep is checked (as for resume) and metrics.json and
// summary.csv are written only when all are finished, so the last shard to finish completes
// the sweep (stats->wrote_results, stats->nremaining say which happened). Shards writing at
// the same moment write the same bytes, each through its own temporary file
// (ct_write_atomic_shared).
//
// Locks (opts->lock): the call joins outdir as a writer first (the member file
// outdir/.lock.all, or .lock.shard-K, flock'ed until it returns, under the brief directory
// lock outdir/.lock). It is refused with CT_ERR_IO and a message naming the directory and the
// holder (pid, host, command) when another live writer would write the same files: any
// other writer for a whole sweep; for shard K of N, a whole sweep, shard K itself, or a
// shard of another plan (sweep config), another N or another program version. Shards of one
// sweep run side by side.
//
// Resume: a run is kept only when its run.json is complete and records this program's
// version and the config_hash and model_hash this sweep's config of the run gives
// (ct_run_provenance_of), and its request.json equals that config; runs found stale are
// counted in stats->nstale and rerun, or, with CT_SWEEP_RESUME_STRICT, the call runs nothing
// and returns CT_ERR_CONFIG naming them.
ct_status ct_sweep_execute(const ct_sweep* sw, const ct_sweep_exec_opts* opts,
                           const char* outdir, ct_sweep_stats* stats, char* err, int err_sz);

// Run nothing: check that every run of the sweep is finished in outdir (as for resume: a
// complete run.json whose provenance matches), then write outdir/metrics.json
// and outdir/summary.csv, the same bytes ct_sweep_execute writes. *nmissing (when not NULL)
// receives the number of runs not finished, and the indices of the first missing_sz of them
// go to missing (when not NULL). Runs missing: nothing is written, CT_ERR_IO with a message
// giving their count and first ids ("out: 4 of 12 runs not finished: 0002-..., ...").
// Holds the directory lock while it reads and writes (merges wait for each other), and is
// refused like ct_sweep_execute when a whole sweep or a shard of another plan is running in
// outdir; on a file system without flock it merges without the lock.
ct_status ct_sweep_merge(const ct_sweep* sw, const char* outdir, int* missing, int missing_sz,
                         int* nmissing, char* err, int err_sz);

#endif
