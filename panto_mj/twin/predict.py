"""Predictors of the quasi-static driver: where each load point starts (:class:`Predicting`, mixed into
:class:`panto_mj.twin.quasistatic.Simulator`), the linear response of the twin's model and the affine
stretch along the travel.  Units as in :mod:`panto_mj.twin`: mm, N.
"""
from __future__ import annotations

import math

import numpy as np

from .read import qpos_from_positions, twin_test

__all__ = ["Predicting"]


class Predicting:
    """Mixin of :class:`~panto_mj.twin.quasistatic.Simulator`: secant, Lagrange and first-point predictors."""

    def secant(self, hist, lam):
        """Start from the secant extrapolation to ``lam`` of the last two settled states in ``hist``
        ((λ, state) pairs): positions and connect anchors extrapolated, velocities zeroed.
        Returns the extrapolated grip reaction (N), or None when the two λ coincide."""
        (l1, s1), (l2, s2) = hist[-2], hist[-1]
        self.restore(s2)
        if abs(l2 - l1) <= 1e-15:
            return None
        w = (lam - l2) / (l2 - l1)
        self.d.qpos[:] = s2[0] + w * (s2[0] - s1[0])
        self.d.qvel[:] = 0.0
        if len(self.C):
            self.m.eq_data[self.C, 3:6] = s2[2] + w * (s2[2] - s1[2])
        return s2[3] + w * (s2[3] - s1[3])

    def extrapolate(self, hist, lam, order: int = 2, tangent=None):
        """Start from the Lagrange extrapolation to ``lam`` of the last ``order`` + 1 settled states in
        ``hist`` ((λ, state) pairs; fewer when ``hist`` is shorter): positions, connect anchors and R
        extrapolated, velocities zeroed.  Order 1 is :meth:`secant`, or, from the rest state with
        ``tangent`` (dq/dλ at rest), the quadratic through rest, that tangent and the last state.
        Returns the extrapolated R (N), or None when two λ coincide."""
        p = min(int(order), len(hist) - 1)
        if p == 1 and tangent is not None and hist[0][0] == 0.0 and not np.any(hist[0][1][0]):
            # from rest with a known tangent t (qpos per unit λ): q = λ·t + (q₁ − λ₁·t)·(λ/λ₁)²
            R = self.secant(hist, lam)
            (l1, s1) = hist[-1]
            if R is not None and l1 > 0:
                self.d.qpos[:] = lam * tangent + (s1[0] - l1 * tangent) * (lam / l1) ** 2
            return R
        if p <= 1:
            return self.secant(hist, lam)
        pts = hist[-(p + 1):]
        ls = [float(lk) for lk, _ in pts]
        self.restore(pts[-1][1])
        if min(abs(a - b) for i, a in enumerate(ls) for b in ls[i + 1:]) <= 1e-15:
            return None
        w = [math.prod((lam - lj) / (li - lj) for j, lj in enumerate(ls) if j != i) for i, li in enumerate(ls)]
        self.d.qpos[:] = sum(wi * st[0] for wi, (_, st) in zip(w, pts))
        self.d.qvel[:] = 0.0
        if len(self.C):
            self.m.eq_data[self.C, 3:6] = sum(wi * st[2] for wi, (_, st) in zip(w, pts))
        return float(sum(wi * st[3] for wi, (_, st) in zip(w, pts)))

    def first_guess(self, lam, linear=True):
        """Pose the twin for the first load point ``lam`` from rest: the linear response of its model
        (``linear``; see :func:`_linear_guess`) or, failing that, the affine stretch along the test's
        travel.  Returns dq/dλ at rest (qpos per unit λ) from the linear response, else None."""
        u = lam * self.u_max
        guess = _linear_guess(self.tw, u) if linear else None
        tangent_ok = guess is not None
        if not tangent_ok:
            guess = _affine_guess(self.tw.lattice, u, twin_test(self.tw))
        self.d.qpos[:] = qpos_from_positions(self.tw, guess)
        return self.d.qpos / lam if tangent_ok and lam != 0 else None


def _linear_guess(tw, u_mm):
    """Points of the linear response to the travel ``u_mm`` (mm) of the paper's model of the twin, or None.

    The model of the lattice, stiffnesses a, b, s, bending law and test in the
    twin's metadata (per-element edits of the file are ignored: this is only
    a predictor); one sparse solve with its tangent at rest (Eq. 6 at q = 0):
    dq = −K⁻¹·∂s/∂λ·λ.  On 60×10 the first point then takes 3 MuJoCo steps
    instead of 8 from the affine stretch.  None when the metadata lacks them.
    """
    from ..model.assembly import Stiffness, build_model
    from ..solve.solvers import factorize
    meta = tw.meta
    st = meta.get("stiffness") or {}
    try:
        model = build_model(tw.lattice, Stiffness(st["a_N_per_mm"], st["b_Nmm"], st["s_Nmm"]),
                            u_max=float(meta["u_max_mm"]), bending=meta.get("bending") or "cosine",
                            test=twin_test(tw))
        lam = float(u_mm) / float(model.u_max)
        ev = model.evaluate(np.zeros(model.n), 0.0)
        dq = -factorize(ev.K)(ev.dsdl) * lam           # the reference solver's symmetric-mode SuperLU
    except (ValueError, ArithmeticError, RuntimeError, KeyError, TypeError, IndexError, np.linalg.LinAlgError):
        return None
    X = model.positions(dq, lam).reshape(-1, 2)
    if not np.all(np.isfinite(X)) or X.shape != tw.lattice.X0.shape:
        return None
    return X


def _affine_guess(lat, u_mm, test=None):
    """Points moved along the test's travel in proportion to their distance from the left grip, mm.

    The machine's points (right grip, or the point load's node) move exactly u_mm, the left grip not.
    """
    from ..model.loading import BIAS
    test = test or BIAS
    X = lat.X0.copy()
    moved = lat.right_grip if len(lat.right_grip) else np.array([test.loaded_node(lat)])
    x0, x1 = X[lat.left_grip, 0].max(), X[moved, 0].min()
    f = np.clip((lat.X0[:, 0] - x0) / (x1 - x0), 0.0, 1.0)
    f[moved] = 1.0
    f[lat.left_grip] = 0.0
    X += u_mm * f[:, None] * test.direction
    return X
