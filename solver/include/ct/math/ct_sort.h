// ct_sort.h: doubles sorted ascending, for the medians and percentiles of the modules (one
// comparator for all of them: a NaN compares equal to everything, as each copy did).
#ifndef CT_SORT_H
#define CT_SORT_H

// Sort v[0..n-1] ascending in place (n <= 0: nothing).
void ctu_sort(double* v, int n);

#endif
