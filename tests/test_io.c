// test_io.c: the atomic writer (ct_write_atomic, ct_write_atomic_shared), whole-file reads and
// mkdir -p (ct_io.h): exact bytes, no temporary file left behind, the old file kept intact
// when a write fails, error messages naming the file.
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ct/base/ct_io.h"
#include "ct_test.h"

// number of entries of dir whose name contains part
static int count_named(const char* dir, const char* part) {
  int n = 0;
  struct dirent* e;
  DIR* d = opendir(dir);
  if (!d) return -1;
  while ((e = readdir(d)) != NULL) n += strstr(e->d_name, part) != NULL;
  closedir(d);
  return n;
}

// the whole file as a string ("" when it cannot be read: the caller compares)
static char* slurp(const char* path, size_t* len) {
  char err[256];
  char* t = ct_read_file(path, len, err, (int)sizeof(err));
  return t ? t : strdup("<unreadable>");
}

static void write_file(const char* path, const char* text) {
  FILE* fp = fopen(path, "wb");
  if (fp) {
    fputs(text, fp);
    fclose(fp);
  }
}

// ---------------------------------------------------------------- ct_write_atomic
static void test_write(const char* dir) {
  char path[512], tmp[600], err[1024];
  const char data[] = "a\0b\nc";  // binary: a NUL byte inside
  size_t len = 0;
  char* back;
  snprintf(path, sizeof(path), "%s/out.bin", dir);
  CT_CHECK(ct_write_atomic(path, data, sizeof(data) - 1, err, (int)sizeof(err)) == CT_OK);
  back = slurp(path, &len);
  CT_CHECK(len == sizeof(data) - 1 && !memcmp(back, data, len));
  free(back);
  // overwrite: the new content replaces the old one entirely (shorter file)
  CT_CHECK(ct_write_atomic(path, "xy", 2, err, (int)sizeof(err)) == CT_OK);
  back = slurp(path, &len);
  CT_CHECK(len == 2 && !memcmp(back, "xy", 2));
  free(back);
  // an empty file
  CT_CHECK(ct_write_atomic(path, "", 0, err, (int)sizeof(err)) == CT_OK);
  back = slurp(path, &len);
  CT_CHECK(len == 0);
  free(back);
  CT_CHECK(count_named(dir, ".tmp.") == 0);
  // a stale temporary file of this process (a crashed earlier write) is reused, not kept
  snprintf(tmp, sizeof(tmp), "%s.tmp.%ld", path, (long)getpid());
  write_file(tmp, "stale stale stale");
  CT_CHECK(ct_write_atomic(path, "new", 3, err, (int)sizeof(err)) == CT_OK);
  back = slurp(path, &len);
  CT_CHECK(len == 3 && !memcmp(back, "new", 3));
  free(back);
  CT_CHECK(count_named(dir, ".tmp.") == 0);
}

static void test_write_errors(const char* dir) {
  char path[512], err[1024], target[512];
  size_t len = 0;
  char* back;
  // a directory that does not exist: nothing is created, the message names the file
  snprintf(path, sizeof(path), "%s/no/such/dir/x.json", dir);
  err[0] = 0;
  CT_CHECK(ct_write_atomic(path, "{}", 2, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "no/such/dir/x.json: cannot write") != NULL);
  // the target is a non-empty directory: the rename fails, the temporary file is removed
  snprintf(target, sizeof(target), "%s/busy", dir);
  CT_CHECK(ct_mkdir_p(target, err, (int)sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/busy/inside", dir);
  write_file(path, "x");
  err[0] = 0;
  CT_CHECK(ct_write_atomic(target, "data", 4, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "busy: cannot rename the temporary file") != NULL);
  CT_CHECK(count_named(dir, ".tmp.") == 0);
  err[0] = 0;
  CT_CHECK(ct_write_atomic_shared(target, "data", 4, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "busy: cannot rename the temporary file") != NULL);
  CT_CHECK(count_named(dir, ".tmp.") == 0);
  // a write cut short (file size limit): the old file is intact, no partial file anywhere
  snprintf(path, sizeof(path), "%s/keep.txt", dir);
  CT_CHECK(ct_write_atomic(path, "old content", 11, err, (int)sizeof(err)) == CT_OK);
  {
    struct rlimit old, lim;
    char big[4096];
    memset(big, 'z', sizeof(big));
    signal(SIGXFSZ, SIG_IGN);
    CT_CHECK(getrlimit(RLIMIT_FSIZE, &old) == 0);
    lim = old;
    lim.rlim_cur = 100;
    CT_CHECK(setrlimit(RLIMIT_FSIZE, &lim) == 0);
    err[0] = 0;
    CT_CHECK(ct_write_atomic(path, big, sizeof(big), err, (int)sizeof(err)) == CT_ERR_IO);
    CT_CHECK(strstr(err, "keep.txt: write failed") != NULL);
    err[0] = 0;
    CT_CHECK(ct_write_atomic_shared(path, big, sizeof(big), err, (int)sizeof(err)) == CT_ERR_IO);
    CT_CHECK(strstr(err, "keep.txt: write failed") != NULL);
    CT_CHECK(setrlimit(RLIMIT_FSIZE, &old) == 0);
    signal(SIGXFSZ, SIG_DFL);
  }
  back = slurp(path, &len);
  CT_CHECK(len == 11 && !memcmp(back, "old content", 11));
  free(back);
  CT_CHECK(count_named(dir, ".tmp.") == 0);
}

// ---------------------------------------------------------------- ct_write_atomic_shared
static void test_write_shared(const char* dir) {
  char path[512], squat[700], own[600], host[64], err[1024];
  size_t len = 0;
  char* back;
  // the temporary names: "<path>.tmp.<host>.<pid>.<n>", the host sanitised; squat the first
  // three a fresh process would use: the writer must skip them (exclusive creation) and leave
  // them as they are, and leave ct_write_atomic's "<path>.tmp.<pid>" alone too
  if (gethostname(host, sizeof(host)) != 0) snprintf(host, sizeof(host), "host");
  host[sizeof(host) - 1] = 0;
  for (char* p = host; *p; p++)
    if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
          *p == '.' || *p == '_' || *p == '+' || *p == '-'))
      *p = '_';
  snprintf(path, sizeof(path), "%s/metrics.json", dir);
  for (unsigned n = 0; n < 3; n++) {
    snprintf(squat, sizeof(squat), "%s.tmp.%s.%ld.%u", path, host, (long)getpid(), n);
    write_file(squat, "another writer");
  }
  snprintf(own, sizeof(own), "%s.tmp.%ld", path, (long)getpid());
  write_file(own, "a worker's file");
  CT_CHECK(ct_write_atomic_shared(path, "{\"a\": 1}\n", 9, err, (int)sizeof(err)) == CT_OK);
  back = slurp(path, &len);
  CT_CHECK(len == 9 && !memcmp(back, "{\"a\": 1}\n", 9));
  free(back);
  CT_CHECK(count_named(dir, "metrics.json.tmp.") == 4);
  for (unsigned n = 0; n < 3; n++) {
    snprintf(squat, sizeof(squat), "%s.tmp.%s.%ld.%u", path, host, (long)getpid(), n);
    back = slurp(squat, &len);
    CT_CHECK(!strcmp(back, "another writer"));
    free(back);
    unlink(squat);
  }
  back = slurp(own, &len);
  CT_CHECK(!strcmp(back, "a worker's file"));
  free(back);
  unlink(own);
  // later writes: no squatter, nothing left behind
  CT_CHECK(ct_write_atomic_shared(path, "2", 1, err, (int)sizeof(err)) == CT_OK);
  back = slurp(path, &len);
  CT_CHECK(len == 1 && back[0] == '2');
  free(back);
  CT_CHECK(count_named(dir, ".tmp.") == 0);
}

// ---------------------------------------------------------------- reading, directories
static void test_read_mkdir(const char* dir) {
  char path[512], err[1024];
  size_t len = 99;
  char* t;
  snprintf(path, sizeof(path), "%s/missing.txt", dir);
  err[0] = 0;
  CT_CHECK(ct_read_file(path, &len, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, "missing.txt: cannot open") != NULL);
  snprintf(path, sizeof(path), "%s/r.txt", dir);
  write_file(path, "two\nlines\n");
  t = ct_read_file(path, &len, err, (int)sizeof(err));
  CT_CHECK(t != NULL && len == 10 && !strcmp(t, "two\nlines\n"));  // NUL-terminated
  free(t);
  // mkdir -p: nested, existing, and a component that is a file
  snprintf(path, sizeof(path), "%s/a/b/c", dir);
  CT_CHECK(ct_mkdir_p(path, err, (int)sizeof(err)) == CT_OK);
  {
    struct stat st;
    CT_CHECK(stat(path, &st) == 0 && S_ISDIR(st.st_mode));
  }
  CT_CHECK(ct_mkdir_p(path, err, (int)sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/r.txt/sub", dir);
  err[0] = 0;
  CT_CHECK(ct_mkdir_p(path, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "r.txt/sub: cannot create directory") != NULL);
  err[0] = 0;
  CT_CHECK(ct_mkdir_p("", err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "invalid directory name") != NULL);
}

// reading what is not a file, reading with a bound, and the output directory's check
static void test_read_odd(const char* dir) {
  char path[512], err[1024], longdir[5000];
  size_t len = 99;
  int n;
  // a directory: fopen and ftell once gave LONG_MAX, and the message was never written
  err[0] = 0;
  CT_CHECK(ct_read_file(dir, &len, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, ": cannot read: is a directory") != NULL && strncmp(err, dir, strlen(dir)) == 0);
  // a bound: a larger file is refused by its size, a smaller one read
  snprintf(path, sizeof(path), "%s/ten.txt", dir);
  write_file(path, "0123456789");
  err[0] = 0;
  CT_CHECK(ct_read_file_max(path, 9, "a config", &len, err, (int)sizeof(err)) == NULL);
  CT_CHECK(strstr(err, "ten.txt: 10 bytes, more than a config can be (9 bytes)") != NULL);
  {
    char* t = ct_read_file_max(path, 10, "a config", &len, err, (int)sizeof(err));
    CT_CHECK(t != NULL && len == 10 && !strcmp(t, "0123456789"));
    free(t);
  }
  // a pipe has no size: read to its end
  {
    FILE* fp = popen("printf 'from a pipe'", "r");
    char fdpath[64];
    char* t;
    CT_CHECK(fp != NULL);
    if (fp) {
      snprintf(fdpath, sizeof(fdpath), "/dev/fd/%d", fileno(fp));
      t = ct_read_file(fdpath, &len, err, (int)sizeof(err));
      CT_CHECK(t != NULL && len == 11 && !strcmp(t, "from a pipe"));
      free(t);
      pclose(fp);
    }
  }
  // the output directory: nothing is created by the check
  snprintf(path, sizeof(path), "%s/new/deeper", dir);
  CT_CHECK(ct_outdir_check(path, 100, err, (int)sizeof(err)) == CT_OK);
  {
    struct stat st;
    snprintf(path, sizeof(path), "%s/new", dir);
    CT_CHECK(stat(path, &st) != 0);
  }
  CT_CHECK(ct_outdir_check(dir, 100, err, (int)sizeof(err)) == CT_OK);
  snprintf(path, sizeof(path), "%s/ten.txt", dir);
  err[0] = 0;
  CT_CHECK(ct_outdir_check(path, 100, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "ten.txt: cannot write into it: ") && strstr(err, "ten.txt is not a directory"));
  snprintf(path, sizeof(path), "%s/ten.txt/a/b", dir);
  err[0] = 0;
  CT_CHECK(ct_outdir_check(path, 100, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "ten.txt/a/b: cannot write into it: ") && strstr(err, "ten.txt is not a directory"));
  CT_CHECK(ct_outdir_check("relative/name", 100, err, (int)sizeof(err)) == CT_OK);
  // a name that leaves no room for the files under it (4060 + 100 > 4095)
  n = snprintf(longdir, sizeof(longdir), "%s/", dir);
  for (; n < 4060; n++) longdir[n] = n % 100 ? 'd' : '/';  // components of 99 characters
  longdir[n] = 0;
  err[0] = 0;
  CT_CHECK(ct_outdir_check(longdir, 100, err, (int)sizeof(err)) == CT_ERR_IO);
  CT_CHECK(strstr(err, "the output directory's name has 4060 characters; the files under it need 100 more") != NULL);
  longdir[3900] = 0;
  CT_CHECK(ct_outdir_check(longdir, 100, err, (int)sizeof(err)) == CT_OK);
}

int main(void) {
  char tmpl[] = "/tmp/ct_test_io_XXXXXX", cmd[600];
  char* dir = mkdtemp(tmpl);
  CT_CHECK(dir != NULL);
  if (dir) {
    test_write(dir);
    test_write_shared(dir);  // first: it squats the names of a fresh process's counter
    test_write_errors(dir);
    test_read_mkdir(dir);
    test_read_odd(dir);
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
    CT_CHECK(system(cmd) == 0);
  }
  return ct_test_finish("test_io");
}
