#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through ctest.
# Usage: scripts/test.sh            (Release build in build/)
#        GDCH_SANITIZE=1 scripts/test.sh   (AddressSanitizer + UBSan build in build-asan/)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
if [[ "${GDCH_SANITIZE:-0}" == "1" ]]; then
  scripts/build.sh build-asan -DGDCH_SANITIZE=ON -DGDCH_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  dir=build-asan
else
  scripts/build.sh build
  dir=build
fi
# no display: GUI tests run under xvfb-run themselves
unset DISPLAY
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" "$@"
