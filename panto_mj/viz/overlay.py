"""What Pillow draws around a rendered lattice: fonts, text fitting, colour-bar ticks, the colour
bar, captions, and the layout and composition of a frame (and of a montage panel).
"""
from __future__ import annotations

import numpy as np

from .history import History
from .scene import LatticeRenderer

DENSITY_UNIT = "N·mm/mm"

_FONTS = {}


def _font(size: int, bold: bool = False):
    from PIL import ImageFont
    key = (size, bold)
    if key not in _FONTS:
        try:
            from matplotlib import font_manager
            path = font_manager.findfont(font_manager.FontProperties(family="DejaVu Sans",
                                                                     weight="bold" if bold else "normal"))
            _FONTS[key] = ImageFont.truetype(path, size)
        except Exception:  # noqa: BLE001 - any font is better than none
            _FONTS[key] = ImageFont.load_default(size)
    return _FONTS[key]


def _fit(text: str, font, max_w: float) -> str:
    """``text`` shortened with an ellipsis so that it is at most ``max_w`` pixels wide in ``font``."""
    if font.getlength(text) <= max_w:
        return text
    lo, hi = 0, len(text)
    while lo < hi:  # longest prefix that fits with the ellipsis
        mid = (lo + hi + 1) // 2
        if font.getlength(text[:mid].rstrip() + " …") <= max_w:
            lo = mid
        else:
            hi = mid - 1
    return text[:lo].rstrip(" ,;") + " …"


def _nice_ticks(vmax: float, n: int = 5) -> np.ndarray:
    from matplotlib.ticker import MaxNLocator
    t = MaxNLocator(n).tick_values(0.0, vmax)
    return t[(t >= -1e-12 * vmax) & (t <= vmax * (1 + 1e-9))]


def _tick_label(v: float, ticks) -> str:
    step = float(np.min(np.diff(ticks))) if len(ticks) > 1 else abs(v) or 1.0
    dec = max(0, int(-np.floor(np.log10(step) + 1e-9)))
    return f"{v:.{dec}f}"


def _draw_colorbar(img, box, vmax, lut, scale: float):
    """Vertical colour bar in ``box`` (x0, y0, x1, y1) px: title with units, gradient, ticks, the maximum."""
    from PIL import Image, ImageDraw
    x0, y0, x1, y1 = [int(round(v)) for v in box]
    dr = ImageDraw.Draw(img)
    f_lab, f_tick = _font(max(10, int(16 * scale))), _font(max(9, int(15 * scale)))
    ty = y0
    for t in ("strain energy", "density", f"({DENSITY_UNIT})"):
        dr.text((x0, ty), t, fill=(40, 40, 40), font=f_lab)
        ty += int(round(f_lab.size * 1.25))
    bx0, bx1 = x0, x0 + max(10, int(24 * scale))
    by0, by1 = ty + int(round(18 * scale)), y1
    hgt = max(2, by1 - by0)
    grad = lut[np.linspace(255, 0, hgt).round().astype(int)]
    bar = (np.repeat(grad[:, None, :], bx1 - bx0, axis=1) * 255).round().astype(np.uint8)
    img.paste(Image.fromarray(bar), (bx0, by0))
    dr.rectangle([bx0 - 1, by0 - 1, bx1, by0 + hgt], outline=(60, 60, 60), width=1)
    ticks = _nice_ticks(vmax)
    tx = bx1 + int(round(10 * scale))
    for v in ticks:
        yy = by0 + hgt - (v / vmax) * hgt
        dr.line([bx1, yy, bx1 + int(round(6 * scale)), yy], fill=(60, 60, 60), width=max(1, int(scale)))
        dr.text((tx, yy), _tick_label(v, ticks), fill=(40, 40, 40), font=f_tick, anchor="lm")
    top_tick = by0 + hgt - (ticks.max() / vmax) * hgt if len(ticks) else by0 + hgt
    if top_tick - by0 > 1.6 * f_tick.size:
        dr.line([bx1, by0, bx1 + int(round(6 * scale)), by0], fill=(60, 60, 60), width=max(1, int(scale)))
        dr.text((tx, by0), f"{vmax:.3g} max", fill=(40, 40, 40), font=f_tick, anchor="lm")


def _caption(h: History, k: int) -> str:
    """'λ = …  u = … mm  R = … N' of state k (no '-0.000')."""
    z = lambda v, d: round(float(v), d) + 0.0  # noqa: E731
    R = h.R_N[k]
    rtxt = f"R = {z(R, 4):.4f} N" if np.isfinite(R) else "R = n/a"
    note = f"     {h.notes[k]}" if h.notes is not None and h.notes[k] else ""
    return f"λ = {z(h.lam[k], 3):.3f}     u = {z(h.u_mm[k], 2):.2f} mm     {rtxt}{note}"


def _layout(w: int, h: int):
    """Pixel regions of a frame (w × h): font scale, caption height, plot box, colour-bar box."""
    scale = min(w / 1280, h / 720)
    cap_h = int(round(max(40, 92 * scale)))
    bar_w = int(round(max(104, 170 * scale)))
    m = int(round(max(8, 22 * scale)))
    plot = (m, cap_h + m // 2, w - bar_w - m, h - m)
    bar = (w - bar_w + int(6 * scale), cap_h + m, w - m, h - 2 * m)
    return scale, cap_h, plot, bar


def _plot_size(w: int, h: int) -> tuple:
    _, _, (x0, y0, x1, y1), _ = _layout(w, h)
    return x1 - x0, y1 - y0


def _compose_frame(renderer: LatticeRenderer, h: History, k: int, size) -> np.ndarray:
    """Frame k of ``h`` at ``size`` (w, h): the rendered lattice in the plot box, caption, colour bar."""
    from PIL import Image, ImageDraw
    w, hh = size
    scale, cap_h, plot, bar = _layout(w, hh)
    vw, vh = renderer.fit((plot[2] - plot[0], plot[3] - plot[1]))
    # only the world box: fewer pixels to shade
    pane = renderer.render(h.X[k], h.density[k], (vw, vh), **h.draw_args(k))
    img = Image.new("RGB", (w, hh), tuple(int(round(255 * c)) for c in renderer.style.background))
    img.paste(Image.fromarray(pane), ((plot[0] + plot[2] - vw) // 2, (plot[1] + plot[3] - vh) // 2))
    dr = ImageDraw.Draw(img)
    m = plot[0]
    dr.text((m, int(14 * scale)), _caption(h, k), fill=(20, 20, 20), font=_font(max(12, int(32 * scale)), True))
    if h.source:
        f = _font(max(9, int(16 * scale)))
        dr.text((m, int(58 * scale)), _fit(h.source, f, w - 2 * m), fill=(95, 95, 95), font=f)
    _draw_colorbar(img, bar, renderer.vmax, renderer.lut, scale)
    return np.asarray(img)


def _montage_panel(width: int, bounds) -> tuple:
    """(w, h) pixels of one montage panel: the plot width of a frame, the height of the world box."""
    scale = width / 1280
    pw = width - int(round(170 * scale)) - 2 * int(round(22 * scale))
    bw, bh = bounds[1] - bounds[0], bounds[3] - bounds[2]
    return pw, int(round(min(pw * bh / bw, 0.9 * pw)))
