"""Regenerate every shipped recording in data/ (deterministic: fixed seeds).

    python data/make_data.py [OUTDIR]        # default OUTDIR: the folder of this script

Each recording is a synthetic bias-extension test in the panto-recording/1
format (shared/recording-format.md): the noise-free values come from the
reference Piola–Hencky model (:func:`panto_mj.solve.reference.solve_path`, Newton
displacement control, cosine bending, u_max = 12 mm) evaluated at exactly the
sampled grip displacements, then Gaussian noise of known σ is added and the
values are rounded to the stated instrument resolution.  See data/README.md.

Units: u in mm, t in s, R in N, positions in mm; a in N/mm, b and s in N·mm.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

try:
    import panto_mj  # noqa: F401
except ImportError:  # run as a script from a checkout: the package sits next to data/
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model import build_model  # noqa: E402
from panto_mj.io.recording import make_recording, write_recording  # noqa: E402
from panto_mj.solve.reference import solve_path  # noqa: E402

__all__ = ["TRUTH", "SIGMA", "U_MAX_MM", "SPEED_MM_S", "N_SAMPLES", "DATASETS", "make_all",
           "make_one", "sample_u", "truth_path"]

TRUTH = (6.5, 2.0, 2.2)             # a N/mm, b N·mm, s N·mm (seed paper Fig. 13 best fit)
SIGMA = {"R_N": 0.002, "xy_mm": 0.05}
U_MAX_MM = 12.0                      # final grip travel, mm
SPEED_MM_S = 0.1                     # constant grip speed, mm/s
N_SAMPLES = 200
RES = {"u_mm": 6, "t_s": 5, "R_N": 6, "xy_mm": 5}   # decimals kept (instrument resolution)


def _odd_column_pivots(lat: Lattice) -> list:
    """Pivots at odd i (every other column of pivots; for 20x3 the rows j = 0, ±2): 1-based numbers."""
    return [int(k) + 1 for k in lat.pivots if lat.main_ij[k, 0] % 2 == 1]


def _all_pivots(lat: Lattice) -> list:
    return [int(k) + 1 for k in lat.pivots]


# name: (lattice, tracked nodes (function of the lattice) or None, force seed, position seed, words)
DATASETS = {
    "paper_like": (Lattice(6, 1, 13.0, 4), _all_pivots, 1201, 1202,
                   "the positions of every pivot (main nodes 3-9; the grip nodes 1, 2, 10, 11 are "
                   "not tracked)"),
    "paper_like_force_only": (Lattice(6, 1, 13.0, 4), None, 1201, None,
                              "no positions (the same force samples as paper_like: same seed)"),
    "lattice_20x3": (Lattice(20, 3, 13.0, 4), _odd_column_pivots, 2001, 2002,
                     "the positions of the 30 pivots in the odd columns i = 1, 3, ..., 19 (rows "
                     "j = 0 and ±2, every other column of pivots; 30 of the 66 pivots)"),
}


def _round(x, decimals):
    """Round to ``decimals`` decimal places (the nearest double to the decimal, so it prints short)."""
    return np.round(np.asarray(x, float), decimals)


def sample_u() -> np.ndarray:
    """The sampled grip displacements, mm: 200 values from 0 to 12 mm, evenly spaced (rounded to 1e-6 mm)."""
    return _round(np.linspace(0.0, U_MAX_MM, N_SAMPLES), RES["u_mm"])


def truth_path(lat: Lattice, u_mm):
    """Noise-free path of the reference model at exactly ``u_mm`` (mm), as a PathResult."""
    model = build_model(lat, TRUTH, u_max=U_MAX_MM)
    res = solve_path(model, lams=np.asarray(u_mm) / U_MAX_MM, method="newton")
    if not res.ok:
        raise RuntimeError(f"{lat.describe()}: reference solve failed: {res.message}")
    return res


def make_one(name: str, outdir, cache=None):
    """Write recording ``name`` (a key of :data:`DATASETS`) into ``outdir``; returns the paths."""
    lat, tracked_fn, seed_R, seed_xy, tracked_words = DATASETS[name]
    u = sample_u()
    t = _round(u / SPEED_MM_S, RES["t_s"])
    key = tuple(lat.spec().values())
    cache = {} if cache is None else cache
    if key not in cache:
        cache[key] = truth_path(lat, u)
    res = cache[key]
    R = _round(res.R + np.random.default_rng(seed_R).normal(0.0, SIGMA["R_N"], len(u)), RES["R_N"])
    xy, sigma = None, {"R_N": SIGMA["R_N"]}
    if tracked_fn is not None:
        nodes = tracked_fn(lat)
        xy = np.full((len(u), lat.n_main, 2), np.nan)
        noise = np.random.default_rng(seed_xy).normal(0.0, SIGMA["xy_mm"], (len(u), len(nodes), 2))
        idx = np.array(nodes) - 1
        xy[:, idx] = _round(res.main_xy[:, idx] + noise, RES["xy_mm"])
        sigma["xy_mm"] = SIGMA["xy_mm"]
    a, b, s = TRUTH
    desc = (f"Synthetic bias-extension test of the {lat.nx}x{lat.ny} lattice (pitch {lat.pitch_mm:g} mm, "
            f"{lat.subdivisions} links per fiber segment), made by data/make_data.py. Noise-free values: "
            f"the reference Piola-Hencky model (panto_mj.solve.reference.solve_path, Newton, cosine bending, "
            f"u_max = {U_MAX_MM:g} mm) with the seed paper's best fit a = {a} N/mm, b = {b} N*mm, "
            f"s = {s} N*mm, evaluated at exactly the sampled u. Monotonic loading from u = 0 to "
            f"{U_MAX_MM:g} mm at a constant {SPEED_MM_S:g} mm/s, {N_SAMPLES} samples. Gaussian noise "
            f"added: R sigma = {SIGMA['R_N']} N (numpy default_rng seed {seed_R})"
            + (f", positions sigma = {SIGMA['xy_mm']} mm per coordinate (seed {seed_xy})"
               if tracked_fn else "")
            + f"; recorded: {tracked_words}. Rounded to {10.0 ** -RES['R_N']:g} N"
            + (f" and {10.0 ** -RES['xy_mm']:g} mm." if tracked_fn else "."))
    rec = make_recording(lat, u, R, xy=xy, t_s=t, sigma=sigma, description=desc)
    rec.comments = ["# synthetic recording, regenerate with: python data/make_data.py (see data/README.md)"]
    return write_recording(rec, Path(outdir) / name)


def make_all(outdir) -> dict:
    """Regenerate every recording of :data:`DATASETS` into ``outdir``; returns name -> (json, csv)."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    cache = {}
    return {name: make_one(name, outdir, cache) for name in DATASETS}


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent
    for name, paths in make_all(out).items():
        print(f"{name}: wrote " + ", ".join(str(p) for p in paths))
