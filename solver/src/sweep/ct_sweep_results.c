// ct_sweep_results.c: the result files of a sweep (ct_sweep.h): which runs are finished on
// disk (resume, shards), metrics.json (every run in order, its params and run.json or its
// error), summary.csv (the runs' metrics flattened into columns) and ct_sweep_merge. The plan
// is ct_sweep.c, the worker pool ct_sweep_pool.c.
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct/base/ct_version.h"
#include "ct/exp/ct_run.h"
#include "ct/sweep/ct_sweep.h"
#include "ct_sweep_int.h"

// ---------------------------------------------------------------- runs on disk
void ct_sweep_run_dir(const ct_sweep_ctx* x, int i, char* out, size_t out_sz) {
  char id[CT_SWEEP_ID_SZ];
  ct_sweep_run_id(x->sw, i, id, (int)sizeof(id));
  snprintf(out, out_sz, "%s/runs/%s", x->outdir, id);
}

int ct_sweep_file_exists(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int dir_exists(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

// parse dir/name, NULL when absent or unreadable
static cJSON* load_quiet(const char* dir, const char* name) {
  char path[4200], e[512];
  snprintf(path, sizeof(path), "%s/%s", dir, name);
  if (!ct_sweep_file_exists(path)) return NULL;
  return ct_json_load(path, NULL, e, (int)sizeof(e));
}

int ct_sweep_remove_results(const char* dir, char* msg, size_t msg_sz) {
  char path[4400];
  DIR* d;
  struct dirent* e;
  int ok = 1;
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (unlink(path) != 0 && errno != ENOENT) {
    snprintf(msg, msg_sz, "%s: cannot remove: %s", path, strerror(errno));
    return 0;
  }
  if (!(d = opendir(dir))) return 1;
  while (ok && (e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.' || !strcmp(e->d_name, "request.json") || strstr(e->d_name, ".tmp."))
      continue;
    snprintf(path, sizeof(path), "%s/%s", dir, e->d_name);
    if (ct_sweep_file_exists(path) && unlink(path) != 0 && errno != ENOENT) {
      snprintf(msg, msg_sz, "%s: cannot remove: %s", path, strerror(errno));
      ok = 0;
    }
  }
  closedir(d);
  return ok;
}

// the verdict on a complete run.json (run) and its request.json (req, may be NULL) of run i
static int verdict_of(const ct_sweep_ctx* x, int i, const cJSON* run, const cJSON* req) {
  ct_run_provenance have, want;
  ct_run_opts o = ct_default_run_opts();
  char e[1024];
  cJSON* cfg;
  int v;
  if (!ct_run_provenance_read(run, &have) || strcmp(have.version, ct_version()))
    return CT_SWEEP_STALE_VERSION;
  if (!req || !(cfg = ct_sweep_run_config(x->sw, i))) return CT_SWEEP_STALE_CONFIG;
  o.source = x->sw->source;
  o.quiet = 1;
  if (!cJSON_Compare(req, cfg, 1) ||
      ct_run_provenance_of(cfg, &o, &want, e, (int)sizeof(e)) != CT_OK ||
      strcmp(have.config_hash, want.config_hash))
    v = CT_SWEEP_STALE_CONFIG;
  else if (strcmp(have.model_hash, want.model_hash))
    v = CT_SWEEP_STALE_MODEL;
  else
    v = CT_SWEEP_MATCH;
  cJSON_Delete(cfg);
  return v;
}

int ct_sweep_run_verdict(const ct_sweep_ctx* x, int i) {
  char dir[4096];
  cJSON *run, *req;
  int v = CT_SWEEP_ABSENT;
  ct_sweep_run_dir(x, i, dir, sizeof(dir));
  run = load_quiet(dir, "run.json");
  // complete: an object with its metrics (run.json is written last, atomically)
  if (cJSON_IsObject(run) && cJSON_IsObject(cJSON_GetObjectItemCaseSensitive(run, "metrics"))) {
    req = load_quiet(dir, "request.json");
    v = verdict_of(x, i, run, req);
    cJSON_Delete(req);
  }
  cJSON_Delete(run);
  return v;
}

int ct_sweep_run_finished(const ct_sweep_ctx* x, int i) {
  return ct_sweep_run_verdict(x, i) == CT_SWEEP_MATCH;
}

void ct_sweep_note_stale(ct_sweep_ctx* x, int i, int why) {
  int n = 0;
  for (int k = 0; k < CT_SWEEP_NSTALE; k++) n += x->nstale[k];
  if (n < CT_SWEEP_STALE_LISTED) {
    x->stale_run[n] = i;
    x->stale_why[n] = why;
  }
  x->nstale[why]++;
}

ct_status ct_sweep_check_strict(const ct_sweep_ctx* x, char* err, int err_sz) {
  static const char* const why[CT_SWEEP_NSTALE] = {"another version", "another config",
                                                   "another model"};
  char id[CT_SWEEP_ID_SZ];
  int n = 0, len;
  for (int k = 0; k < CT_SWEEP_NSTALE; k++) n += x->nstale[k];
  if (n == 0) return CT_OK;
  len = snprintf(err, (size_t)err_sz,
                 "%s: --resume=strict: %d finished run(s) do not match this sweep (%d of another "
                 "program version, %d of another config, %d of another model; this is version %s):",
                 x->outdir, n, x->nstale[CT_SWEEP_STALE_VERSION], x->nstale[CT_SWEEP_STALE_CONFIG],
                 x->nstale[CT_SWEEP_STALE_MODEL], ct_version());
  for (int j = 0; j < n && j < CT_SWEEP_STALE_LISTED && len >= 0 && len < err_sz; j++) {
    ct_sweep_run_id(x->sw, x->stale_run[j], id, (int)sizeof(id));
    len += snprintf(err + len, (size_t)(err_sz - len), "%s %s (%s)", j ? "," : "", id,
                    why[x->stale_why[j]]);
  }
  if (len >= 0 && len < err_sz)
    snprintf(err + len, (size_t)(err_sz - len), "%s; nothing run (without --resume=strict they "
             "are rerun)", n > CT_SWEEP_STALE_LISTED ? ", ..." : "");
  return CT_ERR_CONFIG;
}

// number of runs of the whole sweep not finished in outdir; runs of other shards are checked
// on disk now (RUN_OTHER_DONE when finished); the first missing_sz indices go to missing
int ct_sweep_find_missing(ct_sweep_ctx* x, int* missing, int missing_sz) {
  int n = 0;
  for (int i = 0; i < x->sw->nruns; i++) {
    int s = x->state[i];
    if (s == RUN_OTHER && ct_sweep_run_finished(x, i)) s = x->state[i] = RUN_OTHER_DONE;
    if (s == RUN_DONE || s == RUN_SKIPPED || s == RUN_OTHER_DONE) continue;
    if (missing && n < missing_sz) missing[n] = i;
    n++;
  }
  return n;
}

// ---------------------------------------------------------------- CSV
// a growable text buffer (out of memory: failed = 1, later appends are no-ops)
typedef struct {
  char* p;
  size_t n, cap;
  int failed;
} strbuf;

static void sb_add(strbuf* b, const char* s, size_t len) {
  if (b->failed) return;
  if (b->n + len + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 4096;
    char* q;
    while (cap < b->n + len + 1) cap *= 2;
    q = (char*)realloc(b->p, cap);
    if (!q) {
      b->failed = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->n, s, len);
  b->n += len;
  b->p[b->n] = 0;
}

static void sb_puts(strbuf* b, const char* s) { sb_add(b, s, strlen(s)); }

// append a CSV cell (quoted when needed)
static void csv_cell(strbuf* b, const char* s) {
  if (!strpbrk(s, ",\"\n\r")) {
    sb_puts(b, s);
    return;
  }
  sb_puts(b, "\"");
  for (const char* p = s; *p; p++) {
    if (*p == '"')
      sb_puts(b, "\"\"");
    else
      sb_add(b, p, 1);
  }
  sb_puts(b, "\"");
}

// append a JSON value as a CSV cell: numbers %.6g, null empty, objects as compact JSON
static void csv_value(strbuf* b, const cJSON* v) {
  char num[64];
  if (!v || cJSON_IsNull(v)) return;
  if (cJSON_IsNumber(v)) {
    snprintf(num, sizeof(num), "%.6g", v->valuedouble);
    sb_puts(b, num);
  } else if (cJSON_IsString(v)) {
    csv_cell(b, v->valuestring);
  } else if (cJSON_IsBool(v)) {
    sb_puts(b, cJSON_IsTrue(v) ? "true" : "false");
  } else {
    char* t = cJSON_PrintUnformatted(v);
    if (t) csv_cell(b, t);
    cJSON_free(t);
  }
}

// flattened metrics: names "a.b", "a[2]" and their leaf values
typedef struct {
  char** name;
  const cJSON** value;
  int n, cap;
} flat;

static void flat_add(flat* f, const char* name, const cJSON* v) {
  if (f->n == f->cap) {
    int cap = f->cap ? 2 * f->cap : 32;
    char** nn = (char**)realloc(f->name, (size_t)cap * sizeof(char*));
    const cJSON** nv;
    if (!nn) return;
    f->name = nn;
    nv = (const cJSON**)realloc((void*)f->value, (size_t)cap * sizeof(cJSON*));
    if (!nv) return;
    f->value = nv;
    f->cap = cap;
  }
  f->name[f->n] = strdup(name);
  f->value[f->n] = v;
  if (f->name[f->n]) f->n++;
}

static void flatten(flat* f, const char* prefix, const cJSON* v) {
  char name[512];
  const cJSON* c;
  int i = 0;
  if (cJSON_IsObject(v) || cJSON_IsArray(v)) {
    cJSON_ArrayForEach(c, v) {
      if (cJSON_IsObject(v))
        snprintf(name, sizeof(name), "%s%s%s", prefix, prefix[0] ? "." : "", c->string);
      else
        snprintf(name, sizeof(name), "%s[%d]", prefix, i);
      flatten(f, name, c);
      i++;
    }
  } else {
    flat_add(f, prefix, v);
  }
}

static void flat_free(flat* f) {
  for (int i = 0; i < f->n; i++) free(f->name[i]);
  free(f->name);
  free((void*)f->value);
  memset(f, 0, sizeof(*f));
}

static const cJSON* flat_get(const flat* f, const char* name) {
  for (int i = 0; i < f->n; i++)
    if (!strcmp(f->name[i], name)) return f->value[i];
  return NULL;
}

// DIR/summary.csv from the runs of metrics.json
static ct_status write_summary(const ct_sweep_ctx* x, const cJSON* runs, const char* path,
                               char* err, int err_sz) {
  const ct_sweep* sw = x->sw;
  strbuf b = {0};
  flat cols = {0};
  const cJSON* run;
  ct_status st;
  // the metric columns: those of the first run that has metrics
  cJSON_ArrayForEach(run, runs) {
    const cJSON* m = cJSON_GetObjectItemCaseSensitive(run, "metrics");
    if (cJSON_IsObject(m)) {
      flatten(&cols, "", m);
      break;
    }
  }
  sb_puts(&b, "id");
  for (int k = 0; k < sw->nkeys; k++) {
    sb_puts(&b, ",");
    csv_cell(&b, sw->key[k]);
  }
  for (int c = 0; c < cols.n; c++) {
    sb_puts(&b, ",");
    csv_cell(&b, cols.name[c]);
  }
  sb_puts(&b, "\n");
  cJSON_ArrayForEach(run, runs) {
    const cJSON* params = cJSON_GetObjectItemCaseSensitive(run, "params");
    flat f = {0};
    csv_cell(&b, cJSON_GetObjectItemCaseSensitive(run, "id")->valuestring);
    for (int k = 0; k < sw->nkeys; k++) {
      sb_puts(&b, ",");
      csv_value(&b, cJSON_GetObjectItemCaseSensitive(params, sw->key[k]));
    }
    flatten(&f, "", cJSON_GetObjectItemCaseSensitive(run, "metrics"));
    for (int c = 0; c < cols.n; c++) {
      sb_puts(&b, ",");
      csv_value(&b, flat_get(&f, cols.name[c]));
    }
    flat_free(&f);
    sb_puts(&b, "\n");
  }
  flat_free(&cols);
  if (b.failed) {
    free(b.p);
    snprintf(err, (size_t)err_sz, "%s: out of memory", path);
    return CT_ERR_NOMEM;
  }
  st = ct_write_atomic_shared(path, b.p ? b.p : "", b.n, err, err_sz);
  free(b.p);
  return st;
}

// ---------------------------------------------------------------- metrics.json and summary.csv
static const char* const stale_text[CT_SWEEP_NSTALE] = {
    "of another program version", "of another config", "of another model"};

// the result of finished run i in dir, checked again as a resume checks it: another process
// (a second sweep under --no-lock) may have rewritten the directory since the run ended;
// NULL with msg saying why
static cJSON* gathered(const ct_sweep_ctx* x, int i, const char* dir, char* msg, size_t msg_sz) {
  cJSON* run = load_quiet(dir, "run.json");
  cJSON* req;
  int v;
  if (!cJSON_IsObject(run) || !cJSON_IsObject(cJSON_GetObjectItemCaseSensitive(run, "metrics"))) {
    snprintf(msg, msg_sz, "%s/run.json: cannot read the result", dir);
    cJSON_Delete(run);
    return NULL;
  }
  req = load_quiet(dir, "request.json");
  v = verdict_of(x, i, run, req);
  cJSON_Delete(req);
  if (v == CT_SWEEP_MATCH) return run;
  snprintf(msg, msg_sz, "%s/run.json: not this sweep's result (%s): another process wrote the "
           "directory while the sweep ran (a second sweep with --no-lock?)", dir,
           v >= 0 && v < CT_SWEEP_NSTALE ? stale_text[v] : "unknown");
  cJSON_Delete(run);
  return NULL;
}

// DIR/metrics.json and DIR/summary.csv; strict: every run must have its result (a run.json
// that cannot be read then writes nothing and returns CT_ERR_IO)
ct_status ct_sweep_write_results(ct_sweep_ctx* x, int strict, char* err, int err_sz) {
  const ct_sweep* sw = x->sw;
  char path[4200], dir[4096], id[CT_SWEEP_ID_SZ];
  ct_status st;
  cJSON* root = cJSON_CreateObject();
  cJSON* runs;
  cJSON_AddStringToObject(root, "name", sw->name);
  runs = cJSON_AddArrayToObject(root, "runs");
  for (int i = 0; i < sw->nruns; i++) {
    cJSON* entry = cJSON_CreateObject();
    cJSON* result = NULL;
    ct_sweep_run_id(sw, i, id, (int)sizeof(id));
    cJSON_AddStringToObject(entry, "id", id);
    cJSON_AddItemToObject(entry, "params", ct_sweep_run_params(sw, i));
    if (x->state[i] == RUN_DONE || x->state[i] == RUN_SKIPPED || x->state[i] == RUN_OTHER_DONE) {
      char msg[4400];
      ct_sweep_run_dir(x, i, dir, sizeof(dir));
      result = gathered(x, i, dir, msg, sizeof(msg));
      if (!result && (strict || x->state[i] == RUN_OTHER_DONE)) {
        snprintf(err, (size_t)err_sz, "%s", msg);
        cJSON_Delete(entry);
        cJSON_Delete(root);
        return CT_ERR_IO;
      }
      if (!result) {
        if (x->state[i] == RUN_DONE) x->ndone--;
        if (x->state[i] == RUN_SKIPPED) x->nskipped--;
        x->nfinished--;
        ct_sweep_set_failed(x, i, msg);
      }
    }
    if (cJSON_IsObject(result)) {
      const cJSON* c;
      cJSON_ArrayForEach(c, result) cJSON_AddItemToObject(entry, c->string, cJSON_Duplicate(c, 1));
    } else {
      cJSON_AddStringToObject(entry, "error", x->error[i] ? x->error[i] : "not run");
    }
    cJSON_Delete(result);
    cJSON_AddItemToArray(runs, entry);
  }
  snprintf(path, sizeof(path), "%s/metrics.json", x->outdir);
  st = ct_json_write(path, root, 1, err, err_sz);
  if (st == CT_OK) {
    snprintf(path, sizeof(path), "%s/summary.csv", x->outdir);
    st = write_summary(x, runs, path, err, err_sz);
  }
  cJSON_Delete(root);
  return st;
}

// ---------------------------------------------------------------- merge
ct_status ct_sweep_merge(const ct_sweep* sw, const char* outdir, int* missing, int missing_sz,
                         int* nmissing, char* err, int err_sz) {
  ct_sweep_ctx x;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  int first[5];
  int n, dfd;
  ct_status st;
  if (nmissing) *nmissing = 0;
  memset(&x, 0, sizeof(x));
  o.progress = NULL;
  x.sw = sw;
  x.opts = &o;
  x.outdir = outdir;
  x.ncall = sw->nruns;
  x.state = (int*)calloc((size_t)sw->nruns, sizeof(int));
  x.error = (char**)calloc((size_t)sw->nruns, sizeof(char*));
  if (!x.state || !x.error) {
    free(x.state);
    free((void*)x.error);
    snprintf(err, (size_t)err_sz, "%s: out of memory", outdir);
    return CT_ERR_NOMEM;
  }
  // the directory lock for the whole merge (a directory not there yet has nothing to lock)
  if (!dir_exists(outdir)) {
    dfd = -1;
  } else if ((st = ct_sweep_lock_merge(sw, outdir, &dfd, err, err_sz)) != CT_OK) {
    free(x.state);
    free((void*)x.error);
    return st;
  }
  // every run as one of another shard: checked on disk, never run
  for (int i = 0; i < sw->nruns; i++) x.state[i] = RUN_OTHER;
  n = ct_sweep_find_missing(&x, first, 5);
  if (missing && missing_sz > 0) {
    int m = 0;
    for (int i = 0; i < sw->nruns && m < missing_sz; i++)
      if (x.state[i] != RUN_OTHER_DONE) missing[m++] = i;
  }
  if (nmissing) *nmissing = n;
  if (n > 0) {
    // the count and the first ids
    char id[CT_SWEEP_ID_SZ];
    int len = snprintf(err, (size_t)err_sz, "%s: %d of %d runs not finished:", outdir, n,
                       sw->nruns);
    for (int j = 0; j < n && j < 5 && len >= 0 && len < err_sz; j++) {
      ct_sweep_run_id(sw, first[j], id, (int)sizeof(id));
      len += snprintf(err + len, (size_t)(err_sz - len), "%s %s", j ? "," : "", id);
    }
    if (n > 5 && len >= 0 && len < err_sz)
      snprintf(err + len, (size_t)(err_sz - len), ", ... (%d more)", n - 5);
    st = CT_ERR_IO;
  } else {
    st = ct_sweep_write_results(&x, 1, err, err_sz);
  }
  ct_sweep_unlock_dir(dfd);
  free(x.state);
  free((void*)x.error);
  return st;
}
