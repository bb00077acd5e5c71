"""``panto-mj montage``: the deformed specimens of several tests of one material in one picture."""
from __future__ import annotations

from pathlib import Path

from ._common import UserError

NAME = "montage"
HELP = "render the final deformed state of several recordings (or models) in one picture, one colour scale"
ORDER = 41


def add_arguments(p):
    p.add_argument("sources", nargs="+", help="recordings NAME.csv (or model.xml files)")
    p.add_argument("--out", required=True, help="PNG to write")
    p.add_argument("--width", type=int, default=1280, help="image width, pixels (default 1280)")
    p.add_argument("--params", help="a fit.json of panto-mj fit: a, b, s for the points a camera did not see")


def run(args) -> int:
    import json
    from PIL import Image
    from ..io.recording import read_recording
    from ..viz.render import RenderError
    from ..viz.montage_tests import render_test_montage
    if not 256 <= args.width <= 8192:
        raise UserError(f"--width {args.width}: must be between 256 and 8192 pixels")
    st = None
    if args.params:
        try:
            d = json.loads(Path(args.params).read_text())
            st = tuple(float(d["params"][k]) for k in "abs")
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise UserError(f"--params {args.params}: cannot read a, b, s from it ({exc})") from None
    srcs = [s if s.lower().endswith(".xml") else read_recording(s) for s in args.sources]
    try:
        img = render_test_montage(srcs, width=args.width, stiffness=st)
    except RenderError as exc:
        raise UserError(str(exc)) from None
    Image.fromarray(img).save(args.out)
    print(f"wrote {args.out} ({len(srcs)} panels)")
    return 0
