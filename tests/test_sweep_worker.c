// test_sweep_worker.c: the sweep's worker processes (ct_sweep_worker.c) are kept for many
// runs (one process runs a slot's runs one after the other), and a worker that dies fails
// the run it had alone: a crash, an exit and a failed run, each followed by runs that a new
// worker (or the same one) finishes.
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/base/ct_json.h"
#include "ct/exp/ct_run.h"
#include "ct/sweep/ct_sweep.h"
#include "ct_test.h"

// the "probe" experiment: metrics {pid, nth (runs of this process so far, this one included)};
// how = 1 kills its process with SIGKILL, 2 exits with status 3, 3 fails with a message
typedef struct {
  int how;
} probe_def;

static int runs_here = 0;

static int probe_read(ct_cfg* c, ct_cfg_obj* root, void* def) {
  probe_def* d = (probe_def*)def;
  d->how = 0;
  ct_cfg_int(c, root, "how", &d->how, 0, 3);
  return !c->failed;
}

static cJSON* probe_config(const void* def) {
  cJSON* cfg = cJSON_CreateObject();
  cJSON_AddStringToObject(cfg, "experiment", "probe");
  cJSON_AddNumberToObject(cfg, "how", ((const probe_def*)def)->how);
  return cfg;
}

static ct_status probe_run(const void* def, const char* outdir, int quiet, ct_run_output* out,
                           char* err, int err_sz) {
  const probe_def* d = (const probe_def*)def;
  (void)outdir;
  (void)quiet;
  runs_here++;
  if (d->how == 1) raise(SIGKILL);
  if (d->how == 2) _exit(3);
  if (d->how == 3) {
    snprintf(err, (size_t)err_sz, "probe: asked to fail");
    return CT_ERR_RANGE;
  }
  out->metrics = cJSON_CreateObject();
  cJSON_AddNumberToObject(out->metrics, "pid", (double)getpid());
  cJSON_AddNumberToObject(out->metrics, "nth", runs_here);
  out->config = probe_config(def);
  return CT_OK;
}

static const ct_experiment probe = {"probe", sizeof(probe_def), probe_read, probe_run,
                                    probe_config, NULL};

// run i of metrics.json: its metric key (-1 when absent), its error (NULL when none)
static double metric(const cJSON* runs, int i, const char* key) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(
      cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(runs, i), "metrics"), key);
  return cJSON_IsNumber(v) ? v->valuedouble : -1;
}

static const char* error_of(const cJSON* runs, int i) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(runs, i), "error");
  return cJSON_IsString(v) ? v->valuestring : NULL;
}

// the sweep of hows on jobs workers into dir/name; its metrics.json's runs (caller deletes
// the returned root in *root)
static cJSON* sweep(const char* dir, const char* name, const char* hows, int jobs, int nruns,
                    ct_sweep_stats* stats, cJSON** root) {
  char text[512], out[600], path[700], err[1024];
  ct_sweep sw;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  cJSON* json;
  snprintf(text, sizeof(text),
           "{\"name\": \"%s\", \"base\": {\"experiment\": \"probe\"}, \"sweep\": {\"how\": %s}}",
           name, hows);
  snprintf(out, sizeof(out), "%s/%s", dir, name);
  json = cJSON_Parse(text);
  CT_CHECK(json && ct_sweep_parse(&sw, json, "t.json", err, (int)sizeof(err)) == CT_OK);
  cJSON_Delete(json);
  o.jobs = jobs;
  o.handle_signals = 0;
  CT_CHECK(ct_sweep_execute(&sw, &o, out, stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats->nruns == nruns);
  ct_sweep_free(&sw);
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  *root = ct_json_load(path, NULL, err, (int)sizeof(err));
  CT_CHECK(*root != NULL);
  return cJSON_GetObjectItemCaseSensitive(*root, "runs");
}

// one worker, six runs: one process, its nth run each time
static void test_kept(const char* dir) {
  ct_sweep_stats st;
  cJSON* root;
  cJSON* runs = sweep(dir, "kept", "[0, 0, 0, 0, 0, 0]", 1, 6, &st, &root);
  CT_CHECK(st.ndone == 6 && st.nfailed == 0);
  for (int i = 0; i < 6; i++) {
    CT_CHECK(metric(runs, i, "pid") == metric(runs, 0, "pid"));
    CT_CHECK(metric(runs, i, "nth") == i + 1);
  }
  CT_CHECK(metric(runs, 0, "pid") != (double)getpid());  // not the caller's process
  cJSON_Delete(root);
}

// a killed worker, an exited one and a failed run: each fails its own run; the next runs are
// done, by a new worker after a death, by the same one after a failure
static void test_deaths(const char* dir) {
  ct_sweep_stats st;
  cJSON* root;
  cJSON* runs = sweep(dir, "deaths", "[0, 1, 0, 2, 0, 3, 0]", 1, 7, &st, &root);
  const char* e;
  CT_CHECK(st.ndone == 4 && st.nfailed == 3);
  CT_CHECK((e = error_of(runs, 1)) && strstr(e, "killed by signal 9"));
  CT_CHECK((e = error_of(runs, 3)) && strstr(e, "exited with status 3"));
  CT_CHECK((e = error_of(runs, 5)) && strstr(e, "probe: asked to fail"));
  CT_CHECK(!error_of(runs, 0) && !error_of(runs, 2) && !error_of(runs, 4) && !error_of(runs, 6));
  CT_CHECK(metric(runs, 0, "nth") == 1);
  CT_CHECK(metric(runs, 2, "pid") != metric(runs, 0, "pid") && metric(runs, 2, "nth") == 1);
  CT_CHECK(metric(runs, 4, "pid") != metric(runs, 2, "pid") && metric(runs, 4, "nth") == 1);
  CT_CHECK(metric(runs, 6, "pid") == metric(runs, 4, "pid") && metric(runs, 6, "nth") == 3);
  cJSON_Delete(root);
}

// two workers: every run done, by at most two processes
static void test_two(const char* dir) {
  ct_sweep_stats st;
  cJSON* root;
  cJSON* runs = sweep(dir, "two", "[0, 0, 0, 0, 0, 0, 0, 0]", 2, 8, &st, &root);
  double a = metric(runs, 0, "pid"), b = -1;
  CT_CHECK(st.ndone == 8);
  for (int i = 1; i < 8; i++) {
    double p = metric(runs, i, "pid");
    if (p != a && b < 0) b = p;
    CT_CHECK(p == a || p == b);
  }
  cJSON_Delete(root);
}

int main(void) {
  char dir[] = "/tmp/ct_test_sweep_worker_XXXXXX";
  char cmd[128];
  CT_CHECK(ct_run_register_experiment(&probe) == CT_OK);
  if (!mkdtemp(dir)) {
    perror("mkdtemp");
    return 1;
  }
  test_kept(dir);
  test_deaths(dir);
  test_two(dir);
  snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return ct_test_finish("test_sweep_worker");
}
