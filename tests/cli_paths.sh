#!/usr/bin/env bash
# cli_paths.sh BUILD_DIR: a relative path in a config (coach.bvh, coach.data, model) is the
# config file's directory's, whatever the working directory; run.json names the file by its
# absolute path, so that ct export finds the clip from anywhere; a sweep's paths are the sweep
# file's directory's.
set -uo pipefail
CT=$(cd "$1" && pwd)/ct
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
C=$(cd "$(dirname "$0")/../../shared/data/mocap" && pwd)/cmu_02_01_walk_mb.bvh
mkdir -p "$T/cfgs/clips" "$T/elsewhere"
cp "$C" "$T/cfgs/clips/walk.bvh"
printf '{"experiment": "walk", "duration": 0.5, "coach": {"source": "bvh", "bvh": "clips/walk.bvh"}, "output": {"trajectory": true}}' > "$T/cfgs/run.json.cfg"
(cd "$T/elsewhere" && "$CT" run ../cfgs/run.json.cfg -o out --quiet) || fail "a relative clip path from another directory: exit $?"
grep -q "\"bvh\":[[:space:]]*\"$T/cfgs/clips/walk.bvh\"" "$T/elsewhere/out/run.json" 2>/dev/null ||
  fail "run.json does not name the clip by its absolute path"
(cd / && "$CT" export "$T/elsewhere/out" -o "$T/e.bvh" -q) || fail "ct export from / of a run made elsewhere: exit $?"
[ -s "$T/e.bvh" ] || fail "no export"
# the same path from the working directory, not the config's: an error naming the resolved file
(cd "$T/cfgs/clips" && printf '{"experiment": "walk", "coach": {"source": "bvh", "bvh": "clips/walk.bvh"}}' > "$T/elsewhere/c2.json" &&
 "$CT" run "$T/elsewhere/c2.json" -o "$T/o2" 2> "$T/c2.err")
[ $? -eq 1 ] && grep -qF "$T/elsewhere/clips/walk.bvh: cannot open" "$T/c2.err" ||
  fail "a path relative to another directory: $(cat "$T/c2.err")"
# a sweep over relative clip paths: the sweep file's directory
printf '{"base": {"experiment": "walk", "duration": 0.3, "coach": {"source": "bvh"}}, "sweep": {"coach.bvh": ["clips/walk.bvh"]}}' > "$T/cfgs/sw.json"
(cd "$T/elsewhere" && "$CT" sweep ../cfgs/sw.json -o sw --quiet -j 1 > /dev/null 2>&1) || fail "a sweep over a relative clip path: exit $?"
echo "cli_paths: $(( fails == 0 ? 1 : 0 )) passed, $fails failed"
[ $fails -eq 0 ]
