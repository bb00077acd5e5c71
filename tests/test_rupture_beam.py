"""The beam over the drops of a force-only sawtooth (discover.rupture.greedy.beam)."""
import numpy as np

from panto_mj.discover.rupture import detect_drops
from panto_mj.discover.rupture.greedy import _Greedy, beam
from panto_mj.identify.rupture.forward import RuptureForward
from panto_mj.io.recording import make_recording
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.model.rupture import FiberRupture

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def _force_only():
    """The specimen with two links breaking (Weibull strains, seed 3), force only, σ_R = 0.002 N."""
    lat, u = paper_specimen(), np.linspace(0, 13, 150)
    eff = FiberRupture("strain", 0.009, distribution="weibull", seed=3)
    spec = ModelSpec(lat, u_max=13.0, effects=[eff])
    f = RuptureForward(make_recording(lat, u, np.zeros_like(u)), spec, max_points=10 ** 6, tol_mm=1e-6)
    pred = f.predict({**BASE, eff.pname: eff.threshold})
    R = pred.R + 0.002 * np.random.default_rng(4).standard_normal(len(u))
    return make_recording(lat, u, R, sigma={"R_N": 0.002}), f.last_path


def _events(g):
    return [tuple(x["index"] for x in d["elements"]) for d in g.per_drop]


def test_a_beam_of_one_without_alternatives_is_the_greedy_reading_and_a_wider_one_scores_no_worse():
    rec, path = _force_only()
    drops = detect_drops(rec, 0.002)
    assert len(drops) == len(path.events) == 2
    g = _Greedy(rec, drops, BASE, None, "link", "strain", "force")
    for k, d in enumerate(drops):
        g.step(k, d)
    (b1,) = beam(rec, drops, BASE, None, "link", "strain", "force", 1, 0)
    assert _events(b1) == _events(g)
    wide = beam(rec, drops, BASE, None, "link", "strain", "force", 3, 2)
    assert 1 <= len(wide) <= 3
    assert [h.score for h in wide] == sorted(h.score for h in wide)
    # two drops, at most 1 + 2 options at the first: the greedy prefix is kept, so the best is no worse
    assert wide[0].score <= b1.score + 1e-9 * abs(b1.score)
    # no break count inflated: each drop is one break, as in the truth
    assert [len(d["elements"]) for d in wide[0].per_drop] == [len(ev.elements) for ev in path.events]
