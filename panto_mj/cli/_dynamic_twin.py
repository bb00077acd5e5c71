"""Command-line pieces of the dynamic MuJoCo twin (issue 20): ``generate`` with mass, ``simulate --dynamic``.

The mass, damping and motion flags are the shared ones of :mod:`panto_mj.cli._dynamic`."""
from __future__ import annotations

from pathlib import Path

from ._common import UserError, print_table
from . import _dynamic as shared

INTEGRATORS = ("implicitfast", "euler", "implicit")     # those of the dynamic driver (panto_mj.twin.dynamic)


# --------------------------------------------------------------------------- generate
def add_mass_args(p):
    shared.add_mass_args(p)
    g = p.add_argument_group("dynamic twin (with --line-density; then `simulate --dynamic`)")
    g.add_argument("--axial-mass", choices=["consistent", "rod"], default="consistent",
                   help="consistent: exact consistent rod mass (midpoint bodies, default); rod: a rigid rod "
                        "on each link body (axial mass lumped at the link's far end, fewer dofs)")
    g.add_argument("--integrator", choices=INTEGRATORS, default="implicitfast",
                   help="MuJoCo integrator of the dynamic twin (default implicitfast: semi-implicit Euler, "
                        "no numerical damping)")


def dynamic_from_args(args):
    """(Inertia, Damping) from the mass flags, or None when ``--line-density`` is not given."""
    from ..model.inertia import Damping, Inertia
    if args.line_density is None:
        for k in ("pivot_mass", "alpha", "beta"):
            if getattr(args, k):
                raise UserError(f"--{k.replace('_', '-')} needs --line-density (a twin with mass)")
        return None
    try:
        return Inertia(args.line_density, args.pivot_mass), Damping(args.alpha, args.beta)
    except ValueError as exc:
        raise UserError(str(exc)) from None


# --------------------------------------------------------------------------- simulate --dynamic
def add_dynamic_args(p):
    shared.add_motion_args(p)
    g = p.add_argument_group("dynamic run (a twin generated with --line-density)")
    g.add_argument("--dynamic", action="store_true",
                   help="integrate the twin with its mass under the grip motion u(t) of --motion or --protocol")
    g.add_argument("--courant", type=float, default=0.4,
                   help="time step as a fraction of the stability limit 2/ω_max from the spectrum (default 0.4: "
                        "R(t) within about 1e-3 of max |R|)")
    g.add_argument("--timestep", type=float, default=None, help="largest time step, s (default: from the spectrum)")
    g.add_argument("--animate", default=None, metavar="OUT.mp4",
                   help="also render the run (energy colouring) to a video or .gif")
    g.add_argument("--slowmo", type=float, default=None,
                   help="slow-motion factor of --animate (default: the run lasts 4 s on screen)")


def motion_from_args(args):
    if args.motion is not None and not Path(args.motion).is_file():
        raise UserError(f"--motion {args.motion}: no such file; write a CSV with header t_s,u_mm")
    if args.protocol is not None and args.amplitude is None:
        args.amplitude = args.u_max if args.u_max is not None else 1.0
    try:
        return shared.motion_from_args(args)
    except ValueError as exc:
        if isinstance(exc, UserError):
            raise
        raise UserError(str(exc)) from None


def run_dynamic(args) -> int:
    from ..io.recording import write_recording
    from ..twin.dynamic import DynTwinOptions, DynTwinStatus, simulate_dynamic
    from ..twin.read import read_twin
    tw = read_twin(args.model)
    if "mass" not in tw.meta:
        raise UserError(f"{args.model}: this twin has no mass; generate it with `panto-mj generate ... "
                        f"--line-density MU --pivot-mass MP [--alpha A --beta B]`")
    motion = motion_from_args(args)
    if not 0 < args.courant < 1:
        raise UserError(f"--courant {args.courant}: the fraction of the stability limit must be in (0, 1)")
    if args.timestep is not None and not args.timestep > 0:
        raise UserError(f"--timestep {args.timestep}: must be > 0 s")
    res = simulate_dynamic(tw, motion, DynTwinOptions(courant=args.courant, timestep_s=args.timestep))
    stem = Path(args.out)
    if stem.suffix in (".csv", ".json"):
        stem = stem.with_suffix("")
    if not stem.parent.exists():
        raise UserError(f"--out {args.out}: directory {stem.parent} does not exist")
    run_csv = stem.with_name(stem.name + ".run.csv")
    res.write_csv(run_csv)
    rec = res.to_recording(f"MuJoCo dynamic simulation of {Path(args.model).name} (panto_mj simulate --dynamic)")
    paths = write_recording(rec, stem)
    mass = tw.meta["mass"]
    dp = tw.meta.get("damping_params") or {}
    print(f"{tw.lattice.describe()}\nμ = {mass['line_density_g_per_mm']:g} g/mm, m_p = {mass['pivot_mass_g']:g} g, "
          f"α = {dp.get('alpha_per_s', 0):g} 1/s, β = {dp.get('beta_s', 0):g} s; {res.integrator}, "
          f"h ≤ {res.timestep_s:.3g} s, {res.steps} steps, {res.seconds:.3f} s: {res.status.value}")
    n = len(res.t_s)
    show = sorted(set([0, n - 1] + list(range(0, n, max(1, n // 10)))))
    print_table(["t (s)", "u (mm)", "R (N)", "kinetic", "stored", "dissipated", "balance (N·mm)"],
                [(res.t_s[k], res.u_mm[k], res.R_N[k], res.kinetic[k], res.stored[k], res.dissipated[k],
                  res.balance[k]) for k in show],
                ["{:.5g}", "{:.5g}", "{:.6g}", "{:.4g}", "{:.4g}", "{:.4g}", "{:.2e}"])
    print("wrote " + ", ".join(str(x) for x in (run_csv, *paths)))
    if args.animate:
        from ..viz.dynamic_animation import animate_dynamic
        path, factor = animate_dynamic(res, args.animate, slowmo=args.slowmo)
        print(f"wrote {path} (slow motion ×{factor:g})")
    if res.status is DynTwinStatus.UNSTABLE:
        raise UserError(res.message)
    return 0
