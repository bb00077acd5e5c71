"""cProfile of the slow discovery cases (where the time goes), for docs/results/profiles.md.

    python benchmarks/profile_discovery.py CASE [--out prof.pstats] [--seconds N]

CASE: ``real`` (data/real/ 20×5 woven-fabric curve), ``real30x5`` (data/real/ 30×5, the 150 × 450 mm
specimen), ``rec_NN`` (a concealed recording of data/concealed/, e.g. the 12×2 rupture sheet rec_45),
``cycle12x2`` (a 12×2 cycle with pivot plasticity ψ_y = 0.2 rad and a weak pivot, factor 0.15, with
positions), ``dyn4x1`` (a dynamic ramp-and-hold of a 4×1 sheet with pivot friction, force only).  Runs ``diagnose`` on one
worker (jobs=1, so the profile sees every fit).  ``--seconds N`` stops the run after N s (SIGALRM)
and keeps the partial profile.  Prints the top functions by cumulative time and the call counts of
the solver entry points.
"""
from __future__ import annotations

import argparse
import cProfile
import pstats
import signal
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from panto_mj.discover.diagnose import diagnose  # noqa: E402
from panto_mj.io.recording import read_recording  # noqa: E402


def case(name):
    if name == "real":
        return read_recording(ROOT / "data" / "real" / "cao2008_glass_plain_115x230")
    if name == "real30x5":
        return read_recording(ROOT / "data" / "real" / "cao2008_glass_plain_150x450")
    if name == "cycle12x2":
        from panto_mj.identify.synthetic import synthetic_recording
        from panto_mj.model.effects import LocalDefect, PivotPlasticity
        from panto_mj.model.lattice import Lattice
        from panto_mj.model.params import ModelSpec
        up = np.linspace(0, 12, 31)
        u = np.concatenate([up, up[::-1][1:]])
        spec = ModelSpec(Lattice(12, 2, 13.0, 4), u_max=12.0, effects=[PivotPlasticity(), LocalDefect(pivot=16)])
        return synthetic_recording(spec, {"a": 6.5, "b": 2.0, "s": 2.2, "psi_y": 0.2, "defect_factor": 0.15},
                                   u, seed=11, description="12x2 cycle: pivot plasticity + weak pivot 16")
    if name == "dyn4x1":
        return dynamic_case()
    if name.startswith("rec_"):
        return read_recording(ROOT / "data" / "concealed" / name)
    raise SystemExit(f"unknown case {name!r}: real, real30x5, cycle12x2, dyn4x1 or a concealed recording rec_NN")


def dynamic_case(tau_f=0.01, seed=0):
    """4x1 (2 links per segment) ramp-and-hold, 3 mm in 3 ms then 4 ms hold, sampled every 0.1 ms, with
    pivot friction τ_f (N·mm), α = 300 1/s, β = 1e-5 s, σ = 1e-4 N (the case of docs/guide/dynamics.md)."""
    from panto_mj.io.recording import make_recording
    from panto_mj.model.dynamic import Dynamics
    from panto_mj.model.effects import PivotFriction
    from panto_mj.model.inertia import SPECIMEN_INERTIA
    from panto_mj.model.lattice import Lattice
    from panto_mj.model.motion import ramp_and_hold
    from panto_mj.model.params import ModelSpec
    from panto_mj.solve.dynamics import solve_dynamic
    lat = Lattice(4, 1, 10.0, 2)
    mo = ramp_and_hold(3.0, 0.003, 0.004, 1e-4)
    spec = ModelSpec(lat, u_max=3.0, effects=[PivotFriction()], dynamics=Dynamics(SPECIMEN_INERTIA))
    m = spec.build({"a": 6.5, "b": 2.0, "s": 2.2, "tau_f": tau_f, "alpha": 300.0, "beta": 1e-5})
    r = solve_dynamic(m, mo, substeps=16)
    R = r.R_N + np.random.default_rng(seed).normal(0, 1e-4, len(r.R_N))
    return make_recording(lat, mo.u_mm, R, t_s=mo.t_s, sigma={"R_N": 1e-4}, mass=SPECIMEN_INERTIA,
                          description="4x1 ramp-and-hold with pivot friction")


class _Stop(BaseException):       # not an Exception: the candidate fits catch those
    pass


def _alarm(*_):
    raise _Stop


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("case")
    ap.add_argument("--out", default=None)
    ap.add_argument("--seconds", type=float, default=0.0)
    ap.add_argument("--top", type=int, default=45)
    ap.add_argument("--physics", default="default", help="candidate library: default or woven")
    ap.add_argument("--progress", action="store_true", help="print the diagnosis' progress with wall times")
    ap.add_argument("--no-profile", action="store_true", help="time only (no cProfile overhead)")
    args = ap.parse_args()
    rec = case(args.case)
    prof = cProfile.Profile()
    if args.seconds:
        signal.signal(signal.SIGALRM, _alarm)
        signal.setitimer(signal.ITIMER_REAL, args.seconds)
    t0 = time.perf_counter()
    stopped = False
    c0 = time.process_time()
    say = (lambda m: print(f"[{time.perf_counter() - t0:7.1f} s wall, {time.process_time() - c0:7.1f} s CPU] {m}",
                           flush=True)) if args.progress else None
    if not args.no_profile:
        prof.enable()
    try:
        d = diagnose([rec], jobs=1, physics=args.physics, progress=say)
    except _Stop:
        stopped, d = True, None
    finally:
        prof.disable()
        signal.setitimer(signal.ITIMER_REAL, 0)
    wall = time.perf_counter() - t0
    print(f"{args.case}: {'stopped after' if stopped else 'finished in'} {wall:.0f} s wall, "
          f"{time.process_time() - c0:.0f} s CPU (one process: jobs=1)")
    if d is not None:
        r = d.report
        print(f"verdict {r['verdict']}, effects {[e['label'] for e in r['effects']]}, "
              f"base chi2/dof {r['base_fit']['chi2_dof']:.3g}, "
              f"improved {(r.get('improved_fit') or {}).get('chi2_dof')}")
    if args.no_profile:
        return
    if args.out:
        prof.dump_stats(args.out)
    st = pstats.Stats(prof)
    st.sort_stats("cumulative").print_stats(args.top)


if __name__ == "__main__":
    main()
