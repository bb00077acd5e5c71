"""``panto-mj render``: offscreen pictures of a deformation history (seed paper Figs. 8 and 15)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from ._common import UserError

NAME = "render"
HELP = ("render a deformation history offscreen (model.xml simulated, or a recording posed): "
        "PNG frames, a montage of chosen λ (Fig. 15) and a GIF/MP4, links coloured by strain energy density")
ORDER = 40


def add_arguments(p):
    p.add_argument("source", help="model.xml (a MuJoCo twin from panto-mj, simulated first), a recording "
                                  "NAME.csv / NAME.json, or a curve NAME.csv of panto-mj reference through "
                                  "rupture (NAME.events.json beside it: re-solved, a frame before and after "
                                  "every event, the montage one panel per event)")
    p.add_argument("--out", required=True, help="output folder (frames, montage.png, history.gif|mp4)")
    p.add_argument("--frames", type=int, default=50,
                   help="number of frames (λ from 0 to 1; for a recording, samples evenly spaced); default 50")
    p.add_argument("--lambdas", default="0.25,0.5,0.75,1",
                   help="comma-separated λ of the montage (default 0.25,0.5,0.75,1 as in Fig. 15)")
    p.add_argument("--size", default="1280x720", help="frame size WIDTHxHEIGHT in pixels (default 1280x720)")
    p.add_argument("--format", dest="fmt", choices=["gif", "mp4", "png"], default="gif",
                   help="animation: gif (Pillow), mp4 (needs pip install imageio imageio-ffmpeg), "
                        "or png (frames and montage only); default gif")
    p.add_argument("--fps", type=float, default=None, help="animation frame rate (default: about 5 s in all)")
    p.add_argument("--cmap", default="turbo", help="matplotlib colour map of the energy density (default turbo)")
    p.add_argument("--no-ghost", action="store_true", help="do not draw the reference configuration")
    g = p.add_argument_group("recordings only: the model for the points the camera did not see, and the energies")
    g.add_argument("--a", type=float, help="axial stiffness a, N/mm")
    g.add_argument("--b", type=float, help="bending stiffness b, N·mm")
    g.add_argument("--s", type=float, help="pivot shear stiffness s, N·mm")
    g.add_argument("--params", help="a fit.json of panto-mj fit (its params a, b, s)")
    g.add_argument("--fit", action="store_true", help="fit a, b, s to the recording first (a few seconds)")
    g.add_argument("--u-max", type=float, default=None,
                   help="grip travel at λ = 1, mm (default: the largest |u| of the recording)")
    p.add_argument("--quiet", action="store_true", help="no progress lines on stderr")


def _parse_size(text):
    try:
        w, h = (int(v) for v in text.lower().replace("×", "x").split("x"))
    except ValueError:
        raise UserError(f"--size {text!r}: expected WIDTHxHEIGHT in pixels, e.g. 1280x720") from None
    if not (64 <= w <= 8192 and 64 <= h <= 8192):
        raise UserError(f"--size {text!r}: width and height must be between 64 and 8192 pixels")
    return w, h


def _parse_lambdas(text):
    try:
        lams = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise UserError(f"--lambdas {text!r}: expected comma-separated numbers, e.g. 0.25,0.5,0.75,1") from None
    if not lams or any(not (0.0 <= x <= 1.0) for x in lams):
        raise UserError(f"--lambdas {text!r}: expected load factors between 0 and 1")
    return lams


def _stiffness(args, source):
    """(a, b, s, how) for a recording, or None to let the renderer decide (JSON key, else best fit)."""
    given = [args.a, args.b, args.s]
    if any(v is not None for v in given):
        if not all(v is not None for v in given):
            raise UserError("give all three of --a, --b, --s (or none)")
        return tuple(given), "given"
    if args.params:
        try:
            d = json.loads(Path(args.params).read_text())
            return tuple(float(d["params"][k]) for k in "abs"), f"from {args.params}"
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise UserError(f"--params {args.params}: cannot read a, b, s from it ({exc}); "
                            f"expected the fit.json written by panto-mj fit") from None
    if args.fit:
        from ..identify.fit import fit
        from ..io.recording import read_recording
        rec = read_recording(source)
        if not args.quiet:
            print("fitting a, b, s to the recording ...", file=sys.stderr, flush=True)
        res = fit([rec], channels=["force", "positions"] if rec.has_positions else ["force"])
        return tuple(float(res.params[k]) for k in "abs"), "fitted to the recording"
    return None


def _rupture_path(args, src):
    """A curve NAME.csv of ``panto-mj reference`` through rupture (NAME.events.json beside it), re-solved."""
    from ._rupture import rupture_path_from_record, rupture_source, states_history
    d = rupture_source(src)
    if d is None:
        return None
    if d.get("solver") == "mujoco":   # simulate's recording: its states file has every point, layers apart
        if any(v is not None for v in (args.a, args.b, args.s, args.params)) or args.fit:
            raise UserError("--a/--b/--s, --params and --fit are for recordings; a MuJoCo run through rupture "
                            "carries its own states (NAME.states.npz)")
        hm = states_history(src, d, args.frames, _parse_lambdas(args.lambdas))
        if hm is None:
            print(f"note: {src} is a MuJoCo recording through rupture without its NAME.states.npz: drawn as a "
                  f"recording, the broken elements are not shown (run panto-mj simulate again to write it)",
                  file=sys.stderr)
        return hm
    if any(v is not None for v in (args.a, args.b, args.s, args.params)) or args.fit:
        raise UserError("--a/--b/--s, --params and --fit are for recordings; a path through rupture carries "
                        "its own stiffnesses (in NAME.events.json)")
    if not args.quiet:
        print(f"re-solving the path through rupture of {src} ({len(d.get('events', []))} events) ...",
              file=sys.stderr, flush=True)
    return rupture_path_from_record(d)


def run(args) -> int:
    from ..viz.render import RenderError, Style, render_history
    size = _parse_size(args.size)
    lams = _parse_lambdas(args.lambdas)
    if args.frames < 1:
        raise UserError(f"--frames {args.frames}: need at least 1 frame")
    src = args.source
    if not src.lstrip().startswith("<") and not Path(src).exists() and not Path(src).with_suffix(".csv").exists():
        raise UserError(f"{src}: no such file; give a model.xml or a recording NAME.csv")
    is_model = Path(src).suffix.lower() == ".xml"
    rupture = None if is_model or src.lstrip().startswith("<") else _rupture_path(args, src)
    st = None if is_model or rupture is not None else _stiffness(args, src)
    if rupture is not None:
        src = rupture
    if is_model and (any(v is not None for v in (args.a, args.b, args.s, args.params)) or args.fit):
        raise UserError("--a/--b/--s, --params and --fit are for recordings; a model.xml carries its own stiffnesses")
    import matplotlib
    if args.cmap not in matplotlib.colormaps:
        raise UserError(f"--cmap {args.cmap!r}: not a matplotlib colour map (try turbo, viridis, inferno)")
    style = Style(cmap=args.cmap, ghost=not args.no_ghost)
    try:
        res = render_history(src, args.out, frames=args.frames, lambdas=lams, size=size, fmt=args.fmt,
                             style=style, stiffness=None if st is None else st[0], u_max=args.u_max,
                             fps=args.fps, progress=not args.quiet,
                             stiffness_from="given" if st is None else st[1])
    except RenderError as exc:
        raise UserError(str(exc)) from None
    fr = res["frames"]
    sec = res["seconds"]
    print(f"rendered {len(fr)} frames {size[0]}x{size[1]} with MUJOCO_GL={res['backend']}: "
          f"states {sec['states']:.2f} s, drawing {sec['render']:.2f} s; colour scale 0 to "
          f"{res['vmax']:.4g} N·mm/mm (strain energy density)")
    print(f"states: {res['source']}")
    if fr:
        print(f"wrote {fr[0]} … {fr[-1].name}" if len(fr) > 1 else f"wrote {fr[0]}")
    if res["montage"]:
        print(f"wrote {res['montage']}")
    if res["animation"]:
        print(f"wrote {res['animation']}")
    return 0
