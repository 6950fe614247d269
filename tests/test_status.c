// test_status.c: the status codes (ct_status.h): CT_OK is 0, every code has its own message and
// its own name (the header's table, checked literally and against the X-macro list), and an
// unknown code gets "unknown status" / "CT_STATUS_UNKNOWN", never NULL.
#include <stdio.h>
#include <string.h>

#include "ct/base/ct_status.h"
#include "ct_test.h"

// the header's table, written out: a change of either side shows here
static const struct {
  ct_status s;
  const char* name;
  const char* msg;
} table[] = {
    {CT_OK, "CT_OK", "ok"},
    {CT_ERR_ARG, "CT_ERR_ARG", "invalid argument"},
    {CT_ERR_RANGE, "CT_ERR_RANGE", "value out of range"},
    {CT_ERR_SIZE, "CT_ERR_SIZE", "dimension larger than the workspace"},
    {CT_ERR_LAPACK, "CT_ERR_LAPACK", "LAPACK routine failed"},
    {CT_ERR_NUMERIC, "CT_ERR_NUMERIC", "non-finite number"},
    {CT_ERR_MODEL, "CT_ERR_MODEL", "model error"},
    {CT_ERR_IO, "CT_ERR_IO", "input/output error"},
    {CT_ERR_CONFIG, "CT_ERR_CONFIG", "configuration error"},
    {CT_ERR_NOMEM, "CT_ERR_NOMEM", "out of memory"},
    {CT_ERR_NOT_CONVERGED, "CT_ERR_NOT_CONVERGED", "did not converge"},
};
#define NTABLE ((int)(sizeof(table) / sizeof(table[0])))

static void test_codes(void) {
  CT_CHECK(CT_OK == 0);                 // "if (s)" means an error everywhere
  CT_CHECK(CT_STATUS_COUNT == NTABLE);  // the table above is the whole list
  for (int i = 0; i < NTABLE; i++) CT_CHECK((int)table[i].s == i);
}

static void test_every_status(void) {
  for (int i = 0; i < NTABLE; i++) {
    const char* msg = ct_strerror(table[i].s);
    const char* name = ct_status_name(table[i].s);
    CT_CHECK(msg != NULL && name != NULL);
    if (!msg || !name) continue;
    if (strcmp(msg, table[i].msg) != 0 || strcmp(name, table[i].name) != 0) {
      fprintf(stderr, "status %d: '%s' / '%s', expected '%s' / '%s'\n", i, name, msg,
              table[i].name, table[i].msg);
      CT_CHECK(0);
    }
    CT_CHECK(strcmp(msg, "unknown status") != 0);
    CT_CHECK(strcmp(name, "CT_STATUS_UNKNOWN") != 0);
    // every message and name is its own
    for (int j = 0; j < i; j++) {
      CT_CHECK(strcmp(msg, ct_strerror(table[j].s)) != 0);
      CT_CHECK(strcmp(name, ct_status_name(table[j].s)) != 0);
    }
  }
}

// the functions agree with the X-macro list they are generated from
static int list_mismatch = 0, list_count = 0;
#define CHECK_ENTRY_(id, msg)                                                       \
  do {                                                                              \
    list_count++;                                                                   \
    if (strcmp(ct_strerror(id), msg) != 0 || strcmp(ct_status_name(id), #id) != 0) \
      list_mismatch++;                                                              \
  } while (0);
static void test_x_macro(void) {
  CT_STATUS_LIST(CHECK_ENTRY_)
  CT_CHECK(list_mismatch == 0);
  CT_CHECK(list_count == CT_STATUS_COUNT);
}
#undef CHECK_ENTRY_

static void test_unknown(void) {
  const int unknown[] = {CT_STATUS_COUNT, CT_STATUS_COUNT + 1, -1, 1000};
  for (int i = 0; i < 4; i++) {
    const char* msg = ct_strerror((ct_status)unknown[i]);
    const char* name = ct_status_name((ct_status)unknown[i]);
    CT_CHECK(msg != NULL && strcmp(msg, "unknown status") == 0);
    CT_CHECK(name != NULL && strcmp(name, "CT_STATUS_UNKNOWN") == 0);
  }
}

int main(void) {
  test_codes();
  test_every_status();
  test_x_macro();
  test_unknown();
  return ct_test_finish("test_status");
}
