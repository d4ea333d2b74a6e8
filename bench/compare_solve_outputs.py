#!/usr/bin/env python3
"""Compares `hierarch solve --json` of this build against another build's libraries.

A change that must not change the solution (a faster QP, a cheaper product) is checked
by solving the shipped configs under every solver with both builds' libhierarch.so and
plugins (the other build's lib/ directory on LD_LIBRARY_PATH; keep a copy of build/lib
before the change) and printing the largest relative difference of tau, qdd and the
contact wrenches, and the QP iterations of both:

    cp -a build/lib /tmp/base-lib            # before the change
    ...change, rebuild...
    python3 bench/compare_solve_outputs.py --base-lib /tmp/base-lib
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONFIGS = ["sandbox/configs/humanoid32_standing.yaml", "sandbox/configs/kuka_lwr4.yaml",
           "sandbox/scenarios/h1_ghc_controller.yaml", "sandbox/scenarios/h1_controller.yaml",
           "sandbox/scenarios/k3_controller.yaml", "sandbox/scenarios/h2a_controller.yaml",
           "sandbox/scenarios/k1_controller.yaml"]
SOLVERS = [None, "ghc", "hqp", "weighted"]


def solve(cli, config, solver, lib_dir):
    env = dict(os.environ)
    if lib_dir:
        env["LD_LIBRARY_PATH"] = lib_dir
    args = [cli, "solve", str(ROOT / config), "--json"] + (["--solver", solver] if solver else [])
    out = subprocess.run(args, capture_output=True, text=True, env=env)
    try:
        return json.loads(out.stdout)
    except json.JSONDecodeError:
        return {"error": (out.stdout + out.stderr).strip()[-160:]}


def relative_difference(a, b):
    worst = 0.0
    for key in ("tau", "qdd", "wrenches"):
        va, vb = a.get(key, []), b.get(key, [])
        if len(va) != len(vb):
            return float("inf")
        scale = max([1.0] + [abs(x) for x in va])
        worst = max([worst] + [abs(x - y) / scale for x, y in zip(va, vb)])
    return worst


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base-lib", required=True, help="the other build's lib/ directory")
    parser.add_argument("--cli", default=str(ROOT / "build/bin/hierarch"))
    args = parser.parse_args()
    worst = 0.0
    print(f"{'config':44s} {'solver':16s} {'status base/this':22s} {'iterations':12s} max rel diff")
    for config in CONFIGS:
        for solver in SOLVERS:
            base, this = solve(args.cli, config, solver, args.base_lib), solve(args.cli, config, solver, None)
            label = solver or "(config's)"
            if "error" in base or "error" in this:
                print(f"{config:44s} {label:16s} error: {base.get('error', '')} {this.get('error', '')}")
                continue
            d = relative_difference(base, this)
            worst = max(worst, d)
            status = f"{base.get('status')}/{this.get('status')}"
            its = f"{base.get('iterations')}/{this.get('iterations')}"
            print(f"{config:44s} {label:16s} {status:22s} {its:12s} {d:.2e}")
    print(f"largest relative difference: {worst:.2e}")
    return 0 if worst <= 1e-8 else 1


if __name__ == "__main__":
    sys.exit(main())
