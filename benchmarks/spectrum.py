"""Hand-set vs spectrum-chosen twin dynamics: steps and accuracy of the quasi-static run, in one run.

    python benchmarks/spectrum.py [--rho 0.3] [--set tuning|heldout|all] [--predictor quadratic|secant]

The spectrum rule (``Dynamics(rule='spectrum', rho=ρ)``, :mod:`panto_mj.twin.spectrum`)
has one free number, ρ, the contraction per step of the slowest linear mode.
It was chosen (ρ = 0.3) on the *tuning* set — bias extension of the paper
specimen and 20×3 at 20 points and 60×10 at 10 points (secant predictor), a = 6.5 N/mm,
b = 2.0 N·mm, s = 2.2 N·mm — and is checked here on a *held-out* set it was
not tuned on: shear, point load and misaligned compression, other lattices
(8×2 with 3 links per segment, 16×1 with 2) and the Eq. 16 stiffnesses at
Y = 1700 MPa (a = 369.9 N/mm, b = 23.1 N·mm, s = 4.89 N·mm).  For every case
it prints the MuJoCo steps and the largest reaction error
max|R_mj − R_ref| / max|R_ref| against the reference Newton path for the
hand-set dynamics (τ = 3e-5 s, ζ = 1) and the spectrum-chosen ones, and
counts the cases where the rule is worse (more steps, or an error over the
1e-4 accuracy target).  Step counts are deterministic; no times are printed.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
ROOT = _HERE.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("PANTO_MJ_CACHE", str(Path(tempfile.gettempdir()) / "panto_mj_bench_cache"))

import numpy as np  # noqa: E402

from panto_mj.model import build_model  # noqa: E402
from panto_mj.model.lattice import Lattice, paper_specimen  # noqa: E402
from panto_mj.model.loading import LoadCase  # noqa: E402
from panto_mj.solve.reference import solve_path  # noqa: E402
from panto_mj.twin.options import Dynamics  # noqa: E402
from panto_mj.twin.quasistatic import SimOptions, simulate  # noqa: E402
from panto_mj.twin.read import read_twin  # noqa: E402
from panto_mj.twin.spec import model_to_spec  # noqa: E402

PAPER, EQ16 = (6.5, 2.0, 2.2), (369.871239, 23.116952, 4.888446)
BIAS, SHEAR, POINT = LoadCase(), LoadCase("shear"), LoadCase("point_load")
COMP = LoadCase("compression", misalignment_deg=0.5)
TUNING = [("specimen bias", paper_specimen(), PAPER, BIAS, 12.0, 20),
          ("20x3 bias", Lattice(20, 3, 13.0, 4), PAPER, BIAS, 12.0, 20),
          ("60x10 bias", Lattice(60, 10, 13.0, 4), PAPER, BIAS, 12.0, 10)]
HELDOUT = [("specimen shear", paper_specimen(), PAPER, SHEAR, 12.0, 20),
           ("specimen point load", paper_specimen(), PAPER, POINT, 12.0, 20),
           ("20x3 shear", Lattice(20, 3, 13.0, 4), PAPER, SHEAR, 12.0, 20),
           ("20x3 compression", Lattice(20, 3, 13.0, 4), PAPER, COMP, -12.0, 20),
           ("8x2/3 bias", Lattice(8, 2, 10.0, 3), PAPER, BIAS, 10.0, 20),
           ("16x1/2 bias Eq.16", Lattice(16, 1, 13.0, 2), EQ16, BIAS, 12.0, 20),
           ("specimen bias Eq.16", paper_specimen(), EQ16, BIAS, 12.0, 20),
           ("20x3 point load Eq.16", Lattice(20, 3, 13.0, 4), EQ16, POINT, 12.0, 20)]


def run(case, rho, predictor):
    name, lat, abs_, test, umax, pts = case
    model = build_model(lat, abs_, u_max=umax, test=test)
    ref = solve_path(model, pts, "newton")
    scale = float(np.max(np.abs(ref.R)))
    out = {}
    for label, dyn in (("hand", Dynamics()), ("spectrum", Dynamics(rule="spectrum", rho=rho))):
        tw = read_twin(model_to_spec(model, dynamics=dyn))
        res = simulate(tw, SimOptions(points=pts, twin_dynamics=True, predictor=predictor))
        out[label] = (res.steps, float(np.max(np.abs(res.R - ref.R[1:]))) / scale, res.status.value,
                      tw.meta["dynamics"])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rho", type=float, default=0.3)
    ap.add_argument("--set", choices=["tuning", "heldout", "all"], default="all")
    ap.add_argument("--predictor", choices=["quadratic", "secant"], default="quadratic",
                    help="predictor of both runs (the rule was tuned with 'secant', the old default)")
    args = ap.parse_args()
    sets = {"tuning": TUNING, "heldout": HELDOUT, "all": TUNING + HELDOUT}[args.set]
    head = ["case", "set", "steps hand", "steps spectrum", "R err hand", "R err spectrum", "tau_s", "zeta",
            "status"]
    rows, worse = [], {"tuning": [0, 0], "heldout": [0, 0]}
    for case in sets:
        which = "tuning" if case in TUNING else "heldout"
        r = run(case, args.rho, args.predictor)
        (sh, eh, st_h, _), (ss, es, st_s, dyn) = r["hand"], r["spectrum"]
        bad = ss > sh or es > 1e-4 or st_s != "settled"
        worse[which][0] += int(bad)
        worse[which][1] += 1
        rows.append([case[0], which, str(sh), str(ss), f"{eh:.1e}", f"{es:.1e}", f"{dyn['tau_s']:.2e}",
                     f"{dyn['zeta']:.2e}", f"{st_h}/{st_s}"])
        print(" ".join(rows[-1]), file=sys.stderr, flush=True)
    w = [max(len(h), *(len(c[i]) for c in rows)) for i, h in enumerate(head)]
    print(f"spectrum rule rho = {args.rho}, predictor {args.predictor}: hand-set tau = 3e-5 s, zeta = 1 "
          f"vs chosen from lambda_min")
    print("  ".join(h.rjust(n) for h, n in zip(head, w)))
    for c in rows:
        print("  ".join(v.rjust(n) for v, n in zip(c, w)))
    for k, (b, n) in worse.items():
        if n:
            print(f"{k}: the rule is worse (more steps or error > 1e-4) in {b} of {n} cases")
    return 0


if __name__ == "__main__":
    sys.exit(main())
