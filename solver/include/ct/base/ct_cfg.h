// ct_cfg.h: strict reading of JSON configs into definition structs. Every getter leaves the
// default in place when the key is absent, and fails with a message naming the file and the
// JSON path when the value has the wrong type or lies out of range; ct_cfg_finish rejects the
// keys nobody asked for (typos must not be silently ignored; the nearest known key is named:
// "unknown key (did you mean 'correction'?)").
//
//   ct_cfg c; ct_cfg_begin(&c, "exp.json", err, sizeof err);
//   ct_cfg_obj root; ct_cfg_root(&c, json, &root);
//   ct_cfg_number(&c, &root, "speed", &def.speed, 0.1, 3.0);
//   if (!ct_cfg_finish(&c, &root)) ...   // c.failed tells whether any call failed
#ifndef CT_CFG_H
#define CT_CFG_H

#include <cjson/cJSON.h>

#define CT_CFG_MAX_KEYS 64

typedef struct ct_cfg_ {
  const char* file;   // name used in messages
  char* err;          // caller buffer for the first error
  int err_sz;
  int failed;         // 1 once any call failed (later calls are no-ops returning 0)
} ct_cfg;

typedef struct ct_cfg_obj_ {
  const cJSON* node;                  // the JSON object, NULL when absent (defaults kept)
  char path[256];                     // its JSON path, e.g. "$.coach"
  const char* known[CT_CFG_MAX_KEYS]; // keys read so far
  int nknown;
} ct_cfg_obj;

// Start reading (file names the source in messages).
void ct_cfg_begin(ct_cfg* c, const char* file, char* err, int err_sz);

// Record an error "file: path: message" (printf-style) and mark c failed. Returns 0.
int ct_cfg_error(ct_cfg* c, const char* path, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));

// The root object (must be a JSON object). Returns 1 on success.
int ct_cfg_root(ct_cfg* c, const cJSON* json, ct_cfg_obj* root);

// A child object under key (absent: child->node = NULL, returns 1). Returns 1 on success.
int ct_cfg_object(ct_cfg* c, ct_cfg_obj* parent, const char* key, ct_cfg_obj* child);

// A number in [lo, hi]. Returns 1 on success (absent counts as success).
int ct_cfg_number(ct_cfg* c, ct_cfg_obj* o, const char* key, double* out, double lo, double hi);

// An integer in [lo, hi].
int ct_cfg_int(ct_cfg* c, ct_cfg_obj* o, const char* key, int* out, int lo, int hi);

// A boolean.
int ct_cfg_bool(ct_cfg* c, ct_cfg_obj* o, const char* key, int* out);

// A string copied into out (out_sz bytes, must fit).
int ct_cfg_string(ct_cfg* c, ct_cfg_obj* o, const char* key, char* out, int out_sz);

// A string among choices (NULL-terminated list): *out = its index.
int ct_cfg_choice(ct_cfg* c, ct_cfg_obj* o, const char* key, const char* const* choices, int* out);

// Mark a key as known without reading it (read by other code).
void ct_cfg_accept(ct_cfg_obj* o, const char* key);

// Fail on any key of o that was not read. Returns 1 when c has not failed.
int ct_cfg_finish(ct_cfg* c, ct_cfg_obj* o);

#endif
