"""Multi-start search: the common-scale homogeneity it relies on, and that it finds the right valley."""
import numpy as np
import pytest

from panto_mj.model.effects import (GripCompliance, PivotCompliance, PivotFriction, PivotPlasticity, PivotViscosity,
                              ShearNonlinearity)
from panto_mj.identify.fit import fit
from panto_mj.identify.forward import Forward
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.io.recording import make_recording
from panto_mj.identify.starts import grid_starts, scalable, search
from panto_mj.identify.synthetic import synthetic_recording

LAT = paper_specimen()
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def cycle(n=30, hold=6):
    up = np.linspace(0, 12, n)
    u = np.concatenate([up, np.full(hold, 12.0), up[::-1][1:]])
    return u, np.arange(len(u)) * 1.0


@pytest.mark.parametrize("eff,theta", [(GripCompliance(), {"k_grip": 0.5}), (PivotViscosity(), {"c_visc": 2.0}),
                                       (PivotFriction(), {"tau_f": 0.02}), (PivotPlasticity(), {"psi_y": 0.15}),
                                       (ShearNonlinearity(), {"kappa_shear": 3.0})],
                         ids=lambda v: getattr(v, "name", ""))
def test_scaling_every_force_parameter_scales_R_and_keeps_the_deformation(eff, theta):
    """E is homogeneous of degree 1 in the force-unit parameters: R(cθ) = c·R(θ), positions unchanged."""
    u, t = cycle()
    spec = ModelSpec(LAT, u_max=12.0, effects=[eff])
    fw = Forward(make_recording(LAT, u, np.zeros_like(u), t_s=t), spec)
    th = {**BASE, **theta}
    c = 2.7
    th2 = {k: (v * c if scalable(next(p for p in spec.params if p.name == k)) else v) for k, v in th.items()}
    p1, p2 = fw.predict(th), fw.predict(th2)
    assert np.max(np.abs(p2.R - c * p1.R)) <= 1e-7 * np.max(np.abs(p2.R))
    assert np.max(np.abs(p2.xy - p1.xy)) <= 1e-7


def test_search_returns_the_exact_common_scale():
    spec = ModelSpec(LAT, u_max=12.0)
    u = np.linspace(0, 12, 40)
    rec = synthetic_recording(spec, BASE, u, sigma_R=0.0, sigma_xy=0.0, nodes="none")
    (chi2, th), = search([rec], spec, [{k: v / 3.0 for k, v in BASE.items()}], {"R_N": 0.002}, keep=1)
    assert chi2 < 1e-6
    assert th == pytest.approx(BASE, rel=1e-6)


def test_grid_start_finds_a_strong_pivot_compliance_the_default_start_misses():
    """Force and positions of a specimen with soft pivots (k_p = 0.1 N/mm, far from the 30 N/mm start)."""
    eff = PivotCompliance()
    spec = ModelSpec(LAT, u_max=12.0, effects=[eff])
    truth = {**BASE, "k_pivot": 0.1}
    rec = synthetic_recording(spec, truth, np.linspace(0, 12, 60), seed=3)
    sigma = {"R_N": 0.002, "xy_mm": 0.05}
    starts = grid_starts(spec)
    assert len(starts) == 9 * len(eff.params[0].grid)
    (c0, th0), = search([rec], spec, starts, sigma, keep=1)
    res = fit([rec], spec, start=th0, max_nfev=20)
    assert res.chi2 / res.dof < 1.2
    assert abs(res.params["k_pivot"] - 0.1) < 3 * res.stderr["k_pivot"] + 0.01
    default = fit([rec], spec, max_nfev=20)               # Eq. 16 path with k_p = 30 N/mm
    assert default.chi2 > res.chi2


def test_bounded_search_of_a_history_model_keeps_the_same_starts_and_solves_less(monkeypatch):
    """The bound (misfit so far ≥ the keep-th best complete χ²) abandons solves, never changes the result."""
    import panto_mj.solve.history as history
    u, t = cycle(n=12, hold=0)
    spec = ModelSpec(LAT, u_max=12.0, effects=[PivotPlasticity()])
    rec = synthetic_recording(spec, {**BASE, "psi_y": 0.15}, u, seed=5, t_s=t)
    starts = grid_starts(spec, [BASE])
    calls = {"n": 0}
    newton = history._newton

    def counted(*a, **k):
        calls["n"] += 1
        return newton(*a, **k)
    monkeypatch.setattr(history, "_newton", counted)
    sigma = {"R_N": 0.002, "xy_mm": 0.05}
    out = {}
    for bound in (False, True):
        calls["n"] = 0
        out[bound] = (search([rec], spec, starts, sigma, keep=2, bound=bound), calls["n"])
    (full, n_full), (cut, n_cut) = out[False], out[True]
    assert len(full) == 2
    assert [c for c, _ in cut] == pytest.approx([c for c, _ in full], rel=1e-9)
    for (_, a), (_, b) in zip(cut, full):
        assert a == pytest.approx(b, rel=1e-9)
    assert n_cut < 0.8 * n_full, (n_cut, n_full)
