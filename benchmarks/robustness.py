"""Robustness matrix of the MuJoCo twin with its defaults: every test × fiber angle × lattice.

    python benchmarks/robustness.py [--lattices 6x1,12x2,20x3] [--angles 30,45,60,75,90,120]
                                    [--tests bias,shear,along,across,compression] [--points 20]
                                    [--json out.json] [--markdown out.md]

For each cell it builds the paper's model (p = 13 mm, 4 links per segment,
a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm, cosine bending), solves it with the
reference displacement-controlled Newton solver (``solve_path``, 20 points),
generates the twin (``model_to_spec``, defaults), and times, in this
process, *the whole run*: reference = ``build_model`` + ``solve_path``;
MuJoCo = loading the MJCF text (``read_twin``) + ``simulate`` with
``SimOptions(points=20)`` and nothing else set.  Columns: settled?, MuJoCo
steps per point (median / max), max |R_mj − R_ref| / max |R_ref|, max
main-node position error / max |u|, time MuJoCo / reference.  Times are
CPU seconds of this process (``time.process_time``; single-threaded with
OMP_NUM_THREADS=1), which a shared machine disturbs less than wall time;
the JSON rows carry the wall times too.

Tests and travels (u_max scales with the sheet: 12 mm on the 6-pitch specimen,
u_max = 2·nx mm; the 20×3 bias extension goes to 40 mm, where the old
defaults stalled):

* ``bias``: bias extension (right grip along +x);
* ``shear``: right grip along +y;
* ``along`` / ``across``: point load on the default node (right edge,
  smallest |y|) pulled along the +α/2 fiber direction / perpendicular to it;
* ``compression``: bias extension with u < 0 and 0.5° misalignment, past the
  limit point of R as far as the reference's displacement-controlled path
  goes (the points beyond its last converged one are dropped from both).

Targets (issue 19): every cell settles; median steps per point ≤ 50; time
ratio ≤ 2 on every cell and ≤ 1 on 20×3.
"""
from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
ROOT = _HERE.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from panto_mj.model import build_model  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.loading import LoadCase  # noqa: E402
from panto_mj.solve.reference import solve_path  # noqa: E402
from panto_mj.twin.files import to_xml  # noqa: E402
from panto_mj.twin.quasistatic import SimOptions, simulate  # noqa: E402
from panto_mj.twin.read import read_twin  # noqa: E402
from panto_mj.twin.spec import model_to_spec  # noqa: E402

STIFF = (6.5, 2.0, 2.2)
TESTS = ("bias", "shear", "along", "across", "compression")
ANGLES = (30, 45, 60, 75, 90, 120)
LATTICES = ("6x1", "12x2", "20x3")


def case(test: str, angle: float, nx: int):
    """(LoadCase, u_max mm) of a cell."""
    u = 2.0 * nx
    if test == "bias":
        return LoadCase(), u
    if test == "shear":
        return LoadCase("shear"), u
    if test == "along":
        return LoadCase("point_load", direction_deg=angle / 2), u
    if test == "across":
        return LoadCase("point_load", direction_deg=angle / 2 + 90.0), u
    if test == "compression":
        return LoadCase("compression", misalignment_deg=0.5), -u
    raise ValueError(f"unknown test {test!r}: use one of {', '.join(TESTS)}")


def run_cell(test, angle, lat_name, points, **sim_options):
    nx, ny = (int(v) for v in lat_name.split("x"))
    lc, umax = case(test, angle, nx)
    lat = Lattice(nx, ny, 13.0, 4, fiber_angle_deg=float(angle))
    t0, c0 = time.perf_counter(), time.process_time()
    model = build_model(lat, STIFF, u_max=umax, test=lc)
    ref = solve_path(model, points, "newton")
    t_ref, c_ref = time.perf_counter() - t0, time.process_time() - c0
    n_ref = len(ref.R) - 1
    lams = None if (ref.ok and n_ref == points) else tuple(np.asarray(ref.lam[1:], float))
    xml = to_xml(model_to_spec(model))
    t0, c0 = time.perf_counter(), time.process_time()
    tw = read_twin(xml)
    opts = SimOptions(points=points, **sim_options) if lams is None else SimOptions(lams=lams, **sim_options)
    sim = simulate(tw, opts)
    t_mj, c_mj = time.perf_counter() - t0, time.process_time() - c0
    ok = np.array([p.settled for p in sim.log] + [False] * (len(sim.R) - len(sim.log)))
    n = min(int(np.argmin(ok)) if not ok.all() else len(ok), n_ref)   # the points settled before any failure
    unstable = sim.status.value == "unstable"
    scale = float(np.max(np.abs(ref.R[1:n + 1])))
    dR = float(np.max(np.abs(sim.R[:n] - ref.R[1:n + 1]))) / scale
    dX = float(np.max(np.abs(sim.main_xy[:n] - ref.main_xy[1:n + 1]))) / abs(umax)
    steps = np.array([p.steps for p in sim.log[:max(n, 1)]])
    return {"test": test, "angle": angle, "lattice": lat_name, "dofs": int(model.n), "points": n,
            "u_end_mm": float(ref.lam[n] * umax), "ref_status": ref.status.value,
            "settled": bool(sim.ok), "status": sim.status.value, "unstable_at_mm": (float(sim.lam[n] * umax)
                                                                              if unstable else None), "message": sim.message,
            "steps_median": float(np.median(steps)), "steps_max": int(steps.max()), "steps": int(steps.sum()),
            "R_err": dR, "X_err": dX, "t_ref_s": c_ref, "t_mj_s": c_mj, "ratio": c_mj / c_ref,
            "wall_ref_s": t_ref, "wall_mj_s": t_mj, "wall_ratio": t_mj / t_ref,
            "restarts": int(sum(p.restarts for p in sim.log)), "mixed": int(sum(p.mixed for p in sim.log))}


def _settled(r) -> str:
    if r["settled"]:
        return "yes"
    if r["unstable_at_mm"] is not None:
        return f"unstable at u = {r['unstable_at_mm']:g} mm (detected)"
    return "NO"


def table(rows) -> str:
    head = ["test", "angle", "lattice", "points", "settled", "steps/pt med", "max", "R err/max R",
            "X err/max u", "ref CPU s", "MuJoCo CPU s", "MuJoCo/ref"]
    cells = [[r["test"], f"{r['angle']}°", r["lattice"], str(r["points"]), _settled(r),
              f"{r['steps_median']:g}", str(r["steps_max"]), f"{r['R_err']:.1e}", f"{r['X_err']:.1e}",
              f"{r['t_ref_s']:.3f}", f"{r['t_mj_s']:.3f}", f"{r['ratio']:.2f}"] for r in rows]
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
    lines += ["| " + " | ".join(c) + " |" for c in cells]
    return "\n".join(lines)


def summary(rows) -> str:
    allset = all(r["settled"] for r in rows)
    nuns = sum(r["unstable_at_mm"] is not None for r in rows)
    med = float(np.median([r["steps_median"] for r in rows]))
    worst_med = max(r["steps_median"] for r in rows)
    err = max(r["R_err"] for r in rows)
    xerr = max(r["X_err"] for r in rows)
    ratio = max(r["ratio"] for r in rows)
    r20 = [r["ratio"] for r in rows if r["lattice"] == "20x3"]
    out = [f"cells: {len(rows)}; settled: {sum(r['settled'] for r in rows)}/{len(rows)} "
           f"(target all: {'met' if allset else 'NOT met'}); {nuns} stopped at a detected instability "
           f"(negative tangent eigenvalue: the displacement-controlled path is unstable there)",
           f"median steps per point: median over cells {med:g}, worst cell {worst_med:g} "
           f"(target ≤ 50: {'met' if worst_med <= 50 else 'NOT met'})",
           f"max R error {err:.1e}, max position error {xerr:.1e} (target ≤ 1e-4: "
           f"{'met' if max(err, xerr) <= 1e-4 else 'NOT met'})",
           f"time MuJoCo/reference: max {ratio:.2f} (target ≤ 2: {'met' if ratio <= 2 else 'NOT met'})"]
    if r20:
        out.append(f"20x3: max {max(r20):.2f}, median {np.median(r20):.2f} (target ≤ 1: "
                   f"{'met' if max(r20) <= 1 else 'NOT met'})")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lattices", default=",".join(LATTICES))
    ap.add_argument("--angles", default=",".join(str(a) for a in ANGLES))
    ap.add_argument("--tests", default=",".join(TESTS))
    ap.add_argument("--points", type=int, default=20)
    ap.add_argument("--geometric-armature", action="store_true",
                    help="SimOptions(geometric_armature=True) (off by default)")
    ap.add_argument("--json", default=None, help="write the rows here")
    ap.add_argument("--markdown", default=None, help="write the table and summary here (Markdown)")
    args = ap.parse_args()
    rows = []
    for lat_name in args.lattices.split(","):
        for angle in (float(a) if "." in a else int(a) for a in args.angles.split(",")):
            for test in args.tests.split(","):
                r = run_cell(test, angle, lat_name, args.points,
                             **({"geometric_armature": True} if args.geometric_armature else {}))
                rows.append(r)
                print(f"{test:12s} {angle:>4}° {lat_name:5s} {'ok' if r['settled'] else 'NOT SETTLED'} "
                      f"steps {r['steps_median']:g}/{r['steps_max']} R {r['R_err']:.1e} X {r['X_err']:.1e} "
                      f"ratio {r['ratio']:.2f} ({r['t_mj_s']:.2f}/{r['t_ref_s']:.2f} s)"
                      + ("" if r["settled"] else f"  {r['message']}"), file=sys.stderr, flush=True)
    print(table(rows))
    print()
    print(summary(rows))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))
    if args.markdown:
        Path(args.markdown).write_text(table(rows) + "\n\n" + summary(rows) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
