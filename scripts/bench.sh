#!/usr/bin/env bash
# Builds Release and runs the benchmarks: a table on stdout, the numbers in bench.json; then
# the Python module against C++ on one solve loop (bench/python_solve.py).
# Usage: scripts/bench.sh [--benchmark_filter=REGEX] [other Google Benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh build
build/bench/gdch_bench --benchmark_out=bench.json --benchmark_out_format=json "$@"
echo "wrote bench.json" >&2
# the Python module against C++ on the same solve loop (when the module is built)
if [[ -d build/python/gdch ]]; then
  PYTHONPATH=build/python /usr/bin/python3 bench/python_solve.py build/bench/gdch_bench
fi
