"""The sandbox from Python: a scenario run against `hierarch sandbox run`, and a world stepped by hand."""
import json
import subprocess

import numpy as np
import pytest

import hierarch
from conftest import KUKA_URDF, SCENARIOS, cli, requires_sandbox

K1 = SCENARIOS / "k1_priority_switching.yaml"
TIMING = {"wall_time", "mean_step_time_us", "max_step_time_us", "p99_step_time_us"}


@pytest.fixture(autouse=True)
def _sandbox():
    requires_sandbox()


def test_run_scenario_gives_the_metrics_of_the_command_line(tmp_path):
    from hierarch import sandbox
    result = sandbox.run_scenario(K1, duration=1.0, out_dir=tmp_path / "py")
    assert result.failed_steps == 0 and result.plots == []
    metrics = result.metrics
    assert (metrics["scenario"], metrics["solver"], metrics["sim_time"]) == ("k1_priority_switching", "ghc", 1.0)
    assert metrics["min_obstacle_distance"] >= 0.019 and metrics["max_abs_joint_velocity"] <= 1.001
    subprocess.run([cli(), "sandbox", "run", str(K1), "--duration", "1", "--out", str(tmp_path / "cli"), "--no-plots"],
                   check=True, capture_output=True)
    reference = json.loads((tmp_path / "cli" / "metrics.json").read_text())
    assert metrics.keys() == reference.keys()
    for key in metrics.keys() - TIMING:
        assert metrics[key] == reference[key], key
    assert result.events[0][1].startswith("hierarchy")


def test_a_bad_scenario_is_a_config_error(tmp_path):
    from hierarch import sandbox
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ncontroller: %s\nduraton: 3\n" % (SCENARIOS / "k1_controller.yaml"))
    with pytest.raises(hierarch.ConfigError, match=r"bad.yaml:\d+: .*'duraton'"):
        sandbox.run_scenario(bad)


def test_step_a_world_and_a_controller_from_python():
    from hierarch import sandbox
    config = hierarch.load_yaml(str(SCENARIOS / "k1_controller.yaml"))
    config["robot"]["gravity"] = [0.0, 0.0, 0.0]
    controller = hierarch.Controller.from_dict(config, base_dir=str(SCENARIOS))
    model = controller.model
    world = sandbox.World(model, str(KUKA_URDF), period=controller.control_period, gravity=False)
    state = controller.initial_state
    world.set_state(state)
    out = hierarch.CommandOutput(controller)
    start = None
    for k in range(300):
        world.read_state(state)
        assert controller.update_into(state, k * controller.control_period, out)
        start = out.task_errors[0] if start is None else start
        world.set_torques(out.tau)
        world.step()
    assert world.time == pytest.approx(0.3)
    assert out.task_errors[0] < start  # the end effector moved towards its target
    world.read_state(state)
    data = hierarch.Data(model)
    hierarch.forward_kinematics(model, data, state.q)
    np.testing.assert_allclose(world.link_pose("lwr_ee"), hierarch.frame_placement(model, data, "lwr_ee"), atol=1e-9)
    with pytest.raises(ValueError, match=r"tau: expected 7 numbers \(model.num_actuated\), got 2"):
        world.set_torques([1.0, 2.0])
