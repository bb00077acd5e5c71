"""panto-mj diagnose --each: one report per recording and a summary, the same on local processes and dask."""
import csv
import json
import shutil
from pathlib import Path

import pytest

from panto_mj.cli import main

DATA = Path(__file__).resolve().parents[1] / "data"
RECS = [str(DATA / "paper_like.csv"), str(DATA / "paper_like_force_only.csv")]


def test_each_refuses_a_json_out_and_colliding_names(tmp_path, capsys):
    assert main(["diagnose", "--each", *RECS, "--out", str(tmp_path / "r.json")]) == 2
    assert "is a folder" in capsys.readouterr().err
    (tmp_path / "b").mkdir()
    shutil.copy(RECS[0], tmp_path / "b" / "paper_like.csv")
    shutil.copy(RECS[0].replace(".csv", ".json"), tmp_path / "b" / "paper_like.json")
    assert main(["diagnose", "--each", RECS[0], str(tmp_path / "b" / "paper_like.csv"),
                 "--out", str(tmp_path / "o")]) == 2
    assert "would collide" in capsys.readouterr().err


def _untimed(x):
    """A report without its wall-clock fields (keys ending in 'seconds'), which differ between runs."""
    if isinstance(x, dict):
        return {k: _untimed(v) for k, v in x.items() if not k.endswith("seconds")}
    if isinstance(x, list):
        return [_untimed(v) for v in x]
    return x


@pytest.mark.slow
def test_each_on_dask_equals_local_and_finds_no_missing_physics(tmp_path):
    distributed = pytest.importorskip("distributed")
    assert main(["diagnose", "--each", *RECS, "--out", str(tmp_path / "loc"), "--jobs", "2", "--quiet"]) == 0
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as c:
        assert main(["diagnose", "--each", *RECS, "--out", str(tmp_path / "dsk"), "--quiet",
                     "--scheduler", c.scheduler_address]) == 0
    for name in ("paper_like.json", "paper_like_force_only.json"):      # the same, timings aside
        assert _untimed(json.loads((tmp_path / "loc" / name).read_text())) == \
            _untimed(json.loads((tmp_path / "dsk" / name).read_text()))
    rows = {d: list(csv.DictReader(open(tmp_path / d / "summary.csv"))) for d in ("loc", "dsk")}
    strip = lambda rs: [{k: v for k, v in r.items() if k not in ("seconds", "report")} for r in rs]
    assert strip(rows["loc"]) == strip(rows["dsk"])
    # the recordings were made with the base model (data/README.md): no missing physics
    assert [r["verdict"] for r in rows["loc"]] == ["none", "none"]
    assert all(0.8 < float(r["base_chi2_dof"]) < 1.2 for r in rows["loc"])
