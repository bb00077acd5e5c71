"""Forward sensitivities (Forward.jacobian) against finite differences of full forward solves, and fits with them."""
import numpy as np
import pytest

from panto_mj.model.effects import GripCompliance, PivotCompliance, PivotFriction, PivotPlasticity, PivotViscosity
from panto_mj.identify.fit import fit
from panto_mj.identify.forward import Forward, Prediction
from panto_mj.solve.sensitivity import SensitivityError
from panto_mj.solve.history import history_jacobian
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.io.recording import make_recording
from panto_mj.identify.synthetic import synthetic_recording

LAT = paper_specimen()
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
N_LOAD, N_HOLD, N_UNLOAD = 18, 8, 16


def _load_hold_unload():
    """u (mm) and t (s): load to 10 mm, hold, unload to 2 mm; 0.5 s per sample."""
    u = np.concatenate([np.linspace(0.0, 10.0, N_LOAD), np.full(N_HOLD, 10.0), np.linspace(10.0, 2.0, N_UNLOAD)])
    return u, 0.5 * np.arange(len(u))


CASES = {
    "base": ([], {}),
    "viscosity": ([PivotViscosity()], {"c_visc": 0.5}),            # N·mm·s/rad
    "plasticity": ([PivotPlasticity()], {"psi_y": 0.05}),          # rad: yields on loading
    "friction": ([PivotFriction()], {"tau_f": 0.01}),              # N·mm
    "grip_compliance": ([GripCompliance()], {"k_grip": 5.0}),      # N/mm
    "pivot_compliance": ([PivotCompliance()], {"k_pivot": 30.0}),  # N/mm
}


def _forward(effects):
    u, t = _load_hold_unload()
    rec = make_recording(LAT, u, np.zeros_like(u), xy=None, t_s=t)
    return Forward(rec, ModelSpec(LAT, u_max=10.0, effects=list(effects)))


def _fd_columns(fw, theta, hx=1e-5):
    """Central differences of cold full solves in x = log θ: (dR/dx (n, k), dxy/dx (n, n_main, 2, k))."""
    cols_R, cols_X = [], []
    for p in fw.spec.params:
        up, dn = dict(theta), dict(theta)
        up[p.name] = theta[p.name] * np.exp(hx)
        dn[p.name] = theta[p.name] * np.exp(-hx)
        a, b = fw.predict(up), fw.predict(dn)
        cols_R.append((a.R - b.R) / (2 * hx))
        cols_X.append((a.xy - b.xy) / (2 * hx))
    return np.stack(cols_R, -1), np.stack(cols_X, -1)


@pytest.mark.parametrize("case", sorted(CASES))
def test_sensitivities_equal_finite_differences_of_full_solves(case):
    effects, extra = CASES[case]
    fw = _forward(effects)
    theta = {**BASE, **extra}
    names = [p.name for p in fw.spec.params]
    base = fw.predict(theta)
    sens = fw.jacobian(theta, names, base)
    scale = np.array([theta[k] for k in names])            # dθ/dx for log-parameters
    fd_R, fd_X = _fd_columns(fw, theta)
    for j, name in enumerate(names):
        for got, ref in ((sens.R[..., j] * scale[j], fd_R[..., j]), (sens.xy[..., j] * scale[j], fd_X[..., j])):
            assert np.linalg.norm(ref) > 0, (case, name)
            err = np.linalg.norm(got - ref) / np.linalg.norm(ref)
            assert err < 1e-4, (case, name, err)
    if fw.spec.stateful:          # the states' sensitivities are kept on the base for extrapolated warm starts
        assert base.tangent["names"] == names and len(base.tangent["dstates"]) == len(base.R)


def test_the_history_cases_leave_the_elastic_range():
    """The plasticity and friction cases above test the return mapping only if the sliders do move."""
    el = _forward([]).predict(BASE)
    pl = _forward([PivotPlasticity()]).predict({**BASE, "psi_y": 0.05})
    assert pl.R[N_LOAD - 1] < 0.9 * el.R[N_LOAD - 1]                       # yield caps the force
    assert not np.allclose(pl.R[-1], el.R[-1], rtol=0.05)                   # permanent set on unloading
    fr = _forward([PivotFriction()]).predict({**BASE, "tau_f": 0.01})
    assert fr.R[N_LOAD - 1] - el.R[N_LOAD - 1] > 1e-3 and fr.R[-1] - el.R[-1] < -1e-3   # hysteresis, N


def test_extrapolated_warm_start_gives_the_same_solution():
    fw = _forward([PivotViscosity()])
    theta = {**BASE, "c_visc": 0.5}
    base = fw.predict(theta)
    plain = Prediction(base.R, base.xy, base.states, base.extra)
    fw.jacobian(theta, list(theta), base)
    new = {k: v * 1.02 for k, v in theta.items()}
    a, b = fw.predict(new, plain), fw.predict(new, base)
    np.testing.assert_allclose(a.R, b.R, rtol=0, atol=1e-8)
    np.testing.assert_allclose(a.xy, b.xy, rtol=0, atol=1e-8)


def test_substeps_are_replayed():
    """A solve in substeps is differentiated along the increments it took."""
    from panto_mj.solve.history import solve_history

    fw = _forward([PivotPlasticity()])
    theta = {**BASE, "psi_y": 0.05}
    base = solve_history(fw.spec.build(theta), fw.rec, substeps=2)
    assert len(base.steps) == 2 * len(fw.rec.u_mm)
    sens = history_jacobian(fw.spec, theta, ["s", "psi_y"], fw.rec, base)
    up = solve_history(fw.spec.build({**theta, "psi_y": 0.05 * (1 + 1e-5)}), fw.rec, substeps=2)
    dn = solve_history(fw.spec.build({**theta, "psi_y": 0.05 * (1 - 1e-5)}), fw.rec, substeps=2)
    ref = (up.R - dn.R) / (2 * 0.05 * 1e-5)
    assert np.linalg.norm(sens.R[:, 1] - ref) < 1e-4 * np.linalg.norm(ref)


def test_bisected_increments_are_replayed(monkeypatch):
    """An increment whose Newton solve fails is cut in two; the sensitivities follow the cut steps."""
    import panto_mj.solve.history as hist

    fw = _forward([PivotViscosity()])
    theta = {**BASE, "c_visc": 0.5}
    target = fw.lam[5]
    newton, fails = hist._newton, {"left": 0}

    def flaky(model, q, lam, **kw):          # the first two tries at the 6th sample fail
        if lam == target and fails["left"] > 0:
            fails["left"] -= 1
            return q, False, 0, None
        return newton(model, q, lam, **kw)

    monkeypatch.setattr(hist, "_newton", flaky)

    def solve(th):
        fails["left"] = 2
        return fw.predict(th)

    base = solve(theta)
    assert len(base.steps) == len(fw.rec.u_mm) + 1 and base.steps[5][0] == base.steps[6][0] == 5
    sens = fw.jacobian(theta, ["c_visc"], base)
    hx = 1e-5
    ref = (solve({**theta, "c_visc": 0.5 * np.exp(hx)}).R - solve({**theta, "c_visc": 0.5 * np.exp(-hx)}).R) / (2 * hx)
    assert np.linalg.norm(sens.R[:, 0] * 0.5 - ref) < 1e-4 * np.linalg.norm(ref)


@pytest.mark.parametrize("case", ["base", "plasticity"])
def test_sparse_family_tangents_give_the_same_sensitivities(case, monkeypatch):
    """Large models assemble the family tangents as sparse matrices; the result is the same."""
    import panto_mj.solve.sensitivity as sens

    effects, extra = CASES[case]
    fw = _forward(effects)
    theta = {**BASE, **extra}
    base = fw.predict(theta)
    dense = fw.jacobian(theta, list(theta), base)
    monkeypatch.setattr(sens._Assembly, "DENSE_UP_TO", 0)
    sparse = fw.jacobian(theta, list(theta), base)
    for a, b in ((sparse.R, dense.R), (sparse.xy, dense.xy)):          # equal up to round-off
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * np.max(np.abs(b)))


def test_a_base_of_other_parameters_is_refused():
    fw = _forward([PivotViscosity()])
    base = fw.predict({**BASE, "c_visc": 0.5})
    with pytest.raises(SensitivityError, match="not the solution"):
        fw.jacobian({**BASE, "c_visc": 0.7}, ["c_visc"], base)


class _NoSensitivities(Forward):
    """The same forward model with its own predict: fit falls back to finite differences of solves."""

    def predict(self, theta, warm=None):
        return super().predict(theta, warm)


def test_forward_models_that_replace_predict_get_no_sensitivities():
    fw = _NoSensitivities(_forward([]).rec)
    assert not fw.analytic_jacobian and _forward([]).analytic_jacobian
    with pytest.raises(SensitivityError):
        fw.jacobian(BASE, ["a"])


def test_fit_with_sensitivities_equals_the_finite_difference_fit_with_fewer_solves():
    u = np.linspace(0, 12, 60)
    rec = synthetic_recording(ModelSpec(LAT), BASE, u, seed=4)
    res = fit([rec])
    ref = fit([rec], forward=_NoSensitivities)
    assert res.status.value == ref.status.value == "converged"
    for k in BASE:
        # the finite-difference Jacobian (steps 1e-4 in x) stops ~1e-6 away from the optimum: compare
        # at 1e-5 relative and at 1e-3 standard errors
        d = abs(res.params[k] - ref.params[k])
        assert d <= 1e-5 * abs(ref.params[k]) and d <= 1e-3 * ref.stderr[k], (k, res.params[k], ref.params[k])
        assert abs(res.stderr[k] - ref.stderr[k]) <= 1e-3 * ref.stderr[k]
    assert res.n_solves < ref.n_solves / 2 and res.n_sensitivities > 0 and ref.n_sensitivities == 0
    np.testing.assert_allclose(res.chi2, ref.chi2, rtol=1e-8)
    # the sensitivity fit is at the optimum: a Gauss-Newton step from it is below 1e-6 in x
    fw = Forward(rec, res.spec)
    th = {k: res.params[k] for k in BASE}
    pred = fw.predict(th)
    sens = fw.jacobian(th, list(BASE), pred)
    r = np.concatenate([((pred.R if c.name == "R_N" else pred.xy)[c.where] - c.data) / res.sigma[c.name]
                        for c in res.channels])
    J = np.concatenate([(sens.R if c.name == "R_N" else sens.xy)[c.where] / res.sigma[c.name]
                        for c in res.channels]) * np.array(list(th.values()))
    assert np.max(np.abs(np.linalg.solve(J.T @ J, J.T @ r))) < 1e-6


def test_viscous_fit_with_sensitivities_equals_the_finite_difference_fit():
    """The history model the sensitivities are for: same parameters to 1e-6, under half the solves."""
    theta = {**BASE, "c_visc": 1.0}                      # N·mm·s/rad
    u = np.concatenate([np.linspace(0, 10, 16), np.full(6, 10.0), np.linspace(10, 2, 14)])
    spec = ModelSpec(LAT, effects=[PivotViscosity()])
    rec = synthetic_recording(spec, theta, u, t_s=0.5 * np.arange(len(u)), seed=2)
    res = fit([rec], spec, start={"c_visc": 0.3})
    ref = fit([rec], spec, start={"c_visc": 0.3}, forward=_NoSensitivities)
    assert res.status.value == ref.status.value == "converged"
    for k in theta:
        assert abs(res.params[k] - ref.params[k]) <= 1e-6 * abs(ref.params[k]), (k, res.params[k], ref.params[k])
    np.testing.assert_allclose(res.chi2, ref.chi2, rtol=1e-8)
    assert res.n_solves < ref.n_solves / 2
