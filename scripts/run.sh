#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the main job on the default scenario.
# The main job is the command-line pipeline: validate the default scenario, print its game
# tree's size and its solutions, and render its figures headless (PNG through off-screen
# OpenGL, and SVG) into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh build
scenario=${1:-scenarios/lt.json}
echo "gdch: the command-line pipeline on $scenario (the studio: build/app/gdch-studio $scenario)" >&2
build/app/gdch validate "$scenario"
build/app/gdch tree "$scenario"
build/app/gdch solve "$scenario"
mkdir -p out
name=$(basename "$scenario" .json)
build/app/gdch render "$scenario" --out "out/$name.png"
build/app/gdch render "$scenario" --out "out/$name.svg"
