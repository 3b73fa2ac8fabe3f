"""mcid.solve_qp and mcid.feasible_region, held against closed forms (numpy's KKT solve, the
convex hull of the feet) and the CLI's `mcid qp solve` / `mcid cfr`."""
import json

import numpy as np
import pytest

import mcid
from conftest import cli_error, source


def random_qp(n, m_eq, m_in, seed):
    rng = np.random.default_rng(seed)
    L = rng.normal(size=(n, n))
    H = L @ L.T + 0.1 * np.eye(n)
    return (H, rng.normal(size=n), rng.normal(size=(m_eq, n)), rng.normal(size=m_eq),
            rng.normal(size=(m_in, n)))


@pytest.mark.parametrize("solver", ["active-set", "ipopt", "auto"])
def test_an_equality_qp_has_the_kkt_solution(solver):
    H, g, A_eq, b_eq, _ = random_qp(12, 4, 0, seed=1)
    kkt = np.block([[H, A_eq.T], [A_eq, np.zeros((4, 4))]])
    x_expected = np.linalg.solve(kkt, np.concatenate([-g, b_eq]))[:12]
    r = mcid.solve_qp(H, g, A_eq=A_eq, b_eq=b_eq, solver=solver)
    assert r["solved"] and r["status"] == "solved"
    np.testing.assert_allclose(r["x"], x_expected, atol=1e-6)
    assert r["objective"] == pytest.approx(0.5 * x_expected @ H @ x_expected + g @ x_expected,
                                           abs=1e-6)


def test_an_inequality_qp_meets_its_kkt_conditions():
    n = 20
    H, g, A_eq, b_eq, A = random_qp(n, 3, 15, seed=2)
    lb_A, ub_A = -np.ones(15), np.full(15, 0.5)
    lb, ub = np.full(n, -0.3), np.full(n, 0.3)
    r = mcid.solve_qp(H, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub)
    assert r["solved"], r["message"]
    x = r["x"]
    assert np.all(x >= lb - 1e-8) and np.all(x <= ub + 1e-8)
    assert np.all(A @ x >= lb_A - 1e-8) and np.all(A @ x <= ub_A + 1e-8)
    np.testing.assert_allclose(A_eq @ x, b_eq, atol=1e-8)
    # Stationarity with the multipliers returned (sign convention free: the residual of the
    # least-squares fit of the active rows is what must vanish).
    active = [A[i] for i in range(15) if min(abs(A[i] @ x - lb_A[i]), abs(A[i] @ x - ub_A[i])) < 1e-7]
    active += [np.eye(n)[i] for i in range(n) if min(abs(x[i] - lb[i]), abs(x[i] - ub[i])) < 1e-7]
    G = np.vstack([A_eq] + ([np.array(active)] if active else []))
    grad = H @ x + g
    mult, *_ = np.linalg.lstsq(G.T, -grad, rcond=None)
    np.testing.assert_allclose(G.T @ mult, -grad, atol=1e-6)
    # The same QP through Ipopt, an independent solver, gives the same optimum.
    ip = mcid.solve_qp(H, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub, solver="ipopt")
    assert ip["objective"] == pytest.approx(r["objective"], abs=1e-6)


def test_the_cli_and_the_binding_solve_the_same_qp(tmp_path, cli_json):
    H, g, A_eq, b_eq, A = random_qp(6, 1, 4, seed=5)
    qp = {"H": H.tolist(), "g": g.tolist(), "A_eq": A_eq.tolist(), "b_eq": b_eq.tolist(),
          "A": A.tolist(), "lb_A": [-1.0] * 4, "ub_A": [0.2] * 4}
    path = tmp_path / "qp.json"
    path.write_text(json.dumps(qp))
    expected = cli_json("qp", "solve", path)
    r = mcid.solve_qp(H, g, A_eq, b_eq, A, -np.ones(4), np.full(4, 0.2))
    assert r["status"] == expected["status"] and r["backend"] == expected["backend"]
    np.testing.assert_allclose(r["x"], expected["x"], atol=1e-12)


def test_an_infeasible_qp_is_a_status_not_an_exception():
    r = mcid.solve_qp(np.eye(2), A_eq=np.array([[1.0, 0.0]]), b_eq=[2.0], ub=[1.0, 1.0])
    assert not r["solved"] and r["status"] != "solved"
    assert r["message"]


def test_malformed_qps_raise_with_the_cli_messages(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"H": [[1.0, 2.0], [0.0, 1.0]]}))
    rc, message = cli_error("qp", "solve", path)
    assert rc == 2
    with pytest.raises(mcid.InputError) as e:
        mcid.solve_qp(np.array([[1.0, 2.0], [0.0, 1.0]]))
    # Same words; the CLI names the file where the binding names the QP.
    assert str(e.value) == message.replace(str(path), "QP")
    with pytest.raises(mcid.InputError, match="lb"):
        mcid.solve_qp(np.eye(2), lb=[0.0, 0.0, 0.0])
    with pytest.raises(mcid.InputError, match="finite"):
        mcid.solve_qp(np.eye(2), g=[np.nan, 0.0])
    with pytest.raises(mcid.InputError, match="solver: expected active-set, ipopt or auto"):
        mcid.solve_qp(np.eye(2), solver="simplex")


def test_two_feet_have_the_convex_hull_of_their_soles_as_feasible_region(cli_json):
    stance = source("config", "stances", "two_feet.yaml")
    region = mcid.feasible_region(stance)
    assert region["status"] == "ok"
    v = region["vertices"]
    assert v.shape[1] == 2
    # The hull of the sole corners: x in ±0.10, y in ±(0.085 + 0.05), area 0.2 × 0.27.
    np.testing.assert_allclose([v[:, 0].min(), v[:, 0].max()], [-0.10, 0.10], atol=1e-6)
    np.testing.assert_allclose([v[:, 1].min(), v[:, 1].max()], [-0.135, 0.135], atol=1e-6)
    assert region["area"] == pytest.approx(0.2 * 0.27, rel=1e-6)
    expected = cli_json("cfr", stance, "--json")
    np.testing.assert_allclose(v, np.array(expected["vertices"]), atol=1e-12)


def test_a_bad_stance_raises_with_the_cli_message(tmp_path):
    bad = tmp_path / "stance.yaml"
    bad.write_text("mass: 10\ngravity: 9.81\ncontacts: []\nextra: 1\n")
    rc, message = cli_error("cfr", bad)
    assert rc == 2
    with pytest.raises(mcid.Error) as e:
        mcid.feasible_region(str(bad))
    assert str(e.value) == message
