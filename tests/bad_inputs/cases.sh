# tests/bad_inputs/cases.sh: the table of bad inputs, one row per case, read by run.sh (which
# says what each row checks). A row:
#   row ID EXIT 'FRAGMENT OF THE MESSAGE' 'SETUP (makes the input here)' 'COMMAND' [--vg] ...
# $C is the shared CMU clip (../shared/data/mocap/cmu_02_01_walk_mb.bvh); clip_ft, walk_cfg,
# sweep_cfg and deep_json are run.sh's helpers. The classes and their handling:
# docs/reliability.md, "Bad input".

# ---------------------------------------------------------------- BVH: frame time and counts
# a frame time so small that frames-per-half-second overflowed an int: SIGSEGV before
row ft-1e-10          1 't.bvh:187: Frame Time: 1e-10 s is out of range [1e-05, 60] s' \
  'clip_ft 1e-10 > t.bvh' 'ct bvh-info t.bvh' --vg
row ft-2e-10-run      1 'cfg.json: $.coach.bvh: ' \
  'clip_ft 2.3e-10 > t.bvh; walk_cfg "$PWD/t.bvh" > cfg.json' 'ct run cfg.json -o out'
row ft-1e-10-sweep    1 '$.sweep.coach.bvh[1]' \
  'clip_ft 1e-10 > t.bvh; printf "{\"base\": {\"experiment\": \"walk\", \"coach\": {\"source\": \"bvh\"}}, \"sweep\": {\"coach.bvh\": [\"%s\", \"%s\"]}}" "$C" "$PWD/t.bvh" > sw.json' \
  'ct sweep sw.json -o out --dry-run'
row ft-zero           1 "Frame Time: '0' is not a positive number" 'clip_ft 0 > t.bvh' 'ct bvh-info t.bvh'
row ft-negative       1 "Frame Time: '-0.01' is not a positive number" 'clip_ft -0.01 > t.bvh' 'ct bvh-info t.bvh'
row ft-nan            1 "Frame Time: 'nan' is not a positive number" 'clip_ft nan > t.bvh' 'ct bvh-info t.bvh'
row ft-1e300          1 'Frame Time: 1e+300 s is out of range' 'clip_ft 1e300 > t.bvh' 'ct bvh-info t.bvh'
row ft-1e6            1 'Frame Time: 1000000 s is out of range' 'clip_ft 1e6 > t.bvh' 'ct bvh-info t.bvh'
row ft-1000           1 'it is the time between two frames, not a frame rate' 'clip_ft 1000 > t.bvh' 'ct bvh-info t.bvh'
row ft-120-rate       1 'Frame Time: 120 s is out of range' 'clip_ft 120 > t.bvh' 'ct bvh-info t.bvh'
row ft-60-ok          0 'frames: 343 at 0.0166667 fps' 'clip_ft 60 > t.bvh' 'ct bvh-info t.bvh'
row ft-1e-5-ok        0 'frames: 343 at 100000 fps' 'clip_ft 1e-5 > t.bvh' 'ct bvh-info t.bvh'
# "duration": "clip" skipped the 3600 s bound: Frame Time 30 walked 10,290 s (46 s, 3.3 GB)
row clip-10290s       1 'cfg.json: $.duration: "clip": the clip' \
  'clip_ft 30 > t.bvh; walk_cfg "$PWD/t.bvh" "\"duration\": \"clip\"" > cfg.json' 'ct run cfg.json -o out'
row clip-bound-text   1 'longer than a run can be (3600 s)' \
  'clip_ft 30 > t.bvh; walk_cfg "$PWD/t.bvh" "\"duration\": \"clip\"" > cfg.json' 'ct run cfg.json -o out'
row clip-ft-1e6       1 '$.coach.bvh: ' \
  'clip_ft 1e6 > t.bvh; walk_cfg "$PWD/t.bvh" "\"duration\": \"clip\"" > cfg.json' 'ct run cfg.json -o out'
row clip-ft-1e300     1 'Frame Time: 1e+300 s is out of range' \
  'clip_ft 1e300 > t.bvh; walk_cfg "$PWD/t.bvh" "\"duration\": \"clip\"" > cfg.json' 'ct run cfg.json -o out'
row frames-huge       1 'truncated motion: 343 of 9999999 frames' \
  'sed "s/^Frames:.*/Frames: 9999999/" "$C" > t.bvh' 'ct bvh-info t.bvh'
row frames-too-many   1 "Frames: '2147483648' is not a positive integer" \
  'sed "s/^Frames:.*/Frames: 2147483648/" "$C" > t.bvh' 'ct bvh-info t.bvh'
row frames-fewer      1 'more frame rows than Frames: 342' \
  'sed "s/^Frames:.*/Frames: 342/" "$C" > t.bvh' 'ct bvh-info t.bvh'

# ---------------------------------------------------------------- BVH: files and text
# a directory: ftell gave LONG_MAX, malloc failed, and the message was uninitialised memory
row bvh-directory     1 'ct bvh-info: d.bvh: cannot read: is a directory' 'mkdir d.bvh' 'ct bvh-info d.bvh' --vg
row bvh-directory-cfg 1 'cfg.json: $.coach.bvh: ' \
  'mkdir d.bvh; walk_cfg "$PWD/d.bvh" > cfg.json' 'ct run cfg.json -o out' --vg
row bvh-dir-cfg-text  1 'd.bvh: cannot read: is a directory' \
  'mkdir d.bvh; walk_cfg "$PWD/d.bvh" > cfg.json' 'ct run cfg.json -o out'
row bvh-missing       1 'ct bvh-info: nope.bvh: cannot open: No such file or directory' ':' 'ct bvh-info nope.bvh'
row bvh-empty         1 "expected 'HIERARCHY' at the start of the file" ': > e.bvh' 'ct bvh-info e.bvh'
row bvh-nul           1 'binary data (a NUL byte) in a text format' \
  'head -c 100 "$C" > n.bvh; printf "\0" >> n.bvh' 'ct bvh-info n.bvh'
row bvh-truncated     1 'truncated motion: 113 of 343 frames' 'head -n 300 "$C" > t.bvh' 'ct bvh-info t.bvh'
# a UTF-8 byte order mark: "expected 'HIERARCHY', found 'HIERARCHY'"; now skipped
row bvh-bom           0 'frames: 343 at 120.005 fps' 'printf "\xef\xbb\xbf" > b.bvh; cat "$C" >> b.bvh' 'ct bvh-info b.bvh'
# CR-only line ends (classic Mac OS): "unexpected text after Frame Time"; now lines
row bvh-cr-only       0 'frames: 343 at 120.005 fps' 'tr "\n" "\r" < "$C" > r.bvh' 'ct bvh-info r.bvh'
row bvh-crlf          0 'frames: 343 at 120.005 fps' 'sed "s/\$/\r/" "$C" > w.bvh' 'ct bvh-info w.bvh'
row bvh-not-number    1 "is not a number" 'sed "190s/^[^ ]*/x1/" "$C" > t.bvh' 'ct bvh-info t.bvh'
row bvh-short-row     1 'frame 2 has 95 values, expected 96' \
  'sed "189s/ [-0-9.]* *\r*\$//" "$C" > t.bvh' 'ct bvh-info t.bvh'

# ---------------------------------------------------------------- BVH: the skeleton
# a map whose pelvis is below the found thighs: exit 0, the coach's pelvis on a foot
row map-pelvis-foot   1 "bvh_map.pelvis: the thighs 'RightUpLeg' and 'LeftUpLeg' (found by shape) are not below 'LeftFoot'" \
  ':' 'ct bvh-info "$C" --map pelvis=LeftFoot'
row map-pelvis-cfg    1 'cfg.json: $.coach.bvh_map.pelvis: ' \
  'walk_cfg "$C" "\"duration\": 1" | sed "s/\"bvh\": /\"bvh_map\": {\"pelvis\": \"LeftFoot\"}, \"bvh\": /" > cfg.json' \
  'ct run cfg.json -o out'
row map-no-joint      1 "bvh_map.right_ankle: no joint 'RightFootX' in the file" \
  ':' 'ct bvh-info "$C" --map right_ankle=RightFootX'
row map-bad-role      2 '--map needs ROLE=JOINT' ':' 'ct bvh-info "$C" --map pelvic=Hips'
# a quadruped (four legs, a tail, a horizontal spine) was taken for a humanoid without a word
row quadruped-info    0 'warning: four_legs: besides the legs' ':' 'ct bvh-info "$ROOT/tests/data/quadruped.bvh"'
row quadruped-spine   0 '"code":	"spine_not_upright"' ':' 'ct bvh-info "$ROOT/tests/data/quadruped.bvh" --json'
row quadruped-run     0 'walk: warning: ' 'walk_cfg "$ROOT/tests/data/quadruped.bvh" "\"duration\": 0.3" > cfg.json' \
  'ct run cfg.json -o out' --leaves \
  --check '/usr/bin/python3 -c "
import json; r = json.load(open(\"out/run.json\"))
w = [x[\"code\"] for x in r[\"diagnostics\"][\"bvh_skeleton\"][\"warnings\"]]
assert w == [\"four_legs\", \"spine_not_upright\"], w"'
row humanoid-no-warn  0 'roles:' ':' 'ct bvh-info "$C"' --check '! grep -q warning ../humanoid-no-warn.out'

# ---------------------------------------------------------------- configs: JSON
# duplicate keys: the first one won (Python and jq read the last)
row dup-key           1 'cfg.json: $.duration: key given twice in the same object' \
  'walk_cfg "$C" "\"duration\": 1.0, \"duration\": 2.0" > cfg.json' 'ct run cfg.json -o out' --vg
row dup-key-map       1 'cfg.json: $.coach.bvh_map.pelvis: key given twice' \
  'printf "{\"experiment\": \"walk\", \"coach\": {\"source\": \"bvh\", \"bvh_map\": {\"pelvis\": \"Hips\", \"pelvis\": \"Spine\"}}}" > cfg.json' \
  'ct run cfg.json -o out'
row dup-key-sweep     1 'sw.json: $.base.a: key given twice' \
  'printf "{\"base\": {\"experiment\": \"selftest\", \"a\": 1, \"a\": 2}, \"sweep\": {\"b\": [1, 2]}}" > sw.json' \
  'ct sweep sw.json -o out'
row dup-key-many      1 'cfg.json: $.k17: key given twice' \
  '/usr/bin/python3 -c "print(\"{\" + \", \".join(\"\\\"k%d\\\": 1\" % i for i in range(40)) + \", \\\"k17\\\": 2}\")" > cfg.json' \
  'ct run cfg.json -o out'
row sweep-dup-list    1 'sw.json: $.sweep.a: key given twice' \
  'printf "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": [1], \"a\": [2]}}" > sw.json' 'ct sweep sw.json -o out'
# nested deeper than cJSON's limit: "invalid JSON"
row deep-nesting      1 'cfg.json: arrays and objects nested 2001 deep, deeper than the 1000 levels' \
  'deep_json 2000 > cfg.json' 'ct run cfg.json -o out' --vg
row deep-ok           1 'cfg.json: $.a: expected a number' 'deep_json 900 > cfg.json' 'ct run cfg.json -o out'
row json-bom          0 'wrote out/run.json' \
  'printf "\xef\xbb\xbf{\"experiment\": \"selftest\"}" > cfg.json' 'ct run cfg.json -o out' --leaves \
  --check 'test -f out/run.json'
row json-syntax       1 'cfg.json: line 1, column 27: invalid JSON' \
  'printf "{\"experiment\": \"selftest\" \"a\": 1}" > cfg.json' 'ct run cfg.json -o out'
row json-eof          1 'invalid JSON (unexpected end of file' \
  'printf "{\"experiment\": " > cfg.json' 'ct run cfg.json -o out'
row json-nul          1 'not a JSON text (contains a NUL byte)' \
  'printf "{\"experiment\": \"selftest\"}\0" > cfg.json' 'ct run cfg.json -o out'
row json-not-object   1 'cfg.json: $: expected a JSON object' 'echo "[1, 2]" > cfg.json' 'ct run cfg.json -o out'
row json-directory    1 'cfg: cannot read: is a directory' 'mkdir cfg' 'ct run cfg -o out' --vg
# a 40 MB config (20 million numbers under an unknown key): 1.65 GB and 3.3 s before its error
row config-40mb       1 'more than a config can be (4194304 bytes)' \
  '/usr/bin/python3 -c "import sys; sys.stdout.write(\"{\\\"experiment\\\": \\\"selftest\\\", \\\"zzz\\\": [\" + \"0,\" * 20000000 + \"0]}\")" > big.json' \
  'ct run big.json -o out'
row sweep-40mb        1 'more than a config can be' \
  '/usr/bin/python3 -c "import sys; sys.stdout.write(\"{\\\"base\\\": {}, \\\"zzz\\\": [\" + \"0,\" * 20000000 + \"0]}\")" > big.json' \
  'ct sweep big.json -o out'

# ---------------------------------------------------------------- configs: values
row duration-above    1 'cfg.json: $.duration: 3600.0001 is out of range [0.001, 3600]' \
  'walk_cfg "$C" "\"duration\": 3600.0001" > cfg.json' 'ct run cfg.json -o out'
row duration-below    1 '$.duration: 0.00099 is out of range [0.001, 3600]' \
  'walk_cfg "$C" "\"duration\": 0.00099" > cfg.json' 'ct run cfg.json -o out'
row duration-word     1 "\$.duration: 'clips' is neither a number of s nor \"clip\"" \
  'walk_cfg "$C" "\"duration\": \"clips\"" > cfg.json' 'ct run cfg.json -o out'
row duration-longer   1 'is longer than the BVH clip after coach.bvh_start' \
  'walk_cfg "$C" "\"duration\": 100" > cfg.json' 'ct run cfg.json -o out'
# too few frames failed the run after it started, naming neither the config nor the key
row frames-two        1 'cfg.json: $.duration: 0.0015 s at 1000 fps gives 2 frames, fewer than the 3' \
  'printf "{\"experiment\": \"walk\", \"duration\": 0.0015, \"fps\": 1000}" > cfg.json' 'ct run cfg.json -o out'
row clip-one-frame    1 'cfg.json: $.duration: "clip": 0.009886 s at 100 fps gives 1 frames' \
  'walk_cfg "$C" "\"duration\": \"clip\"" | sed "s/\"source\": \"bvh\"/\"source\": \"bvh\", \"bvh_start\": 2.84/" > cfg.json' \
  'ct run cfg.json -o out'
row fps-range         1 '$.fps: 10000.5 is out of range [1, 10000]' \
  'walk_cfg "$C" "\"fps\": 10000.5" > cfg.json' 'ct run cfg.json -o out'
row unknown-key       1 "cfg.json: \$.coach.bhv: unknown key (did you mean 'bvh'?)" \
  'printf "{\"experiment\": \"walk\", \"coach\": {\"source\": \"bvh\", \"bhv\": \"x\"}}" > cfg.json' 'ct run cfg.json -o out'
row wrong-type        1 'cfg.json: $.correction.thickness: expected a number' \
  'walk_cfg "$C" "\"correction\": {\"thickness\": \"2 cm\"}" > cfg.json' 'ct run cfg.json -o out'
row inf-number        1 'cfg.json: $.correction.thickness: inf is out of range' \
  'walk_cfg "$C" "\"correction\": {\"thickness\": 1e999}" > cfg.json' 'ct run cfg.json -o out'
# a name of another type was dropped silently
row name-object       1 'cfg.json: $.name: expected a string' \
  'printf "{\"experiment\": \"selftest\", \"name\": {}}" > cfg.json' 'ct run cfg.json -o out'
row name-number       1 'cfg.json: $.name: expected a string' \
  'printf "{\"experiment\": \"selftest\", \"name\": 5}" > cfg.json' 'ct run cfg.json -o out'
row name-glass        1 'cfg.json: $.name: expected a string' \
  'printf "{\"experiment\": \"glass\", \"name\": [1]}" > cfg.json' 'ct run cfg.json -o out'
# coach.data errors named neither the config nor the key ("/tmp:0: read error")
row gaitdata-dir      1 'cfg.json: $.coach.data: /tmp: cannot read: is a directory' \
  'printf "{\"experiment\": \"walk\", \"coach\": {\"source\": \"gaitdata\", \"data\": \"/tmp\"}}" > cfg.json' \
  'ct run cfg.json -o out' --vg
row gaitdata-missing  1 '/gaitdata-missing/nope.csv: cannot open' \
  'printf "{\"experiment\": \"walk\", \"coach\": {\"source\": \"gaitdata\", \"data\": \"nope.csv\"}}" > cfg.json' \
  'ct run cfg.json -o out'
row gaitdata-garbage  1 '/gaitdata-garbage/g.csv:1: header lacks the column' \
  'echo "a,b" > g.csv; printf "{\"experiment\": \"walk\", \"coach\": {\"source\": \"gaitdata\", \"data\": \"g.csv\"}}" > cfg.json' \
  'ct run cfg.json -o out'
row sweep-config-run  1 'is a sweep config' 'sweep_cfg > sw.json' 'ct run sw.json -o out'
row bad-experiment    1 "\$.experiment: 'walking' is not one of" \
  'printf "{\"experiment\": \"walking\"}" > cfg.json' 'ct run cfg.json -o out'

# ---------------------------------------------------------------- output directories
# an existing file or a path under a file as -o: the whole computation ran before the error
row out-is-file       1 'out: cannot write into it: out is not a directory' \
  'walk_cfg "$C" "\"duration\": 2" > cfg.json; echo x > out' 'ct run cfg.json -o out'
row out-under-file    1 'f/sub/deeper: cannot write into it: f is not a directory' \
  'walk_cfg "$C" "\"duration\": 2" > cfg.json; echo x > f' 'ct run cfg.json -o f/sub/deeper'
row sweep-out-file    1 'cannot write into it' 'sweep_cfg > sw.json; echo x > out' 'ct sweep sw.json -o out'
# a 4,060-character -o: run directories were made with truncated names
row out-4060          1 "the output directory's name has 4060 characters" \
  'sweep_cfg > sw.json' 'ct sweep sw.json -o "$(printf "d%.0s" $(seq 4060))"'
row out-4060-run      1 "the output directory's name has 4060 characters" \
  'sweep_cfg > sw.json; printf "{\"experiment\": \"selftest\"}" > cfg.json' \
  'ct run cfg.json -o "$(printf "d%.0s" $(seq 4060))"'
# ct run's message was cut at 1,024 bytes, and its reason with it
row long-message      1 'is not a directory' \
  'printf "{\"experiment\": \"selftest\"}" > cfg.json; echo x > f' \
  'ct run cfg.json -o "f/$(printf "d%.0s" $(seq 1500))"'

# ---------------------------------------------------------------- sweeps
# two sweeps in one directory under --no-lock: the first ended with the second's run 0000
# (A's runs take 2 s each; B starts at 2.5 s, while A runs its second, and rewrites run 0000)
row nolock-mixed      1 'not this sweep'"'"'s result (of another config)' \
  'sweep_cfg "\"b\": 3.5, \"sleep_s\": 2" > a.json; sweep_cfg "\"b\": 4.5" "[1]" > b.json' \
  '{ ct sweep a.json -o out --no-lock -j 1 & sleep 2.5; ct sweep b.json -o out --no-lock --quiet; wait $!; }' \
  --leaves --check '/usr/bin/python3 -c "
import json; m = json.load(open(\"out/metrics.json\"))
r = m[\"runs\"][0]
assert \"another config\" in r.get(\"error\", \"\") and \"metrics\" not in r, r"'
# the isolated check's answer was misread when a run's index had the byte 'R' (82): every sweep
# of more than 82 runs failed its check with an empty message
row sweep-320-runs    0 '0319-verify=goal' ':' 'ct sweep "$ROOT/experiments/step_size.json" -o out --dry-run'
row sweep-empty-list  1 'non-empty list' \
  'printf "{\"base\": {\"experiment\": \"selftest\"}, \"sweep\": {\"a\": []}}" > sw.json' 'ct sweep sw.json -o out'

# ---------------------------------------------------------------- figures
# a plot of an unknown metric left an empty figures/ behind
row figures-bogus     2 'figures: --plot bogus: not a metric of `ct schema`'  \
  'printf "{\"base\": {\"experiment\": \"walk\", \"duration\": 0.2}, \"sweep\": {\"correction.thickness\": [0.01, 0.02]}}" > sw.json
   ct sweep sw.json -o D --quiet >/dev/null 2>&1; test -f D/metrics.json; rm -rf D/figures' \
  '"$FIGURES" D --ct "$CT" --plot bogus --x correction.thickness'
