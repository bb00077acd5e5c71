"""Shared options of the dynamic commands (issue 20): mass, damping, the prescribed motion u(t)."""
from __future__ import annotations

from ._common import UserError

PROTOCOLS = ("ramp-and-hold", "harmonic", "sweep")


def add_mass_args(p, damping=True):
    """--line-density, --pivot-mass (g/mm, g) and, with ``damping``, --alpha, --beta."""
    g = p.add_argument_group("mass and damping (docs/guide/dynamics.md)")
    g.add_argument("--line-density", type=float, default=None,
                   help="line density μ of a beam, g/mm (the seed's specimen: 0.00101)")
    g.add_argument("--pivot-mass", type=float, default=0.0,
                   help="point mass m_p of a pivot, g (the seed's specimen: 0.00128; default 0)")
    if damping:
        g.add_argument("--alpha", type=float, default=0.0,
                       help="mass-proportional damping α, 1/s: force α·M·ẋ (default 0)")
        g.add_argument("--beta", type=float, default=0.0,
                       help="Kelvin-Voigt damping β, s: dashpot β·k_i on every spring (default 0)")


def inertia_from_args(args):
    from ..model.inertia import Inertia
    if args.line_density is None:
        raise UserError("give the beam's line density --line-density MU (g/mm; the seed's specimen: 0.00101) "
                        "and the pivot mass --pivot-mass MP (g; 0.00128)")
    return Inertia(args.line_density, args.pivot_mass)


def damping_from_args(args):
    from ..model.inertia import Damping
    return Damping(args.alpha, args.beta)


def add_motion_args(p):
    """--motion CSV or a named --protocol with its parameters."""
    g = p.add_argument_group("prescribed grip motion u(t) (not-a-knot cubic spline through the rows)")
    g.add_argument("--motion", help="CSV with columns t_s,u_mm (s, mm): the grip travel; results at its rows")
    g.add_argument("--protocol", choices=PROTOCOLS, help="a named motion instead of --motion")
    g.add_argument("--amplitude", type=float, default=None,
                   help="ramp-and-hold: final travel; harmonic, sweep: amplitude; mm (default --u-max)")
    g.add_argument("--t-ramp", type=float, default=0.02, help="ramp-and-hold: ramp time, s (default 0.02)")
    g.add_argument("--t-hold", type=float, default=0.02, help="ramp-and-hold: hold time, s (default 0.02)")
    g.add_argument("--frequency", type=float, default=100.0, help="harmonic: frequency, Hz (default 100)")
    g.add_argument("--f0", type=float, default=10.0, help="sweep: start frequency, Hz (default 10)")
    g.add_argument("--f1", type=float, default=1000.0, help="sweep: end frequency, Hz (default 1000)")
    g.add_argument("--duration", type=float, default=0.05, help="harmonic, sweep: duration, s (default 0.05)")
    g.add_argument("--rows-dt", type=float, default=1e-4,
                   help="protocols: time between table rows (the output times), s (default 1e-4)")


def motion_from_args(args):
    from ..model.motion import Motion, harmonic, ramp_and_hold, sine_sweep
    if (args.motion is None) == (args.protocol is None):
        raise UserError("give the grip motion: --motion motion.csv (columns t_s,u_mm) or --protocol "
                        f"{{{','.join(PROTOCOLS)}}}")
    if args.motion is not None:
        return Motion.read_csv(args.motion)
    amp = args.amplitude if args.amplitude is not None else getattr(args, "u_max", 1.0)
    if args.protocol == "ramp-and-hold":
        return ramp_and_hold(amp, args.t_ramp, args.t_hold, args.rows_dt)
    if args.protocol == "harmonic":
        return harmonic(amp, args.frequency, args.duration, args.rows_dt)
    return sine_sweep(amp, args.f0, args.f1, args.duration, args.rows_dt)
