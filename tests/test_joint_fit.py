"""One a, b, s from recordings of different tests and specimens of one material."""
import sys
from pathlib import Path

import numpy as np
import pytest

from panto_mj.identify.fit import fit
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import read_recording
from panto_mj.model.lattice import Lattice
from panto_mj.model.loading import LoadCase
from panto_mj.model.params import ModelSpec

DATA = Path(__file__).resolve().parents[1] / "data" / "tests"
sys.path.insert(0, str(DATA))
import make_tests  # noqa: E402

NAMES = ("bias", "shear", "point")


@pytest.fixture(scope="module")
def recs():
    return [read_recording(DATA / n) for n in NAMES]


@pytest.fixture(scope="module")
def joint(recs):
    return fit(recs)


@pytest.fixture(scope="module")
def at_truth(recs):
    """The linearisation at the true parameters (one least-squares evaluation, no search)."""
    return fit(recs, start=dict(make_tests.TRUTH), max_nfev=1)


def test_each_test_alone_barely_separates_a_b_s_and_together_they_do(at_truth):
    iu = np.triu_indices(3, 1)
    for alone in at_truth.single:
        assert np.max(np.abs(alone["corr"][iu])) > 0.99
        for k in at_truth.names:
            assert at_truth.stderr[k] < alone["stderr"][k] / 5
    assert np.max(np.abs(at_truth.corr[iu])) < 0.95


def test_the_shipped_recordings_are_what_the_generator_makes(recs):
    for name, rec in zip(NAMES, recs):
        new = make_tests.make_one(name)
        assert new.test == rec.test and new.lattice.spec() == rec.lattice.spec()
        np.testing.assert_allclose(new.R_N, rec.R_N, atol=1.01e-6)
        np.testing.assert_array_equal(new.u_mm, rec.u_mm)


@pytest.mark.slow
def test_joint_fit_recovers_the_material_within_3_se_and_is_tighter_than_any_test_alone(joint):
    assert joint.status.value == "converged"
    for k, v in make_tests.TRUTH.items():
        assert abs(joint.params[k] - v) < 3 * joint.stderr[k], (k, joint.params[k], joint.stderr[k])
    assert 0.7 < joint.chi2_dof < 1.4                     # the residuals are the noise (σ known)
    iu = np.triu_indices(3, 1)
    for alone in joint.single:
        for k in joint.names:
            assert joint.stderr[k] < alone["stderr"][k]
        assert np.max(np.abs(alone["corr"][iu])) > 0.99    # one force curve barely separates a, b, s
    assert np.max(np.abs(joint.corr[iu])) < 0.95
    # per-recording residuals are at the noise level of each test
    for row in joint.per_recording():
        assert 0.7 * make_tests.SIGMA_R < row["rms"]["R_N"] < 1.4 * make_tests.SIGMA_R


def test_joint_information_is_the_sum_of_the_tests(at_truth):
    """cov_joint⁻¹ = Σ cov_alone⁻¹ (in log-parameters): the tests' information adds up."""
    joint = at_truth
    th = np.array([joint.params[k] for k in joint.names])

    def info(se, corr):
        sd = np.array([se[k] for k in joint.names]) / th
        return np.linalg.inv(corr * np.outer(sd, sd))
    total = sum(info(a["stderr"], a["corr"]) for a in joint.single)
    np.testing.assert_allclose(info(joint.stderr, joint.corr), total, rtol=1e-6)


def test_recordings_of_different_link_lengths_are_refused():
    spec = ModelSpec(Lattice(6, 1, 13.0, 4), test=LoadCase("shear"))
    u = np.linspace(0, 6, 7)
    r1 = synthetic_recording(spec, make_tests.TRUTH, u, nodes="none", sigma_R=0.0)
    r2 = synthetic_recording(ModelSpec(Lattice(6, 1, 13.0, 4, fiber_angle_deg=60)), make_tests.TRUTH, u,
                             nodes="none", sigma_R=0.0)
    with pytest.raises(ValueError, match="link lengths.*one pitch, fiber angle"):
        fit([r1, r2])


@pytest.mark.slow
def test_a_real_single_bias_fit_is_looser_than_the_joint_one(recs, joint):
    alone = fit([recs[0]])
    for k in joint.names:
        assert joint.stderr[k] < alone.stderr[k] / 3
        # the linearised single-test SE at the joint parameters is the same order as the real fit's
        assert 0.3 < joint.single[0]["stderr"][k] / alone.stderr[k] < 3


@pytest.mark.slow
def test_joint_coverage_over_noise_seeds():
    """Over independent noise, the joint estimate lands within 3 SE every time (5 seeds)."""
    z = []
    for seed in range(5):
        rs = []
        for name in NAMES:
            lat, test, umax, _ = make_tests.TESTS[name]
            rs.append(synthetic_recording(ModelSpec(lat, test=test), make_tests.TRUTH,
                                          np.linspace(0, umax, 41), sigma_R=make_tests.SIGMA_R, nodes="none",
                                          seed=100 + seed))
        f = fit(rs)
        z.append([(f.params[k] - v) / f.stderr[k] for k, v in make_tests.TRUTH.items()])
    assert np.all(np.abs(z) < 3)


@pytest.mark.slow
def test_diagnose_takes_several_tests_of_one_specimen(recs):
    from panto_mj.discover.diagnose import diagnose
    d = diagnose(recs[:2], jobs=1)                       # bias and shear of the 6x1 specimen, no missing physics
    assert d.report["verdict"] == "none"
    with pytest.raises(ValueError, match="one specimen.*tests may differ"):
        diagnose([recs[0], recs[2]], jobs=1)
