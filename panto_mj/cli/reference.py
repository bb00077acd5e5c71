"""``panto-mj reference``: the equilibrium path of the Piola–Hencky model (through rupture if asked)."""
from __future__ import annotations

from ._common import UserError
from ..model.assembly import build_model
from ..solve.reference import solve_path
from ._common import (add_bending_arg, add_lattice_args, add_path_args, add_rupture_args, add_stiffness_args,
                      add_test_args, lattice_from_args, print_table, rupture_criteria_from_args, test_from_args)

NAME = "reference"
HELP = "solve the reference Piola-Hencky model along a test's path (Riks or Newton)"
ORDER = 11


def add_arguments(p):
    add_stiffness_args(p)
    add_lattice_args(p)
    add_path_args(p)
    add_test_args(p)
    add_rupture_args(p)
    add_bending_arg(p)
    p.add_argument("--out", required=True, help="CSV to write (lam,u_mm,R_N,Ea_Nmm,Eb_Nmm,Es_Nmm); with "
                                                "rupture also NAME.events.csv and NAME.events.json")
    p.add_argument("--plot", help="PNG of R-λ and the energy split (with rupture: the sawtooth R-u, events marked, "
                                  "and NAME.broken.png, the sheet after the last event)")
    p.add_argument("--animate", help="with rupture: a GIF going through every increment and event (sawtooth and "
                                     "sheet, broken elements in red)")
    from ._dynamic import add_mass_args, add_motion_args
    g = p.add_argument_group("dynamics (issue 20; docs/guide/dynamics.md)")
    g.add_argument("--dynamic", action="store_true",
                   help="integrate the sheet with its mass along u(t) (Newmark average acceleration); the CSV "
                        "then has t_s,u_mm,R_N and the energies")
    g.add_argument("--dt", type=float, default=None, help="dynamic: largest time step, s (default: the motion's rows)")
    g.add_argument("--substeps", type=int, default=1, help="dynamic: time steps per motion row (default 1)")
    add_mass_args(p)
    add_motion_args(p)


def run(args) -> int:
    if args.points < 1:
        raise UserError(f"--points {args.points}: need at least 1 increment")
    lat = lattice_from_args(args)
    test = test_from_args(args)
    u_max = test.travel_sign * abs(args.u_max) if test.kind == "compression" else args.u_max
    model = build_model(lat, (args.a, args.b, args.s), u_max=u_max, bending=args.bending, test=test)
    if args.dynamic:
        from ._dynamic_reference import run_dynamic
        return run_dynamic(args, model)
    criteria = rupture_criteria_from_args(args)
    if args.animate and not criteria:
        raise UserError("--animate shows a path through rupture: give --pivot-rupture or --fiber-rupture")
    if criteria:
        if test.kind != "bias_extension":
            raise UserError(f"--test {test.kind} with rupture: the path through breaks is implemented for "
                            f"bias extension only; drop --test or the rupture options")
        from ._rupture import run_reference
        return run_reference(args, lat, model, criteria)
    res = solve_path(model, args.points, args.method)
    res.write_csv(args.out)
    show = sorted(set([0, len(res.lam) - 1] + list(range(0, len(res.lam), max(1, len(res.lam) // 5)))))
    head = model.lattice.describe() + ("" if test.kind == "bias_extension" else f"; test {test.label()}")
    print(f"{head}\na = {args.a:g} N/mm, b = {args.b:g} N·mm, s = {args.s:g} N·mm, "
          f"method {args.method}: {res.status.value}, {int(res.iterations.sum())} Newton loops")
    print_table(["λ", "u (mm)", "R (N)", "Ea (N·mm)", "Eb (N·mm)", "Es (N·mm)"],
                [(res.lam[i], res.u_mm[i], res.R[i], res.Ea[i], res.Eb[i], res.Es[i]) for i in show],
                ["{:.3f}", "{:.3f}", "{:.6f}", "{:.6f}", "{:.6f}", "{:.6f}"])
    print(f"wrote {args.out}")
    if args.plot:
        from ..viz.plots import reaction_and_energy, save
        save(reaction_and_energy([(f"a={args.a:g}, b={args.b:g}, s={args.s:g}", res)], res), args.plot)
        print(f"wrote {args.plot}")
    if not res.ok:
        raise UserError(f"the path stopped early: {res.message} (the CSV holds the converged points)")
    return 0
