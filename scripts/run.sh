#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the main job on the default scenario
# (or the one given): with a display, the studio opens on it; without one, it says so and
# runs the command-line pipeline instead: validate the scenario, print its game tree's size
# and its solutions, and render its figures headless (PNG through off-screen OpenGL, and
# SVG) into out/.
# Usage: scripts/run.sh [SCENARIO.json] [--headless]
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=scenarios/lt.json
headless=0
for a in "$@"; do
  case $a in
    --headless) headless=1 ;;
    -h | --help)
      sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    -*) echo "scripts/run.sh: unknown option $a (options: --headless)" >&2; exit 2 ;;
    *) scenario=$a ;;
  esac
done
if [[ ! -f $scenario ]]; then
  echo "scripts/run.sh: $scenario: no such scenario file" >&2
  exit 2
fi
scripts/deps.sh
scripts/build.sh build
if [[ $headless == 0 && -n ${DISPLAY:-}${WAYLAND_DISPLAY:-} ]]; then
  echo "gdch: opening the studio on $scenario" >&2
  exec build/app/gdch-studio "$scenario"
fi
[[ $headless == 1 ]] || echo "gdch: no display (DISPLAY is not set), so no studio; the command-line pipeline on $scenario instead, figures into out/" >&2
build/app/gdch validate "$scenario"
build/app/gdch tree "$scenario"
build/app/gdch solve "$scenario"
mkdir -p out
name=$(basename "$scenario" .json)
build/app/gdch render "$scenario" --out "out/$name.png"
build/app/gdch render "$scenario" --out "out/$name.svg"
