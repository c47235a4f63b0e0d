#!/usr/bin/env bash
# The suite drivers of bench/planner on a suite of our own (both folder layouts, a solvable and
# an unsolvable problem) and a stand-in anchor planner that prints two plans the way POPF2 does,
# the worse one first: the rows, the best-of-several choice and the side-by-side table are
# checked against values worked out by hand from the plans.
set -uo pipefail
ontoplan=$(realpath "$1")
source_dir=$(realpath "$2")
data="$source_dir/tests/data/planner"
bench="$source_dir/bench/planner"
source "$source_dir/tests/cli/check.sh"
cd "$tmp"; [ -n "${KEEP:-}" ] && trap - EXIT && echo "$tmp"

mkdir -p suite/match/instances suite/rovers/domain suite/rovers/problems
cp "$data/match_domain.pddl" suite/match/domain.pddl
cp "$data/match_problem.pddl" suite/match/instances/instance-1.pddl
cp "$data/rovers_domain.pddl" suite/rovers/domain/domain.pddl
cp "$data/rovers_two.pddl" suite/rovers/problems/p01.pddl
cp "$data/rovers_unreachable.pddl" suite/rovers/problems/p02.pddl
cp "$data/rovers_one_key.pddl" suite/rovers/problems/p03.pddl

python3 "$bench/ipc_suite.py" --ontoplan "$ontoplan" --suite suite --limit 5 --csv ours.csv \
  > ours.log 2>&1
check "ipc_suite: exit 0 when every plan is accepted" 0 "$?"
rows=$(python3 -c "
import csv
for r in csv.DictReader(open('ours.csv')):
    print(r['domain'], r['problem'], r['solved'], r['status'], r['ontoplan_valid'])")
check "ipc_suite: one row per problem, domains and problems in order" \
  "match instance-1.pddl 1 solved 1
rovers p01.pddl 1 solved 1
rovers p02.pddl 0 unsolvable 
rovers p03.pddl 0 unsolvable " "$rows"

# An anchor's rows against ours: problem, solved, status, then for a solved one whether its
# first makespan is ours + 1, its best ours, its actions ours, and ontoplan validate's verdict.
anchor_rows() {
  python3 -c "
import csv
ours = {r['problem']: r for r in csv.DictReader(open('ours.csv'))}
for r in csv.DictReader(open('$1')):
    if r['solved'] != '1':
        print(r['problem'], r['solved'], r['status'])
        continue
    m = float(ours[r['problem']]['best_makespan'])
    print(r['problem'], r['solved'], r['status'], float(r['first_makespan']) == round(m + 1, 3),
          float(r['best_makespan']) == m, r['actions'] == ours[r['problem']]['actions'],
          r['ontoplan_valid'])"
}

# The stand-in prints ontoplan's plan twice on stdout: first shifted 1 s later (makespan + 1),
# then as it is, each followed by a comment line as POPF2 prints them.
cat > fake_popf <<FAKE
#!/usr/bin/env bash
plan=\$("$ontoplan" plan "\$2" "\$3" --time-limit 5 2>/dev/null | grep -v '^;') || exit 1
echo "; Plan found with metric 99"
printf '%s\n' "\$plan" | awk -F': ' '{ printf "%.3f: %s\n", \$1 + 1, \$2 }'
echo "; States evaluated: 3"
echo "; Plan found with metric 1"
printf '%s\n' "\$plan"
echo "; done"
FAKE
chmod +x fake_popf
python3 "$bench/anchor_suite.py" --planner popf2 --bin ./fake_popf --suite suite --limit 20 \
  --memory-mb 0 --ontoplan "$ontoplan" --csv fake.csv > fake.log 2>&1
check "anchor_suite: exit 0" 0 "$?"
rows=$(anchor_rows fake.csv)
check "anchor_suite: the first and the best of the printed plans, both checked" \
  "instance-1.pddl 1 solved True True True 1
p01.pddl 1 solved True True True 1
p02.pddl 0 error 1
p03.pddl 0 error 1" "$rows"

# all_planners.sh: one task per planner and domain, each domain's CSV checked with ontoplan
# validate, the table of the domains both finished; a second run skips what is done, and while
# OUT/PAUSE exists nothing starts.
mkdir -p paused && touch paused/PAUSE
ONTOPLAN="$ontoplan" POPF2=./fake_popf SUITE=suite PLANNERS="ontoplan popf2" LIMIT=20 MEMORY_MB=0 \
  setsid bash "$bench/all_planners.sh" paused match > paused.log 2>&1 &
sleep 3
kill -- -$! 2>/dev/null
check "all_planners: nothing runs while PAUSE exists" "PAUSE ontoplan" "$(ls paused | xargs)"
ONTOPLAN="$ontoplan" POPF2=./fake_popf SUITE=suite PLANNERS="ontoplan popf2" LIMIT=20 MEMORY_MB=0 \
  bash "$bench/all_planners.sh" all match rovers > all.log 2>&1
check "all_planners: exit 0" 0 "$?"
check "all_planners: one CSV per planner and domain, the rows of ipc_suite and anchor_suite" \
  "$(cut -d, -f1-4,8 ours.csv) $(cut -d, -f1-4,8 fake.csv)" \
  "$(cut -d, -f1-4,8 all/all_ontoplan.csv) $(cut -d, -f1-4,8 all/all_popf2.csv)"
check "all_planners: the side-by-side table of both domains" \
  "| total | 4 | 2 / 2.00 | 2 / 2.00 |" "$(grep '^| total' all.log)"
echo 'match,instance-1.pddl,0,kept,,,,,,,,,' >> all/match_popf2.csv
ONTOPLAN="$ontoplan" POPF2=./missing SUITE=suite PLANNERS="ontoplan popf2" \
  bash "$bench/all_planners.sh" all match > again.log 2>&1
check "all_planners: a finished task is not run again" "kept" \
  "$(tail -1 all/match_popf2.csv | cut -d, -f4)"

# TFD given as its downward folder: the three stages run in the run's own folder, each reading
# what the one before wrote there; the search writes PLAN.1 (shifted 1 s later) and PLAN.2.
mkdir -p downward/translate downward/preprocess downward/search
cat > downward/translate/translate.py <<'FAKE'
import sys
open("output.sas", "w").write(sys.argv[1] + "\n" + sys.argv[2] + "\n")
FAKE
printf '#!/bin/sh\ncat > output\n' > downward/preprocess/preprocess
cat > downward/search/search <<FAKE
#!/usr/bin/env bash
{ read -r domain; read -r problem; } || exit 1
prefix="\${@: -1}"
plan=\$("$ontoplan" plan "\$domain" "\$problem" --time-limit 5 2>/dev/null | grep -v '^;') || exit 1
printf '%s\n' "\$plan" | awk -F': ' '{ printf "%.3f: %s\n", \$1 + 1, \$2 }' > "\$prefix.1"
printf '%s\n' "\$plan" > "\$prefix.2"
FAKE
chmod +x downward/preprocess/preprocess downward/search/search
python3 "$bench/anchor_suite.py" --planner tfd --bin downward --suite suite --limit 20 \
  --memory-mb 0 --ontoplan "$ontoplan" --csv tfd.csv > tfd.log 2>&1
check "anchor_suite: TFD's folder, exit 0" 0 "$?"
rows=$(anchor_rows tfd.csv)
check "anchor_suite: TFD's folder, its stages in the run's folder, both plan files read" \
  "instance-1.pddl 1 solved True True True 1
p01.pddl 1 solved True True True 1
p02.pddl 0 error 1
p03.pddl 0 error 1" "$rows"
check "anchor_suite: the stages leave nothing in the caller's folder" "" \
  "$(ls output.sas output 2>/dev/null)"
rm downward/search/search
python3 "$bench/anchor_suite.py" --planner tfd --bin downward --suite suite > tfd_missing.log 2>&1
check "anchor_suite: a TFD folder without its search, exit 2 and said" \
  "2 no tfd binary: give --bin or set \$TFD" "$? $(cat tfd_missing.log)"

# Side by side: equal best makespans give each planner quality 1 per solved problem; a
# planner whose row says its plan was refused gets no credit for it.
python3 -c "
import csv
rows = list(csv.DictReader(open('fake.csv')))
for r in rows:
    if r['problem'] == 'p01.pddl':
        r['ontoplan_valid'] = '0'
w = csv.DictWriter(open('refused.csv', 'w', newline=''), fieldnames=list(rows[0]))
w.writeheader()
w.writerows(rows)"
table=$(python3 "$bench/compare_suites.py" ours=ours.csv fake=refused.csv)
check "compare_suites: coverage and quality per domain and in total" \
  "| domain | problems | ours solved / quality | fake solved / quality |
|---|---|---|---|
| match | 1 | 1 / 1.00 | 1 / 1.00 |
| rovers | 3 | 1 / 1.00 | 0 / 0.00 |
| total | 4 | 2 / 2.00 | 1 / 1.00 |" "$table"

# same_search: one binary against itself prints the same; a wrapper that changes one plan's
# action is caught, and a problem the binary refuses makes the check void, not a pass.
printf 'match/domain.pddl:match/instances/instance-1.pddl\nrovers/domain/domain.pddl:rovers/problems/p01.pddl\n' \
  > suite/selection.txt
python3 "$bench/same_search.py" --base "$ontoplan" --new "$ontoplan" --selection suite/selection.txt \
  --nodes 2000 > same.log 2>&1
check "same_search: a binary against itself, exit 0" 0 "$?"
check "same_search: a binary against itself, every output identical" \
  "total: 2 of 2 outputs identical" \
  "$(sed -n 's/^total: base [0-9.]* s, new [0-9.]* s ([0-9.]*x); peak memory summed base [0-9]* MB, new [0-9]* MB ([0-9.]*x); /total: /p' same.log)"
check "same_search: each run's peak memory, in MB, on every problem line" 2 \
  "$(grep -cE ' [0-9]+ +[1-9][0-9]*  yes$' same.log)"
cat > changed <<CHANGED
#!/usr/bin/env bash
"$ontoplan" "\$@" | sed 's/^\([0-9.]*: (\)/\1x/'
CHANGED
chmod +x changed
python3 "$bench/same_search.py" --base "$ontoplan" --new ./changed --selection suite/selection.txt \
  --nodes 2000 > changed.log 2>&1
check "same_search: a changed plan, exit 1" 1 "$?"
check "same_search: a changed plan is reported" "0 of 2 outputs identical" \
  "$(grep -o '[0-9]* of [0-9]* outputs identical' changed.log)"
echo 'match/domain.pddl:match/missing.pddl' > suite/missing.txt
python3 "$bench/same_search.py" --base "$ontoplan" --new "$ontoplan" --selection suite/missing.txt \
  --nodes 2000 > missing.log 2>&1
check "same_search: a refused problem makes the check void, exit 1" 1 "$?"
printf 'match/domain.pddl:match/instances/instance-1.pddl\nno colon here\n' > suite/bad.txt
python3 "$bench/same_search.py" --base "$ontoplan" --new "$ontoplan" --selection suite/bad.txt \
  > bad.log 2>&1
check "same_search: a malformed selection line, exit 2" 2 "$?"
check "same_search: the malformed line named with its file and line" \
  "suite/bad.txt:2:1: expected domain:problem, got 'no colon here'" "$(cat bad.log)"
python3 "$bench/same_search.py" --base ./no-such-binary --new "$ontoplan" \
  --selection suite/selection.txt > nobin.log 2>&1
check "same_search: a missing binary, exit 2 and named" \
  "2 same_search.py: ./no-such-binary: not an executable file" "$? $(cat nobin.log)"
finish
