#define _POSIX_C_SOURCE 200809L
#include "ct/base/ct_io.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

ct_status ct_write_atomic(const char* path, const char* data, size_t len, char* err, int err_sz) {
  char tmp[4096];
  FILE* fp;
  size_t wrote;
  if (snprintf(tmp, sizeof(tmp), "%s.tmp.%ld", path, (long)getpid()) >= (int)sizeof(tmp)) {
    snprintf(err, (size_t)err_sz, "%s: path too long", path);
    return CT_ERR_IO;
  }
  fp = fopen(tmp, "wb");
  if (!fp) {
    snprintf(err, (size_t)err_sz, "%s: cannot write: %s", path, strerror(errno));
    return CT_ERR_IO;
  }
  wrote = fwrite(data, 1, len, fp);
  if (fclose(fp) != 0 || wrote != len) {
    snprintf(err, (size_t)err_sz, "%s: write failed: %s", path, strerror(errno));
    remove(tmp);
    return CT_ERR_IO;
  }
  if (rename(tmp, path) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot rename the temporary file: %s", path, strerror(errno));
    remove(tmp);
    return CT_ERR_IO;
  }
  return CT_OK;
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
