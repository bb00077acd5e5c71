"""``panto-mj abacus``: the seed paper's Fig. 12, R(λ) families for swept a, b, s."""
from __future__ import annotations

import sys

import numpy as np

from ..identify.abacus import UNITS, AbacusError, SweepError, sweep
from ._common import UserError
from ._executor import add_executor_args, executor_from_args
from ..model.assembly import Stiffness
from ._common import add_lattice_args, add_path_args, add_stiffness_args, lattice_from_args, print_table

NAME = "abacus"
HELP = ("the abacus of the seed paper (Fig. 12): R(λ) on a log scale for a sweep of one "
        "stiffness (or each in turn), the other two fixed")
ORDER = 30
EPILOG = ("The stiffnesses not being swept keep their base values --a, --b, --s. Progress goes to "
          "stderr; a solve that does not converge stops the command (exit 2) with a message naming "
          "the parameter value.")


def add_arguments(p):
    p.epilog = EPILOG
    p.add_argument("--param", default="all", metavar="a|b|s|all",
                   help="stiffness to sweep: a (axial, N/mm), b (bending, N·mm), s (shear, N·mm), "
                        "a comma list such as a,s, or all (one panel per parameter; default all)")
    p.add_argument("--values", default="1,3,10,30,100", metavar="V1,V2,...",
                   help="comma-separated values of the swept stiffness. They are ABSOLUTE, in the "
                        "parameter's own unit (N/mm for a, N·mm for b and s), and with --param all "
                        "the same list is used for each of a, b and s (default 1,3,10,30,100). "
                        "With --relative they are instead dimensionless multiples of each "
                        "parameter's base value (--a/--b/--s), e.g. --values 0.1,1,10 --relative")
    p.add_argument("--relative", action="store_true",
                   help="read --values as multiples of the base value of each swept parameter")
    add_stiffness_args(p)
    add_lattice_args(p)
    add_path_args(p)
    add_executor_args(p)
    p.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    p.add_argument("--out", required=True, help="PNG (or PDF/SVG) of the abacus to write")
    p.add_argument("--csv", help="CSV of all curves: param,value,lam,u_mm,R_N "
                                 "(value in N/mm for a, N·mm for b and s; u in mm; R in N)")


def run(args) -> int:
    if args.points < 1:
        raise UserError(f"--points {args.points}: need at least 1 increment")
    lat = lattice_from_args(args)
    try:
        base = Stiffness(args.a, args.b, args.s)
    except ValueError as e:  # a non-positive base value
        raise UserError(f"{e}; check --a/--b/--s") from None
    try:
        with executor_from_args(args) as ex:
            ab = sweep(lat, args.param, args.values, base, relative=args.relative,
                       u_max=args.u_max, points=args.points, method=args.method, executor=ex,
                       progress=not args.quiet)
    except AbacusError as e:
        raise UserError(str(e)) from None
    except SweepError as e:
        raise UserError(f"{e} (try more --points, --method newton, or other --values)") from None
    print(f"{lat.describe()}\nbase a = {args.a:g} N/mm, b = {args.b:g} N·mm, s = {args.s:g} N·mm; "
          f"{len(ab.curves)} paths by {args.method} in {ab.seconds:.1f} s")
    print_table(["param", "value", "unit", "R(λ=0.5) (N)", "R(λ=1) (N)"],
                [(c.param, c.value, UNITS[c.param], float(np.interp(0.5, c.lam, c.R)), c.R[-1])
                 for c in ab.curves],
                ["{}", "{:g}", "{}", "{:.6g}", "{:.6g}"])
    from ..viz.plots import abacus_figure, save
    save(abacus_figure(ab), args.out)
    print(f"wrote {args.out}")
    if args.csv:
        ab.write_csv(args.csv)
        print(f"wrote {args.csv}")
    sys.stdout.flush()
    return 0

