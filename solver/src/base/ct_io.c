// ct_io.c: the atomic writer, whole-file reads, mkdir -p (ct_io.h).
#define _XOPEN_SOURCE 700  // POSIX.1-2008 and realpath
#include "ct/base/ct_io.h"

#include <errno.h>
#include <limits.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

// the host name, with what is not safe in a file name replaced by '_'
static void host_name(char* out, size_t out_sz) {
  if (gethostname(out, out_sz) != 0) snprintf(out, out_sz, "host");
  out[out_sz - 1] = 0;
  for (char* p = out; *p; p++) {
    char c = *p;
    int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '.' || c == '_' || c == '+' || c == '-';
    if (!ok) *p = '_';
  }
}

// open the temporary file of path into tmp (tmp_sz bytes); -1 with err set on failure.
// shared: "<path>.tmp.<host>.<pid>.<n>", created exclusively; else "<path>.tmp.<pid>"
static int open_tmp(const char* path, int shared, char* tmp, size_t tmp_sz, char* err,
                    int err_sz) {
  static unsigned counter = 0;
  char host[64];
  int fd = -1;
  if (!shared) {
    if (ct_atomic_tmp(path, tmp, tmp_sz, err, err_sz) != CT_OK) return -1;
    fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0666);
  } else {
    host_name(host, sizeof(host));
    for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
      if (snprintf(tmp, tmp_sz, "%s.tmp.%s.%ld.%u", path, host, (long)getpid(), counter++) >=
          (int)tmp_sz) {
        snprintf(err, (size_t)err_sz, "%s: path too long", path);
        return -1;
      }
      fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
      if (fd < 0 && errno != EEXIST) break;
    }
  }
  if (fd < 0) snprintf(err, (size_t)err_sz, "%s: cannot write: %s", path, strerror(errno));
  return fd;
}

// the one writer: data to a temporary file beside path, renamed over it once complete
static ct_status write_atomic(const char* path, const char* data, size_t len, int shared,
                              char* err, int err_sz) {
  char tmp[4400];
  size_t off = 0;
  int fd = open_tmp(path, shared, tmp, sizeof(tmp), err, err_sz);
  if (fd < 0) return CT_ERR_IO;
  while (off < len) {
    ssize_t n = write(fd, data + off, len - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    off += (size_t)n;
  }
  if (close(fd) != 0 || off != len) {
    snprintf(err, (size_t)err_sz, "%s: write failed: %s", path, strerror(errno));
    unlink(tmp);
    return CT_ERR_IO;
  }
  return ct_atomic_commit(tmp, path, err, err_sz);
}

ct_status ct_atomic_tmp(const char* path, char* tmp, size_t tmp_sz, char* err, int err_sz) {
  if (snprintf(tmp, tmp_sz, "%s.tmp.%ld", path, (long)getpid()) >= (int)tmp_sz) {
    snprintf(err, (size_t)err_sz, "%s: path too long", path);
    return CT_ERR_IO;
  }
  return CT_OK;
}

ct_status ct_atomic_commit(const char* tmp, const char* path, char* err, int err_sz) {
  if (rename(tmp, path) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot rename the temporary file: %s", path,
             strerror(errno));
    unlink(tmp);
    return CT_ERR_IO;
  }
  return CT_OK;
}

ct_status ct_write_atomic(const char* path, const char* data, size_t len, char* err, int err_sz) {
  return write_atomic(path, data, len, 0, err, err_sz);
}

ct_status ct_write_atomic_shared(const char* path, const char* data, size_t len, char* err,
                                 int err_sz) {
  return write_atomic(path, data, len, 1, err, err_sz);
}

char* ct_read_file_max(const char* path, size_t max_bytes, const char* what, size_t* len,
                       char* err, int err_sz) {
  struct stat st;
  char* buf = NULL;
  size_t n = 0, cap = 0;
  int fd = open(path, O_RDONLY);
  if (len) *len = 0;
  if (fd < 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  // a directory opens, but its size is meaningless and reading it fails: say what it is
  if (fstat(fd, &st) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot read: %s", path, strerror(errno));
    close(fd);
    return NULL;
  }
  if (S_ISDIR(st.st_mode)) {
    snprintf(err, (size_t)err_sz, "%s: cannot read: is a directory", path);
    close(fd);
    return NULL;
  }
  if (max_bytes > 0 && S_ISREG(st.st_mode) && (unsigned long long)st.st_size > max_bytes) {
    snprintf(err, (size_t)err_sz, "%s: %lld bytes, more than %s can be (%zu bytes)", path,
             (long long)st.st_size, what ? what : "the file", max_bytes);
    close(fd);
    return NULL;
  }
  // read to the end (a pipe has no size): the buffer grows as bytes arrive
  for (;;) {
    ssize_t got;
    if (n + 1 >= cap) {
      size_t want = cap ? 2 * cap : (S_ISREG(st.st_mode) ? (size_t)st.st_size + 2 : 65536);
      char* grown;
      if (want < n + 2) want = n + 2;
      if (!(grown = (char*)realloc(buf, want))) {
        snprintf(err, (size_t)err_sz, "%s: cannot read: out of memory for %zu bytes", path, want);
        free(buf);
        close(fd);
        return NULL;
      }
      buf = grown;
      cap = want;
    }
    got = read(fd, buf + n, cap - 1 - n);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      snprintf(err, (size_t)err_sz, "%s: cannot read: %s", path, strerror(errno));
      free(buf);
      close(fd);
      return NULL;
    }
    if (got == 0) break;
    n += (size_t)got;
    if (max_bytes > 0 && n > max_bytes) {
      snprintf(err, (size_t)err_sz, "%s: more than %s can be (%zu bytes)", path,
               what ? what : "the file", max_bytes);
      free(buf);
      close(fd);
      return NULL;
    }
  }
  close(fd);
  buf[n] = 0;
  if (len) *len = n;
  return buf;
}

char* ct_read_file(const char* path, size_t* len, char* err, int err_sz) {
  return ct_read_file_max(path, 0, NULL, len, err, err_sz);
}

ct_status ct_mkdir_p(const char* path, char* err, int err_sz) {
  char tmp[4096];
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof(tmp)) {
    snprintf(err, (size_t)err_sz, "%s: invalid directory name", path);
    return CT_ERR_IO;
  }
  memcpy(tmp, path, n + 1);
  for (size_t i = 1; i <= n; i++) {
    if (tmp[i] == '/' || tmp[i] == 0) {
      char c = tmp[i];
      tmp[i] = 0;
      if (mkdir(tmp, 0777) != 0 && errno != EEXIST) {
        snprintf(err, (size_t)err_sz, "%s: cannot create directory: %s", tmp, strerror(errno));
        return CT_ERR_IO;
      }
      tmp[i] = c;
    }
  }
  return CT_OK;
}

ct_status ct_outdir_check(const char* dir, size_t reserve, char* err, int err_sz) {
  char tmp[CT_PATH_MAX];
  size_t n = strlen(dir);
  struct stat st;
  if (n == 0) {
    snprintf(err, (size_t)err_sz, "the output directory is an empty name");
    return CT_ERR_IO;
  }
  if (n + reserve >= CT_PATH_MAX) {
    snprintf(err, (size_t)err_sz,
             "%.200s...: the output directory's name has %zu characters; the files under it need "
             "%zu more, past the %d a path can have",
             dir, n, reserve, CT_PATH_MAX - 1);
    return CT_ERR_IO;
  }
  memcpy(tmp, dir, n + 1);
  // the directory itself, or the nearest part of its path that exists, where it will be made
  for (;;) {
    char* slash;
    if (stat(tmp, &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        snprintf(err, (size_t)err_sz, "%s: cannot write into it: %s is not a directory", dir, tmp);
        return CT_ERR_IO;
      }
      if (access(tmp, W_OK | X_OK) != 0) {
        snprintf(err, (size_t)err_sz, "%s: cannot write into it: %s: %s", dir, tmp,
                 strerror(errno));
        return CT_ERR_IO;
      }
      return CT_OK;
    }
    if (errno != ENOENT && errno != ENOTDIR) {  // ENOTDIR: a file above, found further up
      snprintf(err, (size_t)err_sz, "%s: cannot write into it: %s: %s", dir, tmp, strerror(errno));
      return CT_ERR_IO;
    }
    while (n > 1 && tmp[n - 1] == '/') tmp[--n] = 0;
    if (!(slash = strrchr(tmp, '/'))) {
      snprintf(tmp, sizeof(tmp), ".");
    } else if (slash == tmp) {
      tmp[1] = 0;
    } else {
      *slash = 0;
    }
    n = strlen(tmp);
  }
}

int ct_path_resolve(char* path, size_t sz, const char* base_file) {
  char dir[CT_PATH_MAX], real[CT_PATH_MAX], out[CT_PATH_MAX];
  const char* rel = path;
  const char* slash;
  size_t n;
  if (!path || !path[0] || path[0] == '/') return 1;
  slash = base_file ? strrchr(base_file, '/') : NULL;
  if (!slash) {
    snprintf(dir, sizeof(dir), ".");
  } else {
    n = (size_t)(slash - base_file);
    if (n == 0) n = 1;  // "/x.json": the root
    if (n >= sizeof(dir)) return 1;
    memcpy(dir, base_file, n);
    dir[n] = 0;
  }
  if (!realpath(dir, real)) return 1;
  while (rel[0] == '.' && rel[1] == '/') rel += 2;
  if (snprintf(out, sizeof(out), "%s%s%s", real, strcmp(real, "/") ? "/" : "", rel) >=
          (int)sizeof(out) ||
      strlen(out) >= sz)
    return 0;
  memcpy(path, out, strlen(out) + 1);
  return 1;
}
