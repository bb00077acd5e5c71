"""cProfile of the slow discovery cases (where the time goes), for docs/results/profiles.md.

    python benchmarks/profile_discovery.py CASE [--out prof.pstats] [--seconds N]

CASE: ``real`` (data/real/ 20×5 woven-fabric curve), ``real30x5`` (data/real/ 30×5, the 150 × 450 mm
specimen), ``cycle12x2`` (a 12×2 cycle with pivot
plasticity ψ_y = 0.2 rad and a weak pivot, factor 0.15, with positions).  Runs ``diagnose`` on one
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
    raise SystemExit(f"unknown case {name!r}: real, real30x5 or cycle12x2")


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
    args = ap.parse_args()
    rec = case(args.case)
    prof = cProfile.Profile()
    if args.seconds:
        signal.signal(signal.SIGALRM, _alarm)
        signal.setitimer(signal.ITIMER_REAL, args.seconds)
    t0 = time.perf_counter()
    stopped = False
    prof.enable()
    try:
        d = diagnose([rec], jobs=1, physics=args.physics)
    except _Stop:
        stopped, d = True, None
    finally:
        prof.disable()
        signal.setitimer(signal.ITIMER_REAL, 0)
    wall = time.perf_counter() - t0
    print(f"{args.case}: {'stopped after' if stopped else 'finished in'} {wall:.0f} s")
    if d is not None:
        r = d.report
        print(f"verdict {r['verdict']}, effects {[e['label'] for e in r['effects']]}, "
              f"base chi2/dof {r['base_fit']['chi2_dof']:.3g}, "
              f"improved {(r.get('improved_fit') or {}).get('chi2_dof')}")
    if args.out:
        prof.dump_stats(args.out)
    st = pstats.Stats(prof)
    st.sort_stats("cumulative").print_stats(args.top)


if __name__ == "__main__":
    main()
