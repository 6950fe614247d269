#!/usr/bin/env bash
# cli_run.sh BUILD_DIR: `ct run` on the selftest experiment: the result file, and config
# errors (exit 1, file and JSON path in the message, nothing written).
set -uo pipefail
CT="$1/ct"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# expect_error NAME JSON EXPECTED: exit 1, EXPECTED in stderr, no output directory
expect_error() {
  local name=$1 json=$2 expected=$3 rc
  [ "$json" = "-" ] || printf '%s' "$json" > "$T/$name.json"
  "$CT" run "$T/$name.json" -o "$T/out-$name" 2> "$T/$name.err"
  rc=$?
  [ $rc -eq 1 ] || fail "$name: exit $rc, expected 1"
  grep -qF -- "$expected" "$T/$name.err" || fail "$name: stderr '$(cat "$T/$name.err")' lacks '$expected'"
  [ ! -e "$T/out-$name" ] || fail "$name: $T/out-$name was written"
}

# a good run: run.json with the effective config (defaults filled in)
printf '{"experiment": "selftest", "a": 2, "b": 3.5, "c": -1}' > "$T/ok.json"
"$CT" run "$T/ok.json" -o "$T/ok/deeper" --quiet 2> "$T/ok.err" || fail "good config: exit $?"
[ ! -s "$T/ok.err" ] || fail "--quiet printed: $(cat "$T/ok.err")"
python3 - "$T/ok/deeper/run.json" <<'PY' || fail "run.json content"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["experiment"] == "selftest", r
assert r["config"] == {"experiment": "selftest", "a": 2, "b": 3.5, "c": -1, "sleep_s": 0}, r["config"]
assert r["metrics"]["value"] == 6.0, r["metrics"]
assert r["project"] == "coach-trainee" and r["version"], r
PY
ls "$T/ok/deeper" | grep -q tmp && fail "temporary file left in the output directory"

# config errors: the file name and the JSON path
expect_error unknown '{"experiment": "selftest", "d": 1}' "unknown.json: \$.d: unknown key"
expect_error type '{"experiment": "selftest", "a": "x"}' "type.json: \$.a: expected a number"
expect_error range '{"experiment": "selftest", "sleep_s": 100}' "range.json: \$.sleep_s: 100 is out of range"
expect_error experiment '{"experiment": "selftes"}' "experiment.json: \$.experiment: 'selftes' is not one of"
expect_error root '[1, 2]' "root.json: \$: expected a JSON object"
expect_error missing - "missing.json: cannot open"
expect_error malformed $'{"experiment": "selftest",\n  "a": 1,,\n}' "malformed.json: line 2, column"
expect_error truncated $'{"experiment": "selftest",\n  "a": ' "truncated.json: line 2, column 8: invalid JSON (unexpected end of file"

# usage errors exit 2; --help exits 0 and documents the options
"$CT" run 2> /dev/null; [ $? -eq 2 ] || fail "no arguments: expected exit 2"
"$CT" run "$T/ok.json" 2> /dev/null; [ $? -eq 2 ] || fail "no -o: expected exit 2"
"$CT" run "$T/ok.json" -o "$T/x" --bogus 2> /dev/null; [ $? -eq 2 ] || fail "unknown option: expected exit 2"
"$CT" run --help > "$T/help.txt" || fail "--help: exit $?"
grep -q -- "-o, --out DIR" "$T/help.txt" || fail "--help does not document -o"
grep -q "exit status" "$T/help.txt" || fail "--help does not document the exit status"

[ $fails -eq 0 ] && echo "cli_run: all checks passed"
exit $fails
