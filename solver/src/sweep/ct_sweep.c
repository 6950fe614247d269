// ct_sweep.c: the plan of a sweep (ct_sweep.h): the config read and checked, the product of
// its lists, the run ids, each run's config and the validation of every run before any runs.
// The worker pool is ct_sweep_pool.c, the result files ct_sweep_results.c.
#define _POSIX_C_SOURCE 200809L
#include "ct/sweep/ct_sweep.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ct/base/ct_cfg.h"
#include "ct/base/ct_hash.h"
#include "ct/exp/ct_run.h"

const ct_opt ct_sweep_options[] = {
    CT_OPT_DOC_ROW("name", NULL, "", "string: the sweep's name, copied into metrics.json; "
                   "default the file name without .json")
    CT_OPT_DOC_ROW("description", NULL, "", "string: free text for the reader (the report "
                   "shows it), not used")
    CT_OPT_DOC_ROW("base", "{}", "", "object: the run config every run starts from")
    CT_OPT_DOC_ROW("sweep", "{}", "", "object: dotted path -> non-empty list of values; the "
                   "Cartesian product, the first key outermost ({} a single run)")};
const int ct_sweep_noptions = CT_OPT_COUNT(ct_sweep_options);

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
  cJSON* json = ct_json_load_config(path, &text, err, err_sz);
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

#define CT_SWEEP_VALUE_MAX 40  // characters of a value in a run id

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

// a value's label before sanitising: its text, or for a path to a file (a string with a '/'
// whose last component has an extension: "../shared/data/mocap/clip.bvh") its file name
// without directory and extension, the way a user names the clip
static void value_label(char* out, int out_sz, const cJSON* v, int index) {
  const char *s = cJSON_IsString(v) ? v->valuestring : NULL, *base, *dot;
  base = s && strchr(s, '/') ? strrchr(s, '/') + 1 : NULL;
  dot = base ? strrchr(base, '.') : NULL;
  if (!dot || dot == base || !dot[1]) {
    value_text(out, out_sz, v, index);
    return;
  }
  snprintf(out, (size_t)out_sz, "%.*s", (int)(dot - base), base);
}

// the id part of value j of key k: the sanitised label, at most CT_SWEEP_VALUE_MAX characters;
// when the label is longer (kept to its start) or another value of the key has the same label
// (two clip.bvh in two directories), "+" and 6 hex digits of the value's full text follow it,
// so that no value is cut or merged silently
static void value_part(const ct_sweep* sw, int k, int j, char* out, int out_sz) {
  char raw[512], safe[512], other[512], full[512];
  int clash = 0, n = cJSON_GetArraySize(sw->list[k]);
  const cJSON* v = cJSON_GetArrayItem(sw->list[k], j);
  value_label(raw, (int)sizeof(raw), v, j);
  sanitize(safe, (int)sizeof(safe), raw);
  for (int m = 0; m < n && !clash; m++) {
    if (m == j) continue;
    value_label(other, (int)sizeof(other), cJSON_GetArrayItem(sw->list[k], m), m);
    sanitize(other, (int)sizeof(other), other);
    clash = !strcmp(other, safe);
  }
  if (clash || (int)strlen(safe) > CT_SWEEP_VALUE_MAX) {
    value_text(full, (int)sizeof(full), v, j);
    snprintf(out, (size_t)out_sz, "%.*s+%06llx", CT_SWEEP_VALUE_MAX - 7, safe,
             (unsigned long long)(ct_hash_str(CT_HASH_INIT, full) & 0xffffff));
  } else {
    snprintf(out, (size_t)out_sz, "%s", safe);
  }
}

void ct_sweep_run_id(const ct_sweep* sw, int i, char* id, int id_sz) {
  int n;
  if (id_sz <= 0) return;
  n = snprintf(id, (size_t)id_sz, "%0*d", sw->id_digits, i);
  for (int k = 0; k < sw->nkeys && n >= 0 && n < id_sz - 1; k++) {
    char part[CT_SWEEP_VALUE_MAX + 1];
    value_part(sw, k, ct_sweep_value_index(sw, i, k), part, (int)sizeof(part));
    n += snprintf(id + n, (size_t)(id_sz - n), "-%s=%s", sw->label[k], part);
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

// every run's config checked; before run i, i is written to progress (when >= 0)
static ct_status validate_runs(const ct_sweep* sw, int progress, char* err, int err_sz) {
  char msg[CT_ERR_MSG_SZ];
  ct_run_opts o = ct_default_run_opts();
  o.source = sw->source;
  o.quiet = 1;
  for (int i = 0; i < sw->nruns; i++) {
    ct_status st;
    cJSON* cfg;
    if (progress >= 0) {  // a record: 'P' and the run's index
      char rec[1 + sizeof(int)] = {'P'};
      memcpy(rec + 1, &i, sizeof(int));
      if (write(progress, rec, sizeof(rec)) != (ssize_t)sizeof(rec)) progress = -1;
    }
    if (!(cfg = ct_sweep_run_config(sw, i))) {
      snprintf(err, (size_t)err_sz, "%s: out of memory", sw->source);
      return CT_ERR_NOMEM;
    }
    msg[0] = 0;
    st = ct_run_validate(cfg, &o, msg, (int)sizeof(msg));
    cJSON_Delete(cfg);
    if (st != CT_OK) {
      if (!msg[0]) snprintf(msg, sizeof(msg), "%s: %s", sw->source, ct_strerror(st));
      sweep_error(sw, i, msg, err, err_sz);
      return st;
    }
  }
  return CT_OK;
}

ct_status ct_sweep_validate(const ct_sweep* sw, char* err, int err_sz) {
  return validate_runs(sw, -1, err, err_sz);
}

// the child's answer on the pipe: a record 'P' and a run's index (an int) as it starts each
// run, then 'R', the status (an int) and the message up to the end
ct_status ct_sweep_validate_isolated(const ct_sweep* sw, char* err, int err_sz) {
  int fd[2], status = 0, last = -1;
  size_t n = 0, cap = 0;
  char* buf = NULL;
  pid_t pid;
  ct_status st = CT_OK;
  if (pipe(fd) != 0) return ct_sweep_validate(sw, err, err_sz);
  fflush(NULL);
  if ((pid = fork()) < 0) {
    close(fd[0]), close(fd[1]);
    return ct_sweep_validate(sw, err, err_sz);
  }
  if (pid == 0) {  // the child: check, answer, leave without the parent's exit handlers
    char msg[CT_ERR_MSG_SZ] = "";
    int code;
    close(fd[0]);
    code = (int)validate_runs(sw, fd[1], msg, (int)sizeof(msg));
    if (write(fd[1], "R", 1) == 1 && write(fd[1], &code, sizeof(code)) == (ssize_t)sizeof(code) &&
        write(fd[1], msg, strlen(msg)) >= 0)
      _exit(0);
    _exit(3);
  }
  close(fd[1]);
  for (;;) {  // read everything up to the end of the pipe
    ssize_t got;
    if (n + 4096 > cap) {
      char* grown = (char*)realloc(buf, cap = cap ? 2 * cap : 65536);
      if (!grown) break;
      buf = grown;
    }
    got = read(fd[0], buf + n, cap - n - 1);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    n += (size_t)got;
  }
  close(fd[0]);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  {  // the indices, then the answer
    size_t k = 0;
    while (buf && k < n && buf[k] == 'P' && k + 1 + sizeof(int) <= n) {
      memcpy(&last, buf + k + 1, sizeof(int));
      k += 1 + sizeof(int);
    }
    if (buf && k < n && buf[k] == 'R' && k + 1 + sizeof(int) <= n && WIFEXITED(status) &&
        WEXITSTATUS(status) == 0) {
      int code;
      memcpy(&code, buf + k + 1, sizeof(int));
      st = (ct_status)code;
      buf[n] = 0;
      if (st != CT_OK) snprintf(err, (size_t)err_sz, "%s", buf + k + 1 + sizeof(int));
    } else {
      char id[CT_SWEEP_ID_SZ] = "?";
      if (last >= 0 && last < sw->nruns) ct_sweep_run_id(sw, last, id, (int)sizeof(id));
      if (WIFSIGNALED(status))
        snprintf(err, (size_t)err_sz,
                 "%s: checking the config of run %s ended the checker with signal %d (%s): a "
                 "defect of ct, not of the config; please report it with this sweep file",
                 sw->source, id, WTERMSIG(status), strsignal(WTERMSIG(status)));
      else
        snprintf(err, (size_t)err_sz, "%s: checking the config of run %s failed (exit %d)",
                 sw->source, id, WIFEXITED(status) ? WEXITSTATUS(status) : -1);
      st = CT_ERR_CONFIG;
    }
  }
  free(buf);
  return st;
}
