"""The effects library: each effect's physics, its limits, exact derivatives, the history solver."""
import numpy as np
import pytest

from panto_mj.model.effects import (AxialNonlinearity, GripCompliance, LocalDefect, PivotCompliance, PivotFriction,
                              PivotPlasticity, PivotViscosity, ShearNonlinearity)
from panto_mj.identify.forward import Forward
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.io.recording import make_recording

LAT = paper_specimen()
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
ALL = [(PivotViscosity(), {"c_visc": 2.0}), (PivotFriction(), {"tau_f": 0.02}),
       (PivotPlasticity(), {"psi_y": 0.15}), (PivotCompliance(), {"k_pivot": 5.0}),
       (GripCompliance(), {"k_grip": 0.5}), (LocalDefect(pivot=6), {"defect_factor": 0.3}),
       (LocalDefect(segment=(4, 6)), {"defect_factor": 0.3}), (AxialNonlinearity(), {"k2_axial": 20.0}),
       (ShearNonlinearity(), {"kappa_shear": 3.0})]


def predict(effects, theta, u, t=None):
    spec = ModelSpec(LAT, u_max=float(np.max(np.abs(u))), effects=list(effects))
    rec = make_recording(LAT, u, np.zeros_like(u), t_s=t)
    return Forward(rec, spec, max_points=1000).predict({**BASE, **theta})


def cycle(n=60, hold=20):
    up = np.linspace(0, 12, n)
    return np.concatenate([up, np.full(hold, 12.0), up[::-1][1:]])


@pytest.mark.parametrize("eff,theta", ALL, ids=[e.label() for e, _ in ALL])
def test_effect_models_have_exact_derivatives(eff, theta):
    spec = ModelSpec(LAT, effects=[eff])
    model = spec.build({**BASE, **theta})
    for f in model.families:                       # freeze history terms at a deformed previous state
        if hasattr(f, "begin_step"):
            f.begin_step(model.positions(np.zeros(model.n), 0.1), 0.5)
    rng = np.random.default_rng(0)
    q, lam = rng.normal(0, 0.2, model.n), 0.3
    ev = model.evaluate(q, lam)
    h = 1e-6
    E = lambda x: model.evaluate(x, lam, False).E
    g = np.array([(E(q + h * e) - E(q - h * e)) / (2 * h) for e in np.eye(model.n)])
    np.testing.assert_allclose(ev.s, g, atol=1e-6 * np.abs(g).max())
    H = np.array([(model.residual(q + h * e, lam) - model.residual(q - h * e, lam)) / (2 * h) for e in np.eye(model.n)])
    np.testing.assert_allclose(ev.K.toarray(), H, atol=2e-5 * np.abs(H).max())


@pytest.mark.parametrize("eff,theta", [
    (PivotCompliance(), {"k_pivot": 1e5}), (GripCompliance(), {"k_grip": 1e5}),
    (LocalDefect(pivot=6), {"defect_factor": 1.0}), (AxialNonlinearity(), {"k2_axial": 0.0}),
    (ShearNonlinearity(), {"kappa_shear": 1e-9}), (PivotPlasticity(), {"psi_y": 1.4}),
    (PivotViscosity(), {"c_visc": 1e-9}), (PivotFriction(), {"tau_f": 1e-9})],
    ids=lambda v: getattr(v, "name", "")) 
def test_each_effect_vanishes_in_its_limit(eff, theta):
    u, t = cycle(30, 5), np.arange(64.0)
    base = predict([], {}, u, t)
    got = predict([eff], theta, u, t)
    np.testing.assert_allclose(got.R, base.R, atol=2e-5)
    np.testing.assert_allclose(got.xy, base.xy, atol=2e-5)


def test_history_solver_equals_the_path_independent_model_for_elastic_physics():
    from panto_mj.solve.history import solve_history
    u = cycle(40, 5)
    spec = ModelSpec(LAT, u_max=12.0)
    rec = make_recording(LAT, u, np.zeros_like(u))
    a = Forward(rec, spec, max_points=1000).predict(BASE)
    b = solve_history(spec.build(BASE), rec)
    np.testing.assert_allclose(b.R, a.R, atol=1e-9)
    np.testing.assert_allclose(b.xy, a.xy, atol=1e-8)


def test_grip_compliance_is_a_series_spring():
    """With a series spring k_g the lattice sees g = u − R/k_g: R(u) = R_rigid(u − R/k_g)."""
    u = np.linspace(0, 12, 40)
    k = 0.5
    got = predict([GripCompliance()], {"k_grip": k}, u)
    rigid = predict([], {}, np.linspace(0, 12, 400))
    g = u - got.R / k
    np.testing.assert_allclose(got.R, np.interp(g, np.linspace(0, 12, 400), rigid.R), atol=2e-6)


def test_viscosity_depends_on_speed_opens_loops_and_relaxes_in_holds():
    u = cycle(60, 30)
    slow = predict([PivotViscosity()], {"c_visc": 2.0}, u, np.arange(len(u)) * 4.0)
    fast = predict([PivotViscosity()], {"c_visc": 2.0}, u, np.arange(len(u)) * 0.5)
    assert fast.R[59] > slow.R[59] > predict([], {}, u).R[59]
    hold = fast.R[59:90]
    assert np.all(np.diff(hold) <= 0) and hold[0] - hold[-1] > 1e-3          # relaxes
    up, down = fast.R[:60], fast.R[89:][::-1]
    assert np.all(up[5:-1] > down[5:-1])                                       # loop open


def test_friction_is_rate_independent_with_a_loop_and_holds_force():
    u = cycle(60, 20)
    a = predict([PivotFriction()], {"tau_f": 0.02}, u, np.arange(len(u)) * 4.0)
    b = predict([PivotFriction()], {"tau_f": 0.02}, u, np.arange(len(u)) * 0.25)
    np.testing.assert_allclose(a.R, b.R, atol=1e-9)
    np.testing.assert_allclose(a.R[59:79], a.R[59], atol=1e-9)                # stuck in the hold
    up, down = a.R[:60], a.R[79:][::-1]
    assert np.all(up[5:-1] > down[5:-1])


def test_plasticity_leaves_a_permanent_set():
    u = cycle(60, 0)
    p = predict([PivotPlasticity()], {"psi_y": 0.1}, u)
    e = predict([], {}, u)
    assert p.R[-1] < -1e-3 and abs(e.R[-1]) < 1e-9                           # compressive reaction at u = 0
    set_mm = np.abs(p.xy[-1] - p.xy[0]).max()
    assert set_mm > 0.03                                                       # nodes do not come back
    assert np.all(p.R[1:59] <= e.R[1:59] + 1e-12)                              # yielding softens loading
