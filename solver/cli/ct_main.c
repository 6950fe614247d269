// ct: the Coach-Trainee testbed's command-line front end.
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "ct/base/ct_suggest.h"
#include "ct/base/ct_version.h"

typedef struct {
  const char* name;
  int (*fn)(int argc, char** argv);
  const char* summary;
} ct_subcommand;

static const ct_subcommand subcommands[] = {
  {"transition", ct_cli_transition, "write the transition surface f(d, Delta) as CSV"},
  {"run",        ct_cli_run,        "run one experiment from a JSON config into DIR/run.json"},
  {"sweep",      ct_cli_sweep,      "run a parameter sweep (Cartesian product) on N workers"},
  {"render",     ct_cli_render,     "draw a walk run (coach ghost over trainee): stills, video"},
  {"schema",     ct_cli_schema,     "print the event constants, metric keys and names as JSON"},
  {"correct",    ct_cli_correct,    "correct a BVH clip with the clip default, back on its own skeleton"},
  {"export",     ct_cli_export,     "write a walk run's trainee or coach as BVH (docs/export.md)"},
  {"bvh-info",   ct_cli_bvhinfo,    "find a BVH clip's skeleton, unit, up axis and reference pose"},
};
static const int nsubcommands = (int)(sizeof(subcommands) / sizeof(subcommands[0]));

static void usage(FILE* out) {
  fprintf(out,
          "ct %s: Coach-Trainee motion correction testbed\n"
          "usage: ct <command> [options]   (ct <command> --help for its options)\n\ncommands:\n",
          CT_VERSION_STRING);
  for (int i = 0; i < nsubcommands; i++)
    fprintf(out, "  %-12s %s\n", subcommands[i].name, subcommands[i].summary);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    usage(stdout);
    return 0;
  }
  if (!strcmp(argv[1], "--version")) {
    printf("%s\n", CT_VERSION_STRING);
    return 0;
  }
  for (int i = 0; i < nsubcommands; i++)
    if (!strcmp(argv[1], subcommands[i].name)) return subcommands[i].fn(argc - 1, argv + 1);
  {
    const char* names[sizeof(subcommands) / sizeof(subcommands[0])];
    const char* near;
    for (int i = 0; i < nsubcommands; i++) names[i] = subcommands[i].name;
    near = ct_suggest(argv[1], names, nsubcommands);
    if (near) {
      fprintf(stderr, "ct: unknown command '%s' (did you mean '%s'?)\n", argv[1], near);
      fprintf(stderr, "(ct --help for the commands)\n");
      return 2;
    }
  }
  fprintf(stderr, "ct: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return 2;
}
