#!/usr/bin/env bash
# The include check passes on this tree and fails, naming the file and line, on copies of it
# with one forbidden include planted each: upward inside core, core -> render, render -> app,
# python -> app, render -> python, GLFW in render or python, nlohmann-json outside io, and an
# undeclared folder of core.
# Usage: include_check_test.sh SOURCE_DIR GRAPH
set -uo pipefail
src=$1
graph=$2
check="/usr/bin/python3 $src/scripts/check_includes.py"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if ! $check "$graph" --root "$src"; then
  echo "FAIL: the include check rejects this tree"
  fail=1
fi

# plant LINE into FILE of a fresh copy; expect exit 1 and a message naming FILE and MESSAGE
expect_rejected() {
  local file=$1 line=$2 message=$3
  rm -rf "$tmp/tree" && mkdir -p "$tmp/tree" && cp -r "$src/core" "$src/render" "$src/app" "$src/python" "$tmp/tree/"
  mkdir -p "$(dirname "$tmp/tree/$file")"
  echo "$line" >>"$tmp/tree/$file"
  local out rc
  out=$($check "$graph" --root "$tmp/tree" 2>/dev/null)
  rc=$?
  if [[ $rc -ne 1 ]]; then
    echo "FAIL: '$line' in $file: exit $rc, expected 1"
    fail=1
  elif ! grep -q "^$file:[0-9]*: .*$message" <<<"$out"; then
    echo "FAIL: '$line' in $file: expected '$file:LINE: ...$message', got:"
    echo "$out"
    fail=1
  fi
}

expect_rejected core/geom/path.h '#include "core/model/solve_play.h"' "module geom may not include core/model/solve_play.h"
expect_rejected core/scenario/world.cpp '#include "core/traj/trajectory.h"' "module scenario may not include"
expect_rejected core/data/recording.cpp '#include "core/io/scenario_json.h"' "module data may not include"
expect_rejected core/tree/game_tree.h '#include "render/scene.h"' "core/ may not include render/"
expect_rejected render/scene.cpp '#include "app/cli/arguments.h"' "render/ may not include app/"
expect_rejected render/scene.cpp '#include <GLFW/glfw3.h>' "render/ never touches GLFW"
expect_rejected core/model/solution.cpp '#include <nlohmann/json.hpp>' "nlohmann-json is used only in core/io/"
expect_rejected render/scene.cpp '#include <pugixml.hpp>' "pugixml is used only in core/data/ and core/io/"
expect_rejected core/geom/vec2.h '#include <imgui.h>' "core/ uses no OpenGL"
expect_rejected core/model/solution.cpp '#include "core/nowhere/x.h"' "not in a declared core module"
expect_rejected python/src/module.cpp '#include "app/cli/arguments.h"' "python/ may not include app/"
expect_rejected render/scene.cpp '#include "python/src/bindings.h"' "render/ may not include python/"
expect_rejected python/src/module.cpp '#include <GLFW/glfw3.h>' "python/ never touches GLFW"

# an undeclared folder of core
rm -rf "$tmp/tree" && mkdir -p "$tmp/tree" && cp -r "$src/core" "$src/render" "$src/app" "$src/python" "$tmp/tree/"
mkdir -p "$tmp/tree/core/extra" && echo '#pragma once' >"$tmp/tree/core/extra/x.h"
if $check "$graph" --root "$tmp/tree" >/dev/null 2>&1; then
  echo "FAIL: an undeclared folder core/extra passes"
  fail=1
fi

# a graph naming an undeclared module is bad usage
echo "geom: nowhere" >"$tmp/bad_graph.txt"
$check "$tmp/bad_graph.txt" --root "$src" >/dev/null 2>&1
[[ $? -eq 2 ]] || { echo "FAIL: a graph with an undeclared dependency is not refused with exit 2"; fail=1; }

exit $fail
