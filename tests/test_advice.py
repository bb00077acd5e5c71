"""Advice names only what the recordings lack, and how much the position σ would have to shrink."""
import numpy as np
import pytest

from panto_mj.identify.advice import TARGET_REL_SE, recording_facts, remedies, sigma_shrink
from panto_mj.identify.fit import _channels, fit
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import make_recording
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.loading import LoadCase
from panto_mj.model.params import ModelSpec

TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}


def _facts(rec, use=("force", "positions")):
    return recording_facts([rec], _channels([rec], set(use)))


def test_sigma_shrink_is_the_analytic_factor():
    """One parameter, force information 1, position information q per unit: SE(f) = 1/√(1 + q f²) ≤ 0.1."""
    q = 4.0
    J = np.array([[1.0], [np.sqrt(q)]])
    f = sigma_shrink(J, np.array([False, True]), 0, lambda sd: sd)
    assert f == pytest.approx(np.sqrt((1 / TARGET_REL_SE ** 2 - 1) / q), rel=1e-6)
    # two parameters the positions see only as a sum: no σ separates them
    J2 = np.array([[1.0, 1.0], [1.0, 1.0]])
    assert sigma_shrink(J2, np.array([False, True]), 0, lambda sd: sd) is None


@pytest.mark.parametrize("nodes", ["none", "pivots"])
def test_remedies_never_name_a_channel_or_test_the_recording_has(nodes):
    rec = synthetic_recording(ModelSpec(paper_specimen(), test=LoadCase("shear")), TRUTH, np.linspace(0, 8, 9),
                              nodes=nodes, seed=1)
    f = _facts(rec)
    for k in ("a", "b", "s", "k_grip", "k_pivot", "defect_factor", "k2_axial"):
        text = " ".join(remedies(k, f))
        if rec.has_positions:
            assert "node positions (" not in text and "--channels" not in text, (k, text)
        elif k in ("a", "b", "s", "k_grip"):
            assert "node positions" in text and "force only" in text
        assert "a shear test" not in text and "or shear" not in text and "shear or" not in text, text
    # positions recorded but not fitted: the advice says to fit them, not to record them
    text = " ".join(remedies("s", _facts(rec, ("force",))))
    assert ("--channels force,positions" in text) == rec.has_positions


def test_history_advice_follows_the_phases_and_times_of_the_recording():
    lat = paper_specimen()
    up = np.linspace(0, 6, 13)
    u_cycle = np.concatenate([up, up[::-1][1:]])
    loading = make_recording(lat, up, np.zeros(13))
    cycle = make_recording(lat, u_cycle, np.zeros(25), t_s=np.arange(25.0))
    assert any("unloading branch" in t for t in remedies("tau_f", _facts(loading, ("force",))))
    assert not any("unloading branch" in t for t in remedies("tau_f", _facts(cycle, ("force",))))
    assert any("time stamps" in t for t in remedies("c_visc", _facts(loading, ("force",))))
    assert not any("time stamps" in t for t in remedies("c_visc", _facts(cycle, ("force",))))
    assert any("second grip speed" in t and "0.5 mm/s" in t for t in remedies("c_visc", _facts(cycle, ("force",))))


def test_a_fit_with_positions_states_the_sigma_shrink_and_never_asks_for_positions():
    """Shear of the specimen with noisy positions (σ 0.3 mm): whatever is flagged, the advice is about what the
    recording lacks (another test, larger u, another specimen) or the σ its positions would need."""
    rec = synthetic_recording(ModelSpec(paper_specimen(), test=LoadCase("shear")), TRUTH, np.linspace(0, 12, 41),
                              seed=3, sigma_xy=0.3)
    res = fit([rec])
    assert res.identifiability, "this recording is expected to leave a parameter undetermined"
    for k, fl in res.identifiability.items():
        assert "node positions (" not in fl["advice"]
        assert "only shear" in fl["advice"]
        assert ("shrink" in fl["advice"]) or ("cannot do it at any precision" in fl["advice"])
        if fl.get("sigma_shrink"):
            assert f"{0.3 / fl['sigma_shrink']:.3g} mm" in fl["advice"]


def test_the_stated_sigma_shrink_delivers_the_target_precision():
    """Re-record the shear test with positions at the σ the advice names: the fit's relative SE of the
    flagged parameter comes out near the 10 % target (linearised prediction checked by a new fit)."""
    spec = ModelSpec(paper_specimen(), test=LoadCase("shear"))
    u = np.linspace(0, 12, 41)
    res = fit([synthetic_recording(spec, TRUTH, u, seed=3, sigma_xy=0.3)])
    k, fl = next((k, fl) for k, fl in res.identifiability.items() if fl.get("sigma_shrink"))
    better = fit([synthetic_recording(spec, TRUTH, u, seed=3, sigma_xy=0.3 / fl["sigma_shrink"])])
    rel = better.stderr[k] / better.params[k]
    assert 0.75 * TARGET_REL_SE < rel < 1.25 * TARGET_REL_SE, rel
