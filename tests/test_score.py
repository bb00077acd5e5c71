"""Rao's score test for defect places, and the thinned recording a history model's start grid is scored on."""
import numpy as np
import pytest

from panto_mj.discover.score import best_places, score_places
from panto_mj.discover.search import CoarseForward, Task, thinned
from panto_mj.identify.fit import fit
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.model.effects import LocalDefect, all_locations
from panto_mj.model.effects.compose import compose
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.params import ModelSpec

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def test_the_score_of_a_small_defect_is_the_chi2_its_refit_removes_and_ranks_its_place_first():
    """Near f = 1 the model is linear in log f: the score S (one Gauss–Newton step with a, b, s refitted)
    equals the χ² decrease of the full refit with the defect, and its step gives the factor."""
    lat = paper_specimen()
    u = np.linspace(0.3, 12, 30)
    rec = synthetic_recording(ModelSpec(lat, effects=[LocalDefect(pivot=6)]), {**BASE, "defect_factor": 0.85}, u,
                              sigma_R=0.0002, sigma_xy=0.002, seed=3)
    base = fit([rec], forward=CoarseForward)
    scored = score_places([rec], base, [], all_locations(lat), forward=CoarseForward)
    assert len(scored) == len(all_locations(lat))
    top = scored[0]
    assert top["place"].label() == "local_defect@pivot6"
    assert top["score"] > 5 * scored[1]["score"]                  # the place stands out
    refit = fit([rec], ModelSpec(lat, u_max=12.0, effects=[LocalDefect(pivot=6)]),
                start={**{k: base.params[k] for k in "abs"}, "defect_factor": top["factor_start"]},
                forward=CoarseForward)
    gain = base.chi2 - refit.chi2
    assert gain > 100
    assert abs(top["score"] - gain) < 0.1 * gain
    assert abs(top["factor_start"] - refit.params["defect_factor"]) < 0.02
    assert abs(refit.params["defect_factor"] - 0.85) < 0.02
    kinds = best_places(scored, 2)
    assert [d["place"].pivot is not None for d in kinds] == [True, True, False, False]


@pytest.mark.slow
def test_a_second_weak_pivot_masked_in_the_base_fit_ranks_first_at_the_fit_with_the_first():
    """Two weak pivots on 10×2: at the fit that holds one of them, the other is the best-scored pivot."""
    lat = Lattice(10, 2, 13.0, 4)
    effs = compose([LocalDefect(pivot=6), LocalDefect(pivot=19)])       # pivot19 first: names sort as labels
    u = np.linspace(0, 12, 40)
    rec = synthetic_recording(ModelSpec(lat, effects=effs), {**BASE, "defect_factor": 0.2, "defect_factor_2": 0.15},
                              u, seed=11)
    first = [LocalDefect(pivot=19)]
    one = Task("one", first, [rec], {**BASE, "defect_factor": 0.3}, max_nfev=25)()["res"]
    scored = score_places([rec], one, first, all_locations(lat), forward=CoarseForward)
    assert all(d["place"].label() != "local_defect@pivot19" for d in scored)
    assert best_places(scored, 1)[0]["place"].label() == "local_defect@pivot6"
    assert 0.05 < best_places(scored, 1)[0]["factor_start"] < 0.5


def test_a_thinned_recording_keeps_every_reversal_and_hold_and_the_recorded_times():
    lat = paper_specimen()
    up = np.linspace(0, 12, 70)
    u = np.concatenate([up, np.full(15, 12.0), up[::-1][1:]])
    t = np.arange(len(u)) * 0.5
    rec = synthetic_recording(ModelSpec(lat), BASE, u, t_s=t, seed=1)
    th = thinned(rec, 40)
    assert 40 <= len(th.u_mm) <= 48
    keep = np.searchsorted(t, th.t_s)
    np.testing.assert_array_equal(t[keep], th.t_s)                 # recorded times, not resampled
    np.testing.assert_array_equal(th.u_mm, u[keep])
    np.testing.assert_array_equal(th.R_N, rec.R_N[keep])
    np.testing.assert_array_equal(th.xy, rec.xy[keep])
    for i in (0, 69, 70, 84, 85, len(u) - 1):                      # start, hold begins and ends, end
        assert i in keep, i
    assert th.u_mm.max() == 12.0 and set(th.phases()) == {"loading", "hold", "unloading"}
    short = synthetic_recording(ModelSpec(lat), BASE, up[:30], seed=1)
    assert thinned(short, 40) is short
