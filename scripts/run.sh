#!/usr/bin/env bash
# The main job. Builds ontoplan if needed, then runs the end-to-end demo of what exists:
# load a seabed site into a SQLite knowledge base, query it, reason over it, export it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
cmake --preset default > /dev/null
cmake --build --preset default --target ontoplan > /dev/null
ontoplan=build/default/cli/ontoplan
mkdir -p out
db=out/site.db
rm -f "$db" "$db-wal" "$db-shm"

echo "== load data/examples/site.ttl into $db"
"$ontoplan" load data/examples/site.ttl --db "$db"
echo
echo "== circles with a radius under 2 m"
"$ontoplan" query --db "$db" '(?c a ex:Circle) (?c ex:radius ?r) lessThan(?r, 2)'
echo
echo "== connections between waypoints"
"$ontoplan" query --db "$db" '(?a ex:connected ?b) (?a a ex:Waypoint)'
echo
echo "== what RDFS entailment adds (rules/std/rdfs.rules)"
"$ontoplan" reason --rules rules/std/rdfs.rules --data data/examples/site.ttl --derived-only
echo
echo "== export as Turtle to out/site.ttl (sorted, deterministic)"
"$ontoplan" export --db "$db" --format ttl -o out/site.ttl
head -n 12 out/site.ttl
echo "..."
echo "(open $db with sqlite3 and SELECT * FROM triples_text to browse it)"
