"""`panto-mj reference` with rupture options: the curve, the events beside it, the sawtooth plot, errors."""
from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from panto_mj.cli.main import main

RUPTURE = ["--u-max", "40", "--points", "40", "--pivot-rupture", "angle", "--pivot-threshold", "0.55",
           "--fiber-rupture", "strain", "--fiber-threshold", "0.12", "--distribution", "weibull",
           "--weibull-modulus", "6", "--seed", "1"]


def test_reference_with_rupture_writes_curve_events_and_plot(tmp_path, capsys):
    out = tmp_path / "curve.csv"
    assert main(["reference", *RUPTURE, "--out", str(out), "--plot", str(tmp_path / "saw.png")]) == 0
    text = capsys.readouterr().out
    assert "event" in text and "separated" in text
    rows = list(csv.DictReader(out.read_text().splitlines()))
    ev = json.loads((tmp_path / "curve.events.json").read_text())
    assert ev["events"] and ev["specimen"]["nx"] == 6
    lines = list(csv.DictReader((tmp_path / "curve.events.csv").read_text().splitlines()))
    assert len(lines) == sum(len(e["elements"]) for e in ev["events"])
    # the curve holds the drop: two rows at each event's u, R before then after
    u = np.array([float(r["u_mm"]) for r in rows])
    R = np.array([float(r["R_N"]) for r in rows])
    for e in ev["events"]:
        k = int(np.flatnonzero(np.isclose(u, e["u_mm"], rtol=0, atol=1e-6))[0])
        assert R[k] == pytest.approx(e["R_before_N"]) and R[k + 1] == pytest.approx(e["R_after_N"])
    assert (tmp_path / "saw.png").stat().st_size > 10_000
    assert (tmp_path / "saw.broken.png").stat().st_size > 10_000     # the sheet after the last event


@pytest.mark.parametrize("args, words", [
    (["--pivot-rupture", "angle"], "needs --pivot-threshold"),
    (["--fiber-threshold", "0.1"], "needs --fiber-rupture"),
    (["--pivot-rupture", "angle", "--pivot-threshold", "-1"], "scale > 0"),
    (["--distribution", "weibull"], "needs --pivot-rupture or --fiber-rupture"),
    (["--pivot-rupture", "angle", "--pivot-threshold", "0.3", "--event-tol", "0"], "tol_mm"),
    (["--fiber-rupture", "force", "--fiber-threshold", "1", "--distribution", "weibull",
      "--weibull-modulus", "-2"], "modulus"),
])
def test_bad_rupture_options_exit_2_with_one_line(tmp_path, capsys, args, words):
    assert main(["reference", *args, "--out", str(tmp_path / "c.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and len(err.splitlines()) == 1


def test_animation_goes_through_every_increment_and_event(tmp_path, capsys):
    gif = tmp_path / "a.gif"
    args = ["reference", "--nx", "2", "--subdivisions", "1", "--pitch", "10", "--a", "5", "--b", "0.5", "--s", "3",
            "--u-max", "10", "--points", "5", "--pivot-rupture", "angle", "--pivot-threshold", "0.3",
            "--out", str(tmp_path / "t.csv"), "--animate", str(gif)]
    assert main(args) == 0
    from PIL import Image
    n_rows = len((tmp_path / "t.csv").read_text().splitlines()) - 1
    with Image.open(gif) as im:
        assert im.n_frames == n_rows == 6 + 2                     # 5 increments + λ = 0, before and after the break
    assert main(["reference", "--out", str(tmp_path / "n.csv"), "--animate", str(gif)]) == 2
    assert "--animate shows a path through rupture" in capsys.readouterr().err


def test_per_element_thresholds_from_a_file(tmp_path, capsys):
    thr = tmp_path / "thr.json"
    thr.write_text(json.dumps({"pivots": [9, 9, 9, 0.25, 9, 9, 9]}))      # only the central pivot (node 6) is weak
    assert main(["reference", "--u-max", "30", "--points", "10", "--pivot-rupture", "angle", "--distribution",
                 "per_element", "--thresholds", str(thr), "--out", str(tmp_path / "c.csv")]) == 0
    ev = json.loads((tmp_path / "c.events.json").read_text())["events"]
    assert [e["node"] for x in ev for e in x["elements"]] == [6]
    thr.write_text(json.dumps({"pivots": [1.0, 2.0]}))
    assert main(["reference", "--pivot-rupture", "angle", "--distribution", "per_element", "--thresholds", str(thr),
                 "--out", str(tmp_path / "c.csv")]) == 2
    assert "7 pivots" in capsys.readouterr().err
