"""Parameter sensitivities of a dynamic run (forward sensitivity of the Newmark steps), without re-solving.

For the base parameters a, b, s (N/mm, N·mm, N·mm), α (1/s) and β (s) of a model
without history families, differentiating the converged step residual
r(q₁; q₀, q̇₀, q̈₀, θ) = 0 of :mod:`panto_mj.solve.dynamics` (average acceleration:
q̈₁ = c₀(q₁ − q₀ − h q̇₀) − q̈₀, q̇₁ = c₁(q₁ − q₀) − q̇₀, c₀ = 4/h², c₁ = 2/h) gives per step

    J Q₁ = M (c₀ Q₀ + c₀ h V₀ + A₀) + (α M + C_β)(c₁ Q₀ + V₀) − ∂r/∂θ,
    V₁ = c₁ (Q₁ − Q₀) − V₀,   A₁ = c₀ (Q₁ − Q₀ − h V₀) − A₀,

with J the step's exact tangent at the converged state (the same matrix Newton
used), Q, V, A = dq/dθ, dq̇/dθ, dq̈/dθ.  The explicit partials are exact: every
force of the kind-'a', 'b', 's' families (and its dashpot) is proportional to
its stiffness, ∂r/∂α = M q̇ + m_qu u̇, ∂r/∂β = f_β/β.  The reaction's derivative
uses the same pieces (its rows of the tangent, the damping matrix and the
coupling mass).  Anything else (effect parameters, history families, a start
off rest) raises SensitivityError and the caller falls back to finite differences.
"""
from __future__ import annotations

import copy

import numpy as np

from .dynamics import _System, _factor
from .sensitivity import Sensitivity, SensitivityError

__all__ = ["dynamic_jacobian", "BASE_NAMES"]

BASE_NAMES = ("a", "b", "s", "alpha", "beta")


def _coupling_rows(S, blocks, transpose=False):
    """Σ_c ū_c A[c, j] over the prescribed coordinates c (free j) of per-family element blocks A."""
    P = S.model._pattern
    if transpose:
        blocks = [b.reshape(len(b), int(np.sqrt(b.shape[1])), -1).transpose(0, 2, 1).reshape(len(b), -1)
                  for b in blocks]
    hv = np.concatenate([b.ravel() for b in blocks])
    return np.bincount(P["coup_row"], hv[P["coup"]] * P["coup_w"], minlength=S.model.n) / S.model.u_max


def dynamic_jacobian(model, theta: dict, names, base) -> Sensitivity:
    """dR/dθ and dxy/dθ at the rows of ``base`` (a DynamicResult of ``model``) for ``names`` ⊂ BASE_NAMES."""
    names = list(names)
    bad = [n for n in names if n not in BASE_NAMES]
    if bad:
        raise SensitivityError(f"no analytic dynamic sensitivity for {bad} (only {BASE_NAMES})")
    if not base.ok or not base.steps:
        raise SensitivityError("the base run did not complete or holds no steps")
    t0, u0, ud0, udd0, qs_start = base.start
    if not qs_start or u0 != 0.0:
        raise SensitivityError("the run did not start at rest (u(t0) = 0, quasi-static start)")
    m = model.replace(families=copy.deepcopy(model.families))
    if any(hasattr(f, "begin_step") for f in m.families):
        raise SensitivityError("history families: finite differences")
    S = _System(m)
    fams = m.families
    M, Mqq, mqu, muu = S.M, S.M.qq, S.M.qu, S.M.uu
    alpha, beta = S.alpha, S.beta
    k = len(names)
    n = m.n
    kinds = {nm: [i for i, f in enumerate(fams) if f.kind == nm] for nm in ("a", "b", "s")}
    val = {nm: float(theta[nm]) for nm in names}
    Mdata = S.pattern_data(Mqq)
    Md = Mqq.toarray() if n <= 400 else Mqq

    def only(blocks, idx):
        return [b if i in idx else np.zeros_like(b) for i, b in enumerate(blocks)]

    def explicit(o, v, ud):
        """∂r/∂θ (n, k) and ∂R/∂θ (k,) at fixed q, q̇, q̈ (o: an evaluation with its element terms)."""
        el = o["elements"]
        dr = np.zeros((n, k))
        dR = np.zeros(k)
        for j, nm in enumerate(names):
            if nm in ("a", "b", "s"):
                idx = set(kinds[nm])
                g = S.scatter(only(el["g"], idx)) + S.scatter(only(el["fb"], idx))
                dr[:, j] = S.to_free(g) / val[nm]
                dR[j] = float(S.ub @ g) / val[nm]
            elif nm == "alpha":
                dr[:, j] = Mqq @ v + mqu * ud
                dR[j] = float(mqu @ v) + muu * ud
            elif nm == "beta" and beta > 0:
                dr[:, j] = S.to_free(o["fb"]) / beta
                dR[j] = float(S.ub @ o["fb"]) / beta
            elif nm == "beta":
                raise SensitivityError("β = 0: the dashpot forces' derivative needs β > 0 (use finite differences)")
        return dr, dR

    # --- start: q₀ = 0 at rest, q̇₀ = −K⁻¹ (∂s/∂u) u̇₀, q̈₀ from the equation of motion
    q = np.zeros(n)
    v0 = base.v[0]
    xd0 = S.full_velocity(v0, ud0)
    o = S.evaluate(q, 0.0, xd0, True)
    Q = np.zeros((n, k))
    V = np.zeros((n, k))
    if ud0 != 0.0:
        solveK = _factor(S.matrix(o["Kdata"]))
        el = o["elements"]
        rhs = np.zeros((n, k))
        for j, nm in enumerate(names):
            if nm in ("a", "b", "s"):
                idx = set(kinds[nm])
                Kj = S.matrix(S.assemble(only(el["h"], idx)))
                bj = _coupling_rows(S, only(el["h"], idx))
                rhs[:, j] = (Kj @ v0 + bj * ud0) / val[nm]
        V = -solveK(rhs)
    dr0, _ = explicit(o, v0, ud0)
    C0 = S.matrix(o["Cdata"]) if beta else None
    rhs = dr0 + alpha * (Mqq @ V) + (C0 @ V if C0 is not None else 0.0)
    A = -_factor(Mqq.tocsr())(rhs)
    o_start = o

    nrow = len(base.t_s)
    dRrows = np.zeros((nrow, k))
    nmain = m.lattice.n_main
    has_xy = m.observe is not None or len(m.X0) >= nmain
    dxy = np.zeros((nrow, nmain if has_xy else 0, 2, k))
    dstates = [np.zeros((n, k)) for _ in range(nrow)]
    end_of = {s: i for i, s in enumerate(base.row_end) if s >= 0}

    def reaction_rows(o, Q1, V1, A1, v1, ud1):
        el = o["elements"]
        dR_dq = _coupling_rows(S, el["h"]) + (_coupling_rows(S, el["D"], transpose=True) if beta else 0.0)
        dR_dv = alpha * mqu + (_coupling_rows(S, el["C"]) if beta else 0.0)
        return dR_dq @ Q1 + dR_dv @ V1 + mqu @ A1

    dRrows[0] = explicit(o_start, v0, ud0)[1] + reaction_rows(o_start, np.zeros((n, k)), V, A, v0, ud0)
    for si, (t1, h, lam1, ud1, udd1, q1, v1, a1) in enumerate(base.steps):
        c0, c1 = 4.0 / h ** 2, 2.0 / h
        xd1 = S.full_velocity(v1, ud1)
        o = S.evaluate(q1, lam1, xd1, True)
        Jd = (c0 + c1 * alpha) * Mdata + o["Kdata"]
        if beta:
            Jd = Jd + c1 * o["Cdata"] + o["Ddata"]
        C = S.matrix(o["Cdata"]) if beta else None
        dr, dRx = explicit(o, v1, ud1)
        W = c1 * Q + V
        rhs = Md @ (c0 * Q + c0 * h * V + A) + alpha * (Md @ W) + (C @ W if C is not None else 0.0) - dr
        try:
            Q1 = _factor(S.matrix(Jd))(rhs)
        except (RuntimeError, np.linalg.LinAlgError, ValueError) as exc:
            raise SensitivityError(f"singular step tangent at t = {t1:.6g} s ({exc})") from None
        V1 = c1 * (Q1 - Q) - V
        A1 = c0 * (Q1 - Q - h * V) - A
        if si in end_of:
            i = end_of[si]
            dRrows[i] = dRx + reaction_rows(o, Q1, V1, A1, v1, ud1)
            dstates[i] = Q1
            if has_xy:
                D = np.zeros((m.dof.size, k))
                mask = m.dof >= 0
                D[mask] = Q1[m.dof[mask]]
                dxy[i] = np.moveaxis(m.main_positions(np.moveaxis(D.reshape(-1, 2, k), 2, 0)), 0, -1)
        Q, V, A = Q1, V1, A1
    return Sensitivity(names, dRrows, dxy, dstates)
