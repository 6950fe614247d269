// ct_clock.c: the monotonic clock (ct_clock.h).
#define _POSIX_C_SOURCE 200809L
#include "ct/base/ct_clock.h"

#include <time.h>

double ct_clock_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
