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
  ``SimOptions.connect_compliance`` (default 1e-4) after every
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
* Model correction (``SimOptions.model_correction``, :meth:`Simulator.correct`):
  where the predictor alone needs more than a few steps a point, the
  predicted state is moved onto the equilibrium of the model the twin
  describes (a factorisation of its tangent kept from point to point) and
  MuJoCo settles it, mostly in its first step (20×3 bias extension at
  α = 30°: 194 → 34 steps); a settled state must have its connects closed.
"""
from __future__ import annotations

import copy
import dataclasses
import sys
import time

import mujoco
import numpy as np

from .anderson import AdaptiveSettling, Relaxation, _gram_solve, _least_squares, _Secants  # noqa: F401
from .damped import DampedSettling
from .exact import Exact
from .options import apply_dynamics, dof_stiffness, Dynamics
from .predict import Predicting, _affine_guess, _linear_guess  # noqa: F401
from .read import qpos_from_positions, read_twin, twin_test, Twin  # noqa: F401
from .stability import _check_stability, _lowest_eigenvalue, _not_settled_message, _tangent  # noqa: F401
from .results import (PointLog, SimError, SimOptions, SimResult, SimStatus,
                      element_energies)

__all__ = ["SimOptions", "SimError", "SimStatus", "PointLog", "SimResult", "simulate", "Simulator",
           "element_energies"]


_EQ = int(mujoco.mjtConstraint.mjCNSTR_EQUALITY)
# the model correction is used after a point the predictor alone settled in more MuJoCo steps than this;
# the second where the stability is checked (compression: the points are settled to a tighter tolerance
# near a bifurcation, and corrections to it cost more).  Measured, CPU time against the reference, min of
# three interleaved runs: 20×3 bias extension at 30° 1.10 (3), 1.10 (5), 2.04 (never); 12×2 compression
# at 60° 2.15 (3), 1.89 (5), 1.87 (never); 6×1 compression at 90° 1.87 (3), 1.39 (5), 1.38 (never)
CORRECTION_WORTH_STEPS = (3, 5)


def _step(m, d):
    try:
        mujoco.mj_step(m, d)
    except Exception as exc:  # MuJoCo reports a full arena as an engine error
        if "out of memory" in str(exc):
            raise SimError(f"MuJoCo ran out of its arena ({m.narena / 2**20:.0f} MiB, <size memory=...>): "
                           f"regenerate the model with `panto-mj generate`, which sizes it for the "
                           f"lattice, or raise the memory attribute by hand") from None
        raise


class Simulator(AdaptiveSettling, DampedSettling, Predicting):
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
    floor = 0.0                     # MuJoCo's residual at the last start moved onto the model's equilibrium, N
    # the correction pays where the predictor alone needs more than 3 MuJoCo steps a point (5 where the
    # stability is checked; CORRECTION_WORTH_STEPS.  A threshold scaled by the cost of a step, 10 on 6×1,
    # made those cells 1.1-1.3× slower): the first point is started without it (from the linear response),
    # each point started without it decides for the next, the third is started without it again
    use_correction = False
    need_prev = np.inf              # the tolerance the last stability check asked for, N
    for k, lam in enumerate(lams):
        steps_k, outcome, rel, corrected = 0, None, None, False
        # near a bifurcation (see below) settle at once to half the tolerance the point before needed
        tol_pt = max(0.5 * need_prev, 1e-12) if need_prev < options.tol_N else None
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
            if adaptive and options.model_correction and options.predictor != "none":
                # onto the equilibrium of the twin's own model, unless the prediction is already closer
                # to equilibrium than the last corrected start was (the extrapolated anchors' floor)
                tol_c = tol_pt if tol_pt is not None else options.tol_N
                if use_correction and k != 2:
                    # a stability check due at this point takes the inertia of a factorisation the correction
                    # makes at a state settled to the default tolerance (twin/stability.py)
                    due = _check_stability(sim, options) and _extrapolated_eigenvalue(checks, k, lam) is None
                    _, corrected = sim.correct(lam, 0.3 * tol_c, floor, options.tol_N if due else 0.0)
            if adaptive:
                rel = sim.relax(lam * sim.u_max, R_guess, options.max_steps, tol_N=tol_pt)
                if corrected:
                    floor = rel.first_residual_N
                elif options.model_correction and options.predictor != "none":
                    worth = CORRECTION_WORTH_STEPS[1 if _check_stability(sim, options) else 0]
                    use_correction = rel.steps > worth or rel.outcome != "settled"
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
                                             restarts=rel.restarts, mixed=rel.mixed, tau_start_s=rel.tau_start_s,
                                             corrected=corrected)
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
            pred = _extrapolated_eigenvalue(checks, k, lam)
            lam_min = pred if pred is not None else _lowest_eigenvalue(sim, lam, negative_only=True)
            if pred is None and lam_min is not None and np.isfinite(lam_min):
                checks.append((float(lam), float(lam_min), k))
            # near a bifurcation the position error is ≈ residual / λ_min: settle this point to a
            # tolerance that keeps it below 1e-5·|u_max| (the settled state is the start: a few steps)
            need = 1e-5 * abs(sim.u_max) * lam_min / 3 if lam_min is not None and lam_min > 0 else np.inf
            need_prev = need
            if need < (tol_pt if tol_pt is not None else options.tol_N + options.tol_rel * abs(sim.R)):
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


def _extrapolated_eigenvalue(checks, k, lam):
    """λ_min (N/mm) at point k (load factor ``lam``) extrapolated linearly from the last two stability checks
    ((λ, λ_min, point) in ``checks``), or None when a check is due: none in the last 4 points, fewer than two
    checks, or the extrapolation below half the last value (λ_min varies smoothly along the path)."""
    if len(checks) >= 2 and k - checks[-1][2] < 4:
        (l1, e1, _), (l2, e2, _) = checks[-2], checks[-1]
        pred = e2 + (lam - l2) * (e2 - e1) / (l2 - l1) if l2 != l1 else e2
        if np.isfinite(pred) and pred > 0.5 * e2 > 0:
            return pred
    return None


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
