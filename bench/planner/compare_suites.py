#!/usr/bin/env python3
"""Planners side by side on one suite: NAME=CSV files of ipc_suite.py's or anchor_suite.py's
rows, the problems the first file covers. Per domain and for each planner the coverage (solved
with a plan no validator refused) and the IPC quality score (the sum over its solved problems of
the best known makespan over its own, the best known taken over every file given). Prints a
Markdown table; --only-common keeps the problems every file has a row for.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ipc_suite import read_rows, valid_makespan  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="NAME=CSV, the first one's problems are the suite")
    ap.add_argument("--only-common", action="store_true")
    args = ap.parse_args()
    runs = []
    for spec in args.runs:
        name, path = spec.split("=", 1)
        runs.append((name, {(r["domain"], r["problem"]): r for r in read_rows(path)}))
    keys = list(runs[0][1])
    if args.only_common:
        keys = [k for k in keys if all(k in rows for _, rows in runs)]
    best = {}
    for k in keys:
        found = [m for _, rows in runs if k in rows for m in [valid_makespan(rows[k])] if m is not None]
        if found:
            best[k] = min(found)
    domains = sorted({d for d, _ in keys})
    names = [n for n, _ in runs]
    print("| domain | problems | " + " | ".join(f"{n} solved / quality" for n in names) + " |")
    print("|---|---|" + "---|" * len(names))
    totals = {n: [0, 0.0] for n in names}
    for d in domains:
        ks = [k for k in keys if k[0] == d]
        cells = []
        for n, rows in runs:
            solved, quality = 0, 0.0
            for k in ks:
                m = valid_makespan(rows[k]) if k in rows else None
                if m is not None:
                    solved += 1
                    quality += best[k] / m if m > 0 else 1.0
            totals[n][0] += solved
            totals[n][1] += quality
            cells.append(f"{solved} / {quality:.2f}")
        print(f"| {d} | {len(ks)} | " + " | ".join(cells) + " |")
    print(f"| total | {len(keys)} | " +
          " | ".join(f"{totals[n][0]} / {totals[n][1]:.2f}" for n in names) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
