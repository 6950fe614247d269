// ct run: one experiment run from a JSON run config into an output directory.
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "ct/exp/ct_run.h"
#include "ct/base/ct_json.h"

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct run CONFIG -o DIR [--quiet]\n"
          "\n"
          "Run one experiment from the JSON run config CONFIG and write DIR/run.json (created\n"
          "with its parents; written atomically): the project, version, experiment, the\n"
          "effective config (every parameter, defaults filled in), metrics and diagnostics.\n"
          "The config is checked in full first (unknown keys, types, ranges): on any problem\n"
          "nothing is written. Formats: docs/experiments.md.\n"
          "\n"
          "options:\n"
          "  -o, --out DIR   output directory (required)\n"
          "  -q, --quiet     no progress or final message on stderr\n"
          "  -h, --help      this help\n"
          "\n"
          "exit status: 0 success, 1 error (config, run or I/O; the message names the file\n"
          "and the JSON path), 2 usage error\n");
}

// print a usage error (msg may be NULL when already printed); returns 2
static int usage_error(const char* msg) {
  if (msg) fprintf(stderr, "ct run: %s\n", msg);
  fprintf(stderr, "(ct run --help for the options)\n");
  return 2;
}

int ct_cli_run(int argc, char** argv) {
  const char* config_path = NULL;
  const char* outdir = NULL;
  int quiet = 0;
  char err[1024];
  cJSON* config;
  ct_run_opts opts = ct_default_run_opts();
  ct_status st;

  // arguments
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(a, "-o") || !strcmp(a, "--out")) {
      if (i + 1 >= argc) return usage_error("-o needs a directory");
      outdir = argv[++i];
    } else if (!strncmp(a, "--out=", 6)) {
      outdir = a + 6;
    } else if (!strncmp(a, "-o", 2) && a[2]) {
      outdir = a + 2;
    } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      quiet = 1;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "ct run: unknown option '%s'\n", a);
      return usage_error(NULL);
    } else if (config_path) {
      fprintf(stderr, "ct run: more than one config ('%s', '%s')\n", config_path, a);
      return usage_error(NULL);
    } else {
      config_path = a;
    }
  }
  if (!config_path) return usage_error("no CONFIG given");
  if (!outdir || !outdir[0]) return usage_error("no output directory (-o DIR)");

  // read, check everything, then run
  config = ct_json_load(config_path, NULL, err, (int)sizeof(err));
  if (!config) {
    fprintf(stderr, "ct run: %s\n", err);
    return 1;
  }
  opts.source = config_path;
  opts.quiet = quiet;
  st = ct_run_validate(config, &opts, err, (int)sizeof(err));
  if (st == CT_OK) st = ct_run_experiment(config, &opts, outdir, err, (int)sizeof(err));
  cJSON_Delete(config);
  if (st != CT_OK) {
    fprintf(stderr, "ct run: %s\n", err);
    return 1;
  }
  if (!quiet) fprintf(stderr, "ct run: wrote %s/run.json\n", outdir);
  return 0;
}
