// ct_io.c: the atomic writer, whole-file reads, mkdir -p (ct_io.h).
#define _POSIX_C_SOURCE 200809L
#include "ct/base/ct_io.h"

#include <errno.h>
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

char* ct_read_file(const char* path, size_t* len, char* err, int err_sz) {
  FILE* fp = fopen(path, "rb");
  char* buf = NULL;
  long sz;
  if (!fp) {
    snprintf(err, (size_t)err_sz, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  if (fseek(fp, 0, SEEK_END) != 0 || (sz = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot read", path);
    fclose(fp);
    return NULL;
  }
  buf = (char*)malloc((size_t)sz + 1);
  if (!buf || fread(buf, 1, (size_t)sz, fp) != (size_t)sz) {
    snprintf(err, (size_t)err_sz, "%s: cannot read", path);
    free(buf);
    fclose(fp);
    return NULL;
  }
  fclose(fp);
  buf[sz] = 0;
  if (len) *len = (size_t)sz;
  return buf;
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
