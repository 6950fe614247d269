// ct_test.h: a minimal test harness. Each test file is one executable; it prints one line
// per failed check and ends with "N passed, N failed" (exit status 1 on any failure).
#ifndef CT_TEST_H
#define CT_TEST_H

#include <math.h>
#include <stdio.h>

static int ct_test_passed_ = 0;
static int ct_test_failed_ = 0;

#define CT_CHECK(cond)                                                              \
  do {                                                                              \
    if (cond) {                                                                     \
      ct_test_passed_++;                                                            \
    } else {                                                                        \
      ct_test_failed_++;                                                            \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);      \
    }                                                                               \
  } while (0)

#define CT_CHECK_NEAR(a, b, tol)                                                    \
  do {                                                                              \
    double ct_a_ = (double)(a), ct_b_ = (double)(b);                                \
    if (fabs(ct_a_ - ct_b_) <= (tol)) {                                             \
      ct_test_passed_++;                                                            \
    } else {                                                                        \
      ct_test_failed_++;                                                            \
      fprintf(stderr, "%s:%d: %s = %.12g, expected %s = %.12g (tol %g)\n", __FILE__, \
              __LINE__, #a, ct_a_, #b, ct_b_, (double)(tol));                       \
    }                                                                               \
  } while (0)

// Print the closing line and return the exit status for main.
static inline int ct_test_finish(const char* name) {
  printf("%s: %d passed, %d failed\n", name, ct_test_passed_, ct_test_failed_);
  return ct_test_failed_ ? 1 : 0;
}

#endif
