"""Equilibrium at fixed λ when Newton alone may not do: after a break, and with singular tangents.

:func:`equilibrium` tries plain Newton (Eq. 7) first.  If it fails — a
force drop moves the sheet far from the pre-break state, or the tangent is
singular (a mechanism, a loose piece) — :func:`descend` minimises the
potential energy at fixed grip travel: Newton directions on the shifted
tangent K + μI (μ = 0 when K is positive definite and the step descends;
raised ×10 when the factorisation fails or the direction does not descend,
lowered ×10 after each success), steps capped at ``max_step_mm`` per
coordinate, and a backtracking (Armijo) line search on E.  Near convergence,
where E is at round-off, a step that lowers max |s| is accepted.  It ends
at a stable equilibrium reached downhill from the start: the heavily damped
quasi-static settling of the MuJoCo twin ends the same way.  The shift only
changes the iterates, never the equilibrium (the converged point has
max |s| ≤ ftol for the model as it is).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .solvers import NewtonOptions, NewtonResult, Status, factorize, newton

__all__ = ["equilibrium", "descend"]


def _norm(s):
    return float(np.max(np.abs(s))) if len(s) else 0.0


def descend(model, q, lam, opts: NewtonOptions = NewtonOptions(), max_iter: int = 400,
            max_step_mm: float | None = None) -> NewtonResult:
    """Energy minimisation at fixed λ (see the module docstring); a NewtonResult."""
    q = np.array(q, float)
    if max_step_mm is None:
        max_step_mm = 0.25 * model.lattice.link_length_mm
    ev = model.evaluate(q, lam)
    diag = np.abs(ev.K.diagonal())
    scale = float(diag.max()) if diag.size and diag.max() > 0 else 1.0
    mu_min, mu = 1e-12 * scale, 0.0
    eye = sp.identity(model.n, format="csr")
    for it in range(max_iter):
        r = _norm(ev.s)
        if not np.isfinite(r):
            return NewtonResult(q, Status.NONFINITE, it, r)
        if r <= opts.ftol:
            return NewtonResult(q, Status.CONVERGED, it, r, None, ev.K, ev.dsdl)
        done = False
        while not done:
            if mu > 1e8 * scale:
                return NewtonResult(q, Status.SINGULAR, it, r)
            try:
                d = -factorize(ev.K + mu * eye if mu else ev.K)(ev.s)
            except (RuntimeError, np.linalg.LinAlgError):
                d = None
            if d is None or not np.all(np.isfinite(d)) or d @ ev.s >= 0:
                mu = max(10 * mu, mu_min)
                continue
            big = float(np.max(np.abs(d)))
            if big > max_step_mm:
                d *= max_step_mm / big
            slope, alpha = float(d @ ev.s), 1.0
            for _ in range(40):
                qn = q + alpha * d
                en = model.evaluate(qn, lam, hessian=False)
                flat = abs(en.E - ev.E) <= 1e-12 * max(abs(ev.E), 1e-300)
                if en.E <= ev.E + 1e-4 * alpha * slope or (flat and _norm(en.s) < r):
                    done = True
                    break
                alpha *= 0.5
            if not done:
                mu = max(10 * mu, mu_min)
        q = qn
        ev = model.evaluate(q, lam)
        mu = mu / 10 if mu > 10 * mu_min else 0.0
    return NewtonResult(q, Status.MAX_ITERATIONS, max_iter, _norm(ev.s))


def equilibrium(model, q, lam, opts: NewtonOptions = NewtonOptions(), linsolve=None) -> NewtonResult:
    """Newton (Eq. 7) from q at λ; on failure, :func:`descend` from q."""
    r = newton(model, q, lam, opts, linsolve)
    if r.status is Status.CONVERGED:
        return r
    d = descend(model, q, lam, opts)
    d.iterations += r.iterations
    return d
