#!/usr/bin/env bash
# Draws the module graph from CMake's own view of the targets (cmake --graphviz) with
# Graphviz: docs/architecture/modules.dot and modules.svg. Usage: scripts/module_graph.sh
# Rerun after changing a module's dependencies in core/CMakeLists.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/architecture
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
# only gdch's own libraries and programs: no external libraries, tests or benchmarks
cat >"$tmp/CMakeGraphVizOptions.cmake" <<'OPTIONS'
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS ".*_tests;gdch_bench;gdch_scaling;.*fuzz.*")
OPTIONS
cmake -S . -B "$tmp/build" -DGDCH_BUILD_TESTS=OFF -DGDCH_BUILD_BENCHMARKS=OFF \
  --graphviz="$tmp/graph.dot" >/dev/null
cp "$tmp/CMakeGraphVizOptions.cmake" "$tmp/build/" 2>/dev/null || true
# cmake reads the options file from the build tree: generate again with it in place
cmake "$tmp/build" --graphviz="$tmp/graph.dot" >/dev/null
# read top to bottom: the programs first, the lowest module last
sed -e '/^subgraph clusterLegend {/,/^}/d' \
    -e 's/^digraph "\(.*\)" {/digraph "gdch" {\n  rankdir = "TB";\n  node [fontname = "DejaVu Sans", fontsize = 11];/' \
    -e 's/label = "gdch_\([a-z_]*\)"/label = "\1"/' "$tmp/graph.dot" >"$out/modules.dot"
dot -Tsvg "$out/modules.dot" -o "$out/modules.svg"
echo "wrote $out/modules.dot and $out/modules.svg" >&2
