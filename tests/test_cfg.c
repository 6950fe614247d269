// test_cfg.c: strict reading of JSON configs (ct_cfg.h): defaults kept when a key is absent,
// every error naming the file and the JSON path, the first error kept, unknown keys rejected.
#include <stdio.h>
#include <string.h>

#include "ct/base/ct_cfg.h"
#include "ct_test.h"

// a reader over JSON text: c, root and the parsed tree (freed by done)
typedef struct {
  cJSON* json;
  ct_cfg c;
  ct_cfg_obj root;
  char err[512];
} reader;

static int begin(reader* r, const char* text) {
  r->json = cJSON_Parse(text);
  CT_CHECK(r->json != NULL);
  ct_cfg_begin(&r->c, "exp.json", r->err, (int)sizeof(r->err));
  return ct_cfg_root(&r->c, r->json, &r->root);
}

static void done(reader* r) { cJSON_Delete(r->json); }

// does the error read exactly expected?
static int err_is(const reader* r, const char* expected) {
  if (!strcmp(r->err, expected)) return 1;
  fprintf(stderr, "  error '%s', expected '%s'\n", r->err, expected);
  return 0;
}

static void test_values(void) {
  reader r;
  double x = -1, absent = 7;
  int i = -1, b = -1, k = -1;
  char s[8] = "def";
  static const char* const modes[] = {"none", "symmetric", "dissymmetric", NULL};
  CT_CHECK(begin(&r, "{\"x\": 0.25, \"i\": 3, \"b\": true, \"s\": \"abc\", \"m\": \"symmetric\"}"));
  CT_CHECK(ct_cfg_number(&r.c, &r.root, "x", &x, 0, 1) && x == 0.25);
  CT_CHECK(ct_cfg_number(&r.c, &r.root, "absent", &absent, 0, 10) && absent == 7);
  CT_CHECK(ct_cfg_int(&r.c, &r.root, "i", &i, 0, 5) && i == 3);
  CT_CHECK(ct_cfg_bool(&r.c, &r.root, "b", &b) && b == 1);
  CT_CHECK(ct_cfg_string(&r.c, &r.root, "s", s, (int)sizeof(s)) && !strcmp(s, "abc"));
  CT_CHECK(ct_cfg_choice(&r.c, &r.root, "m", modes, &k) && k == 1);
  CT_CHECK(ct_cfg_finish(&r.c, &r.root) && !r.c.failed && r.err[0] == 0);
  done(&r);
}

// one key of the root read with the wrong value: the message and the output untouched
static void test_errors(void) {
  reader r;
  double x = 0.5;
  int i = 2, b = 0, k = 0;
  char s[4] = "def";
  static const char* const modes[] = {"none", "symmetric", NULL};
  begin(&r, "{\"x\": 5}");
  CT_CHECK(!ct_cfg_number(&r.c, &r.root, "x", &x, 0, 1) && x == 0.5 && r.c.failed);
  CT_CHECK(err_is(&r, "exp.json: $.x: 5 is out of range [0, 1]"));
  done(&r);
  begin(&r, "{\"x\": \"fast\"}");
  CT_CHECK(!ct_cfg_number(&r.c, &r.root, "x", &x, 0, 1) && x == 0.5);
  CT_CHECK(err_is(&r, "exp.json: $.x: expected a number"));
  done(&r);
  begin(&r, "{\"i\": 1.5}");
  CT_CHECK(!ct_cfg_int(&r.c, &r.root, "i", &i, 0, 5) && i == 2);
  CT_CHECK(err_is(&r, "exp.json: $.i: expected an integer"));
  done(&r);
  begin(&r, "{\"i\": 9}");
  CT_CHECK(!ct_cfg_int(&r.c, &r.root, "i", &i, 0, 5) && i == 2);
  CT_CHECK(err_is(&r, "exp.json: $.i: 9 is out of range [0, 5]"));
  done(&r);
  begin(&r, "{\"b\": 1}");
  CT_CHECK(!ct_cfg_bool(&r.c, &r.root, "b", &b) && b == 0);
  CT_CHECK(err_is(&r, "exp.json: $.b: expected true or false"));
  done(&r);
  begin(&r, "{\"s\": \"long\"}");
  CT_CHECK(!ct_cfg_string(&r.c, &r.root, "s", s, (int)sizeof(s)) && !strcmp(s, "def"));
  CT_CHECK(err_is(&r, "exp.json: $.s: string longer than 3 characters"));
  done(&r);
  begin(&r, "{\"m\": \"sym\"}");
  CT_CHECK(!ct_cfg_choice(&r.c, &r.root, "m", modes, &k) && k == 0);
  CT_CHECK(err_is(&r, "exp.json: $.m: 'sym' is not one of: none, symmetric"));
  done(&r);
  // a non-finite number cannot come from JSON text; an infinite bound still rejects 1e999
  begin(&r, "{\"x\": 1e999}");
  CT_CHECK(!ct_cfg_number(&r.c, &r.root, "x", &x, -1e300, 1e300) && x == 0.5);
  CT_CHECK(strstr(r.err, "exp.json: $.x: ") == r.err);
  done(&r);
  // the root must be an object
  begin(&r, "[1, 2]");
  CT_CHECK(r.c.failed && err_is(&r, "exp.json: $: expected a JSON object"));
  done(&r);
}

// nested objects: paths, unknown keys, accepted keys, the first error kept
static void test_objects(void) {
  reader r;
  ct_cfg_obj coach, deeper;
  double speed = 1.4, h = 0;
  CT_CHECK(begin(&r, "{\"coach\": {\"speed\": 9, \"height\": 1.8, \"typo\": 1}, \"other\": 2}"));
  CT_CHECK(ct_cfg_object(&r.c, &r.root, "coach", &coach) && coach.node != NULL);
  CT_CHECK(!strcmp(coach.path, "$.coach"));
  CT_CHECK(!ct_cfg_number(&r.c, &coach, "speed", &speed, 0.1, 3) && speed == 1.4);
  CT_CHECK(err_is(&r, "exp.json: $.coach.speed: 9 is out of range [0.1, 3]"));
  // later calls are no-ops returning 0, the first message stays
  CT_CHECK(!ct_cfg_number(&r.c, &coach, "height", &h, 0, 3) && h == 0);
  CT_CHECK(!ct_cfg_finish(&r.c, &coach));
  CT_CHECK(err_is(&r, "exp.json: $.coach.speed: 9 is out of range [0.1, 3]"));
  done(&r);
  // an unknown key, with its path; a key accepted for other code is not unknown
  CT_CHECK(begin(&r, "{\"coach\": {\"speed\": 1, \"typo\": 1}, \"other\": 2}"));
  ct_cfg_object(&r.c, &r.root, "coach", &coach);
  ct_cfg_number(&r.c, &coach, "speed", &speed, 0.1, 3);
  CT_CHECK(speed == 1);
  ct_cfg_accept(&r.root, "other");
  CT_CHECK(ct_cfg_finish(&r.c, &r.root));  // coach and other are known at the root
  CT_CHECK(!ct_cfg_finish(&r.c, &coach));
  CT_CHECK(err_is(&r, "exp.json: $.coach.typo: unknown key"));
  done(&r);
  // an absent object keeps the defaults and knows no keys; a non-object is an error
  CT_CHECK(begin(&r, "{\"coach\": 3}"));
  CT_CHECK(ct_cfg_object(&r.c, &r.root, "absent", &deeper) && deeper.node == NULL);
  CT_CHECK(ct_cfg_number(&r.c, &deeper, "speed", &speed, 0, 3) && speed == 1);
  CT_CHECK(ct_cfg_finish(&r.c, &deeper));
  CT_CHECK(!ct_cfg_object(&r.c, &r.root, "coach", &coach));
  CT_CHECK(err_is(&r, "exp.json: $.coach: expected an object"));
  done(&r);
  // ct_cfg_error formats, names the file and keeps the first error only
  CT_CHECK(begin(&r, "{}"));
  CT_CHECK(ct_cfg_error(&r.c, "$.sweep.k", "%d keys", 17) == 0);
  CT_CHECK(ct_cfg_error(&r.c, "$.other", "second") == 0);
  CT_CHECK(err_is(&r, "exp.json: $.sweep.k: 17 keys"));
  done(&r);
}

int main(void) {
  test_values();
  test_errors();
  test_objects();
  return ct_test_finish("test_cfg");
}
