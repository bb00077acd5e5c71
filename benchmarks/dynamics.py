"""Dynamics (issue 20): the reference integrator's time at a stated accuracy, and the modal analysis's time.

    python benchmarks/dynamics.py [--repeat 3] [--with-20x3]

Rows (targets of issue 20):

* ``reference ramp-and-hold, specimen``: the paper specimen (a = 6.5 N/mm, b = 2.0 N·mm,
  s = 2.2 N·mm, μ = 0.00101 g/mm, m_p = 0.00128 g, α = 10 1/s, β = 1e-5 s), 40 ms of
  ramp-and-hold (3 mm in 20 ms, smooth ramp of :func:`panto_mj.model.motion.ramp_and_hold`,
  then 20 ms hold; rows every 0.1 ms).  Accuracy = max_t |R − R_conv| / max|R_conv|, R_conv a
  run at 1/48 of the row spacing; the row uses the fewest steps per row that reach 1e-4.
  Target ≤ 2 s.
* ``modes 60x10, lowest 20``: :func:`panto_mj.solve.modes.modes` at rest (shift-invert), the
  mass matrix and the tangent included.  Target ≤ 2 s.
* ``--with-20x3``: the same ramp-and-hold on 20×3 (the twin's comparison case), time at the
  same accuracy rule.

Times are the best of ``--repeat`` runs, wall clock and CPU time of the process (one thread; on a
shared machine the CPU time is the one to compare with the targets).  The twin engineer adds the
MuJoCo rows (:func:`rows` returns this file's rows as dicts).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
sys.path.insert(0, str(_HERE.parent))
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from panto_mj.model.assembly import build_model  # noqa: E402
from panto_mj.model.dynamic import with_dynamics  # noqa: E402
from panto_mj.model.inertia import SPECIMEN_INERTIA, Damping  # noqa: E402
from panto_mj.model.lattice import Lattice, paper_specimen  # noqa: E402
from panto_mj.model.motion import ramp_and_hold  # noqa: E402
from panto_mj.solve.dynamics import solve_dynamic  # noqa: E402
from panto_mj.solve.modes import modes  # noqa: E402

DAMPING = Damping(10.0, 1e-5)
MOTION = ramp_and_hold(3.0, 0.02, 0.02, 1e-4)
ACCURACY = 1e-4


def _best(fn, repeat):
    """(best wall time, best CPU time of this process, result) over ``repeat`` runs, s."""
    best, cpu, out = np.inf, np.inf, None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        best = min(best, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return best, cpu, out


def reference_row(name, lattice, repeat, candidates=(1, 2, 3, 4, 6, 8)):
    m = with_dynamics(build_model(lattice, u_max=3.0), SPECIMEN_INERTIA, DAMPING)
    conv = solve_dynamic(m, MOTION, substeps=48)
    Rm = float(np.max(np.abs(conv.R_N)))
    for k in candidates:
        r = solve_dynamic(m, MOTION, substeps=k)
        err = float(np.max(np.abs(r.R_N - conv.R_N))) / Rm
        if err <= ACCURACY:
            break
    sec, cpu, r = _best(lambda: solve_dynamic(m, MOTION, substeps=k), repeat)
    return {"case": name, "dofs": m.n, "steps": len(r.log), "newton": r.newton_loops, "accuracy": err,
            "seconds": sec, "cpu": cpu, "target_s": 2.0 if name.endswith("specimen") else None,
            "balance": float(np.max(np.abs(r.balance)) / max(r.work[-1], 1e-300))}


def modes_row(repeat):
    m = with_dynamics(build_model(Lattice(60, 10, 13.0, 4)), SPECIMEN_INERTIA)
    sec, cpu, r = _best(lambda: modes(m, 20), repeat)
    return {"case": "modes 60x10, lowest 20", "dofs": m.n, "steps": None, "newton": None, "accuracy": None,
            "seconds": sec, "cpu": cpu, "target_s": 2.0, "balance": None, "f1_Hz": float(r.frequencies_Hz[0]),
            "f20_Hz": float(r.frequencies_Hz[-1])}


def rows(repeat=3, with_20x3=False):
    out = [reference_row("reference ramp-and-hold 40 ms, specimen", paper_specimen(), repeat), modes_row(repeat)]
    if with_20x3:
        out.append(reference_row("reference ramp-and-hold 40 ms, 20x3", Lattice(20, 3, 13.0, 4), max(1, repeat // 3)))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--with-20x3", action="store_true")
    args = ap.parse_args(argv)
    table = rows(args.repeat, args.with_20x3)
    head = f"{'case':44s} {'dofs':>6s} {'steps':>6s} {'Newton':>7s} {'accuracy':>9s} {'balance':>9s} {'wall s':>7s} {'cpu s':>7s} {'target':>7s}"
    print(head)
    print("-" * len(head))
    for r in table:
        fmt = lambda v, f: "-" if v is None else format(v, f)  # noqa: E731
        print(f"{r['case']:44s} {r['dofs']:6d} {fmt(r['steps'], 'd'):>6s} {fmt(r['newton'], 'd'):>7s} "
              f"{fmt(r['accuracy'], '.1e'):>9s} {fmt(r['balance'], '.1e'):>9s} {r['seconds']:7.2f} {r['cpu']:7.2f} "
              f"{fmt(r['target_s'], '.1f'):>7s}")
    for r in table:
        if "f1_Hz" in r:
            print(f"60x10 at rest: f1 = {r['f1_Hz']:.4g} Hz, f20 = {r['f20_Hz']:.4g} Hz")


if __name__ == "__main__":
    main()
