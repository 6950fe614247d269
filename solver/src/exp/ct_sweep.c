#define _POSIX_C_SOURCE 200809L
#include "ct/exp/ct_sweep.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "ct/base/ct_cfg.h"
#include "ct/base/ct_io.h"
#include "ct/exp/ct_run.h"

// ---------------------------------------------------------------- JSON files
// 1-based line and column of pos in text
static void line_col(const char* text, const char* pos, int* line, int* col) {
  *line = 1;
  *col = 1;
  for (const char* p = text; p < pos && *p; p++) {
    if (*p == '\n') {
      (*line)++;
      *col = 1;
    } else {
      (*col)++;
    }
  }
}

cJSON* ct_json_load(const char* path, char** text, char* err, int err_sz) {
  size_t len = 0;
  const char* end = NULL;
  cJSON* json;
  char* buf = ct_read_file(path, &len, err, err_sz);
  if (text) *text = NULL;
  if (!buf) return NULL;
  if (strlen(buf) != len) {
    snprintf(err, (size_t)err_sz, "%s: not a JSON text (contains a NUL byte)", path);
    free(buf);
    return NULL;
  }
  json = cJSON_ParseWithOpts(buf, &end, 1);
  if (!json) {
    int line, col, n = 0;
    char near[40];
    const char* from;
    if (!end || end < buf || end > buf + len) end = buf + len;
    line_col(buf, end, &line, &col);
    // a short printable excerpt around the error position, within its line
    from = end;
    while (from > buf && end - from < 16 && from[-1] != '\n' && from[-1] != '\r') from--;
    for (const char* p = from; *p && n < (int)sizeof(near) - 1 && *p != '\n' && *p != '\r'; p++)
      near[n++] = (*p >= 32 && *p < 127) ? *p : '?';
    near[n] = 0;
    if ((size_t)(end - buf) >= len && n == 0)
      snprintf(err, (size_t)err_sz, "%s: line %d, column %d: invalid JSON (unexpected end of file)",
               path, line, col);
    else if ((size_t)(end - buf) >= len)
      snprintf(err, (size_t)err_sz,
               "%s: line %d, column %d: invalid JSON (unexpected end of file after '%s')", path,
               line, col, near);
    else
      snprintf(err, (size_t)err_sz, "%s: line %d, column %d: invalid JSON near '%s'", path, line,
               col, near);
    free(buf);
    return NULL;
  }
  if (text)
    *text = buf;
  else
    free(buf);
  return json;
}

// ---------------------------------------------------------------- small helpers
// copy src into dst (dst_sz bytes), replacing what is not safe in a file name by '_'
static void sanitize(char* dst, int dst_sz, const char* src) {
  int n = 0;
  for (const char* p = src; *p && n < dst_sz - 1; p++) {
    char c = *p;
    int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '.' || c == '_' || c == '+' || c == '-';
    dst[n++] = ok ? c : '_';
  }
  dst[n] = 0;
}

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

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// ---------------------------------------------------------------- parsing the sweep config
void ct_sweep_free(ct_sweep* sw) {
  if (!sw) return;
  cJSON_Delete(sw->json);
  free(sw->text);
  sw->json = NULL;
  sw->text = NULL;
  sw->base = NULL;
  sw->nkeys = 0;
}

// default name: the file name without directories and ".json"
static void file_stem(char* out, int out_sz, const char* path) {
  const char* s = strrchr(path, '/');
  size_t n;
  s = s ? s + 1 : path;
  n = strlen(s);
  if (n > 5 && !strcmp(s + n - 5, ".json")) n -= 5;
  if ((int)n >= out_sz) n = (size_t)out_sz - 1;
  memcpy(out, s, n);
  out[n] = 0;
  if (!out[0]) snprintf(out, (size_t)out_sz, "sweep");
}

// a dotted path: non-empty components separated by single dots
static int valid_dotted(const char* key) {
  size_t n = strlen(key);
  if (n == 0 || key[0] == '.' || key[n - 1] == '.') return 0;
  return strstr(key, "..") == NULL;
}

// check every sweep key and list; fills key, list, nvalues, label, nruns
static int read_keys(ct_cfg* c, ct_sweep* sw, const cJSON* sweep) {
  const cJSON* it;
  char path[320];
  long long nruns = 1;
  if (!sweep) return 1;
  cJSON_ArrayForEach(it, sweep) {
    const char* key = it->string;
    int k = sw->nkeys;
    snprintf(path, sizeof(path), "$.sweep.%s", key);
    if (k >= CT_SWEEP_MAX_KEYS)
      return ct_cfg_error(c, path, "more than %d sweep keys", CT_SWEEP_MAX_KEYS);
    if (!valid_dotted(key) || strlen(key) > 200)
      return ct_cfg_error(c, path, "not a dotted path of non-empty keys (at most 200 characters)");
    for (int j = 0; j < k; j++) {
      size_t lj = strlen(sw->key[j]), lk = strlen(key);
      if (!strcmp(sw->key[j], key)) return ct_cfg_error(c, path, "duplicate sweep key");
      if ((lj < lk && !strncmp(sw->key[j], key, lj) && key[lj] == '.') ||
          (lk < lj && !strncmp(sw->key[j], key, lk) && sw->key[j][lk] == '.'))
        return ct_cfg_error(c, path, "overlaps the sweep key '%s'", sw->key[j]);
    }
    if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) < 1)
      return ct_cfg_error(c, path, "expected a non-empty list of values");
    // intermediate objects that exist in the base must be objects
    if (sw->base) {
      char buf[256];
      const cJSON* node = sw->base;
      char* save = NULL;
      char* comp;
      snprintf(buf, sizeof(buf), "%s", key);
      comp = strtok_r(buf, ".", &save);
      while (comp) {
        char* next = strtok_r(NULL, ".", &save);
        if (!next) break;
        node = cJSON_GetObjectItemCaseSensitive(node, comp);
        if (!node) break;
        if (!cJSON_IsObject(node)) {
          size_t len = (size_t)(next - buf) - 1;
          return ct_cfg_error(c, path, "$.base.%.*s is not an object", (int)len, key);
        }
        comp = next;
      }
    }
    sw->key[k] = key;
    sw->list[k] = it;
    sw->nvalues[k] = cJSON_GetArraySize(it);
    nruns *= sw->nvalues[k];
    if (nruns > CT_SWEEP_MAX_RUNS)
      return ct_cfg_error(c, "$.sweep", "more than %d runs in the product", CT_SWEEP_MAX_RUNS);
    sw->nkeys++;
  }
  sw->nruns = (int)nruns;
  return 1;
}

// short names for run ids: the last component of the key, the whole key when two keys
// share their last component
static void make_labels(ct_sweep* sw) {
  for (int k = 0; k < sw->nkeys; k++) {
    const char* last = strrchr(sw->key[k], '.');
    const char* name;
    int clash = 0;
    last = last ? last + 1 : sw->key[k];
    for (int j = 0; j < sw->nkeys && !clash; j++) {
      const char* lj = strrchr(sw->key[j], '.');
      lj = lj ? lj + 1 : sw->key[j];
      clash = (j != k && !strcmp(lj, last));
    }
    name = clash ? sw->key[k] : last;
    sanitize(sw->label[k], (int)sizeof(sw->label[k]), name);
  }
}

ct_status ct_sweep_parse(ct_sweep* sw, const cJSON* json, const char* source, char* err,
                         int err_sz) {
  ct_cfg c;
  ct_cfg_obj root, base, sweep;
  char description[2048];
  memset(sw, 0, sizeof(*sw));
  snprintf(sw->source, sizeof(sw->source), "%s", source ? source : "<sweep>");
  file_stem(sw->name, (int)sizeof(sw->name), sw->source);
  sw->nruns = 1;
  sw->json = cJSON_Duplicate(json, 1);
  if (json && !sw->json) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", sw->source);
    return CT_ERR_NOMEM;
  }
  ct_cfg_begin(&c, sw->source, err, err_sz);
  if (ct_cfg_root(&c, sw->json, &root)) {
    ct_cfg_string(&c, &root, "name", sw->name, (int)sizeof(sw->name));
    ct_cfg_string(&c, &root, "description", description, (int)sizeof(description));
    ct_cfg_object(&c, &root, "base", &base);
    ct_cfg_object(&c, &root, "sweep", &sweep);
    ct_cfg_finish(&c, &root);
    if (!c.failed && !sw->name[0]) ct_cfg_error(&c, "$.name", "empty name");
    if (!c.failed) {
      sw->base = base.node;
      read_keys(&c, sw, sweep.node);
    }
  }
  if (c.failed) {
    ct_sweep_free(sw);
    return CT_ERR_CONFIG;
  }
  make_labels(sw);
  sw->id_digits = 4;
  for (int n = sw->nruns - 1, d = 1; n >= 10; n /= 10) {
    d++;
    if (d > sw->id_digits) sw->id_digits = d;
  }
  return CT_OK;
}

ct_status ct_sweep_load(ct_sweep* sw, const char* path, char* err, int err_sz) {
  char* text = NULL;
  ct_status st;
  cJSON* json = ct_json_load(path, &text, err, err_sz);
  memset(sw, 0, sizeof(*sw));
  if (!json) return CT_ERR_CONFIG;
  st = ct_sweep_parse(sw, json, path, err, err_sz);
  cJSON_Delete(json);
  if (st == CT_OK)
    sw->text = text;
  else
    free(text);
  return st;
}

// ---------------------------------------------------------------- runs of the product
int ct_sweep_value_index(const ct_sweep* sw, int i, int k) {
  int stride = 1;
  for (int j = k + 1; j < sw->nkeys; j++) stride *= sw->nvalues[j];
  return (i / stride) % sw->nvalues[k];
}

// text of a value for a run id (before sanitising)
static void value_text(char* out, int out_sz, const cJSON* v, int index) {
  if (cJSON_IsNumber(v))
    snprintf(out, (size_t)out_sz, "%.6g", v->valuedouble);
  else if (cJSON_IsString(v))
    snprintf(out, (size_t)out_sz, "%s", v->valuestring);
  else if (cJSON_IsTrue(v))
    snprintf(out, (size_t)out_sz, "true");
  else if (cJSON_IsFalse(v))
    snprintf(out, (size_t)out_sz, "false");
  else if (cJSON_IsNull(v))
    snprintf(out, (size_t)out_sz, "null");
  else
    snprintf(out, (size_t)out_sz, "item%d", index);  // objects and lists: their position
}

void ct_sweep_run_id(const ct_sweep* sw, int i, char* id, int id_sz) {
  int n;
  if (id_sz <= 0) return;
  n = snprintf(id, (size_t)id_sz, "%0*d", sw->id_digits, i);
  for (int k = 0; k < sw->nkeys && n >= 0 && n < id_sz - 1; k++) {
    int j = ct_sweep_value_index(sw, i, k);
    char raw[64], safe[41];
    value_text(raw, (int)sizeof(raw), cJSON_GetArrayItem(sw->list[k], j), j);
    sanitize(safe, (int)sizeof(safe), raw);
    n += snprintf(id + n, (size_t)(id_sz - n), "-%s=%s", sw->label[k], safe);
  }
}

// set the dotted path key in obj to item (taken over), creating intermediate objects
static int set_path(cJSON* obj, const char* key, cJSON* item) {
  char buf[256];
  char* save = NULL;
  char* comp;
  cJSON* node = obj;
  snprintf(buf, sizeof(buf), "%s", key);
  comp = strtok_r(buf, ".", &save);
  while (comp) {
    char* next = strtok_r(NULL, ".", &save);
    if (!next) {
      if (cJSON_GetObjectItemCaseSensitive(node, comp))
        return cJSON_ReplaceItemInObjectCaseSensitive(node, comp, item) ? 1 : 0;
      return cJSON_AddItemToObject(node, comp, item) ? 1 : 0;
    }
    cJSON* child = cJSON_GetObjectItemCaseSensitive(node, comp);
    if (!child) child = cJSON_AddObjectToObject(node, comp);
    if (!cJSON_IsObject(child)) break;
    node = child;
    comp = next;
  }
  cJSON_Delete(item);
  return 0;
}

cJSON* ct_sweep_run_config(const ct_sweep* sw, int i) {
  cJSON* cfg = sw->base ? cJSON_Duplicate(sw->base, 1) : cJSON_CreateObject();
  if (!cfg) return NULL;
  for (int k = 0; k < sw->nkeys; k++) {
    const cJSON* v = cJSON_GetArrayItem(sw->list[k], ct_sweep_value_index(sw, i, k));
    cJSON* dup = cJSON_Duplicate(v, 1);
    if (!dup || !set_path(cfg, sw->key[k], dup)) {
      cJSON_Delete(cfg);
      return NULL;
    }
  }
  return cfg;
}

cJSON* ct_sweep_run_params(const ct_sweep* sw, int i) {
  cJSON* p = cJSON_CreateObject();
  if (!p) return NULL;
  for (int k = 0; k < sw->nkeys; k++) {
    const cJSON* v = cJSON_GetArrayItem(sw->list[k], ct_sweep_value_index(sw, i, k));
    cJSON_AddItemToObject(p, sw->key[k], cJSON_Duplicate(v, 1));
  }
  return p;
}

// ---------------------------------------------------------------- validation
// does the dotted path rel (without "$.") exist in the base?
static int base_has(const ct_sweep* sw, const char* rel) {
  char buf[256];
  char* save = NULL;
  const cJSON* node = sw->base;
  snprintf(buf, sizeof(buf), "%s", rel);
  for (char* comp = strtok_r(buf, ".", &save); comp && node; comp = strtok_r(NULL, ".", &save))
    node = cJSON_IsObject(node) ? cJSON_GetObjectItemCaseSensitive(node, comp) : NULL;
  return node != NULL;
}

// rewrite the run error msg ("source: $.path: text") against the sweep file
static void sweep_error(const ct_sweep* sw, int i, const char* msg, char* err, int err_sz) {
  char id[CT_SWEEP_ID_SZ];
  size_t slen = strlen(sw->source);
  const char *path, *sep, *text;
  char rel[256];
  ct_sweep_run_id(sw, i, id, (int)sizeof(id));
  if (strncmp(msg, sw->source, slen) || strncmp(msg + slen, ": $", 3)) {
    snprintf(err, (size_t)err_sz, "%s (run %s of %s)", msg, id, sw->source);
    return;
  }
  path = msg + slen + 2;
  sep = strstr(path, ": ");
  if (!sep || (size_t)(sep - path) >= sizeof(rel)) {
    snprintf(err, (size_t)err_sz, "%s (run %s)", msg, id);
    return;
  }
  text = sep + 2;
  // rel: the path without "$" and its first dot ("coach.speed", "" for the root)
  snprintf(rel, sizeof(rel), "%.*s", (int)(sep - path) - 1, path + 1);
  if (rel[0] == '.') memmove(rel, rel + 1, strlen(rel));
  // inside the value of a sweep key: that value is at fault
  for (int k = 0; k < sw->nkeys; k++) {
    const char* key = sw->key[k];
    size_t kl = strlen(key);
    if (rel[0] && !strncmp(rel, key, kl) && (rel[kl] == 0 || rel[kl] == '.' || rel[kl] == '[')) {
      // an unknown key is the key's fault, not the value's
      if (rel[kl] == 0 && !strcmp(text, "unknown key"))
        snprintf(err, (size_t)err_sz, "%s: $.sweep.%s: unknown key", sw->source, key);
      else
        snprintf(err, (size_t)err_sz, "%s: $.sweep.%s[%d]%s: %s (run %s)", sw->source, key,
                 ct_sweep_value_index(sw, i, k), rel + kl, text, id);
      return;
    }
  }
  // an object holding swept values (the root included): name them all
  {
    char with[768] = "";
    int nunder = 0, first = -1, inbase = rel[0] == 0 || base_has(sw, rel);
    size_t rl = strlen(rel);
    for (int k = 0; k < sw->nkeys; k++) {
      const char* key = sw->key[k];
      size_t n = strlen(with);
      if (rl && (strncmp(rel, key, rl) || key[rl] != '.')) continue;
      if (first < 0) first = k;
      nunder++;
      snprintf(with + n, sizeof(with) - n, "%s$.sweep.%s[%d]", n ? ", " : "", key,
               ct_sweep_value_index(sw, i, k));
    }
    if (nunder > 0 && !inbase && !strcmp(text, "unknown key")) {
      // an object only the sweep creates, unknown to the experiment
      snprintf(err, (size_t)err_sz, "%s: $.sweep.%s: unknown key (at $.%s)", sw->source,
               sw->key[first], rel);
    } else if (nunder == 1 && !inbase) {
      snprintf(err, (size_t)err_sz, "%s: $.sweep.%s[%d]: %s (at $.%s, run %s)", sw->source,
               sw->key[first], ct_sweep_value_index(sw, i, first), text, rel, id);
    } else if (nunder > 1 && !inbase) {
      snprintf(err, (size_t)err_sz, "%s: $.sweep.%s[%d]: %s (at $.%s with %s, run %s)",
               sw->source, sw->key[first], ct_sweep_value_index(sw, i, first), text, rel, with,
               id);
    } else if (nunder > 0) {
      snprintf(err, (size_t)err_sz, "%s: $.base%s%s: %s (with %s in run %s)", sw->source,
               rel[0] ? "." : "", rel, text, with, id);
    } else {
      snprintf(err, (size_t)err_sz, "%s: $.base%s%s: %s", sw->source, rel[0] ? "." : "", rel,
               text);
    }
  }
}

ct_status ct_sweep_validate(const ct_sweep* sw, char* err, int err_sz) {
  char msg[1024];
  ct_run_opts o = ct_default_run_opts();
  o.source = sw->source;
  o.quiet = 1;
  for (int i = 0; i < sw->nruns; i++) {
    ct_status st;
    cJSON* cfg = ct_sweep_run_config(sw, i);
    if (!cfg) {
      snprintf(err, (size_t)err_sz, "%s: out of memory", sw->source);
      return CT_ERR_NOMEM;
    }
    st = ct_run_validate(cfg, &o, msg, (int)sizeof(msg));
    cJSON_Delete(cfg);
    if (st != CT_OK) {
      sweep_error(sw, i, msg, err, err_sz);
      return st;
    }
  }
  return CT_OK;
}

// ---------------------------------------------------------------- execution
ct_sweep_exec_opts ct_default_sweep_exec_opts(void) {
  ct_sweep_exec_opts o;
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  o.jobs = n > 0 ? (int)n : 1;
  o.handle_signals = 1;
  o.tick_s = 0.5;
  o.progress = NULL;
  o.user = NULL;
  o.shard = 0;
  o.nshards = 1;
  return o;
}

int ct_sweep_in_shard(int i, int k, int n) { return n >= 1 && i % n == k - 1; }

// RUN_OTHER: a run of another shard, not touched; RUN_OTHER_DONE: one found finished
enum { RUN_PENDING = 0, RUN_RUNNING, RUN_SKIPPED, RUN_DONE, RUN_FAILED, RUN_OTHER, RUN_OTHER_DONE };

typedef struct {
  pid_t pid;   // 0: free slot
  int fd;      // read end of the pipe carrying the worker's error message
  int index;   // run index
} worker;

typedef struct {
  const ct_sweep* sw;
  const ct_sweep_exec_opts* opts;
  const char* outdir;
  int ncall;         // runs of this call (the whole sweep or the shard's)
  int* state;        // (nruns) RUN_*
  char** error;      // (nruns) error message of failed runs (malloc'd) or NULL
  int nfinished, nskipped, nfailed, ndone, nrunning;
  double t0, t_first;  // start of the call, start of the first executed run (s)
} exec_ctx;

static void emit(exec_ctx* x, ct_sweep_event_kind kind, int index, const char* error) {
  ct_sweep_event ev;
  char id[CT_SWEEP_ID_SZ];
  double t;
  int remaining;
  if (!x->opts->progress) return;
  t = now_s();
  ev.kind = kind;
  ev.index = index;
  ev.id = NULL;
  if (index >= 0) {
    ct_sweep_run_id(x->sw, index, id, (int)sizeof(id));
    ev.id = id;
  }
  ev.error = error;
  ev.nruns = x->ncall;
  ev.nfinished = x->nfinished;
  ev.nskipped = x->nskipped;
  ev.nfailed = x->nfailed;
  ev.nrunning = x->nrunning;
  ev.elapsed_s = t - x->t0;
  // executed runs so far give the rate (wall time per run, workers included)
  remaining = x->ncall - x->nfinished;
  if (remaining == 0)
    ev.eta_s = 0;
  else if (x->ndone + x->nfailed > 0)
    ev.eta_s = (t - x->t_first) / (double)(x->ndone + x->nfailed) * (double)remaining;
  else
    ev.eta_s = -1;
  x->opts->progress(&ev, x->opts->user);
}

static void run_dir(const exec_ctx* x, int i, char* out, size_t out_sz) {
  char id[CT_SWEEP_ID_SZ];
  ct_sweep_run_id(x->sw, i, id, (int)sizeof(id));
  snprintf(out, out_sz, "%s/runs/%s", x->outdir, id);
}

static int file_exists(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

// parse dir/name, NULL when absent or unreadable
static cJSON* load_quiet(const char* dir, const char* name) {
  char path[4200], e[512];
  snprintf(path, sizeof(path), "%s/%s", dir, name);
  if (!file_exists(path)) return NULL;
  return ct_json_load(path, NULL, e, (int)sizeof(e));
}

// has an earlier sweep finished run i with the same requested config?
static int run_finished(const exec_ctx* x, int i) {
  char dir[4096];
  cJSON *run, *req, *cfg;
  int same = 0;
  run_dir(x, i, dir, sizeof(dir));
  run = load_quiet(dir, "run.json");
  req = run ? load_quiet(dir, "request.json") : NULL;
  if (run && req && cJSON_IsObject(run) && (cfg = ct_sweep_run_config(x->sw, i)) != NULL) {
    same = cJSON_Compare(req, cfg, 1) ? 1 : 0;
    cJSON_Delete(cfg);
  }
  cJSON_Delete(run);
  cJSON_Delete(req);
  return same;
}

// remove the temporary files (ct_write_atomic's "*.tmp.*") left in dir; pid > 0: only
// those of that process
static void remove_tmp_files(const char* dir, pid_t pid) {
  char suffix[32], path[4400];
  DIR* d = opendir(dir);
  struct dirent* e;
  if (!d) return;
  snprintf(suffix, sizeof(suffix), ".tmp.%ld", (long)pid);
  while ((e = readdir(d)) != NULL) {
    const char* name = e->d_name;
    size_t n = strlen(name), s = strlen(suffix);
    int match = pid > 0 ? (n > s && !strcmp(name + n - s, suffix)) : strstr(name, ".tmp.") != NULL;
    if (match) {
      snprintf(path, sizeof(path), "%s/%s", dir, name);
      unlink(path);
    }
  }
  closedir(d);
}

// write a file of the sweep's directory (sweep.json, metrics.json, summary.csv) atomically.
// Shards on several machines may write the same file at the same moment, and two machines
// (or containers) may run processes of the same pid, so the temporary file is named after the
// host, the pid and a counter and created exclusively, unlike ct_write_atomic's "<name>.tmp.<pid>";
// the last rename wins, and every writer writes the same bytes.
static ct_status write_shared(const char* path, const char* data, size_t len, char* err,
                              int err_sz) {
  static unsigned counter = 0;
  char tmp[4400], host[64];
  int fd = -1;
  size_t off = 0;
  if (gethostname(host, sizeof(host)) != 0) snprintf(host, sizeof(host), "host");
  host[sizeof(host) - 1] = 0;
  sanitize(host, (int)sizeof(host), host);
  for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
    snprintf(tmp, sizeof(tmp), "%s.tmp.%s.%ld.%u", path, host, (long)getpid(), counter++);
    fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot write: %s", path, strerror(errno));
    return CT_ERR_IO;
  }
  while (off < len) {
    ssize_t n = write(fd, data + off, len - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    off += (size_t)n;
  }
  if (close(fd) != 0 || off != len) {
    snprintf(err, (size_t)err_sz, "%s: write failed: %s", path, strerror(errno));
    unlink(tmp);
    return CT_ERR_IO;
  }
  if (rename(tmp, path) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot rename the temporary file: %s", path,
             strerror(errno));
    unlink(tmp);
    return CT_ERR_IO;
  }
  return CT_OK;
}

// write json (formatted, newline-terminated) atomically; shared: with write_shared
static ct_status write_json(const char* path, const cJSON* json, int shared, char* err,
                            int err_sz) {
  ct_status st;
  strbuf b = {0};
  char* text = cJSON_Print(json);
  if (!text) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", path);
    return CT_ERR_NOMEM;
  }
  sb_puts(&b, text);
  sb_puts(&b, "\n");
  cJSON_free(text);
  if (b.failed) {
    free(b.p);
    snprintf(err, (size_t)err_sz, "%s: out of memory", path);
    return CT_ERR_NOMEM;
  }
  st = shared ? write_shared(path, b.p, b.n, err, err_sz)
              : ct_write_atomic(path, b.p, b.n, err, err_sz);
  free(b.p);
  return st;
}

static void set_failed(exec_ctx* x, int i, const char* msg) {
  x->state[i] = RUN_FAILED;
  free(x->error[i]);
  x->error[i] = strdup(msg && msg[0] ? msg : "failed");
  x->nfailed++;
  x->nfinished++;
  emit(x, CT_SWEEP_EV_FAIL, i, x->error[i]);
}

// the worker: run i into dir, send the error through fd, exit 0 on success
static void worker_main(exec_ctx* x, int i, const char* dir, int fd, worker* slots,
                        const sigset_t* oldmask) {
  char msg[1024];
  ct_status st;
  ct_run_opts o = ct_default_run_opts();
  cJSON* cfg;
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  signal(SIGCHLD, SIG_DFL);
  sigprocmask(SIG_SETMASK, oldmask, NULL);
  for (int s = 0; s < x->opts->jobs; s++)
    if (slots[s].pid > 0) close(slots[s].fd);
  o.source = x->sw->source;
  o.quiet = 1;
  cfg = ct_sweep_run_config(x->sw, i);
  st = cfg ? ct_run_experiment(cfg, &o, dir, msg, (int)sizeof(msg)) : CT_ERR_NOMEM;
  if (!cfg) snprintf(msg, sizeof(msg), "out of memory");
  if (st != CT_OK) {
    size_t n = strlen(msg);
    if (write(fd, msg, n) != (ssize_t)n) {
      // the parent reports the exit status alone
    }
  }
  close(fd);
  _exit(st == CT_OK ? 0 : 1);
}

// prepare run i (directory, request.json) and fork its worker into slot s
static void start_run(exec_ctx* x, int i, worker* slots, int s, const sigset_t* oldmask) {
  char dir[4096], path[4200], msg[4400];
  int fds[2];
  pid_t pid;
  cJSON* cfg;
  ct_status st;
  run_dir(x, i, dir, sizeof(dir));
  if ((st = ct_mkdir_p(dir, msg, (int)sizeof(msg))) != CT_OK) {
    set_failed(x, i, msg);
    return;
  }
  // a stale result must not survive a new request: remove it before writing the request
  remove_tmp_files(dir, 0);
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (unlink(path) != 0 && errno != ENOENT) {
    snprintf(msg, sizeof(msg), "%s: cannot remove: %s", path, strerror(errno));
    set_failed(x, i, msg);
    return;
  }
  cfg = ct_sweep_run_config(x->sw, i);
  snprintf(path, sizeof(path), "%s/request.json", dir);
  st = cfg ? write_json(path, cfg, 0, msg, (int)sizeof(msg)) : CT_ERR_NOMEM;
  cJSON_Delete(cfg);
  if (st != CT_OK) {
    set_failed(x, i, cfg ? msg : "out of memory");
    return;
  }
  if (pipe(fds) != 0) {
    snprintf(msg, sizeof(msg), "cannot create a pipe: %s", strerror(errno));
    set_failed(x, i, msg);
    return;
  }
  fflush(NULL);
  pid = fork();
  if (pid < 0) {
    snprintf(msg, sizeof(msg), "cannot fork: %s", strerror(errno));
    close(fds[0]);
    close(fds[1]);
    set_failed(x, i, msg);
    return;
  }
  if (pid == 0) {
    close(fds[0]);
    worker_main(x, i, dir, fds[1], slots, oldmask);
  }
  close(fds[1]);
  slots[s].pid = pid;
  slots[s].fd = fds[0];
  slots[s].index = i;
  x->state[i] = RUN_RUNNING;
  x->nrunning++;
  if (x->t_first == 0) x->t_first = now_s();
  emit(x, CT_SWEEP_EV_START, i, NULL);
}

// collect a finished worker; stopping: a worker killed by the signal goes back to pending
static void finish_run(exec_ctx* x, worker* w, int status, int stopping) {
  char msg[4400], dir[4096], path[4200];
  ssize_t n, got = 0;
  int i = w->index;
  // the message (the worker has exited: read until end of file)
  while (got < (ssize_t)sizeof(msg) - 1 &&
         ((n = read(w->fd, msg + got, sizeof(msg) - 1 - (size_t)got)) > 0 ||
          (n < 0 && errno == EINTR)))
    if (n > 0) got += n;
  msg[got] = 0;
  close(w->fd);
  run_dir(x, i, dir, sizeof(dir));
  remove_tmp_files(dir, w->pid);
  w->pid = 0;
  x->nrunning--;
  snprintf(path, sizeof(path), "%s/run.json", dir);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && file_exists(path)) {
    x->state[i] = RUN_DONE;
    x->ndone++;
    x->nfinished++;
    emit(x, CT_SWEEP_EV_DONE, i, NULL);
    return;
  }
  if (stopping && WIFSIGNALED(status)) {
    x->state[i] = RUN_PENDING;
    return;
  }
  if (!msg[0]) {
    if (WIFSIGNALED(status))
      snprintf(msg, sizeof(msg), "worker killed by signal %d", WTERMSIG(status));
    else if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
      snprintf(msg, sizeof(msg), "%s: not written", path);
    else
      snprintf(msg, sizeof(msg), "worker exited with status %d", WEXITSTATUS(status));
  }
  set_failed(x, i, msg);
}

static void on_signal(int sig) { (void)sig; }  // never runs: the signals are blocked

// run the pending runs on the workers; returns the signal that stopped it, or 0
static int run_workers(exec_ctx* x, worker* slots, const sigset_t* waitset,
                       const sigset_t* oldmask) {
  const ct_sweep* sw = x->sw;
  int jobs = x->opts->jobs, next = 0, stop = 0;
  struct timespec tick;
  double tick_s = x->opts->tick_s > 0.01 ? x->opts->tick_s : 0.01;
  tick.tv_sec = (time_t)tick_s;
  tick.tv_nsec = (long)((tick_s - (double)tick.tv_sec) * 1e9);
  for (;;) {
    int sig;
    // keep every worker busy
    while (!stop && x->nrunning < jobs && next < sw->nruns) {
      int s = 0;
      if (x->state[next] != RUN_PENDING) {
        next++;
        continue;
      }
      while (slots[s].pid > 0) s++;
      start_run(x, next++, slots, s, oldmask);
    }
    if (x->nrunning == 0 && (stop || next >= sw->nruns)) break;
    // wait for a worker to end, a signal or the next tick
    sig = sigtimedwait(waitset, NULL, &tick);
    if ((sig == SIGINT || sig == SIGTERM) && x->opts->handle_signals) {
      int fwd = stop ? SIGKILL : sig;  // a second signal kills the workers
      if (!stop) stop = sig;
      for (int s = 0; s < jobs; s++)
        if (slots[s].pid > 0) kill(slots[s].pid, fwd);
      emit(x, CT_SWEEP_EV_STOP, -1, NULL);
    }
    for (int s = 0; s < jobs; s++) {
      int status;
      if (slots[s].pid > 0 && waitpid(slots[s].pid, &status, WNOHANG) == slots[s].pid)
        finish_run(x, &slots[s], status, stop != 0);
    }
    if (sig < 0 && errno == EAGAIN) emit(x, CT_SWEEP_EV_TICK, -1, NULL);
  }
  return stop;
}

// ---------------------------------------------------------------- results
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
static ct_status write_summary(const exec_ctx* x, const cJSON* runs, const char* path, char* err,
                               int err_sz) {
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
  st = write_shared(path, b.p ? b.p : "", b.n, err, err_sz);
  free(b.p);
  return st;
}

// DIR/metrics.json and DIR/summary.csv; strict: every run must have its result (a run.json
// that cannot be read then writes nothing and returns CT_ERR_IO)
static ct_status write_results(exec_ctx* x, int strict, char* err, int err_sz) {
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
      run_dir(x, i, dir, sizeof(dir));
      result = load_quiet(dir, "run.json");
      if (!cJSON_IsObject(result) && (strict || x->state[i] == RUN_OTHER_DONE)) {
        snprintf(err, (size_t)err_sz, "%s/run.json: cannot read the result", dir);
        cJSON_Delete(result);
        cJSON_Delete(entry);
        cJSON_Delete(root);
        return CT_ERR_IO;
      }
      if (!cJSON_IsObject(result)) {
        char msg[4300];
        snprintf(msg, sizeof(msg), "%s/run.json: cannot read the result", dir);
        if (x->state[i] == RUN_DONE) x->ndone--;
        if (x->state[i] == RUN_SKIPPED) x->nskipped--;
        x->nfinished--;
        set_failed(x, i, msg);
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
  st = write_json(path, root, 1, err, err_sz);
  if (st == CT_OK) {
    snprintf(path, sizeof(path), "%s/summary.csv", x->outdir);
    st = write_summary(x, runs, path, err, err_sz);
  }
  cJSON_Delete(root);
  return st;
}

// ---------------------------------------------------------------- the sweep
// number of runs of the whole sweep not finished in outdir; runs of other shards are checked
// on disk now (RUN_OTHER_DONE when finished); the first missing_sz indices go to missing
static int find_missing(exec_ctx* x, int* missing, int missing_sz) {
  int n = 0;
  for (int i = 0; i < x->sw->nruns; i++) {
    int s = x->state[i];
    if (s == RUN_OTHER && run_finished(x, i)) s = x->state[i] = RUN_OTHER_DONE;
    if (s == RUN_DONE || s == RUN_SKIPPED || s == RUN_OTHER_DONE) continue;
    if (missing && n < missing_sz) missing[n] = i;
    n++;
  }
  return n;
}

ct_status ct_sweep_execute(const ct_sweep* sw, const ct_sweep_exec_opts* opts,
                           const char* outdir, ct_sweep_stats* stats, char* err, int err_sz) {
  ct_sweep_exec_opts o = opts ? *opts : ct_default_sweep_exec_opts();
  exec_ctx x;
  worker* slots = NULL;
  char path[4200];
  ct_status st = CT_OK;
  sigset_t waitset, oldmask;
  struct sigaction sa, old_int, old_term, old_chld;
  int stop;
  memset(&x, 0, sizeof(x));
  memset(stats, 0, sizeof(*stats));
  if (o.jobs < 1) o.jobs = 1;
  if (o.shard < 0 || (o.shard > 0 && (o.nshards < 1 || o.shard > o.nshards))) {
    snprintf(err, (size_t)err_sz, "shard %d of %d: expected 1 <= shard <= nshards", o.shard,
             o.nshards);
    return CT_ERR_ARG;
  }
  x.sw = sw;
  x.opts = &o;
  x.outdir = outdir;
  x.t0 = now_s();
  x.state = (int*)calloc((size_t)sw->nruns, sizeof(int));
  x.error = (char**)calloc((size_t)sw->nruns, sizeof(char*));
  slots = (worker*)calloc((size_t)o.jobs, sizeof(worker));
  if (!x.state || !x.error || !slots) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", outdir);
    st = CT_ERR_NOMEM;
    goto end;
  }

  // the output directory, this sweep's config, no stale summary
  snprintf(path, sizeof(path), "%s/runs", outdir);
  if ((st = ct_mkdir_p(path, err, err_sz)) != CT_OK) goto end;
  snprintf(path, sizeof(path), "%s/sweep.json", outdir);
  if (sw->text)
    st = write_shared(path, sw->text, strlen(sw->text), err, err_sz);
  else
    st = write_json(path, sw->json, 1, err, err_sz);
  if (st != CT_OK) goto end;
  snprintf(path, sizeof(path), "%s/metrics.json", outdir);
  unlink(path);
  snprintf(path, sizeof(path), "%s/summary.csv", outdir);
  unlink(path);

  // runs of other shards are left alone; runs finished by an earlier sweep with the same
  // requested config are skipped
  for (int i = 0; i < sw->nruns; i++) {
    if (o.shard > 0 && !ct_sweep_in_shard(i, o.shard, o.nshards)) {
      x.state[i] = RUN_OTHER;
      continue;
    }
    x.ncall++;
    if (run_finished(&x, i)) {
      x.state[i] = RUN_SKIPPED;
      x.nskipped++;
      x.nfinished++;
    }
  }
  emit(&x, CT_SWEEP_EV_BEGIN, -1, NULL);

  // signals: blocked and taken with sigtimedwait, so that none is lost between checks
  sigemptyset(&waitset);
  sigaddset(&waitset, SIGCHLD);
  if (o.handle_signals) {
    sigaddset(&waitset, SIGINT);
    sigaddset(&waitset, SIGTERM);
  }
  sigprocmask(SIG_BLOCK, &waitset, &oldmask);
  memset(&sa, 0, sizeof(sa));
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = SIG_DFL;
  sigaction(SIGCHLD, &sa, &old_chld);  // SIG_IGN would reap the workers behind our back
  if (o.handle_signals) {
    // a handler (never called while blocked) so that an inherited SIG_IGN cannot drop them
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  stop = run_workers(&x, slots, &waitset, &oldmask);
  sigaction(SIGCHLD, &old_chld, NULL);
  if (o.handle_signals) {
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
  }
  sigprocmask(SIG_SETMASK, &oldmask, NULL);

  // the results: a whole sweep writes them (failed runs included); a shard only when every
  // run of the sweep is finished, which the last shard to finish sees
  if (stop) {
    stats->interrupted = stop;
    stats->nremaining = find_missing(&x, NULL, 0);
  } else if (o.shard == 0) {
    st = write_results(&x, 0, err, err_sz);
    stats->wrote_results = st == CT_OK;
    stats->nremaining = find_missing(&x, NULL, 0);
  } else {
    stats->nremaining = find_missing(&x, NULL, 0);
    if (stats->nremaining == 0) {
      st = write_results(&x, 1, err, err_sz);
      stats->wrote_results = st == CT_OK;
    }
  }

end:
  stats->nruns = x.ncall;
  stats->ndone = x.ndone;
  stats->nskipped = x.nskipped;
  stats->nfailed = x.nfailed;
  stats->wall_s = now_s() - x.t0;
  if (x.error)
    for (int i = 0; i < sw->nruns; i++) free(x.error[i]);
  free(x.error);
  free(x.state);
  free(slots);
  return st;
}

ct_status ct_sweep_merge(const ct_sweep* sw, const char* outdir, int* missing, int missing_sz,
                         int* nmissing, char* err, int err_sz) {
  exec_ctx x;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  int first[5];
  int n;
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
  // every run as one of another shard: checked on disk, never run
  for (int i = 0; i < sw->nruns; i++) x.state[i] = RUN_OTHER;
  n = find_missing(&x, first, 5);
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
    st = write_results(&x, 1, err, err_sz);
  }
  free(x.state);
  free((void*)x.error);
  return st;
}
