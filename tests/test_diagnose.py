"""Discrepancy discovery: verdicts on synthetic and concealed recordings, report shape, robustness."""
import json
from pathlib import Path

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.discover.diagnose import FORMAT, diagnose, estimate_sigma
from panto_mj.model.effects import GripCompliance, LocalDefect
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.io.recording import read_recording, write_recording
from panto_mj.identify.synthetic import synthetic_recording

ROOT = Path(__file__).resolve().parents[1]
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
KEY = json.loads((ROOT / "tests" / "concealed_key.json").read_text())


def _cycle():
    up = np.linspace(0, 12, 70)
    return np.concatenate([up, np.full(15, 12.0), up[::-1][1:]])


def _rec(effects=(), theta=None, seed=1, u=None, **kw):
    u = _cycle() if u is None else u
    return synthetic_recording(ModelSpec(paper_specimen(), effects=list(effects)), {**BASE, **(theta or {})}, u,
                               t_s=np.arange(len(u)) * 1.0, seed=seed, **kw)


def test_noise_is_estimated_from_the_data_when_not_given():
    rec = _rec(seed=4)
    rec.sigma = {}
    s = estimate_sigma(rec)
    np.testing.assert_allclose(s["R_N"], 0.002, rtol=0.2)
    np.testing.assert_allclose(s["xy_mm"], 0.05, rtol=0.1)


def test_base_model_data_give_none_and_the_report_has_the_stated_shape():
    d = diagnose([_rec(seed=2)], jobs=1)
    r = d.report
    assert FORMAT == "panto-diagnosis/2"
    assert r["format"] == FORMAT and r["verdict"] == "none" and r["effect"] is None and r["effects"] == []
    assert set(r) >= {"format", "verdict", "effects", "effect", "alternatives", "base_fit", "improved_fit",
                      "candidates", "located", "located_after", "explanation"}
    assert r["noise"]["estimated"] == [] and "as given in the recording" in r["explanation"]
    assert set(r["base_fit"]) >= {"a", "b", "s", "chi2_dof", "rms"} and set(r["base_fit"]["rms"]) == {"R_N", "xy_mm"}
    assert set(r["located"]) == {"nodes", "phases", "u_ranges_mm"}
    assert "fits the recording to its noise level" in r["explanation"]
    json.dumps(r)                                            # serialisable as it is


@pytest.mark.slow
def test_grip_compliance_is_found_and_refitted_to_noise():
    d = diagnose([_rec([GripCompliance()], {"k_grip": 1.0}, seed=5)])
    r = d.report
    assert r["verdict"] == "explained" and [e["name"] for e in r["effects"]] == ["grip_compliance"]
    assert abs(r["improved_fit"]["chi2_dof"] - 1) < 0.2
    e = r["effects"][0]
    assert set(e) >= {"name", "label", "parameters", "stderr", "units", "where", "delta_bic", "chi2_dof_before",
                      "chi2_dof_after"} and e["chi2_dof_after"]["xy_mm"] < e["chi2_dof_before"]["xy_mm"]
    assert r["effect"] == e                                  # the alias of panto-diagnosis/1 readers
    k, se = r["effect"]["parameters"]["k_grip"], r["effect"]["stderr"]["k_grip"]
    assert abs(k - 1.0) < 3 * se + 0.02
    lo, hi = e["intervals"]["k_grip"]["95"]                  # its profile-likelihood interval (issue 23)
    assert lo < k < hi and lo < 1.0 + 0.02 and hi > 1.0 - 0.02
    assert r["base_fit"]["chi2_dof"] > 1.5 and r["candidates"][0]["name"] == "grip_compliance"


@pytest.mark.slow
def test_a_weak_pivot_is_named_by_its_node():
    d = diagnose([_rec([LocalDefect(pivot=4)], {"defect_factor": 0.15}, seed=6)])
    r = d.report
    assert r["verdict"] == "explained" and [e["name"] for e in r["effects"]] == ["local_defect"]
    assert r["effect"]["where"]["nodes"] == [4]
    f, se = r["effect"]["parameters"]["defect_factor"], r["effect"]["stderr"]["defect_factor"]
    assert abs(f - 0.15) < 3 * se + 0.01
    assert 4 in r["located"]["nodes"]


@pytest.mark.slow
def test_a_weak_central_pivot_is_absorbed_by_a_uniform_softer_shear():
    """Identifiability limit: the same defect at the central pivot (node 6) is matched to noise by the
    base model with a lower s (the deformation stays symmetric), so the honest verdict is none."""
    d = diagnose([_rec([LocalDefect(pivot=6)], {"defect_factor": 0.15}, seed=6)])
    r = d.report
    assert r["verdict"] == "none" and abs(r["base_fit"]["chi2_dof"] - 1) < 0.1
    assert r["base_fit"]["s"] < 0.8 * BASE["s"]


@pytest.mark.slow
def test_physics_outside_the_library_is_unexplained_not_forced():
    """A load-cell artefact (a periodic force error) is no effect of the library: never 'explained'; if an
    effect is decisive at all the verdict is 'partial' and most of the force misfit remains."""
    rec = _rec(seed=7)
    rec.R_N = rec.R_N + 0.012 * np.sin(2 * np.pi * rec.u_mm / 3.0)
    d = diagnose([rec])
    r = d.report
    assert r["verdict"] in ("unexplained", "partial")
    if r["verdict"] == "partial":
        assert r["removed_fraction"]["R_N"] < 0.5 and "partial" in r["explanation"]
    else:
        assert "left unexplained" in r["explanation"]
    # (candidates skipped without a fit, e.g. rupture on a recording without a force drop, have no label)
    assert len([c for c in r["candidates"] if c.get("label") and c["label"] in r["explanation"]]) <= 3


def test_robustness_few_samples_is_refused_clearly(tmp_path, capsys):
    rec = _rec(u=np.linspace(0, 12, 6))
    write_recording(rec, tmp_path / "few")
    assert main(["diagnose", str(tmp_path / "few.csv"), "--out", str(tmp_path / "r.json"), "--quiet"]) == 2
    assert "fewer than 10 force samples" in capsys.readouterr().err


def test_robustness_no_time_no_positions_nans_up_and_down(tmp_path):
    u = _cycle()
    rec = _rec(u=u, nodes="none", seed=8)
    rec.t_s = None
    rec.R_N[::17] = np.nan
    write_recording(rec, tmp_path / "r")
    assert main(["diagnose", str(tmp_path / "r.csv"), "--out", str(tmp_path / "rep.json"), "--quiet",
                 "--plots", str(tmp_path / "plots"), "--jobs", "1"]) == 0
    rep = json.loads((tmp_path / "rep.json").read_text())
    assert rep["verdict"] == "none"
    assert (tmp_path / "plots" / "fits.png").stat().st_size > 10_000


def test_robustness_a_larger_lattice_runs():
    lat = Lattice(12, 2, 13.0, 4)
    u = np.linspace(0, 12, 60)
    rec = synthetic_recording(ModelSpec(lat), BASE, u, seed=3)
    d = diagnose([rec], jobs=1)
    assert d.report["verdict"] == "none" and abs(d.report["base_fit"]["chi2_dof"] - 1) < 0.2


def test_concealed_files_reveal_nothing():
    for p in (ROOT / "data" / "concealed").glob("rec_*.json"):
        meta = json.loads(p.read_text())
        assert set(meta) <= {"format", "specimen", "description", "sigma"}
        assert meta["description"] == "bias-extension test"
    assert len(KEY) >= 2 * 8 + 2 and sum(v["verdict"] == "none" for v in KEY.values()) >= 2
    counts = {}
    for v in KEY.values():
        counts[v["verdict"]] = counts.get(v["verdict"], 0) + 1
    assert all(c >= 2 for c in counts.values())
    assert len({k for k in counts if "rupture" not in k}) == 10          # nine effects, none, compound
    assert {"pivot_rupture", "fiber_rupture"} <= set(counts)               # and the rupture recordings
    pairs = {frozenset(v["effects"]) for v in KEY.values() if len(v.get("effects", [])) == 2}
    assert len(pairs) >= 8
    sparse = [v for v in KEY.values() if v.get("sparse")]
    assert len(sparse) >= 3


def test_alternatives_carry_the_test_that_separates_them_and_the_text_names_at_most_three():
    from types import SimpleNamespace
    from panto_mj.discover.report import alternatives, explain, separating_test
    from panto_mj.model.effects import PivotFriction, PivotPlasticity, PivotViscosity
    rec = _rec(seed=3)
    single = lambda e, d: {"effects": [e], "evidence": {"D": d}}
    fr, pl, vi = PivotFriction(), PivotPlasticity(), PivotViscosity()
    sel = {"effects": [fr], "singles": [single(fr, -100.0), single(pl, -97.0), single(vi, -60.0)]}
    alts = alternatives(sel, [rec])
    assert [a["name"] for a in alts] == ["pivot_plasticity"] and alts[0]["instead_of"] == "pivot_friction"
    assert abs(alts[0]["delta_bic"] - 3.0) < 1e-12 and "unloading" in alts[0]["separating_test"]
    assert "node positions" in separating_test("local_defect", "grip_compliance", [rec])
    base = SimpleNamespace(params=BASE)
    cands = [{"label": f"cand{i}", "delta_bic": -5.0 + i} for i in range(30)]
    rep = {"verdict": "unexplained", "candidates": cands, "located": {"nodes": [], "phases": [], "u_ranges_mm": []},
           "base_fit": {}}
    loc = {"channels": {"R_N": {"chi2_dof": 3.0}}}
    text = explain(rep, base, loc, "Noise σ as given.")
    assert sum(f"cand{i} " in text for i in range(30)) == 3 and "27 others" in text
