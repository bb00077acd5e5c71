"""Step-by-step solution along a recorded u(t), for models with history or rate.

Each sample is one implicit (backward-Euler) increment: families with a
``begin_step(X_prev, dt)`` / ``end_step(X)`` pair (:mod:`panto_mj.dissipative`)
freeze their state, the increment is an ordinary equilibrium solve, and
the state is then updated.  Elastic models give the same answer as the
path-independent forward model (tested).
"""
from __future__ import annotations

import copy

import numpy as np

from .errors import InputError
from .solvers import factorize

__all__ = ["solve_history", "HistoryError"]


class HistoryError(RuntimeError):
    """An increment could not be solved even after cutting it."""


def _stateful(model):
    return [f for f in model.families if hasattr(f, "begin_step")]


def _newton(model, q, lam, ftol=1e-9, max_iter=30):
    """Newton with backtracking on max|s| (the history laws have kinks)."""
    s, K, _ = model.linearize(q, lam)
    r = float(np.max(np.abs(s)))
    for it in range(max_iter):
        if r <= ftol:
            return q, True, it
        try:
            dq = factorize(K)(s)
        except (RuntimeError, np.linalg.LinAlgError):
            return q, False, it
        step = 1.0
        for _ in range(12):
            qn = q - step * dq
            sn = model.residual(qn, lam)
            rn = float(np.max(np.abs(sn)))
            if np.isfinite(rn) and rn < r * (1 - 1e-4 * step) + 1e-14:
                break
            step *= 0.5
        else:
            return q, False, it
        q = qn
        s, K, _ = model.linearize(q, lam)
        r = float(np.max(np.abs(s)))
        if step == 1.0 and np.max(np.abs(dq)) <= 1e-12 * (1.0 + np.max(np.abs(q))):
            return q, True, it + 1          # correction at round-off (very stiff springs)
    return q, r <= ftol, max_iter


def solve_history(model, recording, warm=None, substeps: int = 1, need_time: bool | None = None):
    """Predict a recording sample by sample.

    Parameters
    ----------
    model : Model
        May contain stateful families; they are copied, the model is not changed.
    recording : Recording
        u (mm) in sample order and, for rate effects, t (s).
    warm : Prediction, optional
        A nearby solution: its states seed each increment's Newton solve.
    substeps : int
        Increments per sample interval (a finer time discretisation).
    need_time : bool, optional
        Refuse recordings without ``t_s`` (rate effects); default: when the
        model has a viscous family.

    Returns
    -------
    Prediction with R (N), xy (mm), ``extra`` energies per channel (N·mm) and
    ``states`` (q per sample) for warm starts.
    """
    from .forward import Prediction

    fams = copy.deepcopy(model.families)
    m = model.replace(families=fams)
    stateful = _stateful(m)
    if need_time is None:
        need_time = any(type(f).__name__ == "ViscousAngle" for f in stateful)
    t = recording.t_s
    if need_time and t is None:
        raise InputError("this model has rate-dependent terms but the recording has no t_s column: "
                         "rate effects cannot be identified without time")
    u = np.asarray(recording.u_mm, float)
    lam = u / m.u_max
    n = len(u)
    q = np.zeros(m.n)
    X_prev = m.positions(q, 0.0)
    lam_prev, t_prev = 0.0, (t[0] if t is not None else None)
    R = np.zeros(n)
    xy = np.zeros((n, m.lattice.n_main, 2))
    extra, states = {}, []
    dq_prev, dl_prev = None, None
    for i in range(n):
        dt_total = None if t is None else float(t[i] - t_prev)
        q, X_prev = _advance(m, stateful, q, X_prev, lam_prev, lam[i], dt_total, substeps,
                             None if warm is None else warm.states[i], dq_prev, dl_prev)
        ev = m.evaluate(q, lam[i], hessian=False)
        R[i] = ev.R
        xy[i] = m.main_positions(X_prev)
        for k, v in ev.split.items():
            extra.setdefault(k, np.zeros(n))[i] = v
        if states:
            dq_prev, dl_prev = q - states[-1], lam[i] - lam_prev
        states.append(q.copy())
        lam_prev = lam[i]
        if t is not None:
            t_prev = t[i]
    return Prediction(R, xy, states, extra)


def _advance(m, stateful, q, X_prev, l0, l1, dt, substeps, guess, dq_prev, dl_prev, depth=0):
    """One sample interval in ``substeps`` increments, bisecting an increment that fails."""
    for k in range(substeps):
        la = l0 + (l1 - l0) * k / substeps
        lb = l0 + (l1 - l0) * (k + 1) / substeps
        h = None if dt is None else dt / substeps
        for f in stateful:
            f.begin_step(X_prev, h)
        q0 = q
        if guess is not None and substeps == 1:
            q0 = guess
        elif dq_prev is not None and dl_prev and (lb - la) * dl_prev > 0:
            q0 = q + dq_prev * ((lb - la) / dl_prev)
        qn, ok, _ = _newton(m, q0, lb)
        if not ok and q0 is not q:
            qn, ok, _ = _newton(m, q, lb)
        if not ok:
            if depth >= 6:
                raise HistoryError(f"increment to λ = {lb:.6g} failed even after cutting it {depth} times")
            qn, X_new = _advance(m, stateful, q, X_prev, la, lb, h, 2, None, None, None, depth + 1)
            q, X_prev = qn, X_new
            continue
        q = qn
        X_prev = m.positions(q, lb)
        for f in stateful:
            f.end_step(X_prev)
    return q, X_prev
