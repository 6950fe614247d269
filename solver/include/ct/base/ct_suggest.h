// ct_suggest.h: "did you mean": the nearest of a list of names to a mistyped one, by edit
// distance (Levenshtein: insertions, deletions, substitutions, and a swap of two neighbours
// counted as one). Used for unknown subcommands and options of `ct` and unknown config keys.
#ifndef CT_SUGGEST_H
#define CT_SUGGEST_H

// The edit distance between a and b (names longer than 63 characters are compared on their
// first 63).
int ct_edit_distance(const char* a, const char* b);

// The name of cands (n of them; NULL entries skipped) nearest to word, when it is near enough
// to be a typo: a distance of at most 1 for words of up to 4 characters, 2 up to 8, 3 beyond,
// and less than the word's length; the first of equally near ones. NULL when none is.
const char* ct_suggest(const char* word, const char* const* cands, int n);

#endif
