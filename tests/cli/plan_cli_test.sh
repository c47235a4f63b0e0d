#!/usr/bin/env bash
# `ontoplan plan` end to end: a plan that needs concurrency (checked again by `ontoplan
# validate`), an unsolvable problem, a node budget, an unsupported feature, bad input.
set -uo pipefail
ontoplan=$1
data=$2
source "$(dirname "$0")/check.sh"

out=$("$ontoplan" plan "$data/envelope_domain.pddl" "$data/envelope_problem.pddl" \
      -o "$tmp/envelope.plan" --time-limit 5 2>"$tmp/err"); rc=$?
check "envelope solved" 0 "$rc"
check "envelope plan" "0.000: (cover) [4.000]
0.000: (work) [4.000]" "$(cat "$tmp/envelope.plan")"
check "printed plan equals the written one" "$(cat "$tmp/envelope.plan")" "$(grep -v '^;' <<<"$out")"
check "statistics on stderr" "1" "$(grep -c '^search: ' "$tmp/err")"
out=$("$ontoplan" validate "$data/envelope_domain.pddl" "$data/envelope_problem.pddl" \
      "$tmp/envelope.plan" 2>&1); rc=$?
check "written plan validates" 0 "$rc"

out=$("$ontoplan" plan "$data/match_domain.pddl" "$data/match_problem.pddl" --first \
      -o "$tmp/match.plan" 2>/dev/null); rc=$?
check "match solved (first plan)" 0 "$rc"
out=$("$ontoplan" validate "$data/match_domain.pddl" "$data/match_problem.pddl" \
      "$tmp/match.plan" 2>&1); rc=$?
check "match plan validates" 0 "$rc"

out=$("$ontoplan" plan "$data/rovers_domain.pddl" "$data/rovers_unreachable.pddl" 2>&1 >/dev/null); rc=$?
check "unreachable goal exit" 2 "$rc"
check "unreachable goal reason" "ontoplan: unsolvable: goal (at r1 e) is unreachable: no reachable action adds it" "$(tail -1 <<<"$out")"

out=$("$ontoplan" plan "$data/rovers_domain.pddl" "$data/rovers_one_key.pddl" 2>&1 >/dev/null); rc=$?
check "exhausted search exit" 2 "$rc"
check "exhausted search reason" "ontoplan: unsolvable: search space exhausted: no plan exists" "$(tail -1 <<<"$out")"

out=$("$ontoplan" plan "$data/match_domain.pddl" "$data/match_problem.pddl" --nodes 1 2>&1 >/dev/null); rc=$?
check "node budget exit" 3 "$rc"
check "node budget reason" "ontoplan: no plan found: node budget of 1 reached" "$(tail -1 <<<"$out")"

printf '(define (problem c) (:domain conditional) (:init (p)) (:goal (q)))\n' > "$tmp/c.pddl"
out=$("$ontoplan" plan "$data/conditional_domain.pddl" "$tmp/c.pddl" 2>&1); rc=$?
check "conditional effects exit" 1 "$rc"
check "conditional effects named" "$data/conditional_domain.pddl:7:13: conditional effects (when) are not supported by the planner" "$out"

printf '(define (problem e) (:domain envelope) (:init (free)) (:goal (donne)))\n' > "$tmp/e.pddl"
out=$("$ontoplan" plan "$data/envelope_domain.pddl" "$tmp/e.pddl" 2>&1); rc=$?
check "undefined predicate exit" 1 "$rc"
check "undefined predicate position" "$tmp/e.pddl:1:62: undefined predicate 'donne'" "$out"

out=$("$ontoplan" plan "$data/envelope_domain.pddl" "$data/envelope_problem.pddl" --print-task 2>&1); rc=$?
check "print task" "0 facts 3, fluents 0, actions 2" "$rc $(head -1 <<<"$out")"

out=$("$ontoplan" plan "$data/envelope_domain.pddl" "$data/envelope_problem.pddl" --time-limit -3 2>&1); rc=$?
check "negative time limit" "1 ontoplan: --time-limit: a time limit cannot be negative: -3 (see --help)" \
      "$([ "$rc" -ne 0 ] && echo 1) $(head -1 <<<"$out")"
# A negative count would wrap around to a huge unsigned bound (no bound at all): refused.
out=$("$ontoplan" plan "$data/envelope_domain.pddl" "$data/envelope_problem.pddl" --nodes -3 2>&1); rc=$?
check "negative node budget" "1 ontoplan: --nodes: not a number of nodes (0 or more): -3 (see --help)" \
      "$rc $(head -1 <<<"$out")"
out=$("$ontoplan" plan "$data/envelope_domain.pddl" "$data/envelope_problem.pddl" --memory 1.5 2>&1); rc=$?
check "fractional memory bound" "1 ontoplan: --memory: not a number of MB (0 or more): 1.5 (see --help)" \
      "$rc $(head -1 <<<"$out")"
# The planner's log channel: its phases at debug on stderr, nothing of it by default; a level
# spec that names no level is refused before anything runs.
"$ontoplan" --log-level planner=debug plan "$data/envelope_domain.pddl" \
  "$data/envelope_problem.pddl" --time-limit 5 >/dev/null 2>"$tmp/debug.err"; rc=$?
check "debug log: solved" 0 "$rc"
check "debug log: the phases" "yes" \
      "$(grep -q '^\[planner\] \[debug\] .* s: hill-climbing' "$tmp/debug.err" && echo yes)"
check "no log by default" "0" "$(grep -c '^\[planner\]' "$tmp/err")"
out=$(ONTOPLAN_LOG=planner=debug "$ontoplan" plan "$data/envelope_domain.pddl" \
      "$data/envelope_problem.pddl" --time-limit 5 2>&1 >/dev/null); rc=$?
check "ONTOPLAN_LOG sets the level too" "yes" "$(grep -q '^\[planner\] \[debug\]' <<<"$out" && echo yes)"
out=$("$ontoplan" --log-level planner=loud plan "$data/envelope_domain.pddl" \
      "$data/envelope_problem.pddl" 2>&1); rc=$?
check "bad level spec exit" 1 "$rc"
check "bad level spec message" "yes" "$(grep -q "'planner=loud' is not a level spec" <<<"$out" && echo yes)"

# Ctrl-C during the anytime search: the best plan so far, exit 0, and the reason on stderr.
auv="$(dirname "$0")/../../pddl/domains/auv_inspection.pddl"
"$ontoplan" plan "$auv" "$data/auv_twelve_points.pddl" --time-limit 600 -o "$tmp/int.plan" \
  > "$tmp/int.out" 2> "$tmp/int.err" &
pid=$!
for _ in $(seq 600); do grep -q '^; plan' "$tmp/int.out" && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"; rc=$?
check "Ctrl-C keeps the best plan" "0 interrupted" \
      "$rc $(grep -o 'interrupted' "$tmp/int.err" | head -1)"
out=$("$ontoplan" validate "$auv" "$data/auv_twelve_points.pddl" "$tmp/int.plan" 2>&1); rc=$?
check "the plan kept is valid" 0 "$rc"

finish
