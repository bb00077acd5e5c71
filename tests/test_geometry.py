"""Non-orthogonal fibers: the lattice of angle α, its Eq. 3 rest angles, Eq. 16, derivatives."""
import numpy as np
import pytest

from panto_mj.model import build_model
from panto_mj.model.estimates import eq16
from panto_mj.model.lattice import Lattice, LatticeError, paper_specimen
from panto_mj.solve.reference import solve_path


def _fd(f, x, h=1e-6):
    cols = []
    for i in range(len(x)):
        e = np.zeros_like(x)
        e[i] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.array(cols).T


def _signed(e1, e2):
    return np.arctan2(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0], (e1 * e2).sum(1))


def test_the_90_degree_lattice_is_todays_to_the_last_bit():
    lat, old = paper_specimen(), Lattice(6, 1, 13.0, 4, fiber_angle_deg=90)
    p = 13.0
    main = lat.X0[: lat.n_main]
    assert np.array_equal(main, p * lat.main_ij.astype(float))          # (i·p, j·p) exactly
    assert lat.link_length_mm == 13.0 * np.sqrt(2.0) / 4
    assert np.array_equal(lat.quad_rest, np.full(len(lat.pivot_quads), np.pi / 2))
    assert np.array_equal(old.X0, lat.X0)
    assert lat.spec() == {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4}   # no new key
    # the README's numbers (riks, 10 points): R(λ = 0.2 … 1)
    res = solve_path(build_model(lat, (6.5, 2.0, 2.2)), 10)
    np.testing.assert_allclose(res.R[2::2], [0.050718, 0.111283, 0.185850, 0.280992, 0.407395], atol=6e-7)
    np.testing.assert_allclose([res.Ea[-1], res.Eb[-1], res.Es[-1]], [0.173482, 0.695993, 1.108620], atol=6e-7)


@pytest.mark.parametrize("alpha", [60.0, 120.0, 75.0])
def test_geometry_of_an_alpha_lattice(alpha):
    lat = Lattice(6, 2, 10.0, 3, fiber_angle_deg=alpha)
    t = np.tan(np.radians(alpha) / 2)
    np.testing.assert_allclose(lat.X0[: lat.n_main], lat.main_ij * [10.0, 10.0 * t], rtol=1e-15)
    seg = 10.0 / np.cos(np.radians(alpha) / 2)
    np.testing.assert_allclose(lat.segment_length_mm, seg)
    L = lat.X0[lat.links[:, 1]] - lat.X0[lat.links[:, 0]]
    np.testing.assert_allclose(np.hypot(*L.T), seg / 3)
    # fibers at ±α/2 to x
    ang = np.degrees(np.arctan2(L[:, 1], L[:, 0])) % 180
    np.testing.assert_allclose(np.sort(np.unique(np.round(ang, 9))), sorted([alpha / 2, 180 - alpha / 2]))
    # each quadrant's rest angle is its reference angle: α (holding ±x) or 180° − α (holding ±y)
    c, r1, r2 = lat.pivot_quads.T
    X = lat.X0
    ref = _signed(X[r1] - X[c], X[r2] - X[c])
    np.testing.assert_allclose(lat.quad_rest, ref, atol=1e-12)
    a = np.radians(alpha)
    assert set(np.round(lat.quad_rest, 12)) == {round(a, 12), round(np.pi - a, 12)}
    bis = (X[r1] - X[c]) / np.hypot(*(X[r1] - X[c]).T)[:, None] + (X[r2] - X[c]) / np.hypot(*(X[r2] - X[c]).T)[:, None]
    holds_x = np.abs(bis[:, 0]) > np.abs(bis[:, 1])
    np.testing.assert_allclose(lat.quad_rest[holds_x], a)
    np.testing.assert_allclose(lat.quad_rest[~holds_x], np.pi - a)
    # internal pivots: the four quadrants add up to 360°
    for k in lat.pivots:
        m = lat.quad_pivot == k
        if m.sum() == 4:
            np.testing.assert_allclose(lat.quad_rest[m].sum(), 2 * np.pi)
    # numbering: by x, ties by decreasing y (the shared rule)
    order = np.lexsort((-X[: lat.n_main, 1], X[: lat.n_main, 0]))
    assert np.array_equal(order, np.arange(lat.n_main))
    assert lat.spec()["fiber_angle_deg"] == alpha


@pytest.mark.parametrize("alpha", [60.0, 120.0])
def test_reference_state_is_stress_free_and_rigid_motions_cost_nothing(alpha):
    lat = Lattice(4, 2, 9.0, 3, fiber_angle_deg=alpha)
    model = build_model(lat, (369.9, 23.12, 4.888))
    rng = np.random.default_rng(4)
    for th in (0.0, *rng.uniform(-np.pi, np.pi, 3)):
        Rm = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        X = lat.X0 @ Rm.T + rng.normal(0, 5, 2)
        for f in model.families:
            e, g, _ = f.evaluate(X)
            np.testing.assert_allclose(e, 0, atol=1e-9)
            np.testing.assert_allclose(g, 0, atol=1e-8)


@pytest.mark.parametrize("alpha", [60.0, 120.0])
def test_gradient_and_hessian_of_an_alpha_lattice_match_finite_differences(alpha):
    model = build_model(Lattice(4, 2, 5.0, 2, fiber_angle_deg=alpha), (6.5, 2.0, 2.2))
    rng = np.random.default_rng(5)
    for _ in range(3):
        q, lam = rng.normal(0, 0.4, model.n), rng.uniform(-0.5, 1.0)
        ev = model.evaluate(q, lam)
        g = _fd(lambda x: np.atleast_1d(model.evaluate(x, lam, False).E), q)[0]
        np.testing.assert_allclose(ev.s, g, atol=1e-6 * np.abs(g).max())
        H = _fd(lambda x: model.evaluate(x, lam, False).s, q)
        np.testing.assert_allclose(ev.K.toarray(), H, atol=1e-6 * np.abs(H).max())
        d = (model.residual(q, lam + 1e-6) - model.residual(q, lam - 1e-6)) / 2e-6
        np.testing.assert_allclose(ev.dsdl, d, atol=1e-6 * np.abs(d).max())
        dE = (model.evaluate(q, lam + 1e-6, False).E - model.evaluate(q, lam - 1e-6, False).E) / 2e-6
        np.testing.assert_allclose(ev.R * model.u_max, dE, rtol=1e-6)


def test_eq16_for_alpha_changes_a_and_b_through_the_link_length_only():
    k90 = eq16(1700, 0.4, paper_specimen())
    k60 = eq16(1700, 0.4, Lattice(6, 1, 13.0, 4, fiber_angle_deg=60))
    f = np.cos(np.radians(30)) / np.cos(np.radians(45))        # ℓ60 = ℓ90·cos45/cos30
    np.testing.assert_allclose([k60.a, k60.b, k60.s], [k90.a * f, k90.b * f, k90.s], rtol=1e-12)


def test_the_shear_angle_springs_sit_at_rest_at_the_alpha_reference():
    """An α = 60° bias test starts stress-free and gives a smooth, positive, stiffening R(u)."""
    res = solve_path(build_model(Lattice(6, 1, 13.0, 4, fiber_angle_deg=60), (6.5, 2.0, 2.2), u_max=6.0), 6)
    assert res.ok and res.R[0] == 0.0
    assert np.all(np.diff(res.R) > 0)


@pytest.mark.parametrize("bad", [0, 180, -10, float("nan"), "60", True])
def test_impossible_fiber_angles_are_refused(bad):
    with pytest.raises(LatticeError, match="fiber_angle_deg"):
        Lattice(6, 1, 13.0, 4, fiber_angle_deg=bad)
