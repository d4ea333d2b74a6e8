"""Scenario K1 from Python: the KUKA LWR4 in Bullet, GHC priority switching 2>1>3, 1>2>3, 1>3>2, 3>1>2
(sandbox/scenarios/k1_priority_switching.yaml, docs/results.md K1). Prints each phase's task errors,
averaged over its last 10% like metrics.json's steady_state_error.
Run:  PYTHONPATH=build/python /usr/bin/python3 examples/python/k1_priority_switching.py [--phase 8]"""
import argparse, pathlib
import numpy as np
import hierarch
from hierarch import sandbox

PHASES = [("2>1>3", [["elbow"], ["end_effector"], ["posture"]]), ("1>2>3", [["end_effector"], ["elbow"], ["posture"]]),
          ("1>3>2", [["end_effector"], ["posture"], ["elbow"]]), ("3>1>2", [["posture"], ["end_effector"], ["elbow"]])]
scenarios = pathlib.Path(__file__).resolve().parents[2] / "sandbox" / "scenarios"
arguments = argparse.ArgumentParser()
arguments.add_argument("--phase", type=float, default=8.0, help="seconds per hierarchy (K1: 8)")
phase = arguments.parse_args().phase
config = hierarch.load_yaml(str(scenarios / "k1_controller.yaml"))
config["robot"]["gravity"] = [0.0, 0.0, 0.0]                       # K1 runs without gravity
controller = hierarch.Controller.from_dict(config, base_dir=str(scenarios))
world = sandbox.World(controller.model, controller.model.source, period=controller.control_period, gravity=False)
state, out, dt = controller.initial_state, hierarch.CommandOutput(controller), controller.control_period
world.set_state(state)
steps, tau, failed = round(phase / dt), out.tau, 0
print("%-6s %10s %10s %10s" % ("phase", *controller.task_names))
for p, (name, levels) in enumerate(PHASES):
    errors = np.zeros((steps, controller.num_tasks))
    controller.set_hierarchy(levels, t=p * steps * dt, duration=0.0 if p == 0 else 1.0)
    for k in range(steps):
        world.read_state(state)
        failed += not controller.update_into(state, (p * steps + k) * dt, out)
        errors[k] = out.task_errors
        world.set_torques(tau)
        world.step()
    print("%-6s %10.3g %10.3g %10.3g" % (name, *errors[-steps // 10:].mean(axis=0)))
print("failed steps:", failed)
