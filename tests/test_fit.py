"""Identification: recover known parameters from noisy synthetic recordings, honest uncertainties."""
import json

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.identify.fit import fit
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.io.recording import read_recording, write_recording
from panto_mj.identify.synthetic import synthetic_recording

TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}


def _rec(seed, theta=TRUTH, nodes="pivots", u=None, sigma_R=0.002):
    u = np.linspace(0, 12, 200) if u is None else u
    return synthetic_recording(ModelSpec(paper_specimen()), theta, u, nodes=nodes, seed=seed, sigma_R=sigma_R)


@pytest.mark.parametrize("theta", [TRUTH, {"a": 20.0, "b": 1.2, "s": 3.5}])
def test_recovers_parameters_within_3_stderr_and_5_percent(theta):
    res = fit([_rec(11, theta)])
    assert res.status.value == "converged"
    for k, v in theta.items():
        assert abs(res.params[k] - v) <= 3 * res.stderr[k], (k, res.params[k], res.stderr[k])
        assert abs(res.params[k] - v) <= 0.05 * v
    assert 0.8 < res.chi2_dof < 1.2


def test_force_only_fits_report_the_larger_uncertainty_they_really_have():
    full = fit([_rec(5)])
    force = fit([_rec(5, nodes="none")])
    for k in TRUTH:
        assert force.stderr[k] > 3 * full.stderr[k]
        assert abs(force.params[k] - TRUTH[k]) <= 3 * force.stderr[k]
    # the force-only problem is nearly degenerate: the three parameters are almost collinear
    assert np.max(np.abs(force.corr - np.eye(3))) > 0.98


def test_unknown_sigma_is_estimated_and_said():
    rec = _rec(7)
    rec.sigma = {}
    res = fit([rec])
    assert res.sigma_estimated and res.chi2_dof is None
    np.testing.assert_allclose(res.sigma["R_N"], 0.002, rtol=0.15)
    np.testing.assert_allclose(res.sigma["xy_mm"], 0.05, rtol=0.1)
    for k, v in TRUTH.items():
        assert abs(res.params[k] - v) <= 3 * res.stderr[k]


def test_with_one_channel_an_estimated_sigma_changes_only_the_uncertainty_scale():
    """Force only: σ scales the whole objective, so the estimate fits the same a, b, s as a given σ
    (the fit stops after one round), and σ² is the mean square residual."""
    given = _rec(9, nodes="none")
    unknown = _rec(9, nodes="none")
    unknown.sigma = {}
    a, b = fit([given]), fit([unknown])
    assert b.sigma_estimated and not a.sigma_estimated
    for k in TRUTH:
        np.testing.assert_allclose(b.params[k], a.params[k], rtol=1e-4)
    np.testing.assert_allclose(b.sigma["R_N"], 0.002, rtol=0.15)
    scale = b.sigma["R_N"] / 0.002                       # stderr ∝ σ at one minimiser
    for k in TRUTH:
        np.testing.assert_allclose(b.stderr[k], a.stderr[k] * scale, rtol=0.02)


def test_loading_unloading_and_holds_are_fitted_path_independently():
    up = np.linspace(0, 12, 81)
    u = np.concatenate([up, np.full(20, 12.0), up[::-1][1:61], up[20:60]])   # load, hold, unload, reload
    rec = _rec(3, u=u)
    res = fit([rec])
    pred = res.predictions[0]
    np.testing.assert_allclose(pred.R[101:161], pred.R[79:19:-1], rtol=1e-9)      # same u, same R
    np.testing.assert_allclose(pred.R[161:], pred.R[20:60], rtol=1e-9)
    np.testing.assert_allclose(pred.xy[81:101], pred.xy[[80] * 20], atol=1e-12)   # nothing moves in a hold
    for k, v in TRUTH.items():
        assert abs(res.params[k] - v) <= 3 * res.stderr[k]
    assert "path-independent" in res.to_json()["note"]


def test_two_recordings_of_one_specimen_fit_together():
    res = fit([_rec(21), _rec(22, nodes="none")])
    one = fit([_rec(21)])
    for k in TRUTH:
        assert res.stderr[k] < one.stderr[k] * 1.01


@pytest.mark.slow
def test_stderr_agrees_with_the_scatter_over_noise_seeds():
    est, se = [], []
    for seed in range(20):
        r = fit([_rec(100 + seed)])
        est.append([r.params[k] for k in TRUTH])
        se.append([r.stderr[k] for k in TRUTH])
    scatter = np.std(est, axis=0, ddof=1)
    mean_se = np.mean(se, axis=0)
    # with 20 seeds the sample std is within ~±35 % of the truth at 2σ
    assert np.all(scatter / mean_se > 0.6) and np.all(scatter / mean_se < 1.5), scatter / mean_se
    assert np.all(np.abs(np.mean(est, axis=0) - list(TRUTH.values())) < 3 * mean_se / np.sqrt(20) + 0.01)


def test_fit_command_writes_json_and_plot(tmp_path):
    rec = _rec(9)
    write_recording(rec, tmp_path / "r")
    out, png = tmp_path / "fit.json", tmp_path / "fit.png"
    assert main(["fit", str(tmp_path / "r.csv"), "--out", str(out), "--plot", str(png), "--quiet"]) == 0
    j = json.loads(out.read_text())
    assert set(j["params"]) == {"a", "b", "s"} and set(j["stderr"]) == {"a", "b", "s"}
    assert len(j["correlation"]["matrix"]) == 3 and j["n_forward_solves"] > 0 and j["seconds"] > 0
    assert set(j["rms"]) == {"R_N", "xy_mm"} and 0.7 < j["chi2_dof"] < 1.3
    assert png.stat().st_size > 10_000


BAD = {
    "missing_R": ("u_mm\n0\n1\n", None, "R_N"),
    "t_not_increasing": ("t_s,u_mm,R_N\n0,0,0\n1,1,0.1\n1,2,0.2\n", None, "line 4"),
    "text_in_number": ("u_mm,R_N\n0,0\n1,abc\n", None, "abc"),
    "bad_node": ("u_mm,R_N,x99_mm,y99_mm\n0,0,0,0\n1,0.1,0,0\n", None, "99"),
    "unknown_specimen_key": ("u_mm,R_N\n0,0\n1,0.1\n", {"angle_deg": 45}, "angle_deg"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_malformed_recordings_exit_nonzero_with_a_message(case, tmp_path, capsys):
    csv, extra, word = BAD[case]
    spec = {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4, **(extra or {})}
    (tmp_path / "r.json").write_text(json.dumps({"format": "panto-recording/1", "specimen": spec}))
    (tmp_path / "r.csv").write_text(csv)
    rc = main(["fit", str(tmp_path / "r.csv"), "--out", str(tmp_path / "f.json"), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and word in err and "r.csv" in err or "r.json" in err
    assert "Traceback" not in err


def test_shipped_paper_like_recording_is_identified():
    rec = read_recording("data/paper_like") if __import__("os").path.exists("data/paper_like.csv") else None
    if rec is None:
        from pathlib import Path
        rec = read_recording(Path(__file__).resolve().parents[1] / "data" / "paper_like")
    res = fit([rec])
    for k, v in TRUTH.items():
        assert abs(res.params[k] - v) <= 3 * res.stderr[k] and abs(res.params[k] - v) <= 0.05 * v
