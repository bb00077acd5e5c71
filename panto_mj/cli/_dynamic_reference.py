"""``panto-mj reference --dynamic``: the reference Newmark integration along a prescribed u(t)."""
from __future__ import annotations

from ._common import UserError, print_table
from ._dynamic import damping_from_args, inertia_from_args, motion_from_args


def run_dynamic(args, model) -> int:
    from ..model.dynamic import with_dynamics
    from ..solve.dynamics import solve_dynamic
    if getattr(args, "pivot_rupture", None) or getattr(args, "fiber_rupture", None):
        raise UserError("--dynamic with rupture is not implemented; drop --pivot-rupture/--fiber-rupture")
    motion = motion_from_args(args)
    model = with_dynamics(model, inertia_from_args(args), damping_from_args(args))
    res = solve_dynamic(model, motion, dt=args.dt, substeps=args.substeps)
    res.write_csv(args.out)
    n = res.n_rows
    show = sorted(set([0, n - 1] + list(range(0, n, max(1, n // 8)))))
    i = model.inertia
    print(f"{model.lattice.describe()}\na = {args.a:g} N/mm, b = {args.b:g} N·mm, s = {args.s:g} N·mm; "
          f"μ = {i.line_density_g_per_mm:g} g/mm, m_p = {i.pivot_mass_g:g} g; α = {args.alpha:g} 1/s, "
          f"β = {args.beta:g} s")
    print(f"Newmark average acceleration: {len(res.log)} steps, {res.newton_loops} Newton loops, "
          f"{res.seconds:.2f} s: {res.status.value}")
    print_table(["t (s)", "u (mm)", "R (N)", "W (N·mm)", "T (N·mm)", "V (N·mm)", "D (N·mm)", "balance"],
                [(res.t_s[k], res.u_mm[k], res.R_N[k], res.work[k], res.kinetic[k], res.stored[k],
                  res.dissipated[k], res.balance[k]) for k in show],
                ["{:.5f}", "{:.4f}", "{:.6f}", "{:.4e}", "{:.4e}", "{:.4e}", "{:.4e}", "{:.2e}"])
    print(f"wrote {args.out}")
    if args.plot:
        from ..viz.dynamics_plots import dynamic_run_figure
        from ..viz.plots import save
        save(dynamic_run_figure(res), args.plot)
        print(f"wrote {args.plot}")
    if not res.ok:
        raise UserError(f"the run stopped early: {res.message} (the CSV holds the rows before it)")
    return 0
