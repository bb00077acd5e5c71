"""Profile-likelihood intervals: exact on a linear model, equal to a brute-force profile on the specimen,
open where the data bound a parameter on one side only."""
import json
from pathlib import Path

import numpy as np
import pytest
from scipy import stats
from scipy.optimize import minimize

from panto_mj.cli import main
from panto_mj.identify.fit import fit
from panto_mj.identify.profile import profile_intervals, thresholds
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import make_recording, read_recording, write_recording
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.solve.prediction import Prediction

DATA = Path(__file__).resolve().parents[1] / "data"
TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}


class LinearForward:
    """R linear in the fit coordinates (log a, log b, log s): χ² is exactly quadratic there."""

    analytic_jacobian = False

    def __init__(self, rec, spec):
        self.rec, self.spec = rec, spec
        u = np.asarray(rec.u_mm, float) / 12.0
        self.G = np.stack([u, u ** 2 - 0.3 * u, np.sin(3 * u)], axis=1)

    def predict(self, theta, warm=None):
        x = np.log([theta["a"], theta["b"], theta["s"]])
        R = self.G @ x
        return Prediction(R, np.zeros((len(R), self.rec.lattice.n_main, 2)), None, {}, theta=dict(theta))


def _linear_recording(sigma, seed=4, n=60, given=True):
    lat = paper_specimen()
    u = np.linspace(0, 12, n)
    fw = LinearForward(make_recording(lat, u, np.zeros(n)), None)
    R = fw.predict(TRUTH).R + sigma * np.random.default_rng(seed).standard_normal(n)
    return make_recording(lat, u, R, sigma={"R_N": sigma} if given else {})


@pytest.mark.parametrize("given", [True, False])
def test_linear_model_profile_intervals_are_the_exact_chi2_region(given):
    """χ² quadratic in x: profile interval = x̂ ± √q·SE_x, q the χ²₁ (σ known) or F(1, n−p) (σ estimated)
    quantile — the exact confidence region of a Gaussian linear model, equal to the linearised one."""
    rec = _linear_recording(0.01, given=given)
    res = fit([rec], forward=LinearForward)
    prof = profile_intervals([rec], res, forward=LinearForward, jobs=1)
    n = len(rec.u_mm)
    for lv, q in (("68", 0.6826894921370859), ("95", 0.95)):
        thr = stats.chi2.ppf(q, 1) if given else stats.f.ppf(q, 1, n - 3)
        assert prof.thresholds[lv] == pytest.approx(thr)
        for k in TRUTH:
            x, se = np.log(res.params[k]), res.stderr[k] / res.params[k]
            lo, hi = prof.profiles[k].interval[lv]
            np.testing.assert_allclose(np.log([lo, hi]), [x - np.sqrt(thr) * se, x + np.sqrt(thr) * se],
                                       rtol=0, atol=2e-4 * se)
    assert prof.statistic == ("chi2" if given else "F")
    assert all(p.identified for p in prof.profiles.values())


def test_thresholds_are_the_chi2_and_f_quantiles():
    assert thresholds(False, 100, 3) == pytest.approx({"68": 1.0, "95": 3.84146}, rel=1e-4)
    t = thresholds(True, 23, 3)
    assert t["95"] == pytest.approx(stats.t.ppf(0.975, 20) ** 2)


@pytest.fixture(scope="module")
def small():
    rec = synthetic_recording(ModelSpec(paper_specimen()), TRUTH, np.linspace(0, 12, 21), seed=31,
                              sigma_xy=0.1)
    res = fit([rec])
    return rec, res


@pytest.mark.slow
def test_specimen_profile_matches_a_brute_force_profile(small):
    """Our profile (stepping, warm starts, √Δ interpolation, run through two worker processes) against a
    brute-force one: a grid of a, at each an independent Nelder–Mead over (log b, log s) from the fit."""
    from panto_mj.identify.forward import Forward
    rec, res = small
    prof = profile_intervals([rec], res, names=["a"], jobs=2)
    fw = Forward(rec, res.spec)
    xy = rec.xy[:, rec.tracked_nodes[0] - 1:rec.tracked_nodes[-1]]

    def chi2(th):
        p = fw.predict(th)
        r1 = (p.R - rec.R_N) / rec.sigma["R_N"]
        r2 = (p.xy[:, rec.tracked_nodes[0] - 1:rec.tracked_nodes[-1]] - xy) / rec.sigma["xy_mm"]
        return float(r1 @ r1 + np.sum(r2 * r2))

    c_min = chi2({k: res.params[k] for k in TRUTH})
    assert c_min == pytest.approx(res.chi2, rel=1e-8)
    xa, se = np.log(res.params["a"]), res.stderr["a"] / res.params["a"]
    grid = xa + se * np.linspace(-2.75, 2.75, 12)
    start = np.log([res.params["b"], res.params["s"]])
    delta = []
    for g in grid:
        nm = minimize(lambda z: chi2({"a": np.exp(g), "b": np.exp(z[0]), "s": np.exp(z[1])}), start,
                      method="Nelder-Mead", options={"xatol": 1e-7, "fatol": 1e-7, "maxiter": 400})
        delta.append(nm.fun - c_min)
    delta = np.array(delta)
    assert np.all(delta > -1e-6)
    mid = np.argmin(delta)
    for lv, thr in prof.thresholds.items():
        lo_b = np.interp(np.sqrt(thr), np.sqrt(np.clip(delta[:mid + 1][::-1], 0, None)), grid[:mid + 1][::-1])
        hi_b = np.interp(np.sqrt(thr), np.sqrt(np.clip(delta[mid:], 0, None)), grid[mid:])
        lo, hi = np.log(prof.profiles["a"].interval[lv])
        assert abs(lo - lo_b) < 0.03 * se and abs(hi - hi_b) < 0.03 * se, (lv, lo, lo_b, hi, hi_b, se)


def test_force_only_recording_gives_an_open_interval_said_as_a_bound():
    """The shipped force-only curve bounds s from above only: s ≤ … at 95 %, no value at a bound reported."""
    rec = read_recording(DATA / "paper_like_force_only")
    res = fit([rec])
    prof = profile_intervals([rec], res, names=["s"], jobs=1)
    p = prof.profiles["s"]
    lo, hi = p.interval["95"]
    assert lo is None and hi is not None and hi > res.params["s"]
    assert p.side_status["lower"] == "open"
    assert p.text() == f"s ≤ {hi:.3g} N·mm"
    sm = p.summary()
    assert sm["estimate"] is None and not sm["identified"] and "not a measurement" in sm["why"]
    # along the open side the profile stays below the 95 % threshold down to the bound 1e-4 N·mm
    assert p.values.min() <= 1.0001e-4 and np.all(p.delta[p.values < res.params["s"]] < prof.thresholds["95"])


def test_fit_command_writes_intervals_and_profile_plots(small, tmp_path, capsys):
    rec, _ = small
    write_recording(rec, tmp_path / "r")
    out = tmp_path / "fit.json"
    assert main(["fit", str(tmp_path / "r.csv"), "--out", str(out), "--quiet", "--profiles",
                 str(tmp_path / "prof"), "--jobs", "2"]) == 0
    j = json.loads(out.read_text())
    assert set(j["intervals"]) == {"a", "b", "s"}
    for k, iv in j["intervals"].items():
        lo, hi = iv["95"]
        assert lo < iv["68"][0] < j["params"][k] < iv["68"][1] < hi
    text = capsys.readouterr().out
    assert "95 % profile" in text and "lin. SE" in text and "std. error" in text
    for k in "abs":
        assert (tmp_path / "prof" / f"profile_{k}.png").stat().st_size > 10_000
    assert j["information"]["names"] == ["a", "b", "s"] and len(j["information"]["matrix"]) == 3
    assert j["reported"] == {k: j["params"][k] for k in "abs"}          # every interval closes: estimates


def test_an_effect_parameter_gets_its_profile_interval_for_the_diagnosis_report():
    """A grip spring in the truth, fitted with the effect: the diagnosis helper profiles k_grip only, and the
    95 % interval holds the truth; the report entry carries it."""
    from panto_mj.discover.diagnose import _effect_intervals
    from panto_mj.model.effects import GripCompliance
    spec = ModelSpec(paper_specimen(), effects=[GripCompliance()])
    truth = {**TRUTH, "k_grip": 2.0}
    rec = synthetic_recording(spec, truth, np.linspace(0, 12, 25), seed=8)
    res = fit([rec], ModelSpec(paper_specimen(), effects=[GripCompliance()]), start=truth)
    iv = _effect_intervals([rec], res, 1)
    assert set(iv) == {"k_grip"}
    lo, hi = iv["k_grip"]["95"]
    assert lo < truth["k_grip"] < hi and lo < iv["k_grip"]["68"][0] < res.params["k_grip"]


@pytest.mark.slow
def test_joint_fit_of_two_tests_is_profiled_across_both_recordings():
    """Bias extension and shear of the specimen, force only, fitted together: each parameter's profile runs over
    both recordings; near-quadratic there, so the 68 % interval is close to ±1 linearised SE and the truth lies
    in the 95 % one."""
    from panto_mj.model.loading import LoadCase
    u = np.linspace(0, 12, 21)
    recs = [synthetic_recording(ModelSpec(paper_specimen(), test=t), TRUTH, u, nodes="none", sigma_R=0.001,
                                seed=40 + i) for i, t in enumerate((LoadCase(), LoadCase("shear")))]
    res = fit(recs)
    prof = profile_intervals(recs, res, jobs=2)
    for k, v in TRUTH.items():
        p = prof.profiles[k]
        lo, hi = p.interval["95"]
        assert lo < v < hi, (k, lo, v, hi)
        l68, h68 = np.log(p.interval["68"])
        se = res.stderr[k] / res.params[k]
        assert 0.7 < (h68 - l68) / (2 * se) < 1.3, (k, (h68 - l68) / (2 * se))
