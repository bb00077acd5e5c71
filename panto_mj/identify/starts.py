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


def search(recs, spec: ModelSpec, starts: list[dict], sigma: dict, forward=Forward, keep: int = 2,
           bound: bool = True):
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
    bound : bool
        History models on the reference forward model: abandon a start's step-by-step solve as soon as
        its misfit so far rules it out (see Notes); the result is the same as without.

    Returns
    -------
    list of (χ², θ) sorted by χ² (–, dict); points whose solve failed are left out.

    Notes
    -----
    **Bounded search (history models).**  The χ² of a start is a sum of non-negative terms over the
    samples, minimised over the common scale c.  After the first i samples of its step-by-step solve,
    min over every real c of the terms so far, plus the position terms so far, is a lower bound on its
    final χ² (adding samples adds non-negative terms, and the final c is one of the c minimised over).
    Once ``keep`` starts are complete, a start whose lower bound exceeds the ``keep``-th best complete
    χ² cannot be among the ``keep`` best: its solve is abandoned there.  The starts returned are
    therefore exactly those of the unbounded search (ties broken by the order of ``starts`` in both);
    only the solves of starts that would be discarded are cut short.  The starts are solved last
    first (the ``extra`` points of :func:`grid_starts`, e.g. a base fit, come last and are usually
    good), which only changes how early the bound bites.
    """
    from .fit import SOLVE_ERRORS, _default, forward_for, recording_specs
    from ..solve.history import Abandoned
    tmpl, specs = recording_specs(recs, spec)
    fwds = [forward_for(forward, r, sp) for r, sp in zip(recs, specs)]
    # parameters the recordings add (alpha, beta of a dynamic recording) start where a fit starts
    extra = {p.name: _default(p) for p in tmpl.free_params if p.name not in {q.name for q in spec.free_params}}
    free = {p.name: p for p in tmpl.free_params if p.name in extra or p in spec.free_params}
    fixed_scale = [k for k in spec.fixed if k in ("a", "b", "s")]
    sR, sx = sigma.get("R_N", 1.0), sigma.get("xy_mm", 1.0)
    bounded = bound and spec.stateful and all(
        isinstance(f, Forward) and type(f).predict is Forward.predict and f.spec.stateful for f in fwds)
    order = list(range(len(starts)))[::-1] if bounded else list(range(len(starts)))
    scored = []
    for idx in order:
        th = starts[idx]
        th = {k: float(np.clip(v, free[k].lower * 1.01, free[k].upper / 1.01)) for k, v in th.items()}
        th = {**extra, **th}
        worst = sorted(t[0] for t in scored)[keep - 1] if bounded and len(scored) >= keep else None
        try:
            if worst is None:
                preds = [f.predict(th) for f in fwds]
            else:
                lb = _Bound(worst, fixed_scale, sR, sx, "xy_mm" in sigma)
                preds = []
                for r, f in zip(recs, fwds):
                    preds.append(f.predict(th, monitor=lb.watch(r)))
        except Abandoned:
            continue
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
        scored.append((chi2, idx, scaled))
    scored.sort(key=lambda t: (t[0], t[1]))
    return [(chi2, th) for chi2, _, th in scored[:keep]]


class _Bound:
    """Running lower bound on a start's χ² over the samples solved so far (see :func:`search`, Notes)."""

    def __init__(self, limit, fixed_scale, sR, sx, use_xy):
        self.limit, self.fixed, self.sR, self.sx, self.use_xy = limit, bool(fixed_scale), sR, sx, use_xy
        self.rr = self.pr = self.pp = self.d2 = self.xy = 0.0     # Σr², Σpr, Σp², Σ(p−r)² in N²; xy χ²

    def value(self) -> float:
        if self.fixed:
            force = self.d2
        else:
            force = self.rr - self.pr * self.pr / self.pp if self.pp > 0 else self.rr
        return max(force, 0.0) / self.sR ** 2 + self.xy

    def watch(self, rec):
        """The ``monitor`` of one recording's solve: True (stop) once the bound exceeds the limit."""
        R, X = np.asarray(rec.R_N, float), rec.xy

        def monitor(i, p, xy):
            r = R[i]
            if np.isfinite(r) and np.isfinite(p):
                self.rr += r * r
                self.pr += p * r
                self.pp += p * p
                self.d2 += (p - r) ** 2
            if X is not None and self.use_xy:
                d = (xy - X[i]) / self.sx
                self.xy += float(np.nansum(d * d))
            return self.value() > self.limit * (1 + 1e-9)     # a margin for round-off in the sums
        return monitor
