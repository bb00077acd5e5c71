"""``panto-mj paper``: the main job on the seed paper's specimen.

Stages run in order and each writes into ``--out``; later features add a
stage to :data:`STAGES`.  Every stage reports what it wrote.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

from ..model.estimates import eq16
from ..model.lattice import paper_specimen
from ..model.assembly import Stiffness, build_model
from ..solve.reference import solve_path
from ._common import print_table

NAME = "paper"
HELP = "the main job: reproduce the seed paper on its specimen (estimates, curves, plots, summary)"
ORDER = 1

BEST_FIT = Stiffness(6.5, 2.0, 2.2)


def add_arguments(p):
    p.add_argument("--out", default="paper_out", help="output folder (default ./paper_out)")
    p.add_argument("--points", type=int, default=50, help="path increments per curve (default 50)")
    p.add_argument("--skip", default="", help="comma-separated stages to skip")


def stage_reference(out: Path, ctx: dict) -> list[str]:
    """Eq. 16 estimates (Y = 1700 and 85.53 MPa) and the best-fit set, solved by arc-length."""
    from ..viz.plots import reaction_and_energy, save
    lat = paper_specimen()
    sets = {"eq16_Y1700": eq16(1700.0, 0.4, lat), "eq16_Y85.53": eq16(85.53, 0.4, lat),
            "best_fit": BEST_FIT}
    rows, curves, wrote, summary = [], [], [], {}
    for name, k in sets.items():
        t0 = time.perf_counter()
        res = solve_path(build_model(lat, k), ctx["points"], "riks", raise_on_failure=True)
        dt = time.perf_counter() - t0
        path = out / f"curve_{name}.csv"
        res.write_csv(path)
        wrote.append(str(path))
        curves.append((f"{name}: a={k.a:.4g}, b={k.b:.4g}, s={k.s:.4g}", res))
        rows.append((name, k.a, k.b, k.s, res.R[len(res.R) // 2], res.R[-1], res.Ea[-1], res.Eb[-1],
                     res.Es[-1], dt))
        summary[name] = {"a_N_per_mm": k.a, "b_Nmm": k.b, "s_Nmm": k.s, "R_lam1_N": float(res.R[-1]),
                         "R_lam05_N": float(res.R[len(res.R) // 2]), "Ea_lam1_Nmm": float(res.Ea[-1]),
                         "Eb_lam1_Nmm": float(res.Eb[-1]), "Es_lam1_Nmm": float(res.Es[-1]),
                         "newton_loops": int(res.iterations.sum()), "seconds": dt}
        ctx.setdefault("results", {})[name] = res
    wrote.append(save(reaction_and_energy(curves[2:], curves[2][1], "best fit (paper Figs. 13-14)"),
                      out / "best_fit.png"))
    wrote.append(save(reaction_and_energy(curves), out / "estimates_vs_best_fit.png"))
    print("reference paths of the paper specimen (6x1, p = 13 mm, 4 links/segment, u_max = 12 mm):")
    print_table(["set", "a N/mm", "b N·mm", "s N·mm", "R(0.5) N", "R(1) N", "Ea(1)", "Eb(1)", "Es(1)", "s"],
                rows, ["{}", "{:.4g}", "{:.4g}", "{:.4g}", "{:.5f}", "{:.5f}", "{:.4f}", "{:.4f}", "{:.4f}",
                       "{:.2f}"])
    ctx["summary"]["reference"] = summary
    return [str(w) for w in wrote]


def stage_fit(out: Path, ctx: dict) -> list[str]:
    """Identification of a, b, s on the shipped paper-like recording (truth 6.5, 2.0, 2.2)."""
    from ..io.datafiles import data_dir
    from ..identify.fit import fit
    from ..viz.plots import fit_figure, save
    from ..io.recording import read_recording
    rec = read_recording(data_dir() / "paper_like")
    res = fit([rec])
    from ..identify.profile import attach_intervals, profile_intervals
    prof = profile_intervals([rec], res)
    attach_intervals(res, prof)
    dump = res.to_json()
    dump["profile"] = prof.to_json()
    dump["recording"] = str(rec.path)
    (out / "fit.json").write_text(json.dumps(dump, indent=2) + "\n")
    png = save(fit_figure(res, [rec], title="paper-like recording"), out / "fit.png")
    truth = {"a": BEST_FIT.a, "b": BEST_FIT.b, "s": BEST_FIT.s}
    print(f"identification on {rec.path.name} (force + pivot positions, σ 0.002 N / 0.05 mm): "
          f"{res.n_solves} forward solves, {res.seconds:.1f} s, χ²/dof {res.chi2_dof:.3f}")
    print_table(["param", "true", "estimate", "std. error", "error/σ", "95 % profile interval", "unit"],
                [(k, truth[k], res.params[k], res.stderr[k], (res.params[k] - truth[k]) / res.stderr[k],
                  prof.profiles[k].text("95"), res.units[k]) for k in ("a", "b", "s")],
                ["{}", "{:.4g}", "{:.4g}", "{:.2g}", "{:+.1f}", "{}", "{}"])
    ctx["summary"]["fit"] = {"params": res.params, "stderr": res.stderr, "intervals": res.intervals, "truth": truth,
                             "chi2_dof": res.chi2_dof, "seconds": res.seconds}
    return [str(out / "fit.json"), str(png)]


def stage_render(out: Path, ctx: dict) -> list[str]:
    """The rendered deformation history of the best-fit path (Fig. 15 analogue)."""
    from ..viz.render import paper_stage
    return [str(w) for w in (paper_stage(out, ctx) or [])]


def stage_diagnose(out: Path, ctx: dict) -> list[str]:
    """One blind diagnosis of a concealed recording, with its plots and the improved MJCF."""
    from ..io.datafiles import data_dir
    from ..discover.diagnose import diagnose
    from ..io.recording import read_recording
    from .diagnose import write_outputs
    rec = read_recording(data_dir() / "concealed" / "rec_10")
    diag = diagnose([rec])
    d = out / "diagnosis"
    d.mkdir(exist_ok=True)
    wrote = write_outputs(diag, d, None)
    (d / "report.json").write_text(json.dumps(diag.report, indent=2, default=str) + "\n")
    print(f"diagnosis of concealed {rec.path.name}: verdict {diag.report['verdict']} ({diag.seconds:.0f} s)")
    print(diag.report["explanation"])
    ctx["summary"]["diagnosis"] = {"recording": rec.path.name, "verdict": diag.report["verdict"],
                                   "seconds": diag.seconds}
    return wrote + [str(d / "report.json")]


STAGES = [("reference", stage_reference), ("fit", stage_fit), ("render", stage_render),
          ("diagnose", stage_diagnose)]


def run(args) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    skip = {s.strip() for s in args.skip.split(",") if s.strip()}
    ctx = {"points": args.points, "summary": {}}
    for name, stage in STAGES:
        if name in skip:
            continue
        print(f"\n== {name} ==")
        for w in stage(out, ctx):
            print(f"wrote {w}")
    with open(out / "summary.json", "w") as fh:
        json.dump(ctx["summary"], fh, indent=2)
    print(f"\nwrote {out / 'summary.json'}")
    return 0
