"""A Python control loop does not allocate inside the C++ step (docs/python.md, "Allocations").

The counter is tests/support/allocation_counter.cpp, preloaded (LD_PRELOAD) so that it sees every
malloc of the process; `_allocation_counter` reads it."""
import numpy as np
import pytest

import hierarch
from conftest import KUKA_URDF, SCENARIOS, requires_sandbox

counter = pytest.importorskip("_allocation_counter")
STEPS = 1000


def counted(loop):
    counter.start()
    loop()
    return counter.stop()


def test_the_counter_sees_allocations():
    # Without the preload the counter would read 0 for everything below: prove it counts.
    assert counted(lambda: np.empty(1 << 20)) >= 1


def k1_controller():
    config = hierarch.load_yaml(str(SCENARIOS / "k1_controller.yaml"))
    config["robot"]["gravity"] = [0.0, 0.0, 0.0]
    return hierarch.Controller.from_dict(config, base_dir=str(SCENARIOS))


@pytest.mark.parametrize("solver", ["ghc", "hqp", "weighted", "tsid"])
def test_update_into_allocates_nothing_in_cpp(solver):
    config = hierarch.load_yaml(str(SCENARIOS / "k1_controller.yaml"))
    controller = hierarch.Controller.from_dict(config, base_dir=str(SCENARIOS), solver=solver)
    state = controller.initial_state
    out = hierarch.CommandOutput(controller)
    times = [k * controller.control_period for k in range(STEPS)]
    controller.update_into(state, 0.0, out)  # the first call may size buffers
    controller.set_hierarchy([["end_effector"], ["elbow"], ["posture"]], times[1], 0.5)  # ramps inside the loop

    # Inside Controller::update, counted in C++ around the call alone.
    inside = [counter.count_update(controller, state, t) for t in times[1:101]]
    assert sum(inside) == 0

    # The whole Python call, against a binding of the same signature that does nothing.
    def loop():
        for t in times:
            controller.update_into(state, t, out)

    def baseline():
        for t in times:
            counter.update_into_baseline(controller, state, t, out)

    step, dispatch = counted(loop), counted(baseline)
    print(f"{solver}: update_into {step / STEPS:.2f} allocations/call, pybind11 dispatch {dispatch / STEPS:.2f}/call")
    assert step == dispatch


def test_a_closed_loop_with_the_sandbox_allocates_only_in_dispatch():
    requires_sandbox()
    from hierarch import sandbox
    controller = k1_controller()
    world = sandbox.World(controller.model, str(KUKA_URDF), period=controller.control_period, gravity=False)
    state = controller.initial_state
    world.set_state(state)
    out = hierarch.CommandOutput(controller)
    times = [k * controller.control_period for k in range(STEPS)]
    tau = out.tau  # a view, taken once: making a numpy array allocates

    def loop():
        for t in times:
            world.read_state(state)
            controller.update_into(state, t, out)
            world.set_torques(tau)
            world.step()

    loop()  # warm up (Bullet's contact caches, the first update)

    def baseline():  # the same four calls' dispatch, without their C++ bodies
        for t in times:
            counter.update_into_baseline(controller, state, t, out)
            counter.update_into_baseline(controller, state, t, out)
            counter.update_into_baseline(controller, state, t, out)
            counter.update_into_baseline(controller, state, t, out)

    per_step, dispatch = counted(loop), counted(baseline)
    print(f"closed loop: {per_step / STEPS:.2f} allocations/step, dispatch of 4 calls {dispatch / STEPS:.2f}/step")
    assert np.all(np.isfinite(tau))
    assert per_step == dispatch
