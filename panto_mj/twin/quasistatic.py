"""Quasi-static bias-extension test run by MuJoCo on a twin from :mod:`panto_mj.twin`.

The right grip's position actuator is driven through the load points
λ_k·u_max; at each point MuJoCo steps the heavily damped model until it has
settled, and the point is recorded.  Units as in :mod:`panto_mj.twin`: mm,
N, s, t; energies N·mm.

How it is made fast and exact (each measured on the shipped models):

* ``integrator="discrete"`` (MuJoCo 4) is implicit in joint, tendon and
  actuator stiffness (metric M + hD + h²K), so h = 1 s is stable; every dof
  gets armature k·τ² and damping 2ζk·τ from the stiffness k it sees
  (:func:`panto_mj.twin.options.dof_stiffness`) with τ = 3e-5 s ≪ h, so each step is
  close to a Newton step of the constrained energy (the constraint
  curvature is what it misses).  A point that stalls is retried with τ ten
  times larger (heavier damping), which the specimen needs near λ = 0.8.
* Soft ``connect`` constraints settle with a gap r = −(1 + t_c/h)²·R·f (t_c
  the solref time constant, R the regulariser ``efc_R``, f the force
  ``efc_force``; measured, exact to round-off) because MuJoCo caps impedance
  at 0.9999.  After every step each connect's anchor on its second body is
  moved by that amount, so the *physical* gap (first body's point minus the
  second body's original anchor) goes to zero (< 1e-9 mm) while the
  constraint force is unchanged.
* That moved anchor is also where the connect's force acts on the second
  body, so the force f on a lever off by the shift s adds a moment s × f the
  pin does not have: the settled state is an equilibrium of MuJoCo but not
  of the model (measured on the specimen: 2–5e-4 of max R for a point load
  along a fiber and shear or point load at α = 60°, anchor shifts ~0.02 mm).
  The regulariser R ∝ ``body_invweight0`` (MuJoCo's estimate of the inverse
  mass, huge for the tiny armature k·τ², which is why the error depended on
  τ), so the Simulator scales ``body_invweight0`` by
  ``SimOptions.connect_compliance`` (default 1e-2) after every
  ``mj_setConst``: the shift and the moment error fall by that factor.
* The reaction R is read from the constraint force on the grip's slide dof
  (``−qfrc_constraint``), not from the actuator; the servo target is
  u + R/kp so the grip sits at u.
* Settling criterion: the static force residual ``qfrc_spring +
  qfrc_constraint + qfrc_actuator`` over every dof but the grip — hinge rows
  divided by the link length so every row is a force in N — at most
  ``SimOptions.tol_N`` (default 1e-6 N), and the grip within ``grip_tol_mm``
  of its target.  MuJoCo computes the residual of the state a step starts
  from, so the settled state is that one: it is restored and all of the
  step's kinematics and forces belong to it (no extra forward pass).  Each
  point's residual, steps and gap are logged.
* Adaptive settling (``SimOptions.driver = 'adaptive'``, the default;
  :meth:`Simulator.relax`).  A step from a state at rest is a damped Newton
  step lacking the constraints' geometric stiffness (a tensed link turning
  about its hinge, T·ℓ): a fixed-point map of (positions, connect anchors,
  R) whose fixed point is the equilibrium.  Plain steps converged slowly or
  not at all on tension-dominated sheets (α = 60° bias extension from
  λ = 0.65: 500 steps, residual 7e-5 N), and heavier damping (τ × 10) only
  crept.  Anderson mixing of the last 24 steps (a multisecant quasi-Newton
  method on the twin's own residual, one MuJoCo step per iteration, the
  secant pairs carried from point to point) settles every cell of
  ``benchmarks/robustness.py`` in a median 3 and at most ~40 steps per
  point.  Stagnation or divergence restarts the mixing from the best state,
  with τ × 10 after a second stagnation; the point's log says what was done
  (``PointLog.outcome``, ``mixed``, ``restarts``, ``tau_start_s``).  The
  mixing is a root finder: it also converges on a saddle, so in compression
  each settled point's stability is checked (negative pivots of the
  tangent of the twin's model at the twin's state) and a negative
  eigenvalue ends the run (UNSTABLE: a snap or bifurcation; the points
  before it kept, the message says what would help).  ``'damped'`` keeps the
  plain stepping with τ escalation (:meth:`Simulator.settle`).
* Exact forces (:mod:`panto_mj.twin.exact`, ``SimOptions.exact_forces``):
  the cosine bending law beyond its x⁴ Taylor polynomial and the moment of
  the moved connect anchors, added as ``qfrc_applied`` on every step, so the
  settled state is an equilibrium of the paper's model (the 20×3 drift).
* Predictor (default ``'quadratic'``): each point starts from the quadratic
  (Lagrange) extrapolation in λ of the last three settled states (positions,
  anchors, R) with zero velocity; the first point from the linear response
  of the paper's model of the twin (one sparse solve; an affine stretch
  along the travel for ``'secant'`` or when the metadata lacks it), the
  second from the quadratic through rest, that linear response (the
  tangent at rest) and the first point.  Its error is
  O(Δλ³) against the secant's O(Δλ²): on 60×10 at 10 points the residual
  at the start of a point drops from ~6e-5 N to ~2e-6 N, so a point takes
  2 steps instead of 3 (35 → 26 steps).  The states extrapolated from are
  not the recorded ones but those the confirming step reached (one more
  step towards equilibrium, kept in ``Simulator.post``): their smaller
  error is less amplified by the extrapolation weights, and on 60×10 the
  predicted state is itself settled from the third point on, so a point
  costs the one step that checks it (21 → 13 steps).  ``'secant'`` uses the last two
  states; ``'none'`` only moves the grip and lets the damped model follow
  (about twice the steps).
"""
from __future__ import annotations

import copy
import dataclasses
import math
import sys
import time

import mujoco
import numpy as np

from .exact import Exact
from .options import apply_dynamics, dof_stiffness, Dynamics
from .read import qpos_from_positions, read_twin, twin_test, Twin
from .results import (PointLog, SimError, SimOptions, SimResult, SimStatus,
                      element_energies)

__all__ = ["SimOptions", "SimError", "SimStatus", "PointLog", "SimResult", "simulate", "Simulator",
           "element_energies"]


_EQ = int(mujoco.mjtConstraint.mjCNSTR_EQUALITY)


def _step(m, d):
    try:
        mujoco.mj_step(m, d)
    except Exception as exc:  # MuJoCo reports a full arena as an engine error
        if "out of memory" in str(exc):
            raise SimError(f"MuJoCo ran out of its arena ({m.narena / 2**20:.0f} MiB, <size memory=...>): "
                           f"regenerate the model with `panto-mj generate`, which sizes it for the "
                           f"lattice, or raise the memory attribute by hand") from None
        raise


class Simulator:
    """A twin prepared for quasi-static stepping (dynamics retuned, anchors tracked).

    Parameters
    ----------
    source : path, XML string, MjSpec, MjModel or :class:`~panto_mj.twin.read.Twin`
        The twin.
    options : SimOptions
    """

    def __init__(self, source, options: SimOptions = SimOptions()):
        tw = source if isinstance(source, Twin) else read_twin(source)
        if options.twin_dynamics:
            own = tw.meta.get("dynamics") or {}
            if not ("tau_s" in own and "zeta" in own):
                raise SimError("twin_dynamics: this twin's metadata records no dynamics (tau_s, zeta); "
                               "regenerate it with `panto-mj generate` or set tau_s and zeta")
            options = dataclasses.replace(options, tau_s=float(own["tau_s"]), zeta=float(own["zeta"]))
        self.opt = o = options
        m = self.m = copy.deepcopy(tw.m)
        self.tw = Twin(m, tw.meta, tw.lattice, tw.point_body, tw.point_site, tw.copies,
                       tw.grip_dof, tw.grip_act, tw.elements, tw.connects, tw.path)
        self._stiff = dof_stiffness(m, parts=True)
        self.tau = None
        arm0 = m.dof_armature.copy()
        self.set_tau(o.tau_s, setconst=False)
        self.d = mujoco.MjData(m)
        if not np.array_equal(arm0, m.dof_armature):
            # the constants (invweights, M0) depend on the armature only here; a twin generated with
            # these dynamics (the default) already carries them, and mj_setConst costs O(nbody·nv)
            # (seconds at 60x10): recompute only when the armature changed
            mujoco.mj_setConst(m, self.d)
        m.body_invweight0[:] *= o.connect_compliance
        self.u_max = float(o.u_max_mm if o.u_max_mm is not None else tw.meta["u_max_mm"])
        self.kp = float(m.actuator_gainprm[tw.grip_act, 0])
        C = self.C = np.asarray(tw.connects, int)
        self._all_eq = bool(len(C) and m.neq == len(C) and np.array_equal(C, np.arange(m.neq)))
        self.b1, self.b2 = m.eq_obj1id[C], m.eq_obj2id[C]
        self.a0 = m.eq_data[C, 3:6].copy()
        # residual scale: hinge rows / length of the link they turn
        lat = tw.lattice
        self.rscale = np.ones(m.nv)
        hinge = m.jnt_type[m.dof_jntid] == mujoco.mjtJoint.mjJNT_HINGE
        self.rscale[hinge] = 1.0 / lat.link_length_mm
        self.grip_q = int(m.jnt_qposadr[m.dof_jntid[tw.grip_dof]])
        self.R = 0.0
        self.post = None               # state reached by the step that confirmed the last settled point
        # the cosine law and the moved anchors' lever, put right on every step (twin/exact.py)
        self.exact = Exact(self.tw, C, self.a0) if o.exact_forces else None
        if self.exact is not None and not self.exact.active:
            self.exact = None

    def step(self):
        """One MuJoCo step from the current state, with the exact-force corrections (:mod:`~panto_mj.twin.exact`)."""
        ex = self.exact
        if ex is not None:
            ex.apply(self.d)
        _step(self.m, self.d)
        if ex is not None:
            ex.read_forces(self.d)

    # ------------------------------------------------------------------ pieces
    def gaps(self) -> np.ndarray:
        """Physical gap of each connect, mm: first body's anchor point minus the second body's original anchor."""
        d = self.d
        if not len(self.C):
            return np.zeros((0, 3))
        R2 = d.xmat[self.b2].reshape(-1, 3, 3)
        x1 = d.xpos[self.b1] + np.einsum("nij,nj->ni", d.xmat[self.b1].reshape(-1, 3, 3),
                                         self.m.eq_data[self.C, 0:3])
        return x1 - d.xpos[self.b2] - np.einsum("nij,nj->ni", R2, self.a0)

    def _correct_anchors(self):
        d, m = self.d, self.m
        n = 3 * len(self.C)
        if not n:
            return
        fast = self._all_eq and d.ne == n      # every equality is a connect, all active: rows 0..n-1 in order
        if fast or (d.nefc >= n and np.all(d.efc_type[:n] == _EQ)):
            ids = self.C if fast else d.efc_id[:n:3]
            # measured: under the discrete integrator a connect settles with
            # efc_pos = −(1 + timeconst/h)²·efc_R·efc_force
            c = (1.0 + m.eq_solref[self.C[0], 0] / m.opt.timestep) ** 2
            w = (c * d.efc_R[:n] * d.efc_force[:n]).reshape(-1, 3)
            if not np.array_equal(ids, self.C):
                ww = np.zeros((len(self.C), 3))
                ww[np.searchsorted(self.C, ids)] = w
                w = ww
            # planar: the z row carries no force; body 2 turns about z only (R2ᵀ·w in its frame)
            xm = d.xmat[self.b2]
            co, si = xm[:, 0], xm[:, 3]
            a = self.a0.copy()
            a[:, 0] += co * w[:, 0] + si * w[:, 1]
            a[:, 1] += -si * w[:, 0] + co * w[:, 1]
            m.eq_data[self.C, 3:6] = a

    def residual(self) -> float:
        """Static force residual of the state before the last step, N (hinge rows / link length).

        Every dof but the grip slide, whose balance is the servo's error (its
        position is checked against the target instead, see ``grip_tol_mm``).
        """
        d = self.d
        r = (d.qfrc_spring + d.qfrc_constraint + d.qfrc_actuator + d.qfrc_applied) * self.rscale
        r[self.tw.grip_dof] = 0.0
        return float(np.abs(r).max()) if len(r) else 0.0

    def reaction(self) -> float:
        """Reaction on the right grip along x, N (tension positive), from the constraint force."""
        return float(-self.d.qfrc_constraint[self.tw.grip_dof])

    def dynamics(self, tau_s: float) -> Dynamics:
        o = self.opt
        return Dynamics(timestep_s=o.timestep_s, tau_s=tau_s, zeta=o.zeta, root_armature=o.root_armature,
                        grip_armature=o.grip_armature, constraint_timeconst_s=o.constraint_timeconst_s,
                        solver_iterations=o.solver_iterations, solver_tolerance=o.solver_tolerance)

    def set_tau(self, tau_s: float, setconst: bool = True):
        """Retune every dof to the time scale τ (s): armature k·τ², damping 2ζk·τ."""
        apply_dynamics(self.m, self.dynamics(tau_s), self.tw.grip_dof, self.tw.grip_act, self._stiff)
        self._armature = self.m.dof_armature.copy()   # without the geometric armature (see _geometric_armature)
        self.tau = float(tau_s)
        self._pairs = None            # the adaptive driver's secant pairs belong to the old dynamics
        if getattr(self, "exact", None) is not None:
            self.exact.refresh()      # the stiffnesses may have been edited (rupture, identification)
        if setconst:
            # mj_setConst runs kinematics at qpos0 in the data it is given: use a scratch one
            if getattr(self, "_scratch", None) is None:
                self._scratch = mujoco.MjData(self.m)
            mujoco.mj_setConst(self.m, self._scratch)
            self.m.body_invweight0[:] *= self.opt.connect_compliance   # stiffer connects: see the module doc

    def settle(self, u_mm: float, R_guess: float | None = None, max_steps: int | None = None,
               stall: bool = True):
        """Drive the grip to ``u_mm`` (mm) and step until settled.

        The servo target is u + R/kp so the grip sits at u under the reaction R
        (N; ``R_guess`` for the first step, then the latest measured).  Returns
        (steps, residual N, outcome) with outcome 'settled', 'stalled' (no
        progress: see ``SimOptions.stall_steps``), 'max_steps' or 'unstable'.
        """
        o, m, d = self.opt, self.m, self.d
        res, ok_run, n = np.inf, 0, 0
        hist = []
        self.consistent = False
        if R_guess is not None and np.isfinite(R_guess):
            self.R = float(R_guess)
        for n in range(1, (max_steps or o.max_steps) + 1):
            pre = (d.qpos.copy(), d.qvel.copy(), m.eq_data[self.C, 3:6].copy(), d.time)
            d.ctrl[self.tw.grip_act] = u_mm + self.R / self.kp
            self.step()
            res = self.residual()            # of the state this step started from
            if not (np.isfinite(res) and np.isfinite(d.qpos).all()):
                return n, np.inf, "unstable"
            self.R = self.reaction()
            grip_ok = abs(pre[0][self.grip_q] - m.qpos0[self.grip_q] - u_mm) <= o.grip_tol_mm
            tol = o.tol_N + o.tol_rel * abs(self.R)
            ok_run = ok_run + 1 if (res <= tol and grip_ok) else 0
            if n >= o.min_steps and ok_run >= o.settle_steps and not o.keep_last:
                # the state the step started from is settled, and everything MuJoCo
                # computed in the step (positions, forces, tendon lengths) belongs to
                # it: go back to it, no extra forward pass needed.  The state the step
                # reached (one more step closer to equilibrium) is kept in self.post as
                # a better base for extrapolating to the next points
                if o.anchor_correction:
                    self._correct_anchors()
                self.post = (d.qpos.copy(), np.zeros(m.nv), m.eq_data[self.C, 3:6].copy(), self.R, d.time)
                d.qpos[:], d.qvel[:], d.time = pre[0], pre[1], pre[3]
                if len(self.C):
                    m.eq_data[self.C, 3:6] = pre[2]
                self.consistent = True
                return n, res, "settled"
            if n >= o.min_steps and ok_run >= o.settle_steps:
                return n, res, "settled"
            if o.anchor_correction:
                self._correct_anchors()
            hist.append(res)
            if stall and n >= o.stall_steps and res > hist[-o.stall_steps] / o.stall_factor:
                return n, res, "stalled"
        return n, res, "max_steps"

    # ------------------------------------------------------------------ adaptive settling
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
            if finite and res <= tol and grip_ok and n >= o.min_steps:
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

    def save(self):
        """The state a point can be retried from (qpos, qvel, connect anchors, R, time)."""
        d, m = self.d, self.m
        return (d.qpos.copy(), d.qvel.copy(), m.eq_data[self.C, 3:6].copy(), self.R, d.time)

    def restore(self, st):
        d, m = self.d, self.m
        d.qpos[:], d.qvel[:] = st[0], st[1]
        if len(self.C):
            m.eq_data[self.C, 3:6] = st[2]
        self.R, d.time = st[3], st[4]

    def measure(self):
        """Forward the current state; (R N, u mm, X points mm, split energies N·mm, gap mm, residual N)."""
        m, d = self.m, self.d
        if not getattr(self, "consistent", False):
            try:
                if self.exact is not None:
                    self.exact.apply(d)
                mujoco.mj_forward(m, d)
            except Exception as exc:
                raise SimError(f"MuJoCo could not evaluate the state: {exc}") from None
            self.consistent = True
        R = self.reaction()
        X = self.tw.positions(d)
        split = element_energies(self.tw, d)
        if self.exact is not None:
            for c, e in self.exact.cosine_energy(d.qpos).items():
                split[c] = split.get(c, 0.0) + e
        g = self.gaps()
        gap = float(np.max(np.hypot(g[:, 0], g[:, 1]))) if len(g) else 0.0
        u = float(d.qpos[self.grip_q] - m.qpos0[self.grip_q])
        return R, u, X, split, gap, self.residual()


def simulate(source, options: SimOptions = SimOptions(), **overrides) -> SimResult:
    """Quasi-static MuJoCo run of a twin through the load points of ``options``.

    Parameters
    ----------
    source : path, XML string, MjSpec, MjModel or Twin
        A model written by :func:`panto_mj.twin.spec.model_to_spec` (or edited by hand).
    options : SimOptions
        Load grid and settling settings; keyword ``overrides`` replace fields.

    Returns
    -------
    SimResult
        With a per-point log; ``status`` NOT_SETTLED or UNSTABLE says which point failed.
    """
    if overrides:
        options = dataclasses.replace(options, **overrides)
    sim = Simulator(source, options)
    options = sim.opt                  # with the twin's own τ and ζ when options.twin_dynamics
    lat = sim.tw.lattice
    lams = options.grid()
    n = len(lams)
    R = np.full(n, np.nan)
    U = np.full(n, np.nan)
    E = {k: np.full(n, np.nan) for k in "abs"}
    X = np.full((n, lat.n_nodes, 2), np.nan)
    G = np.full(n, np.nan)
    log, status, message = [], SimStatus.SETTLED, f"all {n} points settled"
    hist = [(0.0, sim.save())]      # settled states: (λ, state)
    tangent = None                  # dq/dλ at rest, from the first point's linear guess
    bar = _Progress(n) if options.progress else None
    total = 0
    t0 = time.perf_counter()
    adaptive = options.driver == "adaptive"
    checks = []                     # stability checks: (λ, lowest tangent eigenvalue N/mm, point index)
    for k, lam in enumerate(lams):
        steps_k, outcome, rel = 0, None, None
        while True:
            R_guess = None
            if options.predictor != "none" and len(hist) >= 2:
                R_guess = sim.extrapolate(hist, lam, 2 if options.predictor == "quadratic" else 1,
                                          tangent if options.predictor == "quadratic" else None)
            elif options.predictor != "none" and k == 0 and not np.any(hist[0][1][0]):
                # first point from the reference pose: the linear response of the twin's model
                # (quadratic predictor) or an affine stretch along the travel as the guess
                sim.restore(hist[0][1])
                tangent = sim.first_guess(lam, linear=options.predictor == "quadratic")
            else:
                sim.restore(hist[-1][1])
            if adaptive:
                rel = sim.relax(lam * sim.u_max, R_guess, options.max_steps)
                steps_k, res, outcome = rel.steps, rel.residual_N, rel.outcome
                break
            at_max = sim.tau * 10 > options.tau_max_s * (1 + 1e-9)
            steps, res, outcome = sim.settle(lam * sim.u_max, R_guess, max(1, options.max_steps - steps_k),
                                             stall=not at_max)
            steps_k += steps
            if outcome in ("settled", "max_steps") or steps_k >= options.max_steps:
                break
            if at_max:   # unstable even with the heaviest damping allowed
                break
            sim.set_tau(sim.tau * 10)      # stalled or unstable: heavier damping, same point again
        total += steps_k
        tau_used = sim.tau
        if outcome == "settled" and steps_k <= options.relax_steps and sim.tau > options.tau_s * (1 + 1e-9):
            sim.set_tau(max(options.tau_s, sim.tau / 10))   # easy point: try lighter damping next
        extra = {} if rel is None else dict(outcome=rel.outcome, first_residual_N=rel.first_residual_N,
                                             restarts=rel.restarts, mixed=rel.mixed, tau_start_s=rel.tau_start_s)
        if outcome == "unstable":
            status, message = SimStatus.UNSTABLE, (
                f"point {k + 1} (λ = {lam:g}): the state became non-finite after {steps_k} steps "
                f"even with tau_s = {sim.tau:g} s; use more points or a larger tau_max_s")
            log.append(PointLog(float(lam), np.nan, steps_k, float(res), np.nan, False, **extra))
            break
        settled = outcome == "settled"
        if adaptive and settled and _check_stability(sim, options):
            # λ_min varies smoothly along the path: between checks (at least every 4th point) its linear
            # extrapolation from the last two is used while it stays above half the last value
            pred = None
            if len(checks) >= 2 and k - checks[-1][2] < 4:
                (l1, e1, _), (l2, e2, _) = checks[-2], checks[-1]
                pred = e2 + (lam - l2) * (e2 - e1) / (l2 - l1) if l2 != l1 else e2
                if not (np.isfinite(pred) and pred > 0.5 * e2 > 0):
                    pred = None
            lam_min = pred if pred is not None else _lowest_eigenvalue(sim, lam, negative_only=True)
            if pred is None and lam_min is not None and np.isfinite(lam_min):
                checks.append((float(lam), float(lam_min), k))
            # near a bifurcation the position error is ≈ residual / λ_min: settle this point to a
            # tolerance that keeps it below 1e-5·|u_max| (the settled state is the start: a few steps)
            need = 1e-5 * abs(sim.u_max) * lam_min / 3 if lam_min is not None and lam_min > 0 else np.inf
            if need < options.tol_N + options.tol_rel * abs(sim.R):
                rel2 = sim.relax(lam * sim.u_max, sim.R, options.max_steps, tol_N=max(need, 1e-12))
                steps_k += rel2.steps
                res = rel2.residual_N if rel2.outcome == "settled" else res
                extra["mixed"] = extra.get("mixed", 0) + rel2.mixed
                if rel2.outcome != "settled":       # could not tighten: keep the state as good as it got
                    sim.consistent = False
            if lam_min is not None and lam_min < 0:
                # the mixing is a root finder: it also converges on a saddle, which damped dynamics would
                # leave (a snap); the twin stops there rather than follow an unstable branch
                status, message = SimStatus.UNSTABLE, (
                    f"point {k + 1} (λ = {lam:g}, u = {lam * sim.u_max:.4g} mm): the state MuJoCo settled "
                    f"(residual {res:.3g} N) is unstable — the tangent stiffness of the sheet has a negative "
                    f"eigenvalue ({lam_min:.3g} N/mm): past a bifurcation or limit point the "
                    f"displacement-controlled path snaps. The {k} points before it are kept. Follow the path "
                    f"with the arc-length solver (`panto-mj reference --method riks`), add or enlarge an imperfection "
                    f"(`generate --misalignment`) or stop the travel before λ = {lam:g}")
                log.append(PointLog(float(lam), np.nan, steps_k, float(res), np.nan, False, **extra))
                break
        Rk, u, Xk, split, gap, _ = sim.measure()
        R[k], U[k], X[k], G[k] = Rk, u, Xk, gap
        for c in "abs":
            E[c][k] = split.get(c, 0.0)
        log.append(PointLog(float(lam), u, steps_k, float(res), gap, settled, tau_used, **extra))
        if not settled and status is SimStatus.SETTLED:
            status = SimStatus.NOT_SETTLED
            if adaptive:
                message = _not_settled_message(sim, k, lam, steps_k, outcome, res, options)
            else:
                message = (f"point {k + 1} (λ = {lam:g}) did not settle in {steps_k} steps ({outcome}: "
                           f"residual {res:.3g} N > tol {options.tol_N:g} N); raise max_steps or tol_N")
        post = getattr(sim, "post", None) if settled and options.predictor == "quadratic" else None
        hist.append((float(lam), post if post is not None else sim.save()))
        sim.post = None
        if bar:
            bar.update(k + 1, f"lambda={lam:.3f} R={Rk:.5g} N steps={steps_k}")
    wall = time.perf_counter() - t0
    if bar:
        bar.close()
    return SimResult(lams, U, R, E["a"], E["b"], E["s"], X, G, log, status, message, total, wall,
                     sim.tw, options)


def _not_settled_message(sim, k, lam, steps, outcome, res, options) -> str:
    """Why point k did not settle and what would help; says whether the sheet is past a stability limit
    (the lowest eigenvalue of the tangent of the twin's model at the twin's state, from its metadata)."""
    head = (f"point {k + 1} (λ = {lam:g}, u = {lam * sim.u_max:.4g} mm) did not settle: {outcome} after "
            f"{steps} steps, residual {res:.3g} N > tol {options.tol_N:g} N (τ up to {sim.tau:g} s)")
    lam_min = _lowest_eigenvalue(sim, lam)
    if lam_min is not None and lam_min < 0:
        return (head + f"; the tangent stiffness of the sheet has a negative eigenvalue ({lam_min:.3g} N/mm) "
                f"there: the displacement-controlled path is unstable (a snap or a bifurcation), no "
                f"quasi-static state to settle into. Every settled point before it is kept; follow the path "
                f"with the arc-length solver (`panto-mj reference --method riks`), add or enlarge an imperfection "
                f"(e.g. `generate --misalignment`) or stop the travel before it")
    tail = "" if lam_min is None else f" (the sheet is stable there: lowest tangent eigenvalue {lam_min:.3g} N/mm)"
    return (head + tail + "; use more points (smaller increments), a looser --tol, or a larger --max-steps")


def _check_stability(sim, options) -> bool:
    """Whether to check a settled point's stability: ``options.stability`` 'always', 'never', or 'auto' —
    in a compression test or whenever the machine pushes (R < 0, tension positive), where sheets buckle."""
    if options.stability == "auto":
        if getattr(sim, "_compression", None) is None:
            sim._compression = twin_test(sim.tw).kind == "compression"
        return sim.R < 0 or sim._compression
    return options.stability == "always"


def _tangent(sim, lam):
    """Tangent stiffness (N/mm, sparse) of the twin's model (its metadata) at the twin's current state, or None."""
    from ..model.assembly import Stiffness, build_model
    model = getattr(sim, "_diag_model", None)
    try:
        if model is None:
            meta = sim.tw.meta
            st = meta.get("stiffness") or {}
            model = sim._diag_model = build_model(
                sim.tw.lattice, Stiffness(st["a_N_per_mm"], st["b_Nmm"], st["s_Nmm"]), u_max=sim.u_max,
                bending=meta.get("bending") or "cosine", test=twin_test(sim.tw))
        return model.evaluate(model.displacements(sim.tw.positions(sim.d)), float(lam)).K
    except (KeyError, TypeError, ValueError, ArithmeticError, IndexError):
        return None


def _lowest_eigenvalue(sim, lam, negative_only=False):
    """Lowest eigenvalue (N/mm) of the tangent of the twin's model at the twin's current state, or None.

    ``negative_only``: on large tangents first count the negative pivots of a symmetric
    (diagonal-pivot) SuperLU factorisation (Sylvester's inertia) and, when there are none, estimate
    λ_min by eight inverse iterations on it (a Rayleigh quotient: an upper bound)."""
    import scipy.sparse.linalg as spla
    K = _tangent(sim, lam)
    if K is None:
        return None
    try:
        if K.shape[0] <= 400:
            A = K.toarray()
            return float(np.linalg.eigvalsh(A)[0])
        if negative_only:
            lu = spla.splu(K.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                           options={"SymmetricMode": True})
            if not np.any(lu.U.diagonal() < 0):
                # positive definite: λ_min by a few inverse iterations on that factorisation
                v = np.random.default_rng(0).normal(size=K.shape[0])
                for _ in range(8):
                    v = lu.solve(v)
                    v /= np.linalg.norm(v)
                return float(v @ (K @ v))
        # the eigenvalues nearest zero (shift-invert): one that crossed zero at a bifurcation is among them
        return float(np.min(spla.eigsh(K.tocsc(), k=min(4, K.shape[0] - 2), sigma=0.0, which="LM",
                                       return_eigenvectors=False)))
    except (RuntimeError, ValueError, ArithmeticError, np.linalg.LinAlgError, spla.ArpackError):
        return None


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


class _Progress:
    """A one-line text progress bar on stderr."""

    def __init__(self, n, width=30):
        self.n, self.width, self.t0 = n, width, time.perf_counter()

    def update(self, k, note=""):
        f = k / self.n
        bar = "#" * int(round(f * self.width))
        el = time.perf_counter() - self.t0
        eta = el / f - el if f > 0 else 0.0
        sys.stderr.write(f"\r[{bar:<{self.width}}] {k}/{self.n} {note}  {el:.1f}s (eta {eta:.0f}s)   ")
        sys.stderr.flush()

    def close(self):
        sys.stderr.write("\n")
        sys.stderr.flush()
