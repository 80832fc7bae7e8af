#!/usr/bin/env bash
# gdch synth, extract and match end to end, and their bad inputs (exit codes and messages).
set -u
gdch=$1
root=$2
source "$(dirname "$0")/test_lib.sh"

for verb in extract match synth estimate; do expect 0 "^usage: gdch $verb" "$gdch" $verb --help; done

# synth -> extract -> match on every format
for format in ind interaction ngsim; do
  expect 0 "12 games, 24 tracks written" "$gdch" synth --format $format --games 12 --seed 5 --models ac,nac --out "$tmp/$format"
  check "$format ground truth has 12 games" test "$(($(wc -l <"$tmp/$format/ground_truth.csv") - 1))" -eq 12
  check "$format truth scenarios written" test -f "$tmp/$format/truth/game_0011.json"
  expect 0 "12 games from 1 recording" "$gdch" extract "$tmp/$format" --format $format --out "$tmp/$format-games"
  check "$format index lists 12 games" test "$(($(wc -l <"$tmp/$format-games/index.csv") - 1))" -eq 12
  # every extracted game is a valid scenario
  game=$(ls "$tmp/$format-games/games/" | head -1)
  expect 0 "ok \(2 vehicles" "$gdch" validate "$tmp/$format-games/games/$game"
done
# the same seed gives the same recording, byte for byte
"$gdch" synth --format ind --games 12 --seed 5 --models ac,nac --out "$tmp/again" 2>/dev/null
check "synth is deterministic" cmp -s "$tmp/ind/01_tracks.csv" "$tmp/again/01_tracks.csv"

expect 0 "\| ac \|" "$gdch" match "$tmp/ind-games" --models ac,nac,qlk --out "$tmp/match"
for f in match.csv match.json match.md games.csv; do check "match wrote $f" test -s "$tmp/match/$f"; done
check "match.csv has 6 rows" test "$(($(wc -l <"$tmp/match/match.csv") - 1))" -eq 6
# the same games on one and two threads: identical files
"$gdch" match "$tmp/ind-games" --models ac,nac,qlk --threads 1 --out "$tmp/match1" >/dev/null 2>&1
for f in match.csv match.json match.md games.csv; do check "match $f equal for 1 and 2 threads" cmp -s "$tmp/match/$f" "$tmp/match1/$f"; done
# extraction is deterministic too
"$gdch" extract "$tmp/ind" --format ind --out "$tmp/ind-games-again" >/dev/null 2>&1
check "extract is deterministic" diff -r -q "$tmp/ind-games" "$tmp/ind-games-again"
# straight from a recording, and with the authors' counting
expect 0 "processed 12 of 12 games, 0 failed \(vehicle counting\)" "$gdch" match "$tmp/interaction" --format interaction --models ac --counting vehicle
# progress into a file: the first line and the last, not a line per game
"$gdch" match "$tmp/ind-games" --models ac 2>"$tmp/progress.txt" >/dev/null
check "progress into a file prints at most a line every 5 s ($(grep -c '^match: ' "$tmp/progress.txt") lines for 12 games)" test "$(grep -c '^match: ' "$tmp/progress.txt")" -le 2
check "the last progress line says done" grep -q '^match: 100% (12/12)' "$tmp/progress.txt"
# counting each decision, and the ambiguity rules
expect 0 "processed 12 of 12 games, 0 failed \(decision counting\)" "$gdch" match "$tmp/ind-games" --models ac --counting decision
expect 0 "ambiguous: [0-9.]+ % of games, [0-9.]+ % of levels \(drop rule\)" "$gdch" match "$tmp/ind-games" --models ac --ambiguous drop --out "$tmp/match-drop"
check "match.json records the ambiguity rule" grep -q '"ambiguity": "drop"' "$tmp/match-drop/match.json"
expect 2 '--ambiguous: expected lenient, strict or drop, got "loose"' "$gdch" match "$tmp/ind-games" --ambiguous loose
# one game per turner (every synthetic turner meets one car)
expect 0 "one game per turner: 12 of 12 games kept" "$gdch" match "$tmp/ind-games" --models ac --one-game-per-vehicle
# --models all: every registered model
expect 0 "processed 12 of 12 games, 0 failed" "$gdch" match "$tmp/ind-games" --models all
# the same games from a folder of json files (no index.csv)
mkdir -p "$tmp/loose" && cp "$tmp/ngsim-games/games/"*.json "$tmp/loose/"
expect 0 "processed 12 of 12 games, 0 failed" "$gdch" match "$tmp/loose" --models nac

# the datasets' published folder layouts, searched recursively (small synthetic recordings,
# no dataset rows): INTERACTION's recorded_trackfiles/<location>/, inD's data/, NGSIM's
# per-location files; the same file name at two locations gives distinct game ids
"$gdch" synth --format interaction --games 3 --seed 7 --models ac --out "$tmp/syn-i" 2>/dev/null
"$gdch" synth --format interaction --games 4 --seed 8 --models nac --out "$tmp/syn-i2" 2>/dev/null
layout="$tmp/INTERACTION-Dataset/recorded_trackfiles"
mkdir -p "$layout/DR_USA_Intersection_EP0" "$layout/DR_USA_Intersection_MA" "$layout/.TestScenarioForScripts" "$tmp/INTERACTION-Dataset/maps"
cp "$tmp/syn-i/vehicle_tracks_000.csv" "$layout/DR_USA_Intersection_EP0/"
cp "$tmp/syn-i2/vehicle_tracks_000.csv" "$layout/DR_USA_Intersection_MA/"
cp "$tmp/syn-i2/vehicle_tracks_000.csv" "$layout/.TestScenarioForScripts/vehicle_tracks_999.csv"
echo "not a track file" >"$tmp/INTERACTION-Dataset/maps/DR_USA_Intersection_EP0.osm"
expect 0 "7 games from 2 recording\(s\)" "$gdch" extract "$tmp/INTERACTION-Dataset" --format interaction --out "$tmp/layout-i"
check "interaction index: both locations, one column" test "$(cut -d, -f4 "$tmp/layout-i/index.csv" | sort -u | tr '\n' ' ')" = "DR_USA_Intersection_EP0 DR_USA_Intersection_MA location "
check "interaction game ids are unique across locations" test "$(tail -n +2 "$tmp/layout-i/index.csv" | cut -d, -f1 | sort -u | wc -l)" -eq 7
check "interaction game files carry the location" test -f "$tmp/layout-i/games/DR_USA_Intersection_MA_vehicle_tracks_000_$(awk -F, '$4 == "DR_USA_Intersection_MA" {print $6 "_T" $7 "_O" $8; exit}' "$tmp/layout-i/index.csv").json"
expect 0 "4 games from 1 recording\(s\)" "$gdch" extract "$tmp/INTERACTION-Dataset" --format interaction --locations DR_USA_Intersection_MA --out "$tmp/layout-i-ma"
expect 2 'no recording of location "Nowhere" \(locations found: DR_USA_Intersection_EP0, DR_USA_Intersection_MA\)' "$gdch" extract "$tmp/INTERACTION-Dataset" --format interaction --locations Nowhere --out "$tmp/layout-none/x"
check "a refused --locations leaves no output folder" test ! -e "$tmp/layout-none"
# the same games on one and two threads
"$gdch" extract "$tmp/INTERACTION-Dataset" --format interaction --threads 1 --out "$tmp/layout-i-t1" 2>/dev/null
check "extract --threads 1 writes what two threads write" diff -r -q "$tmp/layout-i" "$tmp/layout-i-t1"
expect 2 '--threads: expected a whole number in \[1, 1024\], got "0"' "$gdch" extract "$tmp/INTERACTION-Dataset" --format interaction --threads 0 --out "$tmp/x"
# skipped.csv: every candidate pair that is not a game, with its reason
check "skipped.csv header" test "$(head -1 "$tmp/layout-i/skipped.csv")" = "dataset,location,recording,kind,turner_track,other_track,reason,detail"
pairs=$("$gdch" extract "$tmp/INTERACTION-Dataset" --format interaction --out "$tmp/layout-i-again" 2>&1 | grep -oE "[0-9]+ of [0-9]+ candidate pairs skipped")
check "skipped.csv holds every skipped pair ($pairs)" test "$(($(wc -l <"$tmp/layout-i/skipped.csv") - 1))" -eq "$(cut -d' ' -f1 <<<"$pairs")"
check "candidate pairs = games + skipped" test "$(cut -d' ' -f3 <<<"$pairs")" -eq $((7 + $(cut -d' ' -f1 <<<"$pairs")))
check "skipped.csv reasons are known names" test -z "$(tail -n +2 "$tmp/layout-i/skipped.csv" | cut -d, -f7 | grep -vxE 'path_not_built|not_oncoming|not_merged_into|no_time_overlap|no_conflict|passed_conflict|never_within_approach|not_instantiable|not_observed')"
# inD: data/XX_tracks.csv with its meta files, the location from the recording meta file
mkdir -p "$tmp/inD-dataset/data"
for k in 1 2; do
  "$gdch" synth --format ind --games 3 --seed $((10 + k)) --models ac --out "$tmp/syn-d$k" 2>/dev/null
  for f in tracks tracksMeta recordingMeta; do
    sed -e "s/^01,/0$k,/" "$tmp/syn-d$k/01_$f.csv" >"$tmp/inD-dataset/data/0${k}_$f.csv"
  done
  # the location: recordingId,locationId,... of the one row
  sed -i -e "2s/^0$k,0,/0$k,$((k + 2)),/" "$tmp/inD-dataset/data/0${k}_recordingMeta.csv"
done
expect 0 "6 games from 2 recording\(s\)" "$gdch" extract "$tmp/inD-dataset" --format ind --out "$tmp/layout-d"
check "inD locations from the recording meta files" test "$(tail -n +2 "$tmp/layout-d/index.csv" | cut -d, -f4 | sort -u | tr '\n' ' ')" = "3 4 "
expect 0 "3 games from 1 recording\(s\)" "$gdch" extract "$tmp/inD-dataset" --format ind --locations 4 --out "$tmp/layout-d4"
# NGSIM: a file per location
mkdir -p "$tmp/NGSIM/Lankershim" "$tmp/NGSIM/Peachtree/data"
"$gdch" synth --format ngsim --games 3 --seed 21 --models ac --out "$tmp/syn-n1" 2>/dev/null
"$gdch" synth --format ngsim --games 2 --seed 22 --models ac --out "$tmp/syn-n2" 2>/dev/null
cp "$tmp/syn-n1/trajectories-synthetic.csv" "$tmp/NGSIM/Lankershim/trajectories-0830am-0845am.csv"
cp "$tmp/syn-n2/trajectories-synthetic.csv" "$tmp/NGSIM/Peachtree/data/trajectories-0400pm-0415pm.csv"
cp "$tmp/syn-n1/ground_truth.csv" "$tmp/NGSIM/Lankershim/"  # a csv without Vehicle_ID: not a recording
expect 0 "5 games from 2 recording\(s\)" "$gdch" extract "$tmp/NGSIM" --format ngsim --out "$tmp/layout-n"
check "NGSIM locations are the folders under the root" test "$(tail -n +2 "$tmp/layout-n/index.csv" | cut -d, -f4 | sort -u | tr '\n' ' ')" = "Lankershim Peachtree/data "
check "NGSIM ids flatten the nested location" test -n "$(ls "$tmp/layout-n/games/" | grep '^Peachtree-data_trajectories-0400pm-0415pm_')"
# what the readers skip is reported by class; a class in another case is read
printf 'track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n1,1,100,Car,1.0,2.0,3,4,0.9,4.5,1.8\n1,2,200,Car,1.3,2.4,3,4,0.9,4.5,1.8\n2,1,100,pedestrian/bicycle,5.0,2.0,1,0,0,1,1\n2,2,200,pedestrian/bicycle,5.1,2.0,1,0,0,1,1\n' >"$tmp/vehicle_tracks_010.csv"
expect 0 "skipped 2 rows of agent_type 'pedestrian/bicycle' \(known: car, truck, bus, motorcycle\)" "$gdch" extract "$tmp/vehicle_tracks_010.csv" --format interaction --out "$tmp/classes"

# Ctrl-C during the extraction keeps the recordings finished, with their index and skipped pairs
for k in $(seq 1 40); do mkdir -p "$tmp/many/loc$k"; cp "$tmp/syn-i2/vehicle_tracks_000.csv" "$tmp/many/loc$k/"; done
"$gdch" extract "$tmp/many" --format interaction --threads 1 --out "$tmp/many-games" 2>"$tmp/many.err" &
pid=$!
for _ in $(seq 600); do grep -q "^extract: " "$tmp/many.err" 2>/dev/null && break; sleep 0.05; done
kill -INT $pid
wait $pid
rc=$?
games=$(($(wc -l <"$tmp/many-games/index.csv" 2>/dev/null || echo 1) - 1))
check "interrupted extract exits 1 ($rc) and says so" test $rc -eq 1 -a -n "$(grep '^interrupted: ' "$tmp/many.err")"
check "interrupted extract keeps the finished recordings' games ($games of 160)" test $games -gt 0 -a $games -lt 160
check "interrupted extract wrote skipped.csv" test -s "$tmp/many-games/skipped.csv"
check "every game in the index was written" test "$(ls "$tmp/many-games/games" | wc -l)" -eq $games
# an extracted game (paths, no lanes) exports with its paths as lanes, valid against the schemas
game=$(ls "$tmp"/many-games/games/*.json | head -1)
expect 0 "and its road $tmp/game.xodr" "$gdch" export "$game" --format xosc --out "$tmp/game.xosc"
xmllint --noout --schema "$(cd "$root" && pwd)/tests/data/schemas/opendrive-1.6/opendrive_16_core.xsd" "$tmp/game.xodr" 2>/dev/null && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: an extracted game's road does not validate"; }
expect 0 "wrote $tmp/game.xml" "$gdch" export "$game" --format commonroad --out "$tmp/game.xml"
xmllint --noout --schema "$root/tests/data/schemas/commonroad-2020a.xsd" "$tmp/game.xml" 2>/dev/null && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: an extracted game's CommonRoad export does not validate"; }

# CommonRoad recordings (the two shipped scenarios): read, extracted, every pair with its reason
expect 0 "0 games from 2 recording\(s\) written to $tmp/cr .* 14 of 14 candidate pairs skipped \(skipped.csv\): 14 not_merged_into" \
  "$gdch" extract "$root/tests/data/commonroad" --format commonroad --out "$tmp/cr"
check "skipped.csv lists the 14 pairs" test "$(($(wc -l <"$tmp/cr/skipped.csv") - 1))" -eq 14
printf '<commonRoad commonRoadVersion="2020a" timeStepSize="0.1">\n<dynamicObstacle id="1"><type>car</type>\n</commonRoad>\n' >"$tmp/broken.xml"
expect 2 "broken.xml: line 3: malformed XML" "$gdch" extract "$tmp/broken.xml" --format commonroad --out "$tmp/x"

# CommonRoad import: a recorded intersection around a point; an export imported again plays
lanker="$root/tests/data/commonroad/USA_Lanker-1_1_T-1.xml"
expect 0 "wrote $tmp/lanker.json \(91 lanes, 3 vehicles; left out: 0 not vehicles, 0 without a state at the time, 21 too far" \
  "$gdch" import "$lanker" --format commonroad --near 0,0 --radius-m 7 --out "$tmp/lanker.json"
expect 0 "ok \(3 vehicles, 3 paths" "$gdch" validate "$tmp/lanker.json"
expect 2 "lanker.json exists; pass --force" "$gdch" import "$lanker" --format commonroad --near 0,0 --radius-m 7 --out "$tmp/lanker.json"
expect 2 "24 vehicles chosen; gdch plays at most 8" "$gdch" import "$lanker" --format commonroad --out "$tmp/all.json"
expect 2 "gdch import: --near and --radius-m go together" "$gdch" import "$lanker" --format commonroad --near 0,0 --out "$tmp/x.json"
expect 2 "gdch import: --vehicles: expected whole ids >= 1" "$gdch" import "$lanker" --format commonroad --vehicles 1.5 --out "$tmp/x.json"
expect 2 "gdch import: --format: expected commonroad, got \"xosc\"" "$gdch" import "$lanker" --format xosc --out "$tmp/x.json"
expect 2 "broken.xml: line 3: malformed XML" "$gdch" import "$tmp/broken.xml" --format commonroad --out "$tmp/x.json"
check "a refused import writes nothing" test ! -e "$tmp/x.json"
expect 0 "wrote $tmp/lt.cr.xml" "$gdch" export "$root/scenarios/lt.json" --format commonroad --out "$tmp/lt.cr.xml"
expect 0 "wrote $tmp/lt.back.json \(20 lanes, 2 vehicles" "$gdch" import "$tmp/lt.cr.xml" --format commonroad --out "$tmp/lt.back.json"
expect 0 "outcomes" "$gdch" simulate "$tmp/lt.back.json"
# synthetic traffic as CommonRoad (a file per game, valid 2020a): extraction finds every game
# again, with its tracks, its start (the file's step 0 is games.csv's from_s) and maneuvers
# (a lower-case letter is a maneuver extraction calls ambiguous)
expect 0 "6 games, 12 tracks written to $tmp/syn-cr" "$gdch" synth --format commonroad --games 6 --seed 3 --out "$tmp/syn-cr"
for f in "$tmp"/syn-cr/*.xml; do
  xmllint --noout --schema "$root/tests/data/schemas/commonroad-2020a.xsd" "$f" 2>/dev/null && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: $f does not validate against CommonRoad 2020a"; }
done
expect 0 "6 games from 6 recording\(s\)" "$gdch" extract "$tmp/syn-cr" --format commonroad --out "$tmp/syn-cr-x"
found=$(awk -F, 'FNR == 1 { file++; next }
  file == 1 { from[$1] = $3 }
  file == 2 { truth[$1] = $2 "," $3 "," $4 "," $5 "," $8 "," $11 }
  file == 3 { split($5, id, "_"); g = id[3] - 1; if (truth[g] == $6 "," $7 "," $8 "," ($9 + from[g]) "," toupper($11) "," toupper($12)) n++ }
  END { print n + 0 }' "$tmp/syn-cr/games.csv" "$tmp/syn-cr/ground_truth.csv" "$tmp/syn-cr-x/index.csv")
check "every synthetic game found again in CommonRoad, as played (found $found of 6)" test "$found" -eq 6

# estimate: a known population of drivers, the files, the figure, the match files beside
printf 'model,gamma,weight\nac,-0.5,2\nimpatient:patience=1,0,1\nnac,0.5,1\n' >"$tmp/population.csv"
expect 0 "40 games, 80 tracks written" "$gdch" synth --format interaction --games 40 --seed 3 --population "$tmp/population.csv" --out "$tmp/pop"
check "the ground truth names the population's drivers" grep -q "impatient:patience=1" "$tmp/pop/ground_truth.csv"
"$gdch" extract "$tmp/pop" --format interaction --out "$tmp/pop-games" >/dev/null 2>&1
expect 0 "\| impatient:patience=1 \|" "$gdch" estimate "$tmp/pop-games" --models ac,nac,impatient,l1 --bootstrap 50 --out "$tmp/est"
for f in estimate.json weights.csv model_weights.csv cells.csv posterior.csv fits.csv weights.svg weights.png match.csv match.json match.md games.csv; do
  check "estimate wrote $f" test -s "$tmp/est/$f"
done
check "weights.csv is tidy" grep -q "^role,group,label,cells,weight,ci_low,ci_high$" "$tmp/est/weights.csv"
check "a bare impatient is one model per patience" grep -q "impatient:patience=2" "$tmp/est/model_weights.csv"
check "fits.csv compares the mixture with each model alone" test "$(($(wc -l <"$tmp/est/fits.csv") - 1))" -eq 6
python3 - "$tmp/est/model_weights.csv" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: model weights sum to 1"; }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert abs(sum(float(r["weight"]) for r in rows) - 1) < 1e-9, rows
PY
# the match files beside the estimate are gdch match's own
"$gdch" match "$tmp/pop-games" --models ac,nac,impatient:patience=1,impatient:patience=2,l1 --out "$tmp/est-match" >/dev/null 2>&1
for f in match.csv match.json games.csv; do check "estimate's $f equals match's" cmp -s "$tmp/est/$f" "$tmp/est-match/$f"; done
# the figure again from estimate.json, byte for byte
"$gdch" render --view population --estimate "$tmp/est/estimate.json" --out "$tmp/pop.svg" >/dev/null 2>&1
check "render --view population draws estimate's figure" cmp -s "$tmp/pop.svg" "$tmp/est/weights.svg"
# the same seed, the same estimate; roles apart
"$gdch" estimate "$tmp/pop-games" --models ac,nac,impatient,l1 --bootstrap 50 --threads 1 --out "$tmp/est1" >/dev/null 2>&1
check "estimate is deterministic across thread counts" cmp -s "$tmp/est/estimate.json" "$tmp/est1/estimate.json"
expect 0 "## turner \(40 vehicles\)" "$gdch" estimate "$tmp/pop-games" --models ac,nac --roles separate --tremble 0.05 --bootstrap 0 --out "$tmp/est2"
check "a given tremble is recorded" grep -q '"tremble_fitted": false' "$tmp/est2/estimate.json"
expect 2 "--out DIR is required" "$gdch" estimate "$tmp/pop-games"
expect 2 '--roles: expected shared or separate, got "both"' "$gdch" estimate "$tmp/pop-games" --roles both --out "$tmp/x"
expect 2 '--tremble: expected fit or a probability in \[0, 1\), got "1.5"' "$gdch" estimate "$tmp/pop-games" --tremble 1.5 --out "$tmp/x"
expect 2 "--bootstrap: expected a whole number" "$gdch" estimate "$tmp/pop-games" --bootstrap 2.5 --out "$tmp/x"
expect 2 '--models: unknown model "lk9"' "$gdch" estimate "$tmp/pop-games" --models lk9 --out "$tmp/x"
expect 2 "not a naturalistic game: no observed block" "$gdch" estimate "$root/scenarios/lt.json" --out "$tmp/x"
printf 'model,gamma,weight\nac,3,1\n' >"$tmp/bad-pop.csv"
expect 2 "bad-pop.csv: line 2, column 2 \(gamma\): expected a type in \[-1, 1\]" "$gdch" synth --format ind --population "$tmp/bad-pop.csv" --out "$tmp/x"
printf 'model,gamma,weight\nlk9,0,1\n' >"$tmp/bad-pop.csv"
expect 2 "bad-pop.csv: line 2, column 1 \(model\).*unknown model" "$gdch" synth --format ind --population "$tmp/bad-pop.csv" --out "$tmp/x"
expect 2 "--population and --models exclude each other" "$gdch" synth --format ind --population "$tmp/population.csv" --models ac --out "$tmp/x"
printf '{"format": "gdch-estimate"}\n' >"$tmp/bad-est.json"
expect 2 "bad-est.json: .*missing" "$gdch" render --view population --estimate "$tmp/bad-est.json" --out "$tmp/x.svg"

# bad input: exit 2 and a message naming what is wrong
expect 2 "--format ind\|interaction\|ngsim\|commonroad is required" "$gdch" extract "$tmp/ind" --out "$tmp/x"
expect 2 '--format: expected ind, interaction, ngsim or commonroad, got "csv"' "$gdch" extract "$tmp/ind" --format csv --out "$tmp/x"
expect 2 "no such file or folder" "$gdch" extract "$tmp/none" --format ind --out "$tmp/x"
expect 2 "no interaction recording here or in its subfolders" "$gdch" extract "$tmp/ind" --format interaction --out "$tmp/x"
expect 2 "the decision period must divide the horizon, got 4 and 6" "$gdch" extract "$tmp/ind" --format ind --dt-p 4 --out "$tmp/x"
expect 2 "the games would have 30 decision levels; at most 12 are supported" "$gdch" extract "$tmp/ind" --format ind --dt-p 2 --dt-h 60 --out "$tmp/x"
expect 2 '--models: unknown model "lk9"' "$gdch" match "$tmp/ind-games" --models lk9
expect 2 '--counting: expected game, vehicle or decision, got "half"' "$gdch" match "$tmp/ind-games" --counting half
expect 2 "--games: expected a whole number" "$gdch" synth --format ind --games -3 --out "$tmp/x"
expect 2 '--kinds: expected lt, rt or lt,rt, got "uturn"' "$gdch" synth --format ind --kinds uturn --out "$tmp/x"
expect 2 "not a naturalistic game: no observed block" "$gdch" match "$root/scenarios/lt.json"
printf 'track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n1,1,100,car,1.0,2.0,oops,0,0,4.5,1.8\n' >"$tmp/vehicle_tracks_009.csv"
expect 2 "vehicle_tracks_009.csv: line 2, column 7 \(vx\): expected a number, found 'oops'" \
  "$gdch" extract "$tmp/vehicle_tracks_009.csv" --format interaction --out "$tmp/x"
expect 2 "missing column 'frameRate'" "$gdch" extract "$root/tests/data/datasets/bad/ind-no-framerate/01_tracks.csv" --format ind --out "$tmp/x"

finish "data verbs"
