// ct_run.h: one experiment run, from a run config (JSON) to a result file.
//
// A run config is a JSON object whose "experiment" key names the experiment, looked up in the
// table of experiments below ("walk", the walking case study, is the default; "glass", the
// glass-holding arm; "selftest", a trivial experiment used to test the run and sweep
// machinery). The run writes, atomically, OUTDIR/run.json holding:
//   {"project": ..., "version": ..., "config_hash": ..., "model_hash": ..., "experiment": ...,
//    "config": {effective config, every parameter with its default filled in},
//    "metrics": {...}, "diagnostics": {...}}
// and, when the config asks for it, OUTDIR/trajectory.csv. run.json is the last file a run
// writes: a directory without a complete run.json holds no finished run. version,
// config_hash and model_hash are the run's provenance (ct_run_provenance below), which a
// sweep's resume compares (ct_sweep.h).
#ifndef CT_RUN_H
#define CT_RUN_H

#include <stddef.h>
#include <cjson/cJSON.h>
#include "ct/base/ct_cfg.h"
#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- running a config
typedef struct ct_run_opts_ {
  const char* source;   // config file name, for messages ("<sweep>" when generated)
  int quiet;            // 1: no progress output on stderr
} ct_run_opts;

// Default options.
ct_run_opts ct_default_run_opts(void);

// Validate the config without running (every key, type and range). err names the file and
// JSON path of the first problem.
ct_status ct_run_validate(const cJSON* config, const ct_run_opts* opts, char* err, int err_sz);

// Run the experiment and write OUTDIR/run.json (created with its parents if needed).
ct_status ct_run_experiment(const cJSON* config, const ct_run_opts* opts, const char* outdir,
                            char* err, int err_sz);

// ---------------------------------------------------------------- provenance
// What a result came from: the program, the effective config and the model.
typedef struct ct_run_provenance_ {
  char version[64];      // ct_version(): the program (its configured version string)
  char config_hash[32];  // ct_hash_text of the effective config (the run's "config", printed
                         // unformatted by cJSON: keys in the experiment's order)
  char model_hash[32];   // ct_hash_text of the model text the run uses (the MJCF of the
                         // walker or of the arm); of no bytes when the experiment has none
} ct_run_provenance;

// The provenance that running config would record, computed without running (the config is
// read and checked as by ct_run_validate). CT_ERR_ARG when the experiment cannot give its
// effective config without running (a registered experiment without the config callback).
ct_status ct_run_provenance_of(const cJSON* config, const ct_run_opts* opts,
                               ct_run_provenance* prov, char* err, int err_sz);

// The provenance recorded in a parsed run.json; 0 when a field is missing or not a string.
int ct_run_provenance_read(const cJSON* run, ct_run_provenance* prov);

// ---------------------------------------------------------------- the table of experiments
#define CT_RUN_MAX_EXPERIMENTS 16   // built-in and registered experiments
// characters a run's files add to its directory's name: "/trajectory.csv" and the longest
// temporary suffix of the shared writer (".tmp.<host>.<pid>.<n>", ct_io.h)
#define CT_RUN_FILE_RESERVE 160
#define CT_RUN_NAME_MAX 256         // bytes of a config's "name" (its free label), NUL included

// What an experiment run gives back (each object owned by the caller once set).
typedef struct ct_run_output_ {
  cJSON* config;       // the effective config, every parameter included (required)
  cJSON* metrics;      // the metrics object (required)
  cJSON* diagnostics;  // the diagnostics object, or NULL when the experiment has none
} ct_run_output;

// One experiment: its name and how its definition is read from a run config and run.
typedef struct ct_experiment_ {
  const char* name;   // the value of the config's "experiment" key
  size_t def_size;    // bytes of its definition struct (allocated zeroed by ct_run)
  // Set def (def_size bytes) to the defaults, then read the experiment's keys of the root
  // object strictly (ct_cfg.h: the "experiment" key is read already, ct_cfg_finish is called
  // after). Returns 1 when c has not failed.
  int (*read)(ct_cfg* c, ct_cfg_obj* root, void* def);
  // Run def (files other than run.json, e.g. trajectory.csv, go to outdir; progress on
  // stderr unless quiet) and fill out. On failure err says why; what was set in out is
  // deleted by the caller.
  ct_status (*run)(const void* def, const char* outdir, int quiet, ct_run_output* out,
                   char* err, int err_sz);
  // The effective config of def, the object run gives in out->config (caller deletes), NULL
  // when out of memory. NULL callback: the provenance cannot be known without running, so a
  // sweep never keeps such a run on resume.
  cJSON* (*config)(const void* def);
  // The model text def runs on into *text (malloc'd, NUL-terminated, caller frees) and *len.
  // NULL callback: the experiment has no model (its model_hash is that of no bytes).
  ct_status (*model)(const void* def, char** text, size_t* len, char* err, int err_sz);
} ct_experiment;

// The experiments in table order, the built-in ones first ("walk", the default, then
// "selftest", "glass"), then the registered ones; *n receives their number.
const ct_experiment* const* ct_run_experiments(int* n);

// The experiment called name, NULL when there is none.
const ct_experiment* ct_run_find_experiment(const char* name);

// Add an experiment after those of the table (e points to storage that outlives its use; not
// thread-safe: register before running). CT_ERR_ARG when e lacks a name, read or run or its
// name is taken, CT_ERR_SIZE when the table already holds CT_RUN_MAX_EXPERIMENTS.
ct_status ct_run_register_experiment(const ct_experiment* e);

#endif
