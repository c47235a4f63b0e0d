#!/usr/bin/env python3
"""The planner on whole temporal suites: every instance of every domain under --suite (such as
../shared/benchmarks/ipc: a folder with domain.pddl and instances/, or domain/domain.pddl and
problems/), each with a time limit, one CSV row per problem (solved, time to the first plan,
first and best makespan, actions, peak memory, whether `ontoplan validate` and, with --val or
$VAL, VAL at tolerance 0.001 accept the plan), then a summary per domain: coverage and the IPC
quality score, the sum over solved problems of the best known makespan over ours; the best known
is the best of this run and of the --anchors CSVs (the same columns, one file per planner).
"""
import argparse
import concurrent.futures
import csv
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plan_bench import run  # noqa: E402

COLUMNS = ["domain", "problem", "solved", "status", "first_time", "first_makespan",
           "best_makespan", "actions", "peak_mb", "wall", "ontoplan_valid", "val_valid", "reason"]


def natural(path):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", os.path.basename(path))]


def instances(suite):
    """(domain label, domain file, problem file) of every instance, domains in name order."""
    out = []
    for root, dirs, files in sorted(os.walk(suite)):
        dirs.sort()
        if "domain.pddl" in files and "instances" in dirs:
            domain, folder = os.path.join(root, "domain.pddl"), os.path.join(root, "instances")
        elif "domain" in dirs and "problems" in dirs:
            domain, folder = os.path.join(root, "domain", "domain.pddl"), os.path.join(root, "problems")
        else:
            continue
        problems = sorted((os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".pddl")),
                          key=natural)
        out += [(os.path.relpath(root, suite), domain, p) for p in problems]
    return out


def suite_arguments(ap):
    """The options every suite driver takes: which instances, how long, how many at once."""
    ap.add_argument("--suite", required=True, help="folder of domains (../shared/benchmarks/ipc)")
    ap.add_argument("--limit", type=float, default=60, help="seconds per problem (default 60)")
    ap.add_argument("--jobs", type=int, default=1, help="problems run at once (default 1)")
    ap.add_argument("--csv", help="write the rows here")
    ap.add_argument("--domains", default="", help="only domains whose label matches this regex")
    ap.add_argument("--per-domain", type=int, default=0, help="only the first N instances of each")
    ap.add_argument("--val", default=os.environ.get("VAL", ""), help="VAL's Validate ($VAL)")


def selected(suite, domains, per_domain):
    """The instances of `suite` whose domain label matches the regex `domains`, the first
    `per_domain` of each domain (0: all)."""
    items = [i for i in instances(suite) if re.search(domains, i[0])]
    if not per_domain:
        return items
    kept, count = [], {}
    for i in items:
        count[i[0]] = count.get(i[0], 0) + 1
        if count[i[0]] <= per_domain:
            kept.append(i)
    return kept


def run_all(measure_one, items, jobs, csv_path):
    """Rows of every item, `jobs` at a time, each printed as it comes; written to csv_path."""
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for row in pool.map(measure_one, items):
            rows.append(row)
            print(",".join(str(row[c]) if row[c] is not None else "" for c in COLUMNS), flush=True)
    if csv_path:
        with open(csv_path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            w.writerows(rows)
    return rows


def accepted(cmd, ok):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    return ok(r)


def measure(args, item):
    label, domain, problem = item
    with tempfile.TemporaryDirectory() as tmp:
        plan = os.path.join(tmp, "plan")
        r = run(args.ontoplan, domain, problem, args.limit, ["-o", plan])
        solved = r["best"] is not None and os.path.exists(plan)
        ours = theirs = ""
        if solved:
            ours = accepted([args.ontoplan, "validate", domain, problem, plan],
                            lambda x: x.returncode == 0)
            if args.val:
                theirs = accepted([args.val, "-t", "0.001", domain, problem, plan],
                                  lambda x: "Plan valid" in x.stdout)
    status = {0: "solved", 2: "unsolvable", 3: "limit"}.get(r["status"], "error %d" % r["status"])
    return {"domain": label, "problem": os.path.basename(problem), "solved": int(solved),
            "status": status if not r["bug"] else status + " PLANNER BUG",
            "first_time": r["first_time"], "first_makespan": r["first"],
            "best_makespan": r["best"], "actions": r["actions"], "peak_mb": r["peak"],
            "wall": round(r["wall"], 2), "ontoplan_valid": "" if not solved else int(ours),
            "val_valid": "" if theirs == "" else int(theirs),
            "reason": "" if solved else r["reason"][:200]}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def valid_makespan(row):
    """The row's best makespan when its plan counts (solved, and no validator refused it)."""
    if str(row.get("solved", "0")) != "1" or not row.get("best_makespan"):
        return None
    if any(str(row.get(k, "")) == "0" for k in ("ontoplan_valid", "val_valid")):
        return None
    return float(row["best_makespan"])


def summary(rows, anchors):
    best = {}
    for r in rows + [a for rs in anchors.values() for a in rs]:
        m = valid_makespan(r)
        key = (r["domain"], r["problem"])
        if m is not None and (key not in best or m < best[key]):
            best[key] = m
    table = {}
    for r in rows:
        d = table.setdefault(r["domain"], [0, 0, 0.0])
        d[0] += 1
        m = valid_makespan(r)
        if m is not None:
            d[1] += 1
            d[2] += best[(r["domain"], r["problem"])] / m if m > 0 else 1.0
    print(f"{'domain':66s} {'problems':>8s} {'solved':>6s} {'quality':>8s}")
    total = [0, 0, 0.0]
    for name, (n, s, q) in sorted(table.items()):
        print(f"{name[-66:]:66s} {n:8d} {s:6d} {q:8.2f}")
        total = [total[0] + n, total[1] + s, total[2] + q]
    print(f"{'total':66s} {total[0]:8d} {total[1]:6d} {total[2]:8.2f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ontoplan", required=True)
    suite_arguments(ap)
    ap.add_argument("--anchors", nargs="*", default=[], help="NAME=CSV of another planner's rows")
    args = ap.parse_args()
    items = selected(args.suite, args.domains, args.per_domain)
    print(f"{len(items)} problems, {args.limit:g} s each, {args.jobs} at a time", flush=True)
    rows = run_all(lambda i: measure(args, i), items, args.jobs, args.csv)
    anchors = {}
    for a in args.anchors:
        name, path = a.split("=", 1)
        anchors[name] = read_rows(path)
    summary(rows, anchors)
    bad = [r for r in rows if r["ontoplan_valid"] == 0 or r["val_valid"] == 0 or "BUG" in r["status"]]
    for r in bad:
        print(f"INVALID or planner bug: {r['domain']} {r['problem']} ({r['status']})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
