// test_golden.c: a golden-value regression test of the walking result. A fixed 2 s run of each
// corrected mode is reduced to its deterministic metrics printed with 6 significant digits and
// compared with tests/golden/walk_metrics.txt. A change of the numbers is either a bug or a
// deliberate change of the method: then regenerate the file with
//   CT_UPDATE_GOLDEN=1 build/tests/test_golden
// and say why in the commit.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/exp/ct_walkexp.h"
#include "ct_test.h"

#define GOLDEN CT_SOURCE_DIR "/tests/golden/walk_metrics.txt"

// append "mode key value" lines of the deterministic metrics
static void append_metrics(char* buf, size_t sz, const char* mode, const cJSON* metrics) {
  const cJSON* it;
  cJSON_ArrayForEach(it, metrics) {
    size_t n = strlen(buf);
    if (!strcmp(it->string, "us_per_frame") || !strcmp(it->string, "frame_cost_vs_kinematics"))
      continue;
    snprintf(buf + n, sz - n, "%s %s %.6g\n", mode, it->string, it->valuedouble);
  }
}

int main(void) {
  static char got[65536];
  const ct_walk_mode modes[4] = {CT_WALK_LOOP, CT_WALK_NONE, CT_WALK_SYMMETRIC,
                                 CT_WALK_DISSYMMETRIC};
  char err[1024];
  got[0] = 0;
  for (int i = 0; i < 4; i++) {
    ct_walkexp_def def = ct_default_walkexp_def();
    cJSON *m = NULL, *d = NULL;
    def.duration = 2.0;
    def.walker.leg_scale = 1.05;
    def.walk.mode = modes[i];
    CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) == CT_OK);
    if (m) append_metrics(got, sizeof(got), ct_walk_mode_names[modes[i]], m);
    cJSON_Delete(m);
    cJSON_Delete(d);
  }
  if (getenv("CT_UPDATE_GOLDEN")) {
    FILE* fp = fopen(GOLDEN, "w");
    CT_CHECK(fp != NULL);
    if (fp) {
      fputs(got, fp);
      fclose(fp);
      printf("wrote %s\n", GOLDEN);
    }
  } else {
    size_t n = 0;
    char* want = NULL;
    FILE* fp = fopen(GOLDEN, "rb");
    CT_CHECK(fp != NULL);
    if (fp) {
      want = (char*)calloc(1, 65536);
      n = fread(want, 1, 65535, fp);
      fclose(fp);
    }
    CT_CHECK(want && n > 0 && strcmp(want, got) == 0);
    if (want && strcmp(want, got) != 0) {
      // show the first differing line
      const char *a = want, *b = got;
      while (*a && *a == *b) a++, b++;
      while (a > want && a[-1] != '\n') a--, b--;
      fprintf(stderr, "golden mismatch:\n  expected: %.*s\n  got:      %.*s\n",
              (int)strcspn(a, "\n"), a, (int)strcspn(b, "\n"), b);
      fprintf(stderr, "if the change is intended: CT_UPDATE_GOLDEN=1 %s\n", "build/tests/test_golden");
    }
    free(want);
  }
  return ct_test_finish("test_golden");
}
