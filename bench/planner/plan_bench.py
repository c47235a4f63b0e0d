#!/usr/bin/env python3
"""Runs `ontoplan plan` over a set of problems with a time limit and prints, per problem:
solved or not, time to the first plan, makespan of the first and of the best plan, number of
actions of the best plan, peak memory (RSS of the planner process).

Problem sets: a file of `domain:problem` lines (paths relative to the file's folder, as in
../shared/benchmarks/ipc/selection.txt), or --pairs DOMAIN PROBLEM... .
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time


def run(ontoplan, domain, problem, limit, extra):
    cmd = [ontoplan, "plan", domain, problem, "--time-limit", str(limit)] + extra
    start = time.monotonic()
    with tempfile.TemporaryFile("w+") as fo, tempfile.TemporaryFile("w+") as fe:
        proc = subprocess.Popen(cmd, stdout=fo, stderr=fe, text=True)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        fo.seek(0)
        fe.seek(0)
        out, err = fo.read(), fe.read()
    wall = time.monotonic() - start
    plans = re.findall(r"^; plan: makespan ([0-9.e+-]+), metric ([^,]+), (\d+) actions", out, re.M)
    first = re.search(r"first plan at ([0-9.e+-]+) s", err)
    bug = "PLANNER BUG" in err
    return {
        "status": proc.returncode,
        "wall": wall,
        "first_time": float(first.group(1)) if first else None,
        "first": float(plans[0][0]) if plans else None,
        "best": float(plans[-1][0]) if plans else None,
        "actions": int(plans[-1][2]) if plans else None,
        "peak": usage.ru_maxrss // 1024,
        "bug": bug,
        "reason": err.strip().splitlines()[-1] if err.strip() else "",
    }


def fail(message):
    """Bad input or usage: the message on stderr, exit status 2 (as argparse's own errors)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def read_selection(path):
    """The (label, domain, problem) triples of a file of `domain:problem` lines, paths relative
    to the file's folder; the label is the domain's folder (or file) name and the problem's."""
    base = os.path.dirname(os.path.abspath(path))
    pairs = []
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        fail(f"{path}: cannot read the selection: {e.strerror}")
    for number, line in enumerate(lines, 1):
        line = line.strip()
        if line and not line.startswith("#"):
            if line.count(":") != 1:
                fail(f"{path}:{number}:1: expected domain:problem, got {line!r}")
            d, p = line.split(":")
            label = os.path.basename(os.path.dirname(d)) if os.path.basename(d) == "domain.pddl" \
                else os.path.basename(d).replace(".pddl", "")
            pairs.append((label + " " + os.path.basename(p), os.path.join(base, d),
                          os.path.join(base, p)))
    return pairs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ontoplan", required=True)
    ap.add_argument("--limit", type=float, default=20)
    ap.add_argument("--selection", help="file of domain:problem lines")
    ap.add_argument("--pairs", nargs="*", default=[], help="domain problem domain problem ...")
    ap.add_argument("--first", action="store_true", help="stop at the first plan")
    args = ap.parse_args()
    pairs = []
    if args.selection:
        pairs += [(d, p, label) for label, d, p in read_selection(args.selection)]
    for i in range(0, len(args.pairs) - 1, 2):
        pairs.append((args.pairs[i], args.pairs[i + 1], args.pairs[i + 1]))
    extra = ["--first"] if args.first else []
    print(f"{'problem':70s} {'solved':>6s} {'first s':>8s} {'first':>10s} {'best':>10s} "
          f"{'actions':>7s} {'MB':>5s}")
    solved = 0
    for d, p, label in pairs:
        r = run(args.ontoplan, d, p, args.limit, extra)
        ok = r["best"] is not None
        solved += ok
        fmt = lambda x, f: (f % x) if x is not None else "-"
        print(f"{label[-70:]:70s} {'yes' if ok else 'no':>6s} {fmt(r['first_time'], '%.3f'):>8s} "
              f"{fmt(r['first'], '%.3f'):>10s} {fmt(r['best'], '%.3f'):>10s} "
              f"{fmt(r['actions'], '%d'):>7s} {fmt(r['peak'], '%d'):>5s}"
              + ("  PLANNER BUG" if r["bug"] else "")
              + ("" if ok else "  " + r["reason"][:80]), flush=True)
    print(f"solved {solved} of {len(pairs)}")


if __name__ == "__main__":
    sys.exit(main())
