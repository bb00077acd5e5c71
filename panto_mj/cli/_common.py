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
