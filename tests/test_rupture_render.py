"""Rendering through rupture: broken elements are drawn (a gap, a distinct colour) and the frames go
through every event; `panto-mj render` of a curve written by `panto-mj reference` through rupture."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from panto_mj.cli.main import main
from panto_mj.model.assembly import build_model
from panto_mj.model.lattice import Lattice
from panto_mj.model.rupture import FiberRupture, PivotRupture, with_rupture
from panto_mj.solve.rupture.path import solve_rupture_path
from panto_mj.viz.render import RenderError, Style
from panto_mj.viz.rupture_history import history_from_rupture, rupture_histories
from panto_mj.viz.scene import LatticeRenderer, _bounds

SIZE = (480, 320)
STYLE = Style(flat=True, ghost=False)         # unlit: a pixel is its geom's colour


def _path(criterion, subdivisions):
    lat = Lattice(2, 1, 10.0, subdivisions)
    m = with_rupture(build_model(lat, (5.0, 0.5, 3.0), u_max=10.0), criterion)
    res = solve_rupture_path(m, 5)
    assert len(res.events) == 1
    return res


def _specimen_path(u_max=40.0):
    """The specimen with Weibull pivots (seed 1): pivots 5, 7, 8 break, the sheet separates."""
    m = with_rupture(build_model(Lattice(6, 1, 13.0, 4), (6.5, 2.0, 2.2), u_max=u_max),
                     PivotRupture("angle", threshold=0.55, distribution="weibull", modulus=6, seed=1))
    return solve_rupture_path(m, 40)


def _magenta(img):
    """(rows, cols) of pixels in Style.broken_rgb (magenta: in no colour map of the links)."""
    img = img.astype(int)
    return np.argwhere((img[..., 0] > 200) & (img[..., 1] < 80) & (img[..., 2] > 200))


def _render_pair(res):
    h = history_from_rupture(res)
    ev = res.events[0]
    try:
        r = LatticeRenderer(h.lattice, _bounds(h.lattice, h.X, STYLE), SIZE, float(h.density.max()), STYLE)
        with r:
            imgs = [r.render(h.X[k], h.density[k], SIZE, **h.draw_args(k)) for k in (ev.row_before, ev.row_after)]
    except RenderError as exc:  # pragma: no cover - a machine without any OpenGL backend
        pytest.skip(str(exc))
    return h, r, ev, imgs


def test_broken_pivot_drawn_apart_in_the_broken_colour():
    h, r, ev, (before, after) = _render_pair(_specimen_path())
    c = ev.elements[0]["node"] - 1                            # main node of the broken pivot
    layer = int(h.broken_pivots[ev.row_after, c])
    assert layer >= h.lattice.n_nodes and h.broken_pivots[ev.row_before, c] == -1
    gap = np.linalg.norm(h.X[ev.row_after, layer] - h.X[ev.row_after, c])
    assert gap > 0.5                                          # mm: the two fiber layers have parted
    assert len(_magenta(before)) == 0
    px = _magenta(after)
    assert len(px) > 50
    # the broken colour sits on the two layer points, not elsewhere
    rings = r.to_pixel(h.X[ev.row_after, [c, layer]], SIZE)[:, ::-1]          # (row, col)
    dist = np.min(np.linalg.norm(px[:, None, :] - rings[None], axis=-1), axis=1)
    scale = r.frame_camera(SIZE)[0]                           # px/mm
    assert dist.max() < 1.2 * STYLE.pivot_mm * scale
    assert all(np.min(np.linalg.norm(px - p, axis=1)) < 2 for p in rings)
    assert np.abs(after.astype(int) - before.astype(int)).sum(-1)[tuple(rings.round().astype(int).T)].min() > 100


def test_broken_link_drawn_in_the_broken_colour_where_it_is():
    res = _path(FiberRupture("strain", threshold=0.1), 2)
    h, r, ev, (before, after) = _render_pair(res)
    broken = np.flatnonzero(h.broken_links[ev.row_after])
    assert sorted(broken) == sorted(e["index"] for e in ev.elements) and not h.broken_links[ev.row_before].any()
    assert len(_magenta(before)) == 0
    px = _magenta(after)
    assert len(px) > 20
    mid = r.to_pixel(h.X[ev.row_after][h.pairs[broken]].mean(axis=1), SIZE)[:, ::-1]
    assert all(np.min(np.linalg.norm(px - p, axis=1)) < 2 for p in mid)        # on each broken link


def test_frames_hold_every_event_and_the_montage_one_panel_per_event():
    res = _specimen_path()
    assert len(res.events) >= 2
    frames, mont = rupture_histories(res, frames=6)
    rows = [k for ev in res.events for k in (ev.row_before, ev.row_after)]
    at = lambda h, k: np.isclose(h.u_mm, res.u_mm[k]) & np.isclose(h.R_N, res.R[k])  # noqa: E731
    assert all(at(frames, k).any() for k in rows)            # before and after every drop
    assert len(frames) == max(6, len(rows) + 2) and np.all(np.diff(frames.u_mm) >= 0)
    assert len(mont) == len(res.events)
    assert [n.split(":")[0] for n in mont.notes] == [f"after event {ev.index}" for ev in res.events]
    # energies per row are those of the model as broken at that row: the broken springs are not 0 before
    k = res.events[0].row_before
    assert res.link_energy(k).sum() > res.model.link_energy(res.q[k], res.lam[k]).sum()


def test_render_cli_on_a_rupture_curve(tmp_path, capsys):
    curve = tmp_path / "t.csv"
    assert main(["reference", "--nx", "2", "--subdivisions", "1", "--pitch", "10", "--a", "5", "--b", "0.5",
                 "--s", "3", "--u-max", "10", "--points", "5", "--pivot-rupture", "angle", "--pivot-threshold",
                 "0.3", "--out", str(curve)]) == 0
    n_rows = len(curve.read_text().splitlines()) - 1
    rec = json.loads((tmp_path / "t.events.json").read_text())
    assert rec["rebuild"]["pivot_threshold"] == 0.3
    code = main(["render", str(curve), "--out", str(tmp_path / "r"), "--frames", "50", "--size", "320x200",
                 "--quiet"])
    if code == 2 and "MUJOCO_GL" in capsys.readouterr().err:  # pragma: no cover - no OpenGL
        pytest.skip("no OpenGL backend")
    assert code == 0
    from PIL import Image
    assert len(list((tmp_path / "r").glob("frame_*.png"))) == n_rows == 6 + 2
    with Image.open(tmp_path / "r" / "history.gif") as im:
        assert im.n_frames == n_rows
    assert (tmp_path / "r" / "montage.png").exists()
    # a curve file whose events JSON lacks the rebuild record is refused with what to do
    del rec["rebuild"]
    (tmp_path / "t.events.json").write_text(json.dumps(rec))
    assert main(["render", str(curve), "--out", str(tmp_path / "r2"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert "rebuild" in err and len(err.splitlines()) == 1


def test_render_of_a_mujoco_rupture_recording_draws_it_as_a_recording(tmp_path, capsys):
    """simulate's events JSON (solver mujoco, no rebuild record) beside a recording: drawn as before, said so."""
    import shutil
    for ext in ("csv", "json"):
        shutil.copy(Path(__file__).resolve().parent.parent / "data" / f"paper_like.{ext}", tmp_path / f"sim.{ext}")
    (tmp_path / "sim.events.json").write_text(json.dumps({"solver": "mujoco", "events": []}))
    code = main(["render", str(tmp_path / "sim.csv"), "--out", str(tmp_path / "r"), "--frames", "2",
                 "--size", "160x120", "--format", "png", "--quiet"])
    err = capsys.readouterr().err
    if code == 2 and "MUJOCO_GL" in err:  # pragma: no cover - no OpenGL
        pytest.skip("no OpenGL backend")
    assert code == 0 and "broken elements are not shown" in err and "NAME.states.npz" in err
    assert len(list((tmp_path / "r").glob("frame_*.png"))) == 2


def _mujoco_run():
    """The specimen's Weibull pivots (as _specimen_path) broken by the MuJoCo twin."""
    from panto_mj.twin.rupture import simulate_rupture
    from panto_mj.twin.results import SimOptions
    m = with_rupture(build_model(Lattice(6, 1, 13.0, 4), (6.5, 2.0, 2.2), u_max=40.0),
                     PivotRupture("angle", threshold=0.55, distribution="weibull", modulus=6, seed=1))
    return simulate_rupture(m, SimOptions(points=40))


def test_mujoco_run_through_rupture_draws_its_breaks_like_the_reference(tmp_path):
    """The MuJoCo states (every point, the broken pivots' layers apart) through the states file give the
    reference's picture: same broken elements at the same rows' u, layer points within 0.05 mm."""
    from panto_mj.io.rupture_states import read_states, states_path, write_states
    from panto_mj.viz.rupture_history import history_from_states
    mj, ref = _mujoco_run(), _specimen_path()
    p = write_states(mj, states_path(tmp_path / "sim.csv"))
    st = read_states(p, mj.lattice)
    h = history_from_states(mj.lattice, st, [ev.to_dict() for ev in mj.events])
    hr = history_from_rupture(ref)
    assert [e["index"] for ev in mj.events for e in ev.elements] == [e["index"] for ev in ref.events
                                                                      for e in ev.elements]
    for em, er in zip(mj.events, ref.events):
        km, kr = em.row_after, er.row_after
        assert np.array_equal(h.broken_pivots[km], hr.broken_pivots[kr])
        layer = h.broken_pivots[km][h.broken_pivots[km] >= 0]
        assert len(layer) and np.abs(h.X[km, layer] - hr.X[kr, layer]).max() < 0.05      # mm
        assert np.abs(h.X[km, :h.lattice.n_nodes] - hr.X[kr, :h.lattice.n_nodes]).max() < 0.05
    assert h.broken_pivots[mj.events[0].row_before].max() == -1
    # the link energies (model side, springs as at each row) add up to MuJoCo's own spring energies
    assert np.abs(st["link_energy_Nmm"].sum(1) - (mj.Ea + mj.Eb + mj.Es)).max() < 1e-4 * np.max(mj.Ea + mj.Eb + mj.Es)
    # a states file of another run (fewer rows than its events name) is refused
    bad = dict(st, u_mm=st["u_mm"][:3], lam=st["lam"][:3], R_N=st["R_N"][:3], tags=st["tags"][:3],
               link_energy_Nmm=st["link_energy_Nmm"][:3], X_mm=st["X_mm"][:3])
    with pytest.raises(ValueError, match="not of one run"):
        history_from_states(mj.lattice, bad, [ev.to_dict() for ev in mj.events])


def test_render_cli_draws_the_breaks_of_a_mujoco_rupture_recording(tmp_path, capsys):
    from panto_mj.cli._rupture import write_events
    from panto_mj.io.recording import write_recording
    from panto_mj.io.rupture_states import states_path, write_states
    mj = _mujoco_run()
    write_recording(mj.to_recording(), tmp_path / "sim")
    write_events(mj.events, tmp_path / "sim.csv", {"solver": "mujoco"})
    write_states(mj, states_path(tmp_path / "sim.csv"))
    code = main(["render", str(tmp_path / "sim.csv"), "--out", str(tmp_path / "r"), "--frames", "8",
                 "--size", "320x200", "--format", "png", "--quiet"])
    err = capsys.readouterr().err
    if code == 2 and "MUJOCO_GL" in err:  # pragma: no cover - no OpenGL
        pytest.skip("no OpenGL backend")
    assert code == 0 and "not shown" not in err
    from PIL import Image
    frames = sorted((tmp_path / "r").glob("frame_*.png"))
    assert len(frames) == max(8, 2 * len(mj.events))
    first, last = (np.asarray(Image.open(f).convert("RGB")) for f in (frames[0], frames[-1]))
    assert len(_magenta(first)) == 0 and len(_magenta(last)) > 20
    # the run itself renders the same way (render_history takes the twin's RuptureSimResult)
    from panto_mj.viz.render import render_history
    res = render_history(mj, tmp_path / "direct", frames=8, size=(320, 200), fmt="png")
    assert len(res["frames"]) == len(frames)
    img = np.asarray(Image.open(res["frames"][-1]).convert("RGB"))
    assert len(_magenta(img)) > 20
    # a damaged states file is refused in one line
    states_path(tmp_path / "sim.csv").write_bytes(b"not a zip")
    assert main(["render", str(tmp_path / "sim.csv"), "--out", str(tmp_path / "r2"), "--quiet"]) == 2
    assert "states file" in capsys.readouterr().err
