#!/usr/bin/env bash
# Ctrl-C in the REPL on a terminal (tmux gives it one): it interrupts the running reasoning,
# the command is rolled back, and the session goes on; at the prompt it drops the line.
set -uo pipefail
ontoplan=$(realpath "$1")
source "$(dirname "$0")/check.sh"
command -v tmux > /dev/null || { echo "skipped: no tmux"; exit 0; }
cd "$tmp"
printf '@prefix ex: <http://ex.org/>.\n[r: (?x ex:next ?y) makeSkolem(?z, ?y) -> (?y ex:next ?z)]\n' > slow.rules
printf '@prefix ex: <http://ex.org/>.\nex:a ex:next ex:b .\n' > slow.ttl
session="ontoplan-interrupt-$$"
tmux new-session -d -s "$session" -x 200 -y 50 "$ontoplan repl --db $tmp/i.db --max-derived 1000000000; sleep 5"
trap 'tmux kill-session -t "$session" 2>/dev/null; rm -rf "$tmp"' EXIT
keys() { tmux send-keys -t "$session" "$@"; }
screen() { tmux capture-pane -t "$session" -p 2>/dev/null; }
wait_for() {  # text: until the screen shows it (10 s at most)
  for _ in $(seq 1 100); do grep -qF "$1" <<<"$(screen)" && return 0; sleep 0.1; done
  return 1
}
wait_for "ontoplan>"
keys "load $tmp/slow.ttl" Enter
wait_for "loaded $tmp/slow.ttl"
keys "load $tmp/slow.rules" Enter
sleep 1.5
keys C-c
wait_for "reasoning interrupted"; check "Ctrl-C interrupts the reasoning" 0 "$?"
keys "add <http://ex.org/c> <http://e"
sleep 0.2
keys C-c
keys "stats" Enter
wait_for "revision"; check "the session goes on after both" 0 "$?"
out=$(screen)
check "the rule file was rolled back" "rules             0 from 0 files" "$(grep '^rules ' <<<"$out")"
check "nothing it derived is kept" "derived triples   0" "$(grep '^derived triples' <<<"$out")"
check "the dropped line added nothing" "asserted triples  1" "$(grep '^asserted triples' <<<"$out")"
keys "quit" Enter
sleep 0.5
check "the database has neither" "0" "$("$ontoplan" rules --db "$tmp/i.db" | tail -1 | cut -d' ' -f1)"
finish
