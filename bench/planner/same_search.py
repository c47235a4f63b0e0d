#!/usr/bin/env python3
"""Two planner binaries on the same problems with a node budget instead of a time limit, so
that the search is deterministic: checks that both print the same plans and statistics
(timings, memory and grounding time masked) and reports how long each took and the peak
resident memory each printed. This is the check for a change meant to make the planner faster
or smaller without changing what it does.

    same_search.py --base OLD --new NEW --selection FILE [--selection FILE...] [--nodes N]

Selection files hold `domain:problem` lines (paths relative to the file's folder, as in
../shared/benchmarks/ipc/selection.txt and gen_auv.py --set). Exit 1 when an output differs
or the check is void; 2 on bad input (a selection line that is not domain:problem, with its
file and line; a binary that is not there).
"""
import argparse
import os
import re
import subprocess
import sys
import time

from plan_bench import fail, read_selection

MASKS = [
    (re.compile(r"[0-9.e+-]+ s\b"), "T s"),
    (re.compile(r"peak [0-9]+ MB"), "peak M MB"),
]


def masked(text):
    for pattern, replacement in MASKS:
        text = pattern.sub(replacement, text)
    return text


def run(binary, domain, problem, nodes, timeout):
    cmd = [binary, "plan", domain, problem, "--nodes", str(nodes), "--time-limit", str(timeout)]
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - start
    evaluated = re.search(r"(\d+) evaluated", proc.stderr)
    peak = re.search(r"peak ([0-9]+) MB", proc.stderr)
    return {
        "wall": wall,
        "peak": int(peak.group(1)) if peak else 0,
        "evaluated": int(evaluated.group(1)) if evaluated else 0,
        "text": masked(proc.stdout + proc.stderr),
        "hit_time": "time limit" in proc.stderr,
        "bad_input": proc.returncode == 1,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", required=True, help="the binary before the change")
    ap.add_argument("--new", required=True, help="the binary after it")
    ap.add_argument("--selection", action="append", required=True)
    ap.add_argument("--nodes", type=int, default=30000, help="generated nodes per run")
    ap.add_argument("--timeout", type=float, default=600,
                    help="seconds per run: a run that reaches it makes the check void")
    args = ap.parse_args()
    for binary in (args.base, args.new):
        if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
            fail(f"same_search.py: {binary}: not an executable file")
    pairs = [p for s in args.selection for p in read_selection(s)]
    print(f"{len(pairs)} problems, {args.nodes} nodes each")
    print(f"{'problem':60} {'evaluated':>9} {'base s':>8} {'new s':>8} {'ratio':>6} "
          f"{'base MB':>8} {'new MB':>7}  same")
    differ = void = 0
    total = {"base": 0.0, "new": 0.0}
    memory = {"base": 0, "new": 0}
    for label, domain, problem in pairs:
        base = run(args.base, domain, problem, args.nodes, args.timeout)
        new = run(args.new, domain, problem, args.nodes, args.timeout)
        same = base["text"] == new["text"]
        differ += not same
        void += base["hit_time"] or new["hit_time"] or base["bad_input"] or new["bad_input"]
        total["base"] += base["wall"]
        total["new"] += new["wall"]
        memory["base"] += base["peak"]
        memory["new"] += new["peak"]
        ratio = base["wall"] / new["wall"] if new["wall"] > 0 else float("nan")
        print(f"{label[:60]:60} {new['evaluated']:>9} {base['wall']:>8.2f} {new['wall']:>8.2f} "
              f"{ratio:>6.2f} {base['peak']:>8} {new['peak']:>7}  {'yes' if same else 'NO'}"
              + ("  (refused: " + new["text"].strip().splitlines()[-1][:60] + ")"
                 if new["bad_input"] else ""), flush=True)
    ratio = total["base"] / total["new"] if total["new"] > 0 else float("nan")
    mb = memory["base"] / memory["new"] if memory["new"] > 0 else float("nan")
    print(f"total: base {total['base']:.2f} s, new {total['new']:.2f} s ({ratio:.2f}x); "
          f"peak memory summed base {memory['base']} MB, new {memory['new']} MB ({mb:.2f}x); "
          f"{len(pairs) - differ} of {len(pairs)} outputs identical"
          + (f"; {void} problems void (a run reached the time limit, which is not deterministic, "
             "or refused its input)" if void else ""))
    return 1 if differ or void else 0


if __name__ == "__main__":
    sys.exit(main())
