#!/usr/bin/env bash
# ontoplan's SPARQL engine beside Jena ARQ (in-memory model) on LUBM's 14 queries over the
# materialised LUBM(10) closure (~1.9M triples: data, ontology and what owl2rl-lubm.rules
# derive), both reading the same N-Triples file, each query the best of REPS runs (default 3).
# Prints each query's counts and times and the ratio ontoplan / Jena. Not run by CI.
# Usage: bench/jena/sparql_compare.sh [BUILD_DIR]   (LUBM from ../shared/benchmarks/lubm)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build/default}
lubm=${LUBM_DIR:-$root/../shared/benchmarks/lubm}
work=${WORK:-/tmp/ontoplan-jena}
reps=${REPS:-3}
heap=${JENA_HEAP:-8g}
[ -f "$work/lubm10.nt" ] || xz -dc "$lubm/lubm10.nt.xz" > "$work/lubm10.nt"
if [ ! -f "$work/lubm10-closure.nt" ]; then
  "$build/cli/ontoplan" reason --rules "$lubm/owl2rl-lubm.rules" --data "$lubm/univ-bench.nt" \
    --data "$work/lubm10.nt" -o "$work/lubm10-closure.nt"
fi
source "$here/jena_classpath.sh"
javac -nowarn -cp "$cp" -d "$work/classes" "$here/ArqQueries.java"
"$build/bench/sparql_bench" "$work/lubm10-closure.nt" "$lubm/lubm-queries.rq" "$reps" > "$work/ours.txt"
java -Xmx"$heap" -cp "$cp" ArqQueries "$work/lubm10-closure.nt" "$lubm/lubm-queries.rq" "$reps" \
  2> /dev/null > "$work/jena.txt"
head -1 "$work/ours.txt"
head -1 "$work/jena.txt"
python3 - "$work/ours.txt" "$work/jena.txt" << 'PY'
import math, sys
def read(p):
    rows = {}
    for line in open(p):
        parts = line.rstrip("\n").split("\t")
        if len(parts) == 3:
            rows[parts[0]] = (int(parts[1]), float(parts[2].split()[0]))
    return rows
ours, jena = read(sys.argv[1]), read(sys.argv[2])
print("%-4s %9s %9s %11s %11s %7s" % ("q", "ours", "jena", "ours ms", "jena ms", "ratio"))
logs = []
for q in ours:
    a, b = ours[q], jena.get(q, (None, float("nan")))
    r = a[1] / b[1] if b[1] > 0 else float("nan")
    logs.append(math.log(max(r, 1e-9)))
    print("%-4s %9d %9s %11.3f %11.3f %7.2f %s" % (q, a[0], b[0], a[1], b[1], r, "" if a[0] == b[0] else "COUNTS DIFFER"))
print("geometric mean of ontoplan / Jena time: %.2f" % math.exp(sum(logs) / len(logs)))
print("total: ontoplan %.1f ms, Jena %.1f ms" % (sum(v[1] for v in ours.values()), sum(v[1] for v in jena.values())))
PY
