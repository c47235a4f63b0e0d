#!/usr/bin/env python3
"""An anchor planner (POPF2, OPTIC or TFD, built outside this repository) on the same instances
as ipc_suite.py, writing rows of the same columns, so that `ipc_suite.py --anchors NAME=CSV` and
compare_suites.py can put them beside ontoplan's. The binary comes from --bin or from the
environment: $POPF2 (popf3-clp, run as `popf3-clp -n`), $OPTIC (optic-clp, anytime) or $TFD
(Temporal Fast Downward's `downward` folder, whose translate, preprocess and search stages are then
run in each run's own temporary folder, or a script taking DOMAIN PROBLEM PLAN that does so;
either writes PLAN.1, PLAN.2, ...). Each run gets
--limit seconds of wall time and --memory-mb of address space; the best plan it printed by then
is checked by VAL (--val or $VAL, tolerance 0.001) and, with --ontoplan, by `ontoplan validate`.
"""
import argparse
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ipc_suite import run_all, selected, suite_arguments  # noqa: E402

# One step of a plan: "0.000: (action args) [duration]", duration optional.
STEP = re.compile(r"^\s*(\d+(?:\.\d+)?)\s*:\s*(\([^)]*\))\s*(?:\[\s*(\d+(?:\.\d+)?)\s*\])?\s*$")
PLAN_HEADER = re.compile(r"Plan found|Solution Found", re.I)  # a comment that starts a plan
UNSOLVABLE = re.compile(r"unsolvable|no solution|search stopped without finding", re.I)
ENV = {"popf2": "POPF2", "optic": "OPTIC", "tfd": "TFD"}


def makespan(steps):
    return max(float(t) + float(d or 0) for t, _, d in steps) if steps else 0.0


class StdoutPlans:
    """Plans printed on stdout (POPF2, OPTIC): a plan is a run of step lines, ended by a blank or
    any other line, or by a comment that starts the next plan (other ';' comments inside it are
    skipped); each kept with the time it was complete."""

    def __init__(self, stream, start):
        self.plans, self.text, self._start = [], [], start
        self._thread = threading.Thread(target=self._read, args=(stream,), daemon=True)
        self._thread.start()

    def _read(self, stream):
        current = []
        for line in stream:
            self.text.append(line)
            m = STEP.match(line)
            if m:
                current.append(m.groups())
                self._last_step = time.monotonic() - self._start
            elif current and (not line.lstrip().startswith(";") or PLAN_HEADER.search(line)):
                self.plans.append((time.monotonic() - self._start, current))
                current = []
        self.trailing = current  # a plan the end of the output cut: complete only on a clean exit

    def join(self, exited_by_itself):
        """The plans; the one the output ended with counts as complete on a clean exit, and
        otherwise (the limit stopped an anytime planner, whose best plan is the last it printed
        and is followed by nothing) is kept apart in `cut`, for a validator to decide."""
        self._thread.join(timeout=10)
        self.cut = None
        trailing = getattr(self, "trailing", None)
        if trailing and exited_by_itself:
            self.plans.append((time.monotonic() - self._start, trailing))
        elif trailing:
            self.cut = (self._last_step, trailing)


def file_plans(prefix, start_wall):
    """TFD's PREFIX.1, PREFIX.2, ...: each plan with the time its file was last written."""
    out, k = [], 1
    while os.path.exists(f"{prefix}.{k}"):
        with open(f"{prefix}.{k}", errors="replace") as f:
            steps = [m.groups() for m in map(STEP.match, f) if m]
        if steps:
            out.append((os.path.getmtime(f"{prefix}.{k}") - start_wall, steps))
        k += 1
    return out


# TFD's three stages in the current folder, with the search configuration of its own `tfd`
# script; `exec` leaves the search as the process the limit stops.
TFD_STAGES = ('python3 "$0/translate/translate.py" "$1" "$2" && "$0/preprocess/preprocess" < output.sas'
              ' && exec "$0/search/search" y Y a e r O 1 C 1 b p "$3" < output')


def command(planner, binary, domain, problem, plan_prefix):
    if planner == "popf2":
        return [binary, "-n", domain, problem]
    if planner == "optic":
        return [binary, domain, problem]
    if os.path.isdir(binary):
        return ["sh", "-c", TFD_STAGES, binary, domain, problem, plan_prefix]
    return [binary, domain, problem, plan_prefix]


def runnable(planner, binary):
    if planner == "tfd" and os.path.isdir(binary):
        return all(os.path.exists(os.path.join(binary, stage)) for stage in
                   ("translate/translate.py", "preprocess/preprocess", "search/search"))
    return os.access(binary, os.X_OK)


def kill(group, sig):
    try:
        os.killpg(group, sig)
    except ProcessLookupError:
        pass


def accepted(cmd, ok):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        return False
    return ok(r)


def measure(args, item):
    label, domain, problem = item
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "plan")
        limit_bytes = args.memory_mb * 1024 * 1024

        def bound():
            if limit_bytes > 0:
                resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))

        start, start_wall = time.monotonic(), time.time()
        proc = subprocess.Popen(command(args.planner, args.bin, os.path.abspath(domain),
                                        os.path.abspath(problem), prefix),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                errors="replace", cwd=tmp, start_new_session=True,
                                preexec_fn=bound)
        reader = StdoutPlans(proc.stdout, start)
        status, usage, killed = None, None, False
        while status is None:
            pid, st, ru = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                status, usage = st, ru
                break
            if time.monotonic() - start > args.limit and not killed:
                killed = True
                kill(proc.pid, signal.SIGTERM)
                threading.Timer(2, kill, (proc.pid, signal.SIGKILL)).start()
            time.sleep(0.02)
        kill(proc.pid, signal.SIGKILL)  # whatever the planner left running in its group
        wall = time.monotonic() - start
        reader.join(exited_by_itself=not killed)
        plans = file_plans(prefix, start_wall) if args.planner == "tfd" else reader.plans

        def write_plan(steps):
            with open(prefix + ".best", "w") as f:
                for t, a, d in steps:
                    f.write(f"{t}: {a}" + (f" [{d}]" if d else "") + "\n")

        def val_accepts():  # the plan last written
            return accepted([args.val, "-t", "0.001", domain, problem, prefix + ".best"],
                            lambda x: "Plan valid" in x.stdout)

        def ontoplan_accepts():
            return accepted([args.ontoplan, "validate", domain, problem, prefix + ".best"],
                            lambda x: x.returncode == 0)

        # The plan the limit may have cut off counts when a validator accepts it whole (with no
        # validator given it cannot be told from a cut one, and is left out); that verdict
        # stands for the same validator if it is the best plan.
        cut = getattr(reader, "cut", None) if args.planner != "tfd" else None
        if cut and (args.val or args.ontoplan):
            write_plan(cut[1])
            if (val_accepts() if args.val else ontoplan_accepts()):
                plans = plans + [cut]
            else:
                cut = None
        solved = bool(plans)
        ours = theirs = ""
        if solved:
            best = min(plans, key=lambda p: makespan(p[1]))[1]
            best_is_cut = cut is not None and best is cut[1]
            write_plan(best)
            if args.val:
                theirs = True if best_is_cut else val_accepts()
            if args.ontoplan:
                ours = True if best_is_cut and not args.val else ontoplan_accepts()
        text = "".join(reader.text)
        code = os.waitstatus_to_exitcode(status)
        if solved:
            state = "solved"
        elif killed:
            state = "limit"
        elif UNSOLVABLE.search(text):
            state = "unsolvable"
        elif code != 0 and re.search(r"bad_alloc|memory", text, re.I):
            state = "memory"
        else:
            state = f"error {code}"
        last = [l.strip() for l in reader.text if l.strip()][-1:] or [""]
    return {"domain": label, "problem": os.path.basename(problem), "solved": int(solved),
            "status": state, "first_time": round(plans[0][0], 3) if solved else None,
            "first_makespan": round(makespan(plans[0][1]), 3) if solved else None,
            "best_makespan": round(min(makespan(p[1]) for p in plans), 3) if solved else None,
            "actions": len(min(plans, key=lambda p: makespan(p[1]))[1]) if solved else None,
            "peak_mb": usage.ru_maxrss // 1024 if usage else None, "wall": round(wall, 2),
            "ontoplan_valid": "" if ours == "" else int(ours),
            "val_valid": "" if theirs == "" else int(theirs),
            "reason": "" if solved else last[0][:200]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--planner", required=True, choices=sorted(ENV))
    ap.add_argument("--bin", help="the planner's binary, or TFD's downward folder (default: $POPF2, $OPTIC or $TFD)")
    suite_arguments(ap)
    ap.add_argument("--memory-mb", type=int, default=8192, help="address space per run (0: no bound)")
    ap.add_argument("--ontoplan", default="", help="also check each plan with ontoplan validate")
    args = ap.parse_args()
    args.bin = os.path.abspath(args.bin or os.environ.get(ENV[args.planner], "") or "/nonexistent")
    if not runnable(args.planner, args.bin):
        print(f"no {args.planner} binary: give --bin or set ${ENV[args.planner]}", file=sys.stderr)
        return 2
    items = selected(args.suite, args.domains, args.per_domain)
    print(f"{args.planner}: {len(items)} problems, {args.limit:g} s each, {args.jobs} at a time",
          flush=True)
    rows = run_all(lambda i: measure(args, i), items, args.jobs, args.csv)
    solved = sum(r["solved"] for r in rows)
    refused = sum(1 for r in rows if r["val_valid"] == 0)
    print(f"{args.planner}: solved {solved} of {len(rows)}, VAL refuses {refused} of them")
    return 0


if __name__ == "__main__":
    sys.exit(main())
