#!/usr/bin/env bash
# cli_schema.sh BUILD_DIR: `ct schema` prints one JSON object that a reader of run.json can
# use instead of retyping the C side: it parses; its "metrics" are exactly the keys of a walk
# run.json's "metrics", in their order, each with a label and a unit; its "events" hold the
# gait-event constants and the metric parameters' defaults; "modes" and "readings" are the
# config's names (the defaults first).
set -u
ct="$1/ct"
py="$(dirname "$0")/../scripts/python"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then :; else echo "FAIL: $1"; fail=1; fi; }

"$ct" schema > "$tmp/schema.json" 2> "$tmp/schema.err"
check "ct schema: exit 0" "[ $? -eq 0 ]"
check "ct schema: nothing on stderr" "[ ! -s '$tmp/schema.err' ]"
"$ct" schema --help > "$tmp/help.out"
check "ct schema --help: exit 0" "[ $? -eq 0 ]"
check "ct schema --help: usage" "grep -q 'usage: ct schema' '$tmp/help.out'"
"$ct" schema --bogus > /dev/null 2>&1
check "ct schema --bogus: exit 2" "[ $? -eq 2 ]"
"$ct" --help | grep -q '^  schema ' 
check "ct --help lists schema" "[ $? -eq 0 ]"

# a short walk run: its run.json's metrics keys
cat > "$tmp/run.json.in" <<'J'
{"experiment": "walk", "duration": 0.3, "walker": {"leg_scale": 1.05}}
J
"$ct" run "$tmp/run.json.in" -o "$tmp/run" --quiet
check "walk run: exit 0" "[ $? -eq 0 ]"

"$py" - "$tmp/schema.json" "$tmp/run/run.json" <<'PY'
import json, sys
sch = json.load(open(sys.argv[1]))
run = json.load(open(sys.argv[2]))
errors = []
def need(cond, msg):
    if not cond:
        errors.append(msg)
need(list(sch) == ["events", "metrics", "rig_metrics", "modes", "readings", "config"], "top-level keys %s" % list(sch))
need(all(m["key"].startswith("rig_") and m["label"] and m["unit"] for m in sch["rig_metrics"]),
     "rig_metrics: rig_ keys with a label and a unit")
ev = sch["events"]
want = {"min_stance_s": 0.05, "min_swing_s": 0.1, "match_s": 0.25, "contact_height_m": 0.005,
        "window_s": 0.05, "band_top_m": 0.03, "band_bottom_m": 0.001, "lag_threshold_m": 0.001,
        "lag_span_s": 0.3}
need(list(ev) == list(want), "events keys %s" % list(ev))
for k, v in want.items():
    need(ev.get(k) == v, "events.%s = %r, expected %r" % (k, ev.get(k), v))
# the defaults are those a run records in its effective config
cfg = run["config"]["metrics"]
for k, c in (("contact_height_m", "contact_height"), ("window_s", "window"),
             ("band_top_m", "band_top"), ("band_bottom_m", "band_bottom")):
    need(ev[k] == cfg[c], "events.%s = %r, run.json config.metrics.%s = %r" % (k, ev[k], c, cfg[c]))
keys = [m["key"] for m in sch["metrics"]]
need(keys == list(run["metrics"]), "metric keys differ from run.json's:\n%s\n%s"
     % (keys, list(run["metrics"])))
for m in sch["metrics"]:
    need(sorted(m) == ["key", "label", "unit"], "metric entry %s" % m)
    need(isinstance(m["label"], str) and m["label"], "label of %s" % m["key"])
    need(isinstance(m["unit"], str) and m["unit"], "unit of %s" % m["key"])
need(sch["modes"] == ["coach", "loop", "none", "symmetric", "dissymmetric", "separating", "grounder", "kovar2002"],
     "modes %s" % sch["modes"])
need(run["config"]["correction"]["mode"] in sch["modes"], "the run's mode is a mode")
rd = sch["readings"]
want_rd = {"correction.goal_time": (["step_start", "step_end"], "step_start"),
           "correction.strict_switch": (["coach", "limit"], "coach"),
           "correction.leave_inverse": (["f_zero", "f_below_one"], "f_zero"),
           "correction.verify": (["violation", "goal"], "violation")}
need(list(rd) == list(want_rd), "readings keys %s" % list(rd))
for k, (values, default) in want_rd.items():
    r = rd.get(k, {})
    need(r.get("values") == values and r.get("default") == default, "readings.%s = %s" % (k, r))
    # the run's effective config records the default of each reading
    need(run["config"]["correction"][k.split(".")[1]] == default, "run.json's %s" % k)
if errors:
    print("\n".join(errors))
    sys.exit(1)
print("cli_schema: %d metric keys in run.json's order, %d event constants" % (len(keys), len(ev)))
PY
check "schema matches run.json and the constants" "[ $? -eq 0 ]"

[ $fail -eq 0 ] && echo "cli_schema: all checks passed"
exit $fail
