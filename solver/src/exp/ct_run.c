// ct_run.c: one experiment run (ct_run.h): the config read through the table of experiments,
// the experiment run, run.json written.
#define _POSIX_C_SOURCE 200809L
#include "ct/exp/ct_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/exp/ct_glassexp.h"
#include "ct/base/ct_hash.h"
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

static cJSON* walk_config(const void* def) {
  return ct_walkexp_config_json((const ct_walkexp_def*)def);
}

static ct_status walk_model(const void* def, char** text, size_t* len, char* err, int err_sz) {
  return ct_walkexp_model_text((const ct_walkexp_def*)def, text, len, err, err_sz);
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

static cJSON* glass_config(const void* def) {
  return ct_glass_config_json((const ct_glass_def*)def);
}

static ct_status glass_model(const void* def, char** text, size_t* len, char* err, int err_sz) {
  return ct_glass_model_text((const ct_glass_def*)def, text, len, err, err_sz);
}

// ---------------------------------------------------------------- the table
static const ct_experiment walk_experiment = {"walk",      sizeof(ct_walkexp_def), walk_read,
                                              walk_run,    walk_config,            walk_model};
static const ct_experiment glass_experiment = {"glass",      sizeof(ct_glass_def), glass_read,
                                               glass_run,    glass_config,         glass_model};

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
  {  // $.name, every experiment's free label: a string, read here once (not kept)
    char label[CT_RUN_NAME_MAX];
    ct_cfg_string(&c, &root, "name", label, (int)sizeof(label));
  }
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

// ---------------------------------------------------------------- provenance
// config_hash of an effective config: its unformatted cJSON text
static ct_status config_hash(const cJSON* config, char out[32], char* err, int err_sz) {
  char* text = cJSON_PrintUnformatted(config);
  if (!text) {
    snprintf(err, (size_t)err_sz, "cannot format the effective config");
    return CT_ERR_NOMEM;
  }
  ct_hash_text(ct_hash_str(CT_HASH_INIT, text), out);
  cJSON_free(text);
  return CT_OK;
}

// version and model_hash of a read definition
static ct_status model_hash(const ct_experiment* exp, const void* def, ct_run_provenance* p,
                            char* err, int err_sz) {
  char* text = NULL;
  size_t len = 0;
  ct_status st = CT_OK;
  memset(p, 0, sizeof(*p));
  snprintf(p->version, sizeof(p->version), "%s", ct_version());
  if (exp->model && (st = exp->model(def, &text, &len, err, err_sz)) != CT_OK) return st;
  ct_hash_text(ct_hash_bytes(CT_HASH_INIT, text, len), p->model_hash);
  free(text);
  return CT_OK;
}

ct_status ct_run_provenance_of(const cJSON* config, const ct_run_opts* opts,
                               ct_run_provenance* prov, char* err, int err_sz) {
  const ct_experiment* exp;
  void* def;
  cJSON* eff;
  ct_run_opts o = opts ? *opts : ct_default_run_opts();
  ct_status st = read_config(config, &o, &exp, &def, err, err_sz);
  if (st != CT_OK) return st;
  if (!exp->config) {
    snprintf(err, (size_t)err_sz, "%s: experiment '%s' gives its effective config only by running",
             o.source, exp->name);
    free(def);
    return CT_ERR_ARG;
  }
  if ((st = model_hash(exp, def, prov, err, err_sz)) == CT_OK) {
    eff = exp->config(def);
    st = eff ? config_hash(eff, prov->config_hash, err, err_sz) : CT_ERR_NOMEM;
    if (!eff) snprintf(err, (size_t)err_sz, "%s: out of memory", o.source);
    cJSON_Delete(eff);
  }
  free(def);
  return st;
}

int ct_run_provenance_read(const cJSON* run, ct_run_provenance* prov) {
  const char* keys[3] = {"version", "config_hash", "model_hash"};
  char* dst[3];
  size_t sz[3];
  memset(prov, 0, sizeof(*prov));
  dst[0] = prov->version, sz[0] = sizeof(prov->version);
  dst[1] = prov->config_hash, sz[1] = sizeof(prov->config_hash);
  dst[2] = prov->model_hash, sz[2] = sizeof(prov->model_hash);
  for (int k = 0; k < 3; k++) {
    const cJSON* v = cJSON_GetObjectItemCaseSensitive(run, keys[k]);
    if (!cJSON_IsString(v) || strlen(v->valuestring) >= sz[k]) return 0;
    snprintf(dst[k], sz[k], "%s", v->valuestring);
  }
  return 1;
}

// ---------------------------------------------------------------- run.json
// write {"project","version","config_hash","model_hash","experiment","config","metrics"
// [,"diagnostics"]} to outdir/run.json (takes over the objects of out; prov: version and
// model_hash, config_hash is computed here from out->config)
static ct_status write_result(const char* outdir, const char* experiment, ct_run_output* out,
                              ct_run_provenance* prov, char* err, int err_sz) {
  char path[4096];
  ct_status st;
  char* text;
  cJSON* root;
  if ((st = config_hash(out->config, prov->config_hash, err, err_sz)) != CT_OK) {
    cJSON_Delete(out->config);
    cJSON_Delete(out->metrics);
    cJSON_Delete(out->diagnostics);
    memset(out, 0, sizeof(*out));
    return st;
  }
  root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "project", "coach-trainee");
  cJSON_AddStringToObject(root, "version", prov->version);
  cJSON_AddStringToObject(root, "config_hash", prov->config_hash);
  cJSON_AddStringToObject(root, "model_hash", prov->model_hash);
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
  ct_run_provenance prov;
  ct_run_opts o = opts ? *opts : ct_default_run_opts();
  ct_status s = read_config(config, &o, &exp, &def, err, err_sz);
  if (s != CT_OK) return s;
  // where the results go, checked before the run, not after it
  if ((s = ct_outdir_check(outdir, CT_RUN_FILE_RESERVE, err, err_sz)) != CT_OK) {
    free(def);
    return s;
  }
  // the model hashed before the run: the text the run is about to compile
  if ((s = model_hash(exp, def, &prov, err, err_sz)) == CT_OK)
    s = exp->run(def, outdir, o.quiet, &out, err, err_sz);
  free(def);
  if (s == CT_OK) return write_result(outdir, exp->name, &out, &prov, err, err_sz);
  cJSON_Delete(out.config);
  cJSON_Delete(out.metrics);
  cJSON_Delete(out.diagnostics);
  return s;
}
