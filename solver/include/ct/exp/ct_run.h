// ct_run.h: one experiment run, from a run config (JSON) to a result file.
//
// A run config is a JSON object whose "experiment" key names the experiment ("walk", the
// walking case study, is the default; "selftest" is a trivial experiment used to test the
// sweep machinery). The run writes, atomically, OUTDIR/run.json holding:
//   {"project": ..., "version": ..., "experiment": ..., "config": {effective config, every
//    parameter with its default filled in}, "metrics": {...}, "diagnostics": {...}}
// and, when the config asks for it, OUTDIR/trajectory.csv.
#ifndef CT_RUN_H
#define CT_RUN_H

#include <cjson/cJSON.h>
#include "ct/base/ct_status.h"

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

#endif
