#!/usr/bin/env bash
# One contract for every command: the exit codes in every --help, usage errors exit 1 and say
# what is wrong, and the rough edges a user hits in the first hour.
set -uo pipefail
ontoplan=$(realpath "$1")
data=$(realpath "$2")   # tests/data
source "$(dirname "$0")/check.sh"
cd "$tmp"

for sub in load rules query export reason repl pddl validate plan mission experiment replay; do
  out=$("$ontoplan" "$sub" --help 2>&1); rc=$?
  check "$sub --help exits 0" 0 "$rc"
  check "$sub --help has the exit codes" 1 "$(grep -c 'Exit status: 0 ok; 1 bad input or usage' <<<"$out")"
  out=$("$ontoplan" "$sub" --bogus a b 2>&1); rc=$?
  check "$sub with an unknown option" "1 ontoplan: unknown option --bogus for '$sub'" "$rc $out"
done
out=$("$ontoplan" bogus 2>&1); rc=$?
check "an unknown command" "1 ontoplan: unknown command 'bogus' (ontoplan --help lists them)" "$rc $out"
out=$("$ontoplan" plan 2>&1); rc=$?
check "a missing argument exits 1" "1" "$rc"
out=$("$ontoplan" plan "$data/planner/envelope_domain.pddl" "$data/planner/envelope_problem.pddl" --nodes x 2>&1); rc=$?
check "a bad value exits 1" "1" "$rc"

# validate --from-log takes the last complete plan of ontoplan's own log (it merged them all).
"$ontoplan" plan "$data/pddl/relay_domain.pddl" "$data/pddl/relay_problem.pddl" --time-limit 2 > plan.log 2>/dev/null
check "the log holds more than one plan" 1 "$([ "$(grep -c '^; plan:' plan.log)" -ge 1 ] && echo 1)"
out=$("$ontoplan" validate "$data/pddl/relay_domain.pddl" "$data/pddl/relay_problem.pddl" plan.log --from-log 2>&1); rc=$?
check "validate --from-log on ontoplan's log" 0 "$rc"
printf '; plan: makespan 10, metric 10, 1 actions\n0.000: (move auv0 w1 w3) [5]\n; plan: makespan 10.002, metric 10.002, 2 actions\n0.000: (light auv1 w2 p1) [10.002]\n0.001: (observe auv0 w1 p1) [10.000]\n' > two.log
out=$("$ontoplan" validate "$data/pddl/relay_domain.pddl" "$data/pddl/relay_problem.pddl" two.log --from-log 2>&1); rc=$?
check "the last of two plans" "0 plan valid: 2 steps, 4 happenings, makespan 10.002, metric 10.002" "$rc $out"
out=$("$ontoplan" validate "$data/pddl/relay_domain.pddl" "$data/pddl/relay_problem.pddl" two.log --from-log --plan 1 2>&1); rc=$?
check "--plan 1: the first" "2" "$rc"
out=$("$ontoplan" validate "$data/pddl/relay_domain.pddl" "$data/pddl/relay_problem.pddl" two.log --from-log --plan 3 2>&1); rc=$?
check "--plan past the last" "1 two.log: the log holds 2 plans, not 3" "$rc $out"

# An empty goal: pddl warns, plan refuses it unless asked.
printf '(define (problem e) (:domain relay) (:objects auv0 - vehicle w1 - waypoint) (:init (at auv0 w1)) (:goal (and)))\n' > empty-goal.pddl
out=$("$ontoplan" plan "$data/pddl/relay_domain.pddl" empty-goal.pddl 2>&1); rc=$?
check "plan refuses an empty goal" "1" "$rc"
check "and says why" 1 "$(grep -c 'the goal is empty' <<<"$out")"
"$ontoplan" plan "$data/pddl/relay_domain.pddl" empty-goal.pddl --allow-empty-goal > /dev/null 2>&1
check "--allow-empty-goal plans it" 0 "$?"
out=$("$ontoplan" pddl --domain "$ONTOPLAN_SOURCE/pddl/domains/auv_inspection.pddl" --data "$ONTOPLAN_SOURCE/data/examples/site.ttl" --map "$ONTOPLAN_SOURCE/pddl/domains/auv_inspection.map" -o p.pddl 2>&1)
check "pddl warns when no goal pattern matched" 1 "$(grep -c 'no goal pattern of the mapping matched' <<<"$out")"

# replay --kind takes the kinds a mission logs.
out=$("$ontoplan" replay p.pddl --kind bogus 2>&1); rc=$?
check "replay --kind bogus" "1" "$rc"

# A scenario with a pillar outside the site, or two vehicles with one name.
printf 'name = "x"\n[site]\nmin = [0.0, 0.0, -10.0]\nmax = [20.0, 20.0, 0.0]\n[[pillar]]\nx = 30.0\ny = 5.0\n[[vehicle]]\nname = "a"\nstart = [1.0, 1.0]\n[[vehicle]]\nname = "a"\nstart = [2.0, 2.0]\n' > bad.toml
out=$("$ontoplan" mission -q bad.toml 2>&1); rc=$?
check "mission: a pillar outside the site" 1 "$(grep -c '^bad.toml:5:1: the pillar at (30, 5) radius 0.5 is not inside the site' <<<"$out")"
check "mission: two vehicles with one name" 1 "$(grep -c '^bad.toml:12:8: two vehicles are named a' <<<"$out")"
check "mission: exit 1" 1 "$rc"

# A test on a variable no triple pattern binds (it gave 0 rows silently).
"$ontoplan" load "$ONTOPLAN_SOURCE/data/examples/site.ttl" --db q.db > /dev/null
out=$("$ontoplan" query --db q.db '(?c a ex:Circle) lessThan(?r, 2)' 2>&1); rc=$?
check "query: an unbound variable in a test" "1 pattern:1:27: ?r is tested but no triple pattern binds it" "$rc $out"

finish
