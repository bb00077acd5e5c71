"""``panto-mj simulate``: quasi-static MuJoCo run of a twin; writes a recording."""
from __future__ import annotations

from pathlib import Path

from ._common import UserError
from ..io.recording import write_recording
from ._common import add_rupture_args, print_table, rupture_criteria_from_args
from ._dynamic_twin import add_dynamic_args, run_dynamic

# defaults of panto_mj.twin.quasistatic.SimOptions (not imported here: it loads MuJoCo)
TOL_N, MAX_STEPS, TAU_S = 1e-6, 500, 3e-5

NAME = "simulate"
HELP = "drive the grip of an MJCF twin quasi-statically in MuJoCo and record u, R, node positions, energies"
ORDER = 21
EPILOG = ("Each point is settled when the static force residual (N; hinge rows divided by the link "
          "length) stays below --tol; the table reports it and the steps spent per point. The "
          "recording NAME.csv/NAME.json follows shared/recording-format.md, with extra columns "
          "Ea_Nmm, Eb_Nmm, Es_Nmm.")


def add_arguments(p):
    p.epilog = EPILOG
    p.add_argument("model", help="MJCF written by `panto-mj generate` (or edited by hand)")
    p.add_argument("--u-max", type=float, default=None,
                   help="grip travel at λ = 1, mm (default: the model's, 12 for the paper)")
    p.add_argument("--points", type=int, default=20, help="load increments from λ = 0 to 1 (default 20)")
    p.add_argument("--tol", type=float, default=TOL_N,
                   help=f"settling tolerance on the static force residual, N (default {TOL_N:g})")
    p.add_argument("--max-steps", type=int, default=MAX_STEPS,
                   help=f"MuJoCo steps allowed per point (default {MAX_STEPS})")
    p.add_argument("--predictor", choices=["quadratic", "secant", "none"], default="quadratic",
                   help="start each point from the quadratic extrapolation of the last three settled "
                        "points (default), the secant of the last two, or just move the grip and let the "
                        "damped model follow")
    p.add_argument("--tau", type=float, default=TAU_S,
                   help=f"per-dof time scale of the damped dynamics, s (default {TAU_S:g})")
    p.add_argument("--twin-dynamics", action="store_true",
                   help="use the tau and zeta the model was generated with (e.g. `generate --dynamics "
                        "spectrum`) instead of --tau and zeta = 1")
    p.add_argument("--progress", dest="progress", action="store_true", default=None,
                   help="progress bar on stderr (default: on for models with > 2000 dofs)")
    p.add_argument("--quiet", dest="progress", action="store_false", help="no progress bar")
    p.add_argument("--out", required=True, help="recording to write: NAME gives NAME.csv and NAME.json "
                                                "(with rupture also NAME.events.csv, NAME.events.json)")
    p.add_argument("--plot", help="PNG of the sawtooth R-u with the events marked (rupture runs)")
    add_rupture_args(p)
    add_dynamic_args(p)


def run(args) -> int:
    if args.dynamic:
        return run_dynamic(args)
    from ..twin.read import read_twin
    from ..twin.quasistatic import SimOptions, SimStatus, simulate
    if args.points < 1:
        raise UserError(f"--points {args.points}: need at least 1 increment")
    if not args.tol > 0:
        raise UserError(f"--tol {args.tol}: the settling tolerance must be > 0 N")
    if args.u_max is not None and args.u_max == 0:
        raise UserError("--u-max 0: the grip must travel (mm)")
    criteria = rupture_criteria_from_args(args)
    if criteria and args.twin_dynamics:
        raise UserError("--twin-dynamics: rupture runs retune tau themselves (--tau); drop one of the two")
    if criteria:
        from ._rupture import run_simulate
        return run_simulate(args, criteria)
    tw = read_twin(args.model)
    progress = args.progress if args.progress is not None else tw.m.nv > 2000
    opts = SimOptions(points=args.points, u_max_mm=args.u_max, tol_N=args.tol, max_steps=args.max_steps,
                      predictor=args.predictor, tau_s=args.tau, progress=progress,
                      twin_dynamics=args.twin_dynamics)
    res = simulate(tw, opts)
    stem = Path(args.out)
    if stem.suffix in (".csv", ".json"):
        stem = stem.with_suffix("")
    rec = res.to_recording(f"MuJoCo quasi-static simulation of {Path(args.model).name} (panto_mj simulate)")
    paths = write_recording(rec, stem)
    print(f"{tw.lattice.describe()}\nMuJoCo: {res.status.value} — {res.message}; {res.steps} steps, "
          f"{res.wall_s:.3f} s")
    print_table(["λ", "u (mm)", "R (N)", "steps", "residual (N)", "gap (mm)", "settled", "mixed", "restarts",
                 "τ (s)", "corrected"],
                [(p.lam, p.u_mm, R, p.steps, p.residual_N, p.gap_mm, "yes" if p.settled else "NO", p.mixed,
                  p.restarts, p.tau_s, "yes" if p.corrected else "") for p, R in zip(res.log, res.R)],
                ["{:.3f}", "{:.4f}", "{:.6g}", "{}", "{:.2e}", "{:.1e}", "{}", "{}", "{}", "{:.0e}", "{}"])
    print("wrote " + ", ".join(str(x) for x in paths))
    if res.status is SimStatus.UNSTABLE:
        raise UserError(res.message)
    return 0 if res.ok else 1
