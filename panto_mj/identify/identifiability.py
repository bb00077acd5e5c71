"""Identifiability flags of a fit: which parameters a recording does not determine, and what would.

A fitted parameter is flagged "not identified by this recording" when

* it ends at a bound of its range (the data push it to the edge: any value
  beyond fits as well, so the number reported is the bound, not a measurement);
* its standard error exceeds its value (the data do not fix even its order
  of magnitude);
* its correlation with another parameter exceeds 0.99 in magnitude (the data
  fix only a combination of the two).

Each flag says what data would identify the parameter.
"""
from __future__ import annotations

import re

import numpy as np

__all__ = ["identifiability_flags", "WOULD_IDENTIFY", "CORR_LIMIT", "NOT_IDENTIFIED"]

CORR_LIMIT = 0.99
BOUND_TOL = 1e-3        # relative distance to a bound (in the fitted coordinate) counted as "at the bound"
NOT_IDENTIFIED = "not identified by this recording"

WOULD_IDENTIFY = {
    "a": "node positions (fibre stretch), or a test to larger u where the fibres stretch",
    "b": "node positions along the fibres (their bending shape), or a specimen of another aspect ratio, "
         "which weighs bending against pivot shear differently",
    "s": "node positions (the pivot angles), or a specimen of another aspect ratio",
    "c_visc": "tests at two grip speeds, or a hold (force relaxation)",
    "tau_f": "an unloading branch (the hysteresis loop), or a hold",
    "psi_y": "an unloading branch after a shear beyond the yield angle (the permanent set)",
    "k_grip": "node positions (the lattice's own travel against the machine's), or a stiffer specimen",
    "k_pivot": "node positions at the pivots under load",
    "defect_factor": "node positions around the defect (the local distortion)",
    "k2_axial": "a test that stretches the fibres further, with node positions",
    "kappa_shear": "a test to larger shear angles (the locking rise)",
    "psi_jam": "a test to larger shear angles, closer to the jam angle (the locking rise)",
    "tau_c": "an unloading branch (the hysteresis loop of crossing friction)",
    "psi_c": "closely spaced samples in the first mm of travel (where the crossings stick), or an unloading branch",
}


def _base_name(name):
    return re.sub(r"_\d+$", "", name) if name not in WOULD_IDENTIFY else name


def identifiability_flags(free, x, lo, hi, values, stderr, names, corr) -> dict:
    """name → {'reasons': [...], 'verdict': NOT_IDENTIFIED, 'would_identify': text} for each flagged parameter.

    ``free``: ParamSpecs; ``x, lo, hi``: fitted coordinates and bounds; ``values, stderr``: dicts in the
    parameters' units; ``names``/``corr``: correlation matrix of the free parameters.
    """
    out = {}
    corr = np.asarray(corr, float)
    for i, p in enumerate(free):
        reasons = []
        span = max(abs(hi[i] - lo[i]), 1e-300)
        if abs(x[i] - lo[i]) <= BOUND_TOL * span or abs(hi[i] - x[i]) <= BOUND_TOL * span:
            which = "lower" if abs(x[i] - lo[i]) <= abs(hi[i] - x[i]) else "upper"
            reasons.append(f"at its {which} bound {p.lower if which == 'lower' else p.upper:g} {p.unit}")
        se, v = stderr.get(p.name), values.get(p.name)
        if se is not None and v is not None and np.isfinite(se) and se > abs(v):
            reasons.append(f"standard error {se:.3g} exceeds the value {v:.3g} {p.unit}")
        if corr.shape == (len(names), len(names)) and np.all(np.isfinite(corr)):
            for j, q in enumerate(names):
                if j != i and abs(corr[i, j]) > CORR_LIMIT:
                    reasons.append(f"correlation {corr[i, j]:+.4f} with {q}")
        if reasons:
            out[p.name] = {"reasons": reasons, "verdict": NOT_IDENTIFIED,
                           "would_identify": WOULD_IDENTIFY.get(_base_name(p.name),
                                                                "a recording that exercises this effect")}
    return out
