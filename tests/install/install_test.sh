#!/usr/bin/env bash
# gdch as an installed package: `cmake --install` of the build tree into a scratch prefix puts
# the programs, libraries, headers, assets, scenarios, the CMake package and the Python
# package there; a project outside the tree finds it (find_package(gdch)), builds against
# gdch::core and gdch::render through the public API and gets the CLI's numbers and figure;
# the installed programs and the Python module run from the prefix.
# Usage: install_test.sh BUILD_DIR ROOT
set -u
build=$1
root=$2
source "$(dirname "$0")/../cli/test_lib.sh"
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >"$tmp/install.txt" 2>&1
check "cmake --install succeeds ($(tail -c 300 "$tmp/install.txt"))" test $? -eq 0
for f in bin/gdch bin/gdch-studio lib/libgdch_base.a lib/libgdch_io.a lib/libgdch_render.a \
  lib/cmake/gdch/gdchConfig.cmake lib/cmake/gdch/gdchConfigVersion.cmake lib/cmake/gdch/gdchTargets.cmake \
  include/gdch/core/tree/game_tree.h include/gdch/core/base/version.h include/gdch/render/scene.h \
  share/gdch/assets/fonts/DejaVuSans.ttf share/gdch/assets/fonts/DejaVuSans-LICENSE.txt \
  share/gdch/assets/palette.txt share/gdch/assets/layout-default.txt \
  share/gdch/scenarios/lt.json; do
  check "installed $f" test -s "$prefix/$f"
done
version=$(awk '/^project\(gdch VERSION/ {print $3}' "$root/CMakeLists.txt")
check "the installed gdch says its version ($version)" test "$("$prefix/bin/gdch" --version | head -1)" = "gdch $version"
# the installed programs use the installed assets, not the source tree's
check "the installed gdch reads the installed assets ($("$prefix/bin/gdch" --version | tail -1))" \
  test "$(env -u GDCH_ASSETS_DIR "$prefix/bin/gdch" --version | tail -1)" = "assets: $(cd "$prefix/share/gdch/assets" && pwd -P)"
check "and the build tree's the source tree's" test "$(env -u GDCH_ASSETS_DIR "$build/app/gdch" --version | tail -1)" = "assets: $root/assets"
check "the installed version header says it too" grep -q "GDCH_VERSION_STRING \"$version\"" "$prefix/include/gdch/core/base/version.h"

# an outside project, against the installed tree only
cmake -S "$root/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.txt" 2>&1
check "find_package(gdch) configures ($(tail -c 300 "$tmp/configure.txt"))" test $? -eq 0
cmake --build "$tmp/consumer" -j2 >"$tmp/build.txt" 2>&1
check "the consumer builds against gdch::core ($(grep -m1 -i error "$tmp/build.txt"))" test -x "$tmp/consumer/consumer"
out=$("$tmp/consumer/consumer" "$root/scenarios/lt.json" ac "$tmp/consumer.svg")
read -r got_version got_actions _ <<<"$(head -1 <<<"$out")"
cli_actions=$("$prefix/bin/gdch" tree "$root/scenarios/lt.json" | awk '/^total joint actions:/ {print $4}')
check "the consumer's tree is the CLI's ($got_actions joint actions, CLI $cli_actions)" test "$got_actions" = "$cli_actions"
check "the consumer reads the version header ($got_version)" test "$got_version" = "$version"
cli_ac=$("$prefix/bin/gdch" solve "$root/scenarios/lt.json" --model ac |
  awk '/t=0 / {root = 1; next} /t=[1-9]/ {root = 0} root && $2 == "ac" {for (i = 3; i <= NF; ++i) printf " %s", $i}')
first=$(head -1 <<<"$out")
check "the consumer's ac solution at the root is the CLI's ($first | CLI:$cli_ac)" test "${first#* ac:}" = "$cli_ac"
cli_sim=$("$prefix/bin/gdch" simulate "$root/scenarios/lt.json" --model ac | awk '/^success probability/ {print "success", $3, "crash", $6}' | tr -d ,)
check "the consumer's rollout is the CLI's ($(tail -1 <<<"$out") | CLI: $cli_sim)" test "$(tail -1 <<<"$out")" = "$cli_sim"
"$prefix/bin/gdch" render "$root/scenarios/lt.json" --model ac --out "$tmp/cli.svg" 2>/dev/null
check "the consumer's figure is the CLI's, byte for byte" cmp -s "$tmp/consumer.svg" "$tmp/cli.svg"
"$tmp/consumer/consumer" "$root/tests/data/bad/speed-negative.json" ac "$tmp/x.svg" 2>"$tmp/bad.txt"
check "a bad scenario reaches the consumer as an InputError" test $? -eq 2
check "with its file and location" grep -q "speed-negative.json: /vehicles/1/speed_mps" "$tmp/bad.txt"
# docs/api.md shows the consumer as it is compiled here
python3 - "$root/docs/api.md" "$root/tests/install/consumer/main.cpp" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: docs/api.md does not show tests/install/consumer/main.cpp as it is"; }
import sys
doc, code = open(sys.argv[1]).read(), open(sys.argv[2]).read()
sys.exit(0 if code.strip() in doc else 1)
PY
# the Python package under the prefix, imported with PYTHONPATH alone (no build tree)
if [[ -d "$build/python/gdch" ]]; then
  pkg="$prefix/lib/python3/dist-packages"
  check "the Python package is installed in $pkg/gdch" test -f "$pkg/gdch/__init__.py" -a -f "$pkg/gdch/_gdch.pyi"
  py_out=$(cd "$tmp" && env -u GDCH_ASSETS_DIR PYTHONPATH="$pkg" /usr/bin/python3 -c "
import gdch, os
t = gdch.tree(gdch.load('$root/scenarios/lt.json'))
print(gdch.__version__, gdch.__file__.startswith('$pkg'), os.path.realpath(gdch.assets_dir()) == os.path.realpath('$prefix/share/gdch/assets'), sum(t.edge_count(k) for k in range(t.levels)))
" 2>&1)
  check "and imports from there, with the installed assets ($py_out)" test "$py_out" = "$version True True $cli_actions"
fi
check "the installed gdch renders a figure" "$prefix/bin/gdch" render "$root/scenarios/lt.json" --out "$tmp/f.png"
finish "install"
