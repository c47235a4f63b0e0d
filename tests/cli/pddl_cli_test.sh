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

printf '0.000: (light auv1 w2 p1) [10.002]\n0.0005: (observe auv0 w1 p1) [10.000]\n' > "$tmp/close.plan"
out=$("$ontoplan" validate "$d" "$p" "$tmp/close.plan" 2>&1); rc=$?
check "too-close plan exit" 2 "$rc"
check "too-close plan reason" "ontoplan: plan invalid: times 0.000 and 0.0005: the start of (light auv1 w2 p1) and the start of (observe auv0 w1 p1) interfere on (lit p1) and are closer than the tolerance 0.001" "$out"
out=$("$ontoplan" validate "$d" "$p" "$tmp/close.plan" --tolerance 0.0001 2>&1); rc=$?
check "--tolerance relaxes it" 0 "$rc"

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
