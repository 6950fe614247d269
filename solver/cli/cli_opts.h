// cli_opts.h: the one option parser of the ct subcommands. An option is declared once, in a
// table: its short and long forms, its argument's name, its help. From the table come the
// parsing (-o DIR, -oDIR, --out DIR, --out=DIR alike; -- ends the options), the options part
// of --help, and the answer to an unknown option: "did you mean" the nearest declared one.
#ifndef CT_CLI_OPTS_H
#define CT_CLI_OPTS_H

#include <stdio.h>

#define CT_CLI_MAX_OPTS 24
#define CT_CLI_MAX_POS 8
#define CT_CLI_MAX_GIVEN 64

typedef struct ct_cli_opt_ {
  char shrt;          // short form letter ('o' for -o), 0 for none
  const char* lng;    // long form without the dashes ("out" for --out)
  const char* arg;    // the argument's name in the help ("DIR"), NULL for a flag
  const char* help;   // its help; "\n" starts a continuation line
} ct_cli_opt;

typedef struct ct_cli_args_ {
  const char* value[CT_CLI_MAX_OPTS];  // option i's argument (the last one given), or "" for a
                                       // flag; NULL when absent
  const char* pos[CT_CLI_MAX_POS];     // the positional arguments, in order
  int npos;
  int given_opt[CT_CLI_MAX_GIVEN];     // every option given, in order (a repeatable option's
  const char* given_val[CT_CLI_MAX_GIVEN];  // values: --map A --map B): its index and value
  int ngiven;
} ct_cli_args;

// Parse argv[1 .. argc - 1] (argv[0] is the subcommand's name) against opts (n of them; -h and
// --help are implicit: they print usage(stdout)). Returns -1 to go on; else the exit status:
// 0 after the help, 2 after a usage error (an unknown option, a missing argument, a flag given
// one, more than max_pos positional arguments, more than CT_CLI_MAX_GIVEN options), printed as
// "ct CMD: ..." with a pointer to --help on stderr.
int ct_cli_parse(const char* cmd, const ct_cli_opt* opts, int n, int max_pos,
                 void (*usage)(FILE*), int argc, char** argv, ct_cli_args* out);

// The value of the option whose long form is lng, or NULL when it was not given.
const char* ct_cli_get(const ct_cli_opt* opts, int n, const ct_cli_args* a, const char* lng);

// The options part of a help text: one line per option ("  -o, --out DIR   help").
void ct_cli_print_options(FILE* out, const ct_cli_opt* opts, int n);

// Print "ct CMD: msg" (msg may be NULL) and the pointer to --help on stderr; returns 2.
int ct_cli_usage_error(const char* cmd, const char* msg);

#endif
