"""Tests of panto_mj.io.recording: round trips, path forms, phases, every malformed case."""
import json

import numpy as np
import pytest

from panto_mj.model.lattice import Lattice
from panto_mj.io.recording import (FORMAT, RecordingError, make_recording, read_recording,
                                write_recording)

SPEC = {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4}
META = {"format": FORMAT, "specimen": SPEC, "description": "paper specimen",
        "sigma": {"R_N": 0.002, "xy_mm": 0.05}}
CSV = ("# machine: zwick\n"
       "R_N,frame,u_mm,y6_mm,x6_mm,t_s,Ea_Nmm\n"
       "0,1,0,0,39,0,0\n"
       "# camera lost node 6\n"
       "0.5,2,0.1,,nan,0.1,0.01\n"
       ",3,0.2,-0.01,39.1,0.2,\n")


def put(tmp_path, meta=META, csv=CSV, name="rec"):
    """Write NAME.json / NAME.csv (None = leave the file out); return the stem."""
    stem = tmp_path / name
    if meta is not None:
        (tmp_path / f"{name}.json").write_text(meta if isinstance(meta, str) else json.dumps(meta))
    if csv is not None:
        (tmp_path / f"{name}.csv").write_text(csv)
    return stem


def same(a, b):
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)


def test_read_fields(tmp_path):
    rec = read_recording(put(tmp_path))
    assert rec.lattice.n_main == 11 and rec.specimen == SPEC
    assert rec.sigma == {"R_N": 0.002, "xy_mm": 0.05} and rec.description == "paper specimen"
    assert rec.n_samples == 3 and rec.has_positions and rec.tracked_nodes == [6]
    assert same(rec.u_mm, np.array([0, 0.1, 0.2])) and same(rec.R_N, np.array([0, 0.5, np.nan]))
    assert same(rec.t_s, np.array([0, 0.1, 0.2]))
    assert rec.xy.shape == (3, 11, 2) and rec.xy[2, 5, 0] == 39.1 and rec.xy[2, 5, 1] == -0.01
    assert np.isnan(rec.xy[:, :5]).all() and np.isnan(rec.xy[1, 5]).all()
    assert set(rec.extra_columns) == {"frame", "Ea_Nmm"}
    assert same(rec.extra_columns["Ea_Nmm"], np.array([0, 0.01, np.nan]))
    mask = rec.positions_mask()
    assert mask.shape == (3, 11) and mask[:, 5].tolist() == [True, False, True] and mask.sum() == 2
    assert rec.comments == ["# machine: zwick", "# camera lost node 6"]


def test_round_trip_lossless(tmp_path):
    meta = dict(META, lab={"operator": "A", "temps_C": [21.5, None]}, version=3)
    rec = read_recording(put(tmp_path, meta=meta))
    assert rec.meta_extra == {"lab": {"operator": "A", "temps_C": [21.5, None]}, "version": 3}
    write_recording(rec, tmp_path / "copy")
    back = read_recording(tmp_path / "copy")
    assert back.meta_extra == rec.meta_extra and back.sigma == rec.sigma
    assert back.specimen == rec.specimen and back.description == rec.description
    for a in ("t_s", "u_mm", "R_N", "xy"):
        assert same(getattr(back, a), getattr(rec, a)), a
    assert back.extra_columns.keys() == rec.extra_columns.keys()
    assert all(same(back.extra_columns[k], v) for k, v in rec.extra_columns.items())
    assert back.comments == rec.comments
    header = (tmp_path / "copy.csv").read_text().splitlines()[2]
    assert header == "R_N,frame,u_mm,y6_mm,x6_mm,t_s,Ea_Nmm"  # original column order
    write_recording(back, tmp_path / "copy2")  # rewriting is a fixed point
    for ext in (".csv", ".json"):
        assert (tmp_path / f"copy{ext}").read_text() == (tmp_path / f"copy2{ext}").read_text()


def test_make_write_read_exact(tmp_path):
    lat = Lattice(4, 2, 10.0, 2)
    rng = np.random.default_rng(0)
    n = 7
    u = np.cumsum(rng.random(n)) / 3.0
    R = rng.normal(size=n) * 1e-7
    R[3] = np.nan
    xy = np.full((n, lat.n_main, 2), np.nan)
    xy[:, 2] = rng.random((n, 2)) * 40
    xy[4, 2, 1] = np.nan
    rec = make_recording(lat, u, R, xy=xy, t_s=np.arange(n) * 0.1, sigma={"R_N": 1e-3},
                         description="synthetic", extra_columns={"Es_Nmm": rng.random(n)})
    assert rec.tracked_nodes == [3] and rec.path is None
    write_recording(rec, tmp_path / "syn.csv")
    back = read_recording(tmp_path / "syn")
    for a in ("t_s", "u_mm", "R_N", "xy"):
        assert same(getattr(back, a), getattr(rec, a)), a  # bit-exact
    assert same(back.extra_columns["Es_Nmm"], rec.extra_columns["Es_Nmm"])
    assert back.sigma == {"R_N": 1e-3} and back.lattice.n_main == lat.n_main


def test_no_time_no_positions(tmp_path):
    rec = read_recording(put(tmp_path, csv="u_mm,R_N\n0,0\n1,2\n"))
    assert rec.t_s is None and rec.xy is None and not rec.has_positions
    assert rec.tracked_nodes == [] and rec.extra_columns == {}
    assert not rec.positions_mask().any() and rec.positions_mask().shape == (2, 11)
    meta = dict(META)
    del meta["sigma"], meta["description"]
    rec = read_recording(put(tmp_path, meta=meta, csv="u_mm,R_N\n0,0\n", name="bare"))
    assert rec.sigma == {} and rec.description == ""


@pytest.mark.parametrize("form", ["rec", "rec.csv", "rec.json"])
def test_path_forms(tmp_path, form):
    put(tmp_path)
    for p in (tmp_path / form, str(tmp_path / form)):
        rec = read_recording(p)
        assert rec.path == tmp_path / "rec" and rec.n_samples == 3


def test_stem_with_dot(tmp_path):
    put(tmp_path, name="run.v2")
    assert read_recording(tmp_path / "run.v2").n_samples == 3
    assert read_recording(tmp_path / "run.v2.csv").path == tmp_path / "run.v2"


def test_phases_load_hold_unload():
    u = np.array([0, 1, 2, 3, 3, 3 + 1e-9, 3, 2, 1, 1, 2])
    rec = make_recording(Lattice(), u, np.zeros_like(u))
    assert rec.phases().tolist() == (["loading"] * 4 + ["hold"] * 3 + ["unloading"] * 2
                                     + ["hold", "loading"])
    hold_first = make_recording(Lattice(), [1, 1, 2], [0, 0, 0]).phases()
    assert hold_first.tolist() == ["hold", "hold", "loading"]
    assert make_recording(Lattice(), [0.5], [0]).phases().tolist() == ["hold"]


BAD_META = [  # (json text or dict, substrings expected besides the file name)
    ('{"format": "panto-recording/1",\n "specimen": {"nx": 6,,}}', ["line 2", "not valid JSON"]),
    ('[1, 2]', ["JSON object"]),
    ({"specimen": SPEC}, ["key 'format'", "missing", FORMAT]),
    ({"format": "panto-recording/2", "specimen": SPEC}, ["key 'format'", FORMAT]),
    ({"format": FORMAT}, ["key 'specimen'", "missing"]),
    ({"format": FORMAT, "specimen": [6, 1]}, ["key 'specimen'"]),
    ({"format": FORMAT, "specimen": dict(SPEC, angle_deg=45)},
     ["key 'specimen'", "angle_deg", "nx, ny, pitch_mm, subdivisions"]),
    ({"format": FORMAT, "specimen": {"nx": 6, "ny": 1, "pitch_mm": 13}},
     ["key 'specimen'", "subdivisions"]),
    ({"format": FORMAT, "specimen": dict(SPEC, nx=5)}, ["key 'specimen'", "nx = 5", "even"]),
    ({"format": FORMAT, "specimen": dict(SPEC, pitch_mm=-1)}, ["key 'specimen'", "pitch_mm"]),
    ({"format": FORMAT, "specimen": dict(SPEC, pitch_mm="13")}, ["key 'specimen.pitch_mm'"]),
    (dict(META, description=3), ["key 'description'", "string"]),
    (dict(META, sigma=0.1), ["key 'sigma'"]),
    (dict(META, sigma={"R_N": -0.1}), ["key 'sigma.R_N'", "positive"]),
    (dict(META, sigma={"R_N": 0}), ["key 'sigma.R_N'", "positive"]),
    (dict(META, sigma={"xy_mm": "0.05"}), ["key 'sigma.xy_mm'", "positive number"]),
    (dict(META, sigma={"u_mm": 0.01}), ["key 'sigma.u_mm'", "R_N", "xy_mm"]),
]


@pytest.mark.parametrize("meta,expect", BAD_META)
def test_bad_json(tmp_path, meta, expect):
    with pytest.raises(RecordingError) as e:
        read_recording(put(tmp_path, meta=meta))
    msg = str(e.value)
    assert "rec.json" in msg and all(s in msg for s in expect), msg


BAD_CSV = [  # (csv text, substrings expected besides the file name)
    ("R_N,t_s\n0,0\n", ["line 1", "'u_mm'", "missing"]),
    ("# c\nu_mm,t_s\n0,0\n", ["line 2", "'R_N'", "missing"]),
    ("u_mm,R_N,R_N\n0,0,0\n", ["line 1", "'R_N'", "twice"]),
    ("u_mm,R_N,\n0,0,0\n", ["line 1", "empty name"]),
    ("u_mm,R_N\n0,0\n1,2,3\n", ["line 3", "3 cells", "expected 2"]),
    ("u_mm,R_N\n0,0\n# gap\n1\n", ["line 4", "1 cells"]),
    ("u_mm,R_N\n0,0\n1,abc\n", ["line 3", "'R_N'", "'abc'", "number"]),
    ("t_s,u_mm,R_N\n0,0,0\n1,1,1\n1,2,2\n", ["line 4", "t_s", "strictly increasing", "line 3"]),
    ("t_s,u_mm,R_N\n0,0,0\n2,1,1\n1,2,2\n", ["line 4", "strictly increasing"]),
    ("t_s,u_mm,R_N\n0,0,0\n,1,1\n", ["line 3", "t_s"]),
    ("u_mm,R_N,x12_mm,y12_mm\n0,0,1,1\n", ["line 1", "x12_mm", "1..11"]),
    ("u_mm,R_N,x0_mm,y0_mm\n0,0,1,1\n", ["line 1", "x0_mm", "1..11"]),
    ("u_mm,R_N,x3_mm\n0,0,1\n", ["line 1", "'x3_mm'", "'y3_mm'"]),
    ("u_mm,R_N,y3_mm,x4_mm,y4_mm\n0,0,1,1,1\n", ["line 1", "'y3_mm'", "'x3_mm'"]),
    ("u_mm,R_N,x3_mm,x03_mm,y3_mm\n0,0,1,1,1\n", ["line 1", "x03_mm", "node 3"]),
    ("# only a comment\nu_mm,R_N\n", ["no data rows", "line 2"]),
    ("", ["no header"]),
    ("u_mm,R_N\n0,0\nnan,1\n", ["line 3", "u_mm", "control"]),
    ("# a\n# b\nR_N,u_mm\n0,0\n1,\n", ["line 5", "u_mm", "control"]),
]


@pytest.mark.parametrize("csv,expect", BAD_CSV)
def test_bad_csv(tmp_path, csv, expect):
    with pytest.raises(RecordingError) as e:
        read_recording(put(tmp_path, csv=csv))
    msg = str(e.value)
    assert "rec.csv" in msg and all(s in msg for s in expect), msg


@pytest.mark.parametrize("missing", ["json", "csv"])
def test_missing_file(tmp_path, missing):
    stem = put(tmp_path, **{"meta" if missing == "json" else "csv": None})
    with pytest.raises(RecordingError, match=rf"rec\.{missing}.*not found"):
        read_recording(stem)


def test_recording_error_is_value_error():
    assert issubclass(RecordingError, ValueError)


@pytest.mark.parametrize("kwargs,expect", [
    (dict(R_N=[0, 1]), "R_N"),
    (dict(u_mm=[0, np.nan, 2]), "u_mm"),
    (dict(t_s=[0, 0, 1]), "t_s"),
    (dict(xy=np.zeros((3, 10, 2))), "xy"),
    (dict(sigma={"R_N": -1}), "sigma.R_N"),
    (dict(extra_columns={"u_mm": [0, 1, 2]}), "u_mm"),
    (dict(extra_columns={"x2_mm": [0, 1, 2]}), "x2_mm"),
    (dict(extra_columns={"E": [0, 1]}), "'E'"),
    (dict(R_N=["a", "b", "c"]), "R_N"),
])
def test_make_recording_checks(kwargs, expect):
    args = dict(u_mm=[0, 1, 2], R_N=[0, 1, 2]) | kwargs
    with pytest.raises(RecordingError, match=expect):
        make_recording(Lattice(), **args)
    with pytest.raises(RecordingError, match="Lattice"):
        make_recording(SPEC, [0], [0])


def test_make_recording_untracked_nodes_dropped():
    xy = np.full((2, 11, 2), np.nan)
    rec = make_recording(Lattice(), [0, 1], [0, 1], xy=xy)
    assert rec.xy is None and not rec.has_positions
