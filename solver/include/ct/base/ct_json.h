// ct_json.h: JSON files in and out: parse a file with its syntax errors located (file, line,
// column), write a JSON tree atomically (ct_io.h). Reading a parsed config into definition
// structs, with JSON paths in the messages, is ct_cfg.h.
//
//   char err[512];
//   cJSON* cfg = ct_json_load("exp.json", NULL, err, sizeof err);   // NULL: err says why
//   ...
//   ct_json_write("out/request.json", cfg, 0, err, sizeof err);
//   cJSON_Delete(cfg);
#ifndef CT_JSON_H
#define CT_JSON_H

#include <stddef.h>
#include <cjson/cJSON.h>
#include "ct/base/ct_status.h"

// Read and parse a JSON file (caller frees with cJSON_Delete). Syntax errors name the file,
// the line and the column ("exp.json: line 3, column 14: invalid JSON near '...'"); a file
// that cannot be read is named with the reason (ct_read_file). When text is not NULL, *text
// receives the raw file content (caller frees with free()), NULL on failure.
cJSON* ct_json_load(const char* path, char** text, char* err, int err_sz);
// The same, refusing a file of more than max_bytes (0: no bound) before it is parsed, what
// naming the kind of file (ct_read_file_max).
cJSON* ct_json_load_max(const char* path, size_t max_bytes, const char* what, char** text,
                        char* err, int err_sz);
// A config a user writes (a run's, a sweep's): at most CT_JSON_CONFIG_MAX_BYTES, so that a
// huge file is refused before cJSON builds its tree (about 80 bytes a number, 40 times the
// text). The project's largest config is a few kB.
#define CT_JSON_CONFIG_MAX_BYTES ((size_t)4 << 20)
cJSON* ct_json_load_config(const char* path, char** text, char* err, int err_sz);

// The same from the len bytes of text in memory (name is used in messages): a NUL byte among
// them is an error, as in a file. text needs no terminating NUL. A leading UTF-8 byte order
// mark is skipped. A key given twice in one object is an error naming its JSON path
// ("x.json: $.coach.duration: key given twice in the same object"): readers disagree on which
// one holds. Nesting deeper than cJSON's limit (1000) is said as such.
cJSON* ct_json_parse(const char* text, size_t len, const char* name, char* err, int err_sz);

// Write json formatted (cJSON_Print) and newline-terminated to path atomically: with
// ct_write_atomic_shared when shared (a file that several hosts may write at once), else
// ct_write_atomic. err names the file.
ct_status ct_json_write(const char* path, const cJSON* json, int shared, char* err, int err_sz);

#endif
