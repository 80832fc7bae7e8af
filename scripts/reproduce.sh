#!/usr/bin/env bash
# Reruns the paper's evidence and writes it, beside the paper's numbers, to docs/results/:
#   1. the critical-scenario study (IC, MBI, PP: every initial state x type combination x
#      model), each solution played uniformly and as its model's selected choice, QLk's
#      precision varied on MBI and PP, and Fig. 4;
#   2. synthetic drivers of every model matched by every model (the confusion matrix);
#   3. Table 1 on a synthetic AC/NAC population under every counting mode and ambiguity rule;
#   4. the population estimated on synthetic drivers of a known mixture (gdch estimate);
#   5. with --data, Table 1 and the estimated population on a folder of recordings.
# Every number in the generated tables comes from these runs (scripts/paper_tables.py); the
# paper's own are in docs/paper-numbers.json. Deterministic: every run is seeded.
#
# usage: scripts/reproduce.sh [--small] [--out DIR] [--threads N] [--data DIR --format F]
#   --small        a few states and games (what CI runs; the numbers mean nothing)
#   --out DIR      where to write (default docs/results)
#   --threads N    worker threads (default: all cores)
#   --data DIR     also Table 1 on these recordings (never committed when their terms forbid)
#   --format F     the recordings' format: interaction, ind or ngsim
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
gdch=${GDCH:-$root/build/app/gdch}
python=/usr/bin/python3
out=$root/docs/results
small=0
threads=$(nproc)
data=""
format=""

# the header above as help: on stdout with exit 0 for --help, on stderr with exit 2 after a mistake
usage() {
  if [[ $1 -eq 0 ]]; then
    sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'
  else
    sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' >&2
  fi
  exit "$1"
}
while [[ $# -gt 0 ]]; do
  case $1 in
    --small) small=1 ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    --threads) threads=${2:?--threads needs a number}; shift ;;
    --data) data=${2:?--data needs a folder}; shift ;;
    --format) format=${2:?--format needs interaction, ind or ngsim}; shift ;;
    --help|-h) usage 0 ;;
    *) echo "reproduce.sh: unknown argument $1" >&2; usage 2 ;;
  esac
  shift
done
[[ -x $gdch ]] || { echo "reproduce.sh: $gdch is not built; run scripts/build.sh first" >&2; exit 2; }
if [[ -n $data && -z $format ]]; then echo "reproduce.sh: --data needs --format interaction|ind|ngsim" >&2; exit 2; fi
if [[ -n $data && ! -d $data ]]; then echo "reproduce.sh: --data $data: not a folder" >&2; exit 2; fi

# the models the paper compares, and the drivers of the confusion matrix (QLk also at a
# sharp precision: at lambda = 1 its distribution is nearly uniform)
drivers=(ac nac maxmax maxmin l1 spne sspe mspe qlk qlk:lambda=20 robust)
matchers=ac,nac,maxmax,maxmin,l1,spne,sspe,mspe,qlk,qlk:lambda=0.5,qlk:lambda=20,robust
if [[ $small -eq 1 ]]; then
  sweep_args=(--speeds 10:10:1 --models l1,robust)
  qlk_args=(--speeds 10:10:1)
  driver_games=6
  population_games=10
  estimate_games=10
  estimate_args=(--models ac,nac,impatient --bootstrap 20)
  drivers=(ac qlk:lambda=20)
else
  sweep_args=(--models l1,sspe,mspe,qlk,robust)
  qlk_args=()
  driver_games=150
  population_games=300
  estimate_games=1000
  estimate_args=(--models all)
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
# what this run writes is written afresh (results of recordings stay unless --data is given)
rm -rf "$out/critical" "$out/critical-selected" "$out/critical-qlk" "$out/confusion" "$out/table1-synthetic" \
  "$out/population-synthetic"
[[ -n $data ]] && rm -rf "$out/table1-data" "$out/population-data"
start=$SECONDS
step() { echo "== [$(( SECONDS - start )) s] $*" >&2; }

# a match run keeps its table (match.csv, match.json, match.md); games.csv stays in $work
match_into() {
  local games=$1 dest=$2
  shift 2
  "$gdch" match "$games" --threads "$threads" --out "$work/match" "$@" >/dev/null
  mkdir -p "$dest"
  cp "$work/match/match.csv" "$work/match/match.json" "$work/match/match.md" "$dest/"
}

# Table 1 of a games folder under every counting mode and ambiguity rule, into DEST/COUNTING-RULE
table1_modes() {
  local games=$1 dest=$2 counting rule
  for counting in game vehicle decision; do
    for rule in lenient strict drop; do
      step "  --counting $counting --ambiguous $rule"
      match_into "$games" "$dest/$counting-$rule" --models "$matchers" --counting "$counting" --ambiguous "$rule"
    done
  done
}

step "critical scenarios: gdch sweep ${sweep_args[*]}"
"$gdch" sweep "$root/scenarios/ic.json" "$root/scenarios/mbi.json" "$root/scenarios/pp.json" \
  --threads "$threads" --out "$out/critical" "${sweep_args[@]}"
step "critical scenarios, each model's selected choice: --play selected"
"$gdch" sweep "$root/scenarios/ic.json" "$root/scenarios/mbi.json" "$root/scenarios/pp.json" \
  --threads "$threads" --out "$out/critical-selected" --play selected "${sweep_args[@]}"
step "QLk's precision on MBI and PP: lambda 0.5 and 20 (lambda 1 is the study's qlk)"
"$gdch" sweep "$root/scenarios/mbi.json" "$root/scenarios/pp.json" --threads "$threads" --out "$out/critical-qlk" \
  --models qlk:lambda=0.5,qlk:lambda=20 "${qlk_args[@]}"
"$gdch" render --view sweep --summary "$out/critical/summary.csv" --out "$out/fig4.png" >&2
"$gdch" render --view sweep --summary "$out/critical/summary.csv" --out "$out/fig4.svg" >&2

step "synthetic drivers of every model, matched by every model (${driver_games} games each)"
for m in "${drivers[@]}"; do
  step "  drivers: $m"
  folder=${m//[:=]/-}  # qlk:lambda=20 -> qlk-lambda-20
  "$gdch" synth --format interaction --games "$driver_games" --seed 1 --models "$m" --out "$work/synth-$folder" >/dev/null
  "$gdch" extract "$work/synth-$folder" --format interaction --threads "$threads" --out "$work/games-$folder" >/dev/null
  for rule in strict lenient; do
    match_into "$work/games-$folder" "$out/confusion/$rule/$folder" --models "$matchers" --ambiguous "$rule"
    echo "$m" >"$out/confusion/$rule/$folder/driver.txt"
  done
done

step "Table 1 on a synthetic AC/NAC population (${population_games} games)"
"$gdch" synth --format interaction --games "$population_games" --seed 2 --models ac,nac --out "$work/synth-acnac" >/dev/null
"$gdch" extract "$work/synth-acnac" --format interaction --threads "$threads" --out "$work/games-acnac" >/dev/null
table1_modes "$work/games-acnac" "$out/table1-synthetic"

# an estimate keeps its summary files and figure (its posterior and match files stay in $work)
estimate_into() {
  local games=$1 dest=$2
  "$gdch" estimate "$games" --threads "$threads" --out "$work/estimate" "${estimate_args[@]}" >/dev/null
  mkdir -p "$dest"
  cp "$work/estimate/"{estimate.json,weights.csv,model_weights.csv,fits.csv,weights.svg,weights.png} "$dest/"
}

step "the population estimated: ${estimate_games} games of drivers drawn from a known mixture"
mkdir -p "$out/population-synthetic"
cat >"$out/population-synthetic/population.csv" <<'CSV'
model,gamma,weight
ac,-0.5,0.25
nac,0,0.2
l1,0.5,0.2
impatient:patience=1,0,0.2
sspe,0.5,0.15
CSV
"$gdch" synth --format interaction --games "$estimate_games" --seed 3 --population "$out/population-synthetic/population.csv" \
  --out "$work/synth-population" >/dev/null
"$gdch" extract "$work/synth-population" --format interaction --threads "$threads" --out "$work/games-population" >/dev/null
estimate_into "$work/games-population" "$out/population-synthetic"

if [[ -n $data ]]; then
  step "Table 1 on $data ($format)"
  "$gdch" extract "$data" --format "$format" --threads "$threads" --out "$work/games-data" >/dev/null
  table1_modes "$work/games-data" "$out/table1-data"
  step "  --one-game-per-vehicle"
  match_into "$work/games-data" "$out/table1-data/game-lenient-one-per-vehicle" --models "$matchers" --one-game-per-vehicle
  step "the population estimated on $data"
  estimate_into "$work/games-data" "$out/population-data"
fi

step "tables and verdicts"
"$python" "$root/scripts/paper_tables.py" "$out" --paper "$root/docs/paper-numbers.json"
step "done: $out"
