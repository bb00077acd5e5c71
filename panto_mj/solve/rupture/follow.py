"""Following a (possibly broken) sheet from one grip travel to the next: a tangent predictor, then Newton.

The samples after a drop, the rows of a prescribed-break path and the grid of
a finite-difference column are solved one after the other on a model that
does not change between them.  Newton from the last state (Eq. 7) takes
three to four factorisations per point; started from the tangent
prediction q − K⁻¹(∂s/∂λ)·Δλ, with the factorisation the last corrector
already made (no extra one), or from a given state (a warm start: the
same point at nearby parameters), it usually takes one or two.

The predictor only changes the iterates: the converged point satisfies
max |s| ≤ ftol on the same model, and a first guess this close to the last
state lies on the same branch.  Should Newton from it fail (a predictor
that overshoots where the broken sheet is soft), the point is solved as
before the predictor existed — :func:`panto_mj.solve.relax.equilibrium`
from the last state (Newton, then energy descent).
"""
from __future__ import annotations

import numpy as np

from ..relax import equilibrium
from ..solvers import NewtonOptions, Status, newton

__all__ = ["advance", "predicted"]


def predicted(r, lam_from: float, lam_to: float):
    """The tangent prediction at λ = lam_to from the converged result ``r`` at lam_from, or None.

    Uses ``r.solve`` (the factorisation of the last corrector) and ``r.dsdl`` (∂s/∂λ at r.u); None when
    ``r`` carries no factorisation (it converged without iterating, or came from energy descent)."""
    if r is None or getattr(r, "solve", None) is None or getattr(r, "dsdl", None) is None:
        return None
    try:
        up = r.u - r.solve(r.dsdl) * (lam_to - lam_from)
    except (RuntimeError, np.linalg.LinAlgError, ValueError):
        return None
    return up if np.all(np.isfinite(up)) else None


def advance(model, q, lam_from: float, lam_to: float, opts: NewtonOptions, last=None, start=None):
    """Equilibrium of ``model`` at lam_to from the converged state q at lam_from (a NewtonResult).

    Parameters
    ----------
    model : Model
        The sheet (as broken), unchanged since q was converged.
    q : array
        Converged state at lam_from (mm, rad).
    lam_from, lam_to : float
        Load factors (–).
    opts : NewtonOptions
    last : NewtonResult, optional
        The result that gave q (its factorisation gives the tangent predictor).
    start : array, optional
        A better first guess at lam_to (a warm start from nearby parameters), tried before the predictor.
    """
    for guess in (start, predicted(last, lam_from, lam_to)):
        if guess is None or len(guess) != len(q):
            continue
        r = newton(model, guess, lam_to, opts)
        if r.status is Status.CONVERGED:
            return r
    return equilibrium(model, q, lam_to, opts)
