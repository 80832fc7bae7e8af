#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS
# (default 60) on its seed corpus: the scenario loader, the inD, INTERACTION, NGSIM and
# CommonRoad readers, the CommonRoad import and the estimate.json reader. A crash is saved under build-fuzz/crashes/TARGET-*; copy it into
# tests/data/fuzz-regressions/ (scenario) or tests/data/fuzz-regressions/FORMAT/ so the
# regular suite replays it.
# Usage: scripts/fuzz.sh [SECONDS]   run each target for SECONDS (default 60)
#        scripts/fuzz.sh --ci        the seed corpus plus a fixed number of mutations with a
#                                    fixed seed (deterministic: what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ "${1:-}" == "--ci" ]]; then
  scenario_limit=(-runs=20000 -seed=1)
  data_limit=(-runs=50000 -seed=1)
else
  scenario_limit=(-max_total_time="${1:-60}")
  data_limit=(-max_total_time="${1:-60}")
fi
scripts/deps.sh
CXX=clang++ CC=clang cmake -S . -B build-fuzz -DGDCH_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target scenario_fuzz ind_fuzz interaction_fuzz ngsim_fuzz commonroad_fuzz \
  commonroad_import_fuzz estimate_fuzz
mkdir -p build-fuzz/corpus/scenario build-fuzz/crashes
cp -n tests/data/good/*.json tests/data/bad/*.json scenarios/*.json build-fuzz/corpus/scenario/ 2>/dev/null || true
cp -n tests/data/fuzz-regressions/*.json build-fuzz/corpus/scenario/ 2>/dev/null || true
# -rss_limit_mb bounds memory; -timeout flags inputs that take over 10 s (a hang)
common=(-timeout=10 -rss_limit_mb=4096 -print_final_stats=1)
build-fuzz/tests/fuzz/scenario_fuzz build-fuzz/corpus/scenario "${scenario_limit[@]}" "${common[@]}" -max_len=65536 \
  -dict=tests/fuzz/scenario.dict -artifact_prefix=build-fuzz/crashes/scenario-
# dataset readers: seeds are the fixtures and the bad-recording corpus of each format (its
# files share names, so each is copied under its case's name)
for format in ind interaction ngsim commonroad; do
  corpus=build-fuzz/corpus/$format
  mkdir -p "$corpus"
  case $format in
    ind) cp -n tests/data/datasets/ind/*_tracks.csv "$corpus/" ;;
    interaction) cp -n tests/data/datasets/interaction/*.csv "$corpus/" ;;
    ngsim) cp -n tests/data/datasets/ngsim/*.csv "$corpus/" ;;
    commonroad) cp -n tests/fuzz/commonroad-seed.xml "$corpus/" ;;
  esac
  cp -n tests/data/fuzz-regressions/$format/* "$corpus/" 2>/dev/null || true
  case $format in ind) prefix=d ;; interaction) prefix=i ;; ngsim) prefix=n ;; commonroad) prefix=c ;; esac
  for case_dir in tests/data/bad-recordings/$prefix-*/; do
    name=$(basename "$case_dir")
    for f in "$case_dir"*tracks*.csv "$case_dir"trajectories*.csv; do
      [[ -f "$f" && "$f" != *Meta.csv ]] && cp -n "$f" "$corpus/bad-$name.csv"
    done
    [[ -f "${case_dir}scenario.xml" ]] && cp -n "${case_dir}scenario.xml" "$corpus/bad-$name.xml"
  done
  build-fuzz/tests/fuzz/${format}_fuzz "$corpus" "${data_limit[@]}" "${common[@]}" -max_len=16384 \
    -dict=tests/fuzz/$format.dict -artifact_prefix=build-fuzz/crashes/$format-
done
# the CommonRoad import: seeded with the reader's corpus and the hand-written import fixture
corpus=build-fuzz/corpus/commonroad_import
mkdir -p "$corpus"
cp -n build-fuzz/corpus/commonroad/* tests/fuzz/commonroad-import-seed.xml "$corpus/"
cp -n tests/data/fuzz-regressions/commonroad_import/* "$corpus/" 2>/dev/null || true
build-fuzz/tests/fuzz/commonroad_import_fuzz "$corpus" "${data_limit[@]}" "${common[@]}" -max_len=16384 \
  -dict=tests/fuzz/commonroad.dict -artifact_prefix=build-fuzz/crashes/commonroad_import-
# the estimate.json reader: seeded with a small estimate of two roles (tests/fuzz/estimate-seed.json)
corpus=build-fuzz/corpus/estimate
mkdir -p "$corpus"
cp -n tests/fuzz/estimate-seed.json "$corpus/"
cp -n tests/data/fuzz-regressions/estimate/* "$corpus/" 2>/dev/null || true
build-fuzz/tests/fuzz/estimate_fuzz "$corpus" "${scenario_limit[@]}" "${common[@]}" -max_len=65536 \
  -dict=tests/fuzz/scenario.dict -artifact_prefix=build-fuzz/crashes/estimate-
