// test_sweep.c: sweep configs, the product, run ids, validation messages and execution
// with resume (ct_sweep.h), on the selftest experiment.
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/base/ct_hash.h"
#include "ct/base/ct_io.h"
#include "ct/exp/ct_run.h"
#include "ct/sweep/ct_sweep.h"
#include "ct_test.h"

// parse a sweep from JSON text; returns the status, err filled
static ct_status parse_text(ct_sweep* sw, const char* text, char* err, int err_sz) {
  cJSON* json = cJSON_Parse(text);
  ct_status st;
  if (!json) {
    snprintf(err, (size_t)err_sz, "test: bad JSON in the test itself");
    memset(sw, 0, sizeof(*sw));
    return CT_ERR_ARG;
  }
  st = ct_sweep_parse(sw, json, "t.json", err, err_sz);
  cJSON_Delete(json);
  return st;
}

static double number_at(const cJSON* obj, const char* a, const char* b) {
  const cJSON* x = cJSON_GetObjectItemCaseSensitive(obj, a);
  if (b) x = cJSON_GetObjectItemCaseSensitive(x, b);
  return cJSON_IsNumber(x) ? x->valuedouble : -12345.0;
}

// ---------------------------------------------------------------- product, ids, configs
static void test_product(void) {
  char err[1024], id[CT_SWEEP_ID_SZ];
  ct_sweep sw;
  cJSON *cfg, *params;
  const char* text =
      "{\"name\": \"prod\", \"base\": {\"experiment\": \"selftest\", \"c\": 1, \"x\": {\"k\": 0}},"
      " \"sweep\": {\"x.a\": [1, 2], \"b\": [3, 4.5, 5e-7], \"y.z.a\": [\"p q\", \"r/s\"]}}";
  CT_CHECK(parse_text(&sw, text, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(sw.nkeys == 3);
  CT_CHECK(sw.nruns == 12);
  CT_CHECK(!strcmp(sw.name, "prod"));
  // first key outermost, last key fastest
  CT_CHECK(ct_sweep_value_index(&sw, 0, 0) == 0 && ct_sweep_value_index(&sw, 0, 2) == 0);
  CT_CHECK(ct_sweep_value_index(&sw, 1, 2) == 1 && ct_sweep_value_index(&sw, 1, 1) == 0);
  CT_CHECK(ct_sweep_value_index(&sw, 2, 1) == 1 && ct_sweep_value_index(&sw, 2, 0) == 0);
  CT_CHECK(ct_sweep_value_index(&sw, 6, 0) == 1 && ct_sweep_value_index(&sw, 6, 1) == 0);
  CT_CHECK(ct_sweep_value_index(&sw, 11, 0) == 1 && ct_sweep_value_index(&sw, 11, 1) == 2 &&
           ct_sweep_value_index(&sw, 11, 2) == 1);
  // ids: "a" appears twice as a last component, so those keys keep their full path
  ct_sweep_run_id(&sw, 0, id, (int)sizeof(id));
  CT_CHECK(!strcmp(id, "0000-x.a=1-b=3-y.z.a=p_q"));
  ct_sweep_run_id(&sw, 11, id, (int)sizeof(id));
  CT_CHECK(!strcmp(id, "0011-x.a=2-b=5e-07-y.z.a=r_s"));
  ct_sweep_run_id(&sw, 3, id, (int)sizeof(id));
  CT_CHECK(!strcmp(id, "0003-x.a=1-b=4.5-y.z.a=r_s"));
  // a small id buffer truncates safely
  ct_sweep_run_id(&sw, 3, id, 8);
  CT_CHECK(strlen(id) == 7);

  CT_CHECK(strlen(id) == 7);
  // the full config: base kept, existing and new intermediate objects
  cfg = ct_sweep_run_config(&sw, 11);
  CT_CHECK(cfg != NULL);
  CT_CHECK(number_at(cfg, "c", NULL) == 1);
  CT_CHECK(number_at(cfg, "x", "k") == 0);
  CT_CHECK(number_at(cfg, "x", "a") == 2);
  CT_CHECK(number_at(cfg, "b", NULL) == 5e-7);
  {
    const cJSON* z = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(cfg, "y"), "z"), "a");
    CT_CHECK(cJSON_IsString(z) && !strcmp(z->valuestring, "r/s"));
  }
  cJSON_Delete(cfg);
  // the base itself is left unchanged
  CT_CHECK(cJSON_GetObjectItemCaseSensitive(sw.base, "b") == NULL);
  params = ct_sweep_run_params(&sw, 11);
  CT_CHECK(cJSON_GetArraySize(params) == 3);
  CT_CHECK(number_at(params, "x.a", NULL) == 2);
  CT_CHECK(!strcmp(cJSON_GetArrayItem(params, 2)->string, "y.z.a"));
  cJSON_Delete(params);
  ct_sweep_free(&sw);

  // no sweep at all: one run, the base; default name from the file name
  CT_CHECK(parse_text(&sw, "{\"base\": {\"experiment\": \"selftest\"}}", err, (int)sizeof(err)) ==
           CT_OK);
  CT_CHECK(sw.nruns == 1 && sw.nkeys == 0 && !strcmp(sw.name, "t"));
  ct_sweep_run_id(&sw, 0, id, (int)sizeof(id));
  CT_CHECK(!strcmp(id, "0000"));
  ct_sweep_free(&sw);

  // wider index for large products
  CT_CHECK(parse_text(&sw,
                      "{\"sweep\": {\"a\": [0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,"
                      "20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,40,41,42,43,44,"
                      "45,46,47,48,49,50,51,52,53,54,55,56,57,58,59,60,61,62,63,64,65,66,67,68,69,"
                      "70,71,72,73,74,75,76,77,78,79,80,81,82,83,84,85,86,87,88,89,90,91,92,93,94,"
                      "95,96,97,98,99,100], \"b\": [0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,"
                      "19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,40,41,42,43,"
                      "44,45,46,47,48,49,50,51,52,53,54,55,56,57,58,59,60,61,62,63,64,65,66,67,68,"
                      "69,70,71,72,73,74,75,76,77,78,79,80,81,82,83,84,85,86,87,88,89,90,91,92,93,"
                      "94,95,96,97,98,99]}}",
                      err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(sw.nruns == 10100 && sw.id_digits == 5);
  ct_sweep_run_id(&sw, 10099, id, (int)sizeof(id));
  CT_CHECK(!strcmp(id, "10099-a=100-b=99"));
  ct_sweep_free(&sw);
}

// run ids of paths (docs/experiments.md, "Run ids")
static void test_path_ids(void) {
  char err[1024], id[CT_SWEEP_ID_SZ];
  ct_sweep sw;
  // a clip's label is its file name without directory and extension; two clip.bvh in
  // two directories get a hash of their full path each (they were cut to the same 40
  // characters mid-name, "_work_some_long_directory_name_for_clip"); a long value keeps
  // its start, "+" and a hash, never cut silently
  CT_CHECK(parse_text(&sw, "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"coach.bvh\": ["
                      "\"/work/some/long/directory/name/for/clips/a/clip.bvh\", "
                      "\"/work/some/long/directory/name/for/clips/b/clip.bvh\", "
                      "\"../shared/data/mocap/cmu_131_01_start_walk_stop.bvh\"], \"note\": "
                      "[\"a value much longer than forty characters, cut before\"]}}",
                      err, (int)sizeof(err)) == CT_OK);
  {
    char id1[CT_SWEEP_ID_SZ], id2[CT_SWEEP_ID_SZ], want[CT_SWEEP_ID_SZ];
    char h[CT_HASH_TEXT_SZ];
    const char* note = "a_value_much_longer_than_forty_ch+";  // 33 + 1 + 6 = 40
    ct_sweep_run_id(&sw, 0, id1, (int)sizeof(id1));
    ct_sweep_run_id(&sw, 1, id2, (int)sizeof(id2));
    ct_hash_text(ct_hash_str(CT_HASH_INIT, "/work/some/long/directory/name/for/clips/a/clip.bvh"), h);
    snprintf(want, sizeof(want), "0000-bvh=clip+%.6s-note=", h + 8 + 10);
    CT_CHECK(!strncmp(id1, want, strlen(want)));
    CT_CHECK(!strncmp(id2, "0001-bvh=clip+", 14) && strcmp(id1, id2) != 0);
    CT_CHECK(strstr(id1, note) && strlen(strstr(id1, note)) == strlen(note) + 6);
    ct_sweep_run_id(&sw, 2, id, (int)sizeof(id));
    CT_CHECK(!strncmp(id, "0002-bvh=cmu_131_01_start_walk_stop-note=", 41));
    printf("ids of paths: %s, %s, %s\n", id1, id2, id);
  }
  ct_sweep_free(&sw);
}

// ---------------------------------------------------------------- structure errors
static void expect_parse_error(const char* text, const char* expect) {
  char err[1024];
  ct_sweep sw;
  ct_status st = parse_text(&sw, text, err, (int)sizeof(err));
  CT_CHECK(st == CT_ERR_CONFIG);
  if (st == CT_ERR_CONFIG && !strstr(err, expect))
    fprintf(stderr, "  got '%s', expected '%s'\n", err, expect);
  CT_CHECK(strstr(err, expect) != NULL);
  ct_sweep_free(&sw);
}

static void test_structure_errors(void) {
  expect_parse_error("[1]", "t.json: $: expected a JSON object");
  expect_parse_error("{\"sweep\": {\"a\": []}}", "t.json: $.sweep.a: expected a non-empty list");
  expect_parse_error("{\"sweep\": {\"a\": 3}}", "t.json: $.sweep.a: expected a non-empty list");
  expect_parse_error("{\"sweep\": [1]}", "t.json: $.sweep: expected an object");
  expect_parse_error("{\"base\": 1}", "t.json: $.base: expected an object");
  expect_parse_error("{\"name\": 1}", "t.json: $.name: expected a string");
  expect_parse_error("{\"name\": \"\"}", "t.json: $.name: empty name");
  expect_parse_error("{\"swep\": {}}", "t.json: $.swep: unknown key");
  expect_parse_error("{\"sweep\": {\"a.\": [1]}}", "t.json: $.sweep.a.: not a dotted path");
  expect_parse_error("{\"sweep\": {\"a..b\": [1]}}", "t.json: $.sweep.a..b: not a dotted path");
  expect_parse_error("{\"sweep\": {\"a\": [1], \"a.b\": [2]}}",
                     "t.json: $.sweep.a.b: overlaps the sweep key 'a'");
  expect_parse_error("{\"sweep\": {\"a.b\": [1], \"a\": [2]}}",
                     "t.json: $.sweep.a: overlaps the sweep key 'a.b'");
  expect_parse_error("{\"sweep\": {\"a\": [1], \"a\": [2]}}", "t.json: $.sweep.a: duplicate");
  expect_parse_error("{\"base\": {\"x\": {\"y\": 1}}, \"sweep\": {\"x.y.z\": [1]}}",
                     "t.json: $.sweep.x.y.z: $.base.x.y is not an object");
  expect_parse_error("{\"sweep\": {\"a\": [1,2,3,4,5,6,7,8,9,10], \"b\": [1,2,3,4,5,6,7,8,9,10],"
                     " \"c\": [1,2,3,4,5,6,7,8,9,10], \"d\": [1,2,3,4,5,6,7,8,9,10],"
                     " \"e\": [1,2,3,4,5,6,7,8,9,10], \"f\": [1, 2]}}",
                     "t.json: $.sweep: more than 100000 runs");
}

// ---------------------------------------------------------------- validation of every run
static void expect_invalid(const char* text, const char* expect) {
  char err[1024];
  ct_sweep sw;
  CT_CHECK(parse_text(&sw, text, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_validate(&sw, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  if (!strstr(err, expect)) fprintf(stderr, "  got '%s', expected '%s'\n", err, expect);
  CT_CHECK(strstr(err, expect) != NULL);
  ct_sweep_free(&sw);
}

static void test_validation(void) {
  char err[1024];
  ct_sweep sw;
  const char* ok = "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [1, 2],"
                   " \"b\": [0, 1, 2]}}";
  CT_CHECK(parse_text(&sw, ok, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_validate(&sw, err, (int)sizeof(err)) == CT_OK);
  ct_sweep_free(&sw);
  // a bad value of a list: its index, whatever run meets it first
  expect_invalid("{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [1, 2],"
                 " \"sleep_s\": [0, 1, 100]}}",
                 "t.json: $.sweep.sleep_s[2]: 100 is out of range");
  expect_invalid("{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [1, \"x\"]}}",
                 "t.json: $.sweep.a[1]: expected a number");
  expect_invalid("{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"experiment\":"
                 " [\"selftest\", \"nope\"]}}",
                 "t.json: $.sweep.experiment[1]: 'nope' is not one of");
  // keys the experiment does not know
  expect_invalid("{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"d\": [1]}}",
                 "t.json: $.sweep.d: unknown key");
  expect_invalid("{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"coach.speed\": [1]}}",
                 "t.json: $.sweep.coach.speed: unknown key");
  // problems of the base
  expect_invalid("{\"base\": {\"experiment\": \"selftest\", \"q\": 1}, \"sweep\": {\"a\": [1]}}",
                 "t.json: $.base.q: unknown key");
  expect_invalid("{\"base\": {\"experiment\": \"selftest\", \"b\": true}}",
                 "t.json: $.base.b: expected a number");
}

// an experiment whose config check crashes on "a": 2 (a defect of the check, as a frame time
// of 1e-10 once was): the isolated check names the run instead of taking the sweep down
static int crash_read(ct_cfg* c, ct_cfg_obj* root, void* def) {
  double a = 0;
  (void)def;
  ct_cfg_number(c, root, "a", &a, -10, 10);
  if (a == 2) raise(SIGSEGV);
  return !c->failed;
}

static ct_status crash_run(const void* def, const char* outdir, int quiet, ct_run_output* out,
                           char* err, int err_sz) {
  (void)def, (void)outdir, (void)quiet, (void)out;
  snprintf(err, (size_t)err_sz, "not run");
  return CT_ERR_ARG;
}

static void test_validation_isolated(void) {
  static const ct_experiment crash = {"crash_check", 1, crash_read, crash_run, NULL, NULL};
  char err[CT_ERR_MSG_SZ];
  ct_sweep sw;
  CT_CHECK(ct_run_register_experiment(&crash) == CT_OK);
  CT_CHECK(parse_text(&sw, "{\"base\": {\"experiment\": \"crash_check\"}, \"sweep\": {\"a\": [1, 2, 3]}}",
                      err, (int)sizeof(err)) == CT_OK);
  err[0] = 0;
  CT_CHECK(ct_sweep_validate_isolated(&sw, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  // signal 11; 6 under AddressSanitizer with abort_on_error, which catches the SIGSEGV
  CT_CHECK(strstr(err, "t.json: checking the config of run 0001-a=2 ended the checker with signal ") != NULL);
  CT_CHECK(strstr(err, "signal 11 (") || strstr(err, "signal 6 ("));
  if (!strstr(err, "signal")) fprintf(stderr, "  got '%s'\n", err);
  ct_sweep_free(&sw);
  // more runs than one byte counts (a run index's bytes once read as the answer's tag 'R',
  // 82): a good sweep of 300 runs, and one with a bad value in run 200
  for (int bad = 0; bad < 2; bad++) {
    char text[2600];
    int n = snprintf(text, sizeof(text), "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [");
    for (int i = 0; i < 300; i++)
      n += snprintf(text + n, sizeof(text) - (size_t)n, bad && i == 200 ? "%s\"x\"" : "%s%d",
                    i ? ", " : "", i % 7);
    snprintf(text + n, sizeof(text) - (size_t)n, "]}}");
    CT_CHECK(parse_text(&sw, text, err, (int)sizeof(err)) == CT_OK);
    err[0] = 0;
    CT_CHECK(ct_sweep_validate_isolated(&sw, err, (int)sizeof(err)) == (bad ? CT_ERR_CONFIG : CT_OK));
    if (bad) CT_CHECK(strstr(err, "t.json: $.sweep.a[200]: expected a number") != NULL);
    if (bad && !strstr(err, "expected a number")) fprintf(stderr, "  got '%s'\n", err);
    ct_sweep_free(&sw);
  }
  // the isolated check gives the in-process check's answers: a good sweep, a bad value
  CT_CHECK(parse_text(&sw, "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [1, 2]}}",
                      err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_validate_isolated(&sw, err, (int)sizeof(err)) == CT_OK);
  ct_sweep_free(&sw);
  CT_CHECK(parse_text(&sw, "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [1, \"x\"]}}",
                      err, (int)sizeof(err)) == CT_OK);
  err[0] = 0;
  CT_CHECK(ct_sweep_validate_isolated(&sw, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  CT_CHECK(strstr(err, "t.json: $.sweep.a[1]: expected a number") != NULL);
  ct_sweep_free(&sw);
}

// ---------------------------------------------------------------- JSON files
static void test_json_load(const char* dir) {
  char path[512], err[512];
  cJSON* json;
  char* text = NULL;
  snprintf(path, sizeof(path), "%s/bad.json", dir);
  const char* bad = "{\n  \"a\": 1,\n  \"b\": ]\n}\n";
  CT_CHECK(ct_write_atomic(path, bad, strlen(bad), err, (int)sizeof(err)) == CT_OK);
  json = ct_json_load(path, NULL, err, (int)sizeof(err));
  CT_CHECK(json == NULL);
  CT_CHECK(strstr(err, "bad.json: line 3, column") != NULL);
  snprintf(path, sizeof(path), "%s/good.json", dir);
  CT_CHECK(ct_write_atomic(path, "{\"a\": [1, 2]}", 13, err, (int)sizeof(err)) == CT_OK);
  json = ct_json_load(path, &text, err, (int)sizeof(err));
  CT_CHECK(json != NULL && text != NULL && !strcmp(text, "{\"a\": [1, 2]}"));
  cJSON_Delete(json);
  free(text);
  snprintf(path, sizeof(path), "%s/missing.json", dir);
  CT_CHECK(ct_json_load(path, NULL, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, "missing.json") != NULL);
}

// ---------------------------------------------------------------- execution and resume
typedef struct {
  int begin, done, fail, skipped_at_begin;
} counts;

static void count_events(const ct_sweep_event* ev, void* user) {
  counts* c = (counts*)user;
  if (ev->kind == CT_SWEEP_EV_BEGIN) {
    c->begin++;
    c->skipped_at_begin = ev->nskipped;
  }
  if (ev->kind == CT_SWEEP_EV_DONE) c->done++;
  if (ev->kind == CT_SWEEP_EV_FAIL) c->fail++;
}

static int count_lines(const char* path) {
  char err[256];
  int n = 0;
  char* t = ct_read_file(path, NULL, err, (int)sizeof(err));
  if (!t) return -1;
  for (char* p = t; *p; p++) n += (*p == '\n');
  free(t);
  return n;
}

static void test_execute(const char* dir) {
  char err[1024], out[512], path[600];
  ct_sweep sw;
  ct_sweep_stats stats;
  counts c = {0, 0, 0, 0};
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  cJSON *metrics, *runs;
  const char* text = "{\"name\": \"ex\", \"base\": {\"experiment\": \"selftest\", \"c\": 0.5},"
                     " \"sweep\": {\"a\": [1, 2], \"b\": [10, 20, 30]}}";
  CT_CHECK(o.jobs >= 1 && o.handle_signals == 1);
  o.jobs = 2;
  o.handle_signals = 0;
  o.progress = count_events;
  o.user = &c;
  snprintf(out, sizeof(out), "%s/out", dir);
  CT_CHECK(parse_text(&sw, text, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.nruns == 6 && stats.ndone == 6 && stats.nskipped == 0 && stats.nfailed == 0);
  CT_CHECK(stats.interrupted == 0);
  CT_CHECK(c.begin == 1 && c.done == 6 && c.fail == 0);
  // metrics.json: every run in order, with a * b + c
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  metrics = ct_json_load(path, NULL, err, (int)sizeof(err));
  CT_CHECK(metrics != NULL);
  runs = cJSON_GetObjectItemCaseSensitive(metrics, "runs");
  CT_CHECK(cJSON_GetArraySize(runs) == 6);
  for (int i = 0; i < cJSON_GetArraySize(runs); i++) {
    const cJSON* r = cJSON_GetArrayItem(runs, i);
    char id[CT_SWEEP_ID_SZ];
    double a = 1 + i / 3, b = 10 * (1 + i % 3);
    ct_sweep_run_id(&sw, i, id, (int)sizeof(id));
    CT_CHECK(!strcmp(cJSON_GetObjectItemCaseSensitive(r, "id")->valuestring, id));
    CT_CHECK(number_at(r, "params", "a") == a && number_at(r, "params", "b") == b);
    CT_CHECK(number_at(r, "metrics", "value") == a * b + 0.5);
    CT_CHECK(number_at(r, "config", "sleep_s") == 0);  // effective config, defaults filled
  }
  cJSON_Delete(metrics);
  snprintf(path, sizeof(path), "%s/summary.csv", out);
  CT_CHECK(count_lines(path) == 7);
  snprintf(path, sizeof(path), "%s/sweep.json", out);
  CT_CHECK(count_lines(path) >= 1);

  // again: everything skipped
  memset(&c, 0, sizeof(c));
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 0 && stats.nskipped == 6 && c.skipped_at_begin == 6 && c.done == 0);
  ct_sweep_free(&sw);

  // one value changed: only its runs are run again; changed base: all of them
  CT_CHECK(parse_text(&sw,
                      "{\"name\": \"ex\", \"base\": {\"experiment\": \"selftest\", \"c\": 0.5},"
                      " \"sweep\": {\"a\": [1, 3], \"b\": [10, 20, 30]}}",
                      err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 3 && stats.nskipped == 3);
  ct_sweep_free(&sw);
  CT_CHECK(parse_text(&sw,
                      "{\"name\": \"ex\", \"base\": {\"experiment\": \"selftest\", \"c\": 0.75},"
                      " \"sweep\": {\"a\": [1, 3], \"b\": [10, 20, 30]}}",
                      err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 6 && stats.nskipped == 0);
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  metrics = ct_json_load(path, NULL, err, (int)sizeof(err));
  runs = cJSON_GetObjectItemCaseSensitive(metrics, "runs");
  CT_CHECK(number_at(cJSON_GetArrayItem(runs, 5), "metrics", "value") == 3 * 30 + 0.75);
  cJSON_Delete(metrics);

  // a run that cannot be written fails alone: run.json is a directory
  snprintf(path, sizeof(path), "%s/runs/0004-a=3-b=20/run.json", out);
  CT_CHECK(remove(path) == 0 && ct_mkdir_p(path, err, (int)sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/runs/0004-a=3-b=20/request.json", out);
  CT_CHECK(remove(path) == 0);  // so that it is not skipped
  memset(&c, 0, sizeof(c));
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.nfailed == 1 && stats.nskipped == 5 && c.fail == 1);
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  metrics = ct_json_load(path, NULL, err, (int)sizeof(err));
  runs = cJSON_GetObjectItemCaseSensitive(metrics, "runs");
  CT_CHECK(cJSON_GetArraySize(runs) == 6);
  CT_CHECK(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(runs, 4), "error")));
  CT_CHECK(!cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(runs, 4), "metrics"));
  cJSON_Delete(metrics);
  ct_sweep_free(&sw);
}

// ---------------------------------------------------------------- shards and merge
static void test_shards(const char* dir) {
  char err[1024], out[512], ref[512], path[600];
  ct_sweep sw;
  ct_sweep_stats stats;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  int missing[8], nmissing = -1;
  char *a, *b;
  const char* text = "{\"name\": \"sh\", \"base\": {\"experiment\": \"selftest\"},"
                     " \"sweep\": {\"a\": [1, 2, 3], \"b\": [4, 5]}}";
  // round-robin: every run in exactly one shard
  for (int n = 1; n <= 4; n++)
    for (int i = 0; i < 9; i++) {
      int in = 0;
      for (int k = 1; k <= n; k++) in += ct_sweep_in_shard(i, k, n);
      CT_CHECK(in == 1);
    }
  CT_CHECK(ct_sweep_in_shard(4, 2, 3) && !ct_sweep_in_shard(4, 1, 3));
  CT_CHECK(o.shard == 0 && o.nshards == 1);
  o.jobs = 2;
  o.handle_signals = 0;
  snprintf(out, sizeof(out), "%s/shards", dir);
  snprintf(ref, sizeof(ref), "%s/whole", dir);
  CT_CHECK(parse_text(&sw, text, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_execute(&sw, &o, ref, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.wrote_results == 1 && stats.nremaining == 0 && stats.nruns == 6);
  // bad shard numbers
  o.shard = 3;
  o.nshards = 2;
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_ERR_ARG);
  // shard 2 of 2: runs 1, 3, 5; nothing written yet
  o.shard = 2;
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.nruns == 3 && stats.ndone == 3 && stats.nremaining == 3);
  CT_CHECK(stats.wrote_results == 0);
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  CT_CHECK(access(path, F_OK) != 0);
  snprintf(path, sizeof(path), "%s/runs/0002-a=2-b=4", out);
  CT_CHECK(access(path, F_OK) != 0);
  CT_CHECK(ct_sweep_merge(&sw, out, missing, 8, &nmissing, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(nmissing == 3 && missing[0] == 0 && missing[1] == 2 && missing[2] == 4);
  CT_CHECK(strstr(err, "3 of 6 runs not finished: 0000-a=1-b=4, 0002-a=2-b=4, 0004-a=3-b=4") !=
           NULL);
  // shard 1 of 2 completes the sweep: the same bytes as the whole sweep
  o.shard = 1;
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 3 && stats.nremaining == 0 && stats.wrote_results == 1);
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  a = ct_read_file(path, NULL, err, (int)sizeof(err));
  snprintf(path, sizeof(path), "%s/metrics.json", ref);
  b = ct_read_file(path, NULL, err, (int)sizeof(err));
  CT_CHECK(a && b && !strcmp(a, b));
  free(a);
  // merge writes them again, identical
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  CT_CHECK(remove(path) == 0);
  CT_CHECK(ct_sweep_merge(&sw, out, NULL, 0, &nmissing, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(nmissing == 0);
  a = ct_read_file(path, NULL, err, (int)sizeof(err));
  CT_CHECK(a && b && !strcmp(a, b));
  free(a);
  free(b);
  ct_sweep_free(&sw);
  // a changed list: its runs are no longer finished
  CT_CHECK(parse_text(&sw,
                      "{\"name\": \"sh\", \"base\": {\"experiment\": \"selftest\"},"
                      " \"sweep\": {\"a\": [1, 2, 7], \"b\": [4, 5]}}",
                      err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_sweep_merge(&sw, out, NULL, 0, &nmissing, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(nmissing == 2);
  ct_sweep_free(&sw);
}

int main(void) {
  char tmpl[] = "/tmp/ct_test_sweep.XXXXXX";
  char cmd[128];
  char* dir = mkdtemp(tmpl);
  CT_CHECK(dir != NULL);
  test_product();
  test_path_ids();
  test_structure_errors();
  test_validation();
  test_validation_isolated();
  if (dir) {
    test_json_load(dir);
    test_execute(dir);
    test_shards(dir);
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
    CT_CHECK(system(cmd) == 0);
  }
  return ct_test_finish("test_sweep");
}
