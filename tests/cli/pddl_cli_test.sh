#!/usr/bin/env bash
# `ontoplan validate` end to end: a valid plan, an invalid one, a malformed one, a planner log.
set -uo pipefail
ontoplan=$1
data=$2
source "$(dirname "$0")/check.sh"
d="$data/relay_domain.pddl"
p="$data/relay_problem.pddl"
printf '0.000: (light auv1 w2 p1) [10.002]\n0.001: (observe auv0 w1 p1) [10.000]\n' > "$tmp/ok.plan"
out=$("$ontoplan" validate "$d" "$p" "$tmp/ok.plan" 2>&1); rc=$?
check "valid plan exit" 0 "$rc"
check "valid plan summary" "plan valid: 2 steps, 4 happenings, makespan 10.002, metric 10.002" "$out"

# The start of the move deletes what the start of the observation needs: within a tenth of the
# tolerance of each other they are one happening, a mutex (VAL's grouping).
printf '0.000: (light auv1 w2 p1) [20]\n0.00005: (observe auv0 w1 p1) [10]\n0.000: (move auv0 w1 w3) [5]\n' > "$tmp/close.plan"
out=$("$ontoplan" validate "$d" "$p" "$tmp/close.plan" 2>&1); rc=$?
check "simultaneous mutex exit" 2 "$rc"
check "simultaneous mutex reason" "ontoplan: plan invalid: time 0.000: the start of (move auv0 w1 w3) and the start of (observe auv0 w1 p1) happen together and interfere on (at auv0 w1)" "$out"
# The light on from the observation's start to its end: PDDL2.1's over all holds on the open
# interval between them.
printf '0.000: (observe auv0 w1 p1) [10]\n0.000: (light auv1 w2 p1) [10]\n' > "$tmp/envelope.plan"
out=$("$ontoplan" validate "$d" "$p" "$tmp/envelope.plan" 2>&1); rc=$?
check "light over exactly the observation" 0 "$rc"
# A duration 0.0004 longer than (= ?duration 5) passes at the tolerance 0.001, not at 0.0001.
printf '0.000: (light auv1 w2 p1) [20]\n0.000: (observe auv0 w1 p1) [10.0004]\n' > "$tmp/rounded.plan"
out=$("$ontoplan" validate "$d" "$p" "$tmp/rounded.plan" 2>&1); rc=$?
check "rounded duration within the tolerance" 0 "$rc"
out=$("$ontoplan" validate "$d" "$p" "$tmp/rounded.plan" --tolerance 0.0001 2>&1); rc=$?
check "--tolerance 0.0001 refuses it" 2 "$rc"

printf '0.000: (light auv1 w2 p1) [10.002]\n0.001 (observe auv0 w1 p1)\n' > "$tmp/bad.plan"
out=$("$ontoplan" validate "$d" "$p" "$tmp/bad.plan" 2>&1); rc=$?
check "malformed plan exit" 1 "$rc"
check "malformed plan position" "$tmp/bad.plan:2:7: expected ':' after the start time" "$out"

printf 'Initial heuristic = 2\n; Plan found\n0.000: (light auv1 w2 p1) [10.002]\n0.001: (observe auv0 w1 p1) [10.000]\n; Time 0.01\n' > "$tmp/log.txt"
out=$("$ontoplan" validate "$d" "$p" "$tmp/log.txt" --from-log 2>&1); rc=$?
check "plan from a planner log" 0 "$rc"

printf '(define (domain relay) (:predicates (p)) (:action a :parameters () :effect (q)))\n' > "$tmp/d.pddl"
out=$("$ontoplan" validate "$tmp/d.pddl" "$p" "$tmp/ok.plan" 2>&1); rc=$?
check "bad domain exit" 1 "$rc"
check "bad domain position" "$tmp/d.pddl:1:76: undefined predicate 'q'" "$out"

finish
