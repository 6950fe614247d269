// ct_run.c: one experiment run (ct_run.h): the config read through the table of experiments,
// the experiment run, run.json written.
#define _POSIX_C_SOURCE 200809L
#include "ct/exp/ct_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/exp/ct_glassexp.h"
#include "ct/base/ct_io.h"
#include "ct/base/ct_version.h"
#include "ct/exp/ct_walkexp.h"
#include "ct_selftest.h"

ct_run_opts ct_default_run_opts(void) {
  ct_run_opts o;
  o.source = "<config>";
  o.quiet = 0;
  return o;
}

// ---------------------------------------------------------------- walk and glass
static int walk_read(ct_cfg* c, ct_cfg_obj* root, void* def) {
  ct_walkexp_def* d = (ct_walkexp_def*)def;
  *d = ct_default_walkexp_def();
  return ct_walkexp_read(c, root, d);
}

static ct_status walk_run(const void* def, const char* outdir, int quiet, ct_run_output* out,
                          char* err, int err_sz) {
  const ct_walkexp_def* d = (const ct_walkexp_def*)def;
  ct_status s = ct_walkexp_run(d, outdir, quiet, NULL, NULL, &out->metrics, &out->diagnostics,
                               err, err_sz);
  if (s == CT_OK) out->config = ct_walkexp_config_json(d);
  return s;
}

static int glass_read(ct_cfg* c, ct_cfg_obj* root, void* def) {
  ct_glass_def* d = (ct_glass_def*)def;
  *d = ct_default_glass_def();
  return ct_glass_read(c, root, d);
}

static ct_status glass_run(const void* def, const char* outdir, int quiet, ct_run_output* out,
                           char* err, int err_sz) {
  const ct_glass_def* d = (const ct_glass_def*)def;
  ct_glass_result r;
  ct_status s;
  (void)outdir;
  (void)quiet;
  if ((s = ct_glass_run(d, &r, err, err_sz)) != CT_OK) return s;
  out->config = ct_glass_config_json(d);
  out->metrics = ct_glass_metrics_json(&r);
  return CT_OK;
}

// ---------------------------------------------------------------- the table
static const ct_experiment walk_experiment = {"walk", sizeof(ct_walkexp_def), walk_read,
                                              walk_run};
static const ct_experiment glass_experiment = {"glass", sizeof(ct_glass_def), glass_read,
                                               glass_run};

// the table, the built-in experiments first (the first is the default), and the names that
// ct_cfg_choice reads, NULL-terminated, in the same order
static const ct_experiment* table[CT_RUN_MAX_EXPERIMENTS] = {
    &walk_experiment, &ct_selftest_experiment, &glass_experiment};
static const char* names[CT_RUN_MAX_EXPERIMENTS + 1] = {"walk", "selftest", "glass", NULL};
static int ntable = 3;

const ct_experiment* const* ct_run_experiments(int* n) {
  if (n) *n = ntable;
  return table;
}

const ct_experiment* ct_run_find_experiment(const char* name) {
  for (int i = 0; name && i < ntable; i++)
    if (!strcmp(table[i]->name, name)) return table[i];
  return NULL;
}

ct_status ct_run_register_experiment(const ct_experiment* e) {
  if (!e || !e->name || !e->name[0] || !e->read || !e->run || ct_run_find_experiment(e->name))
    return CT_ERR_ARG;
  if (ntable >= CT_RUN_MAX_EXPERIMENTS) return CT_ERR_SIZE;
  table[ntable] = e;
  names[ntable] = e->name;
  ntable++;
  names[ntable] = NULL;
  return CT_OK;
}

// ---------------------------------------------------------------- reading and running
// read and check the whole config: *exp its experiment, *def its definition (allocated,
// caller frees; NULL on failure)
static ct_status read_config(const cJSON* config, const ct_run_opts* opts,
                             const ct_experiment** exp, void** def, char* err, int err_sz) {
  ct_cfg c;
  ct_cfg_obj root;
  int kind = 0;  // absent: the first of the table
  *def = NULL;
  ct_cfg_begin(&c, opts->source, err, err_sz);
  if (!ct_cfg_root(&c, config, &root)) return CT_ERR_CONFIG;
  ct_cfg_choice(&c, &root, "experiment", names, &kind);
  if (c.failed) return CT_ERR_CONFIG;
  *exp = table[kind];
  if (!(*def = calloc(1, (*exp)->def_size ? (*exp)->def_size : 1))) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", opts->source);
    return CT_ERR_NOMEM;
  }
  (*exp)->read(&c, &root, *def);
  ct_cfg_finish(&c, &root);
  if (!c.failed) return CT_OK;
  free(*def);
  *def = NULL;
  return CT_ERR_CONFIG;
}

ct_status ct_run_validate(const cJSON* config, const ct_run_opts* opts, char* err, int err_sz) {
  const ct_experiment* exp;
  void* def;
  ct_run_opts o = opts ? *opts : ct_default_run_opts();
  ct_status st = read_config(config, &o, &exp, &def, err, err_sz);
  free(def);
  return st;
}

// write {"project","version","experiment","config","metrics"[,"diagnostics"]} to
// outdir/run.json (takes over the objects of out)
static ct_status write_result(const char* outdir, const char* experiment, ct_run_output* out,
                              char* err, int err_sz) {
  char path[4096];
  ct_status st;
  char* text;
  cJSON* root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "project", "coach-trainee");
  cJSON_AddStringToObject(root, "version", CT_VERSION_STRING);
  cJSON_AddStringToObject(root, "experiment", experiment);
  cJSON_AddItemToObject(root, "config", out->config);
  cJSON_AddItemToObject(root, "metrics", out->metrics);
  if (out->diagnostics) cJSON_AddItemToObject(root, "diagnostics", out->diagnostics);
  memset(out, 0, sizeof(*out));
  text = cJSON_Print(root);
  cJSON_Delete(root);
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
  const ct_experiment* exp;
  void* def;
  ct_run_output out = {NULL, NULL, NULL};
  ct_run_opts o = opts ? *opts : ct_default_run_opts();
  ct_status s = read_config(config, &o, &exp, &def, err, err_sz);
  if (s != CT_OK) return s;
  s = exp->run(def, outdir, o.quiet, &out, err, err_sz);
  free(def);
  if (s == CT_OK) return write_result(outdir, exp->name, &out, err, err_sz);
  cJSON_Delete(out.config);
  cJSON_Delete(out.metrics);
  cJSON_Delete(out.diagnostics);
  return s;
}
