"""Step-by-step solution along a recorded u(t), for models with history or rate.

Each sample is one implicit (backward-Euler) increment: families with a
``begin_step(X_prev, dt)`` / ``end_step(X)`` pair (:mod:`panto_mj.model.dissipative`)
freeze their state, the increment is an ordinary equilibrium solve, and
the state is then updated.  Elastic models give the same answer as the
path-independent forward model (tested).

:func:`history_jacobian` differentiates the whole sequence (forward
sensitivity analysis of a time-discretised history, e.g. Kleiber,
Antúnez, Hien & Kowalczyk, *Parameter Sensitivity in Nonlinear Mechanics*,
1997, ch. 6; Michaleris, Tortorelli & Vidal, IJNME 37, 1994): with the
increment's residual s(q_n; q_{n−1}, z_{n−1}, θ) = 0 and the state update
z_n = g(q_n, z_{n−1}, θ) (``end_step``), the tangent K = ∂s/∂q_n gives

    dq_n/dθ = −K⁻¹ (∂s/∂θ + ∂s/∂q_{n−1}·dq_{n−1}/dθ + ∂s/∂z·dz_{n−1}/dθ),
    dz_n/dθ = ∂g/∂q·dq_n/dθ + ∂g/∂z·dz_{n−1}/dθ + ∂g/∂θ,

propagated along the *same* increments the solve took (they are recorded in
``Prediction.steps``, substeps and bisections included).
"""
from __future__ import annotations

import copy

import numpy as np

from ..errors import InputError
from .sensitivity import REL_STEP, Sensitivity, SensitivityError, _Assembly, _main_change, _perturbed
from .prediction import Prediction
from .solvers import factorize

__all__ = ["solve_history", "history_jacobian", "HistoryError", "Abandoned"]


class HistoryError(RuntimeError):
    """An increment could not be solved even after cutting it."""


class Abandoned(Exception):
    """A history solve stopped by its ``monitor`` before the last sample (not a failure of the solve)."""

    def __init__(self, sample: int):
        super().__init__(f"history solve abandoned after sample {sample}")
        self.sample = sample


def _stateful(model):
    return [f for f in model.families if hasattr(f, "begin_step")]


def _newton(model, q, lam, ftol=1e-9, max_iter=30):
    """Newton with backtracking on max|s| (the history laws have kinks).

    The full step is tried with a full evaluation (its residual decides, its
    tangent is the next one when it is taken); shorter steps with residuals
    only.  Same iterates as residual-then-linearise, one assembly fewer per loop.

    Returns (q, converged, loops, evaluation at q with the tangent, or None
    when not converged).
    """
    ev = model.evaluate(q, lam)
    s, K = ev.s, ev.K
    r = float(np.max(np.abs(s)))
    for it in range(max_iter):
        if r <= ftol:
            return q, True, it, ev
        try:
            dq = factorize(K)(s)
        except (RuntimeError, np.linalg.LinAlgError):
            return q, False, it, None
        step = 1.0
        evn = None
        for _ in range(12):
            qn = q - step * dq
            if step == 1.0:
                evn = model.evaluate(qn, lam)
                sn = evn.s
            else:
                sn, evn = model.residual(qn, lam), None
            rn = float(np.max(np.abs(sn)))
            if np.isfinite(rn) and rn < r * (1 - 1e-4 * step) + 1e-14:
                break
            step *= 0.5
        else:
            return q, False, it, None
        q = qn
        ev = evn if evn is not None else model.evaluate(q, lam)
        s, K = ev.s, ev.K
        r = float(np.max(np.abs(s)))
        if step == 1.0 and np.max(np.abs(dq)) <= 1e-12 * (1.0 + np.max(np.abs(q))):
            return q, True, it + 1, ev          # correction at round-off (very stiff springs)
    return q, r <= ftol, max_iter, (ev if r <= ftol else None)


def solve_history(model, recording, warm=None, substeps: int = 1, need_time: bool | None = None, monitor=None):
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
    monitor : callable, optional
        ``monitor(i, R_i, xy_i)`` after each sample i (R in N, xy (n_main, 2) in mm); when it returns
        True the solve stops there and raises :class:`Abandoned` (a multi-start search drops a
        starting point whose misfit so far already rules it out).

    Returns
    -------
    Prediction with R (N), xy (mm), ``extra`` energies per channel (N·mm) and
    ``states`` (q per sample) for warm starts.
    """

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
    extra, states, steps, incs = {}, [], [], []
    dq_prev, dl_prev = None, None
    for i in range(n):
        dt_total = None if t is None else float(t[i] - t_prev)
        q, X_prev, ev = _advance(m, stateful, q, X_prev, lam_prev, lam[i], dt_total, substeps,
                                 None if warm is None else warm.states[i], dq_prev, dl_prev, log=incs)
        steps.extend((i, lb, h, qi) for lb, h, qi in incs)
        incs.clear()
        if ev is None:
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
        if monitor is not None and i < n - 1 and monitor(i, R[i], xy[i]):
            raise Abandoned(i)
    return Prediction(R, xy, states, extra, steps)


def _advance(m, stateful, q, X_prev, l0, l1, dt, substeps, guess, dq_prev, dl_prev, depth=0, log=None):
    """One sample interval in ``substeps`` increments, bisecting an increment that fails.

    Returns (q, X, evaluation at q or None).  The evaluation is the last
    Newton loop's, returned only when ``end_step`` left every stateful
    family's state (``get_state``) unchanged, so that it is still the
    model's output at q.  ``log`` (list), if given, receives (λ, Δt in s,
    q in mm) of every converged increment, in order.
    """
    ev = None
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
        qn, ok, _, ev = _newton(m, q0, lb)
        if not ok and q0 is not q:
            qn, ok, _, ev = _newton(m, q, lb)
        if not ok:
            if depth >= 6:
                raise HistoryError(f"increment to λ = {lb:.6g} failed even after cutting it {depth} times")
            q, X_prev, ev = _advance(m, stateful, q, X_prev, la, lb, h, 2, None, None, None, depth + 1, log)
            continue
        q = qn
        X_prev = m.positions(q, lb)
        before = [f.get_state() if hasattr(f, "get_state") else None for f in stateful]
        for f in stateful:
            f.end_step(X_prev)
        if any(z is None or not np.array_equal(z, f.get_state()) for z, f in zip(before, stateful)):
            ev = None
        if log is not None:
            log.append((lb, h, q.copy()))
    return q, X_prev, ev


def history_jacobian(spec, theta, names, recording, base, rel_step=None):
    """dR/dθ and dxy/dθ of :func:`solve_history`'s prediction, without re-solving.

    Parameters
    ----------
    spec : ModelSpec
        The model; ``theta`` (dict, units of ``spec.params``) its parameter values.
    names : list of str
        Parameters to differentiate by (k).
    recording : Recording
        The recording ``base`` predicts (u in mm, t in s).
    base : Prediction
        ``solve_history(spec.build(theta), recording)``; its recorded
        increments (``steps``) are replayed, so the linearisation uses the
        step sequence of the solve, substeps and bisections included.
    rel_step : float, optional
        Relative parameter step of the force and state differences
        (default :data:`panto_mj.identify.forward.REL_STEP`).

    Returns
    -------
    Sensitivity: R (n, k) in N per unit of θ_j, xy (n, n_main, 2, k) in mm per unit,
    ``states`` the per-sample dq/dθ (n_unknowns, k) in mm per unit.

    Notes
    -----
    Per increment the tangent K is assembled from the element Hessians and
    factorised once.  For each parameter the right-hand side is the change
    of the residual along the *predicted* direction (dq_{n−1}/dθ, dz_{n−1}/dθ,
    e_j): one-sided differences of element forces for the families that
    θ_j or the history changes (the stateful ones, whose ``begin_step`` sees
    the perturbed previous configuration and whose ``set_state`` takes the
    perturbed state), and exact Hessian products for the others.  Taking the
    difference along the predicted direction keeps it on one side of the
    slider's yield kink when a Prandtl element sits exactly at yield (holds),
    where a difference at fixed q would straddle the kink.  The state update
    is differenced the same way through ``end_step``; R after it.  No
    equilibrium is solved per parameter.

    Raises
    ------
    SensitivityError
        ``base`` holds no increments, a stateful family has no
        ``get_state``/``set_state``, a tangent is singular, or replaying the
        increments does not reproduce equilibria and ``base.R``.
    """
    rel_step = REL_STEP if rel_step is None else rel_step
    steps = getattr(base, "steps", None)
    n_samples = len(recording.u_mm)
    if not steps or steps[-1][0] != n_samples - 1:
        raise SensitivityError("the base prediction holds no record of its increments for this recording "
                               "(predict it with solve_history)")
    model = spec.build(theta)
    m = model.replace(families=copy.deepcopy(model.families))
    st = [i for i, f in enumerate(m.families) if hasattr(f, "begin_step")]
    perts = _perturbed(spec, theta, names, rel_step, m, always=st)
    for p in perts:
        p.model = p.model.replace(families=copy.deepcopy(p.model.families))
    for i in st:
        for f in [m.families[i]] + [p.model.families[i] for p in perts]:
            if not (hasattr(f, "get_state") and hasattr(f, "set_state")):
                raise SensitivityError(f"stateful family {type(f).__name__} ({f.kind!r}) has no "
                                       "get_state/set_state: its history cannot be differentiated")
    asm = _Assembly(m)
    k, n, nf = len(perts), m.n, len(m.families)
    dR = np.zeros((n_samples, k))
    dxy = np.zeros((n_samples, m.lattice.n_main, 2, k))
    dstates = [None] * n_samples
    last = {}
    for idx, stp in enumerate(steps):
        last[stp[0]] = idx
    z = {i: m.families[i].get_state() for i in st}
    dZ = {i: np.zeros((len(z[i]), k)) for i in st}
    post = [i for i in st if len(z[i])]              # families whose end_step changes their forces
    P = np.zeros((n, k))                             # dq_{n−1}/dθ, the predictor
    q_prev, l_prev = np.zeros(n), 0.0
    for idx, (i_s, lb, dt, q) in enumerate(steps):
        Xp = m.positions(q_prev, l_prev)
        for i in st:
            m.families[i].begin_step(Xp, dt)
        X = m.positions(q, lb)
        evs, ops, solve, base_f = asm.at(m, X, f"sample {i_s}, λ = {lb:.6g}")
        linP = [(Kf @ P, rf @ P) for Kf, rf in ops]
        rhs = np.zeros((n, k))
        Rpre = np.zeros((nf, k))
        Xj = []
        for j, p in enumerate(perts):
            fams = p.model.families
            if st:
                Xpj = p.model.positions(q_prev + p.h * P[:, j], l_prev)
                for i in st:
                    fams[i].set_state(z[i] + p.h * dZ[i][:, j])
                    fams[i].begin_step(Xpj, dt)
            Xpred = p.model.positions(q + p.h * P[:, j], lb)
            ch = sorted(set(p.changed))
            grads = dict(zip(ch, (t[1] for t in p.model.family_terms(Xpred, False, ch))))
            for i in range(nf):
                if i in grads:
                    sj, Rj = asm.force(i, grads[i])
                    rhs[:, j] += (sj - base_f[i][0]) / p.h
                    Rpre[i, j] = (Rj - base_f[i][1]) / p.h
                else:
                    rhs[:, j] += linP[i][0][:, j]
                    Rpre[i, j] = linP[i][1][j]
        dQ = P - solve(rhs)
        for i in st:
            m.families[i].end_step(X)
        z = {i: m.families[i].get_state() for i in st}
        for j, p in enumerate(perts):
            Xj.append(p.model.positions(q + p.h * dQ[:, j], lb))
            for i in st:
                p.model.families[i].end_step(Xj[j])
        dZ = {i: np.stack([(p.model.families[i].get_state() - z[i]) / p.h for p in perts], 1)
              if len(z[i]) else np.zeros((0, k)) for i in st}
        if last[i_s] == idx:
            R_base = 0.0
            g_post = dict(zip(post, (t[1] for t in m.family_terms(X, False, post))))
            g_pert = [dict(zip(post, (t[1] for t in p.model.family_terms(Xj[j], False, post))))
                      for j, p in enumerate(perts)] if post else []
            for i in range(nf):
                if i in g_post:
                    s_i, R_i = asm.force(i, g_post[i])
                    R_base += R_i
                    for j, p in enumerate(perts):
                        Rj = asm.force(i, g_pert[j][i])[1]
                        dR[i_s, j] += (Rj - R_i) / p.h
                else:
                    R_base += base_f[i][1]
                    dR[i_s] += Rpre[i] + ops[i][1] @ (dQ - P)
            if abs(R_base - base.R[i_s]) > 1e-8 * (1.0 + abs(base.R[i_s])):
                raise SensitivityError(f"replaying the recorded increments gives R = {R_base:.10g} N at sample "
                                       f"{i_s}, the base prediction {base.R[i_s]:.10g} N: base is not "
                                       "the solution for these parameters")
            dstates[i_s] = dQ
            dxy[i_s] = _main_change(m, asm.displacements(dQ))
            for j, p in enumerate(perts):
                if not p.geometry:
                    dxy[i_s, ..., j] = (p.model.main_positions(Xj[j]) - m.main_positions(X)) / p.h
        P, q_prev, l_prev = dQ, q, lb
    return Sensitivity(list(names), dR, dxy, dstates)
