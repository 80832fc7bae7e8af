#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS
# (default 60) on its seed corpus. A crash is saved under build-fuzz/crashes/; copy it into
# tests/data/fuzz-regressions/ so the regular suite replays it.
# Usage: scripts/fuzz.sh [SECONDS]   run for SECONDS (default 60)
#        scripts/fuzz.sh --ci        the seed corpus plus 20000 mutations with a fixed seed
#                                    (deterministic: what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ "${1:-}" == "--ci" ]]; then
  limit=(-runs=20000 -seed=1)
else
  limit=(-max_total_time="${1:-60}")
fi
scripts/deps.sh
CXX=clang++ CC=clang cmake -S . -B build-fuzz -DGDCH_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target scenario_fuzz
mkdir -p build-fuzz/corpus/scenario build-fuzz/crashes
cp -n tests/data/good/*.json tests/data/bad/*.json scenarios/*.json build-fuzz/corpus/scenario/ 2>/dev/null || true
cp -n tests/data/fuzz-regressions/* build-fuzz/corpus/scenario/ 2>/dev/null || true
# -rss_limit_mb bounds memory; -timeout flags inputs that take over 10 s (a hang)
build-fuzz/tests/fuzz/scenario_fuzz build-fuzz/corpus/scenario "${limit[@]}" -timeout=10 \
  -rss_limit_mb=4096 -max_len=65536 -artifact_prefix=build-fuzz/crashes/ -print_final_stats=1
