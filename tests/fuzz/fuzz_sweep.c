// fuzz_sweep.c: a sweep config, the path that `ct sweep` takes up to the runs: the JSON text
// (ct_json_parse), the plan (ct_sweep_parse: keys, lists, labels, the size of the product),
// the runs of the product (ids, configs, parameters, value indices, shards) and, for products
// of at most MAX_VALIDATE runs, ct_sweep_validate with its error messages rewritten against
// the sweep file. Model files and BVH clips are not opened (fuzz_files.c). Properties: ids
// are distinct, fit CT_SWEEP_ID_SZ and are safe file names; every run's config is built and
// holds each swept value at its dotted path; shards partition the runs; every refusal names
// the input.
#define _POSIX_C_SOURCE 200809L  // strtok_r
#include <stdio.h>
#include <string.h>

#include "ct/sweep/ct_sweep.h"
#include "ct_fuzz.h"

#define NAME "fuzz.json"
#define MAX_RUNS_CHECKED 64   // runs of the product checked in full: the first and the last
#define MAX_VALIDATE 32       // products validated (each run validated, like `ct sweep`)

// the value at a dotted path of obj, NULL when absent
static const cJSON* at_path(const cJSON* obj, const char* key) {
  char buf[256];
  char* save = NULL;
  snprintf(buf, sizeof(buf), "%s", key);
  for (char* comp = strtok_r(buf, ".", &save); comp && obj; comp = strtok_r(NULL, ".", &save))
    obj = cJSON_IsObject(obj) ? cJSON_GetObjectItemCaseSensitive(obj, comp) : NULL;
  return obj;
}

// a and b print the same (cJSON_Compare will not do: its relative tolerance makes infinity,
// as 1e999 reads, unequal to itself, and it matches duplicate keys to the first of them)
static int same(const cJSON* a, const cJSON* b) {
  char* pa = a ? cJSON_PrintUnformatted(a) : NULL;
  char* pb = b ? cJSON_PrintUnformatted(b) : NULL;
  int eq = pa && pb && !strcmp(pa, pb);
  cJSON_free(pa);
  cJSON_free(pb);
  return eq;
}

// run i: its id (safe, fits), its config (every swept value in place), its parameters
static void check_run(const ct_sweep* sw, int i, char* id) {
  cJSON *cfg, *params;
  char* p;
  ct_sweep_run_id(sw, i, id, CT_SWEEP_ID_SZ);
  CT_FUZZ_ASSERT(memchr(id, 0, CT_SWEEP_ID_SZ) != NULL && id[0]);
  for (p = id; *p; p++)
    CT_FUZZ_ASSERT((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
                   (*p >= '0' && *p <= '9') || strchr("._+-=", *p));
  CT_FUZZ_ASSERT(cJSON_IsObject(cfg = ct_sweep_run_config(sw, i)));
  CT_FUZZ_ASSERT(cJSON_IsObject(params = ct_sweep_run_params(sw, i)));
  CT_FUZZ_ASSERT(cJSON_GetArraySize(params) == sw->nkeys);
  for (int k = 0; k < sw->nkeys; k++) {
    int j = ct_sweep_value_index(sw, i, k);
    const cJSON* v = cJSON_GetArrayItem(sw->list[k], j);
    CT_FUZZ_ASSERT(j >= 0 && j < sw->nvalues[k] && v != NULL);
    CT_FUZZ_ASSERT(same(at_path(cfg, sw->key[k]), v));
  }
  cJSON_Delete(params);
  cJSON_Delete(cfg);
}

// the runs checked (all of a small product, else the first and the last ones), distinct ids
static void check_runs(const ct_sweep* sw) {
  static char ids[MAX_RUNS_CHECKED][CT_SWEEP_ID_SZ];
  int n = 0;
  for (int i = 0; i < sw->nruns; i++) {
    if (i >= MAX_RUNS_CHECKED / 2 && i < sw->nruns - MAX_RUNS_CHECKED / 2) continue;
    check_run(sw, i, ids[n]);
    for (int m = 0; m < n; m++) CT_FUZZ_ASSERT(strcmp(ids[m], ids[n]) != 0);
    n++;
  }
  // shards: every run in exactly one shard of n, for a few n
  for (int ns = 1; ns <= 3; ns++)
    for (int i = 0; i < sw->nruns && i < MAX_RUNS_CHECKED; i++) {
      int in = 0;
      for (int k = 1; k <= ns; k++) in += ct_sweep_in_shard(i, k, ns);
      CT_FUZZ_ASSERT(in == 1);
    }
}

int ct_fuzz_sweep(const uint8_t* data, size_t size) {
  static ct_sweep sw;
  char err[1024] = "";
  ct_status st;
  cJSON* json = ct_json_parse((const char*)data, size, NAME, err, (int)sizeof(err));
  if (!json) {
    CT_FUZZ_ASSERT(!strncmp(err, NAME ": ", strlen(NAME) + 2));
    return 0;
  }
  st = ct_sweep_parse(&sw, json, NAME, err, (int)sizeof(err));
  cJSON_Delete(json);
  if (st != CT_OK) {
    CT_FUZZ_ASSERT(sw.json == NULL);
    CT_FUZZ_ASSERT(!strncmp(err, NAME ": ", strlen(NAME) + 2));
    ct_sweep_free(&sw);
    return 0;
  }
  CT_FUZZ_ASSERT(sw.nruns >= 1 && sw.nruns <= CT_SWEEP_MAX_RUNS && sw.name[0]);
  CT_FUZZ_ASSERT(sw.nkeys >= 0 && sw.nkeys <= CT_SWEEP_MAX_KEYS && sw.id_digits >= 4);
  check_runs(&sw);
  if (sw.nruns <= MAX_VALIDATE && ct_sweep_validate(&sw, err, (int)sizeof(err)) != CT_OK)
    CT_FUZZ_ASSERT(!strncmp(err, NAME ": ", strlen(NAME) + 2));
  ct_sweep_free(&sw);
  return 0;
}

#ifndef CT_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return ct_fuzz_sweep(data, size); }
#endif
