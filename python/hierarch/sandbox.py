"""The Bullet sandbox from Python (docs/python.md, docs/sandbox.md).

    from hierarch import sandbox
    result = sandbox.run_scenario("sandbox/scenarios/k1_priority_switching.yaml", duration=3)
    result.metrics["min_obstacle_distance"]

or step a world and a controller yourself:

    world = sandbox.World(controller.model, urdf_path, period=controller.control_period, gravity=False)
    world.set_state(state)
    for k in range(n):
        world.read_state(state)
        controller.update_into(state, k * dt, out)
        world.set_torques(out.tau)
        world.step()
"""
import json

try:
    from ._sandbox import DynamicsOracle, World, run_scenario_files
except ImportError as error:  # a build configured with -DHIERARCH_BUILD_SANDBOX=OFF
    raise ImportError("hierarch.sandbox: this build of Hierarch has no sandbox "
                      "(configure with -DHIERARCH_BUILD_SANDBOX=ON and Bullet installed)") from error

__all__ = ["DynamicsOracle", "World", "RunResult", "run_scenario"]


class RunResult:
    """A closed-loop run: its metrics (metrics.json as a dict) and where its files are."""

    def __init__(self, files):
        self.out_dir = files.out_dir
        self.log_csv = files.log_csv
        self.events_csv = files.events_csv
        self.metrics_json = files.metrics_json
        self.plots = list(files.plots)
        self.events = list(files.events)
        self.failed_steps = files.failed_steps
        self.first_failure = files.first_failure
        with open(self.metrics_json, encoding="utf-8") as f:
            self.metrics = json.load(f)

    def __repr__(self):
        return "<hierarch.sandbox.RunResult %s (%s), %d failed steps, %s>" % (
            self.metrics.get("scenario"), self.metrics.get("solver"), self.failed_steps, self.out_dir)


def run_scenario(path, solver=None, out_dir=None, duration=None, plots=False):
    """Runs a scenario file in closed loop (as `hierarch sandbox run`) and returns a RunResult.

    solver overrides the controller's solver type, duration (s) the scenario's; out_dir defaults to
    sandbox-out/<scenario name>; plots draws the gnuplot PNGs. Raises ConfigError (file:line) or
    ModelError for a bad scenario."""
    files = run_scenario_files(str(path), solver or "", str(out_dir) if out_dir else "",
                               float(duration) if duration is not None else -1.0, bool(plots))
    return RunResult(files)
