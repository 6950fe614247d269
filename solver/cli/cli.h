// cli.h: subcommands of the `ct` program, one file each (cli_<name>.c).
#ifndef CT_CLI_H
#define CT_CLI_H

// Each returns the process exit status: 0 success, 1 runtime error, 2 usage error.
int ct_cli_transition(int argc, char** argv);
int ct_cli_run(int argc, char** argv);
int ct_cli_sweep(int argc, char** argv);
int ct_cli_render(int argc, char** argv);
int ct_cli_schema(int argc, char** argv);
int ct_cli_export(int argc, char** argv);
int ct_cli_bvhinfo(int argc, char** argv);
int ct_cli_correct(int argc, char** argv);

#endif
