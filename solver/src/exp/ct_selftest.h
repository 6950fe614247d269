// ct_selftest.h: private to solver/src/exp: the "selftest" experiment of the table of
// experiments (ct_run.h). Not a public header.
#ifndef CT_SELFTEST_H
#define CT_SELFTEST_H

#include "ct/exp/ct_run.h"

// "selftest": metrics.value = a * b + c (a, b default 1, c default 0), after sleeping sleep_s
// seconds (0 to 60, default 0). It checks the run and sweep machinery (tests/test_sweep.c,
// tests/cli_run.sh, tests/cli_sweep.sh, tests/cli_render.sh, which run it through the `ct`
// program, so the program carries it).
extern const ct_experiment ct_selftest_experiment;

#endif
