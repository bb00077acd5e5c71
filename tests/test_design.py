"""Experiment design: predicted standard errors of candidate experiments, checked against fits."""
import json
from pathlib import Path

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.identify.design import Candidate, candidates, plan, validate
from panto_mj.identify.fit import fit
from panto_mj.io.recording import read_recording
from panto_mj.model.lattice import Lattice
from panto_mj.model.loading import BIAS, LoadCase

DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="module")
def force_only():
    rec = read_recording(DATA / "paper_like_force_only")
    return rec, fit([rec])


def test_repeating_the_recorded_test_divides_the_standard_errors_by_root_two(force_only):
    """A candidate identical to the recording (same samples, same σ) doubles the information."""
    rec, res = force_only
    du = float(rec.u_mm[1] - rec.u_mm[0])
    same = Candidate(tuple(sorted(rec.lattice.spec().items())), BIAS, 12.0, False, rec.sigma["R_N"], 0.05, du)
    np.testing.assert_allclose(same.u_mm(), rec.u_mm, atol=1e-5)
    pl = plan([same], result=res, jobs=1)
    for k in res.names:
        assert pl.ranked[0]["predicted_stderr"][k] == pytest.approx(res.stderr[k] / np.sqrt(2), rel=2e-3)
    assert pl.ranked[0]["gain"] == pytest.approx(np.sqrt(2), rel=2e-3)


def test_another_fiber_angle_is_solved_with_a_and_b_scaled_by_the_link_length(force_only):
    rec, res = force_only
    cs = candidates(rec.lattice, tests=("bias_extension",), sizes=[(6, 1)], angles=(60.0,), u_max=(6.0,),
                    positions=(False,), du_mm=1.0)
    pl = plan(cs, result=res, jobs=1)
    r = pl.ranked[0]
    ratio = rec.lattice.link_length_mm / Lattice(6, 1, 13.0, 4, fiber_angle_deg=60.0).link_length_mm
    assert r["params_scaled"]["a"] == pytest.approx(res.params["a"] * ratio)
    assert r["params_scaled"]["b"] == pytest.approx(res.params["b"] * ratio)
    assert r["params_scaled"]["s"] == pytest.approx(res.params["s"])
    assert r["specimen"]["fiber_angle_deg"] == 60.0


def test_predicted_standard_errors_agree_with_joint_fits_of_synthetic_recordings(force_only):
    """The three best candidates (small set), recorded synthetically and fitted with the shipped curve:
    obtained SE within 25 % of the predicted."""
    rec, res = force_only
    cs = candidates(rec.lattice, tests=("bias_extension", "shear", "point_load"), sizes=[(6, 1), (6, 2)],
                    angles=(90.0,), u_max=(6.0, 12.0), du_mm=0.6)
    pl = plan(cs, result=res, jobs=2, criterion="A")
    assert [r["rank"] for r in pl.ranked] == list(range(1, len(pl.ranked) + 1))
    scores = [r["score"] for r in pl.ranked]
    assert scores == sorted(scores)
    rows = validate([rec], res, pl, top=3)
    assert len(rows) == 3
    for row in rows:
        for k, q in row["ratio"].items():
            assert 0.75 < q < 1.25, (row["description"], k, q)


def test_plan_command_ranks_fifty_candidates_and_writes_plan_json(force_only, tmp_path, capsys):
    rec, res = force_only
    fj = res.to_json()
    fj["recordings"] = [str(rec.path)]
    (tmp_path / "fit.json").write_text(json.dumps(fj, default=float))
    out = tmp_path / "plan.json"
    assert main(["plan", str(tmp_path / "fit.json"), "--out", str(out), "--sizes", "6x1,6x2", "--angles",
                 "90,60", "--u", "6,12", "--du", "0.6", "--plot", str(tmp_path / "best.png"), "--jobs", "2"]) == 0
    j = json.loads(out.read_text())
    assert len(j["candidates"]) + len(j["skipped"]) >= 50 and j["criterion"] == "D"
    best = j["candidates"][0]
    assert set(best) >= {"description", "test", "predicted_stderr", "predicted_intervals", "gain"}
    assert best["test"]["kind"] in ("bias_extension", "shear", "point_load", "compression")
    for k, iv in best["predicted_intervals"].items():
        assert iv["95"][0] < iv["68"][0] < res.params[k] < iv["68"][1] < iv["95"][1]
    gains = [c["gain"] for c in j["candidates"]]
    assert gains[0] == max(gains) and gains[0] > 1
    assert "gain" in capsys.readouterr().out
    assert (tmp_path / "best.png").stat().st_size > 10_000


@pytest.mark.slow
def test_plan_on_the_specimen_with_positions_predicts_the_se_of_three_recommended_experiments():
    """The shipped recording with positions, the default candidate set: the three best of its link length,
    recorded synthetically and fitted jointly, give SE within 25 % of the prediction."""
    rec = read_recording(DATA / "paper_like")
    res = fit([rec])
    pl = plan(candidates(rec.lattice), result=res, jobs=2)
    assert len(pl.ranked) >= 50
    rows = validate([rec], res, pl, top=3)
    assert len(rows) == 3
    for row in rows:
        for k, q in row["ratio"].items():
            assert 0.75 < q < 1.25, (row["description"], k, q)
