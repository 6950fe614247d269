// test_suggest.c: the edit distance and the nearest name of ct_suggest.h ("did you mean").
#include <string.h>

#include "ct/base/ct_suggest.h"
#include "ct_test.h"

int main(void) {
  const char* const cmds[] = {"transition", "run", "sweep", "render", "schema", "export",
                              "bvh-info"};
  const char* const keys[] = {"correction", "coach", "walker", NULL, "terrain"};
  // distances: insertion, deletion, substitution, a swap of neighbours, and none
  CT_CHECK(ct_edit_distance("sweep", "sweep") == 0);
  CT_CHECK(ct_edit_distance("swep", "sweep") == 1);
  CT_CHECK(ct_edit_distance("sweeep", "sweep") == 1);
  CT_CHECK(ct_edit_distance("swaep", "sweep") == 1);
  CT_CHECK(ct_edit_distance("sewep", "sweep") == 1);   // a swap counts as one
  CT_CHECK(ct_edit_distance("", "run") == 3 && ct_edit_distance("run", "") == 3);
  CT_CHECK(ct_edit_distance("kitten", "sitting") == 3);
  // the nearest, when near enough to be a typo
  CT_CHECK(!strcmp(ct_suggest("swep", cmds, 7), "sweep"));
  CT_CHECK(!strcmp(ct_suggest("rnu", cmds, 7), "run"));
  CT_CHECK(!strcmp(ct_suggest("bvhinfo", cmds, 7), "bvh-info"));
  CT_CHECK(!strcmp(ct_suggest("corection", keys, 5), "correction"));
  CT_CHECK(!strcmp(ct_suggest("terain", keys, 5), "terrain"));   // past a NULL entry
  CT_CHECK(ct_suggest("frobnicate", cmds, 7) == NULL);
  CT_CHECK(ct_suggest("x", cmds, 7) == NULL);    // one letter is no typo of anything
  CT_CHECK(ct_suggest("abc", cmds, 7) == NULL);  // 3 letters: at most one edit
  CT_CHECK(ct_suggest("sweep", cmds, 0) == NULL);
  // names longer than the compared prefix do not overflow
  {
    char a[200], b[200];
    memset(a, 'a', 199);
    a[199] = 0;
    memset(b, 'a', 199);
    b[199] = 0;
    b[10] = 'b';
    CT_CHECK(ct_edit_distance(a, b) == 1);
  }
  return ct_test_finish("test_suggest");
}
