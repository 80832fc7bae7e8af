#!/usr/bin/env bash
# Installs every Debian package gdch needs to build, test, fuzz and benchmark.
# Does nothing when all are present; runs `apt-get update` only when something is missing.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake make pkg-config git
  clang libclang-rt-14-dev
  # libraries
  libeigen3-dev nlohmann-json3-dev doctest-dev libstb-dev
  libimgui-dev libglfw3-dev
  libgl-dev libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0
  libbenchmark-dev
  # CommonRoad XML (core/data/commonroad_format.cpp)
  libpugixml-dev
  # headless GUI tests and figure sequences
  xvfb xauth xdotool ffmpeg
  # xml checks of SVG output in tests
  libxml2-utils python3 parallel
  # the module graph in docs/architecture/ (scripts/module_graph.sh)
  graphviz
  # the Python module, its tests and examples (against Debian's /usr/bin/python3)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-matplotlib
  python3-dask python3-distributed
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "deps: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q >&2
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
