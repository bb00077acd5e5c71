"""``panto-mj fit``: identify a, b, s from recordings (seed paper §3, Eqs. 16–17)."""
from __future__ import annotations

import sys

import numpy as np

from ._common import UserError
from ..identify.fit import CHANNELS, fit
from ..io.recording import read_recording
from ._common import dump_json, print_table

NAME = "fit"
HELP = ("identify a, b, s from one or more recordings of one material (any tests and specimens of one "
        "link length), with standard errors")
ORDER = 31


def add_arguments(p):
    p.add_argument("recordings", nargs="+", help="NAME.csv (or NAME.json, or NAME) of each recording")
    p.add_argument("--model", choices=["reference", "mujoco"], default="reference",
                   help="forward model: the reference solver (default) or the MuJoCo twin")
    p.add_argument("--channels", default=",".join(CHANNELS),
                   help="comma-separated channels to fit: force, positions (default both, when present)")
    p.add_argument("--young", type=float, default=1700.0, help="Y for the Eq. 16 start, MPa (default 1700)")
    p.add_argument("--out", required=True, help="fit.json to write")
    p.add_argument("--plot", help="PNG of data against fit, with residuals, per channel")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--no-intervals", dest="intervals", action="store_false",
                   help="skip the profile-likelihood intervals (only the linearised standard errors)")
    p.add_argument("--profiles", metavar="DIR", help="plot each parameter's profile likelihood into DIR")
    from ._executor import add_executor_args
    add_executor_args(p, "worker processes for the profiles (default: one per profile side, up to the CPUs)")


def run(args) -> int:
    channels = [c.strip() for c in args.channels.split(",") if c.strip()]
    recs = [read_recording(r) for r in args.recordings]
    kw = {}
    if args.model == "mujoco":
        from ..identify.mujoco_forward import MujocoForward
        kw["forward"] = MujocoForward
    progress = None if args.quiet else (lambda t: print("  " + t, file=sys.stderr, flush=True))
    res = fit(recs, None, channels=channels, young_MPa=args.young, progress=progress, **kw)
    prof = None
    if args.intervals or args.profiles:
        from ..identify.profile import attach_intervals, profile_intervals
        from ._executor import executor_from_args
        ex = executor_from_args(args) if (args.jobs or args.scheduler) else None
        prof = profile_intervals(recs, res, forward=kw.get("forward", _reference()), executor=ex)
        attach_intervals(res, prof)
    out = res.to_json()
    if prof is not None:
        out["profile"] = prof.to_json()
        # what to quote: the estimate where the 95 % profile interval closes, else its bound and flat region
        out["reported"] = {k: (res.params[k] if p.identified else
                               {"bound_95": p.text("95"), "flat_region_68": p.flat_region("68"),
                                "why": p.summary()["why"]}) for k, p in prof.profiles.items()}
    out["recordings"] = [str(r.path) for r in recs]
    out["model"] = args.model
    dump_json(out, args.out)
    flags = res.identifiability
    print(f"fit of {len(recs)} recording(s), {res.status.value}: {res.n_solves} forward solves, "
          f"{res.seconds:.1f} s")
    # the table of the fit; a parameter whose 95 % profile interval is open shows that bound, not a number
    shown = {k: (f"{res.params[k]:.5g}" if prof is None or prof.profiles[k].identified
                 else prof.profiles[k].text("95")) for k in res.names}
    ok = {k: k not in flags and (prof is None or prof.profiles[k].identified) for k in res.names}
    rows = [(k, shown[k], res.stderr[k], res.units[k], "ok" if ok[k] else "NOT IDENTIFIED") for k in res.names]
    print_table(["param", "value", "std. error", "unit", "identified"], rows,
                ["{}", "{}", "{:.2g}", "{}", "{}"])
    if prof is not None:
        _interval_table(res, prof)
    for k, f in flags.items():
        print(f"{k}: {f['verdict']} ({'; '.join(f['reasons'])}); {f.get('advice') or 'would be identified by ' + f['would_identify']}")
    if args.profiles:
        from ..viz.profile_plot import write_profiles
        for w in write_profiles(prof, args.profiles):
            print(f"wrote {w}")
    print("residual RMS: " + ", ".join(f"{k} {v:.4g}" for k, v in res.rms.items())
          + (f"; chi2/dof {res.chi2_dof:.3f}" if res.chi2_dof is not None else "; sigma estimated from the fit"))
    if res.numerical_warnings:
        from ..errors import NumericalWarnings
        nw = NumericalWarnings()
        nw.merge(res.numerical_warnings)
        print(nw.summary(), file=sys.stderr)
    if len(recs) > 1:
        _report_joint(res, recs)
    print(f"wrote {args.out}")
    if args.plot:
        from ..viz.plots import fit_figure, save
        save(fit_figure(res, recs), args.plot)
        print(f"wrote {args.plot}")
    if res.status.value != "converged":
        raise UserError(f"the fit did not converge: {res.message}")
    return 0


def _reference():
    from ..identify.forward import Forward
    return Forward


def _fmt_interval(lo, hi):
    a = "-∞" if lo is None else f"{lo:.4g}"
    b = "∞" if hi is None else f"{hi:.4g}"
    return f"[{a}, {b}]"


def _interval_table(res, prof):
    """Linearised SE beside the 68 % and 95 % profile-likelihood intervals."""
    rows = [(k, f"{res.stderr[k]:.2g}", _fmt_interval(*prof.profiles[k].interval["68"]),
             _fmt_interval(*prof.profiles[k].interval["95"]), res.units[k]) for k in res.names]
    print("profile-likelihood intervals:")
    print_table(["param", "lin. SE", "68 % profile", "95 % profile", "unit"], rows)
    stat = ("Δχ² ≤ χ²₁ quantile (σ known)" if prof.statistic == "chi2" else
            f"scaled profile Δχ²/(χ²_min/(n−p)) ≤ F(1, n−p) quantile (σ estimated, n = {prof.n})")
    print(f"profile intervals: {stat}; thresholds " +
          ", ".join(f"{lv} % {t:.3f}" for lv, t in prof.thresholds.items()) + f"; {prof.seconds:.1f} s on "
          f"{prof.executor}; an open side (±∞) means the profile stays below the threshold up to the "
          f"parameter's bound")
    for k, p in prof.profiles.items():
        if not p.identified:
            lo, hi = p.flat_region("68")
            print(f"{k}: {p.text('95')} (95 %); not a point estimate: any value in the flat region "
                  f"{_fmt_interval(lo, hi)} {p.unit} fits within Δ ≤ {prof.thresholds['68']:.2f}, so the fitted "
                  f"{res.params[k]:.4g} is only where the optimiser stopped")
        if p.note():
            print(f"{k}: {p.note()}")
    if prof.lower_minimum is not None:
        print(f"note: a profile found χ² = {prof.lower_minimum:.6g} below the fit's {res.chi2:.6g}; the intervals "
              f"are measured from that lower minimum")


def _report_joint(res, recs):
    """Per recording: its test and residuals; SE and largest |correlation| alone vs joint."""
    from pathlib import Path
    names = [Path(str(r.path)).name if r.path is not None else f"rec{i + 1}" for i, r in enumerate(recs)]
    rows = []
    for nm, row in zip(names, res.per_recording()):
        sp = row["specimen"]
        rms = ", ".join(f"{k} {v:.3g}" for k, v in row["rms"].items())
        rows.append((nm, row["test"], f"{sp['nx']}x{sp['ny']}", rms))
    print("per recording (joint parameters):")
    print_table(["recording", "test", "lattice", "residual RMS"], rows)
    head = ["param"] + [f"SE alone: {n}" for n in names] + ["SE joint"]
    table = []
    for k in res.names:
        table.append([k] + [("-" if sg is None else f"{sg['stderr'][k]:.2g}") for sg in res.single]
                     + [f"{res.stderr[k]:.2g}"])

    def maxcorr(c):
        iu = np.triu_indices(len(c), 1)
        return "-" if len(iu[0]) == 0 or not np.all(np.isfinite(c)) else f"{np.max(np.abs(c[iu])):.4f}"
    table.append(["max|corr|"] + [("-" if sg is None else maxcorr(sg["corr"])) for sg in res.single]
                 + [maxcorr(res.corr)])
    print("standard errors, each recording alone (linearised at the joint fit) vs joint:")
    print_table(head, table)
