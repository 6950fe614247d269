#define _POSIX_C_SOURCE 200809L
#include "ct/exp/ct_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ct/base/ct_cfg.h"
#include "ct/glass/ct_glass.h"
#include "ct/base/ct_io.h"
#include "ct/base/ct_version.h"
#include "ct/exp/ct_walkexp.h"

ct_run_opts ct_default_run_opts(void) {
  ct_run_opts o;
  o.source = "<config>";
  o.quiet = 0;
  return o;
}

// ---------------------------------------------------------------- selftest experiment
// metrics.value = a * b + c; sleep_s > 0 sleeps (to test interrupted sweeps)
typedef struct {
  double a, b, c, sleep_s;
} selftest_def;

static int selftest_read(ct_cfg* c, ct_cfg_obj* root, selftest_def* def) {
  def->a = 1;
  def->b = 1;
  def->c = 0;
  def->sleep_s = 0;
  ct_cfg_number(c, root, "a", &def->a, -1e9, 1e9);
  ct_cfg_number(c, root, "b", &def->b, -1e9, 1e9);
  ct_cfg_number(c, root, "c", &def->c, -1e9, 1e9);
  ct_cfg_number(c, root, "sleep_s", &def->sleep_s, 0, 60);
  return !c->failed;
}

static cJSON* selftest_config(const selftest_def* def) {
  cJSON* cfg = cJSON_CreateObject();
  cJSON_AddStringToObject(cfg, "experiment", "selftest");
  cJSON_AddNumberToObject(cfg, "a", def->a);
  cJSON_AddNumberToObject(cfg, "b", def->b);
  cJSON_AddNumberToObject(cfg, "c", def->c);
  cJSON_AddNumberToObject(cfg, "sleep_s", def->sleep_s);
  return cfg;
}

// ---------------------------------------------------------------- dispatch
static const char* const experiments[] = {"walk", "selftest", "glass", NULL};
enum { EXP_WALK = 0, EXP_SELFTEST = 1, EXP_GLASS = 2 };

// read and check the whole config; fills def for the selftest
static ct_status read_config(const cJSON* config, const ct_run_opts* opts, int* kind,
                             selftest_def* st, ct_walkexp_def* wd, ct_glass_def* gd, char* err,
                             int err_sz) {
  ct_cfg c;
  ct_cfg_obj root;
  ct_cfg_begin(&c, opts->source, err, err_sz);
  if (!ct_cfg_root(&c, config, &root)) return CT_ERR_CONFIG;
  *kind = EXP_WALK;
  ct_cfg_choice(&c, &root, "experiment", experiments, kind);
  if (c.failed) return CT_ERR_CONFIG;
  if (*kind == EXP_SELFTEST) {
    selftest_read(&c, &root, st);
  } else if (*kind == EXP_GLASS) {
    *gd = ct_default_glass_def();
    ct_glass_read(&c, &root, gd);
  } else {
    *wd = ct_default_walkexp_def();
    ct_walkexp_read(&c, &root, wd);
  }
  ct_cfg_finish(&c, &root);
  return c.failed ? CT_ERR_CONFIG : CT_OK;
}

ct_status ct_run_validate(const cJSON* config, const ct_run_opts* opts, char* err, int err_sz) {
  int kind;
  selftest_def st;
  ct_walkexp_def wd;
  ct_glass_def gd;
  ct_run_opts o = opts ? *opts : ct_default_run_opts();
  return read_config(config, &o, &kind, &st, &wd, &gd, err, err_sz);
}

// write {"project","version","experiment","config","metrics"} to outdir/run.json
static ct_status write_result(const char* outdir, const char* experiment, cJSON* eff_config,
                              cJSON* metrics, cJSON* diagnostics, char* err, int err_sz) {
  char path[4096];
  ct_status st;
  char* text;
  cJSON* out = cJSON_CreateObject();
  cJSON_AddStringToObject(out, "project", "coach-trainee");
  cJSON_AddStringToObject(out, "version", CT_VERSION_STRING);
  cJSON_AddStringToObject(out, "experiment", experiment);
  cJSON_AddItemToObject(out, "config", eff_config);
  cJSON_AddItemToObject(out, "metrics", metrics);
  if (diagnostics) cJSON_AddItemToObject(out, "diagnostics", diagnostics);
  text = cJSON_Print(out);
  cJSON_Delete(out);
  if (!text) {
    snprintf(err, (size_t)err_sz, "%s: cannot format the result", outdir);
    return CT_ERR_NOMEM;
  }
  if ((st = ct_mkdir_p(outdir, err, err_sz)) == CT_OK) {
    snprintf(path, sizeof(path), "%s/run.json", outdir);
    st = ct_write_atomic(path, text, strlen(text), err, err_sz);
  }
  cJSON_free(text);
  return st;
}

ct_status ct_run_experiment(const cJSON* config, const ct_run_opts* opts, const char* outdir,
                            char* err, int err_sz) {
  int kind;
  selftest_def st;
  ct_walkexp_def wd;
  ct_glass_def gd;
  ct_status s;
  cJSON *metrics = NULL, *diag = NULL;
  ct_run_opts o = opts ? *opts : ct_default_run_opts();
  if ((s = read_config(config, &o, &kind, &st, &wd, &gd, err, err_sz)) != CT_OK) return s;
  if (kind == EXP_GLASS) {
    ct_glass_result gr;
    if ((s = ct_glass_run(&gd, &gr, err, err_sz)) != CT_OK) return s;
    return write_result(outdir, "glass", ct_glass_config_json(&gd), ct_glass_metrics_json(&gr),
                        NULL, err, err_sz);
  }
  if (kind == EXP_SELFTEST) {
    cJSON* st_metrics = cJSON_CreateObject();
    if (st.sleep_s > 0) {
      struct timespec ts;
      ts.tv_sec = (time_t)st.sleep_s;
      ts.tv_nsec = (long)((st.sleep_s - (double)ts.tv_sec) * 1e9);
      nanosleep(&ts, NULL);
    }
    cJSON_AddNumberToObject(st_metrics, "value", st.a * st.b + st.c);
    return write_result(outdir, "selftest", selftest_config(&st), st_metrics, NULL, err, err_sz);
  }
  if ((s = ct_walkexp_run(&wd, outdir, o.quiet, NULL, NULL, &metrics, &diag, err, err_sz)) != CT_OK) return s;
  return write_result(outdir, "walk", ct_walkexp_config_json(&wd), metrics, diag, err, err_sz);
}
