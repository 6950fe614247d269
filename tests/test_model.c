// test_model.c: MJCF loading (ct_model.h): from a string (the inline test models) and from a
// file (the same model, an include resolved beside the file); a missing file, a malformed
// file, an invalid model file and a directory fail with NULL and a message naming the file;
// the string loader's errors (no text, malformed, invalid) say what is wrong; a small err
// buffer is cut, never overrun.
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/kin/ct_model.h"
#include "ct_test.h"
#include "ct_test_models.h"

static char dir[] = "/tmp/test_model_XXXXXX";

static void write_file(const char* path, const char* text) {
  FILE* fp = fopen(path, "w");
  CT_CHECK(fp != NULL);
  if (!fp) return;
  fputs(text, fp);
  fclose(fp);
}

static void test_from_string(void) {
  char err[1024] = "";
  mjModel* m = ct_model_from_string(CT_MODEL_TREE, err, (int)sizeof(err));
  CT_CHECK(m != NULL);
  if (m) {
    CT_CHECK(m->nq == 14 && m->nv == 12 && m->njnt == 5);
    CT_CHECK(mj_name2id(m, mjOBJ_SITE, "tip") >= 0);
    CT_CHECK(mj_name2id(m, mjOBJ_JOINT, "elbow") >= 0);
    mj_deleteModel(m);
  }
  // no text
  err[0] = 0;
  CT_CHECK(ct_model_from_string(NULL, err, (int)sizeof(err)) == NULL);
  CT_CHECK(err[0] != 0);
  // malformed XML
  err[0] = 0;
  CT_CHECK(ct_model_from_string("<mujoco><worldbody><body>", err, (int)sizeof(err)) == NULL);
  CT_CHECK(strncmp(err, "MJCF text: ", 11) == 0 && strlen(err) > 11);
  // well-formed XML, invalid model (an unknown joint type)
  err[0] = 0;
  CT_CHECK(ct_model_from_string("<mujoco><worldbody><body><joint type='spiral'/>"
                                "<geom size='0.1'/></body></worldbody></mujoco>",
                                err, (int)sizeof(err)) == NULL);
  CT_CHECK(strncmp(err, "MJCF text: ", 11) == 0 && strlen(err) > 11);
}

static void test_from_file(void) {
  char path[512], err[1024] = "";
  mjModel *m, *ref = ct_model_from_string(CT_MODEL_LEG, err, (int)sizeof(err));
  CT_CHECK(ref != NULL);
  snprintf(path, sizeof(path), "%s/leg.xml", dir);
  write_file(path, CT_MODEL_LEG);
  m = ct_model_from_file(path, err, (int)sizeof(err));
  CT_CHECK(m != NULL);
  if (m && ref) {
    // the same model as from the string
    CT_CHECK(m->nq == ref->nq && m->nv == ref->nv && m->nbody == ref->nbody &&
             m->nsite == ref->nsite && m->ngeom == ref->ngeom);
    CT_CHECK(m->nq == 10 && m->nv == 9);
    CT_CHECK(memcmp(m->body_pos, ref->body_pos, sizeof(mjtNum) * 3 * (size_t)m->nbody) == 0);
    CT_CHECK(memcmp(m->site_pos, ref->site_pos, sizeof(mjtNum) * 3 * (size_t)m->nsite) == 0);
    CT_CHECK(mj_name2id(m, mjOBJ_SITE, "toe") >= 0);
  } else {
    fprintf(stderr, "%s\n", err);
  }
  mj_deleteModel(m);
  mj_deleteModel(ref);
  remove(path);
}

// an <include> is found beside the model file, whatever the working directory
static void test_include(void) {
  char main_path[512], part_path[512], err[1024] = "";
  mjModel* m;
  snprintf(main_path, sizeof(main_path), "%s/main.xml", dir);
  snprintf(part_path, sizeof(part_path), "%s/part.xml", dir);
  write_file(part_path,
             "<mujoco><worldbody><body name='b' pos='0 0 1'><joint name='j' type='hinge'/>"
             "<geom type='sphere' size='0.1'/></body></worldbody></mujoco>");
  write_file(main_path, "<mujoco model='with_include'><include file='part.xml'/></mujoco>");
  m = ct_model_from_file(main_path, err, (int)sizeof(err));
  CT_CHECK(m != NULL);
  if (m) {
    CT_CHECK(m->nq == 1 && mj_name2id(m, mjOBJ_JOINT, "j") == 0);
    mj_deleteModel(m);
  } else {
    fprintf(stderr, "%s\n", err);
  }
  remove(main_path);
  remove(part_path);
}

// every failure returns NULL with a message that starts with the file's name and says more
static void expect_file_error(const char* path, const char* what) {
  char err[1024] = "";
  size_t n = strlen(path);
  mjModel* m = ct_model_from_file(path, err, (int)sizeof(err));
  CT_CHECK(m == NULL);
  if (m) mj_deleteModel(m);
  if (strncmp(err, path, n) != 0 || strncmp(err + n, ": ", 2) != 0 || strlen(err) <= n + 2) {
    fprintf(stderr, "%s: '%s' does not name '%s' and the reason\n", what, err, path);
    CT_CHECK(0);
  }
}

static void test_file_errors(void) {
  char path[512];
  // missing
  snprintf(path, sizeof(path), "%s/nonexistent.xml", dir);
  expect_file_error(path, "missing file");
  // malformed XML (truncated)
  snprintf(path, sizeof(path), "%s/truncated.xml", dir);
  write_file(path, "<mujoco model='t'><worldbody><body name='a'><geom size='0.1'/>");
  expect_file_error(path, "truncated file");
  remove(path);
  // well-formed XML that is no valid MJCF
  snprintf(path, sizeof(path), "%s/invalid.xml", dir);
  write_file(path, "<mujoco><worldbody><body><joint type='spiral'/><geom size='0.1'/></body>"
                   "</worldbody></mujoco>");
  expect_file_error(path, "invalid model");
  remove(path);
  // not a model at all
  snprintf(path, sizeof(path), "%s/empty.xml", dir);
  write_file(path, "");
  expect_file_error(path, "empty file");
  remove(path);
  // a directory
  expect_file_error(dir, "directory");
}

// a small buffer holds the start of the message, NUL-terminated
static void test_small_err(void) {
  char err[17];
  memset(err, 'x', sizeof(err));
  CT_CHECK(ct_model_from_file("/nonexistent/dir/model.xml", err, 16) == NULL);
  CT_CHECK(err[16] == 'x');                 // nothing written beyond err_sz
  CT_CHECK(strlen(err) == 15);
  CT_CHECK(strncmp(err, "/nonexistent/di", 15) == 0);
}

int main(void) {
  if (!mkdtemp(dir)) {
    CT_CHECK(0);
    return ct_test_finish("test_model");
  }
  test_from_string();
  test_from_file();
  test_include();
  test_file_errors();
  test_small_err();
  CT_CHECK(rmdir(dir) == 0);  // every file removed, nothing left behind
  return ct_test_finish("test_model");
}
