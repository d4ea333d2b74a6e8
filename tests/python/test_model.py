"""The model, Data and the rigid-body algorithms through the bindings."""
import json
import subprocess

import numpy as np
import pytest

import hierarch
from conftest import HUMANOID_URDF, KUKA_URDF, cli, requires_sandbox


def random_state(model, rng, seed=3):
    q = hierarch.random_configuration(model, seed)
    v = rng.standard_normal(model.nv)
    return q, v


def test_fixed_and_floating_base(kuka, humanoid):
    arm, _ = kuka
    assert (arm.base, arm.nq, arm.nv, arm.num_actuated, arm.actuated_offset) == ("fixed", 7, 7, 7, 0)
    assert arm.has_frame("lwr_ee") and arm.frame_names[arm.frame_index("lwr_ee")] == "lwr_ee"
    body, _ = humanoid
    assert body.base == "floating"
    assert body.nq == body.nv + 1 and body.num_actuated == body.nv - 6 and body.actuated_offset == 6
    assert body.velocity_names[:3] == ["base_vx", "base_vy", "base_vz"]
    fixed = hierarch.Model.from_urdf(str(HUMANOID_URDF), base="fixed")
    assert fixed.nv == body.nv - 6


def test_bad_input_raises_with_the_cpp_message(kuka):
    with pytest.raises(hierarch.ModelError, match="/nowhere/robot.urdf: cannot open the file"):
        hierarch.Model.from_urdf("/nowhere/robot.urdf")
    model, data = kuka
    with pytest.raises(hierarch.ModelError, match="did you mean 'lwr_ee'"):
        model.frame_index("lwr_eee")
    with pytest.raises(ValueError, match=r"q: expected 7 numbers \(model.nq\), got 3"):
        hierarch.crba(model, data, np.zeros(3))
    with pytest.raises(ValueError, match="base: expected 'auto', 'fixed' or 'floating', got 'flying'"):
        hierarch.Model.from_urdf(str(KUKA_URDF), base="flying")
    other = hierarch.Data(hierarch.Model.from_urdf(str(HUMANOID_URDF)))
    with pytest.raises(ValueError, match="data: made for another model"):
        hierarch.crba(model, other, np.zeros(7))
    with pytest.raises(IndexError, match="frame index 99 out of range"):
        hierarch.frame_placement(model, data, 99)


@pytest.mark.parametrize("which", ["kuka", "humanoid"])
def test_crba_is_symmetric_positive_definite_and_matches_bullet(which, kuka, humanoid, rng):
    model, data = kuka if which == "kuka" else humanoid
    q, _ = random_state(model, rng)
    M = hierarch.crba(model, data, q)
    assert M.shape == (model.nv, model.nv)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12)
    assert np.linalg.eigvalsh(M).min() > 0
    requires_sandbox()
    from hierarch import sandbox
    urdf = str(KUKA_URDF if which == "kuka" else HUMANOID_URDF)
    reference = sandbox.DynamicsOracle(model, urdf).mass_matrix(q)
    assert np.abs(M - reference).max() <= 1e-8 * np.abs(reference).max()


def test_rnea_at_rest_is_gravity(kuka, humanoid, rng):
    for model, data in (kuka, humanoid):
        q, _ = random_state(model, rng)
        zero = np.zeros(model.nv)
        tau = hierarch.rnea(model, data, q, zero, zero).copy()
        np.testing.assert_allclose(tau, hierarch.generalized_gravity(model, data, q), rtol=0, atol=1e-12)
        np.testing.assert_allclose(tau, hierarch.nonlinear_effects(model, data, q, zero), rtol=0, atol=1e-12)
    # Floating base at the identity orientation: the base force holds the robot's weight.
    model, data = humanoid
    q = hierarch.neutral_configuration(model)
    g = hierarch.generalized_gravity(model, data, q)
    assert g[2] == pytest.approx(model.total_mass() * 9.81, rel=1e-12)
    np.testing.assert_allclose(g[:2], 0.0, atol=1e-12)


def test_rnea_columns_and_forward_dynamics_agree_with_crba(humanoid, rng):
    model, data = humanoid
    q, v = random_state(model, rng)
    M = hierarch.crba(model, data, q).copy()
    zero = np.zeros(model.nv)
    g = hierarch.rnea(model, data, q, zero, zero).copy()
    for k in range(0, model.nv, 5):
        e = np.zeros(model.nv)
        e[k] = 1.0
        np.testing.assert_allclose(hierarch.rnea(model, data, q, zero, e) - g, M[:, k], atol=1e-10)
    tau = rng.standard_normal(model.nv)
    ddq = hierarch.forward_dynamics(model, data, q, v, tau).copy()
    np.testing.assert_allclose(hierarch.rnea(model, data, q, v, ddq), tau, atol=1e-9)
    assert hierarch.kinetic_energy(model, data, q, v) == pytest.approx(0.5 * v @ M @ v, rel=1e-10)


def test_data_views_share_memory_and_follow_updates(kuka):
    model, data = kuka
    q1 = np.full(7, 0.3)
    q2 = np.full(7, -0.5)
    M = hierarch.crba(model, data, q1)
    first = M.copy()
    assert np.shares_memory(M, data.M) and not M.flags.writeable and M.flags.f_contiguous
    hierarch.crba(model, data, q2)
    assert not np.allclose(M, first)  # the same memory, rewritten by the second call
    np.testing.assert_array_equal(M, data.M)
    hierarch.forward_kinematics(model, data, q2)
    ee = model.frame_index("lwr_ee")
    pose = hierarch.frame_placement(model, data, "lwr_ee")
    np.testing.assert_allclose(data.oMf_translation[ee], pose[:3, 3], atol=0)
    np.testing.assert_allclose(data.oMf_rotation[ee], pose[:3, :3], atol=0)


def test_frame_jacobian_matches_finite_differences(kuka, rng):
    model, data = kuka
    q, _ = random_state(model, rng)
    hierarch.compute_joint_jacobians(model, data, q)
    J = hierarch.frame_jacobian(model, data, "lwr_ee")
    out = np.zeros((6, model.nv), order="F")
    hierarch.frame_jacobian_into(model, data, "lwr_ee", out)
    np.testing.assert_array_equal(out, J)
    eps = 1e-6
    for k in range(model.nv):
        dq = np.zeros(model.nv)
        dq[k] = eps
        hierarch.forward_kinematics(model, data, q + dq)
        plus = hierarch.frame_placement(model, data, "lwr_ee")[:3, 3]
        hierarch.forward_kinematics(model, data, q - dq)
        minus = hierarch.frame_placement(model, data, "lwr_ee")[:3, 3]
        np.testing.assert_allclose(J[:3, k], (plus - minus) / (2 * eps), atol=1e-7)


def test_com_jacobian_and_centroidal_map(humanoid, rng):
    model, data = humanoid
    q, v = random_state(model, rng)
    Jcom = hierarch.jacobian_center_of_mass(model, data, q).copy()
    Ag = hierarch.centroidal_momentum_matrix(model, data, q)
    np.testing.assert_allclose(Ag[:3], model.total_mass() * Jcom, atol=1e-10)
    h = hierarch.centroidal_momentum(model, data, q, v)
    np.testing.assert_allclose(h, Ag @ v, atol=1e-10)
    com = hierarch.center_of_mass(model, data, q).copy()
    eps = 1e-6
    moved = hierarch.integrate(model, q, v, eps)
    np.testing.assert_allclose((hierarch.center_of_mass(model, data, moved) - com) / eps, Jcom @ v, atol=1e-4)


def test_model_info_json_agrees(humanoid):
    model, data = humanoid
    out = subprocess.run([cli(), "model", "info", str(HUMANOID_URDF), "--floating", "--frame", "l_sole", "--json"],
                         check=True, capture_output=True, text=True).stdout
    info = json.loads(out)
    assert (info["nq"], info["nv"], info["actuated"]) == (model.nq, model.nv, model.num_actuated)
    assert info["frames"] == model.frame_names
    assert info["mass"] == pytest.approx(model.total_mass(), rel=1e-15)
    q = hierarch.neutral_configuration(model)
    np.testing.assert_allclose(hierarch.center_of_mass(model, data, q), info["com_neutral"], rtol=0, atol=1e-15)
    hierarch.forward_kinematics(model, data, q)
    np.testing.assert_allclose(hierarch.frame_placement(model, data, "l_sole")[:3, 3], info["frame"]["position"],
                               rtol=0, atol=1e-15)
