#!/usr/bin/env bash
# all_planners.sh OUT DOMAIN...: ontoplan and the three anchor planners on every instance of
# each named domain (a label as ipc_suite.py prints it, e.g. ipc-2011/storage-temporal-satisficing)
# at the issue's limit, one planner on one domain per task, $JOBS tasks at a time (default 2,
# one per core), the domains in the order given. Each task writes OUT/<domain>_<planner>.csv
# (the domain's '/' as '_') through a .part file, so an interrupted task is run again and a
# finished one is skipped: the script can be stopped and started again at any time. While the
# file OUT/PAUSE exists no new task starts (the running ones finish), which frees the cores for
# a build without disturbing a measurement.
#
# Environment: ONTOPLAN (default build/default/cli/ontoplan, copied into OUT once, so that a
# rebuild does not change the planner measured), POPF2, OPTIC, TFD, VAL (see anchor_suite.py),
# SUITE (default ../shared/benchmarks/ipc), LIMIT (60), PLANNERS ("ontoplan tfd popf2 optic"),
# MEMORY_MB (an anchor's address space, 8192; 0: no bound).
# At the end, the side-by-side table (compare_suites.py) of every domain all planners finished.
set -uo pipefail
[ $# -ge 2 ] || { echo "usage: all_planners.sh OUT DOMAIN..." >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
shift
export SUITE=${SUITE:-$root/../shared/benchmarks/ipc} LIMIT=${LIMIT:-60} OUT=$out HERE=$here
planners=${PLANNERS:-ontoplan tfd popf2 optic}
[ -d "$SUITE" ] || { echo "all_planners.sh: no suite at $SUITE" >&2; exit 2; }
if [[ " $planners " == *" ontoplan "* && ! -x "$out/ontoplan" ]]; then
  cp "${ONTOPLAN:-$root/build/default/cli/ontoplan}" "$out/ontoplan" || exit 2
fi

one_task() {  # PLANNER DOMAIN
  local planner=$1 domain=$2
  local csv="$OUT/${domain//\//_}_$planner.csv"
  [ -f "$csv" ] && return 0
  while [ -f "$OUT/PAUSE" ]; do sleep 10; done
  local common=(--suite "$SUITE" --limit "$LIMIT" --jobs 1 --domains "^$domain\$" --csv "$csv.part")
  if [ "$planner" = ontoplan ]; then
    python3 "$HERE/ipc_suite.py" --ontoplan "$OUT/ontoplan" "${common[@]}" > "$csv.log" 2>&1
  else
    python3 "$HERE/anchor_suite.py" --planner "$planner" "${common[@]}" --memory-mb "${MEMORY_MB:-8192}" \
      ${ONTOPLAN_CHECK:+--ontoplan "$OUT/ontoplan"} > "$csv.log" 2>&1
  fi
  # ipc_suite exits 1 when a plan is refused: the rows are kept all the same (they say which).
  if [ -s "$csv.part" ]; then
    mv "$csv.part" "$csv"
    echo "$(date +%T) $planner $domain: $(tail -n +2 "$csv" | awk -F, '{ s += $3 } END { print s " of " NR }') solved"
  else
    echo "$(date +%T) $planner $domain: no rows, see $csv.log" >&2
  fi
}
export -f one_task
[ -x "$out/ontoplan" ] && export ONTOPLAN_CHECK=1

for domain in "$@"; do
  for planner in $planners; do printf '%s %s\n' "$planner" "$domain"; done
done | xargs -P "${JOBS:-2}" -L 1 bash -c 'one_task "$0" "$1"'

# The domains every planner finished, each planner's rows in one file, side by side.
done_domains=()
for domain in "$@"; do
  for planner in $planners; do [ -f "$out/${domain//\//_}_$planner.csv" ] || continue 2; done
  done_domains+=("$domain")
done
[ ${#done_domains[@]} -gt 0 ] || exit 0
files=()
for planner in $planners; do
  all="$out/all_$planner.csv"
  first=1
  for domain in "${done_domains[@]}"; do
    csv="$out/${domain//\//_}_$planner.csv"
    if [ $first = 1 ]; then cat "$csv"; first=0; else tail -n +2 "$csv"; fi
  done > "$all"
  files+=("$planner=$all")
done
python3 "$here/compare_suites.py" "${files[@]}"
