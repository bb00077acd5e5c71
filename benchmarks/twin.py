"""MuJoCo twin vs reference solver: steps, wall time, error and time ratio, in one run.

    python benchmarks/twin.py [--only paper_specimen,lattice_20x3] [--repeat 3] [--json out.json]

For each shipped model (models/*/model.xml: the paper specimen, 20×3, 60×10,
all with a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm) it times, in this process:

* the reference solver, ``solve_path(model, 20, 'newton')`` and ``'riks'``;
* the quasi-static MuJoCo run at its default settling tolerance (1e-6 N),
  a tight one (1e-9 N) and a loose one (1e-4 N);

and prints one table: MuJoCo steps, wall time (stepping only; loading the
MJCF is reported apart), the largest relative reaction error
max|R_mj − R_ref| / R_ref(λ=1) over λ ∈ [0.1, 1], the largest main-node
position error (mm), the largest loop gap (mm), and MuJoCo time over the
faster reference time.  Targets (issue 3): specimen curve ≤ 0.3 s;
on 20×3 and 60×10 MuJoCo within 3× of the reference at 1e-3 accuracy.
Wall times are the best of ``--repeat`` runs.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

# keep this folder off the path (it once held a mujoco.py that shadowed MuJoCo)
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
ROOT = _HERE.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from panto_mj.twin.calibrate import twin_to_model  # noqa: E402
from panto_mj.twin.read import read_twin  # noqa: E402
from panto_mj.twin.quasistatic import SimOptions, simulate  # noqa: E402
from panto_mj.solve.reference import solve_path  # noqa: E402

MODELS = ["paper_specimen", "lattice_20x3", "lattice_60x10"]
SETTINGS = {"default (tol 1e-6 N)": SimOptions(), "tight (tol 1e-9 N)": SimOptions(tol_N=1e-9),
            "loose (tol 1e-4 N)": SimOptions(tol_N=1e-4)}


def best_of(n, fn):
    best, out = np.inf, None
    for _ in range(n):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="", help="comma-separated model folder names")
    ap.add_argument("--repeat", type=int, default=3, help="timing repeats, best kept (default 3; 1 for 60x10)")
    ap.add_argument("--json", default=None, help="write the rows here")
    args = ap.parse_args()
    names = [n for n in MODELS if not args.only or n in args.only.split(",")]
    rows = []
    for name in names:
        path = ROOT / "models" / name / "model.xml"
        t = time.perf_counter()
        tw = read_twin(path)
        t_load = time.perf_counter() - t
        model, _ = twin_to_model(tw)
        rep = 1 if tw.m.nv > 5000 else args.repeat
        t_newton, ref = best_of(rep, lambda: solve_path(model, points=20, method="newton"))
        t_riks, _ = best_of(rep, lambda: solve_path(model, points=20, method="riks"))
        t_ref = min(t_newton, t_riks)
        print(f"{name}: nv {tw.m.nv}, load {t_load:.2f} s, reference newton {t_newton:.3f} s, "
              f"riks {t_riks:.3f} s", file=sys.stderr, flush=True)
        for label, opts in SETTINGS.items():
            runs = [simulate(tw, opts) for _ in range(rep)]
            res = min(runs, key=lambda r: r.wall_s)
            sel = res.lam >= 0.1 - 1e-12
            dR = float(np.max(np.abs(res.R[sel] - ref.R[1:][sel])) / ref.R[-1])
            dX = float(np.max(np.abs(res.main_xy[sel] - ref.main_xy[1:][sel])))
            row = {"model": name, "settings": label, "nv": int(tw.m.nv), "status": res.status.value,
                   "steps": int(res.steps), "first_point_steps": int(res.log[0].steps),
                   "wall_s": res.wall_s, "load_s": t_load, "ref_newton_s": t_newton, "ref_riks_s": t_riks,
                   "R_rel_err": dR, "xy_err_mm": dX, "gap_mm": float(np.nanmax(res.gap_mm)),
                   "ratio": res.wall_s / t_ref}
            rows.append(row)
            print(f"  {label}: {res.steps} steps, {res.wall_s:.3f} s, R err {dR:.1e}, "
                  f"ratio {row['ratio']:.2f}", file=sys.stderr, flush=True)
    head = ["model", "settings", "nv", "steps", "MuJoCo s", "ref s", "ratio", "R rel err", "xy err mm",
            "gap mm", "status"]
    cells = [[r["model"], r["settings"], str(r["nv"]), str(r["steps"]), f"{r['wall_s']:.3f}",
              f"{min(r['ref_newton_s'], r['ref_riks_s']):.3f}", f"{r['ratio']:.2f}", f"{r['R_rel_err']:.1e}",
              f"{r['xy_err_mm']:.1e}", f"{r['gap_mm']:.0e}", r["status"]] for r in rows]
    w = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(head)]
    print("  ".join(h.ljust(n) for h, n in zip(head, w)))
    for c in cells:
        print("  ".join(v.ljust(n) for v, n in zip(c, w)))
    spec = [r for r in rows if r["model"] == "paper_specimen" and r["settings"].startswith("default")]
    if spec:
        print(f"specimen 20-point curve: {spec[0]['wall_s']:.3f} s (target ≤ 0.3 s), "
              f"R error {spec[0]['R_rel_err']:.1e} (target ≤ 1e-4)")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
