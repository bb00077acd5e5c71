"""Dynamic runs of the MuJoCo twin: the sheet with its mass, the grip following a prescribed u(t) (issue 20).

The twin must carry mass (:func:`panto_mj.twin.inertia.dynamic_spec`, ``panto-mj generate
--line-density``).  Units: mm, N, s, t; energies N·mm.

**Grip motion, kinematically.**  The servo of the quasi-static twin is switched
off; the grip slide ``grip_x`` has an armature A_g = ``grip_mass_ratio`` × the
sheet's mass (the machine's crosshead, written by the generator), and before every step its position and
velocity are set to u(t), u̇(t) of the :class:`~panto_mj.model.motion.Motion`
spline and the drive force F = A_g·ü(t) + R_prev is applied on it, so during
the step the grip accelerates with ü(t) up to (R_prev − R)/A_g (≤ 1e-6 of
the sheet's inertial force per N of reaction change).  The sheet's bodies
hanging from the grip feel the prescribed position, velocity and acceleration,
their consistent-mass coupling included.  The reaction is the machine's
equation solved for the force the grip applies to the sheet along its travel,
R = F − A_g·a_g, with a_g = (v_g' − v_g)/h the grip's acceleration in the step:
it equals the sheet's row of the equations on the grip dof — inertia (the
consistent-mass coupling), damping and spring forces of everything the grip
holds — whatever the integrator.

**Mass-proportional damping α** is the generalised force −α·M(q)·q̇ with M
MuJoCo's own mass matrix at the step's configuration (``mj_step1`` computes
it, then ``qfrc_applied`` is set, then ``mj_step2``; the grip's armature row
excluded), i.e. α times the consistent mass acting on the point velocities in
the ground frame: exact, explicit in the velocity (stable for α·h < 2).
Kelvin–Voigt β is joint and tendon damping (in the file).

**Integrator and time step.**  MuJoCo's ``implicitfast`` (semi-implicit Euler,
implicit in all damping) by default: explicit in the spring forces, so the
step is bounded by the highest frequency, h < 2/ω_max, but it has no numerical
damping (the ``discrete`` integrator is implicit in stiffness: stable at any step
but it damps a mode of frequency ω by about ωh/2 per radian, far too much for
dynamics).  ω_max is estimated from the twin's spectrum (:func:`omega_max`:
Lanczos on M⁻¹K of the compiled twin, grip held, connects released — an upper
bound); the step is h = ``courant``·2/ω_max, then each interval of the motion
table is cut into equal steps no longer than that, so results fall on the
table's times.  ``accuracy_omega`` (rad/s) tightens it for accuracy: the phase
error of semi-implicit Euler is ≈ (ωh)²/24 per radian of a mode ω.

**Energies** (N·mm): kinetic ½q̇ᵀMq̇ (the grip's armature excluded), stored
``mj_energyPos`` (the springs), dissipated ∫(Σ c·ẋ² of the joint and tendon
dampers + α·q̇ᵀMq̇) dt and the grip's work ∫R·u̇ dt, both by the trapezoidal
rule over the steps; ``balance`` = work − Δkinetic − Δstored − dissipated (changes since
the start, which may move: a harmonic motion starts with the grip's speed).

**Initial state** as in the reference (:func:`panto_mj.solve.dynamics.solve_dynamic`):
at rest relative to the grip's quasi-static motion — the linear quasi-static
response's velocity field for u̇(t₀) (the grip must start at u(t₀) = 0).
"""
from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass

import mujoco
import numpy as np

from ..model.motion import Motion
from .dynamic_result import DynTwinResult, DynTwinStatus
from .dynamic_spectrum import (INTEGRATOR_NAMES, STABILITY, choose_timestep, fixed_tendon_jacobian, omega_max,
                               sheet_mass, twin_modes)
from .read import Twin, qpos_from_positions, read_twin

__all__ = ["DynTwinOptions", "DynTwinStatus", "DynTwinResult", "DynTwinError", "simulate_dynamic",
           "omega_max", "choose_timestep", "DynamicTwin", "twin_modes"]

_BADQACC = int(mujoco.mjtWarning.mjWARN_BADQACC)


DRIVER_INTEGRATORS = ("implicitfast", "euler", "implicit")


def _integrator_message(name):
    return (f"integrator {name!r}: the dynamic driver needs MuJoCo's split step (mj_step1/mj_step2, to apply "
            f"α·M·q̇ at the step's configuration), which runs RK4 as Euler, and 'discrete' damps every mode "
            f"by about ωh/2 per radian; use one of {', '.join(DRIVER_INTEGRATORS)}")


class DynTwinError(ValueError):
    """A dynamic twin run cannot start (no mass, bad motion, bad option); the message says what to do."""


@dataclass(frozen=True)
class DynTwinOptions:
    """Settings of a dynamic MuJoCo run.

    Parameters
    ----------
    integrator : str, optional
        MuJoCo integrator ('implicitfast', 'euler', 'implicit': semi-implicit Euler); default the file's.
    timestep_s : float, optional
        Largest step, s; default from the spectrum (``courant``·s/ω_max, s the integrator's stability limit).
    courant : float
        Fraction of the stability limit (0 < c < 1).  0.4: R(t) of the specimen and 20×3 within 1e-3
        of max |R| of the Newmark reference on ramp-and-hold and harmonic motions (0.9: about 4e-3).
    accuracy_omega : float, optional
        Highest angular frequency (rad/s) to follow accurately: also h ≤ 0.1/accuracy_omega.
    grip_mass_ratio : float
        Armature of the grip slide over the sheet's mass (the crosshead; ≫ 1).
    constraint_timeconst_steps : float
        ``solref`` time constant of the connects and joint equalities, in steps (≥ 2, MuJoCo's safe minimum).
    constraint_compliance : float
        Factor (0 < f ≤ 1) on MuJoCo's inverse-weight estimates that set the constraints' regulariser.
    solver_tolerance : float
        ``opt.tolerance`` of MuJoCo's constraint solver (Newton).
    alpha : float, optional
        Mass-proportional damping α, 1/s; default the file's.
    """

    integrator: str | None = None
    timestep_s: float | None = None
    courant: float = 0.4
    accuracy_omega: float | None = None
    grip_mass_ratio: float = 1e6
    constraint_timeconst_steps: float = 2.0
    constraint_compliance: float = 1e-6
    solver_tolerance: float = 1e-12
    solver: str = "newton"
    alpha: float | None = None

    def __post_init__(self):
        if self.integrator is not None and self.integrator not in DRIVER_INTEGRATORS:
            raise DynTwinError(_integrator_message(self.integrator))
        if self.timestep_s is not None and not (np.isfinite(self.timestep_s) and self.timestep_s > 0):
            raise DynTwinError(f"timestep_s = {self.timestep_s!r}: must be a finite number > 0 (s)")
        if not 0 < self.courant < 1:
            raise DynTwinError(f"courant = {self.courant!r}: the fraction of the stability limit must be in (0, 1)")
        if self.accuracy_omega is not None and not self.accuracy_omega > 0:
            raise DynTwinError(f"accuracy_omega = {self.accuracy_omega!r}: must be > 0 (rad/s)")
        if not self.grip_mass_ratio >= 1e3:
            raise DynTwinError(f"grip_mass_ratio = {self.grip_mass_ratio!r}: must be ≥ 1e3 (the crosshead "
                               f"must be much heavier than the sheet)")
        if not self.constraint_timeconst_steps > 0:
            raise DynTwinError(f"constraint_timeconst_steps = {self.constraint_timeconst_steps!r}: must be > 0")
        if not 0 < self.constraint_compliance <= 1:
            raise DynTwinError(f"constraint_compliance = {self.constraint_compliance!r}: must be in (0, 1]")
        if self.alpha is not None and not (np.isfinite(self.alpha) and self.alpha >= 0):
            raise DynTwinError(f"alpha = {self.alpha!r}: must be a finite number ≥ 0 (1/s)")


class DynamicTwin:
    """A dynamic twin prepared for stepping (servo off, grip armature, options set).

    Parameters
    ----------
    source : path, XML, MjSpec, MjModel or Twin
        A twin with mass (``meta['mass']``).
    options : DynTwinOptions
    """

    def __init__(self, source, options: DynTwinOptions = DynTwinOptions()):
        tw = source if isinstance(source, Twin) else read_twin(source)
        meta = tw.meta
        if "mass" not in meta:
            raise DynTwinError("this twin has no mass: generate it with `panto-mj generate ... --line-density MU "
                               "--pivot-mass MP` (or panto_mj.twin.inertia.dynamic_spec)")
        self.opt = o = options
        m = self.m = copy.deepcopy(tw.m)
        self.tw = Twin(m, meta, tw.lattice, tw.point_body, tw.point_site, tw.copies, tw.grip_dof, tw.grip_act,
                       tw.elements, tw.connects, tw.path)
        dyn = meta.get("dynamic") or {}
        self.integrator = o.integrator or dyn.get("integrator") or INTEGRATOR_NAMES[int(m.opt.integrator)]
        if self.integrator not in DRIVER_INTEGRATORS:
            raise DynTwinError(_integrator_message(self.integrator) + " (the file's; override with "
                               "DynTwinOptions(integrator=...))")
        m.opt.integrator = {v: k for k, v in INTEGRATOR_NAMES.items()}[self.integrator]
        self.alpha = float(o.alpha if o.alpha is not None else (meta.get("damping_params") or {}).get("alpha_per_s", 0.0))
        g = self.g = tw.grip_dof
        self.gq = int(m.jnt_qposadr[m.dof_jntid[g]])
        a = tw.grip_act
        m.actuator_gainprm[a, :] = 0.0           # servo off: the grip is driven by the applied force
        m.actuator_biasprm[a, :] = 0.0
        self.m_sheet = sheet_mass(m)
        self.A_g = o.grip_mass_ratio * self.m_sheet
        setconst = not math.isclose(float(m.dof_armature[g]), self.A_g, rel_tol=1e-6)
        if setconst:
            m.dof_armature[g] = self.A_g
        else:                                    # the generator's crosshead: keep it (no mj_setConst)
            self.A_g = float(m.dof_armature[g])
        self.h_max, self.w_max = (o.timestep_s, None) if o.timestep_s is not None else \
            ((float(dyn["timestep_s"]), None) if dyn.get("timestep_s") else
             choose_timestep(m, self.integrator, o.courant, g, o.accuracy_omega))
        if o.timestep_s is None and o.accuracy_omega is not None:
            self.h_max = min(self.h_max, 0.1 / o.accuracy_omega)
        m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT) | int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)
        if o.constraint_timeconst_steps < 2:
            m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_REFSAFE)
        m.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_ENERGY)
        m.opt.tolerance = o.solver_tolerance
        m.opt.solver = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "cg": mujoco.mjtSolver.mjSOL_CG,
                        "pgs": mujoco.mjtSolver.mjSOL_PGS}[o.solver]
        m.opt.iterations = max(int(m.opt.iterations), 100)
        self._set_h(self.h_max)
        self.d = mujoco.MjData(m)
        if setconst:                             # the armature changed the constants
            mujoco.mj_setConst(m, self.d)
        # constraint regulariser R ∝ MuJoCo's inverse-weight estimates: scaled down so the connects and
        # midpoint equalities are hard to within that factor (R/A leaks a fraction of the unconstrained
        # acceleration into the constraint, which its reference damping then dissipates)
        m.body_invweight0[:] *= o.constraint_compliance
        m.dof_invweight0[:] *= o.constraint_compliance
        jeq = np.flatnonzero(m.eq_type == mujoco.mjtEq.mjEQ_JOINT)
        self.mid_q = m.jnt_qposadr[m.eq_obj1id[jeq]]
        self.mid_v = m.jnt_dofadr[m.eq_obj1id[jeq]]
        self.str_q = m.jnt_qposadr[m.eq_obj2id[jeq]]
        self.str_v = m.jnt_dofadr[m.eq_obj2id[jeq]]
        self.mid_c = m.eq_data[jeq, 1].copy()
        self.tdamp = m.tendon_damping.copy()
        self.Jt = fixed_tendon_jacobian(m) if np.any(self.tdamp) else None
        self.jdamp = m.dof_damping.copy()
        self.jdamp[g] = 0.0

    def _set_h(self, h):
        m = self.m
        m.opt.timestep = float(h)
        if m.neq:
            m.eq_solref[:] = [self.opt.constraint_timeconst_steps * float(h), 1.0]
            m.eq_solimp[:, :2] = 0.9999

    def pose(self, X, V=None):
        """Set qpos (and qvel) from point positions X (n_points, 2) mm and velocities V mm/s; midpoints follow."""
        d = self.d
        q = qpos_from_positions(self.tw, X)
        q[self.mid_q] = self.mid_c * q[self.str_q]
        d.qpos[:] = q
        d.qvel[:] = 0.0
        if V is not None:
            eps = 1e-6 / max(float(np.max(np.abs(V))), 1e-300)
            qp = qpos_from_positions(self.tw, X + eps * V)
            qm = qpos_from_positions(self.tw, X - eps * V)
            v = (qp - qm) / (2 * eps)            # all joints are hinges and slides: nq = nv
            v[self.mid_v] = self.mid_c * v[self.str_v]
            d.qvel[:] = v

    def alpha_force(self, Mv, v):
        """−α·M(q)·q̇ (N, N·mm) from ``Mv`` = M·v (``mj_mulM``), the grip's crosshead armature taken out."""
        f = -self.alpha * Mv
        f[self.g] += self.alpha * self.A_g * float(v[self.g])
        return f

    def kinetic_sheet(self, Mv, v):
        """½vᵀMv of the sheet (the crosshead's armature taken out), N·mm; ``Mv`` = M·v."""
        return 0.5 * float(v @ Mv) - 0.5 * self.A_g * float(v[self.g]) ** 2

    def dissipation_power(self, T, v):
        """Σ c·ẋ² of the joint and tendon dampers + α·vᵀMv (2α times the kinetic energy ``T``), N·mm/s."""
        p = float(np.sum(self.jdamp * v * v))
        if self.Jt is not None:
            tv = self.Jt @ v
            p += float(np.sum(self.tdamp * tv * tv))
        return p + 2.0 * self.alpha * T


def _initial_velocity_field(tw: Twin, ud0: float):
    """Point velocities (mm/s) of the linear quasi-static response to a grip speed ``ud0`` (mm/s), or None."""
    from .quasistatic import _linear_guess
    X1 = _linear_guess(tw, 1.0)
    if X1 is None:
        return None
    return (X1 - tw.lattice.X0) * ud0


def simulate_dynamic(source, motion: Motion, options: DynTwinOptions = DynTwinOptions(), initial=None,
                     **overrides) -> DynTwinResult:
    """Dynamic MuJoCo run of a twin with mass under the grip motion ``motion`` (module docstring).

    ``initial``: optional (X, V), point positions (n_points, 2) mm and velocities mm/s of the start
    (e.g. a free vibration from a deflected state) instead of the quasi-static start from rest.

    Returns a :class:`DynTwinResult` at ``motion.t_s``; status UNSTABLE (rows up to the failure kept as NaN
    after it) when the state becomes non-finite.
    """
    import dataclasses
    if overrides:
        options = dataclasses.replace(options, **overrides)
    if not isinstance(motion, Motion):
        raise DynTwinError(f"motion = {motion!r}: expected a panto_mj.model.motion.Motion (table of t_s, u_mm)")
    tt = motion.t_s
    if abs(float(motion.u(tt[0]))) > 1e-12:
        raise DynTwinError(f"the motion starts at u = {float(motion.u(tt[0])):g} mm: the twin starts from its "
                           f"reference state, so the table must start at u_mm = 0")
    sim = DynamicTwin(source, options)
    m, d, tw, g, gq = sim.m, sim.d, sim.tw, sim.g, sim.gq
    lat = tw.lattice
    n = len(tt)
    out = {k: np.full(n, np.nan) for k in ("R", "U", "W", "T", "V", "D")}
    xy = np.full((n, lat.n_main, 2), np.nan)
    Xall = np.full((n, lat.n_nodes, 2), np.nan)
    if initial is not None:
        X_0, V_0 = (np.asarray(a, float) if a is not None else None for a in initial)
        if X_0.shape != lat.X0.shape or (V_0 is not None and V_0.shape != lat.X0.shape):
            raise DynTwinError(f"initial state: positions and velocities must have shape {lat.X0.shape} (mm, mm/s)")
        sim.pose(X_0, V_0)
    else:
        ud0 = float(motion.v(tt[0]))
        sim.pose(lat.X0, _initial_velocity_field(tw, ud0) if ud0 != 0 else None)
    # semi-implicit Euler (euler, implicitfast, implicit) is the leapfrog scheme with velocities at
    # half steps: v_{n+1/2} = v_{n-1/2} + h·a(q_n), q_{n+1} = q_n + h·v_{n+1/2}; the grip's velocity is
    # set at t_n − h/2 so that its position lands on u(t_{n+1}) to O(h³) (second order)
    stagger = 0.5                # every driver integrator is semi-implicit Euler (leapfrog)
    q0g = float(m.qpos0[gq])
    Mv = np.zeros(m.nv)
    alpha = sim.alpha
    R_prev = 0.0
    W = D = 0.0
    last = None                  # (R·v, dissipation power) of the previous step start
    steps = 0
    status, message = DynTwinStatus.COMPLETED, f"{n} rows"
    t_wall = time.perf_counter()

    # every step's time, and the grip's u, u̇, ü (and the staggered velocity) there, in one spline call each
    nsubs = np.ones(n, int)
    for k in range(n - 1):
        nsubs[k] = max(1, int(math.ceil(float(tt[k + 1] - tt[k]) / sim.h_max * (1 - 1e-12))))
    hks = np.zeros(n)
    hks[:-1] = np.diff(tt) / nsubs[:-1]
    ts_all = np.concatenate([tt[k] + hks[k] * np.arange(nsubs[k]) for k in range(n)])
    h_all = np.repeat(hks, nsubs)
    U_all, Ud_all, Udd_all = motion.u(ts_all), motion.v(ts_all), motion.acc(ts_all)
    Us_all = motion.v(ts_all - stagger * h_all) if stagger else Ud_all
    damped = bool(np.any(sim.jdamp) or np.any(sim.tdamp) or alpha)

    v_old = None                 # the previous step's starting velocities (leapfrog: v_{n-3/2})
    Mb = np.zeros(m.nv)

    def start(i):
        """Grip state at step i, position/velocity stages, α force; returns (u, u̇, F, the grip velocity set)."""
        u, v, a, vs = float(U_all[i]), float(Ud_all[i]), float(Udd_all[i]), float(Us_all[i])
        d.qpos[gq] = q0g + u
        d.qvel[g] = vs
        mujoco.mj_step1(m, d)
        F = sim.A_g * a + R_prev
        if alpha:
            # α·M·q̇ at the step's time: the leapfrog's v_{n-1/2} extrapolated by half a step (second order)
            ve = d.qvel if (v_old is None or not stagger) else d.qvel + 0.5 * (d.qvel - v_old)
            mujoco.mj_mulM(m, d, Mv, ve)
            d.qfrc_applied[:] = sim.alpha_force(Mv, ve)
        else:
            d.qfrc_applied[:] = 0.0
        d.qfrc_applied[g] += F
        return u, v, F, vs

    def record(k, u):
        out["U"][k] = u
        out["V"][k] = float(d.energy[0])
        X = tw.positions(d)
        Xall[k] = X
        xy[k] = X[:lat.n_main]

    i = 0
    for k in range(n):
        t = float(tt[k])
        final = k == n - 1
        nsub, hk = int(nsubs[k]), float(hks[k])
        if not final and abs(m.opt.timestep - hk) > 1e-15 * hk:
            sim._set_h(hk)
        for s in range(nsub):
            ts = float(ts_all[i])
            u, v, F, vs = start(i)
            i += 1
            v_pre = d.qvel.copy()
            if s == 0:
                mujoco.mj_energyPos(m, d)
                record(k, u)
            if final:             # no step after the last row: the acceleration of a forward pass
                mujoco.mj_forward(m, d)
                R = F - sim.A_g * float(d.qacc[g])
                v_bar = v_pre
            else:
                mujoco.mj_step2(m, d)
                steps += 1
                R = F - sim.A_g * (float(d.qvel[g]) - vs) / hk
                # the velocity at the step's time: mean of the half-step velocities (leapfrog)
                v_bar = 0.5 * (v_pre + d.qvel) if stagger else v_pre
            mujoco.mj_mulM(m, d, Mb, v_bar)            # M(q_n): the step does not refresh it
            T_n = sim.kinetic_sheet(Mb, v_bar)
            Pd = sim.dissipation_power(T_n, v_bar) if damped else 0.0
            v_old = v_pre
            P = (R * v, Pd)   # v = u̇(t): the grip's work rate at the step's time
            if last is not None:
                W += 0.5 * (last[0] + P[0]) * last[2]
                D += 0.5 * (last[1] + P[1]) * last[2]
            last = (*P, hk)
            if s == 0:
                out["R"][k], out["W"][k], out["D"][k], out["T"][k] = R, W, D, T_n
            R_prev = R
            if d.warning[_BADQACC].number or not (np.isfinite(R) and np.isfinite(d.qvel[g])):
                # MuJoCo resets the state on a non-finite or huge acceleration (and warns): stop there
                status = DynTwinStatus.UNSTABLE
                message = (f"the state became non-finite at t = {ts:.6g} s (step {hk:.3g} s, {sim.integrator}); "
                           f"use a smaller courant or timestep_s")
                break
        if status is not DynTwinStatus.COMPLETED:
            break
    wall = time.perf_counter() - t_wall
    return DynTwinResult(np.asarray(tt, float), out["U"], out["R"], out["W"], out["T"], out["V"], out["D"], xy,
                         steps, float(sim.h_max), sim.integrator, wall, status, message, tw, Xall)
