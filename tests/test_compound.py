"""Several effects at once: composition as model modifiers, and forward/backward selection finds the set."""
import numpy as np
import pytest

from panto_mj.discover.diagnose import diagnose
from panto_mj.errors import InputError
from panto_mj.identify.forward import Forward
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import make_recording
from panto_mj.model.effects import GripCompliance, LocalDefect, PivotFriction, PivotPlasticity, PivotViscosity, \
    ShearNonlinearity
from panto_mj.model.effects.compose import Tagged, compose
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec

LAT = paper_specimen()
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def _cycle():
    up = np.linspace(0, 12, 70)
    return np.concatenate([up, np.full(15, 12.0), up[::-1][1:]])


def test_one_effect_at_two_places_scales_both_and_nothing_else():
    effs = compose([LocalDefect(pivot=4), LocalDefect(pivot=8)])
    assert isinstance(effs[1], Tagged) and [p.name for p in effs[1].params] == ["defect_factor_2"]
    spec = ModelSpec(LAT, effects=effs)
    m = spec.build({**BASE, "defect_factor": 0.3, "defect_factor_2": 2.0})
    k = m.families[[f.kind for f in m.families].index("s")].k
    q = LAT.quad_pivot
    np.testing.assert_allclose(k[q == 3], 0.3 * BASE["s"])
    np.testing.assert_allclose(k[q == 7], 2.0 * BASE["s"])
    np.testing.assert_allclose(k[(q != 3) & (q != 7)], BASE["s"])


def test_composition_does_not_depend_on_the_order_and_refuses_impossible_pairs():
    u = np.concatenate([np.linspace(0, 10, 25), np.linspace(10, 2, 20)[1:]])
    t = np.arange(len(u)) * 1.0
    rec = make_recording(LAT, u, np.zeros_like(u), t_s=t)
    th = {**BASE, "k_grip": 2.0, "tau_f": 0.01, "c_visc": 0.5, "defect_factor": 0.4}
    effs = [GripCompliance(), PivotFriction(), PivotViscosity(), LocalDefect(pivot=4)]
    p1 = Forward(rec, ModelSpec(LAT, u_max=10, effects=compose(effs))).predict(th)
    p2 = Forward(rec, ModelSpec(LAT, u_max=10, effects=compose(effs[::-1]))).predict(th)
    np.testing.assert_allclose(p1.R, p2.R, atol=1e-9)
    # each ingredient matters: dropping the friction changes the force by more than the noise σ = 0.002 N
    p3 = Forward(rec, ModelSpec(LAT, u_max=10, effects=compose(effs[:1] + effs[2:]))).predict(th)
    assert np.max(np.abs(p1.R - p3.R)) > 0.002
    with pytest.raises(InputError, match="cannot act together"):
        compose([PivotPlasticity(), ShearNonlinearity()])
    with pytest.raises(InputError, match="cannot act together"):
        compose([LocalDefect(pivot=4), LocalDefect(pivot=4)])


@pytest.mark.slow
def test_a_weak_pivot_and_pivot_friction_are_both_found_with_their_place_and_size():
    spec = ModelSpec(LAT, effects=[LocalDefect(pivot=4), PivotFriction()])
    u = _cycle()
    rec = synthetic_recording(spec, {**BASE, "defect_factor": 0.15, "tau_f": 0.01}, u, t_s=np.arange(len(u)) * 1.0,
                              seed=6)
    r = diagnose([rec], jobs=2).report
    assert r["verdict"] == "explained"
    got = {e["name"]: e for e in r["effects"]}
    assert set(got) == {"local_defect", "pivot_friction"}
    assert got["local_defect"]["where"]["nodes"] == [4]
    for name, p, true in (("local_defect", "defect_factor", 0.15), ("pivot_friction", "tau_f", 0.01)):
        e = got[name]
        assert abs(e["parameters"][p] - true) < 3 * e["stderr"][p] + 0.05 * true
    assert all(abs(v - 1) < 0.2 for v in r["improved_fit"]["chi2_dof_per_channel"].values())
    assert r["effect"] == r["effects"][0] and r["effects"][0]["delta_bic"] <= r["effects"][1]["delta_bic"]


@pytest.mark.slow
def test_a_sparse_digitised_like_curve_with_friction_is_not_vetoed_by_held_out_extrapolation():
    """40 samples, no time, no σ, no positions, a locking-like steep end: the interleaved folds keep
    the decision about the effect, not about extrapolating the last samples."""
    u = np.linspace(0.3, 12, 40)
    spec = ModelSpec(LAT, effects=[PivotFriction(), ShearNonlinearity()])
    rec = synthetic_recording(spec, {**BASE, "tau_f": 0.1, "kappa_shear": 5.0}, u, sigma_R=0.004, nodes="none",
                              seed=9)
    rec.sigma = {}
    r = diagnose([rec], jobs=2).report
    assert r["noise"]["estimated"] == ["R_N"]
    assert r["verdict"] in ("explained", "partial")
    assert "pivot_friction" in {e["name"] for e in r["effects"]}
    chi = r["improved_fit"]["chi2_dof_per_channel"]["R_N"]
    assert (r["verdict"] == "explained") == (chi <= 1.25)
