"""``panto-mj stiffness``: Eq. 16 estimates of a, b, s from the material."""
from __future__ import annotations

from ..model.estimates import eq16
from ._common import add_lattice_args, dump_json, lattice_from_args, print_table

NAME = "stiffness"
HELP = "Eq. 16 estimates of a (N/mm), b and s (N·mm) from Young's modulus and the section"
ORDER = 10


def add_arguments(p):
    p.add_argument("--young", type=float, default=1700.0, help="Young's modulus Y, MPa (default 1700)")
    p.add_argument("--poisson", type=float, default=0.4, help="Poisson's ratio ν (default 0.4)")
    p.add_argument("--section", type=float, default=1.0, help="square beam side, mm (default 1)")
    p.add_argument("--pivot-diameter", type=float, default=0.9, help="pivot diameter, mm (default 0.9)")
    p.add_argument("--pivot-height", type=float, default=2.0, help="pivot height, mm (default 2)")
    p.add_argument("--json", action="store_true", help="print JSON only")
    add_lattice_args(p)


def run(args) -> int:
    lat = lattice_from_args(args)
    k = eq16(args.young, args.poisson, lat, section_mm=args.section,
             pivot_diameter_mm=args.pivot_diameter, pivot_height_mm=args.pivot_height)
    out = {"a_N_per_mm": round(k.a, 6), "b_Nmm": round(k.b, 6), "s_Nmm": round(k.s, 6)}
    if args.json:
        dump_json(out)
    else:
        print(f"Eq. 16 for Y = {args.young:g} MPa, ν = {args.poisson:g}, link ℓ = {lat.link_length_mm:.4g} mm:")
        print_table(["a (N/mm)", "b (N·mm)", "s (N·mm)"], [(k.a, k.b, k.s)], ["{:.4g}"] * 3)
    return 0
