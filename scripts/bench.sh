#!/usr/bin/env bash
# Builds Release and runs the benchmarks: a table on stdout, the numbers in bench.json.
# Usage: scripts/bench.sh [--benchmark_filter=REGEX] [other Google Benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh build
build/bench/gdch_bench --benchmark_out=bench.json --benchmark_out_format=json "$@"
echo "wrote bench.json" >&2
