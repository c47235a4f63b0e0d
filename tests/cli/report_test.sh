#!/usr/bin/env bash
# The mission report of a short mission with failures: written, rendered to PNG by rsvg-convert
# at the size the SVG declares, and read back by the report test (no label overlaps, round
# ticks, everything on the page). Usage: report_test.sh ONTOPLAN SIM_TESTS
set -uo pipefail
ontoplan=$1; simtests=$2
site=$(realpath "$(dirname "$0")/../data/sim/tiny_site.toml")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# The mission tests' site (tests/data/sim/tiny_site.toml) under its own name, with failures.
sed '0,/^name = .*/s//name = "tiny with failures"/' "$site" > tiny.toml
printf '[faults]\naction_failure_rate = 0.3\n' >> tiny.toml
"$ontoplan" mission -q tiny.toml --seed 2 --plan-nodes 20000 --svg report.svg > out.txt 2>&1
rc=$?
[ "$rc" -le 2 ] || fail "mission exited $rc: $(cat out.txt)"
[ -s report.svg ] || { fail "no report written"; exit 1; }
grep -q "Mission 'tiny with failures', seed 2, with pillar knowledge" report.svg || fail "no title"

ONTOPLAN_REPORT_SVG="$tmp/report.svg" "$simtests" --gtest_filter='SvgReport.AGivenReportIsReadable' \
  > gtest.txt 2>&1 || { cat gtest.txt; fail "the report does not read back cleanly"; }
grep -q "SKIPPED" gtest.txt && fail "the report test skipped the file"

if command -v rsvg-convert > /dev/null; then
  rsvg-convert -o report.png report.svg 2> render.txt || fail "rsvg-convert: $(cat render.txt)"
  size=$(python3 -c "import struct;d=open('report.png','rb').read(24);print(*struct.unpack('>II',d[16:24]))")
  want=$(sed -n 's/^<svg [^>]*width="\([0-9.]*\)" height="\([0-9.]*\)".*/\1 \2/p' report.svg |
         awk '{printf "%d %d", $1 + 0.5, $2 + 0.5}')
  [ "$size" = "$want" ] || fail "PNG is $size, the SVG says $want"
else
  echo "rsvg-convert not installed: the PNG rendering is not checked"
fi
[ "$fails" -eq 0 ] && echo "report: written, rendered and read back" || echo "$fails check(s) failed"
exit $((fails > 0))
