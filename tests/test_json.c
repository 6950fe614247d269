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

int main(void) {
  char tmpl[] = "/tmp/ct_test_json_XXXXXX", cmd[600];
  char* dir = mkdtemp(tmpl);
  CT_CHECK(dir != NULL);
  if (dir) {
    test_load(dir);
    test_write(dir);
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
    CT_CHECK(system(cmd) == 0);
  }
  return ct_test_finish("test_json");
}
