"""The adaptive settling driver of :class:`panto_mj.twin.quasistatic.Simulator`: Anderson mixing.

:class:`AdaptiveSettling` (mixed into the Simulator) holds :meth:`~AdaptiveSettling.relax`, the
fixed-point iteration z → G(z) of (positions, connect anchors, R) with Anderson mixing of the
last ``SimOptions.anderson`` steps, its secant pairs (:class:`_Secants`, Gram matrix kept up to
date) and normal equations (:func:`_gram_solve`), and the opt-in geometric armature.  Units as in
:mod:`panto_mj.twin`: mm, N, s, t.  See :mod:`panto_mj.twin.quasistatic` for the whole driver.
"""
from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

__all__ = ["AdaptiveSettling", "Relaxation"]


class AdaptiveSettling:
    """Mixin of :class:`~panto_mj.twin.quasistatic.Simulator`: adaptive settling (see the module docstring)."""

    def _pack(self, qpos, anchors, R):
        """State vector of the fixed-point iteration, every entry in mm (hinges × link length, R / kp)."""
        return np.concatenate([qpos / self.rscale, anchors[:, :2].ravel(), [R / self.kp]])

    def _unpack(self, z):
        d, m = self.d, self.m
        nq = m.nq
        d.qpos[:] = z[:nq] * self.rscale
        d.qvel[:] = 0.0
        if len(self.C):
            a = m.eq_data[self.C, 3:6]
            a[:, :2] = z[nq:nq + 2 * len(self.C)].reshape(-1, 2)
            m.eq_data[self.C, 3:6] = a
        self.R = float(z[-1] * self.kp)

    def relax(self, u_mm: float, R_guess: float | None = None, max_steps: int | None = None,
              tol_N: float | None = None) -> "Relaxation":
        """Settle the grip at ``u_mm`` (mm) adaptively; returns a :class:`Relaxation`.

        Each MuJoCo step from a state with zero velocity is a damped Newton
        step of the constrained energy lacking the constraints' geometric
        stiffness: a fixed-point map z → G(z) whose fixed point is the
        equilibrium (z: positions, connect anchors, R).  Where plain steps
        converge slowly (tension-dominated sheets: the missing stiffness of a
        tensed link turning about its hinge, T·ℓ, is of the order of the
        bending stiffness) Anderson mixing of the last ``SimOptions.anderson``
        steps — a multisecant quasi-Newton method on the twin's own residual,
        one MuJoCo step per iteration — supplies it.  Stagnation (the best
        residual not halved in ``stall_steps`` steps) or divergence (residual
        10³× the best) restarts the mixing from the best state with τ ten
        times larger (heavier damping: shorter, safer steps), up to
        ``tau_max_s``; a stagnation there ends the point ('stalled').  The step
        budget is ``max_steps`` (a cap; the point ends earlier on stagnation).
        ``tol_N`` (N) replaces the options' tolerance tol_N + tol_rel·|R|.
        """
        o, m, d = self.opt, self.m, self.d
        cap = int(max_steps or o.max_steps)
        depth = int(o.anderson)
        self.consistent = False
        if R_guess is not None and np.isfinite(R_guess):
            self.R = float(R_guess)
        if getattr(self, "_geo_set", False):
            m.dof_armature[:] = self._armature
            self._geo_set = False
        self._geo_set = bool(o.geometric_armature and getattr(self, "_last_relax", 0) > 3 and self._geometric_armature())
        if m.nq != m.nv:
            depth = 0                     # quaternions: no linear state space to mix in
        z = self._pack(d.qpos, m.eq_data[self.C, 3:6], self.R) if m.nq == m.nv else None
        saved = getattr(self, "_pairs", None)                                  # (Δf, Δg) secant pairs
        pairs = None
        if z is not None and depth:
            warm = o.anderson_warm and saved is not None and (saved.n, saved.depth) == (len(z), depth)
            pairs = saved.copy() if warm else _Secants(depth, len(z))
        last = None                                                            # (f, g) of the last iterate
        carried, res_prev = (len(pairs) if pairs is not None else 0), np.inf
        best, best_z, mark, n_best_improved = np.inf, None, np.inf, 0
        tau0, restarts, mixed, since = self.tau, 0, 0, 0
        res_first = None
        for n in range(1, cap + 1):
            if z is not None:
                self._unpack(z)
            pre = (d.qpos.copy(), d.qvel.copy(), m.eq_data[self.C, 3:6].copy(), d.time)
            d.ctrl[self.tw.grip_act] = u_mm + self.R / self.kp
            self.step()
            res = self.residual()
            if res_first is None:
                res_first = res
            finite = np.isfinite(res) and np.isfinite(d.qpos).all()
            R_new = self.reaction() if finite else np.nan
            grip_ok = abs(pre[0][self.grip_q] - m.qpos0[self.grip_q] - u_mm) <= o.grip_tol_mm
            tol = (o.tol_N + o.tol_rel * abs(R_new if finite else 0.0)) if tol_N is None else tol_N
            if finite and res <= tol and grip_ok and n >= o.min_steps and self._gap_ok(tol):
                if o.anchor_correction:
                    self._correct_anchors()
                if pairs is not None:
                    g = self._pack(d.qpos, m.eq_data[self.C, 3:6], R_new)
                    if last is not None:
                        pairs.append(g - z - last[0], g - last[1])
                    self._pairs = pairs              # the secant pairs carry over to the next point
                self.post = (d.qpos.copy(), np.zeros(m.nv), m.eq_data[self.C, 3:6].copy(), R_new, d.time)
                d.qpos[:], d.qvel[:], d.time = pre[0], pre[1], pre[3]
                if len(self.C):
                    m.eq_data[self.C, 3:6] = pre[2]
                self.R = R_new
                self.consistent = True
                self._last_relax = n
                return Relaxation("settled", n, res, res_first, tau0, self.tau, restarts, mixed)
            if carried and finite and res > res_prev:
                # the pairs of the point before mislead here: drop those still in the window
                pairs.keep_newest(max(0, len(pairs) - carried))
                carried = 0
            res_prev = res
            if finite and res < mark / 2:
                mark, n_best_improved = res, n
            if finite and res < best:
                best, best_z = res, (z if z is not None else None)
            self.R = R_new
            if o.anchor_correction and finite:
                self._correct_anchors()
            diverged = (not finite) or res > 1e3 * best
            stalled = n - n_best_improved >= o.stall_steps
            if diverged or stalled:
                # restart the mixing from the best state; heavier damping on divergence or on the
                # second stagnation in a row (τ changes the connects' regulariser: the residuals
                # before and after are not comparable, so the best is forgotten, not its state)
                restarts += 1
                since += 1
                at_max = self.tau * 10 > o.tau_max_s * (1 + 1e-9)
                if (diverged or since >= 2) and not at_max:
                    self.set_tau(self.tau * 10)
                    best, mark, since = np.inf, np.inf, 0
                elif at_max and (stalled and since >= 2 or not finite) or restarts > o.max_restarts:
                    outcome = "unstable" if not finite else "stalled"
                    self._restore_best(best_z, pre)
                    self._last_relax = n
                    return Relaxation(outcome, n, best if finite else np.inf, res_first, tau0, self.tau,
                                      restarts, mixed)
                if pairs is not None:
                    pairs.clear()
                last, carried = None, 0
                n_best_improved, mark = n, min(mark, best)
                if best_z is not None:
                    z = best_z.copy()
                    continue
                z = None
                d.qpos[:], d.qvel[:] = pre[0], 0.0
                continue
            if z is None:
                continue
            g = self._pack(d.qpos, m.eq_data[self.C, 3:6], self.R)
            f = g - z
            if last is not None and pairs is not None:
                if len(pairs) == depth:
                    carried = max(0, carried - 1)     # the oldest pair leaves the window
                pairs.append(f - last[0], g - last[1])
            last = (f, g)
            if pairs is not None and len(pairs):
                z = g - pairs.mix(f)
                mixed += 1
            else:
                z = g
        self._restore_best(best_z, None)
        self._last_relax = cap
        return Relaxation("max_steps", cap, best, res_first, tau0, self.tau, restarts, mixed)

    def _gap_ok(self, tol_N) -> bool:
        """Whether the connects' physical gaps at the state the last step started from are within the
        tolerance: max gap × the stiffest axial spring (N/mm) ≤ ``tol_N``.

        The force residual alone does not see a gap: a state whose moved anchors are not yet those of its
        own connect forces balances with the copies of a pivot apart, an equilibrium of a sheet whose
        pins have play.  A start moved onto the model's equilibrium (``SimOptions.model_correction``)
        can settle on its first step with the extrapolated anchors: measured on 20×3 bias extension at
        tol_N = 1e-8 N, gaps up to 2.2e-8 mm and the reference model's residual at the twin's state
        2.6e-7 N without this test (the axial stiffness 6.5 N/mm × 2e-8 mm), against 3.9e-9 mm and
        1.1e-8 N with it or without the correction."""
        if not len(self.C):
            return True
        k = getattr(self, "_k_gap", None)
        if k is None:
            sl = self.m.jnt_type == mujoco.mjtJoint.mjJNT_SLIDE
            k = self._k_gap = float(np.max(self.m.jnt_stiffness[sl], initial=0.0)) or 1.0
        g = self.gaps()
        return bool(k * float(np.max(np.abs(g[:, :2]))) <= tol_N)

    def _geometric_armature(self):
        """Armature h²·T·ℓ on the hinge of every link in tension T (N; ℓ its length, mm) at the current state,
        on top of the dynamics' own (``SimOptions.geometric_armature``).

        A MuJoCo step from rest solves with the metric M + hD + h²K, K the joint and tendon stiffness:
        the geometric stiffness of a tensed link turning about its hinge, T·ℓ (N·mm/rad), is missing, the
        reason plain steps overshoot and creep on tension-dominated sheets (and the mixing needs many
        secants).  Its diagonal added as armature brings the step closer to a Newton step; inertia only,
        so the equilibrium is unchanged, and the connects' regulariser (``mj_setConst``) is left as it
        is (the anchor correction reads the actual one).  Applied before a point that follows one of
        more than 3 steps (a changed metric makes the carried secant pairs slightly stale: easy cells,
        2–3 steps a point, are left as they were), and removed at the start of the next.  Measured on
        the robustness matrix (steps of the whole run): 20×3 bias extension at α = 30° 194 → 164,
        6×1 127 → 98, 6×1 bias at 45° 113 → 95; a point load along a 30° fiber 140 → 139 (6×1), 238 →
        224 (20×3).  Off by default: the settled states differ within the tolerance, but the connects'
        physical gaps settle less far (specimen, 5 points: up to 1.9e-6 mm against 7.7e-7 mm without)
        and switching the metric back for the last steps of a point costs more steps than it saves."""
        m, d = self.m, self.d
        geo = getattr(self, "_geo_links", None)
        if geo is None:
            hinge, slide = [], []
            for l in range(len(self.tw.lattice.links)):
                g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"link{l}")
                if g < 0:
                    continue
                B = int(m.geom_bodyid[g])
                js = range(m.body_jntadr[B], m.body_jntadr[B] + m.body_jntnum[B])
                h = [j for j in js if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
                sl = [j for j in js if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE]
                if len(h) == 1 and len(sl) == 1:
                    hinge.append(m.jnt_dofadr[h[0]]), slide.append(sl[0])
            sl = np.array(slide, int)
            geo = self._geo_links = (np.array(hinge, int), sl, m.jnt_qposadr[sl])
        hinge, slide, sq = geo
        if not len(hinge):
            return False
        ext = d.qpos[sq] - m.qpos_spring[sq]
        T = np.maximum(m.jnt_stiffness[slide] * ext, 0.0)       # link tension, N (axial spring, seed paper Eq. 2)
        arm = self._armature.copy()
        np.add.at(arm, hinge, m.opt.timestep ** 2 * T * (self.tw.lattice.link_length_mm + ext))
        m.dof_armature[:] = arm
        return True

    def _restore_best(self, best_z, pre):
        """Leave the twin in the best state seen (measured by :meth:`measure` afterwards)."""
        if best_z is not None:
            self._unpack(best_z)
        elif pre is not None:
            self.d.qpos[:], self.d.qvel[:] = pre[0], 0.0
        self.consistent = False


def _least_squares(dF, f):
    """γ minimising |f − dFᵀγ| (dF: k × N, k ≤ ~24 ≪ N) by the k × k normal equations (see :func:`_gram_solve`)."""
    return _gram_solve(dF @ dF.T, dF @ f)


_LAPACK = []


def _gram_solve(G, b):
    """γ solving the normal equations G·γ = b of the Anderson least squares (G: k × k Gram matrix).

    Cholesky of the Jacobi-scaled G (LAPACK potrf/potrs: ~10× cheaper than an eigen-solve at k = 24,
    which was most of the Python time of a step on 6×1) when its pivots — the squared sine of the angle
    between each secant and the span of the ones before — are all above 1e-10; otherwise (nearly
    dependent secants) the truncated eigen-solve: eigenvalues below 1e-14 of the largest dropped
    (singular values below 1e-7 of the largest)."""
    if not _LAPACK:      # imported once: a function-level import costs ~40 µs a call (SciPy's lazy loader)
        from scipy.linalg.lapack import dpotrf, dpotrs
        _LAPACK.extend((dpotrf, dpotrs))
    dpotrf, dpotrs = _LAPACK
    dg = np.sqrt(G.diagonal())
    if dg.min() > 0:
        c, info = dpotrf(G / np.outer(dg, dg), lower=1, clean=0)
        if info == 0 and c.diagonal().min() ** 2 >= 1e-10:
            y, info = dpotrs(c, b / dg, lower=1)
            if info == 0:
                return y / dg
    w, V = np.linalg.eigh(G)
    keep = w > 1e-14 * max(w[-1], 1e-300)
    return V[:, keep] @ ((V[:, keep].T @ b) / w[keep])


class _Secants:
    """The Anderson mixing's secant pairs (Δf, Δg), at most ``depth``, in preallocated rows with their Gram
    matrix ΔFΔFᵀ kept up to date: one k·N product per new pair instead of rebuilding ΔF, ΔG and the
    Gram matrix (k²·N) on every step."""

    def __init__(self, depth, n):
        self.depth, self.n = int(depth), int(n)
        self.DF = np.zeros((self.depth, self.n))
        self.DG = np.zeros((self.depth, self.n))
        self.G = np.zeros((self.depth, self.depth))
        self.order = []                # slots in use, oldest first

    def __len__(self):
        return len(self.order)

    def copy(self):
        c = _Secants.__new__(_Secants)
        c.depth, c.n, c.order = self.depth, self.n, list(self.order)
        c.DF, c.DG, c.G = self.DF.copy(), self.DG.copy(), self.G.copy()
        return c

    def append(self, df, dg):
        """Add a pair; the oldest leaves when ``depth`` are held."""
        if len(self.order) >= self.depth:
            slot = self.order.pop(0)
        else:
            used = set(self.order)
            slot = next(i for i in range(self.depth) if i not in used)
        self.DF[slot], self.DG[slot] = df, dg
        row = self.DF @ df
        self.G[slot, :] = row
        self.G[:, slot] = row
        self.order.append(slot)

    def keep_newest(self, k):
        self.order = self.order[len(self.order) - k:] if k > 0 else []

    def clear(self):
        self.order = []

    def mix(self, f):
        """ΔGᵀγ with γ minimising |f − ΔFᵀγ|: the mixed state is g − ΔGᵀγ."""
        b = self.DF @ f
        if len(self.order) == self.depth:      # all slots in use: γ does not depend on their order
            return _gram_solve(self.G, b) @ self.DG
        idx = np.array(self.order)
        gamma = np.zeros(self.depth)
        gamma[idx] = _gram_solve(self.G[idx][:, idx], b[idx])
        return gamma @ self.DG


@dataclasses.dataclass
class Relaxation:
    """What :meth:`Simulator.relax` did at one point: outcome ('settled', 'stalled', 'max_steps',
    'unstable'), MuJoCo steps, final (best) and first residual (N), τ at the start and end (s),
    restarts (stagnation or divergence: mixing reset, τ × 10) and Anderson-mixed steps."""

    outcome: str
    steps: int
    residual_N: float
    first_residual_N: float
    tau_start_s: float
    tau_end_s: float
    restarts: int
    mixed: int
