"""Load control: the machine applies a force and the grip travel becomes an unknown.

The seed paper only runs given displacements (Eq. 4); under a given force
λ·F along the test's direction the total potential is Π(q, u) = E(q, u) − λ·F·u
and its stationarity is

    s(q, u) = ∂E/∂q = 0,    R(q, u) − λ·F = 0,

with the tangent [[K, ∂s/∂u], [∂R/∂q, ∂R/∂u]] (Eq. 6 bordered by the travel;
∂R/∂q = (∂s/∂u)ᵀ by symmetry of the Hessian) and ∂/∂λ = (0, −F).  Newton in
load (Eq. 7 with λ the force factor) fails at a limit point of R(u), where
the bordered tangent is singular and no equilibrium exists beyond; the
arc-length method (Eqs. 8–15) passes it: λ turns back while u goes on —
with its corrections on the plane normal to the step (C = I in Eq. 10,
``riks_path(..., constraint="normal")``), since the paper's C = K
degenerates at the limit point (Δu → K's null vector, Δuᵀ K → 0).  This
is the reason the paper uses Riks (§2.2), shown on the compression test.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from ..errors import InputError
from ..model.assembly import Model
from .solvers import LinearSolver, NewtonOptions, Status, Trace, newton_path, riks_path

__all__ = ["LoadControlled", "LoadPath", "solve_load_path"]


class LoadControlled:
    """A model under a given force λ·F along its test's direction (unknowns: q, then the travel u in mm).

    Parameters
    ----------
    model : Model
        The lattice model; its ``ū`` (per mm of travel) says how the machine's points move.
    force_N : float
        Machine force at λ = 1 along the test's direction, N (negative pushes, as in compression).
    """

    def __init__(self, model: Model, force_N: float):
        if not (np.isfinite(force_N) and force_N != 0):
            raise InputError(f"force_N = {force_N!r}: need a finite, non-zero machine force in N")
        self.model, self.F = model, float(force_N)
        self.n = model.n + 1

    def _split(self, z):
        return z[:-1], z[-1] / self.model.u_max

    def residual(self, z, lam):
        q, l = self._split(z)
        ev = self.model.evaluate(q, l, hessian=False)
        return np.append(ev.s, ev.R - lam * self.F)

    def linearize(self, z, lam):
        q, l = self._split(z)
        ev = self.model.evaluate(q, l)
        um = self.model.u_max
        c = (ev.dsdl / um)[:, None]
        K = sp.bmat([[ev.K, sp.csr_matrix(c)], [sp.csr_matrix(c.T), sp.csr_matrix([[ev.dRdl / um]])]], format="csr")
        ds = np.zeros(self.n)
        ds[-1] = -self.F
        return np.append(ev.s, ev.R - lam * self.F), K, ds


@dataclass
class LoadPath:
    """A load-controlled path: force factor λ, machine force λ·F (N), travel u (mm), status.

    ``lam`` (n,), ``force_N`` (n,), ``u_mm`` (n,) and ``q`` (n, dofs, mm) per
    converged point; ``status`` is how the solve ended, ``message`` why.
    """

    lam: np.ndarray
    force_N: np.ndarray
    u_mm: np.ndarray
    q: np.ndarray
    status: Status
    message: str
    method: str
    trace: Trace = field(repr=False, default=None)

    @property
    def ok(self) -> bool:
        return self.status is Status.CONVERGED

    @property
    def passed_limit_point(self) -> bool:
        """True when the force factor rose and then fell again along the path."""
        lam = np.abs(self.lam)
        return len(lam) > 2 and lam.max() > lam[-1] + 1e-9 * max(lam.max(), 1.0)


def solve_load_path(model: Model, force_N: float, method: str = "riks", points: int = 20,
                    travel_limit_mm: float | None = None, max_steps: int = 2000,
                    opts: NewtonOptions = NewtonOptions()) -> LoadPath:
    """Path of ``model`` under the machine force λ·``force_N`` (N), λ from 0.

    Parameters
    ----------
    method : {'riks', 'newton'}
        'newton': Newton at λ = k/points (k = 0…points), which stops at a limit
        point; 'riks': arc-length from λ = 0 with first step 1/points, which
        stops when λ reaches 1 or |u| reaches ``travel_limit_mm``.
    travel_limit_mm : float, optional
        Riks only: stop once the machine travel |u| exceeds this, mm.
    """
    if method not in ("riks", "newton"):
        raise InputError(f"method = {method!r}: use 'riks' or 'newton'")
    if not (isinstance(points, (int, np.integer)) and points >= 1):
        raise InputError(f"points = {points!r}: need an integer ≥ 1")
    prob = LoadControlled(model, force_N)
    if method == "newton":
        tr = newton_path(prob, np.linspace(0.0, 1.0, points + 1), opts=opts, linsolve=LinearSolver())
    else:
        stop = None if travel_limit_mm is None else (lambda z, lam: abs(z[-1]) >= travel_limit_mm)
        tr = riks_path(prob, 1.0 / points, lam_end=1.0, max_steps=max_steps, opts=opts, stop=stop,
                       linsolve=LinearSolver(), constraint="normal")
    lam = np.array(tr.lam)
    Z = np.array(tr.u).reshape(len(lam), prob.n)
    return LoadPath(lam=lam, force_N=lam * prob.F, u_mm=Z[:, -1] if len(lam) else np.zeros(0),
                    q=Z[:, :-1], status=tr.status, message=tr.message, method=method, trace=tr)
