#!/usr/bin/env bash
# gdch as an installed package: `cmake --install` of the build tree into a scratch prefix puts
# the programs, libraries, headers, assets, scenarios and the CMake package there; a project
# outside the tree finds it (find_package(gdch)), builds against gdch::core and gets the
# CLI's numbers; the installed programs run from the prefix.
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
out=$("$tmp/consumer/consumer" "$root/scenarios/lt.json" ac)
read -r got_version got_actions _ <<<"$out"
cli_actions=$("$prefix/bin/gdch" tree "$root/scenarios/lt.json" | awk '/^total joint actions:/ {print $4}')
check "the consumer's tree is the CLI's ($got_actions joint actions, CLI $cli_actions)" test "$got_actions" = "$cli_actions"
check "the consumer reads the version header ($got_version)" test "$got_version" = "$version"
cli_ac=$("$prefix/bin/gdch" solve "$root/scenarios/lt.json" --model ac |
  awk '/t=0 / {root = 1; next} /t=[1-9]/ {root = 0} root && $2 == "ac" {for (i = 3; i <= NF; ++i) printf " %s", $i}')
check "the consumer's ac solution at the root is the CLI's ($out | CLI:$cli_ac)" test "${out#* ac:}" = "$cli_ac"
"$tmp/consumer/consumer" "$root/tests/data/bad/speed-negative.json" ac 2>"$tmp/bad.txt"
check "a bad scenario reaches the consumer as an InputError" test $? -eq 2
check "with its location" grep -q "/vehicles/1/speed_mps" "$tmp/bad.txt"
check "the installed gdch renders a figure" "$prefix/bin/gdch" render "$root/scenarios/lt.json" --out "$tmp/f.png"
finish "install"
