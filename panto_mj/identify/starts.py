"""Multi-start search: where a least-squares fit should begin.

Force-only recordings, hysteresis and strong compliances give the misfit
surface in (a, b, s, effect parameters) several valleys; the Eq. 16 ratios
a : b : s (≈ 75 : 5 : 1 at ν = 0.4) can sit in the wrong one.  This module
scores a coarse grid of starting points at the price of one forward solve
each, exactly optimised over a common stiffness scale:

* the energy is homogeneous of degree one in every parameter whose unit
  holds a force (a, b, s, k_grip, k_pivot, τ_f, c_visc): scaling them all by
  c leaves every equilibrium (and every history) unchanged and multiplies
  R by c — the Y-scaling of seed paper §3 generalised — so the best c is
  the linear least-squares factor on the force channel;
* the grid is the product of a few ratios a/s, b/s (log-spaced, two decades
  around one) and each effect's :attr:`ParamSpec.grid` values.
"""
from __future__ import annotations

import itertools

import numpy as np

from .forward import Forward
from ..model.params import ModelSpec

__all__ = ["grid_starts", "search", "scalable"]

A_OVER_S = (1.0, 8.0, 64.0)     # –; with s = 1 N·mm before scaling: a in N/mm
B_OVER_S = (0.25, 1.0, 4.0)     # –


def scalable(p) -> bool:
    """A parameter whose unit holds a force (N): the energy scales with it."""
    return "N" in p.unit


def grid_starts(spec: ModelSpec, extra: list[dict] | None = None) -> list[dict]:
    """Starting points: ratio grid × effect grids, plus ``extra`` (e.g. Eq. 16 or a base fit)."""
    free = {p.name: p for p in spec.free_params}
    eff = [p for p in spec.free_params if p.name not in ("a", "b", "s")]
    eff_vals = [p.grid or ((p.start,) if p.start is not None else ()) for p in eff]
    out = []
    for ra, rb in itertools.product(A_OVER_S, B_OVER_S):
        base = {"a": ra, "b": rb, "s": 1.0}
        for combo in itertools.product(*eff_vals):
            out.append({**base, **{p.name: v for p, v in zip(eff, combo)}})
    for e in extra or []:
        for combo in itertools.product(*eff_vals):
            if e:
                out.append({**{p.name: v for p, v in zip(eff, combo)}, **e})
    return [{k: v for k, v in th.items() if k in free} for th in out]


def search(recs, spec: ModelSpec, starts: list[dict], sigma: dict, forward=Forward, keep: int = 2):
    """Score ``starts`` (one forward solve each, best common scale) and return the ``keep`` best.

    Parameters
    ----------
    recs : list of Recording
    spec : ModelSpec
        The model to fit; its ``fixed`` parameters are not scaled.
    starts : list of dict
        Parameter values (units of ``spec``); force-unit values are rescaled.
    sigma : dict
        σ per channel, N and mm (``R_N``, ``xy_mm``).
    forward : class
        Forward model (``forward(recording, spec).predict(theta)``).

    Returns
    -------
    list of (χ², θ) sorted by χ² (–, dict); points whose solve failed are left out.
    """
    from .fit import SOLVE_ERRORS, _default, _forward_for, recording_specs
    tmpl, specs = recording_specs(recs, spec)
    fwds = [_forward_for(forward, r, sp) for r, sp in zip(recs, specs)]
    # parameters the recordings add (alpha, beta of a dynamic recording) start where a fit starts
    extra = {p.name: _default(p) for p in tmpl.free_params if p.name not in {q.name for q in spec.free_params}}
    free = {p.name: p for p in tmpl.free_params if p.name in extra or p in spec.free_params}
    fixed_scale = [k for k in spec.fixed if k in ("a", "b", "s")]
    sR, sx = sigma.get("R_N", 1.0), sigma.get("xy_mm", 1.0)
    scored = []
    for th in starts:
        th = {k: float(np.clip(v, free[k].lower * 1.01, free[k].upper / 1.01)) for k, v in th.items()}
        th = {**extra, **th}
        try:
            preds = [f.predict(th) for f in fwds]
        except SOLVE_ERRORS:
            continue
        num = den = 0.0
        for r, p in zip(recs, preds):
            m = np.isfinite(r.R_N)
            num += float(p.R[m] @ r.R_N[m])
            den += float(p.R[m] @ p.R[m])
        c = num / den if (den > 0 and num > 0 and not fixed_scale) else 1.0
        chi2 = 0.0
        for r, p in zip(recs, preds):
            d = (c * p.R - r.R_N) / sR
            chi2 += float(np.nansum(d * d))
            if r.xy is not None and "xy_mm" in sigma:
                d = (p.xy - r.xy) / sx
                chi2 += float(np.nansum(d * d))
        if not np.isfinite(chi2):
            continue
        scaled = {k: (v * c if k in free and scalable(free[k]) else v) for k, v in th.items()}
        scaled = {k: float(np.clip(v, free[k].lower * 1.01, free[k].upper / 1.01)) for k, v in scaled.items()}
        scored.append((chi2, scaled))
    scored.sort(key=lambda t: t[0])
    return scored[:keep]
