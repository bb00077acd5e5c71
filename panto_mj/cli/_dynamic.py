"""Command-line pieces of the dynamic twin (issue 20): mass flags of ``generate``, ``simulate --dynamic``."""
from __future__ import annotations

import json
from pathlib import Path

from ._common import UserError, print_table

PROTOCOLS = ("ramp-and-hold", "harmonic", "sweep")
INTEGRATORS = ("implicitfast", "euler", "rk4", "implicit", "discrete")


# --------------------------------------------------------------------------- generate
def add_mass_args(p):
    g = p.add_argument_group("dynamics (a twin with mass; then `simulate --dynamic`)")
    g.add_argument("--line-density", type=float, default=None, metavar="MU",
                   help="line density μ of the beams, g/mm (the seed's polyamide specimen: 0.00101); "
                        "writes a dynamic twin: each link a uniform rod of mass μℓ₀ (consistent mass)")
    g.add_argument("--pivot-mass", type=float, default=0.0, metavar="MP",
                   help="point mass m_p of each pivot, g (specimen: 0.00128; default 0)")
    g.add_argument("--alpha", type=float, default=0.0, metavar="A",
                   help="mass-proportional damping α, 1/s (force α·M·ẋ in the ground frame; default 0)")
    g.add_argument("--beta", type=float, default=0.0, metavar="B",
                   help="Kelvin–Voigt damping β, s (dashpot β·k on every spring; default 0)")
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
    g = p.add_argument_group("dynamic run (a twin generated with --line-density)")
    g.add_argument("--dynamic", action="store_true",
                   help="integrate the twin with its mass under the grip motion u(t) of --motion or --protocol")
    g.add_argument("--motion", help="CSV table with columns t_s,u_mm (grip travel, mm, from u = 0); between rows "
                                    "the not-a-knot cubic spline; results at the table's times")
    g.add_argument("--protocol", choices=PROTOCOLS,
                   help="a named motion instead of a table: ramp-and-hold (--amplitude, --t-ramp, --t-hold), "
                        "harmonic (--amplitude, --frequency, --duration), sweep (--amplitude, --f0, --f1, --duration)")
    g.add_argument("--amplitude", type=float, default=1.0, help="protocol amplitude, mm (default 1)")
    g.add_argument("--t-ramp", type=float, default=0.01, help="ramp time, s (default 0.01)")
    g.add_argument("--t-hold", type=float, default=0.03, help="hold time, s (default 0.03)")
    g.add_argument("--frequency", type=float, default=100.0, help="harmonic frequency, Hz (default 100)")
    g.add_argument("--f0", type=float, default=10.0, help="sweep start frequency, Hz (default 10)")
    g.add_argument("--f1", type=float, default=1000.0, help="sweep end frequency, Hz (default 1000)")
    g.add_argument("--duration", type=float, default=0.04, help="harmonic/sweep duration, s (default 0.04)")
    g.add_argument("--dt-table", type=float, default=1e-4, help="protocol table spacing, s (default 1e-4)")
    g.add_argument("--courant", type=float, default=0.4,
                   help="time step as a fraction of the stability limit 2/ω_max from the spectrum (default 0.4: "
                        "R(t) within about 1e-3 of max |R|)")
    g.add_argument("--timestep", type=float, default=None, help="largest time step, s (default: from the spectrum)")
    g.add_argument("--animate", default=None, metavar="OUT.mp4",
                   help="also render the run (energy colouring) to a video or .gif")
    g.add_argument("--slowmo", type=float, default=None,
                   help="slow-motion factor of --animate (default: the run lasts 4 s on screen)")


def motion_from_args(args):
    from ..model import motion as mo
    if args.motion and args.protocol:
        raise UserError("give either --motion (a table) or --protocol, not both")
    try:
        if args.motion:
            if not Path(args.motion).is_file():
                raise UserError(f"--motion {args.motion}: no such file; write a CSV with header t_s,u_mm")
            return mo.Motion.read_csv(args.motion)
        if args.protocol == "ramp-and-hold":
            return mo.ramp_and_hold(args.amplitude, args.t_ramp, args.t_hold, args.dt_table)
        if args.protocol == "harmonic":
            return mo.harmonic(args.amplitude, args.frequency, args.duration, args.dt_table)
        if args.protocol == "sweep":
            return mo.sine_sweep(args.amplitude, args.f0, args.f1, args.duration, args.dt_table)
    except ValueError as exc:
        if isinstance(exc, UserError):
            raise
        raise UserError(str(exc)) from None
    raise UserError("--dynamic needs the grip motion: --motion motion.csv (columns t_s,u_mm) or "
                    f"--protocol {{{','.join(PROTOCOLS)}}}")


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
    _add_mass(paths[0], tw.meta["mass"])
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


def _add_mass(json_path, mass: dict):
    """Write ``specimen.mass`` (g/mm, g) into a recording's JSON (the recording format of issue 20)."""
    p = Path(json_path)
    meta = json.loads(p.read_text())
    meta["specimen"]["mass"] = {"line_density_g_per_mm": float(mass["line_density_g_per_mm"]),
                                "pivot_mass_g": float(mass["pivot_mass_g"])}
    p.write_text(json.dumps(meta, indent=2) + "\n")
