// ct_opt.h: config options declared once. A module lists the options of its definition struct
// as an X-macro (CT_WALK_OPTIONS in ct_walk.h, CT_PLANT_OPTIONS in ct_plant.h, ...), one line
// each: the member, the type, the JSON key, the default as config text, the range or the
// choices, the unit and a one-line doc. The list becomes a table of ct_opt (CT_OPT_ROW), and
// from the table come:
//   - the defaults (ct_opt_defaults, in the module's ct_default_*_def);
//   - the JSON reader with its path errors (ct_opt_read, through ct_cfg);
//   - the one range check of a definition built in code (ct_opt_check);
//   - the writer of the effective config (ct_opt_write, in the table's order);
//   - the config section of `ct schema` (ct_opt_schema), from which docs/experiments.md's
//     tables of keys are generated (scripts/options_docs).
//
//   #define CT_FOO_OPTIONS(X) (each line but the last ending with a backslash)
//     X(width, NUM, "width", "0.5", 0, 2, NULL, "m", "the width of the foo")
//     X(kind, CHOICE, "kind", "flat", 0, 0, ct_foo_kind_names, "", "the shape")
//   #define FOO_ROW_(...) CT_OPT_ROW(ct_foo_def, __VA_ARGS__)
//   const ct_opt ct_foo_options[] = {CT_FOO_OPTIONS(FOO_ROW_)};
//
// A member of type CHOICE is an int or an enum (the index of its name), BOOL an int, STR a
// char array. Type DOC declares a key whose reading is the caller's own (a number or a
// string, an object of roles): it is in the schema and the docs, and the generic functions
// skip it. A DEG is a NUM read and written in degrees and kept in radians (value * pi / 180).
#ifndef CT_OPT_H
#define CT_OPT_H

#include <stddef.h>

#include <cjson/cJSON.h>

#include "ct/base/ct_cfg.h"

typedef enum ct_opt_type_ {
  CT_OPT_NUM = 0,     // a finite number in [lo, hi]
  CT_OPT_INT = 1,     // an integer in [lo, hi]
  CT_OPT_BOOL = 2,    // true or false
  CT_OPT_CHOICE = 3,  // one of choices (NULL-terminated), stored as its index
  CT_OPT_STR = 4,     // a string that fits the member
  CT_OPT_DOC = 5,     // read and written by the caller; the table documents it
  CT_OPT_DEG = 6      // a number of degrees in [lo, hi], kept in radians
} ct_opt_type;

typedef struct ct_opt_ {
  const char* key;                // the JSON key in its object
  ct_opt_type type;
  size_t offset, size;            // the member in the definition struct
  const char* def;                // the default as config text ("0.02", "true", "dissymmetric");
                                  // NULL: the module's default function sets it
  double lo, hi;                  // the range (NUM, INT; in config units)
  const char* const* choices;     // CHOICE: the names, NULL-terminated
  const char* unit;               // "m", "s", "deg", "" ...
  const char* doc;                // one line
} ct_opt;

#define CT_OPT_MEMBER_SIZE_(S, m) sizeof(((S*)0)->m)
// One row of a table: the X-macro's fields after the struct type S.
#define CT_OPT_ROW(S, member, type, key, def, lo, hi, choices, unit, doc)                     \
  {key, CT_OPT_##type, offsetof(S, member), CT_OPT_MEMBER_SIZE_(S, member), def, lo, hi,      \
   choices, unit, doc},
// A DOC row (no member).
#define CT_OPT_DOC_ROW(key, def, unit, doc) {key, CT_OPT_DOC, 0, 0, def, 0, 0, NULL, unit, doc},
#define CT_OPT_COUNT(table) ((int)(sizeof(table) / sizeof((table)[0])))

// Enums declared once with their names: #define CT_FOO_LIST(X) X(CT_FOO_A, "a") X(CT_FOO_B, "b")
// gives the enum (typedef enum { CT_FOO_LIST(CT_ENUM_ID) } ct_foo;, values from 0 in order)
// and its NULL-terminated names ({CT_FOO_LIST(CT_ENUM_NAME) NULL}), the choices of an option.
#define CT_ENUM_ID(id, name) id,
#define CT_ENUM_NAME(id, name) name,

// Set every member of base that the table gives a default (def != NULL). Returns 0, or -1 when
// a default does not parse as its type (a bug of the list, caught by the tests).
int ct_opt_defaults(const ct_opt* t, int n, void* base);

// Read every option of the table present in o into base (absent: unchanged), with ct_cfg's
// errors at their JSON path. Returns 1 when c has not failed.
int ct_opt_read(ct_cfg* c, ct_cfg_obj* o, const ct_opt* t, int n, void* base);

// 1 when every option of base is of its type and in its range ("" when NULL is given as err);
// else 0 with "prefix.key: why" in err.
int ct_opt_check(const ct_opt* t, int n, const void* base, const char* prefix, char* err,
                 int err_sz);

// Add every option of base to obj, in the table's order.
void ct_opt_write(cJSON* obj, const ct_opt* t, int n, const void* base);

// The table as JSON: an array of {key, type, default, min, max, choices, unit, doc}, the
// default taken from dflt (the module's default definition) when the row declares none.
cJSON* ct_opt_schema(const ct_opt* t, int n, const void* dflt);

#endif
