"""``panto-mj plan``: rank candidate next experiments by the standard errors they are predicted to give."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from ._common import UserError, dump_json, print_table
from ._executor import add_executor_args, executor_from_args

NAME = "plan"
HELP = ("rank candidate next experiments (tests, specimens, u range, channels) by the standard errors they "
        "are predicted to give jointly with a fit (Fisher information; D- or A-optimal)")
ORDER = 32


def _floats(text, what):
    try:
        return tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise UserError(f"--{what} {text!r}: expected comma-separated numbers") from None


def _sizes(text):
    out = []
    for part in text.split(","):
        part = part.strip().lower()
        if not part:
            continue
        try:
            nx, ny = part.split("x")
            out.append((int(nx), int(ny)))
        except ValueError:
            raise UserError(f"--sizes {text!r}: expected NXxNY pairs such as 6x1,6x2,12x2") from None
    return out


def add_arguments(p):
    p.add_argument("fit", help="fit.json written by panto-mj fit")
    p.add_argument("--out", required=True, help="plan.json to write")
    p.add_argument("--criterion", choices=["D", "A"], default="D",
                   help="D: smallest determinant of the predicted covariance (default); A: smallest sum of "
                        "squared relative standard errors")
    p.add_argument("--tests", default="bias_extension,shear,point_load,compression",
                   help="comma-separated test kinds to consider")
    p.add_argument("--sizes", default=None, help="specimens NXxNY, comma-separated (default: the fitted one, "
                                                 "twice as wide, twice as long and wide)")
    p.add_argument("--angles", default="90,60", help="fiber angles, degrees (default 90,60); a and b are "
                                                     "scaled by the link length (Eq. 16)")
    p.add_argument("--u", default="6,12,18", help="largest travel of each candidate, mm (default 6,12,18)")
    p.add_argument("--compression-u", type=float, default=3.0, help="largest compression travel, mm (default 3)")
    p.add_argument("--channels", choices=["both", "force", "positions"], default="both",
                   help="candidates force-only, with pivot positions, or both variants (default)")
    p.add_argument("--sigma-R", type=float, default=None, help="force σ of the candidates, N (default: the fit's)")
    p.add_argument("--sigma-xy", type=float, default=None,
                   help="position σ of the candidates, mm (default: the fit's, else 0.05)")
    p.add_argument("--point-nodes", default=None, help="1-based main nodes for point loads (default: the "
                                                       "right-edge node nearest y = 0 and the last main node)")
    p.add_argument("--directions", default="0,90", help="point-load directions, degrees from +x (default 0,90)")
    p.add_argument("--cycle", action="store_true",
                   help="load-unload cycles (history effects; an elastic fit predicts them like loading)")
    p.add_argument("--du", type=float, default=0.3, help="travel between samples, mm (default 0.3)")
    p.add_argument("--top", type=int, default=12, help="rows of the printed table (default 12)")
    p.add_argument("--plot", help="PNG of the best candidate's predicted information")
    p.add_argument("--validate", type=int, default=0, metavar="K",
                   help="make synthetic recordings of the K best candidates of the fit's link length, fit each "
                        "jointly with the fit's recordings and print obtained against predicted SE")
    add_executor_args(p)


def run(args) -> int:
    from ..identify.design import candidates, fit_state, plan, validate
    from ..model.lattice import Lattice
    try:
        fj = json.loads(Path(args.fit).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise UserError(f"{args.fit}: cannot read a fit.json ({exc})") from None
    if fj.get("format") != "panto-fit/1":
        raise UserError(f"{args.fit}: not a fit.json of panto-mj fit (format {fj.get('format')!r})")
    spec, params, names, log, info, sig = fit_state(fj)
    lat = Lattice(**fj["per_recording"][0]["specimen"])
    sR = args.sigma_R if args.sigma_R is not None else float(sig.get("R_N", 0.002))
    sxy = args.sigma_xy if args.sigma_xy is not None else float(sig.get("xy_mm", 0.05))
    for nm, v in (("--sigma-R", sR), ("--sigma-xy", sxy), ("--du", args.du)):
        if not v > 0:
            raise UserError(f"{nm} {v}: expected a positive number")
    pos = {"both": (False, True), "force": (False,), "positions": (True,)}[args.channels]
    nodes = None if args.point_nodes is None else [int(v) for v in _floats(args.point_nodes, "point-nodes")]
    cs = candidates(lat, tests=tuple(t.strip() for t in args.tests.split(",") if t.strip()),
                    sizes=None if args.sizes is None else _sizes(args.sizes), angles=_floats(args.angles, "angles"),
                    u_max=_floats(args.u, "u"), positions=pos, sigma_R=sR, sigma_xy=sxy, point_nodes=nodes,
                    directions=_floats(args.directions, "directions"), compression_u=args.compression_u,
                    cycle=args.cycle, du_mm=args.du)
    ex = executor_from_args(args) if (args.jobs or args.scheduler) else None
    res = plan(cs, fit_json=fj, criterion=args.criterion, executor=ex)
    out = res.to_json()
    print(f"{len(res.ranked)} candidates ranked ({len(res.skipped)} could not be solved) from "
          f"{res.n_solves} solves in {res.seconds:.1f} s on {res.executor}; {out['criterion_text']}")
    head = ["#", "candidate"] + [f"SE {n} ({res.units[n]})" for n in names] + ["gain"]
    rows = [["now", "the fit's recordings"] + [f"{res.current_stderr[n]:.3g}" for n in names] + ["1"]]
    for r in res.ranked[:args.top]:
        rows.append([str(r["rank"]), r["description"]] + [f"{r['predicted_stderr'][n]:.3g}" for n in names]
                    + [f"{r['gain']:.3g}"])
    print_table(head, rows)
    if res.skipped:
        print(f"skipped {len(res.skipped)} candidate(s) (no equilibrium path or sensitivities), e.g. "
              f"{res.skipped[0]['description']}: {res.skipped[0]['why']}", file=sys.stderr)
    if args.validate:
        from ..io.recording import read_recording
        from ..identify.fit import fit
        recs = [read_recording(r) for r in fj.get("recordings", [])]
        if not recs:
            raise UserError(f"{args.fit} lists no recordings: --validate needs them")
        base = fit(recs, start={k: params[k] for k in names})
        vrows = validate(recs, base, res, top=args.validate)
        out["validation"] = vrows
        print("validation (synthetic recordings of the best candidates, fitted jointly with the fit's):")
        print_table(["#", "candidate"] + [f"SE {n} obtained/predicted" for n in names],
                    [[str(v["rank"]), v["description"]] + [f"{v['ratio'][n]:.3f}" for n in names] for v in vrows])
    dump_json(out, args.out)
    print(f"wrote {args.out}")
    if args.plot and res.ranked:
        from ..viz.profile_plot import information_figure
        import matplotlib.pyplot as plt
        best = res.ranked[0]
        rel0 = [res.current_stderr[n] / abs(params[n]) for n in names]
        fig = information_figure(names, rel0, [best["predicted_relative_stderr"][n] for n in names], best["_info"],
                                 title=f"best: {best['description']}")
        fig.savefig(args.plot, dpi=110)
        plt.close(fig)
        print(f"wrote {args.plot}")
    return 0
