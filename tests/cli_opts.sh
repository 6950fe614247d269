#!/usr/bin/env bash
# cli_opts.sh BUILD_DIR: the one option parser of the ct subcommands (solver/cli/cli_opts.h):
# short and long forms alike, --help from the same table, "did you mean" for unknown
# subcommands, options and config keys, and the hint when `ct run` is given a sweep config.
set -uo pipefail
CT="$(cd "$1" && pwd)/ct"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# expect RC WANT CMD...: the exit status RC and WANT in stderr
expect() {
  local rc=$1 want=$2 got
  shift 2
  "$@" > "$T/out" 2> "$T/err"
  got=$?
  [ $got -eq "$rc" ] || fail "$*: exit $got, expected $rc ($(cat "$T/err"))"
  grep -qF -- "$want" "$T/err" || fail "$*: stderr '$(cat "$T/err")' lacks '$want'"
}

# did you mean: subcommands, options, config keys
expect 2 "unknown command 'swep' (did you mean 'sweep'?)" "$CT" swep
expect 2 "unknown command 'frobnicate'" "$CT" frobnicate
expect 2 "unknown option '--qiet' (did you mean '--quiet'?)" "$CT" run --qiet x.json -o "$T/x"
expect 2 "unknown option '--jbos' (did you mean '--jobs'?)" "$CT" sweep --jbos 2 x.json
expect 2 "unknown option '--gird=3' (did you mean '--grid'?)" "$CT" transition --gird=3
expect 2 "unknown option '--zzzzzz'" "$CT" export --zzzzzz
grep -qF "did you mean" "$T/err" && fail "a far name got a suggestion: $(cat "$T/err")"
expect 2 "--quiet takes no value" "$CT" run --quiet=1 x.json -o "$T/x"
expect 2 "-o needs DIR" "$CT" run x.json -o
expect 2 "unexpected argument 'b.json'" "$CT" run a.json b.json -o "$T/x"
printf '{"experiment": "selftest", "a": 1, "b": 2, "c": 3, "corection": 1}' > "$T/typo.json"
expect 1 "\$.corection: unknown key" "$CT" run "$T/typo.json" -o "$T/typo"
grep -qF "did you mean" "$T/err" && fail "a far key got a suggestion: $(cat "$T/err")"
printf '{"experiment": "walk", "duration": 0.2, "corection": {"mode": "none"}}' > "$T/typo2.json"
expect 1 "\$.corection: unknown key (did you mean 'correction'?)" "$CT" run "$T/typo2.json" -o "$T/t2"
printf '{"experiment": "walk", "duration": 0.2, "correction": {"thicknes": 0.01}}' > "$T/typo3.json"
expect 1 "\$.correction.thicknes: unknown key (did you mean 'thickness'?)" \
  "$CT" run "$T/typo3.json" -o "$T/t3"
[ ! -e "$T/typo" ] && [ ! -e "$T/t2" ] && [ ! -e "$T/t3" ] || fail "a bad config wrote a result"

# ct run given a sweep config names ct sweep, and writes nothing
printf '{"name": "s", "base": {"experiment": "selftest"}, "sweep": {"a": [1, 2]}}' > "$T/sw.json"
expect 1 "is a sweep config" "$CT" run "$T/sw.json" -o "$T/sw"
grep -qF "ct sweep $T/sw.json -o DIR" "$T/err" || fail "no ct sweep hint: $(cat "$T/err")"
[ ! -e "$T/sw" ] || fail "ct run wrote a sweep config's result"

# the four forms of an option with a value
printf '{"experiment": "selftest", "a": 1, "b": 2, "c": 3}' > "$T/ok.json"
for form in "-o $T/f1" "-o$T/f2" "--out $T/f3" "--out=$T/f4"; do
  # shellcheck disable=SC2086
  "$CT" run "$T/ok.json" $form -q || fail "ct run $form: exit $?"
done
for k in 1 2 3 4; do [ -s "$T/f$k/run.json" ] || fail "form $k wrote no run.json"; done
# -- ends the options: a file named like an option
cp "$T/ok.json" "$T/-q.json"
(cd "$T" && "$CT" run -o f5 -q -- -q.json) || fail "-- did not end the options"
[ -s "$T/f5/run.json" ] || fail "-- : no run.json"
# -o / --out everywhere: transition's CSV too
"$CT" transition --grid 3 --out "$T/grid.csv" || fail "transition --out: exit $?"
[ "$(wc -l < "$T/grid.csv")" -eq 10 ] || fail "transition --out: $(wc -l < "$T/grid.csv") lines"

# --help is generated from the table: every option of each subcommand is listed
for o in --out --jobs --quiet --dry-run --shard --resume --no-lock --merge --help; do
  "$CT" sweep --help | grep -qF -- "$o" || fail "ct sweep --help lacks $o"
done
for o in --out --quiet --help; do
  "$CT" run --help | grep -qF -- "$o" || fail "ct run --help lacks $o"
done
for c in run sweep render export bvh-info transition schema; do
  "$CT" "$c" --help > /dev/null || fail "ct $c --help: exit $?"
done

if [ $fails -ne 0 ]; then
  echo "cli_opts: $fails failure(s)" >&2
  exit 1
fi
echo "cli_opts: ok"
