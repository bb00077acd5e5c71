"""``panto-mj fit``: identify a, b, s from recordings (seed paper §3, Eqs. 16–17)."""
from __future__ import annotations

import sys

from ._common import UserError
from ..identify.fit import CHANNELS, fit
from ..io.recording import read_recording
from ._common import dump_json, print_table

NAME = "fit"
HELP = "identify a, b, s from one or more recordings of one specimen, with standard errors"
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
    print(f"wrote {args.out}")
    if args.plot:
        from ..viz.plots import fit_figure, save
        save(fit_figure(res, recs), args.plot)
        print(f"wrote {args.plot}")
    if res.status.value != "converged":
        raise UserError(f"the fit did not converge: {res.message}")
    return 0
