// test_sweep_lock.c: result directories that protect their data (ct_sweep.h, ct_sweep_lock.c):
// a sweep holding its directory (a child process, stopped with SIGSTOP while it holds the
// lock, so that nothing depends on timing) refuses a second whole sweep, a shard and a merge,
// naming the holder; shards of one sweep share the directory while a second copy of a shard,
// another number of shards or another sweep config is refused; a stale lock file (its holder
// gone) is removed; without the lock nothing is locked. Resume keeps a run only when its
// run.json records this version, config_hash and model_hash: each one changed makes it
// rerun, or --resume=strict refuse and run nothing; an incomplete run.json is unfinished.
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct/sweep/ct_sweep.h"
#include "ct_test.h"

static const char* plan_a = "{\"name\": \"lk\", \"base\": {\"experiment\": \"selftest\", "
                            "\"sleep_s\": 0.05}, \"sweep\": {\"a\": [1, 2, 3], \"b\": [4, 5]}}";
static const char* plan_b = "{\"name\": \"lk\", \"base\": {\"experiment\": \"selftest\", "
                            "\"sleep_s\": 0.05, \"c\": 1}, \"sweep\": {\"a\": [1, 2, 3], "
                            "\"b\": [4, 5]}}";

static void parse(ct_sweep* sw, const char* text) {
  char err[512];
  cJSON* json = cJSON_Parse(text);
  CT_CHECK(json && ct_sweep_parse(sw, json, "lk.json", err, (int)sizeof(err)) == CT_OK);
  cJSON_Delete(json);
}

// run text into out (shard k of n, 0: whole) with default options; the status, err filled
static ct_status execute(const char* text, const char* out, int k, int n, ct_sweep_stats* stats,
                         char* err, int err_sz) {
  ct_sweep sw;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  ct_status st;
  o.jobs = 2;
  o.handle_signals = 0;
  o.shard = k;
  o.nshards = k > 0 ? n : 1;
  parse(&sw, text);
  st = ct_sweep_execute(&sw, &o, out, stats, err, err_sz);
  ct_sweep_free(&sw);
  return st;
}

static int exists(const char* path) { return access(path, F_OK) == 0; }

// a child process that runs text into out (shard k of n), stopped once it holds its lock
// file (lockname in out); returns its pid
static pid_t holder(const char* text, const char* out, int k, int n, const char* lockname) {
  char path[700];
  struct timespec nap = {0, 10 * 1000 * 1000};
  pid_t pid;
  int fd;
  fflush(NULL);
  pid = fork();
  if (pid == 0) {
    char err[1024];
    ct_sweep_stats stats;
    ct_status st = execute(text, out, k, n, &stats, err, (int)sizeof(err));
    if (st != CT_OK) fprintf(stderr, "holder: %s\n", err);
    _exit(st == CT_OK && stats.nfailed == 0 ? 0 : 1);
  }
  snprintf(path, sizeof(path), "%s/%s", out, lockname);
  // the lock file appears before any run starts, while the child holds the directory lock;
  // once that is free again the child has joined, and it is stopped with its lock file held
  for (int i = 0; i < 6000 && !exists(path); i++) nanosleep(&nap, NULL);
  CT_CHECK(exists(path));
  snprintf(path, sizeof(path), "%s/.lock", out);
  fd = open(path, O_RDWR);
  CT_CHECK(fd >= 0);
  for (int i = 0; i < 6000 && fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) != 0; i++)
    nanosleep(&nap, NULL);
  if (fd >= 0) close(fd);
  kill(pid, SIGSTOP);
  return pid;
}

static int finish_holder(pid_t pid) {
  int status = -1;
  kill(pid, SIGCONT);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// does err hold every one of the (up to 3) strings?
static int says(const char* err, const char* a, const char* b, const char* c) {
  int ok = strstr(err, a) && (!b || strstr(err, b)) && (!c || strstr(err, c));
  if (!ok) fprintf(stderr, "  unexpected message: %s\n", err);
  return ok;
}

static void test_whole_sweep_holds(const char* dir) {
  char err[2048], out[512], pidtext[64], path[700];
  ct_sweep_stats stats;
  ct_sweep sw;
  pid_t pid;
  int nmissing = 0;
  snprintf(out, sizeof(out), "%s/whole", dir);
  pid = holder(plan_a, out, 0, 1, ".lock.all");
  snprintf(pidtext, sizeof(pidtext), "pid %ld on ", (long)pid);
  // a second whole sweep, a shard, another config: refused, the holder named
  CT_CHECK(execute(plan_a, out, 0, 1, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, out, pidtext, "it runs the whole sweep; wait for it"));
  CT_CHECK(says(err, "lock file", ".lock.all", NULL));
  CT_CHECK(execute(plan_a, out, 1, 2, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, pidtext, "it runs the whole sweep", NULL));
  CT_CHECK(execute(plan_b, out, 0, 1, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, "it runs the whole sweep of another config", NULL, NULL));
  CT_CHECK(stats.ndone == 0);
  parse(&sw, plan_a);
  CT_CHECK(ct_sweep_merge(&sw, out, NULL, 0, &nmissing, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, pidtext, "it runs the whole sweep", NULL));
  // the holder goes on and finishes; then the directory is free again, its lock file gone
  CT_CHECK(finish_holder(pid));
  snprintf(path, sizeof(path), "%s/.lock.all", out);
  CT_CHECK(!exists(path));
  CT_CHECK(execute(plan_a, out, 0, 1, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.nskipped == 6 && stats.ndone == 0);
  CT_CHECK(ct_sweep_merge(&sw, out, NULL, 0, &nmissing, err, (int)sizeof(err)) == CT_OK);
  ct_sweep_free(&sw);
}

static void test_shards_share(const char* dir) {
  char err[2048], out[512], ref[512], path[700];
  ct_sweep_stats stats;
  char *a, *b;
  pid_t pid;
  snprintf(out, sizeof(out), "%s/shards", dir);
  snprintf(ref, sizeof(ref), "%s/ref", dir);
  CT_CHECK(execute(plan_a, ref, 0, 1, &stats, err, (int)sizeof(err)) == CT_OK);
  pid = holder(plan_a, out, 1, 3, ".lock.shard-1");
  // shard 2/3 of the same sweep runs beside it
  CT_CHECK(execute(plan_a, out, 2, 3, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 2 && stats.nfailed == 0 && stats.wrote_results == 0);
  // refused: shard 1/3 again, another number of shards, another config, the whole sweep
  CT_CHECK(execute(plan_a, out, 1, 3, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, "it runs shard 1/3 already", NULL, NULL));
  CT_CHECK(execute(plan_a, out, 3, 4, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, "split into 3 shards instead of 4", NULL, NULL));
  CT_CHECK(execute(plan_b, out, 3, 3, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, "it runs shard 1/3 of another sweep config", NULL, NULL));
  CT_CHECK(execute(plan_a, out, 0, 1, &stats, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(says(err, "whose runs the whole sweep would run too", NULL, NULL));
  // shard 3/3 joins too (the holder's first workers may have finished before it stopped);
  // the holder writes the results when it ends: those of the whole sweep
  CT_CHECK(execute(plan_a, out, 3, 3, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 2 && stats.nremaining <= 2 &&
           stats.wrote_results == (stats.nremaining == 0));
  CT_CHECK(finish_holder(pid));
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  a = ct_read_file(path, NULL, err, (int)sizeof(err));
  snprintf(path, sizeof(path), "%s/metrics.json", ref);
  b = ct_read_file(path, NULL, err, (int)sizeof(err));
  CT_CHECK(a && b && !strcmp(a, b));
  free(a);
  free(b);
  for (int k = 1; k <= 3; k++) {
    snprintf(path, sizeof(path), "%s/.lock.shard-%d", out, k);
    CT_CHECK(!exists(path));
  }
}

static void test_stale_and_unlocked(const char* dir) {
  char err[2048], out[512], path[700];
  const char* text = "{\"pid\": 999999, \"host\": \"gone\", \"command\": \"ct sweep\", "
                     "\"shard\": 0, \"nshards\": 1, \"plan\": \"x\", \"version\": \"0\"}";
  ct_sweep_stats stats;
  ct_sweep sw;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  // a lock file nobody holds (its process died): removed, the sweep runs
  snprintf(out, sizeof(out), "%s/stale", dir);
  CT_CHECK(ct_mkdir_p(out, err, (int)sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/.lock.all", out);
  CT_CHECK(ct_write_atomic(path, text, strlen(text), err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(execute(plan_a, out, 0, 1, &stats, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(stats.ndone == 6 && !exists(path));
  // lock = 0: no lock file at all
  snprintf(out, sizeof(out), "%s/nolock", dir);
  CT_CHECK(o.lock == 1 && o.resume == CT_SWEEP_RESUME_RERUN);
  o.lock = 0;
  o.jobs = 2;
  o.handle_signals = 0;
  parse(&sw, plan_a);
  CT_CHECK(ct_sweep_execute(&sw, &o, out, &stats, err, (int)sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/.lock", out);
  CT_CHECK(stats.ndone == 6 && !exists(path));
  ct_sweep_free(&sw);
}

// ---------------------------------------------------------------- provenance on resume
// set key of out/runs/<id>/run.json to value (NULL: remove the key)
static void edit_run(const char* out, const char* id, const char* key, const char* value) {
  char path[700], err[512];
  cJSON* r;
  snprintf(path, sizeof(path), "%s/runs/%s/run.json", out, id);
  r = ct_json_load(path, NULL, err, (int)sizeof(err));
  CT_CHECK(r != NULL);
  if (!r) return;
  cJSON_DeleteItemFromObjectCaseSensitive(r, key);
  if (value) cJSON_AddStringToObject(r, key, value);
  CT_CHECK(ct_json_write(path, r, 0, err, (int)sizeof(err)) == CT_OK);
  cJSON_Delete(r);
}

static ct_status resume(const char* out, ct_sweep_resume mode, ct_sweep_stats* stats, char* err,
                        int err_sz) {
  ct_sweep sw;
  ct_sweep_exec_opts o = ct_default_sweep_exec_opts();
  ct_status st;
  o.jobs = 2;
  o.handle_signals = 0;
  o.resume = mode;
  parse(&sw, plan_a);
  st = ct_sweep_execute(&sw, &o, out, stats, err, err_sz);
  ct_sweep_free(&sw);
  return st;
}

static void test_resume_provenance(const char* dir) {
  char err[2048], out[512], path[700];
  ct_sweep_stats s;
  char* before;
  snprintf(out, sizeof(out), "%s/prov", dir);
  CT_CHECK(execute(plan_a, out, 0, 1, &s, err, (int)sizeof(err)) == CT_OK);
  // one run of another version, one of another config, one of another model
  edit_run(out, "0000-a=1-b=4", "version", "0.0.1-old");
  edit_run(out, "0002-a=2-b=4", "config_hash", "fnv1a64:0000000000000000");
  edit_run(out, "0005-a=3-b=5", "model_hash", "fnv1a64:0000000000000001");
  // strict: refused, the runs named, nothing run or rewritten
  snprintf(path, sizeof(path), "%s/metrics.json", out);
  before = ct_read_file(path, NULL, err, (int)sizeof(err));
  CT_CHECK(resume(out, CT_SWEEP_RESUME_STRICT, &s, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  CT_CHECK(says(err, "3 finished run(s) do not match", "0000-a=1-b=4 (another version)",
                "0002-a=2-b=4 (another config), 0005-a=3-b=5 (another model)"));
  CT_CHECK(s.ndone == 0 && s.nstale[CT_SWEEP_STALE_VERSION] == 1 &&
           s.nstale[CT_SWEEP_STALE_CONFIG] == 1 && s.nstale[CT_SWEEP_STALE_MODEL] == 1);
  {
    char* after = ct_read_file(path, NULL, err, (int)sizeof(err));
    CT_CHECK(before && after && !strcmp(before, after));
    free(after);
  }
  // the default reruns exactly those three, and the results are those of a fresh sweep
  CT_CHECK(resume(out, CT_SWEEP_RESUME_RERUN, &s, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(s.ndone == 3 && s.nskipped == 3 && s.nstale[0] == 1 && s.nstale[1] == 1 &&
           s.nstale[2] == 1);
  {
    char* after = ct_read_file(path, NULL, err, (int)sizeof(err));
    CT_CHECK(before && after && !strcmp(before, after));
    free(after);
  }
  free(before);
  // a run.json without provenance (an older program) counts as another version; one without
  // its metrics or cut short is not finished (rerun, not stale)
  edit_run(out, "0001-a=1-b=5", "config_hash", NULL);
  edit_run(out, "0003-a=2-b=5", "metrics", NULL);
  snprintf(path, sizeof(path), "%s/runs/0004-a=3-b=4/run.json", out);
  CT_CHECK(ct_write_atomic(path, "{\"project\": \"coach-trainee\", \"vers", 35, err,
                           (int)sizeof(err)) == CT_OK);
  CT_CHECK(resume(out, CT_SWEEP_RESUME_STRICT, &s, err, (int)sizeof(err)) == CT_ERR_CONFIG);
  CT_CHECK(says(err, "1 finished run(s) do not match", "0001-a=1-b=5 (another version)", NULL));
  CT_CHECK(resume(out, CT_SWEEP_RESUME_RERUN, &s, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(s.ndone == 3 && s.nskipped == 3 && s.nstale[CT_SWEEP_STALE_VERSION] == 1 &&
           s.nstale[CT_SWEEP_STALE_CONFIG] == 0);
  CT_CHECK(resume(out, CT_SWEEP_RESUME_STRICT, &s, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(s.nskipped == 6);
}

int main(void) {
  char tmpl[] = "/tmp/ct_test_sweep_lock.XXXXXX";
  char cmd[128];
  char* dir = mkdtemp(tmpl);
  CT_CHECK(dir != NULL);
  if (dir) {
    test_whole_sweep_holds(dir);
    test_shards_share(dir);
    test_stale_and_unlocked(dir);
    test_resume_provenance(dir);
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
    CT_CHECK(system(cmd) == 0);
  }
  return ct_test_finish("test_sweep_lock");
}
