"""Frames declared in a config (or added to a model) and URDF <mimic> joints, from Python."""
import numpy as np
import pytest

import hierarch
from conftest import KUKA_URDF

GRIPPER = """<robot name="gripper">
  <link name="world"/>
  <link name="palm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger_a"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger_b"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="fix" type="fixed"><parent link="world"/><child link="palm"/></joint>
  <joint name="a" type="prismatic"><parent link="palm"/><child link="finger_a"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/></joint>
  <joint name="b" type="prismatic"><parent link="palm"/><child link="finger_b"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/><mimic joint="a" multiplier="-1"/></joint>
</robot>"""


def arm_config(frames):
    return {"robot": {"urdf": str(KUKA_URDF), "base": "fixed"}, "frames": frames,
            "tasks": [{"name": "tip", "type": "cartesian", "frame": "tool_tip", "target": [0.4, 0.1, 0.5]}],
            "solver": {"type": "weighted"}}


def test_added_frame_sits_at_its_offset():
    model = hierarch.Model.from_urdf(str(KUKA_URDF))
    index = model.add_frame("tool_tip", "lwr_ee", xyz=[0.0, 0.0, 0.12], rpy=[0.0, np.pi / 2, 0.0])
    assert model.frame_names[index] == "tool_tip"
    data = hierarch.Data(model)
    q = np.linspace(-0.5, 0.7, 7)
    hierarch.forward_kinematics(model, data, q)
    ee = hierarch.frame_placement(model, data, "lwr_ee")
    offset = np.eye(4)
    offset[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]  # Ry(pi/2)
    offset[2, 3] = 0.12
    np.testing.assert_allclose(hierarch.frame_placement(model, data, "tool_tip"), ee @ offset, atol=1e-14)
    with pytest.raises(hierarch.ModelError, match=r"unknown parent link 'lwr_e' \(did you mean 'lwr_ee'\?\)"):
        model.add_frame("other", "lwr_e")
    with pytest.raises(hierarch.ModelError, match="already has a frame of that name"):
        model.add_frame("tool_tip", "lwr_ee")


def test_config_frames_are_resolved_by_the_tasks():
    controller = hierarch.Controller.from_dict(arm_config([{"name": "tool_tip", "parent": "lwr_ee", "xyz": [0, 0, 0.12]}]))
    assert "tool_tip" in controller.model.frame_names
    assert controller.update(controller.initial_state, 0.0).solved
    with pytest.raises(hierarch.ConfigError,
                       match=r"frame 'tool_tip': key 'parent': unknown parent link 'lwr_e' \(did you mean 'lwr_ee'\?\)"):
        hierarch.Controller.from_dict(arm_config([{"name": "tool_tip", "parent": "lwr_e"}]))


def test_mimic_joints_are_refused_unless_made_independent():
    with pytest.raises(hierarch.ModelError, match=r"1 mimic joint \('b' mimics 'a' \(multiplier -1, offset 0\)\)"):
        hierarch.Model.from_urdf_string(GRIPPER)
    model = hierarch.Model.from_urdf_string(GRIPPER, mimic_joints="independent")
    assert (model.nv, model.num_actuated) == (2, 2)
