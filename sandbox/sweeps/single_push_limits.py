#!/usr/bin/env python3
"""Single-push limits of a balancing controller, per horizontal direction.

For each solver and each of the 8 directions of metrics.json's
`push_largest_survived_per_direction` (+x, +x+y, +y, -x+y, -x, -x-y, -y, +x-y),
bisects the size of ONE push given to the robot standing still: each trial is
`hierarch sandbox run SCENARIO --solver S --duration D` with the scenario's
pushes replaced by a single one at t = AT (its `pushes.list`; a `pushes.random`
sequence is moved past the end of the run), judged as the scenario judges its
pushes (no fall, every step solved as posed, no foot slip over the limit:
metrics.json's `pushes_survived`). The bisection starts from [LOW, HIGH]
(LOW taken as survived, HIGH as not, neither run), so after STEPS trials the
sizes lie on a grid of (HIGH - LOW) / 2^STEPS.

Unlike the scenario's own 600-s random sequence, whose "largest survived per
direction" is the largest push its draws happened to put in a direction before
the first fall, these limits are a property of the controller alone.

Prints a Markdown table (largest survived / smallest not survived, N s) and
writes OUT/limits.json; every trial's run stays in OUT/<solver>/<direction>/<k>.

  sandbox/sweeps/single_push_limits.py [--scenario sandbox/scenarios/h5_pushes.yaml]
      [--solvers tsid,hqp,weighted,ghc] [--directions +x,-x,...] [--range 0.5 8.0]
      [--steps 6] [--at 1.0] [--duration 3.0] [--jobs 2] [--hierarch build/bin/hierarch]
      [--out sandbox-out/single_push_limits] [--set PATH=VALUE ...]

--set is passed to every trial (`hierarch sandbox run --set`: a variant of the
scenario or its controller, e.g. --set controller.tasks.2.weight=1).

docs/results.md (H5, "Single-push limits") gives the command and its table.
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DIRECTIONS = ["+x", "+x+y", "+y", "-x+y", "-x", "-x-y", "-y", "+x-y"]  # sector k: k * 45 degrees


class TrialError(RuntimeError):
    pass


def trial(args, solver, direction, size, index):
    """Runs one push of `size` N s towards `direction`; True when survived."""
    angle = math.radians(45.0 * DIRECTIONS.index(direction))
    impulse = [size * math.cos(angle), size * math.sin(angle), 0.0]
    out = os.path.join(args.out, solver, direction, str(index))
    command = [args.hierarch, "sandbox", "run", args.scenario, "--solver", solver, "--duration", repr(args.duration),
               "--out", out, "--no-plots", "--no-replay",
               "--set", "scenario.pushes.list=[{at: %r, impulse: [%.17g, %.17g, 0]}]" % (args.at, impulse[0], impulse[1])]
    if args.has_random:
        command += ["--set", "scenario.pushes.random.start=%r" % (args.duration + 1.0)]
    for assignment in args.set:
        command += ["--set", assignment]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    metrics_path = os.path.join(out, "metrics.json")
    if not os.path.exists(metrics_path):
        raise TrialError("%s (exit %d): %s" % (" ".join(command), done.returncode, done.stderr.strip()[-400:]))
    with open(metrics_path) as f:
        metrics = json.load(f)
    if metrics.get("pushes_judged") != 1:
        raise TrialError("%s: judged %r pushes, expected 1 (is t = %g within the run?)" %
                         (metrics_path, metrics.get("pushes_judged"), args.at))
    return metrics.get("pushes_survived") == 1


def bisect(args, solver, direction):
    """(largest survived, smallest not survived, trials): the bisection's ends."""
    low, high = args.range
    trials = []
    for k in range(args.steps):
        size = 0.5 * (low + high)
        survived = trial(args, solver, direction, size, k)
        trials.append({"size": size, "survived": survived})
        if survived:
            low = size
        else:
            high = size
    survived_any = any(t["survived"] for t in trials)
    failed_any = any(not t["survived"] for t in trials)
    return {"largest_survived": low if survived_any else None,
            "smallest_not_survived": high if failed_any else None,
            "trials": trials}


def table(results, solvers, directions, low, high):
    def cell(r):
        s = "%.2f" % r["largest_survived"] if r["largest_survived"] is not None else "< %.2f" % low
        f = "%.2f" % r["smallest_not_survived"] if r["smallest_not_survived"] is not None else "> %.2f" % high
        return "%s / %s" % (s, f)
    lines = ["| solver | " + " | ".join(d.replace("-", "−") for d in directions) + " |",
             "|---|" + "---:|" * len(directions)]
    for s in solvers:
        lines.append("| %s | " % s + " | ".join(cell(results[s][d]) for d in directions) + " |")
    return "\n".join(lines)


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default=os.path.join(ROOT, "sandbox", "scenarios", "h5_pushes.yaml"))
    p.add_argument("--solvers", default="tsid,hqp,weighted,ghc")
    p.add_argument("--directions", default=",".join(DIRECTIONS))
    p.add_argument("--range", nargs=2, type=float, default=[0.5, 8.0], metavar=("LOW", "HIGH"))
    p.add_argument("--steps", type=int, default=6)
    p.add_argument("--at", type=float, default=1.0)
    p.add_argument("--duration", type=float, default=3.0)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--hierarch", default=os.path.join(ROOT, "build", "bin", "hierarch"))
    p.add_argument("--out", default=os.path.join(ROOT, "sandbox-out", "single_push_limits"))
    p.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                   help="passed to every trial's `hierarch sandbox run` (a controller variant, e.g. "
                        "controller.tasks.2.weight=1); repeatable")
    args = p.parse_args(argv)
    args.solvers = [s for s in args.solvers.split(",") if s]
    args.directions = [d for d in args.directions.split(",") if d]
    bad = [d for d in args.directions if d not in DIRECTIONS]
    if bad:
        p.error("unknown direction(s) %s; known: %s" % (", ".join(bad), ", ".join(DIRECTIONS)))
    low, high = args.range
    if not (0.0 <= low < high) or args.steps < 1 or args.jobs < 1 or not (0.0 <= args.at < args.duration):
        p.error("need 0 <= LOW < HIGH, --steps >= 1, --jobs >= 1 and 0 <= --at < --duration")
    if not os.access(args.hierarch, os.X_OK):
        p.error("no hierarch binary at %s (build first, or give --hierarch)" % args.hierarch)
    try:
        with open(args.scenario) as f:
            text = f.read()
    except OSError as e:
        p.error("cannot read the scenario: %s" % e)
    if not re.search(r"^\s*pushes\s*:", text, re.M):
        p.error("%s has no 'pushes' block (its frame, duration and judge are used)" % args.scenario)
    args.has_random = re.search(r"\brandom\s*:", text) is not None
    return args


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    os.makedirs(args.out, exist_ok=True)
    results = {s: {} for s in args.solvers}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {(s, d): pool.submit(bisect, args, s, d) for s in args.solvers for d in args.directions}
        try:
            for (s, d), future in futures.items():
                results[s][d] = future.result()
        except TrialError as e:
            for future in futures.values():
                future.cancel()
            print("single_push_limits.py: %s" % e, file=sys.stderr)
            return 2
    report = {"scenario": os.path.relpath(args.scenario, ROOT), "range": args.range, "steps": args.steps,
              "at": args.at, "duration": args.duration, "directions": args.directions, "set": args.set,
              "results": results}
    with open(os.path.join(args.out, "limits.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(table(results, args.solvers, args.directions, *args.range))
    return 0


if __name__ == "__main__":
    sys.exit(main())
