"""Animation of a dynamic run (issue 20): the sheet at the rows of a dynamic MuJoCo run, coloured by
strain energy density as every other rendering, played at a stated slow-motion factor.

A fast grip ramp sends a wave across the sheet: the energy front is the coloured band moving from the
right grip to the left.  Each frame's caption carries the time (ms) and the slow-motion factor
(seconds on screen per second of the run); ``exaggerate`` scales the displacements from the
reference pose for the drawing only (stated in the caption).
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from .animation import write_animation
from .frames import render_frames
from .gl import RenderError
from .history import History, _lattice_text, _twin_model

__all__ = ["history_from_dynamic", "animate_dynamic"]


def history_from_dynamic(res, frames: int = 60, exaggerate: float = 1.0) -> History:
    """A :class:`History` of ``frames`` rows (evenly spread) of a :class:`~panto_mj.twin.dynamic.DynTwinResult`."""
    if res.X is None or res.twin is None:
        raise RenderError("the dynamic result carries no point positions (X) or twin: run simulate_dynamic")
    ok = np.flatnonzero(np.isfinite(res.X).all(axis=(1, 2)))
    if not len(ok):
        raise RenderError(f"the dynamic run produced no state to draw: {res.message}")
    idx = ok[np.unique(np.linspace(0, len(ok) - 1, min(frames, len(ok))).round().astype(int))]
    tw = res.twin
    model = _twin_model(tw)
    lat = tw.lattice
    X = res.X[idx]
    lam = res.u_mm[idx] / model.u_max
    E = np.array([model.link_energy(model.displacements(x), l) for x, l in zip(X, lam)])
    if exaggerate != 1.0:
        X = lat.X0 + exaggerate * (X - lat.X0)
    mass = tw.meta.get("mass", {})
    src = (f"MuJoCo twin, dynamic (μ = {mass.get('line_density_g_per_mm', 0):g} g/mm, "
           f"m_p = {mass.get('pivot_mass_g', 0):g} g) · {_lattice_text(lat)}")
    if exaggerate != 1.0:
        src += f" · displacements ×{exaggerate:g}"
    return History(lat, X, lam, res.u_mm[idx], res.R_N[idx], E, src, {"kind": "mujoco-dynamic"},
                   notes=[f"t = {1e3 * t:.3f} ms" for t in res.t_s[idx]])


def animate_dynamic(res, path, frames: int = 60, slowmo: float | None = None, size=(1280, 720),
                    exaggerate: float = 1.0) -> tuple[Path, float]:
    """Render a dynamic run to ``path`` (.gif or .mp4); returns (path, slow-motion factor).

    ``slowmo``: seconds on screen per second of the run (default: the run plays in 4 s).
    """
    h = history_from_dynamic(res, frames, exaggerate)
    T = float(res.t_s[np.isfinite(res.R_N)][-1] - res.t_s[0])
    if not T > 0:
        raise RenderError("the dynamic run has no duration to animate")
    slowmo = float(slowmo) if slowmo is not None else 4.0 / T
    if not slowmo > 0:
        raise RenderError(f"slowmo = {slowmo!r}: the slow-motion factor must be > 0")
    h = replace(h, source=f"{h.source} · slow motion ×{slowmo:.4g} (screen s per run s)")
    imgs = render_frames(h, size)
    dt_frame = T / max(len(h) - 1, 1)                # run seconds between frames
    fps = 1.0 / (dt_frame * slowmo)
    return write_animation(imgs, path, fps=fps, hold_last_s=1.0), slowmo
