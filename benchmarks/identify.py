"""Profile-likelihood intervals and experiment design: wall times and the check of the predicted SE.

    python benchmarks/identify.py [--jobs 2] [--json out.json] [--skip profile12,validate]

Rows (targets of issue 23):

* ``profile specimen``: profiles of a, b, s of the fit of data/paper_like (6x1, force + 7 pivots,
  200 samples), every parameter side one executor task — target ≤ 10 s;
* ``profile 12x2``: the same on a synthetic transverse point load of a 12x2 sheet (right-edge node
  nearest y = 0 pulled along +y to 12 mm, 41 samples, force σ 0.002 N, pivots at σ 0.05 mm) — ≤ 60 s;
* ``plan specimen``: ``identify.design.plan`` of the default candidate set on the fit of data/paper_like
  (≥ 50 candidates) — ≤ 60 s;
* ``validate``: the three best candidates of the fit's link length, recorded synthetically and fitted
  jointly with data/paper_like: obtained / predicted SE per parameter — target within 25 %.

Times are wall-clock on whatever the machine is doing; the table says the executor used.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
ROOT = _HERE.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from panto_mj.identify.design import candidates, plan, validate  # noqa: E402
from panto_mj.identify.fit import fit  # noqa: E402
from panto_mj.identify.profile import profile_intervals  # noqa: E402
from panto_mj.identify.synthetic import synthetic_recording  # noqa: E402
from panto_mj.io.recording import read_recording  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.loading import LoadCase  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402

TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}


def _profile_row(name, rec, jobs, target):
    res = fit([rec])
    t = time.perf_counter()
    prof = profile_intervals([rec], res, jobs=jobs)
    dt = time.perf_counter() - t
    return {"row": name, "seconds": round(dt, 2), "target_s": target, "executor": prof.executor,
            "minimisations": sum(p.n_minimisations for p in prof.profiles.values()),
            "fit_seconds": round(res.seconds, 2),
            "intervals": {k: p.text("95") for k, p in prof.profiles.items()},
            "lin_se": {k: float(res.stderr[k]) for k in res.names}}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", default=None, help="write the rows here")
    ap.add_argument("--skip", default="", help="comma-separated rows to skip: profile, profile12, plan, validate")
    args = ap.parse_args()
    skip = {s.strip() for s in args.skip.split(",") if s.strip()}
    rec = read_recording(ROOT / "data" / "paper_like")
    rows = []
    if "profile" not in skip:
        rows.append(_profile_row("profile specimen", rec, args.jobs, 10))
    if "profile12" not in skip:
        lat = Lattice(12, 2, 13.0, 4)
        r12 = synthetic_recording(ModelSpec(lat, test=LoadCase("point_load")), TRUTH, np.linspace(0, 12, 41),
                                  seed=12, sigma_R=0.002, sigma_xy=0.05)
        rows.append(_profile_row("profile 12x2", r12, args.jobs, 60))
    pl = None
    if not {"plan", "validate"} <= skip:
        res = fit([rec])
        cs = candidates(rec.lattice)
        t = time.perf_counter()
        pl = plan(cs, result=res, jobs=args.jobs)
        dt = time.perf_counter() - t
        rows.append({"row": "plan specimen", "seconds": round(dt, 2), "target_s": 60, "executor": pl.executor,
                     "candidates": len(cs), "ranked": len(pl.ranked), "solves": pl.n_solves,
                     "best": pl.ranked[0]["description"]})
    if "validate" not in skip and pl is not None:
        t = time.perf_counter()
        vrows = validate([rec], res, pl, top=3)
        for v in vrows:
            rows.append({"row": f"validate #{v['rank']}", "seconds": round(v["seconds"], 2),
                         "description": v["description"], "ratio": v["ratio"],
                         "predicted": v["predicted_stderr"], "obtained": v["obtained_stderr"]})
    print(f"{'row':<18} {'seconds':>8} {'target':>7}  details")
    for r in rows:
        tgt = f"≤{r['target_s']}" if "target_s" in r else ""
        if r["row"].startswith("profile"):
            det = f"{r['minimisations']} minimisations on {r['executor']}; " + "; ".join(r["intervals"].values())
        elif r["row"].startswith("plan"):
            det = (f"{r['candidates']} candidates ({r['ranked']} ranked), {r['solves']} solves on {r['executor']}; "
                   f"best: {r['best']}")
        else:
            det = ("obtained/predicted SE " + ", ".join(f"{k} {q:.3f}" for k, q in r["ratio"].items())
                   + f" — {r['description']}")
        print(f"{r['row']:<18} {r['seconds']:>8.2f} {tgt:>7}  {det}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2, default=float))


if __name__ == "__main__":
    main()
