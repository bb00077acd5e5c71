"""The forward model of a recording through rupture: the event-driven reference path mapped onto the samples.

A model with rupture criteria bound (:mod:`panto_mj.model.rupture`; its other
effects elastic) is followed by :func:`panto_mj.solve.rupture.path.solve_rupture_path`
along the **envelope** of the protocol — the running maximum of u, since
elements break only while the grip pulls further than it has been — on a
grid of at most ``max_points`` increments (plus the before/after rows of
every event).  Samples on the envelope take the path's R and main-node
positions, linearly interpolated between consecutive rows of one branch
(never across a drop; error ≤ 3e-5 N on the specimen at 40 increments, far
below the 0.002 N noise of the recordings).  Samples of an unloading or
reloading branch below the envelope (u_i < max u so far) are solved on the
model as broken at that maximum: the state there is taken from the path
and followed to each sample by Newton (:func:`panto_mj.solve.relax.equilibrium`;
energy descent when the broken sheet has mechanisms).  No element breaks
below the envelope.

The path is discontinuous in a threshold (samples jump across a drop), so
:class:`RuptureForward` offers no sensitivities: :func:`panto_mj.identify.fit.fit`
differentiates it by finite differences of the parameters it frees (the
threshold is held; :mod:`panto_mj.discover.rupture` profiles it).
"""
from __future__ import annotations

import numpy as np

from ...model.rupture import anchor_free_fragments, bound_criteria, break_elements
from ...solve.prediction import Prediction
from ...solve.relax import equilibrium
from ...solve.rupture.path import RuptureOptions, solve_rupture_path
from ...solve.solvers import NewtonOptions, Status
from ..forward import Forward, ForwardError

__all__ = ["RuptureForward", "envelope", "on_path", "state_at", "broken_at", "OPTS"]

# equilibrium to 1e-8 N: far below any recording's noise, and above the round-off at which energy
# descent on a broken 12×2 sheet can stall (|s| = 3e-10 N against the default 1e-10 N)
OPTS = NewtonOptions(ftol=1e-8)


def envelope(u) -> np.ndarray:
    """Running maximum of u (mm): how far the grip has pulled up to each sample."""
    return np.maximum.accumulate(np.asarray(u, float))


def _segment(path, lam):
    """Rows (k0, k1, w) of the path's branch holding λ: consecutive rows not straddling a drop."""
    L = path.lam
    if lam >= L[-1]:
        return len(L) - 1, len(L) - 1, 0.0
    k = int(np.searchsorted(L, lam, side="right")) - 1     # last row with λ_k ≤ lam (after a drop)
    k1 = k + 1
    w = (lam - L[k]) / (L[k1] - L[k]) if L[k1] > L[k] else 0.0
    return k, k1, float(w)


def on_path(path, lam):
    """(R in N, main-node positions in mm) of a rupture path at λ, on the branch holding λ."""
    if lam > path.lam[-1] + 1e-12:                  # the sheet separated before this u: no load
        return 0.0, path.main_xy[-1]
    k0, k1, w = _segment(path, lam)
    return ((1 - w) * path.R[k0] + w * path.R[k1],
            (1 - w) * path.main_xy[k0] + w * path.main_xy[k1])


def broken_at(path, lam, lattice):
    """(pivot main nodes, links) broken, in break order, by the events of ``path`` at λ_e ≤ lam."""
    piv, links = [], []
    for ev in path.events:
        if ev.lam > lam + 1e-12:
            break
        for e in ev.elements:
            if e["kind"] == "pivot":
                piv.append(int(lattice.pivots[e["index"]]))
            else:
                links.append(int(e["index"]))
    return piv, links


def state_at(model, path, lam):
    """(broken model, q) at λ on a rupture path of ``model``: the path's state (interpolated on its
    branch, then re-solved by Newton or descent) on ``model`` with the elements broken by then."""
    lam = min(lam, float(path.lam[-1]))
    k0, k1, w = _segment(path, lam)
    X = (1 - w) * path.X[k0] + w * path.X[k1]
    piv, links = broken_at(path, lam, model.lattice)
    M = break_elements(model, pivots=piv, links=links) if (piv or links) else model
    X = X[: len(M.X0)]
    M, _ = anchor_free_fragments(M, X)
    r = equilibrium(M, M.displacements(X), lam, OPTS)
    return M, r.u


class RuptureForward(Forward):
    """Predicts a recording from a ModelSpec that holds a rupture criterion (see the module docstring).

    Parameters
    ----------
    recording : Recording
        u ≥ 0 (tension; the criteria break links in tension, events are located in increasing u).
    spec : ModelSpec
        With a :class:`~panto_mj.model.rupture.PivotRupture` or
        :class:`~panto_mj.model.rupture.FiberRupture` among its effects; the
        other effects must be elastic (history effects are not followed through breaks).
    max_points : int
        Increments of the envelope grid (the distinct envelope values when fewer).
    tol_mm : float
        Event location tolerance of the path, mm.
    """

    def __init__(self, recording, spec=None, max_points: int = 40, tol_mm: float = 1e-3):
        super().__init__(recording, spec, max_points=max_points)
        u = np.asarray(recording.u_mm, float)
        if np.any(u < 0):
            raise ForwardError("rupture is followed in tension only (u ≥ 0): this recording goes into "
                               "compression; cut it at the first u < 0 to fit rupture")
        hist = [e.name for e in self.spec.effects if getattr(e, "stateful", False)
                and e.name not in ("pivot_rupture", "fiber_rupture")]
        if hist:
            raise ForwardError(f"rupture together with the history effect(s) {hist} is not followed by the "
                               f"reference path; fit rupture with elastic effects only")
        self.env = envelope(u)
        vals = np.unique(self.env[self.env > 0])
        if len(vals) > max_points:
            vals = np.linspace(0.0, vals.max(), max_points + 1)[1:]
        self.lams = np.concatenate([[0.0], vals / self.spec.u_max])
        self.ropts = RuptureOptions(tol_mm=tol_mm)
        self.last_path = None

    @property
    def analytic_jacobian(self) -> bool:
        return False

    def predict(self, theta, warm=None) -> Prediction:
        model = self.spec.build(theta)
        if not bound_criteria(model):
            raise ForwardError("RuptureForward needs a rupture criterion among the spec's effects")
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            path = solve_rupture_path(model, lams=self.lams, options=self.ropts, opts=OPTS)
        if path.status is not Status.CONVERGED:
            raise ForwardError(f"rupture path failed: {path.message}")
        self.last_path = path
        u = np.asarray(self.rec.u_mm, float)
        R = np.zeros(len(u))
        xy = np.zeros((len(u), model.lattice.n_main, 2))
        lam_s = u / self.spec.u_max
        env_l = self.env / self.spec.u_max
        on = np.isclose(lam_s, env_l, rtol=0, atol=1e-12)
        for i in np.flatnonzero(on):
            R[i], xy[i] = on_path(path, lam_s[i])
        i = 0
        while i < len(u):                              # branches below the envelope
            if on[i]:
                i += 1
                continue
            j = i
            while j < len(u) and not on[j]:
                j += 1
            self._below(model, path, env_l[i], np.arange(i, j), lam_s, R, xy)
            i = j
        return Prediction(R, xy, None, {}, theta={**self.spec.fixed, **theta})

    def _below(self, model, path, lam_top, idx, lam_s, R, xy):
        """Samples idx below the envelope at lam_top: the broken model followed down from the path."""
        M, q = state_at(model, path, lam_top)
        opts = OPTS
        for i in idx:
            r = equilibrium(M, q, float(lam_s[i]), opts)
            if r.status is not Status.CONVERGED:
                raise ForwardError(f"no equilibrium of the broken sheet at u = {lam_s[i] * self.spec.u_max:.4g} mm")
            q = r.u
            ev = M.evaluate(q, float(lam_s[i]), hessian=False)
            R[i] = ev.R
            xy[i] = M.main_positions(M.positions(q, float(lam_s[i])))
