"""Rupture: reference and MuJoCo through every break, and the event-location error, in one run.

    python benchmarks/rupture.py [--only specimen,mujoco,60x10,location] [--repeat 1]

Rows (targets of issue 12):

* ``specimen`` — the paper specimen (a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm,
  u up to 40 mm in 40 increments) with Weibull pivot (angle, scale 0.55 rad,
  m = 6, seed 1) and fiber (strain, scale 0.12, m = 6, seed 2) thresholds, to
  full separation: reference wall time (target ≤ 2 s);
* ``mujoco`` — the same in the MuJoCo twin (target ≤ 3× the reference's 2 s);
  same events? largest |ΔR after| / max R;
* ``60x10`` — a 60×10 lattice, u up to 100 mm in 20 increments, Weibull pivot
  angle thresholds (scale 0.45 rad, m = 4; fibers: strain, scale 0.12): reference
  wall time and events (target ≥ 10 events in ≤ 60 s);
* ``location`` — the closed-form truss of tests/test_rupture_path.py: event
  location error |u_event − u*| against the tolerance, and the fitted order.

Wall times are the best of ``--repeat`` runs, on whatever else the machine is doing.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
sys.path.insert(0, str(_HERE.parent))

import numpy as np  # noqa: E402

from panto_mj.model import build_model  # noqa: E402
from panto_mj.model.lattice import Lattice, paper_specimen  # noqa: E402
from panto_mj.model.rupture import FiberRupture, PivotRupture, with_rupture  # noqa: E402
from panto_mj.solve.rupture.path import RuptureOptions, solve_rupture_path  # noqa: E402


def specimen():
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=40.0)
    return with_rupture(m, PivotRupture("angle", threshold=0.55, distribution="weibull", modulus=6, seed=1),
                        FiberRupture("strain", threshold=0.12, distribution="weibull", modulus=6, seed=2))


def big():
    m = build_model(Lattice(60, 10, 13.0, 4), (6.5, 2.0, 2.2), u_max=100.0)
    return with_rupture(m, PivotRupture("angle", threshold=0.45, distribution="weibull", modulus=4, seed=1),
                        FiberRupture("strain", threshold=0.12, distribution="weibull", modulus=4, seed=2))


def best(fn, repeat):
    out, t = None, np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        t = min(t, time.perf_counter() - t0)
    return out, t


def places(events):
    return [[(e["kind"], e["index"]) for e in ev.elements] for ev in events]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="specimen,mujoco,60x10,location")
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args(argv)
    only = set(a.only.split(","))
    rows = []
    ref = None
    if only & {"specimen", "mujoco"}:
        ref, t = best(lambda: solve_rupture_path(specimen(), 40), a.repeat)
        rows.append(("specimen reference", f"{t:.3f}", len(ref.events), ref.message, "≤ 2 s"))
    if "mujoco" in only:
        from panto_mj.twin.results import SimOptions
        from panto_mj.twin.rupture import simulate_rupture
        mj, t = best(lambda: simulate_rupture(specimen(), SimOptions(points=40, max_steps=1000)), a.repeat)
        same = places(mj.events) == places(ref.events)
        dR = max(abs(x.R_after_N - y.R_after_N) for x, y in zip(ref.events, mj.events)) / np.max(np.abs(ref.R))
        rows.append(("specimen MuJoCo", f"{t:.3f}", len(mj.events),
                     f"same events: {same}; max |ΔR after|/max R = {dR:.1e}; {mj.steps} steps", "≤ 6 s"))
    if "60x10" in only:
        t0 = time.perf_counter()
        log = lambda s: print(f"  {time.perf_counter() - t0:7.1f} s  {s}", file=sys.stderr, flush=True)
        r, t = best(lambda: solve_rupture_path(big(), 20, progress=log), a.repeat)
        rows.append((f"60x10 reference ({r.model.n} dofs)", f"{t:.1f}", len(r.events), r.message, "≥ 10 events ≤ 60 s"))
    print(f"{'case':<34} {'wall (s)':>9} {'events':>6}  note  [target]")
    for name, t, n, note, target in rows:
        print(f"{name:<34} {t:>9} {n:>6}  {note}  [{target}]")
    if "location" in only:
        P, A, B, S, psi = 10.0, 5.0, 0.5, 3.0, 0.3
        u_star = 2 * P * (1 / np.tan((np.pi / 2 - psi) / 2) - 1)
        m = with_rupture(build_model(Lattice(2, 1, P, 1), (A, B, S), u_max=10.0), PivotRupture("angle", threshold=psi))
        tols = 1.0 / 2.0 ** np.arange(1, 9)
        err = []
        print(f"\n{'tol (mm)':>10} {'|u - u*| (mm)':>14}   closed-form truss, 1 mm increments")
        for tol in tols:
            ev = solve_rupture_path(m, 10, options=RuptureOptions(tol_mm=float(tol))).events[0]
            err.append(abs(ev.u_mm - u_star))
            print(f"{tol:>10.5f} {err[-1]:>14.3e}")
        k = np.array(err) > 1e-11
        print(f"fitted order (error ∝ tol^p): p = {np.polyfit(np.log(tols[k]), np.log(np.array(err)[k]), 1)[0]:.2f}")


if __name__ == "__main__":
    main()
