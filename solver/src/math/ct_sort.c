// ct_sort.c: doubles sorted ascending (ct_sort.h).
#include "ct/math/ct_sort.h"

#include <stdlib.h>

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

void ctu_sort(double* v, int n) {
  if (v && n > 1) qsort(v, (size_t)n, sizeof(double), cmp_double);
}
