"""Offscreen pictures of deformation histories: the seed paper's Figs. 8 and 15.

:func:`render_history` writes one PNG per frame, a montage of chosen λ values
(the Fig. 15 analogue) and an animation (GIF with Pillow; MP4 with the
optional ``imageio`` + ``imageio-ffmpeg``); :func:`paper_stage` is its stage
of ``panto-mj paper``.

The pieces live in :mod:`panto_mj.viz.gl` (the OpenGL backend, MUJOCO_GL,
:class:`RenderError`), :mod:`~panto_mj.viz.history` (:class:`History`, the
``history_from_*`` builders, :func:`load_history`), :mod:`~panto_mj.viz.scene`
(:class:`Style`, :class:`LatticeRenderer`), :mod:`~panto_mj.viz.overlay`
(captions, colour bar, frame layout), :mod:`~panto_mj.viz.frames`
(:func:`render_frames`, :func:`render_montage`) and
:mod:`~panto_mj.viz.animation` (:func:`write_animation`, PNG/GIF/MP4); every
public name is re-exported here.
"""
from __future__ import annotations

import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from .gl import RenderError  # first: sets MUJOCO_GL before anything imports mujoco
from .animation import _check_mp4, _save_png, write_animation
from .frames import _vmax, render_frames, render_montage
from .history import (BEST_FIT, DEFAULT_LAMBDAS, History, history_from_model,
                      history_from_path, history_from_recording, history_from_simulation,
                      load_history, recording_stiffness)
from .overlay import DENSITY_UNIT, _compose_frame, _montage_panel, _plot_size  # noqa: F401
from .rupture_history import rupture_histories
from .scene import LatticeRenderer, Style, _bounds

__all__ = ["RenderError", "Style", "History", "LatticeRenderer", "history_from_path",
           "history_from_simulation", "history_from_model", "history_from_recording",
           "load_history", "render_frames", "render_montage", "render_history", "write_animation",
           "recording_stiffness", "paper_stage", "BEST_FIT", "FORMATS"]

FORMATS = ("gif", "mp4", "png")


def _through_rupture(source) -> bool:
    """A run through rupture of either solver (RupturePath, or the twin's RuptureSimResult, which is not
    imported here: it would import mujoco before :mod:`.gl` has checked MUJOCO_GL)."""
    from ..solve.rupture.path import RupturePath
    return isinstance(source, RupturePath) or (
        type(source).__name__ == "RuptureSimResult" and all(hasattr(source, k) for k in ("events", "tags", "model", "X")))


def render_history(source, outdir, frames: int = 50, lambdas=DEFAULT_LAMBDAS, size=(1280, 720),
                   fmt: str = "gif", style: Style = Style(), stiffness=None, u_max=None, fps: float | None = None,
                   progress: bool = False, prefix: str = "", stiffness_from: str = "given") -> dict:
    """Render a deformation history into ``outdir``; returns the files written.

    Parameters
    ----------
    source : PathResult | RupturePath | SimResult | Recording | History | path
        See :func:`load_history` (a path is ``model.xml`` or a recording); a
        :class:`~panto_mj.solve.rupture.path.RupturePath` goes through
        :func:`~panto_mj.viz.rupture_history.rupture_histories` (broken elements drawn,
        frames before and after every event, the montage one panel per event), and so does
        the MuJoCo run's :class:`~panto_mj.twin.rupture.RuptureSimResult`; a pair
        (frames History, montage History) is drawn as given.
    outdir : path
        Folder (created).
    frames : int
        Number of frames (λ from 0 to 1).
    lambdas : sequence of float
        Load factors of the montage (the paper's Fig. 15: 0.25, 0.5, 0.75, 1).
    size : (width, height)
        Frame size, pixels.
    fmt : {'gif', 'mp4', 'png'}
        Animation format; 'png' writes the frames and the montage only.
    style : Style
    stiffness, u_max, stiffness_from : for recordings, see :func:`history_from_recording`.
    fps : float
        Animation frame rate (default: the history plays in about 5 s).
    progress : bool
        Progress lines on stderr.
    prefix : str
        Prefix of every file name (e.g. ``"history_"``).

    Returns
    -------
    dict
        ``frames`` (list of PNG paths), ``montage`` (PNG path), ``animation``
        (path or None), ``seconds`` (dict: ``states`` for loading/simulating,
        ``render`` for drawing and writing), ``backend`` (the MUJOCO_GL used),
        ``vmax`` (top of the colour scale, N·mm/mm), ``source`` (where the states came from).

    Raises
    ------
    RenderError
        No OpenGL backend (the message names MUJOCO_GL and what to install),
        MP4 without imageio-ffmpeg, a bad size or format.
    """
    from PIL import Image
    fmt = str(fmt).lower()
    if fmt not in FORMATS:
        raise RenderError(f"format {fmt!r}: use one of {', '.join(FORMATS)}")
    w, hgt = (int(size[0]), int(size[1]))
    if w < 64 or hgt < 64 or w > 8192 or hgt > 8192:
        raise RenderError(f"size {w}x{hgt}: width and height must be between 64 and 8192 pixels")
    if fmt == "mp4":
        _check_mp4()
    t0 = time.perf_counter()
    if _through_rupture(source):            # every event before and after its drop, one montage panel per event
        hist, mont = rupture_histories(source, frames, lambdas)
    elif isinstance(source, tuple) and len(source) == 2 and all(isinstance(h, History) for h in source):
        hist, mont = source                                      # frames and montage chosen by the caller
    else:
        hist, mont = load_history(source, frames, lambdas, stiffness, u_max, progress, stiffness_from)
    t1 = time.perf_counter()
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    vmax = max(_vmax(hist), _vmax(mont)) if len(mont) else _vmax(hist)
    bounds = _bounds(hist.lattice, np.concatenate([hist.X, mont.X]) if len(mont) else hist.X, style)
    say = (lambda s: print(s, file=sys.stderr, flush=True)) if progress else (lambda s: None)
    wrote = {"frames": [], "montage": None, "animation": None}
    pw, ph = _plot_size(w, hgt)
    r = LatticeRenderer(hist.lattice, bounds, (pw, max(ph, _montage_panel(w, bounds)[1])), vmax, style)
    imgs = []
    nd = max(3, len(str(len(hist) - 1)))
    # PNG encoding (zlib, GIL released) overlaps with rendering the next frame
    with ThreadPoolExecutor(max_workers=2) as pool:
        jobs = []
        try:
            r.open()
            say(f"rendering {len(hist)} frames {w}x{hgt} (MUJOCO_GL={r.backend}) into {out}")
            for k in range(len(hist)):
                img = _compose_frame(r, hist, k, (w, hgt))
                imgs.append(img)
                p = out / f"{prefix}frame_{k:0{nd}d}.png"
                jobs.append(pool.submit(_save_png, img, p, 1))
                wrote["frames"].append(p)
                if progress and ((k + 1) % 10 == 0 or k + 1 == len(hist)):
                    say(f"  frame {k + 1}/{len(hist)}")
            if len(mont):
                mimg = render_montage(mont, w, style, vmax, renderer=r, bounds=bounds)
                p = out / f"{prefix}montage.png"
                jobs.append(pool.submit(_save_png, mimg, p, 3))
                wrote["montage"] = p
        finally:
            r.close()
            for j in jobs:
                j.result()
        if fmt in ("gif", "mp4"):
            fps = fps or float(np.clip(len(imgs) / 5.0, 4.0, 25.0))
            wrote["animation"] = write_animation(imgs, out / f"{prefix}history.{fmt}", fps, pool=pool)
    t2 = time.perf_counter()
    wrote["seconds"] = {"states": t1 - t0, "render": t2 - t1}
    wrote["backend"] = r.backend
    wrote["vmax"] = vmax
    wrote["source"] = hist.source
    return wrote


def paper_stage(out, ctx: dict) -> list:
    """A stage for ``panto-mj paper``: the rendered history of the specimen (the paper's Fig. 15).

    Draws the best-fit reference path (``ctx['results']['best_fit']`` when the
    reference stage ran, else solved here: a = 6.5 N/mm, b = 2.0 N·mm,
    s = 2.2 N·mm) into ``out/history/``: 50 frames 1280×720, ``montage.png``
    (λ = 0.25, 0.5, 0.75, 1) and ``history.gif``.  Without an OpenGL backend
    the stage is skipped: the reason goes to ``ctx['summary']['render']`` and
    is printed; nothing is raised.  Returns the paths written.
    """
    from ..model.lattice import paper_specimen
    from ..model.assembly import build_model
    from ..solve.reference import solve_path
    res = (ctx.get("results") or {}).get("best_fit")
    if res is None:
        res = solve_path(build_model(paper_specimen(), BEST_FIT), 50, "riks", raise_on_failure=True)
    try:
        w = render_history(res, Path(out) / "history", frames=50, lambdas=DEFAULT_LAMBDAS, size=(1280, 720),
                           fmt="gif")
    except RenderError as exc:
        print(f"skipped: {exc}")
        ctx.setdefault("summary", {})["render"] = {"skipped": str(exc)}
        return []
    ctx.setdefault("summary", {})["render"] = {
        "frames": len(w["frames"]), "size": [1280, 720], "backend": w["backend"],
        "vmax_energy_density_N": w["vmax"], "seconds": w["seconds"], "source": w["source"]}
    print(f"rendered {len(w['frames'])} frames with MUJOCO_GL={w['backend']} in {sum(w['seconds'].values()):.1f} s; "
          f"colour scale 0 to {w['vmax']:.4g} N·mm/mm")
    fr = w["frames"]
    return [f"{fr[0].parent}/frame_*.png ({len(fr)} frames)", str(w["montage"]), str(w["animation"])]
