"""Speed of the pieces a diagnosis is made of, old path against new, in one run.

    python benchmarks/discovery_speed.py [--cases 12x2,6x1,20x5] [--no-fd]

For each case, a fit of a history model (the step-by-step solve of every sample) from the same
start, three ways:

* ``FD, dense LU``: the finite-difference Jacobian of full history solves (one solve per parameter per
  iteration), dense LU up to 600 unknowns (the code before issue 22's factorisation change);
* ``sens, dense LU``: exact forward sensitivities through the history (one linear solve per parameter
  per increment with the increment's factorisation, :func:`panto_mj.solve.history.history_jacobian`),
  dense LU up to 600 unknowns;
* ``sens, SuperLU``: the same with SuperLU above 200 unknowns (today's default).

Prints wall seconds, forward solves, sensitivity passes, χ² and the largest relative parameter
difference to the first row (the fits must agree).  Wall times on shared cores vary with the load;
the three rows of a case run back to back.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from panto_mj.identify.fit import fit  # noqa: E402
from panto_mj.identify.forward import Forward  # noqa: E402
from panto_mj.identify.synthetic import synthetic_recording  # noqa: E402
from panto_mj.model.effects import LocalDefect, PivotFriction, PivotPlasticity  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402
from panto_mj.solve import sensitivity, solvers  # noqa: E402


class FDForward(Forward):
    """The reference forward model with the fit's finite-difference Jacobian (the old path)."""

    def predict(self, theta, warm=None):
        return super().predict(theta, warm)


def _cycle(top, n):
    up = np.linspace(0, top, n)
    return np.concatenate([up, up[::-1][1:]])


def cases():
    base = {"a": 6.5, "b": 2.0, "s": 2.2}
    out = {}
    lat = Lattice(12, 2, 13.0, 4)
    spec = ModelSpec(lat, effects=[PivotPlasticity(), LocalDefect(pivot=16)])
    th = {**base, "psi_y": 0.05, "defect_factor": 0.3}
    rec = synthetic_recording(spec, th, _cycle(20.0, 21), seed=3)
    out["12x2"] = ("12x2 cycle, plasticity + weak pivot", rec, spec, {"psi_y": 0.1, "defect_factor": 0.6})
    lat = Lattice(6, 1, 13.0, 4)
    spec = ModelSpec(lat, effects=[PivotFriction()])
    rec = synthetic_recording(spec, {**base, "tau_f": 0.02}, _cycle(12.0, 25), seed=4)
    out["6x1"] = ("6x1 cycle, pivot friction", rec, spec, {"tau_f": 0.01})
    lat = Lattice(20, 5, 11.5, 2)
    spec = ModelSpec(lat, effects=[PivotPlasticity()])
    rec = synthetic_recording(spec, {**base, "psi_y": 0.02}, np.linspace(0, 30, 25)[1:], seed=5, nodes="none",
                              sigma_R=0.05)
    out["20x5"] = ("20x5 loading, plasticity (force only)", rec, spec, {"psi_y": 0.04})
    return out


def run(rec, spec, start, fd, sparse_above):
    old = solvers.SPARSE_ABOVE, sensitivity._Assembly.DENSE_UP_TO
    solvers.SPARSE_ABOVE = sensitivity._Assembly.DENSE_UP_TO = sparse_above
    try:
        t = time.perf_counter()
        with np.errstate(all="ignore"):
            r = fit([rec], spec, start=start, forward=FDForward if fd else Forward)
        return r, time.perf_counter() - t
    finally:
        solvers.SPARSE_ABOVE, sensitivity._Assembly.DENSE_UP_TO = old


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--cases", default="12x2,6x1,20x5")
    ap.add_argument("--no-fd", action="store_true", help="skip the finite-difference rows")
    args = ap.parse_args()
    all_cases = cases()
    print(f"{'case':>40} {'unknowns':>8} {'path':>16} {'wall s':>7} {'solves':>6} {'sens':>5} "
          f"{'chi2':>12} {'max rel dθ':>10} {'speed-up':>8}")
    for key in args.cases.split(","):
        label, rec, spec, start = all_cases[key]
        n = spec.build({"a": 1.0, "b": 1.0, "s": 1.0, **start}).n
        rows = [("FD, dense LU", True, 600), ("sens, dense LU", False, 600), ("sens, SuperLU", False, 200)]
        if args.no_fd:
            rows = rows[1:]
        ref, t_ref = None, None
        for name, fd, thr in rows:
            r, t = run(rec, spec, start, fd, thr)
            if ref is None:
                ref, t_ref = r, t
            d = max(abs(r.params[k] - ref.params[k]) / abs(ref.params[k]) for k in ref.params)
            print(f"{label:>40} {n:>8} {name:>16} {t:7.1f} {r.n_solves:>6} {r.n_sensitivities:>5} "
                  f"{r.chi2:12.6g} {d:10.2g} {t_ref / t:8.2f}", flush=True)


if __name__ == "__main__":
    main()
