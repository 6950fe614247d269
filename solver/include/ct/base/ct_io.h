// ct_io.h: file output that never leaves a half-written result: data goes to a temporary
// file beside the target, which is renamed over it once complete.
#ifndef CT_IO_H
#define CT_IO_H

#include <stddef.h>
#include "ct/base/ct_status.h"

// Write len bytes to path atomically (temporary file + rename). err names the file.
ct_status ct_write_atomic(const char* path, const char* data, size_t len, char* err, int err_sz);

// Read a whole file into a new NUL-terminated buffer (caller frees). err names the file.
char* ct_read_file(const char* path, size_t* len, char* err, int err_sz);

// Create a directory and its parents (like mkdir -p). err names the directory.
ct_status ct_mkdir_p(const char* path, char* err, int err_sz);

#endif
