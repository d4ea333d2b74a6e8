"""Hierarch for Python: hierarchical whole-body control (docs/python.md).

    import hierarch
    model = hierarch.Model.from_urdf("sandbox/models/kuka_lwr4.urdf")
    data = hierarch.Data(model)
    M = hierarch.crba(model, data, hierarch.neutral_configuration(model))

    controller = hierarch.Controller.from_file("sandbox/configs/kuka_lwr4.yaml")
    state = controller.initial_state
    command = controller.update(state, 0.0)      # command.tau, .qdd, .wrenches, .tasks, .status

The closed-loop sandbox (Bullet) is `hierarch.sandbox` when the build has it.
"""
from ._hierarch import *  # noqa: F401,F403  (the extension module: model, algorithms, controller, registry)
from ._hierarch import __doc__ as _extension_doc  # noqa: F401


def has_sandbox():
    """Whether this build has the Bullet sandbox (hierarch.sandbox)."""
    try:
        from . import _sandbox  # noqa: F401
    except ImportError:
        return False
    return True
