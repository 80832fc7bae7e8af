#!/usr/bin/env bash
# Exit codes and messages of the gdch verbs.
set -u
gdch=$1
root=$2
source "$(dirname "$0")/test_lib.sh"

# help and usage
expect 0 "verbs:" "$gdch" --help
expect 2 "usage: gdch VERB" "$gdch"
expect 2 'unknown verb "frobnicate"' "$gdch" frobnicate
for verb in new validate tree solve simulate sweep merge extract match synth render export import; do
  expect 0 "^usage: gdch $verb" "$gdch" $verb --help
done
expect 2 "gdch tree: unknown option --colour" "$gdch" tree "$root/scenarios/lt.json" --colour
expect 2 "gdch tree: missing argument; usage: gdch tree FILE" "$gdch" tree
expect 2 'gdch tree: unexpected argument "b.json"' "$gdch" tree a.json b.json
expect 2 "gdch tree: --budget-mib needs a value" "$gdch" tree "$root/scenarios/lt.json" --budget-mib

# validate
expect 0 "lt.json: ok \(2 vehicles" "$gdch" validate "$root"/scenarios/lt.json
expect 0 "ic.json: ok \(3 vehicles" "$gdch" validate "$root"/scenarios/ic.json
expect 2 "nothing-here.json: cannot read: No such file or directory" "$gdch" validate "$tmp/nothing-here.json"
# one bad file among good ones still fails the whole call, and the good ones are reported
expect 2 "syntax-empty-file.json: line 1, column 1" "$gdch" validate "$root/scenarios/lt.json" "$root/tests/data/bad/syntax-empty-file.json"

# new
expect 0 "four_way" "$gdch" new --list
expect 0 "wrote $tmp/a.json" "$gdch" new --template lt --oncoming_speed_mps 12 --out "$tmp/a.json"
expect 0 "a.json: ok" "$gdch" validate "$tmp/a.json"
grep -q '"speed_mps": 12' "$tmp/a.json" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --oncoming_speed_mps 12 not in the file"; }
expect 2 "exists; pass --force" "$gdch" new --template lt --out "$tmp/a.json"
expect 0 "wrote" "$gdch" new --template lt --out "$tmp/a.json" --force
expect 2 'gdch new: --template: unknown template "roundabout"' "$gdch" new --template roundabout --out "$tmp/b.json"
expect 2 "gdch new: --lanes_per_direction: expected an integer in \[1, 3\], got 7" "$gdch" new --template four_way --lanes_per_direction 7 --out "$tmp/b.json"
expect 2 "gdch new: --lanes: unknown parameter of template four_way" "$gdch" new --template four_way --lanes 2 --out "$tmp/b.json"
expect 2 'gdch new: --lane_width_m: expected a number, got "wide"' "$gdch" new --template four_way --lane_width_m wide --out "$tmp/b.json"
expect 2 "gdch new: --out FILE is required" "$gdch" new --template four_way
# --out creates missing folders, as mkdir -p; a file where a folder must go is a runtime failure
expect 0 "wrote $tmp/new/sub/lt.json" "$gdch" new --template four_way --out "$tmp/new/sub/lt.json"
check "new created the folders of --out" test -s "$tmp/new/sub/lt.json"
expect 1 "cannot create the folder $tmp/new/sub/lt.json: " "$gdch" new --template four_way --out "$tmp/new/sub/lt.json/x.json"
[[ ! -e "$tmp/b.json" ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a refused new wrote a file"; }

# tree
expect 0 "total joint actions" "$gdch" tree "$root/scenarios/lt.json"
expect 0 '"joint_actions_per_level"' "$gdch" tree "$root/scenarios/lt.json" --json
expect 1 "would need .* MiB .* more than the memory budget of 1 MiB; reduce game.trajectories" "$gdch" tree "$root/scenarios/ic.json" --budget-mib 1
expect 2 "syntax-empty-file.json: line 1, column 1" "$gdch" tree "$root/tests/data/bad/syntax-empty-file.json"
"$gdch" tree "$root/scenarios/lt.json" --json --out "$tmp/t.json" && grep -q '"levels": 3' "$tmp/t.json" \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: tree --out"; }

# solve
json_ok() { python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$1"; }
expect 0 "V1   l1 " "$gdch" solve "$root/scenarios/lt.json"
expect 0 "believes V2: ac\{" "$gdch" solve "$root/scenarios/lt.json" --model robust --types 0.5,0.5
expect 0 "P\(wait\)=" "$gdch" solve "$root/scenarios/lt.json" --model qlk
expect 2 "gdch solve: --types: expected numbers in \[-1, 1\]" "$gdch" solve "$root/scenarios/lt.json" --types 2,0
expect 2 "gdch solve: --types: expected 2 types \(one per vehicle\), got 1" "$gdch" solve "$root/scenarios/lt.json" --types 0.5
expect 2 'gdch solve: --model: unknown model "level9"' "$gdch" solve "$root/scenarios/lt.json" --model level9
expect 2 "gdch solve: --depth goes with --dump-tree" "$gdch" solve "$root/scenarios/lt.json" --depth 2
"$gdch" solve "$root/scenarios/lt.json" --model all --types 0,0 --json "$tmp/s.json" >/dev/null && json_ok "$tmp/s.json" \
  && [[ $(grep -o '"label":' "$tmp/s.json" | wc -l) -eq 11 ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: solve --json"; }
# two levels of LT: the root and its 64 children (4 wait + 4 proceed for each vehicle)
"$gdch" solve "$root/scenarios/lt.json" --dump-tree "$tmp/d.json" --depth 2 >/dev/null && json_ok "$tmp/d.json" \
  && [[ $(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(len(d["nodes"]), d["dumped_levels"])' "$tmp/d.json") == "65 2" ]] \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: solve --dump-tree --depth 2"; }
# the same dump as JSON Lines: the head on the first line, then one node per line, equal to the document's
"$gdch" solve "$root/scenarios/lt.json" --dump-tree "$tmp/d.jsonl" --depth 2 >/dev/null && python3 - "$tmp/d.json" "$tmp/d.jsonl" <<'PY' \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: solve --dump-tree OUT.jsonl"; }
import json, sys
doc = json.load(open(sys.argv[1]))
lines = open(sys.argv[2]).read().splitlines()
assert len(lines) == 1 + 65, len(lines)
nodes = doc.pop("nodes")
assert json.loads(lines[0]) == doc
assert [json.loads(l) for l in lines[1:]] == nodes
PY
# the full dump carries what a model reads: the file's game settings, progress lengths, each
# last-level trajectory's continuation progress and each last-level action's continuation gap
"$gdch" solve "$root/scenarios/mbi.json" --dump-tree "$tmp/full.json" >/dev/null && python3 - "$tmp/full.json" "$root/scenarios/mbi.json" <<'PY' \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: the tree dump's settings and continuation inputs"; }
import json, sys
d, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert d["game"] == s["game"], "game settings differ from the file's"
assert all(v["progress_length_m"] > 0 for v in d["vehicles"])
last = [n for n in d["nodes"] if n["level"] == d["levels"] - 1]
assert last and all("continuation_progress" in t for n in last for ts in n["trajectories"] for t in ts)
assert all(a["continuation_min_gap_m"] >= 0 for n in last for a in n["actions"])
assert not any("continuation_progress" in t for n in d["nodes"] if n["level"] == 0 for ts in n["trajectories"] for t in ts)
PY
expect 1 "the tree dump would exceed 1 MiB; dump fewer levels with --depth K" "$gdch" solve "$root/scenarios/lt.json" --dump-tree "$tmp/big.json" --max-dump-mib 1
[[ ! -e "$tmp/big.json" ]] && ! ls "$tmp"/big.json.tmp* >/dev/null 2>&1 && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a refused dump left a file"; }
# render, with no display
expect 0 "wrote $tmp/r.png \(640x480\)" env -u DISPLAY "$gdch" render "$root/scenarios/ic.json" --size 640x480 --out "$tmp/r.png"
[[ $(head -c 8 "$tmp/r.png" | od -An -c | tr -d ' ') == "211PNG\r\n032\n" ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: render wrote no PNG"; }
expect 0 "wrote $tmp/r.svg" "$gdch" render "$root/scenarios/lt.json" --model robust --types 0.5,0.5 --out "$tmp/r.svg"
xmllint --noout "$tmp/r.svg" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: render SVG does not parse"; }
expect 2 "gdch render: --out: expected a file ending in .png or .svg" "$gdch" render "$root/scenarios/lt.json" --out "$tmp/r.gif"
expect 2 "gdch render: --size: expected WxH" "$gdch" render "$root/scenarios/lt.json" --size big --out "$tmp/r.png"
# a publication figure: 8.5 cm at 300 dpi is 1004 px wide, 3:4 by default, or the aspect of --size
expect 0 "wrote $tmp/p.png \(1004x753\)" env -u DISPLAY "$gdch" render "$root/scenarios/ic.json" --preset publication --out "$tmp/p.png"
expect 0 "wrote $tmp/p.svg \(2008x1004\)" "$gdch" render --view sweep --summary "$root/docs/results/critical/summary.csv" --preset publication --width-cm 17 --size 1000x500 --out "$tmp/p.svg"
grep -q 'fill="rgb(255,255,255)"' "$tmp/p.svg" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a publication SVG has no white background"; }
expect 2 "gdch render: --preset publication: the width must be 1 to 50 cm" "$gdch" render "$root/scenarios/ic.json" --preset publication --width-cm 0.2 --out "$tmp/p.png"
expect 2 "gdch render: --width-cm goes with --preset publication" "$gdch" render "$root/scenarios/ic.json" --width-cm 5 --out "$tmp/p.png"
expect 2 "gdch render: --preset: expected screen or publication" "$gdch" render "$root/scenarios/ic.json" --preset poster --out "$tmp/p.png"
expect 2 "gdch render: --fit: expected vehicles or road" "$gdch" render "$root/scenarios/ic.json" --fit all --out "$tmp/p.png"
# export: every shipped scenario's played game as OpenSCENARIO 1.2 and its road as OpenDRIVE
# 1.6 beside it, both valid against their schemas, the road referenced by the scenario
xsd_osc="$root/tests/data/schemas/OpenSCENARIO-1.2.xsd"
# (an absolute path: the OpenDRIVE files include each other, and libxml2 loads one twice under
# two spellings of its path)
xsd_odr="$(cd "$root" && pwd)/tests/data/schemas/opendrive-1.6/opendrive_16_core.xsd"
xsd_cr="$root/tests/data/schemas/commonroad-2020a.xsd"
valid() {  # valid SCHEMA FILE WHAT
  xmllint --noout --schema "$1" "$2" 2>/dev/null && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: $2 does not validate against $3"; }
}
for s in lt rt ic mbi pp; do
  expect 0 "wrote $tmp/$s.xosc \(outcome .* and its road $tmp/$s.xodr" "$gdch" export "$root/scenarios/$s.json" --format xosc --out "$tmp/$s.xosc"
  valid "$xsd_osc" "$tmp/$s.xosc" "OpenSCENARIO 1.2"
  valid "$xsd_odr" "$tmp/$s.xodr" "OpenDRIVE 1.6"
  grep -q "<LogicFile filepath=\"$s.xodr\"/>" "$tmp/$s.xosc" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: $s.xosc does not reference $s.xodr"; }
  expect 0 "wrote $tmp/$s.cr.xml \(outcome" "$gdch" export "$root/scenarios/$s.json" --format commonroad --out "$tmp/$s.cr.xml"
  valid "$xsd_cr" "$tmp/$s.cr.xml" "CommonRoad 2020a"
done
# every template with its default parameters, road alone (all nine: a listing the loop cannot
# read fails)
templates=$("$gdch" new --list | grep -E '^[a-z_]+$')
check "gdch new --list names the nine templates" test "$(wc -w <<<"$templates")" -eq 9
for t in $templates; do
  "$gdch" new --template "$t" --out "$tmp/template-$t.json" --force 2>/dev/null
  expect 0 "wrote $tmp/template-$t.xodr \([0-9]+ lanes\)" "$gdch" export "$tmp/template-$t.json" --format xodr --out "$tmp/template-$t.xodr"
  valid "$xsd_odr" "$tmp/template-$t.xodr" "OpenDRIVE 1.6"
done
expect 0 "wrote $tmp/o.xosc \(outcome 2 of" "$gdch" export "$root/scenarios/lt.json" --format xosc --model sspe --outcome 2 --out "$tmp/o.xosc"
expect 2 "gdch export: --format: expected xosc, xodr or commonroad, got \"osc\"" "$gdch" export "$root/scenarios/lt.json" --format osc --out "$tmp/x.xosc"
expect 2 "gdch export: --model applies to --format xosc and commonroad only" "$gdch" export "$root/scenarios/lt.json" --format xodr --model sspe --out "$tmp/x.xodr"
expect 2 "gdch export: --out: the OpenSCENARIO file must not end in .xodr" "$gdch" export "$root/scenarios/lt.json" --format xosc --out "$tmp/x.xodr"
expect 2 "gdch export: --outcome: expected 0 to" "$gdch" export "$root/scenarios/lt.json" --format xosc --outcome 999999 --out "$tmp/x.xosc"
expect 2 "gdch export: --out OUT is required" "$gdch" export "$root/scenarios/lt.json" --format xosc

# --palette: the scene in another palette's colours; a broken palette names its file and line
printf 'wait = #ff00ff\nproceed = #ff00ff\n' > "$tmp/magenta.txt"
expect 0 "wrote $tmp/m.svg" "$gdch" render "$root/scenarios/lt.json" --palette "$tmp/magenta.txt" --out "$tmp/m.svg"
grep -q 'stroke="rgb(255,0,255)"' "$tmp/m.svg" && ! grep -q 'stroke="rgb(214,96,0)"' "$tmp/m.svg" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: render --palette did not recolour the trajectories"; }
printf 'wait = #ff00ff\nlane = #ffffff\n' > "$tmp/broken.txt"
expect 2 "gdch render: $tmp/broken.txt:2: unknown name \"lane\"" "$gdch" render "$root/scenarios/lt.json" --palette "$tmp/broken.txt" --out "$tmp/m.svg"
expect 2 "gdch render: --palette goes with --view scene" "$gdch" render "$root/scenarios/lt.json" --view tree --palette "$tmp/magenta.txt" --out "$tmp/m.svg"
expect 0 "wrote $tmp/f.svg" "$gdch" render --view sweep --summary "$root/docs/results/critical/summary.csv" --out "$tmp/f.svg"
[[ $(grep -o 'class="point"' "$tmp/f.svg" | wc -l) -eq 15 ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: sweep figure points"; }
expect 0 "wrote $tmp/u.png" env -u DISPLAY "$gdch" render "$root/scenarios/ic.json" --view utilities --vehicle 1 --against 3 --out "$tmp/u.png"
expect 0 "wrote $tmp/b.svg" "$gdch" render "$root/scenarios/lt.json" --view beliefs --model robust --out "$tmp/b.svg"
expect 0 "wrote $tmp/t.svg \(1200x900, [0-9]+ nodes" "$gdch" render "$root/scenarios/mbi.json" --view tree --out "$tmp/t.svg"
expect 2 "gdch render: --fix: vehicle 3 has trajectories 0 to 4 at this node" "$gdch" render "$root/scenarios/ic.json" --view utilities --fix 3=9 --out "$tmp/u.svg"
expect 2 "forms no beliefs" "$gdch" render "$root/scenarios/lt.json" --view beliefs --vehicle 2 --out "$tmp/b.svg"
expect 0 "wrote 61 frames to $tmp/frames" env -u DISPLAY "$gdch" render "$root/scenarios/mbi.json" --frames "$tmp/frames" --size 320x240
[[ -f "$tmp/frames/frame_0000.png" && -f "$tmp/frames/frame_0060.png" ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: frames"; }
if command -v ffmpeg >/dev/null; then [[ -s "$tmp/frames/rollout.mp4" ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: no rollout.mp4"; }; fi
expect 2 "gdch render: --frames goes with --view scene" "$gdch" render "$root/scenarios/lt.json" --view beliefs --frames "$tmp/f2"
expect 2 "gdch render: --view sweep needs --summary" "$gdch" render --view sweep --out "$tmp/f.svg"
expect 2 "gdch render: --level: expected 0 to 2" "$gdch" render "$root/scenarios/lt.json" --level 5 --out "$tmp/r.png"

# Ctrl-C keeps the finished runs, in a complete JSON document
"$gdch" solve "$root/scenarios/lt.json" --model all --types all --json "$tmp/int.json" >/dev/null 2>"$tmp/int.err" &
pid=$!
# interrupt once the first run is done (the handler is installed by then)
for _ in $(seq 600); do grep -q "solving:" "$tmp/int.err" 2>/dev/null && break; sleep 0.1; done
kill -INT $pid
wait $pid
rc=$?
runs=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["runs"]))' "$tmp/int.json" 2>/dev/null || echo none)
if [[ $rc -eq 1 ]] && grep -q "interrupted after" "$tmp/int.err" && [[ "$runs" != none && "$runs" -lt 250 ]]; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: interrupted solve: exit $rc, runs $runs"; cat "$tmp/int.err"
fi

finish "verbs"
