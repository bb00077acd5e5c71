"""Each test on a 20×3 lattice: reference and MuJoCo time and error; a joint fit of three tests.

    python benchmarks/loadcases.py [--repeat 2] [--json out.json]

For bias extension, shear, point load (default node, +y) and compression
(u < 0, 0.5° misalignment), on a 20×3 lattice (p = 13 mm, 4 links per
segment, a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm, |u| up to 12 mm, 20
points) it times, in this process, the reference solver (Newton and Riks,
``solve_path``) and the quasi-static MuJoCo twin (``simulate`` at its
default settling tolerance 1e-6 N), and prints one table with the MuJoCo
time over the faster reference time and max|R_mj − R_ref| / max|R_ref|.
Then it times the joint fit of the three specimen-size recordings of
``data/tests`` (``fit``).  Targets (issue 14): reference ≤ 0.5 s, MuJoCo
≤ 3× the reference; joint fit ≤ 15 s.  Wall times are the best of
``--repeat`` runs.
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

from panto_mj.identify.fit import fit  # noqa: E402
from panto_mj.io.recording import read_recording  # noqa: E402
from panto_mj.model import build_model  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.loading import LoadCase  # noqa: E402
from panto_mj.solve.reference import solve_path  # noqa: E402
from panto_mj.twin.files import to_xml  # noqa: E402
from panto_mj.twin.quasistatic import SimOptions, simulate  # noqa: E402
from panto_mj.twin.read import read_twin  # noqa: E402
from panto_mj.twin.spec import model_to_spec  # noqa: E402

TESTS = {"bias_extension": (LoadCase(), 12.0), "shear": (LoadCase("shear"), 12.0),
         "point_load": (LoadCase("point_load"), 12.0),
         "compression": (LoadCase("compression", misalignment_deg=0.5), -12.0)}


def best_of(n, fn):
    best, out = np.inf, None
    for _ in range(n):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=2, help="timing repeats, best kept (default 2)")
    ap.add_argument("--json", default=None, help="write the rows here")
    args = ap.parse_args()
    lat = Lattice(20, 3, 13.0, 4)
    rows = []
    for name, (test, umax) in TESTS.items():
        model = build_model(lat, (6.5, 2.0, 2.2), u_max=umax, test=test)
        t_n, ref = best_of(args.repeat, lambda: solve_path(model, 20, "newton"))
        t_r, _ = best_of(args.repeat, lambda: solve_path(model, 20, "riks"))
        tw = read_twin(to_xml(model_to_spec(model)))
        runs = [simulate(tw, SimOptions(points=20)) for _ in range(args.repeat)]
        sim = min(runs, key=lambda r: r.wall_s)
        scale = float(np.max(np.abs(ref.R)))
        dR = float(np.max(np.abs(sim.R - ref.R[1:]))) / scale
        rows.append({"test": name, "dofs": int(model.n), "ref_newton_s": t_n, "ref_riks_s": t_r,
                     "mujoco_s": sim.wall_s, "ratio": sim.wall_s / min(t_n, t_r), "R_rel_err": dR,
                     "status": sim.status.value})
        print(f"{name}: newton {t_n:.3f} s, riks {t_r:.3f} s, MuJoCo {sim.wall_s:.3f} s, R err {dR:.1e}",
              file=sys.stderr, flush=True)
    recs = [read_recording(ROOT / "data" / "tests" / n) for n in ("bias", "shear", "point")]
    t_fit, res = best_of(1, lambda: fit(recs))
    head = ["test (20x3, 20 points)", "dofs", "ref newton s", "ref riks s", "MuJoCo s", "ratio",
            "R err / max R", "MuJoCo status"]
    cells = [[r["test"], str(r["dofs"]), f"{r['ref_newton_s']:.3f}", f"{r['ref_riks_s']:.3f}",
              f"{r['mujoco_s']:.3f}", f"{r['ratio']:.2f}", f"{r['R_rel_err']:.1e}", r["status"]] for r in rows]
    w = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(head)]
    print("  ".join(h.ljust(n) for h, n in zip(head, w)))
    for c in cells:
        print("  ".join(v.ljust(n) for v, n in zip(c, w)))
    print(f"joint fit of data/tests (bias 6x1, shear 6x1, point load 6x2): {t_fit:.1f} s, "
          f"{res.n_solves} forward solves, {res.status.value} (target ≤ 15 s)")
    if args.json:
        Path(args.json).write_text(json.dumps({"tests": rows, "joint_fit_s": t_fit}, indent=2))


if __name__ == "__main__":
    main()
