#!/usr/bin/env bash
# Side by side: ontoplan's reasoner and Apache Jena's forward RETE engine (the Debian package
# libapache-jena-java, driven by JenaClosure.java) on the same rules and the same data files.
# For each data set it prints derived triples, materialisation time of both, the time ratio, and
# whether the two closures are the same graph (compare_closures.py). Not run by CI.
# Usage: bench/jena/compare.sh [BUILD_DIR]
#   BUILD_DIR defaults to build/default; LUBM10=1 adds LUBM(10) (Jena needs ~5 min, 5 GB);
#   JENA_HEAP sets the JVM heap (default 6g). LUBM comes from ../shared/benchmarks/lubm if present.
#   On the small data sets both engines run REPS times (default 3), alternating, and the best
#   time of each is compared: single runs here vary by up to +-40% with the machine's load.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build/default}
ontoplan=$build/cli/ontoplan
bench=$build/bench/reasoner_bench
work=${WORK:-/tmp/ontoplan-jena}
lubm=${LUBM_DIR:-$root/../shared/benchmarks/lubm}
heap=${JENA_HEAP:-6g}
reps=${REPS:-3}  # runs of each engine on the small data sets (Jena under 10 s); the best counts
[ -x "$ontoplan" ] && [ -x "$bench" ] || { echo "build first: cmake --build $build" >&2; exit 1; }

if [ ! -f /usr/share/java/jena-core.jar ] || ! command -v javac > /dev/null; then
  if [ "$(id -u)" = 0 ]; then
    apt-get install -y --no-install-recommends libapache-jena-java default-jdk-headless
  else
    echo "needs libapache-jena-java and a JDK (apt-get install libapache-jena-java default-jdk-headless)" >&2
    exit 1
  fi
fi
source "$here/jena_classpath.sh"
javac -nowarn -cp "$cp" -d "$work/classes" "$here/JenaClosure.java"

# Peak memory of each process (load included), when GNU time is there.
measure=()
[ -x /usr/bin/time ] && measure=(/usr/bin/time -f %M -o)
peak() {  # file written by GNU time -> MiB
  if [ -s "$1" ]; then echo "$(( $(tail -1 "$1") / 1024 ))MiB"; else echo "-"; fi
}
printf '%-18s %9s %9s %9s %8s %8s %8s %8s  %s\n' "data set" "derived" "ontoplan" "jena" "ratio" \
  "jena der" "our mem" "jena mem" "closures"
min() { python3 -c "print(min(float(x) for x in '$*'.split()))"; }
run_case() {  # reps name rules data...: the best time of `reps` alternating runs of each
  local reps=$1 name=$2 rules=$3
  shift 3
  local args=() f
  for f in "$@"; do args+=(--data "$f"); done
  python3 "$here/flatten_rules.py" "$rules" > "$work/$name.rules"
  local ours="" jena="" derived jderived rep t
  for rep in $(seq "$reps"); do
    rm -f "$work/$name.ours.mem" "$work/$name.jena.mem"
    ${measure[@]+"${measure[@]}" "$work/$name.ours.mem"} \
      "$ontoplan" reason --rules "$rules" "${args[@]}" -o "$work/$name.ours.nt" 2> "$work/$name.ours.log"
    t=$(sed -n 's/.* \([0-9]*\) derived triples in \([0-9.e+-]*\) s.*/\2/p' "$work/$name.ours.log")
    ours="$ours $t"
    derived=$(sed -n 's/.* \([0-9]*\) derived triples in .*/\1/p' "$work/$name.ours.log")
    ${measure[@]+"${measure[@]}" "$work/$name.jena.mem"} \
      java -Xmx"$heap" -cp "$cp" JenaClosure "$work/$name.rules" "$work/$name.jena.nt" "$@" \
      2> "$work/$name.jena.err" > "$work/$name.jena.log"
    t=$(sed -n 's/^jena: .* \([0-9]*\) derived in \([0-9.]*\) s.*/\2/p' "$work/$name.jena.log")
    jena="$jena $t"
    jderived=$(sed -n 's/^jena: .* \([0-9]*\) derived in .*/\1/p' "$work/$name.jena.log")
  done
  ours=$(min $ours)
  jena=$(min $jena)
  local verdict
  verdict=$(python3 "$here/compare_closures.py" "$work/$name.ours.nt" "$work/$name.jena.nt" | head -1)
  printf '%-18s %9s %8.3fs %8.3fs %7.0fx %8s %8s %8s  %s\n' "$name" "$derived" "$ours" "$jena" \
    "$(python3 -c "print($jena / max($ours, 1e-9))")" "$jderived" "$(peak "$work/$name.ours.mem")" \
    "$(peak "$work/$name.jena.mem")" "$verdict"
}

"$bench" --write-mission 30 300 "$work/mission30.nt"
"$bench" --write-mission 100 2000 "$work/mission100.nt"
"$bench" --write-rdfs 100000 "$work/rdfs100k.nt"
"$bench" --write-rdfs 1000000 "$work/rdfs1m.nt"
run_case "$reps" mission-30x300 "$root/rules/auv/mission.rules" "$work/mission30.nt"
run_case 1 mission-100x2000 "$root/rules/auv/mission.rules" "$work/mission100.nt"
run_case "$reps" rdfs-100k "$root/rules/std/rdfs.rules" "$work/rdfs100k.nt"
run_case 1 rdfs-1M "$root/rules/std/rdfs.rules" "$work/rdfs1m.nt"
if [ -f "$lubm/lubm1.nt.gz" ]; then
  gunzip -c "$lubm/lubm1.nt.gz" > "$work/lubm1.nt"
  run_case "$reps" lubm1 "$lubm/owl2rl-lubm.rules" "$work/lubm1.nt" "$lubm/univ-bench.nt"
  if [ "${LUBM10:-0}" = 1 ]; then
    xz -dc "$lubm/lubm10.nt.xz" > "$work/lubm10.nt"
    run_case 1 lubm10 "$lubm/owl2rl-lubm.rules" "$work/lubm10.nt" "$lubm/univ-bench.nt"
  fi
else
  echo "(LUBM skipped: $lubm not found)"
fi
