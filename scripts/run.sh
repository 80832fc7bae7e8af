#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the main job on the default scenario.
# Until the studio exists (issue 7) the main job is the command-line pipeline: validate the
# default scenario, build its game tree and print the tree's size.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh build
scenario=${1:-scenarios/lt.json}
echo "gdch: the studio is not built yet; running the command-line pipeline on $scenario" >&2
build/app/gdch validate "$scenario"
build/app/gdch tree "$scenario"
