// ct_suggest.c: edit distance and the nearest name (ct_suggest.h).
#include "ct/base/ct_suggest.h"

#include <string.h>

#define SUGGEST_MAX 63

int ct_edit_distance(const char* a, const char* b) {
  // optimal string alignment distance on three rows
  int rows[3][SUGGEST_MAX + 1];
  int la = (int)strlen(a), lb = (int)strlen(b);
  int *prev2 = rows[0], *prev = rows[1], *cur = rows[2];
  if (la > SUGGEST_MAX) la = SUGGEST_MAX;
  if (lb > SUGGEST_MAX) lb = SUGGEST_MAX;
  for (int j = 0; j <= lb; j++) prev[j] = j;
  for (int i = 1; i <= la; i++) {
    int* t;
    cur[0] = i;
    for (int j = 1; j <= lb; j++) {
      int cost = a[i - 1] != b[j - 1];
      int v = prev[j] + 1;
      if (cur[j - 1] + 1 < v) v = cur[j - 1] + 1;
      if (prev[j - 1] + cost < v) v = prev[j - 1] + cost;
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && prev2[j - 2] + 1 < v)
        v = prev2[j - 2] + 1;
      cur[j] = v;
    }
    t = prev2;
    prev2 = prev;
    prev = cur;
    cur = t;
  }
  return prev[lb];
}

const char* ct_suggest(const char* word, const char* const* cands, int n) {
  int len = (int)strlen(word);
  int limit = len <= 4 ? 1 : len <= 8 ? 2 : 3;
  const char* best = NULL;
  int bd = limit + 1;
  if (limit >= len) limit = len - 1;
  for (int i = 0; i < n; i++) {
    int d;
    if (!cands[i]) continue;
    d = ct_edit_distance(word, cands[i]);
    if (d <= limit && d < bd) {
      bd = d;
      best = cands[i];
    }
  }
  return best;
}
