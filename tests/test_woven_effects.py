"""Woven-fabric physics: shear locking at a jam angle (Jam law) and rate-independent crossing friction."""
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.identify.fit import fit
from panto_mj.identify.forward import Forward
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import make_recording
from panto_mj.model.effects import EFFECTS, CrossingFriction, PivotFriction, ShearLocking, ShearNonlinearity
from panto_mj.model.effects.pivot_friction import STICK_RANGE_RAD
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.laws import Cosine, Jam, Polynomial, Quadratic
from panto_mj.model.params import ModelSpec

LAT = paper_specimen()
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
K = 2.2             # N·mm


def test_jam_law_derivatives_are_those_of_its_energy_inside_and_beyond_the_cap():
    law = Jam(x_jam=0.8)
    x = np.concatenate([np.linspace(-0.95, 0.95, 40), [-0.79, 0.77, 0.9, 1.3, -2.0]])   # some beyond the cap (0.76)
    e, de, d2e = law.terms(x, K)
    h = 1e-6
    ep, dep, _ = law.terms(x + h, K)
    em, dem, _ = law.terms(x - h, K)
    np.testing.assert_allclose(de, (ep - em) / (2 * h), rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(d2e, (dep - dem) / (2 * h), rtol=1e-5, atol=1e-6)
    assert np.all(d2e > 0) and np.all(e >= 0)                   # convex everywhere, finite beyond jam


def test_jam_law_is_the_pivot_law_at_small_angles_and_the_quartic_law_to_fourth_order():
    law, xj = Jam(x_jam=0.6), 0.6
    x = np.geomspace(1e-3, 0.05, 8)
    e = law.terms(x, K)[0]
    quad = Quadratic().terms(x, K)[0]
    quart = Polynomial(c4=1.0 / xj ** 2).terms(x, K)[0]
    # relative differences vanish as x² (quadratic law) and x⁴ (its Taylor series to x⁴)
    s2 = np.polyfit(np.log(x), np.log(np.abs(e - quad) / e), 1)[0]
    s4 = np.polyfit(np.log(x), np.log(np.abs(e - quart) / e), 1)[0]
    assert abs(s2 - 2.0) < 0.05 and abs(s4 - 4.0) < 0.05, (s2, s4)


def test_jam_law_locks_where_the_quartic_does_not():
    """Tangent stiffness near the jam angle: divergent like (1 − r²)⁻², the quartic's stays 1 + 3r²."""
    xj = 0.8
    r = np.array([0.5, 0.8, 0.9, 0.94])
    kt = Jam(x_jam=xj).terms(r * xj, 1.0)[2]
    np.testing.assert_allclose(kt, (1 + r ** 2) / (1 - r ** 2) ** 2, rtol=1e-12)
    kq = Polynomial(c4=1 / xj ** 2).terms(r * xj, 1.0)[2]
    assert kt[-1] / kq[-1] > 30 and kt[0] / kq[0] < 1.3
    with pytest.raises(ValueError, match="x_jam"):
        Jam(x_jam=0.0).terms(r, 1.0)


def _cycle(top=12.0, n=25):
    up = np.linspace(0.0, top, n)
    return np.concatenate([up, up[::-1][1:]])


def _predict(effects, theta, u, t=None):
    rec = make_recording(LAT, u, np.zeros_like(u), t_s=t)
    return Forward(rec, ModelSpec(LAT, u_max=float(np.max(u)), effects=effects)).predict({**BASE, **theta})


def test_crossing_friction_with_the_fixed_stick_range_is_pivot_friction():
    u = _cycle()
    a = _predict([CrossingFriction()], {"tau_c": 0.02, "psi_c": STICK_RANGE_RAD}, u)
    b = _predict([PivotFriction()], {"tau_f": 0.02}, u)
    np.testing.assert_allclose(a.R, b.R, rtol=1e-9, atol=1e-10)


def test_crossing_friction_is_rate_independent_and_dissipates():
    u = _cycle()
    th = {"tau_c": 0.03, "psi_c": 0.02}
    slow = _predict([CrossingFriction()], th, u, t=np.arange(len(u)) * 10.0)
    fast = _predict([CrossingFriction()], th, u, t=np.arange(len(u)) * 0.1)
    np.testing.assert_array_equal(slow.R, fast.R)
    el = _predict([], {}, u)
    n = len(u) // 2
    # loading above the elastic curve, unloading below: a hysteresis loop of positive area
    assert np.all(slow.R[2:n] > el.R[2:n]) and np.all(slow.R[n + 3:-1] < el.R[n + 3:-1])
    work = np.trapezoid(slow.R, u)                     # ∮ R du over the closed cycle, N·mm
    assert work > 0


def test_crossing_friction_torque_saturates_at_tau_c():
    """Monotonic loading far beyond the stick range: the extra force is the friction torque's, ∝ τ_c."""
    u = np.linspace(0, 12, 13)[1:]
    el = _predict([], {}, u).R
    d1 = _predict([CrossingFriction()], {"tau_c": 0.01, "psi_c": 0.005}, u).R - el
    d2 = _predict([CrossingFriction()], {"tau_c": 0.02, "psi_c": 0.005}, u).R - el
    late = u > 6
    np.testing.assert_allclose(d2[late], 2 * d1[late], rtol=0.02)


@pytest.mark.parametrize("effect, theta", [
    (ShearLocking(), {"psi_jam": 0.9}),
    (CrossingFriction(), {"tau_c": 0.02, "psi_c": 0.01}),
])
def test_sensitivities_of_the_woven_effects_equal_finite_differences(effect, theta):
    u = _cycle(10.0, 13)
    rec = make_recording(LAT, u, np.zeros_like(u))
    fw = Forward(rec, ModelSpec(LAT, u_max=10.0, effects=[effect]))
    th = {**BASE, **theta}
    names = [p.name for p in fw.spec.params]
    sens = fw.jacobian(th, names, fw.predict(th))
    hx = 1e-5
    for j, nm in enumerate(names):
        up, dn = dict(th), dict(th)
        up[nm], dn[nm] = th[nm] * np.exp(hx), th[nm] * np.exp(-hx)
        ref = (fw.predict(up).R - fw.predict(dn).R) / (2 * hx)
        got = sens.R[:, j] * th[nm]
        assert np.linalg.norm(ref) > 0
        assert np.linalg.norm(got - ref) / np.linalg.norm(ref) < 1e-4, (nm, got, ref)


def test_locking_and_friction_are_recovered_from_a_synthetic_fabric_curve():
    """Sysid: a curve made with crossing friction and shear locking, fitted from other starting values."""
    spec = ModelSpec(LAT, effects=[CrossingFriction(), ShearLocking()])
    truth = {**BASE, "tau_c": 0.02, "psi_c": 0.01, "psi_jam": 0.9}
    u = np.linspace(0, 18, 31)[1:]
    rec = synthetic_recording(spec, truth, u, seed=3, sigma_R=0.002)
    res = fit([rec], spec, start={"tau_c": 0.01, "psi_c": 0.02, "psi_jam": 1.2})
    assert res.status.value == "converged"
    for k in ("tau_c", "psi_c", "psi_jam", "s"):
        assert abs(res.params[k] - truth[k]) <= 4 * res.stderr[k] + 0.02 * truth[k], (k, res.params[k],
                                                                                      res.stderr[k])
    assert res.chi2_dof < 1.5


def test_the_twin_carries_the_woven_effects():
    # crossing friction: tendon frictionloss τ_c on the pivot spring's hinges
    model = ModelSpec(LAT, effects=[CrossingFriction()]).build({**BASE, "tau_c": 0.013, "psi_c": 0.01})
    m = mjcf.model_to_spec(model).compile()
    fr = np.asarray(m.tendon_frictionloss).ravel()
    assert np.sum(np.isclose(fr, 0.013, rtol=1e-12)) == len(model.families[-1].quads)
    # shear locking: MuJoCo's cubic stiffness is the jam law's Taylor series to x⁴ (k, 0, k/x_j²); the
    # energy difference is exactly the series' remainder
    xj = 0.9
    model = ModelSpec(LAT, effects=[ShearLocking()]).build({**BASE, "psi_jam": xj})
    tw = mjcf.read_twin(mjcf.model_to_spec(model))
    rng = np.random.default_rng(5)
    fam = [f for f in model.families if f.kind == "s"][0]
    for lam in (0.2, 0.6):
        q = 0.02 * rng.standard_normal(model.n)
        E_mj, E_ref = mjcf.energy_check(tw, model, q, lam)
        x = fam.strain(model.positions(q, lam))
        rem = float(np.sum(fam.law.terms(x, fam.k)[0] - Polynomial(c4=1 / xj ** 2).terms(x, fam.k)[0]))
        X = model.positions(q, lam)
        cos_bound = sum(float(np.sum(f.k * f.strain(X) ** 6 / 720)) for f in model.families
                        if isinstance(f.law, Cosine))           # the bending law's own Taylor remainder
        assert rem > 0 and abs((E_ref - E_mj) - rem) <= cos_bound + 1e-9 * abs(E_ref), (E_mj, E_ref, rem)


def test_the_woven_effects_are_in_the_library_with_units():
    for name, unit in (("shear_locking", {"psi_jam": "rad"}), ("crossing_friction", {"tau_c": "N·mm", "psi_c": "rad"})):
        e = EFFECTS[name]()
        assert {p.name: p.unit for p in e.params} == unit and e.doc
    assert ShearLocking().params[0].name != ShearNonlinearity().params[0].name
