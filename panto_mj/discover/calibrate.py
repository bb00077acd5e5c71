"""Calibration of the selection threshold: a parametric bootstrap of base fits.

For each seed recording, the base model is fitted (reference solver on its
full 40-point grid, not the diagnosis' coarse one), and replicates are drawn
from that fit: the fitted model at the recording's own u(t), tracked nodes
and fitted σ, with fresh Gaussian noise.  The noise-free replicate comes
from ``generator`` (:mod:`panto_mj.discover.generators`): the MuJoCo twin or
the arc-length path, so that the diagnosis never fits the numbers of its
own forward model, or that forward model itself (``"forward"``).  On every
replicate the whole candidate search of a diagnosis runs (even when the
base model fits to noise) and the smallest evidence D over all candidates
is kept (:func:`panto_mj.discover.diagnose.null_statistic`).  The 5 % point
of these null values is the largest threshold that keeps false discoveries
≤ 5 %; with k of n replicates below −D_CRIT, the exact (Clopper–Pearson)
one-sided 95 % upper bound on the false-discovery rate is reported.
Replicates run in parallel, one diagnosis per worker.
"""
from __future__ import annotations

import copy

import numpy as np

from ..identify.fit import fit
from ..identify.synthetic import synthetic_recording
from ..model.params import ModelSpec
from ..parallel.executor import Executor, LocalExecutor
from .diagnose import null_statistic
from .generators import base_prediction, base_recording
from .locate import estimate_sigma
from .selection import threshold_from_null

__all__ = ["bootstrap_replicates", "calibrate"]


def bootstrap_replicates(rec, n, seed=0, generator="forward", start=0):
    """``n`` recordings drawn from the base fit of ``rec`` (same protocol, channels, σ from the fit).

    Replicate ``i`` (``start ≤ i < start + n``) uses noise seed ``seed + i``, so a run can be continued
    where an earlier one stopped and give the same replicates.  The replicates carry σ in their
    metadata when ``rec`` did (else the diagnosis estimates it)."""
    r0 = copy.copy(rec)
    r0.sigma = estimate_sigma(rec)
    res = fit([r0])
    th = {k: res.params[k] for k in ("a", "b", "s")}
    nodes = "none" if rec.xy is None else list(rec.tracked_nodes)
    sR, sxy = res.sigma["R_N"], res.sigma.get("xy_mm", 0.0)
    out = []
    if generator == "forward":
        for i in range(start, start + n):
            r = synthetic_recording(ModelSpec(rec.lattice), th, rec.u_mm, t_s=rec.t_s, sigma_R=sR, sigma_xy=sxy,
                                    nodes=nodes, seed=seed + i, description="bootstrap replicate")
            if not rec.sigma:
                r.sigma = {}
            out.append(r)
        return out, th
    pred = base_prediction(rec.lattice, th, rec.u_mm, generator)
    for i in range(start, start + n):
        out.append(base_recording(rec.lattice, th, rec.u_mm, t_s=rec.t_s, sigma_R=sR, sigma_xy=sxy,
                                  nodes="none" if rec.xy is None else "pivots", sigma_in_json=bool(rec.sigma),
                                  seed=seed + i, generator=generator, prediction=pred))
    return out, th


def _null(rec):
    """The null statistic of one replicate (module-level: it travels to worker processes)."""
    return null_statistic([rec], jobs=1)


def calibrate(seed_recordings, n_per=8, jobs=1, progress=None, seed=1000, generator="forward", names=None,
              start=0):
    """Null values of the smallest D and the threshold they imply (see the module docstring).

    Parameters
    ----------
    seed_recordings : list of Recording
        Base-model-like recordings whose protocol, channels and σ the replicates copy.
    n_per : int
        Replicates per seed recording.
    jobs : int or Executor
        Replicates diagnosed at once (each diagnosis in one process).
    generator : {'mujoco', 'riks', 'forward'} or list of them (one per seed recording)
    names : list of str, optional
        Names of the seed recordings in the output (default: their paths).
    start : int or list of int
        Index of the first replicate per seed recording (to continue an earlier run; default 0).
    """
    say = progress or (lambda s: None)
    gens = list(generator) if isinstance(generator, (list, tuple)) else [generator] * len(seed_recordings)
    starts = list(start) if isinstance(start, (list, tuple)) else [start] * len(seed_recordings)
    reps, meta = [], []
    for j, rec in enumerate(seed_recordings):
        name = (names[j] if names else None) or str(getattr(rec, "path", None) or j)
        rr, th = bootstrap_replicates(rec, n_per, seed + 100 * j, gens[j], start=starts[j])
        say(f"{name}: {len(rr)} replicates from the base fit a = {th['a']:.4g}, b = {th['b']:.4g}, "
            f"s = {th['s']:.4g} ({gens[j]})")
        reps += rr
        meta += [(name, starts[j] + i, gens[j]) for i in range(len(rr))]
    ex = jobs if isinstance(jobs, Executor) else LocalExecutor(max(1, int(jobs)))
    done = (lambda i, d: say(f"{meta[i][0]} replicate {meta[i][1]}: min D = "
                             f"{'-' if d is None else f'{d:.2f}'}"))
    vals = ex.map(_null, reps, on_result=done)
    rows = [{"seed_recording": m[0], "replicate": m[1], "generator": m[2], "min_delta_bic": d}
            for m, d in zip(meta, vals) if d is not None]
    return {"null": rows, **threshold_from_null(np.array([r["min_delta_bic"] for r in rows], float))}
