"""Writing rendered images to files: PNG frames, and the animation as a GIF (Pillow, one shared
palette) or an MP4 (optional ``imageio`` + ``imageio-ffmpeg``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .gl import RenderError


def _check_mp4():
    try:
        import imageio  # noqa: F401
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        raise RenderError("MP4 needs an ffmpeg encoder: pip install imageio imageio-ffmpeg "
                          "(or use --format gif)") from None


def _save_png(img, path, level):
    from PIL import Image
    Image.fromarray(img).save(path, compress_level=level)
    return path


def _gif_palette(frames):
    """One 256-colour palette for every frame (no flicker): white, a grey ramp, and the frames' own colours."""
    from PIL import Image
    picks = sorted({len(frames) // 3, (2 * len(frames)) // 3, len(frames) - 1})
    px = np.concatenate([frames[i].reshape(-1, 3) for i in picks])
    px = px[np.ptp(px.astype(int), axis=1) > 12]  # coloured pixels only (greys come from the ramp)
    fixed = [(255, 255, 255)] + [(g, g, g) for g in np.linspace(0, 232, 30).round().astype(int)]
    pal = list(fixed)
    if len(px):
        px = px[:: max(1, len(px) // 200000)]
        q = Image.fromarray(px[None, :, :]).quantize(colors=256 - len(fixed), method=Image.Quantize.MEDIANCUT,
                                                     dither=Image.Dither.NONE)
        cols = np.array(q.getpalette()[: 3 * (256 - len(fixed))]).reshape(-1, 3)
        pal += [tuple(c) for c in cols]
    pal += [(0, 0, 0)] * (256 - len(pal))
    img = Image.new("P", (1, 1))
    img.putpalette([int(v) for c in pal[:256] for v in c])
    return img


def write_animation(frames, path, fps: float = 12.0, hold_last_s: float = 1.0, pool=None) -> Path:
    """Write frames (list of (h, w, 3) uint8) as a GIF (Pillow) or MP4 (imageio-ffmpeg), by suffix.

    ``fps`` frames per second; the last frame is held ``hold_last_s`` s.
    ``pool`` (an executor) quantises GIF frames in parallel.
    """
    from PIL import Image
    path = Path(path)
    if path.suffix.lower() == ".mp4":
        _check_mp4()
        try:
            import imageio.v2 as imageio
        except ImportError:  # imageio < 2.16
            import imageio
        with imageio.get_writer(str(path), fps=fps, codec="libx264", quality=8, macro_block_size=1,
                                pixelformat="yuv420p") as wr:
            for f in frames:
                hh, ww = f.shape[:2]
                wr.append_data(np.ascontiguousarray(f[: hh - hh % 2, : ww - ww % 2]))
            for _ in range(int(round(hold_last_s * fps))):
                wr.append_data(np.ascontiguousarray(frames[-1][: hh - hh % 2, : ww - ww % 2]))
        return path
    if path.suffix.lower() != ".gif":
        raise RenderError(f"{path}: animations are .gif or .mp4")
    ims = [Image.fromarray(f) for f in frames]
    pal = _gif_palette(frames)
    quant = lambda im: im.quantize(palette=pal, dither=Image.Dither.NONE)  # noqa: E731
    q = list(pool.map(quant, ims)) if pool is not None else [quant(im) for im in ims]
    dur = [int(round(1000 / fps))] * len(q)
    dur[-1] += int(round(1000 * hold_last_s))
    q[0].save(path, save_all=True, append_images=q[1:], duration=dur, loop=0, optimize=False, disposal=1)
    return path
