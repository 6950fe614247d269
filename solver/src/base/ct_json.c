// ct_json.c: JSON files in and out (ct_json.h).
#include "ct/base/ct_json.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_io.h"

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

// the message of a syntax error at end (buf: the len bytes of the file)
static void syntax_error(const char* path, const char* buf, size_t len, const char* end,
                         char* err, int err_sz) {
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
}

// the deepest nesting of arrays and objects in text (strings skipped)
static int max_depth(const char* text, size_t len) {
  int depth = 0, most = 0, in_str = 0;
  for (size_t i = 0; i < len; i++) {
    char ch = text[i];
    if (in_str) {
      if (ch == '\\') i++;
      else if (ch == '"') in_str = 0;
    } else if (ch == '"') {
      in_str = 1;
    } else if (ch == '[' || ch == '{') {
      if (++depth > most) most = depth;
    } else if (ch == ']' || ch == '}') {
      depth--;
    }
  }
  return most;
}

// JSON paths for messages: $.key, $[i]; a key that is not a plain name is quoted
static void path_key(char* path, size_t sz, size_t at, const char* key) {
  int plain = key[0] != 0;
  for (const char* p = key; *p && plain; p++)
    plain = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
            *p == '_' || *p == '-';
  if (at < sz) {
    if (plain) snprintf(path + at, sz - at, ".%s", key);
    else {
      size_t n = at;
      n += (size_t)snprintf(path + n, sz - n, "[\"");
      for (const char* p = key; *p && n + 8 < sz; p++)
        n += (size_t)snprintf(path + n, sz - n, (unsigned char)*p < 32 || *p == '"' || *p == '\\'
                                                    ? "\\u%04x" : "%c", (unsigned char)*p);
      if (n < sz) snprintf(path + n, sz - n, "\"]");
    }
  }
}

typedef struct keyref_ {
  const char* key;
  int index;
} keyref;

static int cmp_keyref(const void* a, const void* b) {
  const keyref *x = (const keyref*)a, *y = (const keyref*)b;
  int c = strcmp(x->key, y->key);
  return c ? c : (x->index > y->index) - (x->index < y->index);
}

// the index of the first member of object o whose key an earlier member has (-1: none)
static int first_duplicate(const cJSON* o, int n) {
  const cJSON* it;
  int i = 0, dup = -1;
  keyref* ks;
  if (n < 2) return -1;
  if (n <= 16) {  // small objects, the usual case: pairwise
    const cJSON* a;
    for (a = o->child, i = 0; a; a = a->next, i++) {
      for (it = o->child; it != a; it = it->next)
        if (!strcmp(it->string, a->string)) return i;
    }
    return -1;
  }
  if (!(ks = (keyref*)malloc(sizeof(keyref) * (size_t)n))) return -2;
  cJSON_ArrayForEach(it, o) {
    ks[i].key = it->string;
    ks[i].index = i;
    i++;
  }
  qsort(ks, (size_t)n, sizeof(keyref), cmp_keyref);
  for (i = 1; i < n; i++)
    if (!strcmp(ks[i].key, ks[i - 1].key) && (dup < 0 || ks[i].index < dup)) dup = ks[i].index;
  free(ks);
  return dup;
}

// a duplicate key anywhere under node: 0 with its path in path, else 1 (-1: out of memory)
static int no_duplicates(const cJSON* node, char* path, size_t sz) {
  size_t at = strlen(path);
  const cJSON* it;
  int i = 0, n = 0, r;
  if (!cJSON_IsObject(node) && !cJSON_IsArray(node)) return 1;
  cJSON_ArrayForEach(it, node) n++;
  if (cJSON_IsObject(node)) {
    int dup = first_duplicate(node, n);
    if (dup == -2) return -1;
    if (dup >= 0) {
      for (it = node->child; dup > 0; it = it->next) dup--;
      path_key(path, sz, at, it->string);
      return 0;
    }
  }
  cJSON_ArrayForEach(it, node) {
    if (cJSON_IsObject(node)) path_key(path, sz, at, it->string);
    else if (at < sz) snprintf(path + at, sz - at, "[%d]", i);
    if ((r = no_duplicates(it, path, sz)) != 1) return r;
    path[at < sz ? at : sz - 1] = 0;
    i++;
  }
  return 1;
}

cJSON* ct_json_parse(const char* text, size_t len, const char* name, char* err, int err_sz) {
  const char* end = NULL;
  cJSON* json;
  char* buf;
  if (memchr(text, 0, len)) {
    snprintf(err, (size_t)err_sz, "%s: not a JSON text (contains a NUL byte)", name);
    return NULL;
  }
  // a UTF-8 byte order mark may start the text (RFC 8259, 8.1: a parser may ignore it)
  if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3)) {
    text += 3;
    len -= 3;
  }
  // cJSON reads up to a NUL: parse a terminated copy
  if (!(buf = (char*)malloc(len + 1))) {
    snprintf(err, (size_t)err_sz, "%s: out of memory for %zu bytes", name, len + 1);
    return NULL;
  }
  memcpy(buf, text, len);
  buf[len] = 0;
  json = cJSON_ParseWithOpts(buf, &end, 1);
  if (!json) {
    int depth = max_depth(buf, len);
    if (depth > CJSON_NESTING_LIMIT)
      snprintf(err, (size_t)err_sz,
               "%s: arrays and objects nested %d deep, deeper than the %d levels JSON is read to",
               name, depth, CJSON_NESTING_LIMIT);
    else
      syntax_error(name, buf, len, end, err, err_sz);
  } else {
    // a key given twice: JSON readers disagree on which one holds (cJSON the first, Python
    // and jq the last), so the text has no one meaning
    char path[512] = "$";
    int r = no_duplicates(json, path, sizeof(path));
    if (r != 1) {
      if (r == 0)
        snprintf(err, (size_t)err_sz, "%s: %s: key given twice in the same object", name, path);
      else
        snprintf(err, (size_t)err_sz, "%s: out of memory", name);
      cJSON_Delete(json);
      json = NULL;
    }
  }
  free(buf);
  return json;
}

cJSON* ct_json_load(const char* path, char** text, char* err, int err_sz) {
  return ct_json_load_max(path, 0, NULL, text, err, err_sz);
}

cJSON* ct_json_load_max(const char* path, size_t max_bytes, const char* what, char** text,
                        char* err, int err_sz) {
  size_t len = 0;
  cJSON* json;
  char* buf = ct_read_file_max(path, max_bytes, what, &len, err, err_sz);
  if (text) *text = NULL;
  if (!buf) return NULL;
  json = ct_json_parse(buf, len, path, err, err_sz);
  if (json && text)
    *text = buf;
  else
    free(buf);
  return json;
}

cJSON* ct_json_load_config(const char* path, char** text, char* err, int err_sz) {
  return ct_json_load_max(path, CT_JSON_CONFIG_MAX_BYTES, "a config", text, err, err_sz);
}

ct_status ct_json_write(const char* path, const cJSON* json, int shared, char* err, int err_sz) {
  ct_status st;
  size_t n;
  char* buf;
  char* text = cJSON_Print(json);
  if (!text) {
    snprintf(err, (size_t)err_sz, "%s: out of memory", path);
    return CT_ERR_NOMEM;
  }
  n = strlen(text);
  buf = (char*)malloc(n + 2);
  if (!buf) {
    cJSON_free(text);
    snprintf(err, (size_t)err_sz, "%s: out of memory", path);
    return CT_ERR_NOMEM;
  }
  memcpy(buf, text, n);
  buf[n] = '\n';
  buf[n + 1] = 0;
  cJSON_free(text);
  st = shared ? ct_write_atomic_shared(path, buf, n + 1, err, err_sz)
              : ct_write_atomic(path, buf, n + 1, err, err_sz);
  free(buf);
  return st;
}
