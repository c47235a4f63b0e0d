#!/usr/bin/env bash
# End-to-end checks of `ontoplan load / query / export` through the real executable.
set -uo pipefail
ontoplan=$1
here=$2
examples=$3
data="$here/../data"
source "$(dirname "$0")/check.sh"

db="$tmp/kb.db"
out=$("$ontoplan" load "$examples/site.ttl" --db "$db" 2>&1); rc=$?
check "load exit code" 0 "$rc"
check "load summary" "loaded 46 triples from 1 file (46 new); $db holds 46 triples at revision 1" "$out"

out=$("$ontoplan" query --db "$db" '(?c a ex:Circle) (?c ex:radius ?r) lessThan(?r, 2)')
expected='?c          ?r
----------  ---
ex:circle1  0.5
ex:circle2  1.8
2 rows'
check "query table" "$expected" "$out"

"$ontoplan" export --db "$db" > "$tmp/before.nt"
check "export has every triple" 46 "$(wc -l < "$tmp/before.nt")"
sorted=$(sort "$tmp/before.nt" | md5sum)
check "export is deterministic" "$("$ontoplan" export --db "$db" | md5sum)" "$(md5sum < "$tmp/before.nt")"

# A bad file: an error with position, a non-zero exit, and the store unchanged.
out=$("$ontoplan" load "$data/bad.nt" --db "$db" 2>&1); rc=$?
check "bad load exits non-zero" 1 "$rc"
check "bad load names file:line:column" "$data/bad.nt:3:54: expected '.' at the end of the triple" "$(printf '%s\n' "$out" | head -1)"
"$ontoplan" export --db "$db" > "$tmp/after.nt"
check "store unchanged after bad load" "$(md5sum < "$tmp/before.nt")" "$(md5sum < "$tmp/after.nt")"

out=$("$ontoplan" query --db "$db" '(?x zz:p ?y)' 2>&1); rc=$?
check "bad query exits non-zero" 1 "$rc"
check "bad query message" "pattern:1:5: unknown prefix 'zz:'" "$out"
out=$("$ontoplan" query --db "$db" --limit -2 '(?x ?p ?y)' 2>&1); rc=$?
check "negative row limit is refused, not wrapped around" \
  "1 ontoplan: --limit: not a number of rows (0 or more): -2 (see --help)" "$rc $out"

out=$("$ontoplan" export --db "$tmp/missing.db" 2>&1); rc=$?
check "missing database is an error" 1 "$rc"
[ -e "$tmp/missing.db" ] && { echo "FAIL: export created a database"; fails=$((fails + 1)); }

"$ontoplan" export --db "$db" --format ttl > "$tmp/out.ttl"
db2="$tmp/kb2.db"
"$ontoplan" load "$tmp/out.ttl" --db "$db2" > /dev/null
check "Turtle export reloads to the same N-Triples" "$(md5sum < "$tmp/before.nt" | cut -c1-8)" \
  "$("$ontoplan" export --db "$db2" | sed 's/_:r1d1_r1d1_/_:r1d1_/g' | md5sum | cut -c1-8)"

# SPARQL from the command line: the same question as the pattern above, in each format.
q='SELECT ?c ?r WHERE { ?c a ex:Circle ; ex:radius ?r FILTER(?r < 2) } ORDER BY ?c'
check "sparql table" "$expected" "$("$ontoplan" query --db "$db" "$q")"
check "sparql csv" "$(printf 'c,r\r\nhttp://ontoplan.org/example#circle1,0.5\r\nhttp://ontoplan.org/example#circle2,1.8\r')" \
  "$("$ontoplan" query --db "$db" "$q" --format csv)"
out=$("$ontoplan" query --db "$db" "$q" --format json)
check "sparql json names both rows" 2 "$(printf '%s\n' "$out" | grep -c '"c": { "type": "uri"')"
check "sparql ask" "yes" "$("$ontoplan" query --db "$db" 'ASK { ex:circle1 ex:radius 0.5 }')"
out=$("$ontoplan" query --db "$db" 'SELECT ?x WHERE { ?x ex:radius ?r FILTER(?r < ) }' 2>&1); rc=$?
check "bad sparql exits 1 with its position" "1 query:1:47: expected an expression, found ')'" "$rc $out"

# SPARQL Update: one transaction; a failing request changes nothing.
out=$("$ontoplan" update --db "$db" 'DELETE { ?c ex:radius ?r } INSERT { ?c ex:radius 9 } WHERE { ?c ex:radius ?r FILTER(?r < 1) }' 2>&1); rc=$?
check "update exit code" 0 "$rc"
check "update changed one radius" "ex:circle1  9" "$("$ontoplan" query --db "$db" 'SELECT ?c ?r WHERE { ?c ex:radius ?r FILTER(?r = 9) }' | sed -n 3p)"
"$ontoplan" export --db "$db" > "$tmp/before_bad.nt"
out=$("$ontoplan" update --db "$db" 'INSERT DATA { ex:n ex:p 1 } ; CLEAR GRAPH <http://nowhere/>' 2>&1); rc=$?
check "failing update exits 1" 1 "$rc"
check "failing update left the database as it was" "$(md5sum < "$tmp/before_bad.nt")" "$("$ontoplan" export --db "$db" | md5sum)"

out=$("$ontoplan" load --help); rc=$?
check "help works" 0 "$rc"

if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all cli checks passed"
