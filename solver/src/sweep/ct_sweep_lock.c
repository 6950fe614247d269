// ct_sweep_lock.c: the locks of a sweep's output directory (ct_sweep_int.h). Every writer of
// DIR holds a member file DIR/.lock.all (a whole sweep) or DIR/.lock.shard-K (shard K) with
// flock(LOCK_EX) for as long as it runs; its text says who it is (pid, host, command, the
// sweep's plan hash, the program version, K and N). A writer joins under DIR/.lock, the
// directory lock, held only while it reads the other members and writes its own, so that two
// writers never join at the same moment. Members whose flock is free are stale (their
// process died: the kernel released the lock) and are removed. Rules: docs/experiments.md.
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <time.h>
#include <unistd.h>

#include "ct/base/ct_hash.h"
#include "ct/base/ct_io.h"
#include "ct/base/ct_version.h"
#include "ct_sweep_int.h"

#define DIR_LOCK_WAIT_S 600.0  // longest wait for the directory lock (s)

// who holds (or wants) a member file
typedef struct {
  long pid;
  char host[256];
  char command[1024];
  int shard, nshards;      // shard 0, nshards 1: the whole sweep
  char plan[CT_HASH_TEXT_SZ];
  char version[64];
} member;

// ---------------------------------------------------------------- who we are
void ct_sweep_plan_hash(const ct_sweep* sw, char out[CT_HASH_TEXT_SZ]) {
  char* text = cJSON_PrintUnformatted(sw->json);
  ct_hash_text(ct_hash_str(CT_HASH_INIT, text ? text : sw->source), out);
  cJSON_free(text);
}

// this process's command line (/proc/self/cmdline, arguments joined by spaces)
static void own_command(char* out, size_t out_sz) {
  FILE* f = fopen("/proc/self/cmdline", "rb");
  size_t n = f ? fread(out, 1, out_sz - 1, f) : 0;
  if (f) fclose(f);
  if (n == 0) {
    snprintf(out, out_sz, "pid %ld", (long)getpid());
    return;
  }
  while (n > 0 && out[n - 1] == 0) n--;
  for (size_t i = 0; i < n; i++)
    if (out[i] == 0) out[i] = ' ';
  out[n] = 0;
}

static void own_member(member* me, const ct_sweep* sw, int shard, int nshards) {
  memset(me, 0, sizeof(*me));
  me->pid = (long)getpid();
  if (gethostname(me->host, sizeof(me->host) - 1) != 0) snprintf(me->host, sizeof(me->host), "?");
  own_command(me->command, sizeof(me->command));
  me->shard = shard;
  me->nshards = shard > 0 ? nshards : 1;
  ct_sweep_plan_hash(sw, me->plan);
  snprintf(me->version, sizeof(me->version), "%s", ct_version());
}

static char* member_text(const member* m) {
  cJSON* j = cJSON_CreateObject();
  char* text;
  cJSON_AddNumberToObject(j, "pid", (double)m->pid);
  cJSON_AddStringToObject(j, "host", m->host);
  cJSON_AddStringToObject(j, "command", m->command);
  cJSON_AddNumberToObject(j, "shard", m->shard);
  cJSON_AddNumberToObject(j, "nshards", m->nshards);
  cJSON_AddStringToObject(j, "plan", m->plan);
  cJSON_AddStringToObject(j, "version", m->version);
  text = cJSON_PrintUnformatted(j);
  cJSON_Delete(j);
  return text;
}

// read a member file's text (fd open); 0 when it is not a member's
static int member_read(int fd, member* m) {
  char buf[2048];
  ssize_t n = pread(fd, buf, sizeof(buf) - 1, 0);
  cJSON* j;
  const cJSON* v;
  memset(m, 0, sizeof(*m));
  if (n <= 0) return 0;
  buf[n] = 0;
  if (!(j = cJSON_Parse(buf))) return 0;
  m->pid = cJSON_IsNumber(v = cJSON_GetObjectItem(j, "pid")) ? (long)v->valuedouble : 0;
  m->shard = cJSON_IsNumber(v = cJSON_GetObjectItem(j, "shard")) ? v->valueint : 0;
  m->nshards = cJSON_IsNumber(v = cJSON_GetObjectItem(j, "nshards")) ? v->valueint : 1;
  if (cJSON_IsString(v = cJSON_GetObjectItem(j, "host")))
    snprintf(m->host, sizeof(m->host), "%s", v->valuestring);
  if (cJSON_IsString(v = cJSON_GetObjectItem(j, "command")))
    snprintf(m->command, sizeof(m->command), "%s", v->valuestring);
  if (cJSON_IsString(v = cJSON_GetObjectItem(j, "plan")))
    snprintf(m->plan, sizeof(m->plan), "%s", v->valuestring);
  if (cJSON_IsString(v = cJSON_GetObjectItem(j, "version")))
    snprintf(m->version, sizeof(m->version), "%s", v->valuestring);
  cJSON_Delete(j);
  return 1;
}

// ---------------------------------------------------------------- the rules
// why holder h and me (merging: a merge, which writes only the results) cannot share the
// directory, into why; 0 when they can
static int conflict(const member* me, const member* h, int merging, char* why, size_t why_sz) {
  char what[64];
  snprintf(what, sizeof(what), "shard %d/%d", h->shard, h->nshards);
  if (h->shard == 0)
    snprintf(why, why_sz, "it runs the whole sweep%s",
             strcmp(h->plan, me->plan) ? " of another config" : "");
  else if (strcmp(h->plan, me->plan))
    snprintf(why, why_sz, "it runs %s of another sweep config (plan %s, here %s)", what, h->plan,
             me->plan);
  else if (merging)
    return 0;  // shards of this sweep: the merge finds their runs missing or finished
  else if (me->shard == 0)
    snprintf(why, why_sz, "it runs %s of this sweep, whose runs the whole sweep would run too",
             what);
  else if (h->nshards != me->nshards)
    snprintf(why, why_sz, "it runs %s of this sweep, split into %d shards instead of %d: their "
             "runs overlap", what, h->nshards, me->nshards);
  else if (strcmp(h->version, me->version))
    snprintf(why, why_sz, "it runs %s of this sweep with another program version (%s, here %s)",
             what, h->version, me->version);
  else if (h->shard == me->shard)
    snprintf(why, why_sz, "it runs %s already", what);
  else
    return 0;
  return 1;
}

// the refusal: the directory, the holder and why
static void refuse(const char* outdir, const char* path, const member* h, const char* why,
                   char* err, int err_sz) {
  char host[256], alive[96] = "";
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = 0;
  host[sizeof(host) - 1] = 0;
  if (!strcmp(host, h->host) && h->pid > 0 && kill((pid_t)h->pid, 0) != 0 && errno == ESRCH)
    snprintf(alive, sizeof(alive), "; that process has exited, its workers still hold the lock");
  snprintf(err, (size_t)err_sz,
           "%s: locked by another sweep: pid %ld on %s (%s): %s%s; wait for it to end or "
           "write into another directory (lock file %s)",
           outdir, h->pid, h->host[0] ? h->host : "?", h->command[0] ? h->command : "?", why,
           alive, path);
}

// ---------------------------------------------------------------- the directory lock
// flock is not available on this file system
static int unsupported(int e) {
  return e == ENOLCK || e == EOPNOTSUPP || e == ENOSYS || e == EINVAL;
}

// the message of a flock that failed (not EWOULDBLOCK)
static void lock_error(const char* path, char* err, int err_sz) {
  int e = errno;
  snprintf(err, (size_t)err_sz, "%s: cannot lock: %s%s", path, strerror(e),
           unsupported(e) ? " (a file system without flock, e.g. Lustre mounted without "
                            "-o flock: see docs/experiments.md; --no-lock skips the lock)"
                          : "");
}

ct_status ct_sweep_lock_dir(const char* outdir, int optional, int* fd, char* err, int err_sz) {
  char path[4200];
  double waited = 0;
  struct timespec nap = {0, 20 * 1000 * 1000};
  ct_status st;
  *fd = -1;
  if ((st = ct_mkdir_p(outdir, err, err_sz)) != CT_OK) return st;
  snprintf(path, sizeof(path), "%s/.lock", outdir);
  if ((*fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666)) < 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot open: %s", path, strerror(errno));
    return CT_ERR_IO;
  }
  // held briefly by the others (joining, a merge): wait, but not for ever
  while (flock(*fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK && errno != EINTR) {
      int e = errno;
      lock_error(path, err, err_sz);
      close(*fd);
      *fd = -1;
      return optional && unsupported(e) ? CT_OK : CT_ERR_IO;
    }
    if (waited >= DIR_LOCK_WAIT_S) {
      snprintf(err, (size_t)err_sz, "%s: still held by another sweep after %.0f s", path, waited);
      close(*fd);
      *fd = -1;
      return CT_ERR_IO;
    }
    nanosleep(&nap, NULL);
    waited += 0.02;
  }
  return CT_OK;
}

void ct_sweep_unlock_dir(int fd) {
  if (fd >= 0) close(fd);  // closing the only descriptor releases the flock
}

// every live member of outdir checked against me (the directory lock held); stale member
// files (their flock free: the holder died) are removed
static ct_status check_members(const char* outdir, const member* me, int merging, char* err,
                               int err_sz) {
  char path[4400], why[512];
  DIR* d = opendir(outdir);
  struct dirent* e;
  ct_status st = CT_OK;
  if (!d) {
    snprintf(err, (size_t)err_sz, "%s: cannot read the directory: %s", outdir, strerror(errno));
    return CT_ERR_IO;
  }
  while (st == CT_OK && (e = readdir(d)) != NULL) {
    member h;
    int fd;
    if (strncmp(e->d_name, ".lock.", 6)) continue;
    snprintf(path, sizeof(path), "%s/%s", outdir, e->d_name);
    if ((fd = open(path, O_RDWR | O_CLOEXEC)) < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      unlink(path);  // stale
    } else if (errno != EWOULDBLOCK) {
      lock_error(path, err, err_sz);
      st = CT_ERR_IO;
    } else if (!member_read(fd, &h)) {
      refuse(outdir, path, &h, "its lock file cannot be read", err, err_sz);
      st = CT_ERR_IO;
    } else if (conflict(me, &h, merging, why, sizeof(why))) {
      refuse(outdir, path, &h, why, err, err_sz);
      st = CT_ERR_IO;
    }
    close(fd);
  }
  closedir(d);
  return st;
}

// ---------------------------------------------------------------- joining and leaving
// write me into a new member file of outdir, flock'ed (the directory lock held)
static ct_status add_member(ct_sweep_lock* l, const char* outdir, const member* me, char* err,
                            int err_sz) {
  char* text = member_text(me);
  size_t n = text ? strlen(text) : 0;
  if (me->shard > 0)
    snprintf(l->path, sizeof(l->path), "%s/.lock.shard-%d", outdir, me->shard);
  else
    snprintf(l->path, sizeof(l->path), "%s/.lock.all", outdir);
  l->fd = open(l->path, O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (l->fd < 0 || !text) {
    snprintf(err, (size_t)err_sz, "%s: cannot create: %s", l->path,
             text ? strerror(errno) : "out of memory");
  } else if (flock(l->fd, LOCK_EX | LOCK_NB) != 0) {
    lock_error(l->path, err, err_sz);
  } else if (pwrite(l->fd, text, n, 0) != (ssize_t)n) {
    snprintf(err, (size_t)err_sz, "%s: cannot write: %s", l->path, strerror(errno));
  } else {
    cJSON_free(text);
    return CT_OK;
  }
  cJSON_free(text);
  if (l->fd >= 0) {
    unlink(l->path);
    close(l->fd);
  }
  l->fd = -1;
  return CT_ERR_IO;
}

ct_status ct_sweep_lock_join(ct_sweep_lock* l, const ct_sweep* sw, const char* outdir, int shard,
                             int nshards, char* err, int err_sz) {
  member me;
  int dfd;
  ct_status st;
  l->fd = -1;
  l->path[0] = 0;
  own_member(&me, sw, shard, nshards);
  if ((st = ct_sweep_lock_dir(outdir, 0, &dfd, err, err_sz)) != CT_OK) return st;
  if ((st = check_members(outdir, &me, 0, err, err_sz)) == CT_OK)
    st = add_member(l, outdir, &me, err, err_sz);
  ct_sweep_unlock_dir(dfd);
  return st;
}

void ct_sweep_lock_leave(ct_sweep_lock* l) {
  if (l->fd < 0) return;
  // removed while still locked: a joiner that finds the lock free can then never see a file
  // that a later writer of the same name has just created
  unlink(l->path);
  close(l->fd);
  l->fd = -1;
}

ct_status ct_sweep_lock_merge(const ct_sweep* sw, const char* outdir, int* dfd, char* err,
                              int err_sz) {
  member me;
  ct_status st;
  own_member(&me, sw, 0, 1);
  if ((st = ct_sweep_lock_dir(outdir, 1, dfd, err, err_sz)) != CT_OK || *dfd < 0) return st;
  if ((st = check_members(outdir, &me, 1, err, err_sz)) != CT_OK) {
    ct_sweep_unlock_dir(*dfd);
    *dfd = -1;
  }
  return st;
}

// ---------------------------------------------------------------- workers
void ct_sweep_worker_orphan_guard(const ct_sweep_ctx* x) {
#ifdef __linux__
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) == 0 && (long)getppid() != x->parent) _exit(1);
#else
  (void)x;
#endif
}
