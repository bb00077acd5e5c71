"""``panto-mj sweep``: the reference path on a grid of a, b, s, effect parameters, lattice sizes and tests."""
from __future__ import annotations

import math
from pathlib import Path

from ..identify.grid import GridError, expand, run_grid
from ..model.loading import KINDS, LoadCase, LoadCaseError
from ..parallel.progress import ProgressLine
from ._common import UserError, print_table
from ._executor import add_executor_args, executor_from_args

NAME = "sweep"
HELP = "solve the reference path on a grid of stiffnesses, effect parameters, lattice sizes and tests"
ORDER = 62
EPILOG = ("Every combination is solved (sizes outermost, then tests, then a, b, s, then effect parameters). "
          "Writes DIR/sweep.csv (one row per point: R at λ = 0.5 and 1 in N, energies at λ = 1 in N·mm, "
          "Newton loops, status), DIR/sweep.parquet when pyarrow is installed, DIR/curves.csv (λ, u mm, "
          "R N of every point) and DIR/sweep.png. The table is the same whichever executor ran it. "
          "Example: panto-mj sweep --sizes 6x1,20x3 --s 0.5,2.2,8 --effect grip_compliance "
          "--set k_grip=1,10 --out sw; several tests: --tests bias_extension,shear,point_load,compression "
          "(compression runs the travel as -|u-max|)")


def _floats(text, what):
    try:
        vs = [float(v) for v in str(text).split(",") if v.strip()]
    except ValueError:
        raise UserError(f"{what} {text!r}: give comma-separated numbers, e.g. 1,2.2,4") from None
    if not vs or not all(math.isfinite(v) and v > 0 for v in vs):
        raise UserError(f"{what} {text!r}: need one or more finite values > 0")
    return vs


def _sizes(text):
    out = []
    for tok in str(text).split(","):
        try:
            nx, ny = (int(v) for v in tok.lower().strip().split("x"))
        except ValueError:
            raise UserError(f"--sizes {text!r}: give NXxNY pairs such as 6x1,20x3") from None
        out.append((nx, ny))
    return out


def _tests(args):
    kinds = [k.strip() for k in str(args.tests).split(",") if k.strip()]
    if not kinds:
        raise UserError(f"--tests {args.tests!r}: give one or more of {', '.join(KINDS)}")
    for opt, kind in (("node", "point_load"), ("direction", "point_load"), ("misalignment", "compression")):
        if getattr(args, opt) is not None and kind not in kinds:
            raise UserError(f"--{opt} applies to {kind}, which is not in --tests {args.tests}")
    out = []
    for k in kinds:
        try:
            out.append(LoadCase(k, args.node if k == "point_load" else None,
                                args.direction if k == "point_load" else None,
                                args.misalignment if k == "compression" else None))
        except LoadCaseError as e:
            raise UserError(f"--tests: {e}") from None
    return out


def add_arguments(p):
    p.epilog = EPILOG
    p.add_argument("--sizes", default="6x1", help="lattice sizes NXxNY, comma-separated (default 6x1)")
    p.add_argument("--pitch", type=float, default=13.0, help="pitch p, mm (default 13)")
    p.add_argument("--subdivisions", type=int, default=4, help="links per fiber segment (default 4)")
    p.add_argument("--a", default="6.5", help="axial stiffness values a, N/mm, comma-separated (default 6.5)")
    p.add_argument("--b", default="2.0", help="bending stiffness values b, N·mm (default 2.0)")
    p.add_argument("--s", default="2.2", help="pivot shear stiffness values s, N·mm (default 2.2)")
    p.add_argument("--effect", action="append", default=[], metavar="NAME",
                   help="an elastic effect of panto_mj.model.effects added to every point (repeatable)")
    p.add_argument("--set", action="append", default=[], metavar="PARAM=V1,V2",
                   help="values of an effect parameter, e.g. k_grip=1,10 (repeatable; default: its start)")
    p.add_argument("--tests", default="bias_extension",
                   help=f"tests, comma-separated, of {', '.join(KINDS)} (default bias_extension)")
    p.add_argument("--node", type=int, help="point_load: 1-based main node (default: right edge, smallest |y|)")
    p.add_argument("--direction", type=float, help="point_load: travel direction, degrees from +x (default 90)")
    p.add_argument("--misalignment", type=float,
                   help="compression: angle of the grip travel to x, degrees (default 0)")
    p.add_argument("--points", type=int, default=10, help="increments from λ = 0 to 1 (default 10)")
    p.add_argument("--method", choices=["newton", "riks"], default="newton",
                   help="displacement control (default) or arc length")
    p.add_argument("--u-max", type=float, default=12.0, help="grip travel at λ = 1, mm (default 12)")
    add_executor_args(p)
    p.add_argument("--quiet", action="store_true", help="no progress line on stderr")
    p.add_argument("--out", required=True, help="directory for sweep.csv, curves.csv, sweep.png")


def run(args) -> int:
    from ..model.effects import EFFECTS
    values = {"a": _floats(args.a, "--a"), "b": _floats(args.b, "--b"), "s": _floats(args.s, "--s")}
    effects = [e.strip() for item in args.effect for e in item.split(",") if e.strip()]
    for e in effects:
        if e in EFFECTS:
            for prm in EFFECTS[e].params:
                values.setdefault(prm.name, [float(prm.start)])
    for item in args.set:
        name, sep, vals = item.partition("=")
        if not sep:
            raise UserError(f"--set {item!r}: write PARAM=V1,V2 (e.g. k_grip=1,10)")
        values[name.strip()] = _floats(vals, f"--set {name.strip()}=")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {args.out}: exists and is not a directory")
    try:
        grid = expand(_sizes(args.sizes), values, effects, pitch_mm=args.pitch, subdivisions=args.subdivisions,
                      u_max=args.u_max, points=args.points, method=args.method, tests=_tests(args))
    except GridError as e:
        raise UserError(str(e)) from None
    out.mkdir(parents=True, exist_ok=True)
    with executor_from_args(args) as ex:
        print(f"sweep: {len(grid)} points on {ex.describe()}")
        res = run_grid(grid, ex, None if args.quiet else ProgressLine("sweep"))
    bad = [r for r in res.rows if r["status"] != "converged"]
    tcol = any(r["test"] != "bias_extension" for r in res.rows)     # the test column when it says something
    print_table(["#", "nx", "ny", *(["test"] if tcol else []), *res.names, "R(λ=0.5) (N)", "R(λ=1) (N)", "status"],
                [(r["index"], r["nx"], r["ny"], *([r["test"]] if tcol else []), *(r[k] for k in res.names),
                  r["R_half_N"], r["R_end_N"], r["status"]) for r in res.rows[:40]],
                ["{}", "{}", "{}", *(["{}"] if tcol else []), *(["{:g}"] * len(res.names)), "{:.6g}", "{:.6g}",
                 "{}"])
    if len(res.rows) > 40:
        print(f"… {len(res.rows) - 40} more rows in {out / 'sweep.csv'}")
    print(f"{len(res.rows)} points in {res.seconds:.1f} s, {len(bad)} not converged")
    res.write_csv(out / "sweep.csv")
    res.write_curves(out / "curves.csv")
    wrote = [out / "sweep.csv", out / "curves.csv"]
    if res.write_parquet(out / "sweep.parquet"):
        wrote.append(out / "sweep.parquet")
    from ..viz.plots import save
    from ..viz.sweep_plot import sweep_figure
    save(sweep_figure(res), out / "sweep.png")
    wrote.append(out / "sweep.png")
    for w in wrote:
        print(f"wrote {w}")
    return 0
