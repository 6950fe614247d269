// ct correct: a user's clip corrected with the documented clip default (experiments/clip.json,
// read here: its settings are not copied into C), written back in the clip's own skeleton at
// its own rate, with the run beside it and a before -> after summary on the clip's rig
// (docs/export.md, "The rig check"; README, "Your own clip").
#define _XOPEN_SOURCE 700
#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/base/ct_json.h"
#include "ct/exp/ct_run.h"
#include "ct/exp/ct_walkrig.h"
#include "ct/export/ct_export.h"
#include "ct/motion/ct_bvh.h"


static const ct_cli_opt opts[] = {
    {'o', "out", "FILE", "the corrected clip, BVH (required)"},
    {'d', "dir", "DIR", "the run's directory (default FILE.run)"},
    {0, "config", "FILE", "the run config whose settings are used (default the documented\n"
                          "clip default, experiments/clip.json); its coach.bvh is replaced"},
    {'q', "quiet", NULL, "no summary on stdout, no progress on stderr"},
};
#define NOPTS (int)(sizeof(opts) / sizeof(opts[0]))

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct correct CLIP.bvh -o OUT.bvh [-d DIR] [--config FILE] [--quiet]\n"
          "\n"
          "Correct a BVH clip with the documented clip default (experiments/clip.json): the\n"
          "clip drives the walker, the correction holds its feet, and the corrected motion is\n"
          "written to OUT.bvh in the clip's own skeleton (its joints, channels, units) at the\n"
          "clip's own Frame Time. The run (run.json, trajectory.csv) goes to DIR. Prints the\n"
          "clip as it came -> corrected, measured on the clip's own foot joints (the rig\n"
          "check: skate in mm/s and mm per frame at the clip's rate, float, penetration, the\n"
          "joint change). docs/export.md.\n"
          "\n"
          "options:\n");
  ct_cli_print_options(out, opts, NOPTS);
  fprintf(out,
          "\n"
          "exit status: 0 success, 1 error (not a BVH, no humanoid skeleton, OUT or DIR not\n"
          "writable, a failed run; nothing is written), 2 usage error\n");
}

// remove a flat directory (a run's files) and the directory
static void remove_dir(const char* dir) {
  DIR* d = opendir(dir);
  struct dirent* e;
  char p[PATH_MAX + 256];
  if (!d) return;
  while ((e = readdir(d)) != NULL) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    snprintf(p, sizeof(p), "%s/%s", dir, e->d_name);
    remove(p);
  }
  closedir(d);
  rmdir(dir);
}

// the directory part of path is writable (".": the working directory)
static int dir_writable(const char* path) {
  char d[PATH_MAX];
  const char* slash = strrchr(path, '/');
  if (!slash) return access(".", W_OK) == 0;
  if ((size_t)(slash - path) >= sizeof(d)) return 0;
  memcpy(d, path, (size_t)(slash - path));
  d[slash - path] = 0;
  return access(d[0] ? d : "/", W_OK) == 0;
}

// the run config: the clip default's settings with coach.bvh the user's clip (absolute)
static cJSON* make_config(const char* cfg_path, const char* clip_abs, char* err, int err_sz) {
  cJSON* c = ct_json_load_config(cfg_path, NULL, err, err_sz);
  cJSON *coach, *out;
  if (!c) return NULL;
  coach = cJSON_GetObjectItemCaseSensitive(c, "coach");
  if (!cJSON_IsObject(coach)) coach = cJSON_AddObjectToObject(c, "coach");
  cJSON_DeleteItemFromObjectCaseSensitive(coach, "source");
  cJSON_DeleteItemFromObjectCaseSensitive(coach, "bvh");
  cJSON_AddStringToObject(coach, "source", "bvh");
  cJSON_AddStringToObject(coach, "bvh", clip_abs);
  out = cJSON_GetObjectItemCaseSensitive(c, "output");
  if (!cJSON_IsObject(out)) out = cJSON_AddObjectToObject(c, "output");
  cJSON_DeleteItemFromObjectCaseSensitive(out, "trajectory");
  cJSON_AddBoolToObject(out, "trajectory", 1);
  return c;
}

// one row of the summary: the clip as it came -> corrected, from run.json's rig_* entries
static void row(const cJSON* mt, const char* label, const char* before, const char* after) {
  const cJSON* b = before ? cJSON_GetObjectItemCaseSensitive(mt, before) : NULL;
  const cJSON* a = cJSON_GetObjectItemCaseSensitive(mt, after);
  char bs[32] = "0";
  if (b) snprintf(bs, sizeof(bs), "%.6g", b->valuedouble);
  printf("  %-44s %12s -> %.6g\n", label, bs, a ? a->valuedouble : 0.0);
}

// the before -> after summary, read back from DIR/run.json
static int summary(const char* clip, const char* out, const char* dir) {
  char path[PATH_MAX + 16], err[CT_ERR_MSG_SZ], lab[64];
  cJSON* run;
  const cJSON *mt, *w, *fps;
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (!(run = ct_json_load(path, NULL, err, (int)sizeof(err)))) {
    fprintf(stderr, "ct correct: %s\n", err);
    return 1;
  }
  mt = cJSON_GetObjectItemCaseSensitive(run, "metrics");
  fps = cJSON_GetObjectItemCaseSensitive(mt, "rig_fps");
  printf("ct correct: %s -> %s (the clip's skeleton, %g fps); the run: %s\n", clip, out,
         cJSON_IsNumber(fps) ? fps->valuedouble : 0.0, dir);
  printf("on your rig (the clip's ankle and toe joints)  %12s    %s\n", "as it came", "corrected");
  row(mt, "skate while down, mm/s", "rig_coach_skate_mm_s", "rig_skate_mm_s");
  snprintf(lab, sizeof(lab), "skate while down, mm per frame at %g fps",
           cJSON_IsNumber(fps) ? fps->valuedouble : 0.0);
  row(mt, lab, "rig_coach_skate_mm_frame", "rig_skate_mm_frame");
  row(mt, "float while down, mm", "rig_coach_float_mean_mm", "rig_float_mean_mm");
  row(mt, "penetration below standing height, mm", "rig_coach_penetration_max_mm",
      "rig_penetration_max_mm");
  row(mt, "joint change, RMS deg", NULL, "rig_joint_change_deg");
  w = cJSON_GetObjectItemCaseSensitive(
      cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(run, "diagnostics"),
                                       "rig"),
      "warnings");
  cJSON_ArrayForEach(fps, w) if (cJSON_IsString(fps)) printf("warning: %s\n", fps->valuestring);
  cJSON_Delete(run);
  return 0;
}

// the run into tmp, its trainee exported to out (atomically), tmp moved to dir
static int correct(const char* clip_abs, const char* cfg_path, const char* out, const char* dir,
                   int quiet) {
  char tmp[PATH_MAX + 32], old[PATH_MAX + 32], err[CT_ERR_MSG_SZ];
  ct_run_opts ro = ct_default_run_opts();
  cJSON* cfg = make_config(cfg_path, clip_abs, err, (int)sizeof(err));
  ct_status s;
  if (!cfg) {
    fprintf(stderr, "ct correct: %s\n", err);
    return 1;
  }
  snprintf(tmp, sizeof(tmp), "%s.tmp.%ld", dir, (long)getpid());
  snprintf(old, sizeof(old), "%s.old.%ld", dir, (long)getpid());
  ro.source = cfg_path;
  ro.quiet = quiet;
  s = ct_run_validate(cfg, &ro, err, (int)sizeof(err));
  if (s == CT_OK) s = ct_run_experiment(cfg, &ro, tmp, err, (int)sizeof(err));
  cJSON_Delete(cfg);
  if (s == CT_OK) s = ct_export_run(tmp, CT_EXPORT_TRAINEE, out, NULL, err, (int)sizeof(err));
  if (s != CT_OK) {
    fprintf(stderr, "ct correct: %s: not corrected: %s\n", clip_abs, err);
    remove_dir(tmp);
    return 1;
  }
  // a previous run in dir is replaced whole
  if (access(dir, F_OK) == 0 && rename(dir, old) != 0) {
    fprintf(stderr, "ct correct: %s: cannot replace it (wrote %s; the run is in %s)\n", dir,
            out, tmp);
    return 1;
  }
  if (rename(tmp, dir) != 0) {
    fprintf(stderr, "ct correct: %s: cannot write it (wrote %s; the run is in %s)\n", dir, out,
            tmp);
    return 1;
  }
  remove_dir(old);
  return quiet ? 0 : summary(clip_abs, out, dir);
}

int ct_cli_correct(int argc, char** argv) {
  const char *clip, *out, *dir, *cfg;
  char dir_buf[PATH_MAX], clip_abs[PATH_MAX], err[CT_ERR_MSG_SZ];
  ct_bvh* b;
  ct_cli_args a;
  ct_status s;
  int quiet;
  int rc_args = ct_cli_parse("correct", opts, NOPTS, 1, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  clip = a.npos ? a.pos[0] : NULL;
  out = ct_cli_get(opts, NOPTS, &a, "out");
  dir = ct_cli_get(opts, NOPTS, &a, "dir");
  cfg = ct_cli_get(opts, NOPTS, &a, "config");
  quiet = ct_cli_get(opts, NOPTS, &a, "quiet") != NULL;
  if (!clip) return ct_cli_usage_error("correct", "no CLIP.bvh given");
  if (!out || !out[0]) return ct_cli_usage_error("correct", "no output file (-o OUT.bvh)");
  if (!dir || !dir[0]) {
    if (snprintf(dir_buf, sizeof(dir_buf), "%s.run", out) >= (int)sizeof(dir_buf))
      return ct_cli_usage_error("correct", "output file name too long");
    dir = dir_buf;
  }
  if (!cfg) cfg = ct_rig_clip_default_path();
  // the clip first: a file that is not a BVH is named before anything runs
  if (!(b = (ct_bvh*)calloc(1, sizeof(*b)))) return 1;
  s = ct_bvh_load(b, clip, err, (int)sizeof(err));
  ct_bvh_free(b);
  free(b);
  if (s != CT_OK) {
    fprintf(stderr, "ct correct: not a BVH clip: %s\n", err);
    return 1;
  }
  if (!realpath(clip, clip_abs)) {
    fprintf(stderr, "ct correct: %s: cannot resolve the path\n", clip);
    return 1;
  }
  if (!dir_writable(out) || !dir_writable(dir) || (access(out, F_OK) == 0 && access(out, W_OK))) {
    fprintf(stderr, "ct correct: %s or %s: not writable (nothing written)\n", out, dir);
    return 1;
  }
  return correct(clip_abs, cfg, out, dir, quiet);
}
