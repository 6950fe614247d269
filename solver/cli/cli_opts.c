// cli_opts.c: the table-driven option parser of the subcommands (cli_opts.h).
#include "cli_opts.h"

#include <string.h>

#include "ct/base/ct_suggest.h"

int ct_cli_usage_error(const char* cmd, const char* msg) {
  if (msg) fprintf(stderr, "ct %s: %s\n", cmd, msg);
  fprintf(stderr, "(ct %s --help for the options)\n", cmd);
  return 2;
}

// the option named by a ("--out", "--out=V", "-o", "-oV"): its index, *inline_v the value
// written inside the argument (NULL when none); -1 when no option has that name
static int find(const ct_cli_opt* opts, int n, const char* a, const char** inline_v) {
  *inline_v = NULL;
  if (a[1] == '-') {
    const char* name = a + 2;
    size_t len = strcspn(name, "=");
    for (int i = 0; i < n; i++)
      if (opts[i].lng && strlen(opts[i].lng) == len && !strncmp(opts[i].lng, name, len)) {
        if (name[len] == '=') *inline_v = name + len + 1;
        return i;
      }
    return -1;
  }
  for (int i = 0; i < n; i++)
    if (opts[i].shrt && opts[i].shrt == a[1]) {
      if (a[2]) *inline_v = a + 2;
      return i;
    }
  return -1;
}

// "unknown option 'A' (did you mean '--B'?)" on stderr; returns 2
static int unknown(const char* cmd, const ct_cli_opt* opts, int n, const char* a) {
  const char* names[CT_CLI_MAX_OPTS + 1];
  char word[64];
  const char* near;
  int k = 0;
  snprintf(word, sizeof(word), "%.*s", (int)strcspn(a + (a[1] == '-' ? 2 : 1), "="),
           a + (a[1] == '-' ? 2 : 1));
  for (int i = 0; i < n && k < CT_CLI_MAX_OPTS; i++)
    if (opts[i].lng) names[k++] = opts[i].lng;
  names[k++] = "help";
  near = ct_suggest(word, names, k);
  if (near)
    fprintf(stderr, "ct %s: unknown option '%s' (did you mean '--%s'?)\n", cmd, a, near);
  else
    fprintf(stderr, "ct %s: unknown option '%s'\n", cmd, a);
  return ct_cli_usage_error(cmd, NULL);
}

int ct_cli_parse(const char* cmd, const ct_cli_opt* opts, int n, int max_pos,
                 void (*usage)(FILE*), int argc, char** argv, ct_cli_args* out) {
  int options_done = 0;
  char msg[256];
  memset(out, 0, sizeof(*out));
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v;
    int k;
    if (!options_done && !strcmp(a, "--")) {
      options_done = 1;
      continue;
    }
    if (options_done || a[0] != '-' || !a[1]) {
      if (out->npos >= max_pos || out->npos >= CT_CLI_MAX_POS) {
        snprintf(msg, sizeof(msg), "unexpected argument '%s'", a);
        return ct_cli_usage_error(cmd, msg);
      }
      out->pos[out->npos++] = a;
      continue;
    }
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      return 0;
    }
    if ((k = find(opts, n, a, &v)) < 0) return unknown(cmd, opts, n, a);
    if (opts[k].arg && !v) {
      if (i + 1 >= argc) {
        snprintf(msg, sizeof(msg), "%s needs %s", a, opts[k].arg);
        return ct_cli_usage_error(cmd, msg);
      }
      v = argv[++i];
    } else if (!opts[k].arg && v) {
      snprintf(msg, sizeof(msg), "--%s takes no value (got '%s')", opts[k].lng, a);
      return ct_cli_usage_error(cmd, msg);
    }
    if (out->ngiven >= CT_CLI_MAX_GIVEN) return ct_cli_usage_error(cmd, "too many options");
    out->value[k] = opts[k].arg ? v : "";
    out->given_opt[out->ngiven] = k;
    out->given_val[out->ngiven++] = out->value[k];
  }
  return -1;
}

const char* ct_cli_get(const ct_cli_opt* opts, int n, const ct_cli_args* a, const char* lng) {
  for (int i = 0; i < n; i++)
    if (opts[i].lng && !strcmp(opts[i].lng, lng)) return a->value[i];
  return NULL;
}

void ct_cli_print_options(FILE* out, const ct_cli_opt* opts, int n) {
  const ct_cli_opt help = {'h', "help", NULL, "this help"};
  for (int i = 0; i <= n; i++) {
    const ct_cli_opt* o = i < n ? &opts[i] : &help;
    const char* h = o->help;
    char head[64], shrt[8] = "    ";
    if (o->shrt) snprintf(shrt, sizeof(shrt), "-%c, ", o->shrt);
    snprintf(head, sizeof(head), "%s--%s%s%s", shrt, o->lng, o->arg ? " " : "",
             o->arg ? o->arg : "");
    fprintf(out, "  %-22s", head);
    while (h) {
      const char* nl = strchr(h, '\n');
      fprintf(out, " %.*s\n", nl ? (int)(nl - h) : (int)strlen(h), h);
      h = nl ? nl + 1 : NULL;
      if (h) fprintf(out, "  %-22s", "");
    }
  }
}
