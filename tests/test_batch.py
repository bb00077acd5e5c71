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


def test_batch_settles_at_the_references_equilibria_with_the_exact_forces(twin):
    """The exact-force corrections (cosine law, moved-anchor lever) reach the rollout as qfrc_applied: every
    set's curve is the reference solver's within 1e-6 of max R (measured 3.1–3.5e-7) and the sequential
    driver's; without them the batch misses the reference by 4e-6–2e-5 (the twin's Taylor law)."""
    from panto_mj.model import build_model
    from panto_mj.solve.reference import solve_path
    sets = [(6.5, 2.0, 2.2), (13.0, 1.0, 2.2)]
    errs = {}
    for exact in (True, False):
        b = simulate_batch(twin, sets, SimOptions(points=6, exact_forces=exact), nthread=1)
        assert b.status is BatchStatus.SETTLED
        for i, s in enumerate(sets):
            ref = solve_path(build_model(paper_specimen(), s, u_max=12.0), 6, "newton")
            errs[exact, i] = np.max(np.abs(b.R[i] - ref.R[1:])) / np.max(np.abs(ref.R))
            if exact:
                seq = simulate(scaled_twin(twin, s), SimOptions(points=6))
                assert np.max(np.abs(b.R[i] - seq.R)) <= 1e-6 * np.max(np.abs(seq.R))
    assert max(errs[True, i] for i in range(2)) <= 1e-6
    assert max(errs[False, i] for i in range(2)) > 3e-6
    assert all(errs[False, i] > 3 * errs[True, i] for i in range(2))
