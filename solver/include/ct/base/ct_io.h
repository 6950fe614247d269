// ct_io.h: file output that never leaves a half-written result: data goes to a temporary
// file beside the target, which is renamed over it once complete. The one atomic writer of
// the project: every result file (run.json, trajectory.csv, the sweep's files, renders'
// lists) goes through ct_write_atomic or ct_write_atomic_shared.
#ifndef CT_IO_H
#define CT_IO_H

#include <stddef.h>
#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- atomic writes
// Write len bytes to path atomically: to the temporary file "<path>.tmp.<pid>" (a process
// cleaning up after a worker finds them by that suffix), renamed over path once complete. On
// failure the temporary file is removed and path is left as it was. err names the file.
ct_status ct_write_atomic(const char* path, const char* data, size_t len, char* err, int err_sz);

// Same, for a file that processes of several machines may write at the same moment (a sweep
// directory shared by shards): the temporary file "<path>.tmp.<host>.<pid>.<n>" is named
// after the host (sanitised), the pid and a per-process counter, and created exclusively, so
// that two writers never share one even when two hosts run processes of the same pid; the
// last rename wins (writers of one file are expected to write the same bytes).
ct_status ct_write_atomic_shared(const char* path, const char* data, size_t len, char* err,
                                 int err_sz);

// A file that another writer fills (a library that opens a path, an external program): name
// its temporary path with ct_atomic_tmp (the same "<path>.tmp.<pid>" as ct_write_atomic), let
// the writer fill it, then ct_atomic_commit renames it over path (on failure it removes the
// temporary file and err names path). ct_write_atomic is these two around a write.
ct_status ct_atomic_tmp(const char* path, char* tmp, size_t tmp_sz, char* err, int err_sz);
ct_status ct_atomic_commit(const char* tmp, const char* path, char* err, int err_sz);

// ---------------------------------------------------------------- reading, directories
// Read a whole file into a new NUL-terminated buffer (caller frees); *len (when not NULL)
// receives its size. NULL on failure, with err naming the file and the reason (cannot open,
// is a directory, out of memory, a read error): every failure writes its text.
char* ct_read_file(const char* path, size_t* len, char* err, int err_sz);
// The same, refusing a file of more than max_bytes (0: no bound) before it is read, what
// naming the kind of file in the message ("a config": "x.json: 41943040 bytes, more than a
// config can be (4194304 bytes)"). A pipe is read up to the bound.
char* ct_read_file_max(const char* path, size_t max_bytes, const char* what, size_t* len,
                       char* err, int err_sz);

// The longest path the project builds, NUL included (Linux's PATH_MAX).
#define CT_PATH_MAX 4096

// Check, before any work, that results can be written under dir: its name leaves room for
// reserve more characters (the files under it, their temporary suffixes) within CT_PATH_MAX,
// and dir is a writable directory, or the nearest part of its path that exists is (mkdir -p
// will make the rest). Nothing is created. err names dir and what is wrong.
ct_status ct_outdir_check(const char* dir, size_t reserve, char* err, int err_sz);

// A path given in a file (a config's coach.bvh) made absolute against that file's directory:
// path (sz bytes, NUL-terminated) is replaced by <the real path of base_file's directory>/path
// when it is relative; an absolute or empty path, or a base_file whose directory cannot be
// resolved, leaves it as it is (its own error comes when it is opened). base_file NULL: the
// working directory. 0 when the result would not fit in sz (path unchanged), else 1.
int ct_path_resolve(char* path, size_t sz, const char* base_file);

// Create a directory and its parents (like mkdir -p). err names the directory.
ct_status ct_mkdir_p(const char* path, char* err, int err_sz);

#endif
