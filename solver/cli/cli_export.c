// ct export: a walk run's motion as BVH (ct_export.h, docs/export.md).
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/export/ct_export.h"

static const ct_cli_opt opts[] = {
    {'o', "out", "FILE", "the BVH file (required)"},
    {0, "structure", "NAME", "trainee (default: the corrected motion) or coach"},
    {0, "skeleton", "NAME", "auto (default: a clip run in the clip's hierarchy, any other in\n"
                            "the walker's), walker (the walker's own pose, any run) or clip"},
    {0, "rate", "WHICH", "clip (default: a clip run at the clip's Frame Time) or run (the\n"
                         "run's frames, k / fps)"},
    {'q', "quiet", NULL, "no final message on stderr"},
};
#define NOPTS (int)(sizeof(opts) / sizeof(opts[0]))

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct export RUN_DIR -o FILE.bvh [--structure trainee|coach]\n"
          "                 [--skeleton auto|walker|clip] [--rate clip|run] [--quiet]\n"
          "\n"
          "Write the motion of the walk run in RUN_DIR (from `ct run`, or a sweep's runs/<id>/,\n"
          "run with \"output\": {\"trajectory\": true}) as BVH: frame k at k / fps, the run's\n"
          "frames, or for a clip run the run's frames resampled at the clip's own Frame Time.\n"
          "A run whose coach is a BVH clip (coach.source bvh) is written in the clip's\n"
          "own hierarchy (its joints, channel orders and units, its OFFSETs scaled as the\n"
          "caricature scaled the legs) through the inverse of the retargeting; any other run\n"
          "in the walker's skeleton (one joint per body, Y up, metres, the floor at Y = 0).\n"
          "The file is written under a temporary name and renamed once complete.\n"
          "Conventions and the round-trip errors measured: docs/export.md.\n"
          "\n"
          "options:\n");
  ct_cli_print_options(out, opts, NOPTS);
  fprintf(out,
          "\n"
          "exit status: 0 success, 1 error (run.json or trajectory.csv missing or bad, unknown\n"
          "structure, I/O; the message names the file; nothing is written), 2 usage error\n");
}

static int usage_error(const char* msg) { return ct_cli_usage_error("export", msg); }

int ct_cli_export(int argc, char** argv) {
  const char *run, *out, *structure, *skel, *rate;
  ct_export_def def = ct_default_export_def();
  int quiet, st;
  char err[CT_ERR_MSG_SZ];
  ct_export_info info;
  ct_cli_args a;
  ct_status s;
  int rc_args = ct_cli_parse("export", opts, NOPTS, 1, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  run = a.npos ? a.pos[0] : NULL;
  out = ct_cli_get(opts, NOPTS, &a, "out");
  structure = ct_cli_get(opts, NOPTS, &a, "structure");
  if (!structure) structure = "trainee";
  quiet = ct_cli_get(opts, NOPTS, &a, "quiet") != NULL;
  skel = ct_cli_get(opts, NOPTS, &a, "skeleton");
  rate = ct_cli_get(opts, NOPTS, &a, "rate");
  if (!run) return usage_error("no RUN_DIR given");
  if (!out || !out[0]) return usage_error("no output file (-o FILE.bvh)");
  if ((st = ct_export_structure_find(structure)) < 0) {
    fprintf(stderr, "ct export: %s not written: unknown structure '%s' (trainee or coach)\n",
            out, structure);
    return 1;
  }
  def.structure = (ct_export_structure)st;
  if (skel && (int)(def.skeleton = (ct_export_skeleton)ct_export_skeleton_find(skel)) < 0) {
    fprintf(stderr, "ct export: %s not written: unknown skeleton '%s' (auto, walker or clip)\n",
            out, skel);
    return 1;
  }
  if (rate && strcmp(rate, "clip") && strcmp(rate, "run")) {
    fprintf(stderr, "ct export: %s not written: unknown rate '%s' (clip or run)\n", out, rate);
    return 1;
  }
  def.run_rate = rate && !strcmp(rate, "run");
  s = ct_export_run_def(run, &def, out, &info, err, (int)sizeof(err));
  if (s != CT_OK) {
    fprintf(stderr, "ct export: %s\n", err);
    return 1;
  }
  if (!quiet)
    fprintf(stderr, "ct export: wrote %s (%s, %s's skeleton, %d frames at %g fps)\n", out,
            structure, info.clip ? "the clip" : "the walker", info.frames, info.fps);
  return 0;
}
