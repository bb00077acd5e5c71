"""Images of a whole history: :func:`render_frames` (one image per state) and
:func:`render_montage` (chosen states in one column, the paper's Fig. 15).
"""
from __future__ import annotations

import numpy as np

from .history import History
from .overlay import _caption, _compose_frame, _draw_colorbar, _fit, _font, _montage_panel, _plot_size
from .scene import LatticeRenderer, Style, _bounds


def _vmax(h: History) -> float:
    d = h.density
    v = float(np.nanmax(d)) if d.size and np.isfinite(d).any() else 0.0
    return v if v > 0 else 1.0


def render_frames(history: History, size=(1280, 720), style: Style = Style(), vmax: float | None = None,
                  renderer: LatticeRenderer | None = None, progress=None) -> list:
    """One (height, width, 3) uint8 image per state of ``history``: lattice, caption, colour bar.

    The colour scale runs from 0 to ``vmax`` (default the largest link energy
    density of the history, N·mm/mm); the camera frames every state.
    """
    own = renderer is None
    size = (int(size[0]), int(size[1]))
    r = renderer or LatticeRenderer(history.lattice, _bounds(history.lattice, history.X, style),
                                    _plot_size(*size), _vmax(history) if vmax is None else vmax, style)
    try:
        r.open()
        out = []
        for k in range(len(history)):
            out.append(_compose_frame(r, history, k, size))
            if progress:
                progress(k + 1, len(history))
        return out
    finally:
        if own:
            r.close()


def render_montage(history: History, width: int = 1280, style: Style = Style(), vmax: float | None = None,
                   title: str | None = None, renderer: LatticeRenderer | None = None, bounds=None) -> np.ndarray:
    """The states of ``history`` stacked in one column with a shared colour bar (the paper's Fig. 15).

    Each panel is labelled (a), (b), … with λ, u and R.  ``bounds`` (mm) is the
    world box every panel shows (default: that of the states drawn).
    Returns an (H, width, 3) uint8 image.
    """
    from PIL import Image, ImageDraw
    lat = history.lattice
    bounds = bounds or _bounds(lat, history.X, style)
    scale = width / 1280
    m = int(round(22 * scale))
    bar_w = int(round(170 * scale))
    pw, ph = _montage_panel(width, bounds)
    if renderer is not None:
        pw, ph = min(pw, renderer.width), min(ph, renderer.height)
    lab_h = int(round(40 * scale))
    title_h = int(round(88 * scale))
    n = len(history)
    H = title_h + n * (lab_h + ph) + (n - 1) * int(10 * scale) + m
    vmax = _vmax(history) if vmax is None else vmax
    own = renderer is None
    r = renderer or LatticeRenderer(lat, bounds, (pw, ph), vmax, style)
    try:
        r.open()
        img = Image.new("RGB", (width, H), tuple(int(round(255 * c)) for c in style.background))
        dr = ImageDraw.Draw(img)
        dr.text((m, int(12 * scale)), title or "History of deformation (colour: strain energy density)",
                fill=(20, 20, 20), font=_font(max(12, int(28 * scale)), True))
        if history.source:
            f = _font(max(9, int(16 * scale)))
            dr.text((m, int(52 * scale)), _fit(history.source, f, width - 2 * m), fill=(95, 95, 95), font=f)
        y = title_h
        for k in range(n):
            lab = f"({chr(ord('a') + k % 26)})  " + _caption(history, k)
            dr.text((m, y + lab_h // 2), lab, fill=(25, 25, 25), font=_font(max(10, int(24 * scale))), anchor="lm")
            y += lab_h
            pane = r.render(history.X[k], history.density[k], (pw, ph), **history.draw_args(k))
            img.paste(Image.fromarray(pane), (m, y))
            y += ph + int(10 * scale)
        _draw_colorbar(img, (width - bar_w + int(6 * scale), title_h + lab_h, width - m, y - int(10 * scale)),
                       vmax, r.lut, 1.15 * scale)
        return np.asarray(img)
    finally:
        if own:
            r.close()
