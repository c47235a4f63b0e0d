#!/usr/bin/env bash
# Bad input end to end (the README's table): every case exits non-zero with a message that
# names the file and position where there is one, and a failed load leaves the store as it was.
set -uo pipefail
ontoplan=$(realpath "$1")
data=$(realpath "$2")   # tests/data
source "$(dirname "$0")/check.sh"
cd "$tmp"
run() {  # command...: sets out (first line of stderr+stdout) and rc
  out=$("$@" 2>&1 | head -1)
  rc=${PIPESTATUS[0]}
  : "${rc:=0}"
}
rc_of() { "$@" > /dev/null 2>&1; echo $?; }

printf '<http://a> <http://b> <http://c> .\n' > ok.nt
"$ontoplan" load ok.nt --db s.db > /dev/null
cp s.db before.db
: > empty.ttl
printf '@prefix ex: <http://ex.org/> .\nex:a ex:b "unterminated' > truncated.ttl
printf '\xc0\xff\x00\x01binary' > binary.ttl
printf 'ex:a ex:b ex:c .\n' > noprefix.ttl
python3 -c "
with open('huge.nt', 'w') as f:
    for i in range(100000): f.write(f'<http://ex.org/s{i}> <http://ex.org/p> \"v{i}\" .\n')
    f.write('<http://broken\n')"

out=$("$ontoplan" load empty.ttl --db s.db 2>&1); rc=$?
check "load: empty file is no error and adds nothing" "0 loaded 0 triples from 1 file (0 new); s.db holds 1 triples at revision 1" "$rc $out"
out=$("$ontoplan" load truncated.ttl --db s.db 2>&1); rc=$?
check "load: truncated file" "1 truncated.ttl:2:24: end of file in short string" "$rc $out"
out=$("$ontoplan" load binary.ttl --db s.db 2>&1); rc=$?
check "load: binary file" "1 binary.ttl:1:1: invalid UTF-8" "$rc $out"
out=$("$ontoplan" load noprefix.ttl --db s.db 2>&1 | head -1); rc=$(rc_of "$ontoplan" load noprefix.ttl --db s.db)
check "load: unknown prefix" "1 noprefix.ttl:1:1: unknown prefix 'ex:' in ex:a" "$rc $out"
out=$("$ontoplan" load ok.nt huge.nt --db s.db 2>&1); rc=$?
check "load: huge file with an error on its last line" "1 huge.nt:100001:1: unterminated IRI (missing '>')" "$rc $out"
cmp -s before.db s.db; check "load: the store is unchanged after every failed load" 0 "$?"

: > empty.rules
printf '[r1: (?a ?b ?c) -> (?a ?b' > truncated.rules
printf '@include <cycle2.rules>.\n' > cycle1.rules
printf '@include <cycle1.rules>.\n' > cycle2.rules
printf '[r: (?a ?b ?c) lessThan(?a) -> (?a ?b ?c)]\n' > arity.rules
printf '@prefix ex: <http://ex.org/>.\n[r: (?x ex:next ?y) makeSkolem(?z, ?y) -> (?y ex:next ?z)]\n' > chain.rules
printf '@prefix ex: <http://ex.org/>.\nex:a ex:next ex:b .\n' > chain.ttl
out=$("$ontoplan" reason --rules empty.rules --data ok.nt 2>/dev/null | tail -1); rc=$?
check "reason: empty rule file derives nothing" "0 <http://a> <http://b> <http://c> ." "$rc $out"
out=$("$ontoplan" reason --rules truncated.rules --data ok.nt 2>&1); rc=$?
check "reason: truncated rule" "1 truncated.rules:1:26: syntax error" "$rc $out"
printf '\xc0\xff\x00\x01binary' > binary.rules
out=$("$ontoplan" reason --rules binary.rules --data ok.nt 2>&1); rc=$?
check "reason: binary rule file" "1 binary.rules:1:1: expected a rule, @prefix or @include" "$rc $out"
out=$("$ontoplan" reason --rules cycle1.rules --data ok.nt 2>&1); rc=$?
check "reason: cyclic @include" "1 ./cycle2.rules:1:10: cyclic @include of cycle1.rules" "$rc $out"
out=$("$ontoplan" reason --rules arity.rules --data ok.nt 2>&1); rc=$?
check "reason: builtin arity" "1 arity.rules:1:16: lessThan takes 2 arguments, got 1" "$rc $out"
out=$("$ontoplan" reason --rules chain.rules --data chain.ttl --max-derived 1000 2>&1); rc=$?
check "reason: a makeSkolem chain stops at the derivation limit" "3" "$rc"
check "reason: the limit is named" "1" "$(grep -c 'derivation limit reached: more than 1000 derived triples' <<<"$out")"
out=$("$ontoplan" reason --rules chain.rules --data chain.ttl --memory -1 2>&1); rc=$?
check "reason: a negative memory bound is refused, not wrapped around" \
  "1 ontoplan: --memory: not a number of MB (0 or more): -1 (see --help)" "$rc $out"

printf '@prefix ex: <http://ex.org/>.\n[d: (?x ex:v ?s) strConcat(?s, ?s, ?t) -> (?x ex:v ?t)]\n' > double.rules
printf '@prefix ex: <http://ex.org/>.\nex:a ex:v "ab" .\n' > double.ttl
out=$("$ontoplan" reason --rules double.rules --data double.ttl --memory 200 2>&1 >/dev/null); rc=$?
check "reason: a rule that doubles a string stops at the memory limit" "3 ontoplan: memory limit reached: the process holds more than 200 MB (a rule may build ever longer terms; --memory sets the limit)" "$rc $out"
# The same rule kept in a database: the load that would feed it stops at --memory, and the
# database stays as it was.
"$ontoplan" load ok.nt --db d.db > /dev/null
"$ontoplan" rules --db d.db --load double.rules > /dev/null
before=$("$ontoplan" export --db d.db | md5sum)
out=$("$ontoplan" load double.ttl --db d.db --memory 200 2>&1); rc=$?
check "load: a database rule that doubles a string stops at the memory limit" "3" "$rc"
check "load: the database is unchanged" "$before" "$("$ontoplan" export --db d.db | md5sum)"
out=$("$ontoplan" rules --db d.db --clear --load double.rules --memory 200 --max-derived 7 2>&1); rc=$?
check "rules: --max-derived and --memory are taken" "0" "$rc"

d="$data/planner/rovers_domain.pddl"
p="$data/planner/rovers_two.pddl"
: > empty.pddl
head -c 200 "$d" > truncated.pddl
printf '\xc0\xff(define' > binary.pddl
sed 's/(at r1 c)/(at r1)/' "$p" > arity.pddl
sed 's/(at r1 c)/(at r1 r2)/' "$p" > type.pddl
out=$("$ontoplan" plan empty.pddl "$p" 2>&1); rc=$?
check "plan: empty domain" "1 empty.pddl:1:1: empty file: expected (define (domain NAME) ...)" "$rc $out"
out=$("$ontoplan" plan truncated.pddl "$p" 2>&1 | head -1); rc=$(rc_of "$ontoplan" plan truncated.pddl "$p")
check "plan: truncated domain" "1 truncated.pddl:2:1: '(' is never closed" "$rc $out"
out=$("$ontoplan" plan binary.pddl "$p" 2>&1); rc=$?
check "plan: binary domain" "1 binary.pddl:1:1: unexpected character byte 0xC0
binary.pddl:1:3: '(' is never closed" "$rc $out"
out=$("$ontoplan" plan "$d" arity.pddl 2>&1); rc=$?
check "plan: wrong arity" "1 arity.pddl:7:15: predicate 'at' takes 2 arguments, got 1" "$rc $out"
out=$("$ontoplan" plan "$d" type.pddl 2>&1); rc=$?
check "plan: wrong type" "1 type.pddl:7:22: argument 2 of 'at' must be of type place, not rover" "$rc $out"
out=$("$ontoplan" plan "$d" "$data/planner/rovers_one_key.pddl" 2>&1 | tail -1); rc=$(rc_of "$ontoplan" plan "$d" "$data/planner/rovers_one_key.pddl")
check "plan: a problem with no solution" "2 ontoplan: unsolvable: search space exhausted: no plan exists" "$rc $out"

python3 -c "open('unclosed.pddl', 'w').write('(' * 100000 + '\\x01')"
out=$("$ontoplan" plan unclosed.pddl "$p" 2>&1); rc=$?
check "plan: 100,000 '(' never closed" "1 13 unclosed.pddl:1:11: and 99990 more '(' never closed" "$rc $(wc -l <<<"$out") $(tail -1 <<<"$out")"
python3 -c "
import re
open('huge-number.pddl', 'w').write(re.sub(r'\(= \(speed r1\) [0-9.]+\)', '(= (speed r1) 1' + '0' * 400 + ')', open('$p').read()))"
run "$ontoplan" plan "$d" huge-number.pddl
check "plan: a number no double holds" "1 huge-number.pddl:$(grep -n '(speed r1)' huge-number.pddl | cut -d: -f1):$(grep '(speed r1)' huge-number.pddl | awk '{print index($0, "1000")}'): the number 1000000000000000000000000000000000000000... is too large for a double" "$rc $out"
sed 's/(= (speed r1) 1)/(= (speed r1) 1.5e3)/; s/(= (speed r2) 1)/(= (speed r2) 2x)/' "$p" > exponent.pddl
out=$("$ontoplan" plan "$d" exponent.pddl 2>&1); rc=$?
check "plan: a number with an exponent, and a bad token after it (both named, reading goes on)" "1 exponent.pddl:6:24: '1.5e3' is not a PDDL number (digits, then optionally '.' and digits; no exponent): write 1500
exponent.pddl:6:45: '2x' is not a PDDL number (digits, then optionally '.' and digits) nor a name (a letter first)" "$rc $out"
printf 'inf: (drive r1 a c) [1.000]\n' > inf.plan
run "$ontoplan" validate "$d" "$p" inf.plan
check "validate: inf as a time" "1 inf.plan:1:1: a start time must be a finite number, not 'inf'" "$rc $out"
objects=$(for i in $(seq 0 39); do printf ' o%d' "$i"; done)
printf '(define (domain big) (:requirements :strips) (:predicates (p ?a ?b ?c ?d ?e ?f))\n  (:action a :parameters (?a ?b ?c ?d ?e ?f) :precondition (and) :effect (p ?a ?b ?c ?d ?e ?f)))\n' > big.pddl
printf '(define (problem big-1) (:domain big) (:objects%s) (:init) (:goal (p o1 o2 o3 o4 o5 o6)))\n' "$objects" > big-1.pddl
out=$("$ontoplan" plan big.pddl big-1.pddl --time-limit 1 2>&1 | tail -1); rc=$(rc_of "$ontoplan" plan big.pddl big-1.pddl --time-limit 1)
check "plan: too big to ground within the time limit" "3 ontoplan: no plan found: grounding stopped: time limit of 1 s reached" "$rc $(sed 's/ (.*//' <<<"$out")"

printf '0.000: (drive r1 a c) [1.000]\n' > wrong.plan
out=$("$ontoplan" validate "$d" "$p" wrong.plan 2>&1); rc=$?
check "validate: a plan that does not validate" "2 ontoplan: plan invalid: plan line 1, (drive r1 a c), time 0.000: the duration 1.000 breaks (= ?duration (/ (length ?a ?b) (speed ?r))), which is 20 here" "$rc $out"
head -c 100 /dev/urandom > binary.plan
rc=$(rc_of "$ontoplan" validate "$d" "$p" binary.plan)
check "validate: a binary plan file" 1 "$rc"

# The mission's scenario file and the mission log.
: > empty.toml
printf 'name = "x"\n[site]\nmin = [1.0, ' > truncated.toml
printf '\xc0\xff\x00binary' > binary.toml
printf 'name = "x"\nspeed = 3\n' > unknown.toml
run "$ontoplan" mission -q empty.toml
check "mission: empty scenario" "1 empty.toml:1:1: the mission needs exactly two [[vehicle]] entries (one lights while the other observes); found 0" "$rc $out"
run "$ontoplan" mission -q truncated.toml
check "mission: truncated scenario" "1 truncated.toml:3:13: Error while parsing array: encountered end-of-file" "$rc $out"
run "$ontoplan" mission -q binary.toml
check "mission: binary scenario" "1 binary.toml:1:1: Encountered invalid utf-8 sequence" "$rc $out"
run "$ontoplan" mission -q unknown.toml
check "mission: unknown key" "1 unknown.toml:2:1: unknown key 'speed' in the scenario" "$rc $out"
run "$ontoplan" replay binary.toml
check "replay: not a mission log" "1 ontoplan: error: binary.toml: not a mission log (file is not a database)" "$rc $out"
# --kb: a mission starts from an empty knowledge base, in a file that is a database.
out=$("$ontoplan" mission -q --kb s.db 2>&1 | grep error); rc=${PIPESTATUS[0]}
check "mission: --kb file that holds knowledge" "1 ontoplan: error: s.db: already holds a knowledge base (revision 1); a mission starts from an empty one: remove it or name another" "$rc $out"
out=$("$ontoplan" mission -q --kb binary.toml 2>&1 | grep error); rc=${PIPESTATUS[0]}
check "mission: --kb file that is not a database" "1 ontoplan: error: binary.toml: sqlite: file is not a database" "$rc $out"
cmp -s before.db s.db; check "mission: the refused --kb file is unchanged" 0 "$?"

# Nesting deeper than the parsers accept (--max-nesting, default 1000).
python3 -c "
open('deep.ttl', 'w').write('@prefix ex: <http://ex.org/> .\nex:a ex:p ' + '[ ex:p ' * 100000 + 'ex:b' + ' ]' * 100000 + ' .\n')
open('deep.pddl', 'w').write('(define (domain d) (:requirements :strips) (:predicates (p)) (:action a :parameters () :precondition ' + '(and ' * 100000 + '(p)' + ')' * 100000 + ' :effect (p)))')"
run "$ontoplan" load deep.ttl --db s.db
check "load: nesting too deep" "1 deep.ttl:2:7011: blank nodes and collections nest deeper than 1000 (--max-nesting)" "$rc $out"
cmp -s before.db s.db; check "load: the store is unchanged after too deep a file" 0 "$?"
run "$ontoplan" plan deep.pddl deep.pddl
check "plan: nesting too deep" "1 deep.pddl:1:5092: lists nest deeper than 1000 (--max-nesting)" "$rc $out"
printf '(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (and (and (and (p)))) :effect (p)))' > nested.pddl
run "$ontoplan" --max-nesting 3 plan nested.pddl nested.pddl
check "plan: --max-nesting sets the limit" "1 nested.pddl:1:83: lists nest deeper than 3 (--max-nesting)" "$rc $out"

finish
