"""Coverage of the profile-likelihood intervals on data from another generator than the fit's forward model.

    python benchmarks/identify_coverage.py [--seeds 6] [--kind force|positions|both] [--json out.json]

``force``: the paper specimen's bias-extension curve from the arc-length (Riks) reference solver
(``solve_path(..., 'riks')``, 61 points, a = 6.5, b = 2.0, s = 2.2), Gaussian noise σ_R = 0.002 N,
force only — the practically non-identifiable case; ``positions``: the Newton generator
(``synthetic_recording``, 21 samples, pivots at σ 0.1 mm).  Per seed: fit, profile, and whether each
true value lies in the 68 % and 95 % intervals (an open side counts as reaching the bound).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
sys.path.insert(0, str(_HERE.parent))

import numpy as np  # noqa: E402

from panto_mj.identify.fit import fit  # noqa: E402
from panto_mj.identify.profile import profile_intervals  # noqa: E402
from panto_mj.identify.synthetic import synthetic_recording  # noqa: E402
from panto_mj.io.recording import make_recording  # noqa: E402
from panto_mj.model.assembly import Stiffness, build_model  # noqa: E402
from panto_mj.model.lattice import paper_specimen  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402
from panto_mj.solve.reference import solve_path  # noqa: E402

TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}


def _inside(iv, v):
    lo, hi = iv
    return (lo is None or lo <= v) and (hi is None or v <= hi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--kind", choices=["force", "positions", "both"], default="both")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    lat = paper_specimen()
    kinds = ["force", "positions"] if args.kind == "both" else [args.kind]
    rows = []
    if "force" in kinds:
        path = solve_path(build_model(lat, Stiffness(6.5, 2.0, 2.2)), 60, "riks", raise_on_failure=True)
        u, R = np.asarray(path.lam) * 12.0, np.asarray(path.R)
    for kind in kinds:
        for seed in range(args.seeds):
            if kind == "force":
                rng = np.random.default_rng(1000 + seed)
                rec = make_recording(lat, u, R + 0.002 * rng.standard_normal(len(u)), sigma={"R_N": 0.002})
            else:
                rec = synthetic_recording(ModelSpec(lat), TRUTH, np.linspace(0, 12, 21), seed=2000 + seed,
                                          sigma_xy=0.1)
            res = fit([rec])
            prof = profile_intervals([rec], res, jobs=args.jobs)
            row = {"kind": kind, "seed": seed}
            for k, v in TRUTH.items():
                p = prof.profiles[k]
                row[k] = {"68": bool(_inside(p.interval["68"], v)), "95": bool(_inside(p.interval["95"], v)),
                          "text": p.text(), "lin95": bool(abs(res.params[k] - v) <= 1.96 * res.stderr[k])}
            rows.append(row)
            print(json.dumps(row), flush=True)
    for kind in kinds:
        rs = [r for r in rows if r["kind"] == kind]
        for lv in ("68", "95"):
            c = [r[k][lv] for r in rs for k in TRUTH]
            print(f"{kind}: truth inside the {lv} % profile interval in {sum(c)}/{len(c)} (parameter, seed) cases")
        c = [r[k]["lin95"] for r in rs for k in TRUTH]
        print(f"{kind}: truth within ±1.96 linearised SE in {sum(c)}/{len(c)}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
