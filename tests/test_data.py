"""The shipped recordings in data/: readable, reproducible, and consistent with their stated truth."""
import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from panto_mj.model import build_model
from panto_mj.io.recording import read_recording
from panto_mj.solve.reference import solve_path

DATA = Path(__file__).resolve().parents[1] / "data"
TRUTH = (6.5, 2.0, 2.2)  # a N/mm, b N·mm, s N·mm, as stated in data/README.md
SIGMA = {"R_N": 0.002, "xy_mm": 0.05}
EXPECTED = {
    "paper_like": ({"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4}, list(range(3, 10))),
    "paper_like_force_only": ({"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4}, []),
    "lattice_20x3": ({"nx": 20, "ny": 3, "pitch_mm": 13.0, "subdivisions": 4},
                     [7 * c + r for c in range(10) for r in (5, 6, 7)]),
}


def _load_make_data():
    spec = importlib.util.spec_from_file_location("make_data", DATA / "make_data.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def shipped():
    return {name: read_recording(DATA / name) for name in EXPECTED}


@pytest.fixture(scope="module")
def truth(shipped):
    """Noise-free paths through the reference solver (Riks, placed at the sampled u)."""
    out = {}
    for name, rec in shipped.items():
        res = solve_path(build_model(rec.lattice, TRUTH, u_max=12.0), lams=rec.u_mm / 12.0,
                         method="riks")
        assert res.ok, res.message
        out[name] = res
    return out


def test_every_shipped_recording_is_listed():
    assert sorted(p.stem for p in DATA.glob("*.json")) == sorted(EXPECTED)
    assert sorted(p.stem for p in DATA.glob("*.csv")) == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_reads_and_matches_specimen(shipped, name):
    rec = shipped[name]
    spec, nodes = EXPECTED[name]
    assert rec.specimen == spec and rec.lattice.spec() == spec
    assert rec.n_samples == 200 and rec.tracked_nodes == nodes
    assert rec.sigma == ({"R_N": SIGMA["R_N"]} if not nodes else SIGMA)
    assert set(nodes) <= set(int(k) + 1 for k in rec.lattice.pivots)   # pivots only, never grips
    assert rec.u_mm[0] == 0 and rec.u_mm[-1] == 12 and (np.diff(rec.u_mm) > 0).all()
    np.testing.assert_allclose(np.diff(rec.u_mm), 12 / 199, atol=2e-6)  # constant step
    np.testing.assert_allclose(rec.t_s, rec.u_mm / 0.1, atol=1e-5)      # 0.1 mm/s
    assert np.isfinite(rec.R_N).all() and not rec.extra_columns
    if nodes:
        assert np.isfinite(rec.xy[:, np.array(nodes) - 1]).all()
    for word in ("a = 6.5 N/mm", "b = 2.0 N*mm", "s = 2.2 N*mm", "0.002 N", "make_data.py"):
        assert word in rec.description


def test_force_only_shares_the_force_samples(shipped):
    a, b = shipped["paper_like"], shipped["paper_like_force_only"]
    np.testing.assert_array_equal(a.R_N, b.R_N)
    np.testing.assert_array_equal(a.u_mm, b.u_mm)
    np.testing.assert_array_equal(a.t_s, b.t_s)
    assert b.xy is None and not b.has_positions


def test_make_all_reproduces_the_shipped_files(tmp_path, shipped):
    written = _load_make_data().make_all(tmp_path)
    assert sorted(written) == sorted(EXPECTED)
    for name, rec in shipped.items():
        new = read_recording(tmp_path / name)
        assert json.loads((tmp_path / f"{name}.json").read_text()) == \
            json.loads((DATA / f"{name}.json").read_text())
        assert new.tracked_nodes == rec.tracked_nodes and new.columns == rec.columns
        for attr in ("t_s", "u_mm", "R_N"):
            np.testing.assert_allclose(getattr(new, attr), getattr(rec, attr), rtol=0, atol=1e-12)
        if rec.xy is not None:
            np.testing.assert_allclose(new.xy, rec.xy, rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_noise_is_as_stated(shipped, truth, name):
    """Data minus the noise-free model: within 5σ everywhere, RMS ≈ σ."""
    rec, res = shipped[name], truth[name]
    np.testing.assert_allclose(res.u_mm, rec.u_mm, rtol=0, atol=1e-12)
    channels = [("R_N", rec.R_N - res.R)]
    if rec.has_positions:
        idx = np.array(rec.tracked_nodes) - 1
        channels.append(("xy_mm", (rec.xy[:, idx] - res.main_xy[:, idx]).ravel()))
    for ch, r in channels:
        sig = rec.sigma[ch]
        assert np.max(np.abs(r)) < 5 * sig, (ch, np.max(np.abs(r)) / sig)
        rms = np.sqrt(np.mean(r ** 2))
        assert 0.8 * sig < rms < 1.2 * sig, (ch, rms / sig)
        assert abs(np.mean(r)) < 4 * sig / np.sqrt(r.size)             # unbiased


def test_shipped_data_is_found_from_another_folder(tmp_path, monkeypatch):
    """From outside the checkout (an editable install), data/ is the checkout's, beside the package."""
    from pathlib import Path

    from panto_mj.io.datafiles import data_dir
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("PANTO_MJ_DATA", raising=False)
    assert data_dir() == Path(__file__).resolve().parents[1] / "data"
