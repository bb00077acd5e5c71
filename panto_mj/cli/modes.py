"""``panto-mj modes``: eigenfrequencies and mode shapes of the sheet with its mass (issue 20)."""
from __future__ import annotations

import numpy as np

from ._common import (UserError, add_bending_arg, add_lattice_args, add_stiffness_args, add_test_args, dump_json,
                      lattice_from_args, print_table, test_from_args)
from ._dynamic import add_mass_args, damping_from_args, inertia_from_args

NAME = "modes"
HELP = "eigenfrequencies (Hz) and mode shapes of the sheet at rest or stretched (K φ = ω² M φ)"
ORDER = 12


def add_arguments(p):
    add_stiffness_args(p)
    add_lattice_args(p)
    add_test_args(p)
    add_mass_args(p)
    add_bending_arg(p)
    p.add_argument("--at-u", type=float, default=0.0,
                   help="grip travel of the equilibrium the modes are taken at, mm (default 0: at rest)")
    p.add_argument("--count", type=int, default=10, help="number of modes (default 10)")
    p.add_argument("--out", required=True, help="modes.json to write (frequencies_Hz ascending, mode shapes)")
    p.add_argument("--montage", help="PNG of the mode shapes rendered with MuJoCo (offscreen, MUJOCO_GL=egl)")
    p.add_argument("--montage-count", type=int, default=6, help="modes in the montage (default 6)")
    p.add_argument("--path-plot", help="PNG of the lowest frequencies along the quasi-static path 0 → --path-u")
    p.add_argument("--path-u", type=float, default=12.0, help="end of the path of --path-plot, mm (default 12)")
    p.add_argument("--path-points", type=int, default=13, help="equilibria on that path (default 13)")


def run(args) -> int:
    from ..model.assembly import build_model
    from ..model.dynamic import with_dynamics
    from ..solve.modes import modes, modes_along_path
    if args.count < 1:
        raise UserError(f"--count {args.count}: ask for at least one mode")
    lat = lattice_from_args(args)
    test = test_from_args(args)
    u_max = args.at_u if args.at_u != 0 else (args.path_u or 12.0)
    model = build_model(lat, (args.a, args.b, args.s), u_max=u_max, bending=args.bending, test=test)
    model = with_dynamics(model, inertia_from_args(args), damping_from_args(args))
    if args.count > model.n:
        raise UserError(f"--count {args.count}: the model has {model.n} free dofs")
    res = modes(model, args.count, args.at_u)
    out = res.to_json(model)
    out.update({"specimen": lat.spec(), "test": test.label(), "stiffness": {"a": args.a, "b": args.b, "s": args.s},
                "mass": model.inertia.to_json(), "damping": {"alpha": args.alpha, "beta": args.beta},
                "dofs": model.n})
    dump_json(out, args.out)
    print(f"{lat.describe()}; μ = {args.line_density:g} g/mm, m_p = {args.pivot_mass:g} g; at u = {args.at_u:g} mm "
          f"({res.method}, {res.seconds:.2f} s): {res.status.value}")
    rows = [(k + 1, f, "-" if res.damping_ratio is None else f"{res.damping_ratio[k]:.4g}")
            for k, f in enumerate(res.frequencies_Hz)]
    print_table(["mode", "f (Hz)", "damping ratio"], rows, ["{}", "{:.6g}", "{}"])
    print(f"wrote {args.out}")
    if args.montage:
        from PIL import Image
        from ..viz.dynamics_plots import mode_montage
        from ..viz.gl import RenderError
        try:
            img = mode_montage(model, res, args.montage_count)
        except RenderError as exc:
            raise UserError(str(exc)) from None
        Image.fromarray(img).save(args.montage)
        print(f"wrote {args.montage}")
    if args.path_plot:
        from ..viz.dynamics_plots import frequencies_figure
        from ..viz.plots import save
        us = np.linspace(0.0, args.path_u, max(2, args.path_points))
        pm = model.replace(u_max=args.path_u or 12.0)
        u, F = modes_along_path(pm, us, min(6, args.count))
        save(frequencies_figure(u, F), args.path_plot)
        print(f"wrote {args.path_plot}")
        print_table(["u (mm)"] + [f"f{k + 1} (Hz)" for k in range(F.shape[1])],
                    [(ui, *fi) for ui, fi in zip(u, F)], ["{:.3f}"] + ["{:.5g}"] * F.shape[1])
    if res.status.value != "converged":
        raise UserError("the equilibrium is unstable (a negative ω²): the sheet has buckled or passed a limit point")
    return 0
