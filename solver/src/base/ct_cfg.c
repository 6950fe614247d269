#include "ct/base/ct_cfg.h"

#include "ct/base/ct_suggest.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void ct_cfg_begin(ct_cfg* c, const char* file, char* err, int err_sz) {
  c->file = file ? file : "<config>";
  c->err = err;
  c->err_sz = err_sz;
  c->failed = 0;
  if (err && err_sz > 0) err[0] = 0;
}

int ct_cfg_error(ct_cfg* c, const char* path, const char* fmt, ...) {
  char msg[512];
  va_list ap;
  if (c->failed) return 0;  // keep the first error
  va_start(ap, fmt);
  vsnprintf(msg, sizeof(msg), fmt, ap);
  va_end(ap);
  if (c->err && c->err_sz > 0) snprintf(c->err, (size_t)c->err_sz, "%s: %s: %s", c->file, path, msg);
  c->failed = 1;
  return 0;
}

// v in the fewest significant digits that read back to it (3600.0001, not 3600)
static const char* num_text(double v, char* buf, size_t sz) {
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, sz, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
  return buf;
}

static void obj_init(ct_cfg_obj* o, const cJSON* node, const char* path) {
  size_t n = strlen(path);
  o->node = node;
  if (n >= sizeof(o->path)) n = sizeof(o->path) - 1;
  memcpy(o->path, path, n);
  o->path[n] = 0;
  o->nknown = 0;
}

static void child_path(char* out, size_t sz, const ct_cfg_obj* o, const char* key) {
  // a path longer than the buffer is cut (messages only)
  if (snprintf(out, sz, "%s.%s", o->path, key) >= (int)sz) out[sz - 1] = 0;
}

void ct_cfg_accept(ct_cfg_obj* o, const char* key) {
  for (int i = 0; i < o->nknown; i++)
    if (!strcmp(o->known[i], key)) return;
  if (o->nknown < CT_CFG_MAX_KEYS) o->known[o->nknown++] = key;
}

// the item under key, marking it known; NULL when absent or when the object is absent
static const cJSON* get(ct_cfg* c, ct_cfg_obj* o, const char* key) {
  ct_cfg_accept(o, key);
  if (c->failed || !o->node) return NULL;
  return cJSON_GetObjectItemCaseSensitive(o->node, key);
}

int ct_cfg_root(ct_cfg* c, const cJSON* json, ct_cfg_obj* root) {
  obj_init(root, NULL, "$");
  if (!cJSON_IsObject(json)) return ct_cfg_error(c, "$", "expected a JSON object");
  root->node = json;
  return 1;
}

int ct_cfg_object(ct_cfg* c, ct_cfg_obj* parent, const char* key, ct_cfg_obj* child) {
  char path[256];
  const cJSON* it = get(c, parent, key);
  child_path(path, sizeof(path), parent, key);
  obj_init(child, NULL, path);
  if (c->failed) return 0;
  if (!it) return 1;
  if (!cJSON_IsObject(it)) return ct_cfg_error(c, path, "expected an object");
  child->node = it;
  return 1;
}

int ct_cfg_number(ct_cfg* c, ct_cfg_obj* o, const char* key, double* out, double lo, double hi) {
  char path[256];
  const cJSON* it = get(c, o, key);
  if (c->failed) return 0;
  if (!it) return 1;
  child_path(path, sizeof(path), o, key);
  if (!cJSON_IsNumber(it)) return ct_cfg_error(c, path, "expected a number");
  if (!isfinite(it->valuedouble) || it->valuedouble < lo || it->valuedouble > hi) {
    char v[32], a[32], b[32];
    return ct_cfg_error(c, path, "%s is out of range [%s, %s]", num_text(it->valuedouble, v, 32),
                        num_text(lo, a, 32), num_text(hi, b, 32));
  }
  *out = it->valuedouble;
  return 1;
}

int ct_cfg_int(ct_cfg* c, ct_cfg_obj* o, const char* key, int* out, int lo, int hi) {
  char path[256];
  const cJSON* it = get(c, o, key);
  if (c->failed) return 0;
  if (!it) return 1;
  child_path(path, sizeof(path), o, key);
  if (!cJSON_IsNumber(it) || it->valuedouble != floor(it->valuedouble))
    return ct_cfg_error(c, path, "expected an integer");
  if (it->valuedouble < lo || it->valuedouble > hi) {
    char v[32];
    return ct_cfg_error(c, path, "%s is out of range [%d, %d]", num_text(it->valuedouble, v, 32),
                        lo, hi);
  }
  *out = (int)it->valuedouble;
  return 1;
}

int ct_cfg_bool(ct_cfg* c, ct_cfg_obj* o, const char* key, int* out) {
  char path[256];
  const cJSON* it = get(c, o, key);
  if (c->failed) return 0;
  if (!it) return 1;
  child_path(path, sizeof(path), o, key);
  if (!cJSON_IsBool(it)) return ct_cfg_error(c, path, "expected true or false");
  *out = cJSON_IsTrue(it) ? 1 : 0;
  return 1;
}

int ct_cfg_string(ct_cfg* c, ct_cfg_obj* o, const char* key, char* out, int out_sz) {
  char path[256];
  const cJSON* it = get(c, o, key);
  if (c->failed) return 0;
  if (!it) return 1;
  child_path(path, sizeof(path), o, key);
  if (!cJSON_IsString(it)) return ct_cfg_error(c, path, "expected a string");
  if ((int)strlen(it->valuestring) >= out_sz)
    return ct_cfg_error(c, path, "string longer than %d characters", out_sz - 1);
  memcpy(out, it->valuestring, strlen(it->valuestring) + 1);
  return 1;
}

int ct_cfg_choice(ct_cfg* c, ct_cfg_obj* o, const char* key, const char* const* choices, int* out) {
  char path[256], list[512] = "";
  const cJSON* it = get(c, o, key);
  if (c->failed) return 0;
  if (!it) return 1;
  child_path(path, sizeof(path), o, key);
  if (!cJSON_IsString(it)) return ct_cfg_error(c, path, "expected a string");
  for (int i = 0; choices[i]; i++) {
    if (!strcmp(it->valuestring, choices[i])) {
      *out = i;
      return 1;
    }
    if (strlen(list) + strlen(choices[i]) + 4 < sizeof(list)) {
      if (i) strcat(list, ", ");
      strcat(list, choices[i]);
    }
  }
  return ct_cfg_error(c, path, "'%s' is not one of: %s", it->valuestring, list);
}

int ct_cfg_finish(ct_cfg* c, ct_cfg_obj* o) {
  const cJSON* it;
  if (c->failed) return 0;
  if (!o->node) return 1;
  cJSON_ArrayForEach(it, o->node) {
    int found = 0;
    for (int i = 0; i < o->nknown && !found; i++) found = !strcmp(o->known[i], it->string);
    if (!found) {
      char path[256];
      const char* near = ct_suggest(it->string, o->known, o->nknown);
      child_path(path, sizeof(path), o, it->string);
      if (near) return ct_cfg_error(c, path, "unknown key (did you mean '%s'?)", near);
      return ct_cfg_error(c, path, "unknown key");
    }
  }
  return 1;
}
