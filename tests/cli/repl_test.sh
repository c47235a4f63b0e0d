#!/usr/bin/env bash
# `ontoplan repl` driven by scripts on stdin: a golden session, persistence, and garbage input.
set -uo pipefail
ontoplan=$1
here=$2
rules=$3
source "$(dirname "$0")/check.sh"

cd "$tmp"
cp "$rules/std/rdfs.rules" rdfs.rules

# 1. A whole session: commands, queries, explanations and every kind of error, against a golden
#    transcript (stdout and stderr interleaved in order).
out=$("$ontoplan" repl < "$here/repl_session.in" 2>&1); rc=$?
out=$(printf '%s\n' "$out" | sed -E 's/^(memory|last reasoning)( +).*/\1\2.../')  # timing varies
check "session transcript" "$(cat "$here/repl_session.expected")" "$out"
check "a script with failed commands exits 1" 1 "$rc"
check "export wrote the closure" 2 "$(wc -l < closure.nt)"

# 2. Changes persist in the database, derived triples included, and come back next time.
printf 'prefix ex: <http://ex.org/>\nadd ex:A rdfs:subClassOf ex:B .\nadd ex:x a ex:A\n' |
  "$ontoplan" repl --db kb.db --rules rdfs.rules > /dev/null; rc=$?
check "persisting session exits 0" 0 "$rc"
out=$(printf 'SELECT ?c WHERE { ex:x a ?c } ORDER BY ?c\n' | "$ontoplan" repl --db kb.db 2>&1)
check "reopened database has the derived triple" '?c
----
ex:A
ex:B
2 rows' "$out"

# 3. Nothing typed can crash it: random bytes, unbalanced brackets, huge lines.
head -c 20000 /dev/urandom | tr '\000' 'x' > garbage.txt
for s in '((((' ')))' 'SELECT' 'SELECT ?x WHERE {' 'add' 'why' '"unterminated' '<http://x' \
         'query (?x ?y)' 'load /nonexistent.ttl' 'export /nonexistent/dir/x.nt'; do
  printf '%s\n' "$s" >> garbage.txt
done
head -c 300000 /dev/zero | tr '\000' '(' >> garbage.txt
"$ontoplan" repl < garbage.txt > /dev/null 2>&1; rc=$?
check "garbage input ends with status 1, not a crash" 1 "$rc"

finish
