// test_opt.c: options declared once (ct_opt.h). An option planted in a list alone is found by
// the reader (with its path errors), the range check, the writer and the schema; every list of
// the walk and glass configs gives defaults that parse, that pass its own range check, and
// that the writer and the reader carry through unchanged. (The docs table of a planted option:
// tests/cli_options.sh.)
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/base/ct_opt.h"
#include "ct/exp/ct_glassexp.h"
#include "ct/exp/ct_walkexp.h"
#include "ct_test.h"

typedef struct foo_ {
  double width, angle;
  int count, on, kind;
  char label[8];
} foo;

static const char* const kinds[] = {"flat", "ramp", NULL};

#define FOO_OPTIONS(X)                                                                       \
  X(width, NUM, "width", "0.5", 0, 2, NULL, "m", "the width")                               \
  X(angle, DEG, "angle_deg", "30", 0, 90, NULL, "deg", "an angle kept in radians")          \
  X(count, INT, "count", "3", 1, 9, NULL, "", "a count")                                    \
  X(on, BOOL, "on", "true", 0, 0, NULL, "", "a switch")                                     \
  X(kind, CHOICE, "kind", "ramp", 0, 0, kinds, "", "a shape")                               \
  X(label, STR, "label", "abc", 0, 0, NULL, "", "a name")
#define FOO_ROW_(...) CT_OPT_ROW(foo, __VA_ARGS__)
static const ct_opt foo_options[] = {FOO_OPTIONS(FOO_ROW_) CT_OPT_DOC_ROW("note", NULL, "",
                                                                        "string: custom")};
#define NFOO CT_OPT_COUNT(foo_options)

// read text into f; returns 1 on success, else the error in err
static int read_foo(const char* text, foo* f, char* err, int err_sz) {
  cJSON* j = cJSON_Parse(text);
  ct_cfg c;
  ct_cfg_obj root;
  int ok;
  ct_cfg_begin(&c, "f.json", err, err_sz);
  ct_cfg_root(&c, j, &root);
  ct_opt_read(&c, &root, foo_options, NFOO, f);
  ct_cfg_accept(&root, "note");
  ok = ct_cfg_finish(&c, &root);
  cJSON_Delete(j);
  return ok;
}

static void test_machinery(void) {
  foo f;
  char err[256];
  cJSON* out;
  memset(&f, 0, sizeof(f));
  CT_CHECK(ct_opt_defaults(foo_options, NFOO, &f) == 0);
  CT_CHECK(f.width == 0.5 && f.count == 3 && f.on == 1 && f.kind == 1 && !strcmp(f.label, "abc"));
  CT_CHECK(fabs(f.angle - 30 * 3.14159265358979323846 / 180) < 1e-15);
  CT_CHECK(ct_opt_check(foo_options, NFOO, &f, "foo", err, (int)sizeof(err)));
  // the reader: values, and errors at their path
  CT_CHECK(read_foo("{\"width\": 1.5, \"angle_deg\": 45, \"kind\": \"flat\", \"note\": 1}", &f,
                    err, (int)sizeof(err)));
  CT_CHECK(f.width == 1.5 && f.kind == 0 && fabs(f.angle - 3.14159265358979323846 / 4) < 1e-15);
  CT_CHECK(!read_foo("{\"width\": 3}", &f, err, (int)sizeof(err)));
  CT_CHECK(strstr(err, "f.json: $.width: 3 is out of range [0, 2]") != NULL);
  CT_CHECK(!read_foo("{\"kind\": \"steep\"}", &f, err, (int)sizeof(err)));
  CT_CHECK(strstr(err, "$.kind") != NULL);
  CT_CHECK(!read_foo("{\"widht\": 1}", &f, err, (int)sizeof(err)));
  CT_CHECK(strstr(err, "$.widht: unknown key (did you mean 'width'?)") != NULL);
  // the range check of a definition built in code
  f.count = 12;
  CT_CHECK(!ct_opt_check(foo_options, NFOO, &f, "foo", err, (int)sizeof(err)));
  CT_CHECK(!strcmp(err, "foo.count: 12 is out of range [1, 9]"));
  f.count = 3;
  f.kind = 5;
  CT_CHECK(!ct_opt_check(foo_options, NFOO, &f, NULL, err, (int)sizeof(err)));
  CT_CHECK(!strcmp(err, "kind: not a valid string"));
  f.kind = 0;
  // the writer: in order, degrees written back, the custom row left to its caller
  out = cJSON_CreateObject();
  ct_opt_write(out, foo_options, NFOO, &f);
  {
    char* s = cJSON_PrintUnformatted(out);
    CT_CHECK(!strcmp(s, "{\"width\":1.5,\"angle_deg\":45,\"count\":3,\"on\":true,\"kind\":\"flat\","
                        "\"label\":\"abc\"}"));
    cJSON_free(s);
  }
  cJSON_Delete(out);
  // the schema: every row, the custom one too
  out = ct_opt_schema(foo_options, NFOO, &f);
  CT_CHECK(cJSON_GetArraySize(out) == NFOO);
  CT_CHECK(!strcmp(cJSON_GetObjectItem(cJSON_GetArrayItem(out, 4), "type")->valuestring, "string"));
  CT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(cJSON_GetArrayItem(out, 4), "choices")) == 2);
  CT_CHECK(!strcmp(cJSON_GetObjectItem(cJSON_GetArrayItem(out, 6), "type")->valuestring, "custom"));
  CT_CHECK(cJSON_GetObjectItem(cJSON_GetArrayItem(out, 1), "default")->valuedouble == 45);
  cJSON_Delete(out);
}

// an option planted in a copy of the walk's list alone: the reader, the check, the writer and
// the schema all have it, with nothing else written for it
static void test_planted(void) {
  ct_opt table[64];
  const int n = ct_walk_noptions;
  const ct_opt planted = {"planted", CT_OPT_NUM, offsetof(ct_walk_def, limit_tol), sizeof(double),
                          "0.003", 0, 0.01, NULL, "rad", "a planted option"};
  ct_walk_def w = ct_default_walk_def();
  ct_cfg c;
  ct_cfg_obj root;
  char err[256];
  cJSON *j, *out, *sch;
  int found = 0;
  memcpy(table, ct_walk_options, (size_t)n * sizeof(ct_opt));
  table[n] = planted;
  CT_CHECK(ct_opt_defaults(table, n + 1, &w) == 0 && w.limit_tol == 0.003);
  j = cJSON_Parse("{\"planted\": 0.007}");
  ct_cfg_begin(&c, "p.json", err, (int)sizeof(err));
  ct_cfg_root(&c, j, &root);
  CT_CHECK(ct_opt_read(&c, &root, table, n + 1, &w) && ct_cfg_finish(&c, &root));
  CT_CHECK(w.limit_tol == 0.007);
  cJSON_Delete(j);
  w.limit_tol = 0.02;
  CT_CHECK(!ct_opt_check(table, n + 1, &w, "correction", err, (int)sizeof(err)));
  CT_CHECK(!strcmp(err, "correction.planted: 0.02 is out of range [0, 0.01]"));
  w.limit_tol = 0.007;
  out = cJSON_CreateObject();
  ct_opt_write(out, table, n + 1, &w);
  CT_CHECK(cJSON_GetObjectItem(out, "planted")->valuedouble == 0.007);
  CT_CHECK(cJSON_GetArraySize(out) == n + 1);
  cJSON_Delete(out);
  sch = ct_opt_schema(table, n + 1, &w);
  for (int i = 0; i < cJSON_GetArraySize(sch); i++)
    found |= !strcmp(cJSON_GetObjectItem(cJSON_GetArrayItem(sch, i), "key")->valuestring,
                     "planted");
  CT_CHECK(found);
  cJSON_Delete(sch);
}

// every list: its defaults parse and pass its range check; written and read back unchanged
static void test_lists(void) {
  const ct_walkexp_def d = ct_default_walkexp_def();
  const ct_glass_def g = ct_default_glass_def();
  const struct {
    const char* name;
    const ct_opt* t;
    int n;
    const void* dflt;
    size_t size;
  } lists[] = {
      {"walker", ct_walker_options, ct_walker_noptions, &d.walker, sizeof(d.walker)},
      {"correction", ct_walk_options, ct_walk_noptions, &d.walk, sizeof(d.walk)},
      {"correction.loop", ct_walk_loop_options, ct_walk_loop_noptions, &d.walk, sizeof(d.walk)},
      {"correction", ct_plant_switch_options, ct_plant_switch_noptions, &d.plant, sizeof(d.plant)},
      {"correction.plant", ct_plant_options, ct_plant_noptions, &d.plant, sizeof(d.plant)},
      {"terrain", ct_terrain_options, ct_terrain_noptions, &d.terrain, sizeof(d.terrain)},
      {"metrics", ct_metrics_options, ct_metrics_noptions, &d.metrics, sizeof(d.metrics)},
      {"coach", ct_walkexp_coach_options, ct_walkexp_coach_noptions, &d, sizeof(d)},
      {"coach gains", ct_walkexp_gain_options, ct_walkexp_gain_noptions, &d.boulic,
       sizeof(d.boulic)},
      {"coach", ct_walkexp_coach_tail_options, ct_walkexp_coach_tail_noptions, &d, sizeof(d)},
      {"coach.blend", ct_walkexp_blend_options, ct_walkexp_blend_noptions, &d.blend,
       sizeof(d.blend)},
      {"coach.blend.a", ct_walkexp_blend_source_options, ct_walkexp_blend_source_noptions,
       &d.blend.src[0], sizeof(d.blend.src[0])},
      {"", ct_walkexp_options, ct_walkexp_noptions, &d, sizeof(d)},
      {"glass", ct_glass_options, ct_glass_noptions, &g, sizeof(g)},
      {"glass.coach", ct_glass_coach_options, ct_glass_coach_noptions, &g, sizeof(g)},
  };
  static char copy[sizeof(ct_walkexp_def) + sizeof(ct_glass_def)];
  for (size_t i = 0; i < sizeof(lists) / sizeof(lists[0]); i++) {
    char err[256];
    cJSON* out = cJSON_CreateObject();
    ct_cfg c;
    ct_cfg_obj root;
    int same = 1;
    CT_CHECK(ct_opt_defaults(lists[i].t, lists[i].n, copy) == 0);
    // an int, a bool or an enum choice is read and written through an int
    for (int k = 0; k < lists[i].n; k++) {
      ct_opt_type ty = lists[i].t[k].type;
      if (ty == CT_OPT_INT || ty == CT_OPT_BOOL || ty == CT_OPT_CHOICE)
        CT_CHECK(lists[i].t[k].size == sizeof(int));
      if (ty == CT_OPT_NUM || ty == CT_OPT_DEG) CT_CHECK(lists[i].t[k].size == sizeof(double));
    }
    CT_CHECK(ct_opt_check(lists[i].t, lists[i].n, lists[i].dflt, lists[i].name, err,
                          (int)sizeof(err)));
    ct_opt_write(out, lists[i].t, lists[i].n, lists[i].dflt);
    memcpy(copy, lists[i].dflt, lists[i].size);
    ct_cfg_begin(&c, "l.json", err, (int)sizeof(err));
    ct_cfg_root(&c, out, &root);
    CT_CHECK(ct_opt_read(&c, &root, lists[i].t, lists[i].n, copy));
    for (int k = 0; k < lists[i].n; k++) {
      const ct_opt* o = &lists[i].t[k];
      if (o->type != CT_OPT_DOC)
        same &= !memcmp(copy + o->offset, (const char*)lists[i].dflt + o->offset, o->size);
    }
    if (!same) printf("list %s: not carried through unchanged\n", lists[i].name);
    CT_CHECK(same);
    cJSON_Delete(out);
  }
}

int main(void) {
  test_machinery();
  test_planted();
  test_lists();
  return ct_test_finish("test_opt");
}
