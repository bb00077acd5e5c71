"""Regenerate the three-test recordings of one material in data/tests/ (deterministic: fixed seeds).

    python data/tests/make_tests.py [OUTDIR]     # default OUTDIR: the folder of this script

One material (a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm, the seed paper's best
fit), three tests of specimens with the same pitch (13 mm), fiber angle (90°)
and 4 links per segment, so one a, b, s describes all of them:

* ``bias``: bias extension of the paper specimen (6x1), u = 0 → 12 mm;
* ``shear``: shear of a 6x1 specimen, right grip along +y, u = 0 → 12 mm;
* ``point``: point load on a 6x2 specimen, left grip only, the right-edge node
  with the smallest |y| (node 17, i = 6, j = 0) pulled along +y, u = 0 → 12 mm.

Force only (no positions), 61 evenly spaced samples each, Gaussian noise of
σ_R = 0.001 N (the paper's load cell precision) with seeds 1401, 1402, 1403,
values rounded to 1e-6 N.  The truth is the reference model
(:func:`panto_mj.identify.synthetic.synthetic_recording`, Newton in
displacement control at exactly the sampled u).  Units: u in mm, R in N.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

try:
    import panto_mj  # noqa: F401
except ImportError:  # run as a script from a checkout
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from panto_mj.identify.synthetic import synthetic_recording  # noqa: E402
from panto_mj.io.recording import write_recording  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.loading import LoadCase  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402

__all__ = ["TRUTH", "SIGMA_R", "TESTS", "make_one", "make_all"]

TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}
SIGMA_R = 0.001
N_SAMPLES = 61
TESTS = {
    "bias": (Lattice(6, 1, 13.0, 4), LoadCase(), 12.0, 1401),
    "shear": (Lattice(6, 1, 13.0, 4), LoadCase("shear"), 12.0, 1402),
    "point": (Lattice(6, 2, 13.0, 4), LoadCase("point_load", node=17, direction_deg=90.0), 12.0, 1403),
}


def make_one(name: str):
    """The recording ``name`` of :data:`TESTS`, in memory."""
    lat, test, umax, seed = TESTS[name]
    u = np.round(np.linspace(0.0, umax, N_SAMPLES), 6)
    rec = synthetic_recording(ModelSpec(lat, test=test), TRUTH, u, sigma_R=SIGMA_R, nodes="none", seed=seed,
                              description=f"synthetic {test.label()} test of a {lat.nx}x{lat.ny} specimen; "
                                          f"truth a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm; "
                                          f"sigma_R = {SIGMA_R} N, seed {seed} (data/tests/make_tests.py)")
    rec.R_N = np.round(rec.R_N, 6)
    return rec


def make_all(outdir=None) -> list:
    """Write every recording of :data:`TESTS` into ``outdir``; returns the stems written."""
    out = Path(outdir) if outdir else Path(__file__).resolve().parent
    out.mkdir(parents=True, exist_ok=True)
    stems = []
    for name in TESTS:
        write_recording(make_one(name), out / name)
        stems.append(out / name)
    return stems


if __name__ == "__main__":
    for s in make_all(sys.argv[1] if len(sys.argv) > 1 else None):
        print(f"wrote {s}.json, {s}.csv")
