#!/usr/bin/env bash
# gdch synth, extract and match end to end, and their bad inputs (exit codes and messages).
set -u
gdch=$1
root=$2
source "$(dirname "$0")/test_lib.sh"

for verb in extract match synth; do expect 0 "^usage: gdch $verb" "$gdch" $verb --help; done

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
# the same games from a folder of json files (no index.csv)
mkdir -p "$tmp/loose" && cp "$tmp/ngsim-games/games/"*.json "$tmp/loose/"
expect 0 "processed 12 of 12 games, 0 failed" "$gdch" match "$tmp/loose" --models nac

# bad input: exit 2 and a message naming what is wrong
expect 2 "--format ind\|interaction\|ngsim is required" "$gdch" extract "$tmp/ind" --out "$tmp/x"
expect 2 '--format: expected ind, interaction or ngsim, got "csv"' "$gdch" extract "$tmp/ind" --format csv --out "$tmp/x"
expect 2 "no such file or folder" "$gdch" extract "$tmp/none" --format ind --out "$tmp/x"
expect 2 "no interaction recording here" "$gdch" extract "$tmp/ind" --format interaction --out "$tmp/x"
expect 2 "the decision period must divide the horizon, got 4 and 6" "$gdch" extract "$tmp/ind" --format ind --dt-p 4 --out "$tmp/x"
expect 2 '--models: unknown model "lk9"' "$gdch" match "$tmp/ind-games" --models lk9
expect 2 '--counting: expected game or vehicle, got "half"' "$gdch" match "$tmp/ind-games" --counting half
expect 2 "--games: expected a whole number" "$gdch" synth --format ind --games -3 --out "$tmp/x"
expect 2 '--kinds: expected lt, rt or lt,rt, got "uturn"' "$gdch" synth --format ind --kinds uturn --out "$tmp/x"
expect 2 "not a naturalistic game: no observed block" "$gdch" match "$root/scenarios/lt.json"
printf 'track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n1,1,100,car,1.0,2.0,oops,0,0,4.5,1.8\n' >"$tmp/vehicle_tracks_009.csv"
expect 2 "vehicle_tracks_009.csv: line 2, column 7 \(vx\): expected a number, found 'oops'" \
  "$gdch" extract "$tmp/vehicle_tracks_009.csv" --format interaction --out "$tmp/x"
expect 2 "missing column 'frameRate'" "$gdch" extract "$root/tests/data/datasets/bad/ind-no-framerate/01_tracks.csv" --format ind --out "$tmp/x"

finish "data verbs"
