#!/usr/bin/env bash
# Installs ontoplan into a temporary prefix, then builds examples/embed against it twice (the
# CMake package, and the pkg-config files alone) and runs both; the installed binary must find
# its data under the prefix. Usage: embed_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$1; source=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "install"; exit 1; }
for f in bin/ontoplan lib/cmake/ontoplan/ontoplanConfig.cmake lib/libontoplan_kb.a \
         include/ontoplan/planner/planner.hpp share/ontoplan/rules/auv/mission.rules \
         share/ontoplan/pddl/domains/auv_inspection.map share/ontoplan/sim/scenarios/pillars1.toml \
         lib/pkgconfig/ontoplan-sim.pc; do
  [ -e "$tmp/prefix/$f" ] || fail "not installed: $f"
done

# The installed binary finds the installed data, not the source tree.
version=$(env -u ONTOPLAN_DATA "$tmp/prefix/bin/ontoplan" --version)
grep -qx "data: $tmp/prefix/share/ontoplan" <<<"$version" || fail "installed data folder: $version"

# The example through find_package(ontoplan CONFIG).
cmake -S "$source/examples/embed" -B "$tmp/embed" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configure the example"; }
cmake --build "$tmp/embed" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "build the example"; }
out=$("$tmp/embed/embed" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "the example exited $rc: $out"
grep -q "^validator: valid$" <<<"$out" || fail "no valid plan: $out"
grep -q "observe_pillar" <<<"$out" || fail "the plan does not observe the pillar: $out"

# The same program through pkg-config only.
export PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig"
flags=$(pkg-config --cflags --libs ontoplan-knowledge ontoplan-planner ontoplan-compiler) || fail "pkg-config"
c++ -O1 -o "$tmp/embed-pc" "$source/examples/embed/main.cpp" \
  -DONTOPLAN_DATA="\"$tmp/prefix/share/ontoplan\"" $flags 2> "$tmp/pc.log" || { cat "$tmp/pc.log"; fail "build with pkg-config"; }
[ -x "$tmp/embed-pc" ] && { "$tmp/embed-pc" | grep -q "^validator: valid$" || fail "the pkg-config build gave no valid plan"; }

[ "$fails" -eq 0 ] && echo "embed: installed, built twice and ran" || echo "$fails check(s) failed"
exit $((fails > 0))
