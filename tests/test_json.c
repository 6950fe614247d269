// test_json.c: JSON files in and out (ct_json.h): syntax errors located by file, line and
// column, the raw text handed back, files that are not JSON texts, and the formatted,
// newline-terminated atomic write.
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct_test.h"

// write text (len bytes) to dir/name, path into path
static void put(const char* dir, const char* name, const char* text, size_t len, char* path,
                size_t path_sz) {
  char err[512];
  snprintf(path, path_sz, "%s/%s", dir, name);
  CT_CHECK(ct_write_atomic(path, text, len, err, (int)sizeof(err)) == CT_OK);
}

// load dir/name holding text; returns 1 when it fails with a message containing expected
static int fails_with(const char* dir, const char* name, const char* text, const char* expected) {
  char path[512], err[512] = "";
  char* raw = (char*)"untouched";
  cJSON* json;
  put(dir, name, text, strlen(text), path, sizeof(path));
  json = ct_json_load(path, &raw, err, (int)sizeof(err));
  if (json || raw != NULL || !strstr(err, expected)) {
    fprintf(stderr, "  %s: got '%s', expected '%s'\n", name, err, expected);
    cJSON_Delete(json);
    return 0;
  }
  return 1;
}

static void test_load(const char* dir) {
  char path[512], err[512];
  char* text = NULL;
  cJSON* json;
  // syntax errors: file, 1-based line and column, an excerpt or the end of file
  CT_CHECK(fails_with(dir, "near.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n",
                      "near.json: line 3, column 8: invalid JSON near '  \"b\": ]'"));
  CT_CHECK(fails_with(dir, "eof.json", "{\"a\": ", "eof.json: line 1, column 7: invalid JSON "
                                                   "(unexpected end of file after '{\"a\": ')"));
  CT_CHECK(fails_with(dir, "empty.json", "", "empty.json: line 1, column 1: invalid JSON "
                                             "(unexpected end of file)"));
  CT_CHECK(fails_with(dir, "trail.json", "{} x", "trail.json: line 1, column 4: invalid JSON"));
  CT_CHECK(fails_with(dir, "ctl.json", "{\"a\": \x01}", "near '{\"a\": ?}'"));
  // a NUL byte: not a JSON text (cJSON would stop at it and accept the prefix)
  put(dir, "nul.json", "{}\0{", 4, path, sizeof(path));
  CT_CHECK(ct_json_load(path, NULL, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, "nul.json: not a JSON text (contains a NUL byte)") != NULL);
  // a missing file: named, with the reason
  snprintf(path, sizeof(path), "%s/missing.json", dir);
  CT_CHECK(ct_json_load(path, NULL, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, "missing.json: cannot open") != NULL);
  // a good file, its raw text handed back byte for byte
  put(dir, "good.json", "{\"a\": [1, 2],\n \"b\": \"x\"}\n", 25, path, sizeof(path));
  json = ct_json_load(path, &text, err, (int)sizeof(err));
  CT_CHECK(json != NULL && cJSON_GetArraySize(cJSON_GetObjectItem(json, "a")) == 2);
  CT_CHECK(text != NULL && !strcmp(text, "{\"a\": [1, 2],\n \"b\": \"x\"}\n"));
  cJSON_Delete(json);
  free(text);
}

static void test_write(const char* dir) {
  char path[512], err[512];
  char *back, *expect;
  size_t len = 0;
  cJSON* json = cJSON_Parse("{\"name\": \"w\", \"runs\": [{\"id\": \"0000\", \"v\": 0.5}]}");
  CT_CHECK(json != NULL);
  expect = cJSON_Print(json);
  for (int shared = 0; shared < 2; shared++) {
    snprintf(path, sizeof(path), "%s/w%d.json", dir, shared);
    CT_CHECK(ct_json_write(path, json, shared, err, (int)sizeof(err)) == CT_OK);
    back = ct_read_file(path, &len, err, (int)sizeof(err));
    // cJSON_Print's text and one newline, nothing else
    CT_CHECK(back != NULL && len == strlen(expect) + 1 && !strncmp(back, expect, len - 1) &&
             back[len - 1] == '\n');
    free(back);
  }
  cJSON_free(expect);
  snprintf(path, sizeof(path), "%s/none/w.json", dir);
  err[0] = 0;
  CT_CHECK(ct_json_write(path, json, 0, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "none/w.json: cannot write") != NULL);
  cJSON_Delete(json);
  // no temporary file left
  {
    int n = 0;
    struct dirent* e;
    DIR* d = opendir(dir);
    while (d && (e = readdir(d)) != NULL) n += strstr(e->d_name, ".tmp.") != NULL;
    if (d) closedir(d);
    CT_CHECK(n == 0);
  }
}

// a key given twice in one object is an error at its JSON path (readers disagree on which one
// holds: cJSON the first, Python and jq the last); the same key in two objects is not
static void test_duplicates(const char* dir) {
  char big[4096], path[512], err[512];
  int n;
  cJSON* json;
  CT_CHECK(fails_with(dir, "dup.json", "{\"duration\": 1.0, \"duration\": 2.0}",
                      "dup.json: $.duration: key given twice in the same object"));
  CT_CHECK(fails_with(dir, "dup2.json", "{\"coach\": {\"bvh_map\": {\"pelvis\": \"a\", \"x\": 1, "
                      "\"pelvis\": \"b\"}}}", "dup2.json: $.coach.bvh_map.pelvis: key given twice"));
  CT_CHECK(fails_with(dir, "dup3.json", "{\"runs\": [{}, {\"a\": 1, \"a\": 1}]}",
                      "dup3.json: $.runs[1].a: key given twice"));
  CT_CHECK(fails_with(dir, "dup4.json", "{\"a b\": 1, \"a b\": 2}", "dup4.json: $[\"a b\"]: key given"));
  // a large object (sorted, not pairwise): the first key that repeats an earlier one, in order
  n = snprintf(big, sizeof(big), "{");
  for (int i = 0; i < 200; i++) n += snprintf(big + n, sizeof(big) - (size_t)n, "\"k%d\": %d, ", i, i);
  snprintf(big + n, sizeof(big) - (size_t)n, "\"k150\": 0, \"k20\": 0}");
  CT_CHECK(n < (int)sizeof(big) - 40);
  CT_CHECK(fails_with(dir, "dup5.json", big, "dup5.json: $.k150: key given twice"));
  // the same key in sibling and nested objects is fine
  put(dir, "nodup.json", "{\"a\": {\"a\": 1}, \"b\": {\"a\": 2}, \"c\": [{\"a\": 1}, {\"a\": 2}]}", 57,
      path, sizeof(path));
  json = ct_json_load(path, NULL, err, (int)sizeof(err));
  CT_CHECK(json != NULL);
  cJSON_Delete(json);
}

// nesting past cJSON's limit is said as such; a byte order mark is skipped; a directory named
static void test_odd_texts(const char* dir) {
  static char deep[5000];
  char path[512], err[512];
  cJSON* json;
  int n = 0;
  for (int i = 0; i < 1500; i++) deep[n++] = '[';
  for (int i = 0; i < 1500; i++) deep[n++] = ']';
  deep[n] = 0;
  CT_CHECK(fails_with(dir, "deep.json", deep, "deep.json: arrays and objects nested 1500 deep, "
                      "deeper than the 1000 levels JSON is read to"));
  // brackets inside strings are not nesting: an ordinary syntax error
  CT_CHECK(fails_with(dir, "strs.json", "{\"a\": \"[[[[[[\" x}", "strs.json: line 1, column 16: invalid JSON"));
  put(dir, "bom.json", "\xEF\xBB\xBF{\"a\": 1}", 11, path, sizeof(path));
  json = ct_json_load(path, NULL, err, (int)sizeof(err));
  CT_CHECK(json != NULL && cJSON_GetObjectItem(json, "a") && cJSON_GetObjectItem(json, "a")->valueint == 1);
  cJSON_Delete(json);
  err[0] = 0;
  CT_CHECK(ct_json_load(dir, NULL, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, ": cannot read: is a directory") != NULL);
  // a config larger than a config can be: refused before it is parsed
  snprintf(path, sizeof(path), "%s/big.json", dir);
  {
    FILE* fp = fopen(path, "w");
    CT_CHECK(fp != NULL);
    if (fp) {
      fputs("{\"a\": [", fp);
      for (size_t i = 0; i < CT_JSON_CONFIG_MAX_BYTES / 2; i++) fputs("0,", fp);
      fputs("0]}", fp);
      fclose(fp);
    }
  }
  err[0] = 0;
  CT_CHECK(ct_json_load_config(path, NULL, err, (int)sizeof(err)) == NULL);
  // 7 + 2 x 2097152 + 3 bytes
  CT_CHECK(strstr(err, "big.json: 4194314 bytes, more than a config can be (4194304 bytes)") != NULL);
  json = ct_json_load(path, NULL, err, (int)sizeof(err));  // no bound: read
  CT_CHECK(json != NULL && cJSON_GetArraySize(cJSON_GetObjectItem(json, "a")) == 2097153);
  cJSON_Delete(json);
}

int main(void) {
  char tmpl[] = "/tmp/ct_test_json_XXXXXX", cmd[600];
  char* dir = mkdtemp(tmpl);
  CT_CHECK(dir != NULL);
  if (dir) {
    test_load(dir);
    test_write(dir);
    test_duplicates(dir);
    test_odd_texts(dir);
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
    CT_CHECK(system(cmd) == 0);
  }
  return ct_test_finish("test_json");
}
