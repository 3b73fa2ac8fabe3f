"""mcid.Model: the URDF's model and its dynamics terms as numpy arrays, held against the CLI's
`mcid dynamics` (the same numbers), physics invariants and finite differences."""
import json

import numpy as np
import pytest

import mcid
from conftest import cli_error


def random_state(model, seed=3):
    rng = np.random.default_rng(seed)
    q = model.neutral_configuration()
    q[:3] = [0.1, -0.2, 1.0]
    quat = rng.normal(size=4)
    q[3:7] = quat / np.linalg.norm(quat)
    lo, hi = model.lower_position_limits, model.upper_position_limits
    q[7:] = lo + rng.uniform(0.2, 0.8, size=lo.size) * (hi - lo)
    v = rng.normal(scale=0.5, size=model.nv)
    return q, v


def test_the_model_describes_talos(talos):
    assert (talos.nq, talos.nv) == (talos.nv + 1, 6 + len(talos.joint_names))
    assert talos.floating_base
    assert 80.0 < talos.total_mass < 110.0
    assert "left_sole_link" in talos.frame_names
    assert talos.joint_names[talos.joint_index("leg_left_4_joint")] == "leg_left_4_joint"
    assert talos.effort_limits.shape == (len(talos.joint_names),)
    assert np.all(talos.lower_position_limits < talos.upper_position_limits)


def test_dynamics_are_the_numbers_of_mcid_dynamics(talos, talos_urdf, cli_json, tmp_path):
    q, v = random_state(talos)
    state = tmp_path / "state.json"
    state.write_text(json.dumps({"q": q.tolist(), "v": v.tolist()}))
    expected = cli_json("dynamics", talos_urdf, "--state", state, "--frames", "left_sole_link")
    terms = talos.dynamics(q, v, frames=["left_sole_link"])
    for key in ["M", "C", "h", "g", "com", "J_com", "Jdot_com_v", "A_c", "Adot_c_v",
                "centroidal_momentum", "com_inertia"]:
        assert isinstance(terms[key], np.ndarray)
        np.testing.assert_allclose(terms[key], np.array(expected[key]), rtol=1e-12, atol=1e-12,
                                   err_msg=key)
    frame = expected["frames"]["left_sole_link"]
    np.testing.assert_allclose(terms["frames"]["left_sole_link"]["J"], np.array(frame["J"]),
                               rtol=1e-12, atol=1e-12)


def test_dynamics_hold_the_physics_invariants(talos):
    q, v = random_state(talos)
    t = talos.dynamics(q, v)
    M, C = t["M"], t["C"]
    assert M.shape == (talos.nv, talos.nv)
    np.testing.assert_allclose(M, M.T, atol=1e-10)
    assert np.linalg.eigvalsh(M).min() > 0.0
    np.testing.assert_allclose(t["h"], C @ v + t["g"], atol=1e-9)  # h = C v + g (eq. 2)
    # g is the gradient of the potential energy: the base's vertical row carries the weight.
    assert t["g"][2] == pytest.approx(9.81 * talos.total_mass, rel=1e-9)
    # Ṁ − 2C is skew-symmetric: Ṁ by a finite difference along v.
    eps = 1e-6
    q_next = talos.integrate(q, v, eps)
    M_dot = (talos.dynamics(q_next, v)["M"] - M) / eps
    N = M_dot - 2.0 * C
    np.testing.assert_allclose(N + N.T, 0.0, atol=1e-3 * np.abs(M_dot).max())
    # The CoM velocity is J_com v, and the centroidal momentum's linear part m J_com v.
    np.testing.assert_allclose(t["com_velocity"], t["J_com"] @ v, atol=1e-12)
    np.testing.assert_allclose(t["centroidal_momentum"], t["A_c"] @ v, atol=1e-9)


def test_a_fixed_base_model_has_the_joints_only(talos_urdf):
    fixed = mcid.Model(talos_urdf, floating_base=False, gravity=(0.0, 0.0, -1.62))
    assert fixed.nq == fixed.nv == len(fixed.joint_names)
    t = fixed.dynamics(np.zeros(fixed.nq), np.zeros(fixed.nv))
    np.testing.assert_allclose(fixed.gravity, [0.0, 0.0, -1.62])
    np.testing.assert_allclose(t["h"], t["g"])


def test_bad_input_raises_with_the_cli_messages(talos, tmp_path):
    missing = tmp_path / "missing.urdf"
    rc, message = cli_error("inspect", missing)
    assert rc == 2
    with pytest.raises(mcid.ModelError) as e:
        mcid.Model(str(missing))
    assert str(e.value) == message
    assert isinstance(e.value, mcid.Error) and isinstance(e.value, RuntimeError)

    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='r'><link name='a'/><joint name='j' type='revolute'>"
                      "<parent link='a'/><child link='b'/></joint></robot>")
    rc, message = cli_error("inspect", broken)
    with pytest.raises(mcid.ModelError, match="broken.urdf") as e:
        mcid.Model(str(broken))
    assert str(e.value) == message

    q, v = random_state(talos)
    with pytest.raises(mcid.InputError, match=f"q: expected {talos.nq} numbers, got 3"):
        talos.dynamics(np.zeros(3), v)
    bad = q.copy()
    bad[3:7] *= 1.5
    with pytest.raises(mcid.InputError, match="quaternion"):
        talos.dynamics(bad, v)
    v_nan = v.copy()
    v_nan[9] = np.nan
    with pytest.raises(mcid.InputError, match="v"):
        talos.dynamics(q, v_nan)
    with pytest.raises(mcid.ModelError, match="left_sole_lnk.*left_sole_link"):
        talos.dynamics(q, v, frames=["left_sole_lnk"])
