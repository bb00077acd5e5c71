"""Batch MuJoCo runs: scaled twins are the generated twins, rollout batches give the sequential curves."""
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.model.lattice import paper_specimen
from panto_mj.twin.batch import BatchStatus, scaled_twin, simulate_batch
from panto_mj.twin.quasistatic import SimOptions, simulate

SETS = [(6.5, 2.0, 0.55), (6.5, 2.0, 2.2), (13.0, 1.0, 2.2), (3.25, 2.0, 4.4)]


@pytest.fixture(scope="module")
def twin():
    return mjcf.read_twin(mjcf.generate(paper_specimen(), 6.5, 2.0, 2.2))


def test_scaled_twin_has_the_springs_of_the_generated_twin(twin):
    for abs_ in [(13.0, 1.0, 2.2), (3.25, 4.0, 0.5)]:
        got = scaled_twin(twin, abs_).m
        ref = mjcf.read_twin(mjcf.generate(paper_specimen(), *abs_)).m
        for f in ("jnt_stiffness", "jnt_stiffnesspoly", "tendon_stiffness", "tendon_stiffnesspoly",
                  "actuator_gainprm", "actuator_biasprm"):
            np.testing.assert_allclose(getattr(got, f), getattr(ref, f), rtol=1e-14, atol=1e-15, err_msg=f)


def test_batch_curves_equal_sequential_runs_within_the_settling_tolerance(twin):
    opt = SimOptions(points=6)
    b = simulate_batch(twin, SETS, opt, nthread=2)
    assert b.status is BatchStatus.SETTLED and b.R.shape == (len(SETS), 6)
    for i, s in enumerate(SETS):
        seq = simulate(scaled_twin(twin, s), opt)
        assert seq.status.value == "settled"
        assert np.max(np.abs(b.R[i] - seq.R)) <= 1e-4 * abs(seq.R[-1])
    # physics: a stiffer pivot (s) pulls harder at every λ; the curve rises with λ
    assert np.all(b.R[1] > b.R[0]) and np.all(np.diff(b.R, axis=1) > 0)


def test_bad_batches_are_named(twin):
    with pytest.raises(ValueError, match="at least one"):
        simulate_batch(twin, [])
    with pytest.raises(ValueError, match="must be finite and > 0"):
        scaled_twin(twin, (1.0, -2.0, 1.0))
