"""A multi-start candidate fit spread over the workers (one task per start) is the same fit as run in one task."""
import numpy as np

from panto_mj.discover.search import Task, run_split, run_tasks
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.model.effects import GripCompliance
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec


def test_split_starts_give_the_same_best_fit_and_alternative():
    lat = paper_specimen()
    eff = GripCompliance()
    spec = ModelSpec(lat, u_max=12.0, effects=[eff])
    rec = synthetic_recording(spec, {"a": 6.5, "b": 2.0, "s": 2.2, "k_grip": 0.5}, np.linspace(0, 12, 25), seed=2)
    starts = [{"a": 6.0, "b": 2.0, "s": 2.0, "k_grip": 5.0}, {"a": 3.0, "b": 1.0, "s": 1.0, "k_grip": 0.2},
              {"a": 1e4 * 0.99, "b": 2.0, "s": 2.0, "k_grip": 0.3}]
    task = Task("grip", [eff], [rec], starts, max_nfev=6)
    assert len(task.split()) == 3
    (whole,), (split,) = run_tasks([task], 1), run_split([task], 1)
    assert split["label"] == whole["label"] == "grip"
    assert split["res"].chi2 == whole["res"].chi2
    assert split["res"].params == whole["res"].params
    assert split["alt_params"] == whole["alt_params"]
    single = Task("one", [eff], [rec], starts[0], max_nfev=6)
    assert single.split() == [single]
