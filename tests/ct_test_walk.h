// ct_test_walk.h: a walk config from a JSON text, for the tests of the walk experiment and of
// what plugs into it (limits, planting, terrain).
#ifndef CT_TEST_WALK_H
#define CT_TEST_WALK_H

#include <math.h>
#include <stdio.h>

#include <cjson/cJSON.h>
#include "ct/base/ct_cfg.h"
#include "ct/exp/ct_walkexp.h"

// Read the walk config text (as the file "exp.json") into def, from the defaults; 1 on
// success, else 0 with the message in err.
static inline int ct_test_walk_read(const char* text, ct_walkexp_def* def, char* err,
                                    int err_sz) {
  ct_cfg c;
  ct_cfg_obj root;
  cJSON* j = cJSON_Parse(text);
  int ok;
  *def = ct_default_walkexp_def();
  err[0] = 0;
  if (!j) {
    snprintf(err, (size_t)err_sz, "unparsable test config");
    return 0;
  }
  ct_cfg_begin(&c, "exp.json", err, err_sz);
  ct_cfg_root(&c, j, &root);
  ok = ct_walkexp_read(&c, &root, def) && ct_cfg_finish(&c, &root);
  cJSON_Delete(j);
  return ok;
}

// Run the walk config text; its metrics (caller deletes) and, when dg is not NULL, its
// diagnostics (caller deletes); NULL with the message on stderr on failure.
static inline cJSON* ct_test_walk_run(const char* text, cJSON** dg) {
  ct_walkexp_def def;
  cJSON *mt = NULL, *d = NULL;
  char err[1024];
  if (!ct_test_walk_read(text, &def, err, (int)sizeof(err)) ||
      ct_walkexp_run(&def, NULL, 1, NULL, NULL, &mt, &d, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "run: %s\n", err);
    return NULL;
  }
  if (dg)
    *dg = d;
  else
    cJSON_Delete(d);
  return mt;
}

// A number of a metrics object (NaN when absent).
static inline double ct_test_walk_metric(const cJSON* mt, const char* key) {
  const cJSON* v = mt ? cJSON_GetObjectItem(mt, key) : NULL;
  return v && cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

#endif
