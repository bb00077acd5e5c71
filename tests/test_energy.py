"""Energy of Eqs. 1–3: derivatives, invariance, Eq. 16, the paper's known values."""
import numpy as np
import pytest

from panto_mj.model.estimates import eq16
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model import build_model
from panto_mj.solve.reference import solve_path


def _fd(f, x, h=1e-6):
    cols = []
    for i in range(len(x)):
        e = np.zeros_like(x)
        e[i] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.array(cols).T


@pytest.mark.parametrize("bending", ["cosine", "quadratic"])
@pytest.mark.parametrize("lat", [paper_specimen(), Lattice(4, 2, 5.0, 2)], ids=["specimen", "4x2"])
def test_gradient_and_hessian_match_finite_differences(lat, bending):
    model = build_model(lat, (6.5, 2.0, 2.2), bending=bending)
    rng = np.random.default_rng(1)
    for _ in range(3):
        q, lam = rng.normal(0, 0.4, model.n), rng.uniform(-0.5, 1.0)
        ev = model.evaluate(q, lam)
        g = _fd(lambda x: np.atleast_1d(model.evaluate(x, lam, False).E), q)[0]
        np.testing.assert_allclose(ev.s, g, atol=1e-6 * np.abs(g).max())
        H = _fd(lambda x: model.evaluate(x, lam, False).s, q)
        np.testing.assert_allclose(ev.K.toarray(), H, atol=1e-6 * np.abs(H).max())
        np.testing.assert_allclose(ev.K.toarray(), ev.K.toarray().T, atol=1e-12)
        d = (model.residual(q, lam + 1e-6) - model.residual(q, lam - 1e-6)) / 2e-6
        np.testing.assert_allclose(ev.dsdl, d, atol=1e-6 * np.abs(d).max())
        dE = (model.evaluate(q, lam + 1e-6, False).E - model.evaluate(q, lam - 1e-6, False).E) / 2e-6
        np.testing.assert_allclose(ev.R * model.u_max, dE, rtol=1e-6)


def test_rigid_motions_of_a_free_lattice_cost_nothing():
    lat = Lattice(4, 2, 9.0, 3)
    model = build_model(lat, (369.9, 23.12, 4.888))
    rng = np.random.default_rng(2)
    for _ in range(5):
        th, t = rng.uniform(-np.pi, np.pi), rng.normal(0, 10, 2)
        Rm = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        X = lat.X0 @ Rm.T + t
        for f in model.families:
            e, g, _ = f.evaluate(X)
            np.testing.assert_allclose(e, 0, atol=1e-9)
            np.testing.assert_allclose(g, 0, atol=1e-9)


def test_link_energies_add_up_to_the_total():
    model = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    q = np.random.default_rng(3).normal(0, 0.3, model.n)
    np.testing.assert_allclose(model.link_energy(q, 0.4).sum(), model.evaluate(q, 0.4, False).E, rtol=1e-12)


def test_eq16_reproduces_the_paper():
    lat = paper_specimen()
    k = eq16(1700, 0.4, lat)
    np.testing.assert_allclose(k.as_tuple(), (369.9, 23.12, 4.888), rtol=2e-4)
    k = eq16(85.53, 0.4, lat)
    np.testing.assert_allclose(k.as_tuple(), (18.61, 1.163, 0.2459), rtol=3e-4)
    with pytest.raises(ValueError, match="Poisson"):
        eq16(1700, 0.7, lat)


@pytest.mark.parametrize("abs_,R_expected", [
    ((6.5, 2.0, 2.2), (0.0648037, 0.146478, 0.254785, 0.407395)),
    ((369.9, 23.12, 4.888), (0.263107, 0.592500, 1.02924, 1.65884)),
])
def test_known_reactions_of_the_paper_specimen(abs_, R_expected):
    res = solve_path(build_model(paper_specimen(), abs_), lams=np.linspace(0, 1, 41), method="newton")
    assert res.ok
    np.testing.assert_allclose(res.R[[10, 20, 30, 40]], R_expected, rtol=6e-6)


def test_known_energy_split_and_newton_cost():
    res = solve_path(build_model(paper_specimen(), (6.5, 2.0, 2.2)), 50, method="newton")
    np.testing.assert_allclose([res.Ea[-1], res.Eb[-1], res.Es[-1]], [0.173482, 0.695993, 1.10862], rtol=5e-6)
    assert np.mean(res.iterations[1:]) <= 2.5     # "about 2 iterations per step"


def test_quadratic_bending_is_the_small_angle_limit_of_the_cosine():
    lat = paper_specimen()
    Rc = solve_path(build_model(lat, (6.5, 2.0, 2.2)), 10, "newton").R
    Rq = solve_path(build_model(lat, (6.5, 2.0, 2.2), bending="quadratic"), 10, "newton").R
    rel = np.abs(Rq[1:] - Rc[1:]) / Rc[1:]
    assert 1e-5 < rel.max() < 5e-3          # differs, by a fraction of a percent
    # the difference grows with the deformation (4th-order term of the cosine)
    assert rel[-1] > rel[1]


def test_angle_families_evaluated_together_give_each_family_its_own_numbers():
    """Model.evaluate passes every angle family (bending, shear, friction sliders, dashpots) through one
    geometry pass; energies, residual, reaction and tangent are those of family-by-family evaluation."""
    from panto_mj.model.effects import PivotFriction, PivotViscosity, ShearNonlinearity
    from panto_mj.model.params import ModelSpec
    spec = ModelSpec(Lattice(4, 2, 13.0, 2), effects=[PivotFriction(), ShearNonlinearity(), PivotViscosity()])
    m = spec.build({"a": 6.5, "b": 2.0, "s": 2.2, "tau_f": 0.03, "kappa_shear": 5.0, "c_visc": 1.0})
    for f in m.families:
        if hasattr(f, "begin_step"):
            f.begin_step(m.positions(np.zeros(m.n), 0.0), 0.5)
    assert m._angles is not None and len(m._angles[0]) >= 4
    apart = m.replace()
    apart.__dict__["_angles"] = None                      # family by family
    q = np.random.default_rng(2).normal(0, 0.1, m.n)
    a, b = m.evaluate(q, 0.3), apart.evaluate(q, 0.3)
    assert a.split == b.split and a.R == b.R and a.dRdl == b.dRdl
    np.testing.assert_array_equal(a.s, b.s)
    np.testing.assert_array_equal(a.dsdl, b.dsdl)
    assert (a.K != b.K).nnz == 0
    X = m.positions(q, 0.3)
    some = [i for i, f in enumerate(m.families) if f.kind in ("s", "f", "a")]   # a subset, mixed kinds
    for i, (e, g, h) in zip(some, m.family_terms(X, False, some)):
        e0, g0, _ = m.families[i].evaluate(X, False)
        np.testing.assert_array_equal(e, e0)
        np.testing.assert_array_equal(g, g0)
        assert h is None
