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


def run(args) -> int:
    channels = [c.strip() for c in args.channels.split(",") if c.strip()]
    recs = [read_recording(r) for r in args.recordings]
    kw = {}
    if args.model == "mujoco":
        from ..identify.mujoco_forward import MujocoForward
        kw["forward"] = MujocoForward
    progress = None if args.quiet else (lambda t: print("  " + t, file=sys.stderr, flush=True))
    res = fit(recs, None, channels=channels, young_MPa=args.young, progress=progress, **kw)
    out = res.to_json()
    out["recordings"] = [str(r.path) for r in recs]
    out["model"] = args.model
    dump_json(out, args.out)
    flags = res.identifiability
    rows = [(k, res.params[k], res.stderr[k], res.units[k], "NOT IDENTIFIED" if k in flags else "ok")
            for k in res.names]
    print(f"fit of {len(recs)} recording(s), {res.status.value}: {res.n_solves} forward solves, "
          f"{res.seconds:.1f} s")
    print_table(["param", "value", "std. error", "unit", "identified"], rows,
                ["{}", "{:.5g}", "{:.2g}", "{}", "{}"])
    for k, f in flags.items():
        print(f"{k}: {f['verdict']} ({'; '.join(f['reasons'])}); would be identified by {f['would_identify']}")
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
