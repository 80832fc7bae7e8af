#!/usr/bin/env bash
# Configures and builds gdch. Usage: scripts/build.sh [BUILD_DIR] [CMAKE_ARGS...]
# Default: build/ in Release.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
shift || true
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$dir" -j"$(nproc)"
