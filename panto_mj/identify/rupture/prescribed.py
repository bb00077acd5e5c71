"""A recording predicted with the breaks at prescribed grip travels: smooth in the elastic parameters.

:class:`PrescribedBreaks` follows the sheet along the envelope of the
protocol (the running maximum of u) on the elastic model of its spec and
breaks the given elements at the given u (``events``: one entry per event,
its elements broken together, a cascade, then settled by energy descent at
that u, :func:`panto_mj.solve.relax.descend`).  Rows before and after each
event are kept, so samples are interpolated on their branch and never
across a drop, as :class:`~panto_mj.identify.rupture.forward.RuptureForward`
does; samples below the envelope are solved on the sheet as broken at that
maximum.

Why: with the thresholds held, χ² of the elastic parameters a, b, s (and of
another effect's) jumps whenever an event crosses a sample, and a
finite-difference least-squares fit stalls.  When every event lies between
two given samples (a drop of the recording), the predictions at the samples
do not depend on where between them the break happened (the sheet is
elastic between events), so prescribing the event at the middle of the
drop's bracket makes χ² smooth in a, b, s.  The thresholds follow from the
fitted parameters afterwards (:mod:`panto_mj.discover.rupture.estimate`).
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ...model.rupture import anchor_free_fragments, break_elements, extend_positions
from ...solve.prediction import Prediction
from ...solve.relax import descend, equilibrium
from ...solve.rupture.follow import advance
from ...solve.solvers import Status
from ..forward import Forward, ForwardError
from .forward import OPTS, envelope, on_path, state_at

__all__ = ["PrescribedBreaks"]


class PrescribedBreaks(Forward):
    """Predicts a recording from an elastic ModelSpec with elements broken at prescribed u.

    Parameters
    ----------
    recording : Recording
        u ≥ 0 (tension).
    spec : ModelSpec
        Elastic effects only (no rupture criterion, no history effect).
    events : list of (float, list, list)
        (u_e in mm, pivot main nodes 0-based, link indices) per event, in increasing u_e.
    max_points : int
        Increments of the envelope grid between events (the distinct envelope values when fewer).
    """

    def __init__(self, recording, spec=None, events=(), max_points: int = 40):
        super().__init__(recording, spec, max_points=max_points)
        u = np.asarray(recording.u_mm, float)
        if np.any(u < 0):
            raise ForwardError("breaks are prescribed in tension only (u ≥ 0)")
        hist = [e.name for e in self.spec.effects if getattr(e, "stateful", False)]
        if hist:
            raise ForwardError(f"prescribed breaks are followed on elastic effects only, not {hist}")
        self.events = [(float(ue), [int(c) for c in p], [int(l) for l in links]) for ue, p, links in events]
        if any(b[0] <= a[0] for a, b in zip(self.events, self.events[1:])):
            raise ForwardError("prescribed events must be in increasing u")
        self.env = envelope(u)
        vals = np.unique(self.env[self.env > 0])
        if len(vals) > max_points:
            vals = np.linspace(0.0, vals.max(), max_points + 1)[1:]
        ue = np.array([e[0] for e in self.events])
        self.lams = np.unique(np.concatenate([[0.0], vals, ue[ue < vals.max()]])) / self.spec.u_max

    @property
    def analytic_jacobian(self) -> bool:
        return False

    def path(self, theta, warm=None):
        """The followed path: an object with lam, R, main_xy, X (final model's points), events, model, and
        ``states`` (q of every row, the warm start of a nearby parameter set).

        ``warm``: the ``states`` of a path at nearby parameters (the same grid and events), whose rows
        start the Newton solves (then the tangent predictor; then Newton/descent from the last row as
        without them, :func:`panto_mj.solve.rupture.follow.advance`) and the energy descent that settles
        each event (a stable state reached downhill from a point that close is the nearby one; from the
        state before the breaks when that descent fails)."""
        intact = self.spec.build(theta)
        u_max = self.spec.u_max
        M, _ = anchor_free_fragments(intact, intact.X0)
        q = np.zeros(M.n)
        lam_prev = 0.0
        rows, events = [], []
        piv, links = [], []
        todo = list(self.events)
        last = None
        seed = (lambda k: warm[k] if warm is not None and k < len(warm) else None)
        for lam in self.lams:
            r = advance(M, q, lam_prev, float(lam), OPTS, last=last, start=seed(len(rows)))
            if r.status is not Status.CONVERGED:
                raise ForwardError(f"no equilibrium at u = {lam * u_max:.4g} mm with the prescribed breaks")
            q, lam_prev, last = r.u, float(lam), r
            rows.append((lam_prev, M, q))
            while todo and (todo[0][0] / u_max) <= lam_prev + 1e-15:
                ue, p, l = todo.pop(0)
                if abs(ue / u_max - lam_prev) > 1e-12:
                    raise ForwardError("internal: an event is not on the grid")
                X = M.positions(q, lam_prev)
                piv, links = piv + p, links + l
                Mb = break_elements(intact, pivots=piv, links=links)
                X = extend_positions(X, M, Mb)
                M, _ = anchor_free_fragments(Mb, X)
                d = None
                w = seed(len(rows))                    # the settled state at nearby parameters: descend from it
                if w is not None and len(w) == M.n:
                    d = descend(M, w, lam_prev, OPTS)
                if d is None or d.status is not Status.CONVERGED:
                    d = descend(M, M.displacements(X), lam_prev, OPTS)
                if d.status is not Status.CONVERGED:
                    raise ForwardError(f"no equilibrium after the breaks at u = {ue:.4g} mm")
                q, last = d.u, d
                elements = [{"kind": "pivot", "index": int(np.searchsorted(intact.lattice.pivots, c))} for c in p] + \
                    [{"kind": "link", "index": int(x)} for x in l]
                events.append(SimpleNamespace(lam=lam_prev, u_mm=ue, elements=elements,
                                              row_before=len(rows) - 1, row_after=len(rows)))
                rows.append((lam_prev, M, q))
        final = M
        lam = np.array([r[0] for r in rows])
        R = np.array([r[1].evaluate(r[2], r[0], hessian=False).R for r in rows])
        X = np.array([extend_positions(r[1].positions(r[2], r[0]), r[1], final) for r in rows])
        main_xy = np.array([r[1].main_positions(r[1].positions(r[2], r[0])) for r in rows])
        return SimpleNamespace(lam=lam, R=R, X=X, main_xy=main_xy, events=events, model=final,
                               states=[r[2] for r in rows])

    def predict(self, theta, warm=None) -> Prediction:
        seed = getattr(warm, "states", None)
        seed = seed.get("prescribed") if isinstance(seed, dict) else None
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            path = self.path(theta, seed)
        self.last_path = path
        intact = self.spec.build(theta)
        u = np.asarray(self.rec.u_mm, float)
        R = np.zeros(len(u))
        xy = np.zeros((len(u), intact.lattice.n_main, 2))
        lam_s = u / self.spec.u_max
        env_l = self.env / self.spec.u_max
        for i in range(len(u)):
            if np.isclose(lam_s[i], env_l[i], rtol=0, atol=1e-12):
                R[i], xy[i] = on_path(path, lam_s[i])
                continue
            M, q = state_at(intact, path, env_l[i])          # below the envelope: the sheet as broken there
            r = equilibrium(M, q, float(lam_s[i]), OPTS)
            if r.status is not Status.CONVERGED:
                raise ForwardError(f"no equilibrium of the broken sheet at u = {u[i]:.4g} mm")
            R[i] = M.evaluate(r.u, float(lam_s[i]), hessian=False).R
            xy[i] = M.main_positions(M.positions(r.u, float(lam_s[i])))
        return Prediction(R, xy, {"prescribed": path.states}, {}, theta={**self.spec.fixed, **theta})
