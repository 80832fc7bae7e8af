#!/usr/bin/env bash
# The studio end to end under Xvfb: open a shipped scenario, replay a script that edits a
# vehicle, solves, steps and saves, then check the saved file and the screenshot's pixels.
set -u
studio=$1
root=$2
source "$(dirname "$0")/xvfb_once.sh" 1400x900 "$0" "$@"
source "$(dirname "$0")/../cli/test_lib.sh"
export XDG_CONFIG_HOME=$tmp/config  # never touch the user's settings

cat >"$tmp/edit.script" <<SCRIPT
# edit the left-turner, solve with its own models, step two levels and back, save
select 1
move 1 14.5
gamma 1 0.4
set /vehicles/1/speed_mps 9
solve
step 2
step -1
save $tmp/saved.json
open Utilities
export $tmp/figure.svg
export $tmp/figure.png
screenshot $tmp/shot.png
quit
SCRIPT
"$studio" "$root/scenarios/lt.json" --script "$tmp/edit.script" 2>"$tmp/err.txt"
rc=$?
check "studio exits 0 (stderr: $(head -c 300 "$tmp/err.txt"))" test $rc -eq 0
check "saved file written" test -s "$tmp/saved.json"
check "screenshot written" test -s "$tmp/shot.png"
check "SVG figure of the scene exported" grep -q 'data-tag="vehicle:1"' "$tmp/figure.svg"
check "PNG figure exported" test "$(head -c 4 "$tmp/figure.png" | tail -c 3)" = PNG
# the saved file holds the edits, snapped to the type grid
python3 - "$tmp/saved.json" <<'PY' && pass=$((pass + 1)) || fail=$((fail + 1))
import json, sys
s = json.load(open(sys.argv[1]))
v = {x["id"]: x for x in s["vehicles"]}
assert v[1]["s0_m"] == 14.5, v[1]["s0_m"]
assert v[1]["gamma"] == 0.5, v[1]["gamma"]
assert v[2]["speed_mps"] == 9, v[2]["speed_mps"]
PY
# the screenshot: a 1400 x 900 PNG with the light UI, the road's grey, and each vehicle's
# colour from render/palette (decoded here with zlib alone)
python3 - "$tmp/shot.png" "$(dirname "$0")" <<'PY' && pass=$((pass + 1)) || fail=$((fail + 1))
import sys
sys.path.insert(0, sys.argv[2])
from png_pixels import read_png
w, h, rows = read_png(sys.argv[1])
assert (w, h) == (1400, 900), (w, h)
colours = {}
for y in range(0, h, 2):
    r = rows[y]
    for x in range(0, w, 2):
        k = r[4 * x:4 * x + 3]
        colours[k] = colours.get(k, 0) + 1
assert len(colours) > 50, len(colours)
# not a blank or black frame: the light theme dominates
top = max(colours, key=colours.get)
assert sum(top) > 600, top
print("distinct colours:", len(colours))
# the canvas explains itself: its legend (top left of the Scene, below the toolbar) draws the
# wait colour (render/palette.h, Palette::wait) on white, and its scale bar (bottom left) is a dark bar
# of at least 40 px in the palette's text colour
def pixel(x, y):
    return tuple(rows[y][4 * x:4 * x + 3])
legend = [(x, y) for y in range(40, 200) for x in range(0, 200) if pixel(x, y) == (214, 96, 0)]
assert len(legend) > 20, len(legend)
def longest_dark_run(y):
    best = run = 0
    for x in range(0, 400):
        run = run + 1 if pixel(x, y) == (30, 30, 30) else 0
        best = max(best, run)
    return best
bar = max(longest_dark_run(y) for y in range(500, 660))
assert bar >= 40, bar
print("legend pixels:", len(legend), "scale bar:", bar, "px")
PY

# the Population panel opens an estimate gdch estimate wrote and draws its weights: the bars
# in the models' colours (render/palette, the first two: ac, nac) in the bottom area
gdch=$(dirname "$studio")/gdch
"$gdch" synth --format interaction --games 12 --seed 5 --models ac,nac --out "$tmp/synth" >/dev/null 2>&1
"$gdch" extract "$tmp/synth" --format interaction --out "$tmp/synth-games" >/dev/null 2>&1
"$gdch" estimate "$tmp/synth-games" --models ac,nac --bootstrap 20 --out "$tmp/est" >/dev/null 2>&1
printf 'estimate %s\nframes 3\nscreenshot %s\nquit\n' "$tmp/est" "$tmp/pop.png" >"$tmp/pop.script"
"$studio" "$root/scenarios/lt.json" --script "$tmp/pop.script" 2>"$tmp/pop.txt"
check "the estimate opens ($(head -c 200 "$tmp/pop.txt"))" test $? -eq 0
python3 - "$tmp/pop.png" "$(dirname "$0")" <<'PY' && pass=$((pass + 1)) || fail=$((fail + 1))
import sys
sys.path.insert(0, sys.argv[2])
from png_pixels import read_png
w, h, rows = read_png(sys.argv[1])
bottom = [tuple(rows[y][4 * x:4 * x + 3]) for y in range(int(0.72 * h), h) for x in range(0, w)]
ac, nac = bottom.count((0, 158, 115)), bottom.count((204, 121, 167))
assert ac > 200 and nac > 200, (ac, nac)
print("population bars:", ac, nac, "px")
PY
printf 'estimate %s\n' "$tmp/none" >"$tmp/no-est.script"
"$studio" "$root/scenarios/lt.json" --script "$tmp/no-est.script" 2>"$tmp/no-est.txt"
check "a missing estimate exits 1" test $? -eq 1
check "a missing estimate names the file" grep -q "no-est.script: line 1: .*none" "$tmp/no-est.txt"

# bad input: a broken script or scenario exits 2 before any window opens
printf 'select 1\nfly away\n' >"$tmp/bad.script"
"$studio" "$root/scenarios/lt.json" --script "$tmp/bad.script" 2>"$tmp/bad.txt"
check "bad script exits 2" test $? -eq 2
check "bad script message names the line" grep -q 'bad.script: line 2: unknown action "fly"' "$tmp/bad.txt"
"$studio" "$root/tests/data/bad/speed-negative.json" 2>"$tmp/bad2.txt"
check "bad scenario exits 2" test $? -eq 2
check "bad scenario message names the field" grep -q "speed-negative.json: /vehicles/1/speed_mps: expected a number in \[0, 60\], got -3" "$tmp/bad2.txt"
# a script action that fails exits 1 and says which line
printf 'select 7\n' >"$tmp/fails.script"
"$studio" "$root/scenarios/lt.json" --script "$tmp/fails.script" 2>"$tmp/fails.txt"
check "failing action exits 1" test $? -eq 1
check "failing action names the line" grep -q "fails.script: line 1: select: no vehicle with id 7" "$tmp/fails.txt"
# no edit is lost: a session killed with unsaved changes leaves a recovery file, and the
# next session offers it back
printf 'move 1 16.5\nframes 100000\n' >"$tmp/crash.script"
"$studio" "$root/scenarios/lt.json" --script "$tmp/crash.script" --autosave 0.2 2>/dev/null &
runner=$!
recovery=$XDG_CONFIG_HOME/gdch/recovery.json
for _ in $(seq 100); do [[ -s $recovery ]] && break; sleep 0.1; done
pkill -KILL -f "^$studio .*crash.script"
wait $runner 2>/dev/null
check "a recovery file is written while there are unsaved changes" test -s "$recovery"
check "the recovery file holds the edit" grep -q '"s0_m": 16.5' "$recovery"
printf 'recover\nsave %s\nquit\n' "$tmp/recovered.json" >"$tmp/recover.script"
"$studio" "$root/scenarios/pp.json" --script "$tmp/recover.script" --autosave 30 2>"$tmp/recover.txt"
check "recovering exits 0 ($(head -c 200 "$tmp/recover.txt"))" test $? -eq 0
check "the recovered scenario is the edited one" grep -q '"s0_m": 16.5' "$tmp/recovered.json"
check "a clean exit removes the recovery file" test ! -e "$recovery"
printf 'recover\n' >"$tmp/nothing.script"
"$studio" "$root/scenarios/lt.json" --script "$tmp/nothing.script" --autosave 30 2>"$tmp/nothing.txt"
check "recover without a recovery file fails" test $? -eq 1
check "and says so" grep -q "no recovery file was offered" "$tmp/nothing.txt"

# --screenshot alone takes the shot after the first frames and quits (a hung run fails here)
timeout 60 "$studio" "$root/scenarios/ic.json" --screenshot "$tmp/alone.png" 2>"$tmp/alone.txt"
check "--screenshot alone exits 0 (stderr: $(head -c 200 "$tmp/alone.txt"))" test $? -eq 0
check "--screenshot alone writes the PNG" test -s "$tmp/alone.png"

# level-3 reasoners: the Beliefs panel groups each belief by reasoning level (3, 2, 1)
python3 - "$root/scenarios/lt.json" "$tmp/lt3.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for v in s["vehicles"]:
    v["model"], v["options"] = "l1", {"level": 3}
json.dump(s, open(sys.argv[2], "w"))
PY
cat >"$tmp/levels.script" <<SCRIPT
solve
step 0
open Beliefs
frames 3
screenshot $tmp/levels.png
quit
SCRIPT
timeout 60 "$studio" "$tmp/lt3.json" --script "$tmp/levels.script" 2>"$tmp/levels.txt"
check "the Beliefs panel of level-3 reasoners draws (stderr: $(head -c 200 "$tmp/levels.txt"))" test $? -eq 0
check "and its screenshot is written" test -s "$tmp/levels.png"

finish "studio end to end"
