// ct transition: placeholder until the transition module lands.
#include <stdio.h>
#include "cli.h"
int ct_cli_transition(int argc, char** argv) {
  (void)argc; (void)argv;
  fprintf(stderr, "ct transition: not implemented yet\n");
  return 1;
}
