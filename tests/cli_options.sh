#!/usr/bin/env bash
# cli_options.sh BUILD_DIR: the docs' tables of config keys are generated from `ct schema`
# (scripts/options_docs): they match it now; an option planted in the schema alone makes the
# check fail, naming the table, and generating the docs again gives it its row.
set -uo pipefail
CT="$(cd "$1" && pwd)/ct"
cd "$(dirname "$0")/.."
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

./scripts/options_docs --check --ct "$CT" || fail "the docs' tables of keys do not match ct schema"
"$CT" schema > "$T/schema.json" || fail "ct schema"
# plant an option in walk.correction, alone
./scripts/python - "$T/schema.json" "$T/planted.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["config"]["walk"]["correction"].append({"key": "planted", "type": "number", "default": 0.5,
                                          "min": 0, "max": 1, "unit": "m",
                                          "doc": "a planted option"})
json.dump(s, open(sys.argv[2], "w"))
PY
./scripts/options_docs --check --schema "$T/planted.json" 2> "$T/err" && fail "a planted option passed the check"
grep -qF "docs/experiments.md (walk experiment keys)" "$T/err" || fail "check: $(cat "$T/err")"
grep -qF "docs/glass.md" "$T/err" && fail "the glass table was reported stale: $(cat "$T/err")"
mkdir -p "$T/root/docs"
cp docs/experiments.md docs/glass.md "$T/root/docs/"
./scripts/options_docs --schema "$T/planted.json" --root "$T/root" > /dev/null || fail "generate"
grep -qF '| `correction.planted` | number | [0, 1] m | 0.5 | a planted option |' \
  "$T/root/docs/experiments.md" || fail "the planted option has no row"
./scripts/options_docs --check --schema "$T/planted.json" --root "$T/root" || fail "not in sync after generating"
cmp -s docs/glass.md "$T/root/docs/glass.md" || fail "the glass table changed"

if [ $fails -ne 0 ]; then
  echo "cli_options: $fails failure(s)" >&2
  exit 1
fi
echo "cli_options: ok"
