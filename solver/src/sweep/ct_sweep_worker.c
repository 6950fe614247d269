// ct_sweep_worker.c: the worker processes of a sweep's pool (ct_sweep_int.h): started when a
// slot first needs one and kept for the runs that follow, so that a worker reuses what its
// runs share (compiled walkers, calibrations: ct_walkcache.h) and pays the start of a process
// once. The parent writes a run index into the worker's request pipe; the worker runs the run
// (run.json written), writes its answer (index, ct_status, length, error message) into its
// answer pipe and wakes the parent with SIGCHLD, which the parent's sigtimedwait waits for
// anyway; end of file on the request pipe ends it. A worker that dies (a crash, an exit, a
// signal) fails the run it had, as a process per run did (ct_sweep_pool.c); the slot's next
// run starts a new worker.
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ct/exp/ct_run.h"
#include "ct/exp/ct_walkcache.h"
#include "ct_sweep_int.h"

// n bytes through fd, restarted after a signal; 1 when all went
static int write_full(int fd, const void* buf, size_t n) {
  const char* p = (const char*)buf;
  while (n > 0) {
    ssize_t k = write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return 0;
    p += k;
    n -= (size_t)k;
  }
  return 1;
}

// n bytes from fd; 1 when all came (0 at end of file or on an error)
static int read_full(int fd, void* buf, size_t n) {
  char* p = (char*)buf;
  while (n > 0) {
    ssize_t k = read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return 0;
    p += k;
    n -= (size_t)k;
  }
  return 1;
}

// ---------------------------------------------------------------- in the worker
// libopenblas's own threads (OpenBLAS only, hence weak: absent with another BLAS). A worker
// runs one small SVD at a time; a second OpenBLAS thread would only spin in sched_yield on
// the core that another worker needs (docs/benchmark.md, "Sweep set-up cost").
extern void openblas_set_num_threads(int n) __attribute__((weak));

// run i into its directory: its ct_status, msg its error
static ct_status worker_run(ct_sweep_ctx* x, int i, char* msg, int msg_sz) {
  char dir[4096];
  ct_status st;
  ct_run_opts o = ct_default_run_opts();
  cJSON* cfg = ct_sweep_run_config(x->sw, i);
  msg[0] = 0;
  o.source = x->sw->source;
  o.quiet = 1;
  ct_sweep_run_dir(x, i, dir, sizeof(dir));
  st = cfg ? ct_run_experiment(cfg, &o, dir, msg, msg_sz) : CT_ERR_NOMEM;
  if (!cfg) snprintf(msg, (size_t)msg_sz, "out of memory");
  cJSON_Delete(cfg);
  return st;
}

// the worker (req, ans: its ends of the two pipes): the runs it is sent, until end of file
static void worker_main(ct_sweep_ctx* x, int req, int ans, ct_sweep_worker* slots,
                        const sigset_t* oldmask) {
  char msg[CT_SWEEP_ANSWER_SZ];
  pid_t parent = getppid();
  int i, head[3];
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  signal(SIGCHLD, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  sigprocmask(SIG_SETMASK, oldmask, NULL);
  ct_sweep_worker_orphan_guard(x);  // dies with the parent
  for (int s = 0; s < x->opts->jobs; s++)  // the other workers' pipes: theirs alone
    if (slots[s].pid > 0) {
      if (slots[s].fd >= 0) close(slots[s].fd);
      close(slots[s].req);
    }
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  ct_walkcache_enable(16);
  while (read_full(req, &i, sizeof(i))) {
    ct_status st = worker_run(x, i, msg, (int)sizeof(msg));
    head[0] = i;
    head[1] = (int)st;
    head[2] = (int)strlen(msg);
    if (!write_full(ans, head, sizeof(head)) || !write_full(ans, msg, (size_t)head[2])) break;
    kill(parent, SIGCHLD);  // wakes the parent's sigtimedwait
  }
  _exit(0);
}

// ---------------------------------------------------------------- in the parent
// a new worker in slot s; 0 with msg set when it cannot start
static int spawn_worker(ct_sweep_ctx* x, ct_sweep_worker* slots, int s, const sigset_t* oldmask,
                        char* msg, size_t msg_sz) {
  int req[2] = {-1, -1}, ans[2] = {-1, -1};
  pid_t pid = -1;
  if (pipe(req) == 0 && pipe(ans) == 0) {
    fflush(NULL);
    pid = fork();
  }
  if (pid < 0) {
    snprintf(msg, msg_sz, "cannot start a worker: %s", strerror(errno));
    for (int k = 0; k < 2; k++) {
      if (req[k] >= 0) close(req[k]);
      if (ans[k] >= 0) close(ans[k]);
    }
    return 0;
  }
  if (pid == 0) {
    close(req[1]);
    close(ans[0]);
    worker_main(x, req[0], ans[1], slots, oldmask);
  }
  close(req[0]);
  close(ans[1]);
  slots[s].pid = pid;
  slots[s].fd = ans[0];
  slots[s].req = req[1];
  slots[s].index = -1;
  return 1;
}

void ct_sweep_worker_close(ct_sweep_worker* w) {
  if (w->fd >= 0) close(w->fd);
  if (w->req >= 0) close(w->req);
  w->pid = 0;
  w->fd = w->req = w->index = -1;
}

// the worker of slot w killed and reaped, its pipes closed
static void drop_worker(ct_sweep_worker* w) {
  int status;
  kill(w->pid, SIGKILL);
  while (waitpid(w->pid, &status, 0) < 0 && errno == EINTR) {
  }
  ct_sweep_worker_close(w);
}

int ct_sweep_worker_send(ct_sweep_ctx* x, int i, ct_sweep_worker* slots, int s,
                         const sigset_t* oldmask, char* msg, size_t msg_sz) {
  for (int attempt = 0; attempt < 2; attempt++) {
    if (slots[s].pid == 0 && !spawn_worker(x, slots, s, oldmask, msg, msg_sz)) return 0;
    if (write_full(slots[s].req, &i, sizeof(i))) return 1;
    drop_worker(&slots[s]);  // EPIPE (SIGPIPE ignored while the pool runs): it died idle
  }
  snprintf(msg, msg_sz, "the worker died before it took the run");
  return 0;
}

int ct_sweep_worker_answer(ct_sweep_worker* w, int* st, char* msg, size_t msg_sz) {
  struct pollfd pfd;
  int head[3];
  if (w->index < 0 || w->fd < 0) return 0;
  pfd.fd = w->fd;
  pfd.events = POLLIN;
  pfd.revents = 0;
  if (poll(&pfd, 1, 0) <= 0 || !(pfd.revents & (POLLIN | POLLHUP | POLLERR))) return 0;
  if (!read_full(w->fd, head, sizeof(head)) || head[0] != w->index || head[2] < 0 ||
      (size_t)head[2] >= msg_sz || !read_full(w->fd, msg, (size_t)head[2])) {
    // no whole answer: the worker died, or is broken; its end (waitpid) fails the run
    close(w->fd);
    w->fd = -1;
    kill(w->pid, SIGKILL);
    return 0;
  }
  msg[head[2]] = 0;
  *st = head[1];
  return 1;
}

void ct_sweep_workers_stop(ct_sweep_worker* slots, int jobs) {
  for (int s = 0; s < jobs; s++)
    if (slots[s].pid > 0 && slots[s].req >= 0) {
      close(slots[s].req);  // end of file: the worker returns
      slots[s].req = -1;
    }
  for (int s = 0; s < jobs; s++) {
    int status;
    if (slots[s].pid <= 0) continue;
    while (waitpid(slots[s].pid, &status, 0) < 0 && errno == EINTR) {
    }
    ct_sweep_worker_close(&slots[s]);
  }
}
