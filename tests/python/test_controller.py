"""The Controller through the bindings: construction, one step against `hierarch solve --json`,
the run-time hierarchy, update_into, and errors as Python exceptions."""
import json
import subprocess

import numpy as np
import pytest

import hierarch
from conftest import CONFIGS, SCENARIOS, cli

KUKA = CONFIGS / "kuka_lwr4.yaml"
HUMANOID = CONFIGS / "humanoid32_standing.yaml"
K1 = SCENARIOS / "k1_controller.yaml"


def solve_json(config, solver=None):
    args = [cli(), "solve", str(config), "--json"] + (["--solver", solver] if solver else [])
    run = subprocess.run(args, capture_output=True, text=True)
    assert run.returncode in (0, 1), run.stderr
    return json.loads(run.stdout)


@pytest.mark.parametrize("config,solver", [(KUKA, None), (KUKA, "ghc"), (KUKA, "hqp"), (HUMANOID, None),
                                           (HUMANOID, "tsid")])
def test_one_step_matches_hierarch_solve_json(config, solver):
    controller = hierarch.Controller.from_file(str(config), solver=solver)
    command = controller.update(controller.initial_state, 0.0)
    reference = solve_json(config, solver)
    assert command.status == reference["status"]
    assert np.all(np.isfinite(command.tau)) and command.tau.shape == (controller.num_actuated,)
    for key in ("tau", "qdd", "wrenches"):
        expected = np.array(reference[key])
        scale = max([1.0] + list(np.abs(expected)))
        np.testing.assert_allclose(getattr(command, key), expected, rtol=0, atol=1e-9 * scale)
    assert [t.name for t in command.tasks] == [t["name"] for t in reference["tasks"]]
    for mine, theirs in zip(command.tasks, reference["tasks"]):
        assert mine.level == theirs["level"]
        assert mine.error == pytest.approx(theirs["error"], rel=1e-9, abs=1e-12)
        assert mine.residual == pytest.approx(theirs["residual"], rel=1e-6, abs=1e-9)
    assert controller.warnings == reference["warnings"]


def test_from_dict_builds_the_same_controller_as_the_file():
    config = hierarch.load_yaml(str(HUMANOID))
    assert config["robot"]["base"] == "floating" and config["tasks"][0]["kp"] == 30
    from_dict = hierarch.Controller.from_dict(config, base_dir=str(CONFIGS))
    from_file = hierarch.Controller.from_file(str(HUMANOID))
    a = from_dict.update(from_dict.initial_state, 0.0)
    b = from_file.update(from_file.initial_state, 0.0)
    np.testing.assert_array_equal(a.tau, b.tau)
    np.testing.assert_array_equal(a.wrenches, b.wrenches)
    assert from_dict.contact_names == ["left_foot", "right_foot"] and from_dict.num_wrenches == 12


def test_update_into_writes_the_same_numbers_as_update():
    controller = hierarch.Controller.from_file(str(K1))
    state = controller.initial_state
    out = hierarch.CommandOutput(controller)
    tau_view = out.tau
    assert controller.update_into(state, 0.0, out) is True
    command = controller.last_command
    np.testing.assert_array_equal(tau_view, command.tau)  # the view saw the write
    np.testing.assert_array_equal(out.qdd, command.qdd)
    np.testing.assert_array_equal(out.task_errors, [t.error for t in command.tasks])
    assert out.status == "optimal" and out.iterations == command.iterations


def test_priority_switch_changes_levels_and_ramps_the_alphas():
    controller = hierarch.Controller.from_file(str(K1))
    state = controller.initial_state
    assert controller.levels() == [["elbow"], ["end_effector"], ["posture"]]
    assert controller.has_priority_matrix
    controller.update(state, 0.0)
    assert controller.priority("elbow", "end_effector") == 0.0  # elbow on top: not projected
    controller.set_hierarchy([["end_effector"], ["elbow"], ["posture"]], t=0.001, duration=1.0)
    assert controller.levels() == [["end_effector"], ["elbow"], ["posture"]]
    assert controller.priority_target("elbow", "end_effector") == 1.0
    dt = controller.control_period
    alphas = {}
    for k in range(1, 1201):
        assert controller.update(state, k * dt).solved
        alphas[k] = controller.priority("elbow", "end_effector")
    assert alphas[501] == pytest.approx(0.5, abs=1e-9)  # the cosine ramp's midpoint
    assert alphas[1200] == 1.0
    assert controller.last_priority_change("elbow") == pytest.approx(1.001)


def test_delete_insert_and_new_tasks():
    controller = hierarch.Controller.from_file(str(K1))
    state = controller.initial_state
    dt = controller.control_period
    controller.update(state, 0.0)
    controller.delete_task("elbow", t=dt, duration=0.1)
    for k in range(1, 150):
        controller.update(state, k * dt)
    assert controller.is_deleted("elbow")
    controller.insert_task("elbow", t=150 * dt, duration=0.1)
    for k in range(150, 300):
        controller.update(state, k * dt)
    assert not controller.is_deleted("elbow")
    extra = {"name": "tool_height", "type": "cartesian", "frame": "lwr_ee", "mode": "position",
             "target": np.array([-0.6, 0.0, 0.5]), "kp": 10.0, "selection": [0, 0, 1]}
    controller.insert_task(extra, level=-1, t=300 * dt, duration=0.1)
    assert controller.task_names[-1] == "tool_height" and controller.levels()[-1] == ["tool_height"]
    task = controller.task("tool_height")
    assert (task.type, task.dimension, task.full_dimension, task.target_size) == ("cartesian", 1, 3, 3)
    np.testing.assert_array_equal(task.target, [-0.6, 0.0, 0.5])
    assert controller.update(state, 300 * dt).tasks[-1].name == "tool_height"


def test_ramp_target_and_weight_reach_their_values():
    controller = hierarch.Controller.from_file(str(KUKA))
    state = controller.initial_state
    controller.update(state, 0.0)
    controller.ramp_target("end_effector", [0.4, 0.1, 0.6], t=0.001, duration=0.01)
    controller.ramp_weight("elbow", 0.5, t=0.001, duration=0.01)
    for k in range(1, 13):
        controller.update(state, k * 0.001)
    np.testing.assert_allclose(controller.task("end_effector").target, [0.4, 0.1, 0.6], atol=1e-15)
    assert controller.task("elbow").weight == pytest.approx(0.5)


def test_bad_input_raises_python_exceptions_with_the_cpp_message():
    with pytest.raises(hierarch.ConfigError, match="cannot open the file"):
        hierarch.Controller.from_file("/nowhere/config.yaml")
    config = hierarch.load_yaml(str(KUKA))
    config["tasks"][0]["type"] = "cartesain"
    with pytest.raises(hierarch.ConfigError,
                       match=r"task 'end_effector': key 'type': unknown task type 'cartesain' \(did you mean 'cartesian'\?\)"):
        hierarch.Controller.from_dict(config, base_dir=str(CONFIGS))
    config["tasks"][0]["type"] = "cartesian"
    config["tasks"][0]["kp"] = {1, 2}
    with pytest.raises(TypeError, match=r"tasks\[0\].kp: cannot be written as YAML \(set\)"):
        hierarch.Controller.from_dict(config, base_dir=str(CONFIGS))
    controller = hierarch.Controller.from_file(str(K1))
    with pytest.raises(hierarch.ConfigError, match=r"no task 'elbw' \(did you mean 'elbow'\?\); known tasks"):
        controller.set_hierarchy([["end_effector"], ["elbw"], ["posture"]], 0.0, 1.0)
    with pytest.raises(hierarch.ConfigError, match="task 'posture' is in no level"):
        controller.set_hierarchy([["end_effector"], ["elbow"]], 0.0, 1.0)
    with pytest.raises(ValueError, match=r"task 'end_effector' \(cartesian\): target: expected 3 finite numbers, got 2"):
        controller.task("end_effector").target = [0.1, 0.2]
    with pytest.raises(hierarch.ConfigError):
        controller.ramp_target("end_effector", [1.0], 0.0, 1.0)
    with pytest.raises(hierarch.ConfigError, match="no task 'nope'"):
        controller.task("nope")


def test_a_bad_state_is_a_status_not_a_crash():
    controller = hierarch.Controller.from_file(str(KUKA))
    command = controller.update(hierarch.RobotState(np.zeros(3), np.zeros(3)), 0.0)
    assert command.status == "invalid-state" and not command.solved
    assert np.all(command.tau == 0.0) and command.message == "state has the wrong size or a non-finite entry"
    state = controller.initial_state
    state.v[:] = np.nan
    assert controller.update(state, 0.0).status == "invalid-state"


def test_output_buffers_of_another_task_list_are_refused():
    controller = hierarch.Controller.from_file(str(K1))
    out = hierarch.CommandOutput(controller)
    controller.remove_task("posture")
    with pytest.raises(ValueError, match="out: made for another task list"):
        controller.update_into(controller.initial_state, 0.0, out)


def test_state_views_write_through():
    controller = hierarch.Controller.from_file(str(KUKA))
    state = controller.initial_state
    q = state.q
    q[:] = 0.1
    np.testing.assert_array_equal(state.q, np.full(7, 0.1))
    state.v = np.ones(7)
    assert state.v.sum() == 7.0
