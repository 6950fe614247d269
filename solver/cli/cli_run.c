// ct run: one experiment run from a JSON run config into an output directory.
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/exp/ct_run.h"
#include "ct/base/ct_json.h"

static const ct_cli_opt opts[] = {
    {'o', "out", "DIR", "output directory (required)"},
    {'q', "quiet", NULL, "no progress or final message on stderr"},
};
#define NOPTS (int)(sizeof(opts) / sizeof(opts[0]))

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct run CONFIG -o DIR [--quiet]\n"
          "\n"
          "Run one experiment from the JSON run config CONFIG and write DIR/run.json (created\n"
          "with its parents; written atomically): the project, version, experiment, the\n"
          "effective config (every parameter, defaults filled in), metrics and diagnostics.\n"
          "The config is checked in full first (unknown keys, types, ranges): on any problem\n"
          "nothing is written. A sweep config (with \"base\" and \"sweep\") is run by\n"
          "`ct sweep`. Formats: docs/experiments.md.\n"
          "\n"
          "options:\n");
  ct_cli_print_options(out, opts, NOPTS);
  fprintf(out,
          "\n"
          "exit status: 0 success, 1 error (config, run or I/O; the message names the file\n"
          "and the JSON path), 2 usage error\n");
}

// a sweep config given to ct run: 1 (with the hint printed)
static int is_sweep_config(const char* path, const cJSON* config) {
  if (!cJSON_IsObject(config) || !cJSON_GetObjectItemCaseSensitive(config, "sweep") ||
      !cJSON_GetObjectItemCaseSensitive(config, "base"))
    return 0;
  fprintf(stderr,
          "ct run: %s is a sweep config (it has \"base\" and \"sweep\"): run it with\n"
          "  ct sweep %s -o DIR\n"
          "(or run one of its runs: its \"base\" with the swept values set, as a run config)\n",
          path, path);
  return 1;
}

int ct_cli_run(int argc, char** argv) {
  const char* config_path;
  const char* outdir;
  char err[CT_ERR_MSG_SZ];
  cJSON* config;
  ct_run_opts opts_run = ct_default_run_opts();
  ct_cli_args a;
  ct_status st;

  int rc_args = ct_cli_parse("run", opts, NOPTS, 1, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  config_path = a.npos ? a.pos[0] : NULL;
  outdir = ct_cli_get(opts, NOPTS, &a, "out");
  if (!config_path) return ct_cli_usage_error("run", "no CONFIG given");
  if (!outdir || !outdir[0]) return ct_cli_usage_error("run", "no output directory (-o DIR)");

  // read, check everything, then run
  config = ct_json_load_config(config_path, NULL, err, (int)sizeof(err));
  if (!config) {
    fprintf(stderr, "ct run: %s\n", err);
    return 1;
  }
  if (is_sweep_config(config_path, config)) {
    cJSON_Delete(config);
    return 1;
  }
  opts_run.source = config_path;
  opts_run.quiet = ct_cli_get(opts, NOPTS, &a, "quiet") != NULL;
  st = ct_run_validate(config, &opts_run, err, (int)sizeof(err));
  if (st == CT_OK) st = ct_run_experiment(config, &opts_run, outdir, err, (int)sizeof(err));
  cJSON_Delete(config);
  if (st != CT_OK) {
    fprintf(stderr, "ct run: %s\n", err);
    return 1;
  }
  if (!opts_run.quiet) fprintf(stderr, "ct run: wrote %s/run.json\n", outdir);
  return 0;
}
