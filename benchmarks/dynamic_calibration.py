"""The discovery threshold on dynamic data: false discoveries and misses on fresh synthetic recordings.

    python benchmarks/dynamic_calibration.py [--json benchmarks/calibration_dynamic.json] [--quick]

The selection threshold D_CRIT (:mod:`panto_mj.discover.selection`) was calibrated on quasi-static
base-model data (docs/results/calibration.md).  This script checks it on dynamic recordings made by a
generator other than both the diagnosis' forward model and the concealed dynamic set:

* generator: the reference Newmark integrator at **16 steps per sample** (the fit takes 4 unless the diagnosis resolves a finer step at its base fit; the
  concealed set rec_46 … is MuJoCo's), on lattices the concealed set does not use (4×1 at 8 mm and
  12 mm pitch, two links per segment), ramp-and-hold protocols of other ramps and amplitudes, other
  damping α, β, Gaussian force noise σ = 2e-4 N (given in the metadata);
* ``none`` recordings: the whole diagnosis runs (as a user runs it); a false discovery is a verdict
  ``explained`` or ``partial``;
* effect recordings (pivot friction, pivot viscosity at small magnitudes): the base fit and the fit
  with the true effect; a miss is an evidence D = ΔBIC of the true effect above −D_CRIT (the
  diagnosis could not select it, whatever else it tried).

Prints a table and the rates with exact (Clopper–Pearson) 95 % upper bounds.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy import stats

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from panto_mj.discover.diagnose import diagnose, resolve_time_step  # noqa: E402
from panto_mj.discover.search import CoarseForward, Task, base_values  # noqa: E402
from panto_mj.discover.selection import D_CRIT, evidence  # noqa: E402
from panto_mj.identify.dynamic_forward import DEFAULT_SUBSTEPS  # noqa: E402
from panto_mj.identify.fit import fit  # noqa: E402
from panto_mj.io.recording import make_recording  # noqa: E402
from panto_mj.model.dynamic import Dynamics  # noqa: E402
from panto_mj.model.effects import PivotFriction, PivotViscosity  # noqa: E402
from panto_mj.model.inertia import SPECIMEN_INERTIA  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.motion import ramp_and_hold  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402
from panto_mj.solve.dynamics import solve_dynamic  # noqa: E402

SIGMA = 2e-4
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
LATS = {"4x1p8": lambda: Lattice(4, 1, 8.0, 2), "4x1p12": lambda: Lattice(4, 1, 12.0, 2)}
# (name, effect, its parameters, lattice, (u_max mm, t_ramp s, t_hold s), (α 1/s, β s), seed)
NONE = [("none-1", None, {}, "4x1p8", (2.0, 0.0025, 0.003), (150.0, 2e-5), 1),
        ("none-2", None, {}, "4x1p12", (3.5, 0.002, 0.0035), (400.0, 5e-6), 2),
        ("none-3", None, {}, "4x1p8", (3.0, 0.003, 0.0025), (250.0, 1e-5), 3),
        ("none-4", None, {}, "4x1p12", (2.5, 0.0025, 0.003), (100.0, 3e-5), 4)]
EFFECT = [("friction-small", PivotFriction(), {"tau_f": 0.002}, "4x1p8", (2.0, 0.0025, 0.003), (150.0, 2e-5), 11),
          ("friction-mid", PivotFriction(), {"tau_f": 0.005}, "4x1p12", (3.5, 0.002, 0.0035), (400.0, 5e-6), 12),
          ("viscosity-small", PivotViscosity(), {"c_visc": 5e-5}, "4x1p8", (3.0, 0.003, 0.0025), (250.0, 1e-5), 13),
          ("viscosity-mid", PivotViscosity(), {"c_visc": 1.5e-4}, "4x1p12", (2.5, 0.0025, 0.003), (100.0, 3e-5), 14)]


def recording(effect, theta, latname, prot, damping, seed):
    lat = LATS[latname]()
    mo = ramp_and_hold(*prot, 1e-4)
    spec = ModelSpec(lat, u_max=prot[0], effects=[] if effect is None else [effect], dynamics=Dynamics(SPECIMEN_INERTIA))
    r = solve_dynamic(spec.build({**BASE, **theta, "alpha": damping[0], "beta": damping[1]}), mo, substeps=16)
    R = r.R_N + np.random.default_rng(seed).normal(0.0, SIGMA, len(r.R_N))
    return make_recording(lat, mo.u_mm, R, t_s=mo.t_s, sigma={"R_N": SIGMA}, mass=SPECIMEN_INERTIA,
                          description="calibration replicate")


def with_sigma(rec):
    """``rec`` with σ as the diagnosis sets it (given in the metadata here)."""
    import copy
    r = copy.copy(rec)
    r.sigma = dict(rec.sigma)
    return r


def upper95(k, n):
    return 1.0 if k >= n else float(stats.beta.ppf(0.95, k + 1, n - k))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", default=str(ROOT / "benchmarks" / "calibration_dynamic.json"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--quick", action="store_true", help="two none and two effect recordings")
    ap.add_argument("--effects-first", action="store_true", help="the effect recordings before the none ones")
    ap.add_argument("--only", default="", help="comma-separated row names (e.g. friction-small,none-2)")
    args = ap.parse_args()
    nones, effs = (NONE[:2], EFFECT[:2]) if args.quick else (NONE, EFFECT)
    if args.only:
        keep = args.only.split(",")
        nones = [c for c in nones if c[0] in keep]
        effs = sorted((c for c in effs if c[0] in keep), key=lambda c: keep.index(c[0]))
    rows = []
    out = Path(args.json)

    def save():
        out.write_text(json.dumps({"D_CRIT": D_CRIT, "sigma_R_N": SIGMA, "rows": rows}, indent=1) + "\n")

    def effect_rows():
        for name, eff, th, lat, prot, damp, seed in effs:
            t0 = time.perf_counter()
            rec = recording(eff, th, lat, prot, damp, seed)
            base = fit([rec], forward=CoarseForward)
            recs, steps = resolve_time_step([with_sigma(rec)], base)    # the time step as the diagnosis sets it
            if steps:
                base = fit(recs, forward=CoarseForward)
            # the true effect fitted as a diagnosis' candidate is: its dynamic grid at the base fit, then a fit
            got = Task(eff.label(), [eff], recs, "search", max_nfev=60,
                       extra=[base_values(base.params)])()
            if "res" not in got:
                raise RuntimeError(f"{name}: the fit with the true effect failed: {got['error']}")
            withe = got["res"]
            D = evidence(base, withe)["D"]
            rows.append({"name": name, "truth": eff.name, "parameters": th,
                         "base_chi2_dof": base.chi2 / base.dof, "effect_chi2_dof": withe.chi2 / withe.dof,
                         "fitted": {p.name: withe.params[p.name] for p in eff.params},
                         "substeps": recs[0].substeps or DEFAULT_SUBSTEPS, "delta_bic": D, "missed": bool(D > -D_CRIT), "seconds": round(time.perf_counter() - t0, 1)})
            print(rows[-1], flush=True)
            save()

    if args.effects_first:
        effect_rows()
    for name, eff, th, lat, prot, damp, seed in nones:
        t0 = time.perf_counter()
        d = diagnose([recording(eff, th, lat, prot, damp, seed)], jobs=args.jobs)
        rep = d.report
        rows.append({"name": name, "truth": "none", "verdict": rep["verdict"],
                     "found": [e["label"] for e in rep["effects"]],
                     "base_chi2_dof": rep["base_fit"]["chi2_dof"],
                     "min_delta_bic": rep["selection"].get("min_delta_bic"),
                     "false_discovery": rep["verdict"] in ("explained", "partial"),
                     "substeps": ([t["substeps"] for t in rep["tests"].get("time_step", [])] or [DEFAULT_SUBSTEPS])[0],
                     "seconds": round(time.perf_counter() - t0, 1)})
        print(rows[-1], flush=True)
        save()
    if not args.effects_first:
        effect_rows()
    fd = [r for r in rows if r["truth"] == "none"]
    mi = [r for r in rows if r["truth"] != "none"]
    k, n = sum(r["false_discovery"] for r in fd), len(fd)
    km, nm = sum(r["missed"] for r in mi), len(mi)
    print(f"\nthreshold D_CRIT = {D_CRIT:g}")
    print(f"{'recording':>16} {'truth':>16} {'steps':>5} {'base χ²/dof':>11} {'outcome':>26} {'D':>9} {'s':>6}")
    for r in rows:
        oc = (f"{r['verdict']} {'+'.join(r['found'])}" if r["truth"] == "none" else
              ("missed" if r["missed"] else "detected"))
        dv = r.get("delta_bic") if r["truth"] != "none" else r.get("min_delta_bic")
        print(f"{r['name']:>16} {r['truth']:>16} {r.get('substeps', DEFAULT_SUBSTEPS):5d} {r['base_chi2_dof']:11.3g} {oc:>26} "
              f"{'-' if dv is None else f'{dv:9.1f}':>9} {r['seconds']:6.0f}")
    print(f"false discoveries {k}/{n} (95 % upper bound {upper95(k, n):.0%}); "
          f"misses {km}/{nm} (95 % upper bound {upper95(km, nm):.0%})")


if __name__ == "__main__":
    main()
