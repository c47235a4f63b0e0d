#!/usr/bin/env bash
# Several processes on one database through the command line: loads at once keep every
# triple, a REPL that holds the database sees and keeps what another process loaded, and the
# rule files a database keeps maintain its closure in every command.
set -uo pipefail
ontoplan=$1
source "$(dirname "$0")/check.sh"
cd "$tmp"
python3 -c "
for f in range(2):
    with open(f'part{f}.nt', 'w') as out:
        for i in range(2000):
            out.write(f'<http://ex.org/f{f}s{i}> <http://ex.org/p{f}> \"file {f} value {i}\" .\n')"

# Two loads into one database at once, ten times: both loads' triples, and nothing else.
bad=0
for trial in $(seq 1 10); do
  rm -f c.db c.db-wal c.db-shm
  "$ontoplan" load part0.nt --db c.db > l0.out 2>&1 & p0=$!
  "$ontoplan" load part1.nt --db c.db > l1.out 2>&1 & p1=$!
  wait $p0; r0=$?; wait $p1; r1=$?
  "$ontoplan" export --db c.db | sort > both.nt
  cat part0.nt part1.nt | sort > expected.nt
  if [ "$r0$r1" != "00" ] || ! cmp -s both.nt expected.nt; then bad=$((bad + 1)); fi
done
check "two loads at once keep both files, 10 trials" 0 "$bad"

# A REPL holding the database while another process loads into it: its next add keeps what
# was loaded (it used to number terms over it), and the export loads again.
rm -f r.db r.db-wal r.db-shm
"$ontoplan" load part0.nt --db r.db > /dev/null
mkfifo repl.in
"$ontoplan" repl --db r.db < repl.in > repl.out 2>&1 & repl=$!
exec 3> repl.in
echo 'add <http://ex.org/a> <http://ex.org/q> <http://ex.org/b> .' >&3
sleep 0.5
"$ontoplan" load part1.nt --db r.db > /dev/null
echo 'add <http://ex.org/c> <http://ex.org/q> <http://ex.org/d> .' >&3
echo 'stats' >&3
exec 3>&-
wait $repl
"$ontoplan" export --db r.db > r.nt
check "the REPL's adds and the other load are all there" 4002 "$(wc -l < r.nt)"
check "the file loaded by the other process is intact" 2000 "$(grep -c '<http://ex.org/p1> "file 1 value' r.nt)"
rm -f again.db*
"$ontoplan" load r.nt --db again.db > /dev/null 2>&1
check "the export loads again" 0 "$?"

# Rules kept in the database: a load maintains the closure, a REPL restarted has the rules,
# and a removal takes away what it supported.
printf '@prefix ex: <http://ex.org/>.\n[t: (?a ex:next ?b) (?b ex:next ?c) -> (?a ex:next ?c)]\n' > t.rules
printf '<http://ex.org/x> <http://ex.org/next> <http://ex.org/y> .\n<http://ex.org/y> <http://ex.org/next> <http://ex.org/z> .\n' > chain.nt
rm -f k.db*
"$ontoplan" load chain.nt --db k.db > /dev/null
out=$("$ontoplan" rules --db k.db --load t.rules 2>&1 | tail -1)
check "rules --load derives at once" "1 rules; 1 derived triples at revision 2" "$out"
printf '<http://ex.org/z> <http://ex.org/next> <http://ex.org/w> .\n' > more.nt
"$ontoplan" load more.nt --db k.db > /dev/null
check "load maintains the closure" 3 "$("$ontoplan" query --db k.db '(<http://ex.org/x> <http://ex.org/next> ?o)' | tail -1 | cut -d' ' -f1)"
out=$(printf 'rules\nremove (<http://ex.org/y> <http://ex.org/next> <http://ex.org/z>)\nquery (<http://ex.org/x> <http://ex.org/next> ?o)\n' | "$ontoplan" repl --db k.db 2>&1)
check "a restarted REPL has the rules" "1" "$(grep -c '^1 rule$' <<<"$out")"
check "a removal takes what it supported" "1 row" "$(tail -1 <<<"$out")"
out=$("$ontoplan" rules --db k.db 2>&1)
check "rules lists the stored file" "1" "$(grep -c "t.rules  *1  *loaded" <<<"$out")"

finish
