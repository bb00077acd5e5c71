"""Model selection statistics: per-channel likelihood, interleaved K-fold CV, calibrated threshold."""
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.stats import chi2

from panto_mj.discover.selection import (D_CRIT, cv_channel_chi2, evidence, interleaved_folds,
                                         threshold_from_null)
from panto_mj.identify.fit import Channel


def _lsq(X, ys, sig):
    """A FitResult-like weighted linear least-squares fit of channels ys (name → (data, design rows))."""
    chans, res, jac = [], [], []
    Xw = np.concatenate([X[name] / sig[name] for name in ys])
    yw = np.concatenate([ys[name] / sig[name] for name in ys])
    beta = np.linalg.lstsq(Xw, yw, rcond=None)[0]
    for name, y in ys.items():
        chans.append(Channel(name, 0, y, (np.arange(len(y)),), sig[name], False))
        res.append((X[name] @ beta - y) / sig[name])
        jac.append(X[name] / sig[name])
    return SimpleNamespace(channels=chans, residuals=np.concatenate(res), jacobian=np.concatenate(jac),
                           names=[f"p{i}" for i in range(X[next(iter(ys))].shape[1])], beta=beta)


def test_per_channel_likelihood_ratio_of_nested_linear_models_is_chi2_one_under_the_null():
    """Wilks: with σ profiled, −(D − log n) of one extra parameter is χ²₁ on null data (95 % point 3.84)."""
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 200)
    stats = []
    for _ in range(1500):
        y = 1 + 2 * t + 0.1 * rng.standard_normal(len(t))
        m0 = _lsq({"R_N": np.column_stack([np.ones_like(t), t])}, {"R_N": y}, {"R_N": 0.1})
        m1 = _lsq({"R_N": np.column_stack([np.ones_like(t), t, t ** 2])}, {"R_N": y}, {"R_N": 0.1})
        ev = evidence(m0, m1)
        stats.append(-(ev["D"] - ev["penalty"]))
    q = np.quantile(stats, 0.95)
    assert abs(q - chi2.ppf(0.95, 1)) < 0.5, q
    assert np.mean(np.array(stats) > chi2.ppf(0.95, 1)) < 0.07


def test_a_force_misfit_counts_although_positions_dominate_the_sample_count():
    """The failure of the pooled held-out ratio: 150 force samples with a misfit, 6000 position samples
    at noise.  Pooled χ² drops by < 10 %, yet the per-channel evidence is decisive."""
    rng = np.random.default_rng(1)
    t = np.linspace(0, 1, 150)
    yR = t + 0.03 * np.sin(3 * t) + 0.01 * rng.standard_normal(len(t))
    tx = np.linspace(0, 1, 6000)
    yx = 2 * tx + 0.05 * rng.standard_normal(len(tx))
    sig = {"R_N": 0.01, "xy_mm": 0.05}
    X0 = {"R_N": np.column_stack([t, np.zeros_like(t)]), "xy_mm": np.column_stack([np.zeros_like(tx), tx])}
    X1 = {"R_N": np.column_stack([t, np.zeros_like(t), np.sin(3 * t)]),
          "xy_mm": np.column_stack([np.zeros_like(tx), tx, np.zeros_like(tx)])}
    m0 = _lsq(X0, {"R_N": yR, "xy_mm": yx}, sig)
    m1 = _lsq(X1, {"R_N": yR, "xy_mm": yx}, sig)
    pooled = float(m1.residuals @ m1.residuals) / float(m0.residuals @ m0.residuals)
    ev = evidence(m0, m1)
    assert pooled > 0.9                      # the old rule (ratio < 0.9) would have rejected it
    assert ev["D"] < -D_CRIT and ev["per_channel"]["R_N"] < -D_CRIT
    assert abs(ev["per_channel"]["xy_mm"]) < 5


def test_interleaved_folds_sample_every_part_of_the_test():
    for n in (43, 150, 301):
        f = interleaved_folds(n, 5)
        tenths = np.array_split(np.arange(n), 10)
        for k in range(5):
            assert (f == k).sum() >= n // 5 - n // 25 - 1
            # every fold has samples in at least 8 of the 10 tenths: no fold is the end of the test
            assert sum(np.any(f[p] == k) for p in tenths) >= 8


def test_linearised_cv_is_exact_refit_cv_for_a_linear_model():
    rng = np.random.default_rng(2)
    t = np.linspace(0, 1, 120)
    X = np.column_stack([np.ones_like(t), t, t ** 2])
    y = 1 + t - t ** 2 + 0.05 * rng.standard_normal(len(t))
    m = _lsq({"R_N": X}, {"R_N": y}, {"R_N": 0.05})
    chi, n = cv_channel_chi2(m, 5, ridge=1e-12)["R_N"]
    fold = interleaved_folds(len(t), 5)
    exact = 0.0
    for k in range(5):
        tr = fold != k
        beta = np.linalg.lstsq(X[tr], y[tr], rcond=None)[0]
        exact += float(np.sum(((X[~tr] @ beta - y[~tr]) / 0.05) ** 2))
    assert n == len(t)
    np.testing.assert_allclose(chi, exact, rtol=1e-6)
    assert chi > float(m.residuals @ m.residuals)    # held-out residuals exceed the fitted ones


def test_threshold_from_a_null_sample_is_its_lower_five_percent_point():
    rng = np.random.default_rng(3)
    null = -chi2.rvs(3, size=4000, random_state=rng)
    th = threshold_from_null(null, 0.05)
    np.testing.assert_allclose(th["D_crit"], chi2.ppf(0.95, 3), rtol=0.05)
    assert th["rate_upper95_at_D_CRIT"] >= th["rate_at_D_CRIT"]


@pytest.mark.slow
def test_false_discoveries_on_a_parametric_bootstrap_of_a_base_fit_are_rare():
    """Base-model data (bootstrap of a base fit: reference solver, fresh noise): the smallest ΔBIC of every
    candidate stays above −D_CRIT.  At a 5 % rate, 2 or more hits in 5 replicates has probability 2 %."""
    from panto_mj.discover.calibrate import calibrate
    from panto_mj.identify.synthetic import synthetic_recording
    from panto_mj.model.lattice import paper_specimen
    from panto_mj.model.params import ModelSpec
    u = np.linspace(0, 12, 40)
    seed_rec = synthetic_recording(ModelSpec(paper_specimen()), {"a": 6.5, "b": 2.0, "s": 2.2}, u, nodes="none",
                                   seed=21)
    out = calibrate([seed_rec], n_per=5, jobs=2, seed=500)
    assert out["n"] == 5
    assert out["false_at_D_CRIT"] <= 1


def test_a_continued_calibration_draws_the_replicates_a_single_run_draws():
    """Replicate i carries noise seed seed+i whatever run makes it, so ``--resume`` completes a run exactly."""
    from panto_mj.discover.calibrate import bootstrap_replicates
    from panto_mj.identify.synthetic import synthetic_recording
    from panto_mj.model.lattice import paper_specimen
    from panto_mj.model.params import ModelSpec
    u = np.linspace(0.5, 12, 16)
    rec = synthetic_recording(ModelSpec(paper_specimen()), {"a": 6.5, "b": 2.0, "s": 2.2}, u, nodes="none",
                              seed=4)
    whole, th = bootstrap_replicates(rec, 3, seed=40)
    rest, th2 = bootstrap_replicates(rec, 1, seed=40, start=2)
    assert th == th2
    np.testing.assert_array_equal(rest[0].R_N, whole[2].R_N)
    assert not np.array_equal(whole[1].R_N, whole[2].R_N)
