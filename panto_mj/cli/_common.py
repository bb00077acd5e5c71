"""Argument helpers shared by the subcommands."""
from __future__ import annotations

import json
import sys

from ..model.lattice import Lattice
from ..model.loading import KINDS, LoadCase


class UserError(Exception):
    """A problem with the user's input; its message says how to fix it."""


def add_lattice_args(p):
    g = p.add_argument_group("lattice (shared/recording-format.md)")
    g.add_argument("--nx", type=int, default=6, help="pitches along x, even ≥ 2 (default 6)")
    g.add_argument("--ny", type=int, default=1, help="half-height in pitches, ≥ 1 (default 1)")
    g.add_argument("--pitch", type=float, default=13.0, help="pitch p, mm (default 13)")
    g.add_argument("--subdivisions", type=int, default=4, help="links per fiber segment (default 4)")
    g.add_argument("--fiber-angle", type=float, default=90.0,
                   help="angle α between the fiber families, degrees (default 90: fibers at ±45°)")


def lattice_from_args(args) -> Lattice:
    return Lattice(args.nx, args.ny, args.pitch, args.subdivisions, getattr(args, "fiber_angle", 90.0))


def add_test_args(p):
    """--test and its options (panto_mj.model.loading)."""
    g = p.add_argument_group("test (boundary conditions)")
    g.add_argument("--test", choices=KINDS, default="bias_extension",
                   help="bias_extension (default), shear (right grip along +y), point_load (a pinned "
                        "node moved along --direction, no right grip), compression (bias, u < 0)")
    g.add_argument("--node", type=int, help="point_load: 1-based main node (default: right edge, smallest |y|)")
    g.add_argument("--direction", type=float, help="point_load: travel direction, degrees from +x (default 90)")
    g.add_argument("--misalignment", type=float,
                   help="compression: angle of the grip travel to x, degrees (default 0; an imperfection "
                        "that turns the buckling bifurcation into a limit point)")


def test_from_args(args) -> LoadCase:
    return LoadCase(args.test, args.node, args.direction, args.misalignment)


def add_bending_arg(p, help="bending law: b(1+cos β) of Eq. 1 (default) or ½bδ²"):
    """``--bending {cosine,quadratic}``: the base bending law of the model."""
    p.add_argument("--bending", choices=["cosine", "quadratic"], default="cosine", help=help)


def add_stiffness_args(p, required=False):
    g = p.add_argument_group("stiffnesses")
    g.add_argument("--a", type=float, default=None if required else 6.5, required=required,
                   help="axial stiffness a, N/mm (Eq. 2; best fit 6.5)")
    g.add_argument("--b", type=float, default=None if required else 2.0, required=required,
                   help="bending stiffness b, N·mm (Eq. 1; best fit 2.0)")
    g.add_argument("--s", type=float, default=None if required else 2.2, required=required,
                   help="pivot shear stiffness s, N·mm (Eq. 3; best fit 2.2)")


def _no_negative_zero(text):
    return text[1:] if text.startswith("-") and text.strip("-0.e+") == "" else text


def add_path_args(p):
    """--u-max, --points, --method: the equilibrium path to solve."""
    p.add_argument("--u-max", type=float, default=12.0, help="grip travel at λ = 1, mm (default 12)")
    p.add_argument("--points", type=int, default=20, help="increments from λ = 0 to 1 (default 20)")
    p.add_argument("--method", choices=["riks", "newton"], default="riks",
                   help="arc-length (Eqs. 8-15, default) or displacement-controlled Newton (Eq. 7)")


def print_table(headers, rows, fmt=None, file=None):
    """A plain fixed-width table."""
    file = file or sys.stdout
    fmt = fmt or ["{}"] * len(headers)
    cells = [[_no_negative_zero(f.format(v)) for f, v in zip(fmt, r)] for r in rows]
    w = [max(len(h), *(len(c[i]) for c in cells)) if cells else len(h) for i, h in enumerate(headers)]
    print("  ".join(h.rjust(n) for h, n in zip(headers, w)), file=file)
    for c in cells:
        print("  ".join(v.rjust(n) for v, n in zip(c, w)), file=file)


def dump_json(obj, path=None):
    text = json.dumps(obj, indent=2, sort_keys=False)
    if path is None:
        print(text)
    else:
        with open(path, "w") as fh:
            fh.write(text + "\n")


def add_rupture_args(p):
    """Rupture options (panto_mj.model.rupture): criterion, threshold, distribution, seed, tolerance."""
    g = p.add_argument_group("rupture (pivots and fibers that break; off unless a criterion is given; "
                             "the path is then displacement-controlled, breaks located in u)")
    g.add_argument("--pivot-rupture", choices=["angle", "torque"], default=None,
                   help="pivots break at a shear angle |ψ| (rad) or shear torque (N·mm)")
    g.add_argument("--pivot-threshold", type=float, default=None,
                   help="pivot break value (or Weibull scale): rad for angle, N·mm for torque")
    g.add_argument("--fiber-rupture", choices=["strain", "force"], default=None,
                   help="links break in tension at an axial strain (–) or axial force (N)")
    g.add_argument("--fiber-threshold", type=float, default=None,
                   help="link break value (or Weibull scale): – for strain, N for force")
    g.add_argument("--distribution", choices=["uniform", "weibull", "per_element"], default="uniform",
                   help="same threshold everywhere (default), a Weibull draw per element, or per_element "
                        "values from --thresholds")
    g.add_argument("--thresholds", default=None,
                   help="JSON {\"pivots\": [...], \"links\": [...]}: one threshold per pivot (order of the "
                        "main-node numbering) and/or per link, in the criterion's unit (--distribution per_element)")
    g.add_argument("--weibull-modulus", type=float, default=10.0,
                   help="Weibull modulus m, – (default 10; larger is less scatter)")
    g.add_argument("--seed", type=int, default=0,
                   help="seed of the Weibull draw of the pivots; the fibers use seed + 1 (default 0)")
    g.add_argument("--event-tol", type=float, default=1e-3,
                   help="location tolerance of a break in u, mm (default 1e-3)")


def read_thresholds(args):
    """The per-element thresholds of ``--thresholds FILE.json`` ({"pivots": [...], "links": [...]}), or None."""
    per = None
    if (args.distribution == "per_element") != (args.thresholds is not None):
        raise UserError("--distribution per_element and --thresholds FILE.json go together")
    if args.thresholds is not None:
        try:
            with open(args.thresholds) as fh:
                per = json.load(fh)
        except (OSError, json.JSONDecodeError) as exc:
            raise UserError(f"--thresholds {args.thresholds}: cannot read it as JSON ({exc})") from None
        if not isinstance(per, dict) or not set(per) <= {"pivots", "links"}:
            raise UserError(f"--thresholds {args.thresholds}: expected {{\"pivots\": [...], \"links\": [...]}}")
    return per


def rupture_criteria_from_args(args, per=None) -> list:
    """The PivotRupture/FiberRupture criteria the rupture options ask for (empty: no rupture);
    ``per`` (the thresholds file's content) instead of reading ``--thresholds``."""
    from ..model.rupture import FiberRupture, PivotRupture
    if per is None:
        per = read_thresholds(args)
    out = []
    for k, (which, cls) in enumerate((("pivot", PivotRupture), ("fiber", FiberRupture))):
        crit, thr = getattr(args, f"{which}_rupture"), getattr(args, f"{which}_threshold")
        if crit is None and thr is not None:
            raise UserError(f"--{which}-threshold {thr:g} needs --{which}-rupture (the criterion it belongs to)")
        if crit is None:
            continue
        if per is not None:
            key = "pivots" if which == "pivot" else "links"
            if key not in per:
                raise UserError(f"--thresholds {args.thresholds}: no \"{key}\" list for --{which}-rupture {crit}")
            out.append(cls(crit, distribution="per_element", values=per[key]))
            continue
        if thr is None:
            raise UserError(f"--{which}-rupture {crit} needs --{which}-threshold (the break value)")
        out.append(cls(crit, threshold=thr, distribution=args.distribution, modulus=args.weibull_modulus,
                       seed=args.seed + k))
    if not out and args.distribution != "uniform":
        raise UserError(f"--distribution {args.distribution} needs --pivot-rupture or --fiber-rupture")
    return out
