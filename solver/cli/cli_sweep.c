// ct sweep: the Cartesian product of a sweep config, run on worker processes with resume.
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/sweep/ct_sweep.h"

static const ct_cli_opt opts_table[] = {
    {'o', "out", "DIR", "output directory (required)"},
    {'j', "jobs", "N", "worker processes (default: the online cores)"},
    {'q', "quiet", NULL, "no progress on stderr (failures and the summary are still printed)"},
    {'n', "dry-run", NULL, "check the config and list the run ids (of the shard), run nothing"},
    {0, "shard", "K/N",
     "run only shard K of N (1 <= K <= N): the runs whose index i has\n"
     "i % N == K - 1. Shards may share DIR, from several machines; the\n"
     "results are written only once every run of the sweep is finished\n"
     "in DIR, so the last shard to finish completes the sweep"},
    {0, "resume", "MODE",
     "rerun (default): finished runs of another version, config or\n"
     "model are run again; strict: if there are any, run nothing and\n"
     "exit 1 naming them"},
    {0, "no-lock", NULL,
     "do not lock DIR (a file system without flock; you then make sure\n"
     "no two sweeps write DIR at once)"},
    {0, "merge", NULL,
     "run nothing: check that every run is finished in DIR, then write\n"
     "DIR/metrics.json and DIR/summary.csv (else exit 1 naming the\n"
     "missing runs)"},
};
#define NOPTS (int)(sizeof(opts_table) / sizeof(opts_table[0]))

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct sweep CONFIG -o DIR [-j N] [--shard K/N] [--resume=strict] [--no-lock]\n"
          "                [--quiet] [--dry-run]\n"
          "       ct sweep CONFIG -o DIR --merge\n"
          "\n"
          "Run every combination of the sweep config CONFIG ({\"name\", \"base\": run config,\n"
          "\"sweep\": {\"dotted.key\": [values...], ...}}; first key outermost) on N worker\n"
          "processes. Every run config is checked before any run starts: on a problem nothing\n"
          "is written. Each run writes DIR/runs/<id>/request.json then run.json; at the end\n"
          "DIR/metrics.json (all runs, in order) and DIR/summary.csv. DIR/sweep.json is a\n"
          "copy of CONFIG. Formats: docs/experiments.md.\n"
          "\n"
          "Resume: a run is skipped when its run.json is complete and records this program's\n"
          "version and the hashes of the effective config and of the model that this sweep\n"
          "gives the run (and request.json equals its config), so the same command restarted\n"
          "after an interruption (SIGINT, SIGTERM, even SIGKILL: no file is taken for a\n"
          "finished run before run.json, written last and atomically) only runs the rest.\n"
          "Finished runs of another version, config or model are rerun (and counted), or\n"
          "refused with --resume=strict.\n"
          "\n"
          "Lock: DIR is locked against a second sweep writing the same files (DIR/.lock, and\n"
          "DIR/.lock.all or DIR/.lock.shard-K held while running); shards of one sweep share\n"
          "DIR. A refusal names the holder (pid, host, command) and exits 1.\n"
          "\n"
          "options:\n");
  ct_cli_print_options(out, opts_table, NOPTS);
  fprintf(out,
          "\n"
          "-j defaults to the %ld online cores of this machine. Progress goes to stderr: one\n"
          "updated line on a terminal, plain lines otherwise. The summary line (runs done,\n"
          "skipped, failed, wall time) goes to stdout.\n"
          "\n"
          "exit status: 0 every run succeeded, 1 a config error, a failed run or an I/O error,\n"
          "2 usage error; interrupted: the process ends by the signal it received (130, 143)\n",
          sysconf(_SC_NPROCESSORS_ONLN));
}

// ---------------------------------------------------------------- progress
typedef struct {
  int tty;        // stderr is a terminal: one line redrawn with \r
  int quiet;      // no progress (failures still shown)
  int line_open;  // the progress line is on screen
  int jobs;
} progress_state;

static void format_eta(char* out, size_t sz, double s) {
  long t;
  if (s < 0) {
    snprintf(out, sz, "?");
    return;
  }
  t = (long)(s + 0.5);
  if (t < 60)
    snprintf(out, sz, "%lds", t);
  else if (t < 3600)
    snprintf(out, sz, "%ldm%02lds", t / 60, t % 60);
  else
    snprintf(out, sz, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
}

static void clear_line(progress_state* p) {
  if (p->line_open) fputs("\r\033[K", stderr);
  p->line_open = 0;
}

static void on_progress(const ct_sweep_event* ev, void* user) {
  progress_state* p = (progress_state*)user;
  char eta[32];
  if (ev->kind == CT_SWEEP_EV_FAIL) {
    clear_line(p);
    fprintf(stderr, "ct sweep: run %s failed: %s\n", ev->id, ev->error);
  }
  if (p->quiet) return;
  format_eta(eta, sizeof(eta), ev->eta_s);
  if (p->tty) {
    if (ev->kind == CT_SWEEP_EV_STOP) {
      clear_line(p);
      fprintf(stderr, "ct sweep: stopping %d running run(s)...\n", ev->nrunning);
    }
    fprintf(stderr, "\r\033[K[%d/%d] done, eta %s", ev->nfinished, ev->nruns, eta);
    if (ev->nskipped) fprintf(stderr, ", %d skipped", ev->nskipped);
    if (ev->nfailed) fprintf(stderr, ", %d failed", ev->nfailed);
    fflush(stderr);
    p->line_open = 1;
    return;
  }
  switch (ev->kind) {
    case CT_SWEEP_EV_BEGIN:
      fprintf(stderr, "ct sweep: %d runs, %d already done, %d to run on %d worker(s)", ev->nruns,
              ev->nskipped, ev->nruns - ev->nskipped, p->jobs);
      if (ev->nstale)
        fprintf(stderr, " (%d of them finished by another version, config or model: rerun)",
                ev->nstale);
      fprintf(stderr, "\n");
      break;
    case CT_SWEEP_EV_DONE:
      fprintf(stderr, "[%d/%d] done %s, eta %s\n", ev->nfinished, ev->nruns, ev->id, eta);
      break;
    case CT_SWEEP_EV_STOP:
      fprintf(stderr, "ct sweep: stopping %d running run(s)...\n", ev->nrunning);
      break;
    default:
      break;
  }
}

// ---------------------------------------------------------------- the command
// print a usage error (msg may be NULL when already printed); returns 2
static int usage_error(const char* msg) { return ct_cli_usage_error("sweep", msg); }

// "K/N" with 1 <= K <= N <= CT_SWEEP_MAX_RUNS, digits only
static int parse_shard(const char* s, int* k, int* n) {
  char* end;
  long a, b;
  if (!s || *s < '0' || *s > '9') return 0;
  errno = 0;
  a = strtol(s, &end, 10);
  if (errno || *end != '/' || end[1] < '0' || end[1] > '9') return 0;
  b = strtol(end + 1, &end, 10);
  if (errno || *end || b < 1 || b > CT_SWEEP_MAX_RUNS || a < 1 || a > b) return 0;
  *k = (int)a;
  *n = (int)b;
  return 1;
}

// a whole positive integer
static int parse_jobs(const char* s, int* out) {
  char* end;
  long v;
  errno = 0;
  v = strtol(s, &end, 10);
  if (errno || end == s || *end || v < 1 || v > 4096) return 0;
  *out = (int)v;
  return 1;
}

// the command line of ct sweep
typedef struct {
  const char* config_path;
  const char* outdir;
  int quiet, dry, merge;
} sweep_args;

// read argv into a and opts; returns -1 to go on, else the exit status (help, usage error)
static int parse_args(int argc, char** argv, sweep_args* a, ct_sweep_exec_opts* opts) {
  ct_cli_args ca;
  const char* v;
  memset(a, 0, sizeof(*a));
  int rc_args = ct_cli_parse("sweep", opts_table, NOPTS, 1, usage, argc, argv, &ca);
  if (rc_args >= 0) return rc_args;
  a->config_path = ca.npos ? ca.pos[0] : NULL;
  a->outdir = ct_cli_get(opts_table, NOPTS, &ca, "out");
  a->quiet = ct_cli_get(opts_table, NOPTS, &ca, "quiet") != NULL;
  a->dry = ct_cli_get(opts_table, NOPTS, &ca, "dry-run") != NULL;
  a->merge = ct_cli_get(opts_table, NOPTS, &ca, "merge") != NULL;
  if (ct_cli_get(opts_table, NOPTS, &ca, "no-lock")) opts->lock = 0;
  if ((v = ct_cli_get(opts_table, NOPTS, &ca, "jobs")) && !parse_jobs(v, &opts->jobs))
    return usage_error("-j needs a number of workers from 1 to 4096");
  if ((v = ct_cli_get(opts_table, NOPTS, &ca, "resume"))) {
    if (!strcmp(v, "strict"))
      opts->resume = CT_SWEEP_RESUME_STRICT;
    else if (!strcmp(v, "rerun"))
      opts->resume = CT_SWEEP_RESUME_RERUN;
    else
      return usage_error("--resume takes rerun or strict");
  }
  if ((v = ct_cli_get(opts_table, NOPTS, &ca, "shard")) &&
      !parse_shard(v, &opts->shard, &opts->nshards)) {
    fprintf(stderr, "ct sweep: --shard needs K/N with 1 <= K <= N (got '%s')\n", v);
    return usage_error(NULL);
  }
  if (!a->config_path) return usage_error("no CONFIG given");
  if (!a->dry && (!a->outdir || !a->outdir[0]))
    return usage_error("no output directory (-o DIR)");
  if (a->merge && (a->dry || opts->shard > 0))
    return usage_error("--merge runs nothing: it takes neither --shard nor --dry-run");
  return -1;
}

// --dry-run: the run ids (of the shard)
static int dry_run(const ct_sweep* sw, const ct_sweep_exec_opts* opts) {
  char id[CT_SWEEP_ID_SZ];
  for (int i = 0; i < sw->nruns; i++) {
    if (opts->shard > 0 && !ct_sweep_in_shard(i, opts->shard, opts->nshards)) continue;
    ct_sweep_run_id(sw, i, id, (int)sizeof(id));
    printf("%s\n", id);
  }
  return 0;
}

// --merge: the results of a sweep whose runs are all finished in outdir
static int merge_results(const ct_sweep* sw, const char* outdir) {
  char err[CT_ERR_MSG_SZ];
  int nmissing = 0;
  ct_status st = ct_sweep_merge(sw, outdir, NULL, 0, &nmissing, err, (int)sizeof(err));
  if (st != CT_OK) {
    fprintf(stderr, "ct sweep: %s\n", err);
    if (nmissing > 0)
      fprintf(stderr, "ct sweep: metrics.json not written; run the missing shards (same "
                      "command with --shard K/N), then --merge again\n");
  } else {
    printf("sweep %s: %d runs finished in %s: metrics.json and summary.csv written\n", sw->name,
           sw->nruns, outdir);
  }
  return st == CT_OK ? 0 : 1;
}

// the summary of a sweep that ran to its end (not interrupted)
static void print_summary(const ct_sweep* sw, const ct_sweep_exec_opts* opts,
                          const ct_sweep_stats* stats, const char* outdir) {
  const int* ns = stats->nstale;
  if (ns[0] + ns[1] + ns[2] > 0)
    printf("sweep %s: %d finished run(s) rerun: %d of another program version, %d of another "
           "config, %d of another model\n",
           sw->name, ns[0] + ns[1] + ns[2], ns[CT_SWEEP_STALE_VERSION],
           ns[CT_SWEEP_STALE_CONFIG], ns[CT_SWEEP_STALE_MODEL]);
  if (opts->shard > 0) {
    // the shard's runs, then where the whole sweep stands
    printf("sweep %s: shard %d/%d (runs i %% %d == %d): %d of %d runs: %d done, %d skipped, "
           "%d failed, wall %.2f s (-j %d) -> %s\n",
           sw->name, opts->shard, opts->nshards, opts->nshards, opts->shard - 1, stats->nruns,
           sw->nruns, stats->ndone, stats->nskipped, stats->nfailed, stats->wall_s, opts->jobs,
           outdir);
    if (stats->wrote_results)
      printf("sweep %s: all %d runs finished: metrics.json and summary.csv written\n", sw->name,
             sw->nruns);
    else
      printf("sweep %s: %d of %d runs remain: metrics.json not written (the last shard to "
             "finish writes it; --merge checks)\n",
             sw->name, stats->nremaining, sw->nruns);
  } else {
    printf("sweep %s: %d runs: %d done, %d skipped, %d failed, wall %.2f s (-j %d) -> %s\n",
           sw->name, stats->nruns, stats->ndone, stats->nskipped, stats->nfailed, stats->wall_s,
           opts->jobs, outdir);
  }
}

// run the sweep with progress; returns the exit status (frees sw; an interrupted sweep ends
// the process by the signal it received)
static int run_sweep(ct_sweep* sw, ct_sweep_exec_opts* opts, const char* outdir, int quiet) {
  char err[CT_ERR_MSG_SZ];
  ct_sweep_stats stats;
  progress_state prog;
  ct_status st;
  prog.tty = isatty(STDERR_FILENO);
  prog.quiet = quiet;
  prog.line_open = 0;
  prog.jobs = opts->jobs;
  opts->progress = on_progress;
  opts->user = &prog;
  st = ct_sweep_execute(sw, opts, outdir, &stats, err, (int)sizeof(err));
  clear_line(&prog);
  if (st != CT_OK) {
    fprintf(stderr, "ct sweep: %s\n", err);
    ct_sweep_free(sw);
    return 1;
  }
  if (stats.interrupted) {
    int sig = stats.interrupted;
    printf("sweep %s: interrupted by %s: %d done, %d skipped, %d failed, %d not run, wall %.2f s\n",
           sw->name, sig == SIGINT ? "SIGINT" : "SIGTERM", stats.ndone, stats.nskipped,
           stats.nfailed, stats.nruns - stats.ndone - stats.nskipped - stats.nfailed,
           stats.wall_s);
    fprintf(stderr, "ct sweep: interrupted; the same command resumes the sweep\n");
    fflush(NULL);
    ct_sweep_free(sw);
    // end by the same signal, so that the caller sees what happened
    signal(sig, SIG_DFL);
    raise(sig);
    return 128 + sig;
  }
  print_summary(sw, opts, &stats, outdir);
  ct_sweep_free(sw);
  return stats.nfailed ? 1 : 0;
}

int ct_cli_sweep(int argc, char** argv) {
  char err[CT_ERR_MSG_SZ];
  sweep_args a;
  ct_sweep sw;
  ct_sweep_exec_opts opts = ct_default_sweep_exec_opts();
  int rc = parse_args(argc, argv, &a, &opts);
  if (rc >= 0) return rc;
  // read and check every run before anything is written
  if (ct_sweep_load(&sw, a.config_path, err, (int)sizeof(err)) != CT_OK ||
      ct_sweep_validate_isolated(&sw, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "ct sweep: %s\n", err);
    ct_sweep_free(&sw);
    return 1;
  }
  if (a.dry || a.merge) {
    rc = a.dry ? dry_run(&sw, &opts) : merge_results(&sw, a.outdir);
    ct_sweep_free(&sw);
    return rc;
  }
  return run_sweep(&sw, &opts, a.outdir, a.quiet);
}
