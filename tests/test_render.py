"""Offscreen rendering of deformation histories (issue 5): frames, colours, files, clear failures.

Tests that draw need an OpenGL backend (EGL with Mesa here and in CI); they
are skipped, with the renderer's own message as the reason, where none starts.
"""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import panto_mj.viz.render as R
import panto_mj.viz.scene as S   # LatticeRenderer.open looks up _context_class here
from panto_mj.cli import main
from panto_mj.model.lattice import paper_specimen
from panto_mj.model import build_model
from panto_mj.io.recording import read_recording
from panto_mj.solve.reference import solve_path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data"


@pytest.fixture(scope="module")
def path():
    """Best-fit reference path of the paper specimen at λ = 0, 0.25, …, 1."""
    return solve_path(build_model(paper_specimen(), R.BEST_FIT), 4, "riks")


@pytest.fixture(scope="module")
def gl():
    """Skip (with the renderer's message) where no OpenGL backend starts."""
    lat = paper_specimen()
    try:
        with R.LatticeRenderer(lat, (-5, 85, -16, 16), (64, 32)) as r:
            return r.backend
    except R.RenderError as exc:
        pytest.skip(f"no OpenGL backend for offscreen rendering: {exc}")


def _non_white(img):
    return np.any(img < 245, axis=2).mean()


# ------------------------------------------------------------------------ pictures
def test_frames_have_the_requested_size_and_are_not_blank(gl, path):
    h = R.history_from_path(path)
    frames = R.render_frames(h, size=(480, 270))
    assert len(frames) == len(h) == 5
    for f in frames:
        assert f.shape == (270, 480, 3) and f.dtype == np.uint8
        assert 0.03 < _non_white(f) < 0.6          # a drawn lattice, caption and colour bar; not a blank page
        assert len(np.unique(f.reshape(-1, 3), axis=0)) > 50


def test_frames_differ_from_one_lambda_to_the_next(gl, path):
    h = R.history_from_path(path)
    frames = R.render_frames(h, size=(480, 270))
    for a, b in zip(frames[:-1], frames[1:]):
        assert np.mean(np.abs(a.astype(int) - b.astype(int))) > 0.5


def test_the_most_strained_link_is_drawn_in_the_top_colour(gl, path):
    h = R.history_from_path(path)
    d = h.density
    k, j = np.unravel_index(np.argmax(d), d.shape)
    lo = int(np.argmin(d[k]))
    st = R.Style(flat=True)  # unlit: the pixel is the colour-map colour
    view = (800, 300)
    with R.LatticeRenderer(h.lattice, S._bounds(h.lattice, h.X, st), view, float(d.max()), st) as r:
        img = r.render(h.X[k], d[k], view)
        top, low = (r.lut[255] * 255).round(), (r.lut[int(round(255 * d[k, lo] / d.max()))] * 255).round()
        for link, want in ((j, top), (lo, low)):
            a, b = h.lattice.links[link]
            c, row = np.rint(r.to_pixel((h.X[k, a] + h.X[k, b]) / 2, view)).astype(int)
            assert np.abs(img[row, c].astype(float) - want).max() <= 3, (link, img[row, c], want)
    # and with light, the colour still reads as the top of the map: red dominates at the hottest link
    with R.LatticeRenderer(h.lattice, S._bounds(h.lattice, h.X, R.Style()), view, float(d.max())) as r:
        img = r.render(h.X[k], d[k], view)
        a, b = h.lattice.links[j]
        c, row = np.rint(r.to_pixel((h.X[k, a] + h.X[k, b]) / 2, view)).astype(int)
        px = img[row, c].astype(int)
        assert px[0] > 2 * px[1] and px[0] > 2 * px[2]


def test_rendering_the_same_state_twice_gives_the_same_image(gl, path):
    h = R.history_from_path(path)
    with R.LatticeRenderer(h.lattice, S._bounds(h.lattice, h.X, R.Style()), (320, 200), float(h.density.max())) as r:
        a = r.render(h.X[3], h.density[3])
        r.render(h.X[1], h.density[1])
        b = r.render(h.X[3], h.density[3])
    assert np.array_equal(a, b)
    f1 = R.render_frames(h.take([2]), size=(320, 180))[0]
    f2 = R.render_frames(h.take([2]), size=(320, 180))[0]
    assert np.array_equal(f1, f2)


def test_render_history_writes_frames_montage_and_gif(gl, path, tmp_path):
    from PIL import Image
    w = R.render_history(path, tmp_path, frames=4, lambdas=(0.5, 1.0), size=(400, 240), fmt="gif")
    assert len(w["frames"]) == 4 and all(p.is_file() for p in w["frames"])
    for p in w["frames"]:
        assert Image.open(p).size == (400, 240)
    mont = Image.open(w["montage"])
    assert mont.size[0] == 400 and mont.size[1] > 240            # two panels stacked
    gif = Image.open(w["animation"])
    assert gif.n_frames == 4 and gif.size == (400, 240)
    gif.seek(3)
    assert np.asarray(gif.convert("RGB"))[2, 2].tolist() == [255, 255, 255]  # background kept white
    assert w["vmax"] == pytest.approx(float(R.history_from_path(path).density.max()), rel=1e-9)


def test_a_recording_is_posed_at_its_recorded_nodes(gl, tmp_path):
    rec = read_recording(DATA / "paper_like")
    idx = [0, 100, 199]
    h = R.history_from_recording(rec, idx)
    lat = rec.lattice
    for i, s in enumerate(idx):
        for k in rec.tracked_nodes:
            np.testing.assert_allclose(h.X[i, k - 1], rec.xy[s, k - 1], atol=1e-12)
        grip = lat.right_grip
        np.testing.assert_allclose(h.X[i, grip, 0], lat.X0[grip, 0] + rec.u_mm[s], atol=1e-12)
    assert np.isfinite(h.link_energy_Nmm).all() and (h.link_energy_Nmm >= -1e-12).all()
    np.testing.assert_allclose(h.R_N, rec.R_N[idx])
    assert "best fit" in h.source and "3–9" in h.source
    w = R.render_history(rec, tmp_path, frames=3, lambdas=(1.0,), size=(320, 180), fmt="png")
    assert len(w["frames"]) == 3 and w["animation"] is None and w["montage"].is_file()


def test_stiffness_of_a_recording_comes_from_its_json():
    rec = read_recording(DATA / "paper_like")
    assert R.recording_stiffness(rec) is None
    rec.meta_extra = {"stiffness": {"a_N_per_mm": 7.0, "b_Nmm": 2.5, "s_Nmm": 2.0}}
    assert R.recording_stiffness(rec) == (7.0, 2.5, 2.0)
    rec.meta_extra = {"fit": {"params": {"a": 6.6, "b": 2.04, "s": 2.17}}}
    assert R.recording_stiffness(rec) == (6.6, 2.04, 2.17)


def test_a_model_xml_is_simulated_then_drawn(gl, tmp_path):
    try:
        from panto_mj.twin.files import write_model
        from panto_mj.twin.spec import generate
        xml = write_model(generate(paper_specimen(), *R.BEST_FIT), tmp_path / "model.xml")
    except Exception as exc:  # the twin generator is another module's job
        pytest.skip(f"panto_mj.twin cannot write a twin here: {exc}")
    h, m = R.load_history(str(xml), frames=3, lambdas=(1.0,))
    ref = solve_path(build_model(paper_specimen(), R.BEST_FIT), lams=[0.0, 0.5, 1.0], method="newton")
    np.testing.assert_allclose(h.lam, [0, 0.5, 1])
    np.testing.assert_allclose(h.X[-1, : ref.X.shape[1]], ref.X[-1], atol=2e-3)     # MuJoCo ≈ reference
    np.testing.assert_allclose(h.link_energy_Nmm[-1], ref.link_energy(2), rtol=2e-2, atol=1e-5)
    frames = R.render_frames(h, size=(320, 180))
    assert frames[-1].shape == (180, 320, 3)


# ------------------------------------------------------------------------ failures
def test_no_backend_fails_with_a_message_naming_mujoco_gl(monkeypatch, path, tmp_path):
    def broken(name):
        raise ImportError(f"simulated: no {name} here")
    monkeypatch.setattr(S, "_context_class", broken)
    with pytest.raises(R.RenderError) as e:
        R.render_frames(R.history_from_path(path).take([1]), size=(320, 180))
    msg = str(e.value)
    assert "MUJOCO_GL" in msg and "libegl1" in msg and "libosmesa6" in msg and "simulated" in msg


def test_the_renderer_is_closed_when_drawing_fails(gl, monkeypatch, path, tmp_path):
    opened, freed = [], []
    orig_open, orig_close = R.LatticeRenderer.open, R.LatticeRenderer.close

    def spy_open(self):
        opened.append(self)
        return orig_open(self)

    def spy_close(self):
        if self in opened and self._con is not None:
            freed.append(self)
        orig_close(self)

    def boom(*a, **k):
        raise RuntimeError("simulated failure while drawing")
    monkeypatch.setattr(R.LatticeRenderer, "open", spy_open)
    monkeypatch.setattr(R.LatticeRenderer, "close", spy_close)
    monkeypatch.setattr(R, "_compose_frame", boom)
    with pytest.raises(RuntimeError, match="simulated"):
        R.render_history(path, tmp_path, frames=3, size=(320, 180))
    assert opened and freed == opened[:1] and opened[0]._con is None and opened[0]._ctx is None


def test_cli_without_backend_exits_2_without_traceback(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(S, "_context_class", lambda name: (_ for _ in ()).throw(OSError(f"no {name}")))
    rc = main(["render", str(DATA / "paper_like.csv"), "--out", str(tmp_path), "--frames", "2",
               "--size", "320x180", "--format", "png", "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and "MUJOCO_GL" in err and "Traceback" not in err


def test_bad_mujoco_gl_in_a_fresh_process_is_a_message(tmp_path):
    env = dict(os.environ, MUJOCO_GL="nonsense", PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, "-m", "panto_mj", "render", str(DATA / "paper_like.csv"), "--out",
                        str(tmp_path), "--frames", "2", "--size", "320x180", "--quiet"],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 2, p.stderr
    assert "MUJOCO_GL" in p.stderr and "egl" in p.stderr and "Traceback" not in p.stderr


def test_mp4_without_an_encoder_names_the_package(monkeypatch, path, tmp_path):
    monkeypatch.setitem(sys.modules, "imageio", None)        # as if not installed
    with pytest.raises(R.RenderError, match="pip install imageio imageio-ffmpeg"):
        R.render_history(path, tmp_path, frames=2, size=(320, 180), fmt="mp4")


@pytest.mark.parametrize("argv,word", [
    (["--size", "10x10"], "--size"),
    (["--size", "big"], "WIDTHxHEIGHT"),
    (["--lambdas", "a,b"], "--lambdas"),
    (["--lambdas", "2"], "between 0 and 1"),
    (["--frames", "0"], "--frames"),
    (["--cmap", "nope"], "colour map"),
    (["--a", "1"], "all three"),
])
def test_cli_bad_options_exit_2_with_a_message(argv, word, capsys, tmp_path):
    rc = main(["render", str(DATA / "paper_like.csv"), "--out", str(tmp_path), "--quiet", *argv])
    err = capsys.readouterr().err
    assert rc == 2 and word in err and "Traceback" not in err


def test_cli_renders_a_recording(gl, capsys, tmp_path):
    rc = main(["render", str(DATA / "paper_like.csv"), "--out", str(tmp_path), "--frames", "3",
               "--lambdas", "0.5,1", "--size", "320x180", "--quiet"])
    out = capsys.readouterr().out
    assert rc == 0
    assert len(list(tmp_path.glob("frame_*.png"))) == 3
    assert (tmp_path / "montage.png").is_file() and (tmp_path / "history.gif").is_file()
    assert "N·mm/mm" in out and "wrote" in out


def test_egl_failing_falls_back_to_osmesa_or_says_both(tmp_path):
    """In a fresh process with MUJOCO_GL unset: a failing EGL makes the renderer try OSMesa next."""
    script = tmp_path / "fallback.py"
    script.write_text(
        "import panto_mj.viz.render as R\n"
        "import panto_mj.viz.scene as S\n"
        "orig = S._context_class\n"
        "def f(name):\n"
        "    if name == 'egl':\n"
        "        raise RuntimeError('simulated EGL failure')\n"
        "    return orig(name)\n"
        "S._context_class = f\n"
        "from panto_mj.model.lattice import paper_specimen\n"
        "try:\n"
        "    with R.LatticeRenderer(paper_specimen(), (-5, 85, -16, 16), (64, 32)) as r:\n"
        "        print('BACKEND', r.backend)\n"
        "except R.RenderError as e:\n"
        "    print('ERROR', e)\n")
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    env["PYTHONPATH"] = str(ROOT)
    p = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    out = p.stdout
    assert "BACKEND osmesa" in out or ("ERROR" in out and "MUJOCO_GL=egl: RuntimeError: simulated" in out
                                       and "MUJOCO_GL=osmesa" in out and "libosmesa6" in out), out


def test_mp4_with_an_encoder(gl, path, tmp_path):
    pytest.importorskip("imageio")
    pytest.importorskip("imageio_ffmpeg", reason="MP4 needs imageio-ffmpeg (optional)")
    w = R.render_history(path, tmp_path, frames=3, size=(320, 180), fmt="mp4")
    assert w["animation"].suffix == ".mp4" and w["animation"].stat().st_size > 1000
