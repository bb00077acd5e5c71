"""Calibration of the selection threshold: a parametric bootstrap of base fits.

For each seed recording, the base model is fitted (reference solver on its
full 40-point grid, not the diagnosis' coarse one), and replicates are drawn
from that fit: the fitted model at the recording's own u(t), tracked nodes
and fitted σ, with fresh Gaussian noise.  On every replicate the whole
candidate search of a diagnosis runs (even when the base model fits to
noise) and the smallest evidence D over all candidates is kept
(:func:`panto_mj.discover.diagnose.null_statistic`).  The 5 % point of these
null values is the largest threshold that keeps false discoveries ≤ 5 %.
"""
from __future__ import annotations

import numpy as np

from ..identify.fit import fit
from ..identify.synthetic import synthetic_recording
from ..model.params import ModelSpec
from .diagnose import null_statistic
from .selection import threshold_from_null

__all__ = ["bootstrap_replicates", "calibrate"]


def bootstrap_replicates(rec, n, seed=0):
    """``n`` recordings drawn from the base fit of ``rec`` (same protocol, channels, σ from the fit)."""
    from .locate import estimate_sigma
    import copy
    r0 = copy.copy(rec)
    r0.sigma = estimate_sigma(rec)
    res = fit([r0])
    th = {k: res.params[k] for k in ("a", "b", "s")}
    nodes = "none" if rec.xy is None else list(rec.tracked_nodes)
    out = []
    for i in range(n):
        out.append(synthetic_recording(ModelSpec(rec.lattice), th, rec.u_mm, t_s=rec.t_s,
                                       sigma_R=res.sigma["R_N"], sigma_xy=res.sigma.get("xy_mm", 0.0),
                                       nodes=nodes, seed=seed + i, description="bootstrap replicate"))
    return out, th


def calibrate(seed_recordings, n_per=8, jobs=1, progress=None, seed=1000):
    """Null values of the smallest D and the threshold they imply (see the module docstring)."""
    say = progress or (lambda s: None)
    null, rows = [], []
    for j, rec in enumerate(seed_recordings):
        reps, th = bootstrap_replicates(rec, n_per, seed + 100 * j)
        for i, r in enumerate(reps):
            d = null_statistic([r], jobs=jobs)
            if d is None:
                continue
            null.append(d)
            rows.append({"seed_recording": str(getattr(rec, "path", j)), "replicate": i, "min_delta_bic": d})
            say(f"{rec.path.name if getattr(rec, 'path', None) else j} replicate {i}: min D = {d:.1f}")
    return {"null": rows, **threshold_from_null(np.array(null, float))}
