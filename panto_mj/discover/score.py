"""Which defect places to try: Rao's score test at a fit, for every place at once.

At a fit (parameters x: a, b, s and the effects chosen so far) a new
defect place enters with its stiffness factor f = 1, which is the fitted
model itself.  With the whitened residuals r of that fit and the whitened
Jacobian columns B (∂r/∂x of the fitted parameters) and g (∂r/∂log f at
f = 1), one Gauss–Newton step in (x, log f) lowers χ² by

    S = (g⊥ᵀ r)² / (g⊥ᵀ g⊥),    g⊥ = g − B (BᵀB)⁻¹ Bᵀ g,

Rao's score statistic (asymptotically χ²₁ when the place is sound): the
first-order gain of the place with every fitted parameter refitted — a, b,
s included, so a defect the base fit has already absorbed into a global
stiffness is scored by what that global value cannot do.  The step itself,
Δlog f = −(g⊥ᵀ r)/(g⊥ᵀ g⊥), is the starting factor of the place's fit.

Every place comes from one sensitivity pass: the places are composed on the
fitted model at f = 1 (:mod:`panto_mj.model.effects.compose`) and the
forward sensitivities (:meth:`panto_mj.identify.forward.Forward.jacobian`)
share one tangent factorisation per point among all parameters.  The score
is a ranking, not a decision: the places it ranks best are fitted, and only
their fitted evidence D (:mod:`panto_mj.discover.selection`) selects.
"""
from __future__ import annotations

import numpy as np

from ..identify.fit import forward_for, recording_specs
from ..identify.forward import Forward
from ..model.effects.compose import compose
from ..model.loading import BIAS
from ..model.params import ModelSpec
from ..solve.sensitivity import SensitivityError

__all__ = ["score_places", "best_places", "FACTOR_START_RANGE"]

FACTOR_START_RANGE = (0.05, 20.0)     # –: the Gauss–Newton start of a place's factor is clipped to this


def _names(effects) -> dict:
    """(place label, inner parameter name) → parameter name in the composition of ``effects``."""
    out = {}
    for e in compose(effects):
        inner = getattr(e, "inner", e)
        for p, q in zip(inner.params, e.params):
            out[(inner.label(), p.name)] = q.name
    return out


def score_places(recs, res, effects, places, forward=None) -> list[dict]:
    """Score test of every place in ``places`` at the fit ``res`` of the model with ``effects``.

    Parameters
    ----------
    recs : list of Recording
        The recordings ``res`` was fitted to (with σ per channel).
    res : FitResult
        A fit of the base model plus ``effects`` (its Jacobian columns are recomputed here).
    effects : list of Effect
        The effects of ``res`` (empty for the base fit).
    places : list of LocalDefect
        Places to score (any already among ``effects`` are left out).
    forward : class, optional
        Forward model (the diagnosis passes its :class:`~panto_mj.discover.search.CoarseForward`).

    Returns
    -------
    list of {'place': LocalDefect, 'score': S (–, a χ² decrease), 'factor_start': f₀ (–)}, best first.
    Empty when the sensitivities cannot be formed (the caller then keeps its own order).
    """
    forward = forward or Forward
    have = {e.label() for e in effects}
    places = [p for p in places if p.label() not in have]
    if not places:
        return []
    effs = compose(list(effects) + places)
    umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
    spec = ModelSpec(recs[0].lattice, u_max=umax, effects=effs, test=getattr(recs[0], "test", BIAS))
    old = _names(effects)                      # names in the fit res
    keys = [k for k in ("a", "b", "s", "alpha", "beta") if k in res.params]   # damping: dynamic recordings
    theta = {k: res.params[k] for k in keys}
    to_new, new = {k: k for k in keys}, []
    for e in effs:
        inner = getattr(e, "inner", e)
        for p, q in zip(inner.params, e.params):
            key = (inner.label(), p.name)
            if key in old:
                theta[q.name] = res.params[old[key]]
                to_new[old[key]] = q.name
            else:
                theta[q.name] = 1.0                # a sound place: the fitted model itself
                new.append((q.name, inner))
    cols = [to_new[n] for n in res.names]
    names = cols + [n for n, _ in new]
    tmpl, specs = recording_specs(recs, spec)      # a dynamic recording's spec carries alpha, beta
    pspec = {p.name: p for p in tmpl.params}
    dth = np.array([theta[n] if pspec[n].log else 1.0 for n in names])
    rows, resid = [], []
    try:
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            for i, (rec, sp) in enumerate(zip(recs, specs)):
                fw = forward_for(forward, rec, sp)   # a dynamic recording: the dynamic forward model
                pred = fw.predict(theta)
                sens = fw.jacobian(theta, names, pred)
                for c in res.channels:
                    if c.rec != i:
                        continue
                    sig = c.sigma if np.isfinite(c.sigma) else res.sigma[c.name]
                    arr, darr = (pred.R, sens.R) if c.name == "R_N" else (pred.xy, sens.xy)
                    resid.append((arr[c.where] - c.data) / sig)
                    rows.append(darr[c.where] / sig * dth)
    except (SensitivityError, RuntimeError, ValueError):
        return []
    r, J = np.concatenate(resid), np.concatenate(rows)
    if not (np.all(np.isfinite(J)) and np.all(np.isfinite(r))):
        return []
    k = len(cols)
    Q, _ = np.linalg.qr(J[:, :k])
    r_perp = r - Q @ (Q.T @ r)
    out = []
    lo, hi = FACTOR_START_RANGE
    for j, (_, place) in enumerate(new):
        g = J[:, k + j]
        g = g - Q @ (Q.T @ g)
        gg = float(g @ g)
        if gg <= 0:
            continue
        gr = float(g @ r_perp)
        out.append({"place": place, "score": gr * gr / gg, "factor_start": float(np.clip(np.exp(-gr / gg), lo, hi))})
    out.sort(key=lambda d: -d["score"])
    return out


def best_places(scored, per_kind: int) -> list[dict]:
    """The ``per_kind`` best-scored pivot places and segment places (best first within each kind)."""
    piv = [d for d in scored if d["place"].pivot is not None][:per_kind]
    seg = [d for d in scored if d["place"].pivot is None][:per_kind]
    return piv + seg
