"""``panto-mj check``: recover a, b, s from an MJCF twin and compare MuJoCo with the reference solver."""
from __future__ import annotations

import json

from ._common import UserError

NAME = "check"
HELP = ("read an MJCF twin (generated or hand-edited), recover a, b, s, name non-uniform springs, and "
        "compare its MuJoCo path with the reference solver")
ORDER = 22
EPILOG = ("Exit status: 0 when the largest relative R error, node position error and loop gap are "
          "within tolerance, 1 when not (or, with --strict, when a family is not uniform), 2 for "
          "input errors.")


def add_arguments(p):
    p.epilog = EPILOG
    p.add_argument("model", help="MJCF written by `panto-mj generate` (or edited by hand)")
    p.add_argument("--points", type=int, default=20, help="load increments from λ = 0 to 1 (default 20)")
    p.add_argument("--tol-R", type=float, default=1e-4,
                   help="tolerance on max |R_mj − R_ref| / R_ref(λ=1) over λ ≥ 0.1 (default 1e-4)")
    p.add_argument("--tol-xy", type=float, default=0.01, help="tolerance on node positions, mm (default 0.01)")
    p.add_argument("--tol-gap", type=float, default=1e-3, help="tolerance on loop gaps, mm (default 1e-3)")
    p.add_argument("--strict", action="store_true", help="also fail (exit 1) when a family is not uniform")
    p.add_argument("--json", action="store_true", help="print the report as JSON")


def run(args) -> int:
    from ..twin.calibrate import check
    from ..twin.quasistatic import SimOptions
    if args.points < 2:
        raise UserError(f"--points {args.points}: need at least 2 increments")
    for k in ("tol_R", "tol_xy", "tol_gap"):
        if not getattr(args, k) > 0:
            raise UserError(f"--{k.replace('_', '-')} {getattr(args, k)}: must be > 0")
    rep = check(args.model, points=args.points, tol_R_rel=args.tol_R, tol_xy_mm=args.tol_xy,
                tol_gap_mm=args.tol_gap, sim_options=SimOptions())
    if args.json:
        print(json.dumps(rep.to_dict(), indent=2))
    else:
        from ..twin.read import twin_test
        test = twin_test(rep.stiffness.twin)
        if test.kind != "bias_extension":
            print(f"test: {test.label()} (u and R along the test's direction)")
        print(rep.summary())
    ok = rep.passed and (rep.stiffness.uniform or not args.strict)
    return 0 if ok else 1
