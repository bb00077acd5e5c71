"""Command line: Eq. 16 values, the reference CSV, the main job, clear errors."""
import csv
import json

import numpy as np
import pytest

from panto_mj.cli import main


@pytest.mark.parametrize("young,expected", [(1700, (369.9, 23.12, 4.888)), (85.53, (18.61, 1.163, 0.2459))])
def test_stiffness_json(young, expected, capsys):
    assert main(["stiffness", "--young", str(young), "--poisson", "0.4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose([out["a_N_per_mm"], out["b_Nmm"], out["s_Nmm"]], expected, rtol=3e-4)


def test_reference_csv_has_the_stated_columns(tmp_path):
    path = tmp_path / "c.csv"
    assert main(["reference", "--points", "8", "--method", "newton", "--out", str(path)]) == 0
    rows = list(csv.DictReader(open(path)))
    assert list(rows[0]) == ["lam", "u_mm", "R_N", "Ea_Nmm", "Eb_Nmm", "Es_Nmm"]
    lam = np.array([float(r["lam"]) for r in rows])
    np.testing.assert_allclose(lam, np.linspace(0, 1, 9))
    np.testing.assert_allclose(float(rows[-1]["R_N"]), 0.407395, rtol=2e-6)


@pytest.mark.parametrize("argv,word", [
    (["reference", "--nx", "5", "--out", "x.csv"], "nx"),
    (["reference", "--ny", "0", "--out", "x.csv"], "ny"),
    (["reference", "--pitch", "-2", "--out", "x.csv"], "pitch"),
    (["reference", "--a", "-1", "--out", "x.csv"], "stiffness a"),
    (["reference", "--points", "0", "--out", "x.csv"], "points"),
    (["stiffness", "--poisson", "0.6"], "Poisson"),
])
def test_bad_input_exits_2_with_a_message(argv, word, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err


def test_paper_main_job(tmp_path, capsys):
    out = tmp_path / "paper"
    assert main(["paper", "--out", str(out), "--points", "20", "--skip", "render,diagnose"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    best = summary["reference"]["best_fit"]
    np.testing.assert_allclose(best["R_lam1_N"], 0.407395, rtol=2e-6)
    np.testing.assert_allclose([best["Ea_lam1_Nmm"], best["Eb_lam1_Nmm"], best["Es_lam1_Nmm"]],
                               [0.173482, 0.695993, 1.10862], rtol=5e-6)
    for name in ("curve_best_fit.csv", "curve_eq16_Y1700.csv", "best_fit.png"):
        assert (out / name).stat().st_size > 0
    for k, iv in summary["fit"]["intervals"].items():           # profile intervals around the estimate
        assert iv["95"][0] < summary["fit"]["params"][k] < iv["95"][1]
