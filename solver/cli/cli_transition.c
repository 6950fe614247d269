// ct transition: the transition surface f(d, Delta) as CSV, or every variable of one
// evaluation (inequality or equality constraint) as name=value lines.
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/base/ct_io.h"
#include "ct/math/ct_transition.h"

#define GRID_MAX 1001   // 1001^2 rows, about 30 MB of CSV
#define CT_STR2_(x) #x
#define CT_STR_(x) CT_STR2_(x)

static const ct_cli_opt opts[] = {
    {0, "grid", "N",
     "write the surface f(d, Delta) of paper section 3.1 (errata of NOTES.md)\n"
     "as CSV with the header 'd,delta,f': d on N points of [0,1] (outer loop),\n"
     "Delta on N points of [-1,1] (inner loop), N*N rows, 2 <= N <= " CT_STR_(GRID_MAX)},
    {'o', "out", "FILE",
     "with --grid: write the CSV to FILE atomically (temporary file + rename)\n"
     "instead of stdout"},
    {0, "ti", "X", "inequality: the inverse-kinematics threshold TI (default 0)"},
    {0, "thickness", "W", "zone thickness |TD - TI| >= 0, 0 = strict switch (default 0.02)"},
    {0, "side", "S", "inequality: +1: x >= TI, TD = TI + W; -1: x <= TI, TD = TI - W\n"
                     "(default +1)"},
    {0, "tol", "E", "tolerance for 'on the limit' and 'violated' (default 1e-05)"},
    {0, "xc", "A", "the coach's value (required)"},
    {0, "xt", "B", "the trainee's value (required)"},
    {0, "target", "T", "equality: the value to hold (selects the equality mode)"},
    {0, "band", "B", "equality: the half-width of the band (default 0), 0 <= W <= B\n"
                     "(W default 0)"},
};
#define NOPTS (int)(sizeof(opts) / sizeof(opts[0]))

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct transition --grid N [-o FILE]\n"
          "       ct transition [--ti X] [--thickness W] [--side +1|-1] [--tol E] --xc A --xt B\n"
          "       ct transition --target T [--band B] [--thickness W] [--tol E] --xc A --xt B\n"
          "\n"
          "The inequality constraint on x (units of x, e.g. metres for a height) prints the\n"
          "definition and every variable (min, max, trans, signe, tg, d, D, delta, f, goal, dx,\n"
          "violated) as name=value lines; the equality x = T within +-B (two inequality sides,\n"
          "docs/transition.md) also prints the selected side (lower/upper) and the rule (1-4,\n"
          "docs/transition.md) that chose it.\n"
          "\n"
          "options:\n");
  ct_cli_print_options(out, opts, NOPTS);
  fprintf(out, "\nexit status: 0 success, 1 runtime error, 2 usage error\n");
}

// ---------------------------------------------------------------- argument parsing
static int parse_double(const char* s, double* v) {
  char* end = NULL;
  if (!s || !*s) return 0;
  errno = 0;
  *v = strtod(s, &end);
  return errno == 0 && end && *end == 0 && isfinite(*v);
}

static int parse_grid(const char* s, int* n) {
  char* end = NULL;
  long v;
  if (!s || !*s) return 0;
  errno = 0;
  v = strtol(s, &end, 10);
  if (errno != 0 || !end || *end != 0 || v < 2 || v > GRID_MAX) return 0;
  *n = (int)v;
  return 1;
}

static int usage_error(const char* fmt, const char* arg) {
  fprintf(stderr, "ct transition: ");
  fprintf(stderr, fmt, arg);
  fprintf(stderr, "\n(ct transition --help for the options)\n");
  return 2;
}

// ---------------------------------------------------------------- a growing text buffer
typedef struct {
  char* data;
  size_t len, cap;
  int failed;
} text_buf;

static void buf_printf(text_buf* b, const char* fmt, ...) {
  va_list ap;
  int n;
  if (b->failed) return;
  for (;;) {
    size_t room = b->cap - b->len;
    va_start(ap, fmt);
    n = vsnprintf(b->data ? b->data + b->len : NULL, room, fmt, ap);
    va_end(ap);
    if (n < 0) {
      b->failed = 1;
      return;
    }
    if ((size_t)n < room) {
      b->len += (size_t)n;
      return;
    }
    // grow (at least double) and retry
    size_t cap = b->cap ? 2 * b->cap : 4096;
    while (cap < b->len + (size_t)n + 1) cap *= 2;
    char* p = (char*)realloc(b->data, cap);
    if (!p) {
      b->failed = 1;
      return;
    }
    b->data = p;
    b->cap = cap;
  }
}

// ---------------------------------------------------------------- the surface
static int run_grid(int n, const char* out_path) {
  text_buf b = {NULL, 0, 0, 0};
  char err[512];
  int rc = 0;

  // d outer, Delta inner; both grids hit their end points exactly
  buf_printf(&b, "d,delta,f\n");
  for (int i = 0; i < n; i++) {
    double d = (double)i / (double)(n - 1);
    for (int j = 0; j < n; j++) {
      double delta = (double)(2 * j - (n - 1)) / (double)(n - 1);
      buf_printf(&b, "%.15g,%.15g,%.15g\n", d, delta, ctu_transition_f(d, delta));
    }
  }
  if (b.failed) {
    fprintf(stderr, "ct transition: out of memory for a %d x %d grid\n", n, n);
    free(b.data);
    return 1;
  }

  // stdout or an atomic file
  if (out_path) {
    if (ct_write_atomic(out_path, b.data, b.len, err, (int)sizeof(err)) != CT_OK) {
      fprintf(stderr, "ct transition: %s\n", err);
      rc = 1;
    }
  } else if (fwrite(b.data, 1, b.len, stdout) != b.len || fflush(stdout) != 0) {
    fprintf(stderr, "ct transition: cannot write to stdout\n");
    rc = 1;
  }
  free(b.data);
  return rc;
}

// ---------------------------------------------------------------- one evaluation
static void print_transition(const ctu_transition* tr) {
  printf("min=%.15g\nmax=%.15g\ntrans=%.15g\nsigne=%d\n", tr->min, tr->max, tr->trans, tr->signe);
  printf("tg=%.15g\nd=%.15g\nD=%.15g\ndelta=%.15g\n", tr->tg, tr->d, tr->D, tr->delta);
  printf("f=%.15g\ngoal=%.15g\ndx=%.15g\nviolated=%d\n", tr->f, tr->goal, tr->dx, tr->violated);
}

static void print_ineq_def(const ctu_ineq_def* def) {
  printf("ti=%.15g\ntd=%.15g\nthickness=%.15g\nside=%+d\ntol=%.15g\n", def->ti, ctu_ineq_td(def),
         def->thickness, def->side, def->tol);
}

static int run_ineq(const ctu_ineq_def* def, double xc, double xt) {
  ctu_transition tr;
  if (ctu_ineq_check(def) != CT_OK) {
    fprintf(stderr, "ct transition: invalid inequality definition (%s): thickness and tol must be"
            " finite and >= 0\n", ct_strerror(ctu_ineq_check(def)));
    return 2;
  }
  ctu_ineq_eval(def, xc, xt, &tr);
  printf("kind=inequality\n");
  print_ineq_def(def);
  printf("xc=%.15g\nxt=%.15g\n", xc, xt);
  print_transition(&tr);
  return 0;
}

static int run_eq(const ctu_eq_def* def, double xc, double xt) {
  ctu_ineq_def lo, hi;
  ctu_transition tr;
  int side = 0;
  ctu_eq_rule rule = CT_EQ_RULE_AMBIGUOUS;
  if (ctu_eq_check(def) != CT_OK) {
    fprintf(stderr, "ct transition: invalid equality definition (%s): need 0 <= thickness <= band"
            " and tol >= 0, all finite\n", ct_strerror(ctu_eq_check(def)));
    return 2;
  }
  ctu_eq_sides(def, &lo, &hi);
  ctu_eq_eval(def, xc, xt, &tr, &side, &rule);
  printf("kind=equality\ntarget=%.15g\nband=%.15g\nthickness=%.15g\ntol=%.15g\n", def->target,
         def->band, def->thickness, def->tol);
  printf("td_lo=%.15g\ntd_hi=%.15g\n", ctu_ineq_td(&lo), ctu_ineq_td(&hi));
  printf("xc=%.15g\nxt=%.15g\n", xc, xt);
  printf("selected=%s\nrule=%d\n", side < 0 ? "lower" : "upper", (int)rule);
  // the inequality side that drives the row (thickness and tol are the ones above), then
  // its variables
  const ctu_ineq_def* sel = side < 0 ? &lo : &hi;
  printf("ti=%.15g\ntd=%.15g\nside=%+d\n", sel->ti, ctu_ineq_td(sel), sel->side);
  print_transition(&tr);
  return 0;
}

// ---------------------------------------------------------------- entry point
int ct_cli_transition(int argc, char** argv) {
  ctu_ineq_def ineq = ctu_default_ineq_def();
  ctu_eq_def eq = ctu_default_eq_def();
  const char* out_path;
  const char* val;
  int grid = 0, have_grid = 0, have_xc = 0, have_xt = 0, have_side = 0, have_ti = 0;
  int equality = 0, have_band = 0, have_point_opt = 0;
  double xc = 0.0, xt = 0.0, v = 0.0;
  ct_cli_args a;

  int rc_args = ct_cli_parse("transition", opts, NOPTS, 0, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  if ((val = ct_cli_get(opts, NOPTS, &a, "grid"))) {
    if (!parse_grid(val, &grid))
      return usage_error("--grid needs an integer N with 2 <= N <= " CT_STR_(GRID_MAX)
                         ", got '%s'", val);
    have_grid = 1;
  }
  out_path = ct_cli_get(opts, NOPTS, &a, "out");
  if (out_path && !*out_path) return usage_error("%s needs a file name", "-o");
  if ((val = ct_cli_get(opts, NOPTS, &a, "side"))) {
    if (strcmp(val, "+1") && strcmp(val, "1") && strcmp(val, "-1"))
      return usage_error("--side must be +1 or -1, got '%s'", val);
    ineq.side = (val[0] == '-') ? -1 : 1;
    have_side = have_point_opt = 1;
  }
  // the remaining options all take one finite number
  for (int k = 0; k < NOPTS; k++) {
    const char* name = opts[k].lng;
    if (!a.value[k] || !strcmp(name, "grid") || !strcmp(name, "out") || !strcmp(name, "side"))
      continue;
    if (!parse_double(a.value[k], &v)) {
      char flag[32];
      snprintf(flag, sizeof(flag), "--%s", name);
      return usage_error("%s needs a finite number", flag);
    }
    have_point_opt = 1;
    if (!strcmp(name, "ti")) {
      ineq.ti = v;
      have_ti = 1;
    } else if (!strcmp(name, "thickness")) {
      ineq.thickness = eq.thickness = v;
    } else if (!strcmp(name, "tol")) {
      ineq.tol = eq.tol = v;
    } else if (!strcmp(name, "xc")) {
      xc = v;
      have_xc = 1;
    } else if (!strcmp(name, "xt")) {
      xt = v;
      have_xt = 1;
    } else if (!strcmp(name, "target")) {
      eq.target = v;
      equality = 1;
    } else {
      eq.band = v;
      have_band = 1;
    }
  }

  // one mode at a time
  if (have_grid) {
    if (have_point_opt) return usage_error("%s", "--grid takes no constraint options");
    return run_grid(grid, out_path);
  }
  if (out_path) return usage_error("%s", "-o is only for --grid");
  if (!have_point_opt) {
    usage(stderr);
    return 2;
  }
  if (!have_xc || !have_xt) return usage_error("%s", "--xc and --xt are both required");
  if (have_band && !equality) return usage_error("%s", "--band needs --target");
  if (equality) {
    if (have_side || have_ti)
      return usage_error("%s", "--side and --ti are for an inequality, not with --target");
    return run_eq(&eq, xc, xt);
  }
  return run_ineq(&ineq, xc, xt);
}
