"""Predictors of the quasi-static driver: where each load point starts (:class:`Predicting`, mixed into
:class:`panto_mj.twin.quasistatic.Simulator`), the linear response of the twin's model and the affine
stretch along the travel.  Units as in :mod:`panto_mj.twin`: mm, N.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from .anderson import _Secants
from .read import PositionMap, qpos_from_positions, twin_test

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
        nc = getattr(self, "_newton", None) if linear else None     # the corrector's model when built
        if nc:
            guess = _linear_guess(self.tw, u, nc)
        else:
            guess = _linear_guess(self.tw, u) if linear else None
        tangent_ok = guess is not None
        if not tangent_ok:
            guess = _affine_guess(self.tw.lattice, u, twin_test(self.tw))
        self.d.qpos[:] = nc["map"](guess) if nc else qpos_from_positions(self.tw, guess)
        return self.d.qpos / lam if tangent_ok and lam != 0 else None

    def _corrector(self):
        """The model the twin describes, its position map and a factorisation of its tangent (built once;
        False when the twin describes no model :meth:`correct` can use)."""
        nc = getattr(self, "_newton", None)
        if nc is None:
            from .describe import twin_to_model
            try:
                model, _ = twin_to_model(self.tw)
                if model.u_max != self.u_max:
                    model = model.replace(u_max=self.u_max)
                from ..solve.solvers import SPARSE_ABOVE
                nc = {"model": model, "map": PositionMap(self.tw, self.d), "solve": None, "factors": 0,
                      "dense_below": SPARSE_ABOVE}
            except (KeyError, TypeError, ValueError, ArithmeticError, IndexError):
                nc = False
            self._newton = nc
        return nc

    def correct(self, lam, tol_N: float, skip_below_N: float = 0.0, renew_below_N: float = 0.0):
        """Move the predicted state onto the equilibrium at ``lam`` of the model the twin describes
        (``SimOptions.model_correction``); returns that model's residual at the predicted state (N),
        see below.

        The model is :func:`panto_mj.twin.describe.twin_to_model` of the twin (lattice, per-element
        stiffnesses and laws; the cosine law exact, as the driver's exact forces make the twin's), built
        once.  From the points of the predicted state (q = their displacements): the fixed-point map
        q → q − K⁻¹s(q) with K a factorisation of that model's tangent kept from point to point,
        Anderson-mixed over its last 6 steps (the modes in which the tangent changed are what the secants
        capture); K is renewed at the best q when the mixing stalls (the best residual not down 9× in two
        iterations; at once after two points that needed it, and at every point below
        :data:`~panto_mj.solve.solvers.SPARSE_ABOVE` unknowns, where the dense inverse is cheap), then
        Newton; at most 10 iterations, until the model's residual is at most ``tol_N`` (N); then the twin
        is put on those points
        (:class:`~panto_mj.twin.read.PositionMap`).  The connect anchors, R and velocities stay as the
        predictor set them.  A correction that does not reduce the model's residual is not applied, nor
        one from a state whose model residual is at most ``skip_below_N`` (N): returns (residual N,
        applied), residual None when the twin describes no model this can use.  ``renew_below_N`` (N):
        once the model's residual is at most this, renew K there (a stability check due at this point
        takes its inertia, twin/stability.py, and Newton finishes the correction)."""
        nc = self._corrector()
        if nc is False:
            return None, False
        try:
            model = nc["model"]
            mujoco.mj_kinematics(self.m, self.d)
            q = model.displacements(self.tw.positions(self.d))
            ev = model.evaluate(q, lam, hessian=nc["solve"] is None)
            s0 = float(np.abs(ev.s).max())
            if not np.isfinite(s0):
                return None, False
            if s0 <= skip_below_N:
                return s0, False
            q_best, s_best, fresh, s_prev, failed = q, s0, False, None, False
            if model.n <= nc["dense_below"] and nc["solve"] is not None:
                # a small tangent: its dense inverse costs less than the evaluations a stale one needs
                nc["solve"], ev = None, model.evaluate(q, lam)
            elif nc["solve"] is not None and nc.get("fails", 0) >= 2:
                # the stale tangent failed at the last two points (a tangent that changes fast, e.g. near a
                # bifurcation): renew it at once, and try the stale one again at the next point
                nc["solve"], nc["fails"], ev = None, 1, model.evaluate(q, lam)
            q_cur, ev_cur, ev_best, sec, last, trail = q, ev, ev, None, None, [s0]
            for _ in range(10):
                if s_best <= tol_N:
                    break
                if not fresh and s_best <= renew_below_N:
                    nc["solve"], ev_best = None, model.evaluate(q_best, lam)
                if nc["solve"] is None:
                    if ev_best.K is None:
                        ev_best = model.evaluate(q_best, lam)
                    q_cur, ev_cur = q_best, ev_best
                    nc["solve"], nc["factors"], fresh = _solver(ev_best.K), nc["factors"] + 1, True
                    # kept for the stability check of this point (twin/stability.py): the SuperLU object
                    nc["lu"], nc["K"], nc["lu_lam"] = getattr(nc["solve"], "__self__", None), ev_best.K, float(lam)
                    nc["lu_res"] = s_best
                f = -nc["solve"](ev_cur.s)
                if fresh:
                    q_new = q_cur + f                                        # Newton
                    if s_prev is not None and s_best <= s_prev / 100 and s_best ** 2 / s_prev <= 0.1 * tol_N:
                        # converging quadratically: this step lands far below the tolerance (MuJoCo's
                        # residual checks the state anyway), no evaluation to confirm it
                        q_best = q_new
                        break
                else:
                    # the stale tangent's fixed-point map q → q + f, Anderson-mixed over its last 6 steps
                    # (the few modes in which the tangent changed, e.g. a softening one, are what the
                    # secants capture: a refactorisation is rarely needed)
                    g = q_cur + f
                    if sec is None:
                        sec = _Secants(6, len(q_cur))
                    if last is not None:
                        sec.append(f - last[0], g - last[1])
                    last = (f, g)
                    q_new = g - sec.mix(f) if len(sec) else g
                ev_new = model.evaluate(q_new, lam, hessian=False)
                s_new = float(np.abs(ev_new.s).max())
                if not np.isfinite(s_new):
                    break
                if s_new < s_best:
                    s_prev, q_best, s_best, ev_best = s_best, q_new, s_new, ev_new
                trail.append(s_best)
                if fresh:
                    if s_new > trail[-2] / 3:
                        break                     # a fresh tangent gains little: leave it there
                    q_cur, ev_cur = q_best, ev_best
                    continue
                q_cur, ev_cur = q_new, ev_new
                if len(trail) >= 3 and s_best > trail[-3] / 9 or s_new > 1e3 * s_best:
                    failed = True                 # the mixing stalls: renew the tangent at the best state
                    nc["solve"], ev_best, s_prev = None, model.evaluate(q_best, lam), None
            nc["fails"] = nc.get("fails", 0) + 1 if failed else (nc.get("fails", 0) if fresh else 0)
        except (KeyError, TypeError, ValueError, ArithmeticError, IndexError, RuntimeError,
                np.linalg.LinAlgError):
            nc["solve"] = None
            return None, False
        if s_best < s0:
            self.d.qpos[:] = nc["map"](model.positions(q_best, lam))
            return s0, True
        return s0, False


def _solver(K):
    """A solve function for the model's tangent K: the reference solver's (symmetric-mode SuperLU) above
    :data:`~panto_mj.solve.solvers.SPARSE_ABOVE` unknowns; below, the dense inverse (one matrix-vector
    product a solve: SciPy's ``lu_solve`` wrapper costs ~0.25 ms a call on 6×1, the product ~10 µs)."""
    from ..solve.solvers import SPARSE_ABOVE, factorize
    if K.shape[0] > SPARSE_ABOVE:
        return factorize(K)
    A = K.toarray() if hasattr(K, "toarray") else np.asarray(K)
    inv = np.linalg.inv(A)
    if not np.all(np.isfinite(inv)):
        raise np.linalg.LinAlgError("singular tangent")
    return inv.__matmul__


def _linear_guess(tw, u_mm, nc=None):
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
        if nc:       # the corrector's model (the twin's own elements); its tangent at rest is kept
            model = nc["model"]
        else:
            model = build_model(tw.lattice, Stiffness(st["a_N_per_mm"], st["b_Nmm"], st["s_Nmm"]),
                                u_max=float(meta["u_max_mm"]), bending=meta.get("bending") or "cosine",
                                test=twin_test(tw))
        lam = float(u_mm) / float(model.u_max)
        ev = model.evaluate(np.zeros(model.n), 0.0)
        solve = _solver(ev.K) if nc else factorize(ev.K)   # the reference solver's SuperLU (large K)
        if nc:
            nc["solve"], nc["factors"] = solve, nc["factors"] + 1
        dq = -solve(ev.dsdl) * lam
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
