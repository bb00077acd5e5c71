"""Options, errors, names and sizes of the MuJoCo twin.

Units of every generated model: length mm, force N, time s, so mass is in
tonnes (1 t = 1000 kg, N = t·mm/s²), energy N·mm, angles rad (the compiler
runs with ``angle="radian"``), axial stiffness N/mm, angular stiffness
N·mm/rad.  Mass and inertia matter only for the (quasi-static) dynamics.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass

import mujoco
import numpy as np


__all__ = ['FORMAT', 'LAYOUTS', 'TEXT_NAME', 'MjcfError', 'VisualOptions', 'Dynamics', 'apply_dynamics', 'dof_stiffness', 'estimate_size', 'check_size']


FORMAT = "panto-mjcf/1"
LAYOUTS = ("fiber", "forest", "star", "layers")
TEXT_NAME = "panto_mj"
_NAME = re.compile(r"^([a-z])(\d+)_(\d+)(r?)$")
_HINGE, _SLIDE = mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE


class MjcfError(ValueError):
    """The MJCF cannot express a model, or a file is not a panto_mj twin; the message says why."""


# --------------------------------------------------------------------------- options
@dataclass(frozen=True)
class VisualOptions:
    """Drawing of the twin (geometry only: contacts are off, masses are tiny).

    Parameters
    ----------
    beam_mm : float
        Side of the square beams, mm; links are capsules of this diameter.
    layer_gap_mm : float
        Distance between the planes of the two fiber families, mm (+45° fibers
        at z = +gap/2, −45° fibers at −gap/2).
    pivot_diameter_mm, pivot_height_mm : float
        Pivot cylinders, mm (paper: 0.9 mm across, 2 mm high).
    density_t_per_mm3 : float
        Density of the geoms, t/mm³ (1e-9 t/mm³ = 1 g/cm³, polyamide).
    """

    beam_mm: float = 1.0
    layer_gap_mm: float = 2.0
    pivot_diameter_mm: float = 0.9
    pivot_height_mm: float = 2.0
    density_t_per_mm3: float = 1.0e-9

    def __post_init__(self):
        for k in ("beam_mm", "layer_gap_mm", "pivot_diameter_mm", "pivot_height_mm", "density_t_per_mm3"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v > 0):
                raise MjcfError(f"visual option {k} = {v!r}: must be a finite number > 0")


@dataclass(frozen=True)
class Dynamics:
    """Heavily damped dynamics of the twin, written into the MJCF and used by the quasi-static driver.

    The ``discrete`` integrator of MuJoCo 4 is implicit in joint, tendon and
    actuator stiffness (effective metric M + hD + h²K), so the model is stable
    at any time step.  Every dof gets armature k·τ² and damping 2ζk·τ from the
    stiffness k it sees (:func:`dof_stiffness`), so all dofs share one time
    scale τ ≪ h and each step is close to a Newton step of the constrained
    energy.

    Parameters
    ----------
    timestep_s : float
        Time step h, s.
    tau_s : float
        Time scale τ of every dof, s.
    zeta : float
        Damping ratio ζ of every dof.
    root_armature : float
        Extra armature root_armature·h²·k on dofs whose stiffness is all in
        tendons (free-root rotations), so the tree-structured part of the
        metric preconditions MuJoCo's iterative metric solve (no warnings).
    grip_armature : float
        Extra armature grip_armature·h²·kp on the grip slide (kp its servo gain).
    constraint_timeconst_s : float
        ``solref`` time constant of the connects, s; small, so that a connect's
        steady-state gap is exactly regulariser × force (see :mod:`panto_mj.twin.quasistatic`).
    solver_iterations : int
        ``opt.iterations`` (also caps the iterative metric solve).
    solver_tolerance : float
        ``opt.tolerance``.
    grip_kp_N_per_mm : float or None
        Position gain of the grip actuator, N/mm (None: 1000 × the largest axial stiffness).
    rule : {'fixed', 'spectrum'}
        'fixed': τ and ζ as given.  'spectrum': the generator replaces them from
        the spectrum of the twin's constrained stiffness
        (:mod:`panto_mj.twin.spectrum`): ζ = √λ_min critically damps the slowest
        mode and τ = h·√λ_min·ρ/(1 − ρ) makes it decay by ``rho`` per step.
    rho : float
        Contraction per step of the slowest linear mode with rule 'spectrum' (0 < ρ < 1).
        0.3 was chosen on bias extension of the specimen, 20×3 and 60×10 and
        checked on eight held-out cases (other tests, lattices, stiffnesses:
        ``benchmarks/spectrum.py``).  With the secant predictor: as many or
        fewer steps than the hand-set τ = 3e-5 s, ζ = 1 in 6 of 8, 2–3 % more
        in 2, and one case (20×3 point load, Eq. 16 stiffnesses) the hand-set
        values do not settle.  With the quadratic predictor (the default):
        2–15 % more steps in 4 of 8, the same in 3, and in that hard case 57
        steps against 154 and an error of 1.7e-5 of max R against 1.3e-4 (over
        the 1e-4 target).  Every spectrum-rule error is ≤ 1.7e-5 of max R.
    """

    timestep_s: float = 1.0
    tau_s: float = 3e-5
    zeta: float = 1.0
    root_armature: float = 0.1
    grip_armature: float = 0.0
    constraint_timeconst_s: float = 1e-6
    solver_iterations: int = 200
    solver_tolerance: float = 1e-10
    grip_kp_N_per_mm: float | None = None
    rule: str = "fixed"
    rho: float = 0.3

    def __post_init__(self):
        if self.rule not in ("fixed", "spectrum"):
            raise MjcfError(f"dynamics rule = {self.rule!r}: use 'fixed' (tau_s, zeta as given) or 'spectrum'")
        if not (np.isfinite(self.rho) and 0 < self.rho < 1):
            raise MjcfError(f"dynamics rho = {self.rho!r}: the contraction per step must be in (0, 1)")
        for k in ("timestep_s", "tau_s", "constraint_timeconst_s", "solver_tolerance"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v > 0):
                raise MjcfError(f"dynamics {k} = {v!r}: must be a finite number > 0")


def _set_options(o, dyn: Dynamics) -> None:
    """Integrator, solver and flags of ``dyn`` on an ``MjModel.opt`` or an ``MjSpec.option`` (same fields)."""
    o.timestep = dyn.timestep_s
    o.integrator = mujoco.mjtIntegrator.mjINT_DISCRETE
    o.solver = mujoco.mjtSolver.mjSOL_NEWTON
    o.iterations = int(dyn.solver_iterations)
    o.tolerance = dyn.solver_tolerance
    o.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT) | int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)


def apply_dynamics(m: mujoco.MjModel, dyn: Dynamics, grip_dof: int | None = None,
                   grip_act: int | None = None, stiffness=None) -> None:
    """Set integrator, solver, per-dof armature and damping and connect softness of a compiled twin.

    Call :func:`mujoco.mj_setConst` afterwards when the model is already in use
    (armature changes the constants).  ``stiffness``: precomputed
    ``dof_stiffness(m, parts=True)``.
    """
    _set_options(m.opt, dyn)
    kd, kj, kt = stiffness if stiffness is not None else dof_stiffness(m, parts=True)
    h2 = dyn.timestep_s ** 2
    # free-root rotations (no joint spring, stiffness all in tendons) get
    # root_armature·h²·k_tendon, so the tree-structured part of the metric
    # preconditions MuJoCo's iterative metric solve (no warnings); root
    # translations are left light (an armature there slows every global mode)
    free = (kj <= 0) & (kt > 0)
    m.dof_armature[:] = kd * dyn.tau_s ** 2 + free * dyn.root_armature * h2 * kt
    if grip_dof is None:
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "grip_x")
        grip_dof = int(m.jnt_dofadr[jid]) if jid >= 0 else None
    if grip_act is None:
        grip_act = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "grip_drive")
    if grip_dof is not None and grip_act is not None and grip_act >= 0:
        m.dof_armature[grip_dof] += dyn.grip_armature * h2 * float(m.actuator_gainprm[grip_act, 0])
    m.dof_damping[:] = 2 * dyn.zeta * kd * dyn.tau_s
    if m.neq:
        m.eq_solref[:] = [dyn.constraint_timeconst_s, 1.0]
        m.eq_solimp[:, :2] = 0.9999


# --------------------------------------------------------------------------- sizes
def estimate_size(nx: int, ny: int, subdivisions: int) -> dict:
    """Counts and memory of a lattice's twin, from nx, ny and subdivisions alone (nothing is built).

    Main nodes: (nx + 1)(2ny + 1)/2; segments ≈ 2 per main node; MuJoCo dofs
    ≈ 2 per link + 3 per main node.  Memory ≈ 32 MiB + 24 kB per dof (the
    data arena reserved by :func:`model_to_spec`, the compiled model, the
    spec and the Python mapping; 60×10: 11k dofs, 0.26 GB measured).
    """
    nx, ny, subdivisions = int(nx), int(ny), int(subdivisions)
    n_main = ((nx + 1) * (2 * ny + 1) + 1) // 2
    n_seg = 2 * n_main
    n_links = n_seg * subdivisions
    nv = 2 * n_links + 3 * n_main
    # bodies of the star layout (exact): world, two grips, one per link, one root per main node off the grips
    bodies = 3 + 2 * nx * ny * subdivisions + n_main - 2 * (ny + 1)
    return {"n_main": n_main, "n_links": n_links, "nv": nv, "bodies": bodies, "bytes": 32 * 2**20 + 24_000 * nv}


MAX_BODIES = 65534      # MuJoCo's compiler: "number of bodies plus flexes must be less than 65534"


def check_size(nx: int, ny: int, subdivisions: int, limit_bytes: int | None = None) -> dict:
    """Raise :class:`MjcfError` if a twin of this lattice would not fit in memory or exceeds MuJoCo's body limit."""
    est = estimate_size(nx, ny, subdivisions)
    if limit_bytes is None:
        try:
            limit_bytes = int(0.5 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_AVPHYS_PAGES"))
        except (ValueError, OSError, AttributeError):  # pragma: no cover - non-POSIX
            limit_bytes = 8 << 30
    if est["bytes"] > limit_bytes:
        raise MjcfError(
            f"a {nx}x{ny} lattice with {subdivisions} links per segment needs about "
            f"{est['bytes'] / 2**30:.1f} GiB ({est['n_links']} links, {est['nv']} MuJoCo dofs); "
            f"only {limit_bytes / 2**30:.1f} GiB is available: use a smaller --nx/--ny or fewer --subdivisions")
    if est["bodies"] >= MAX_BODIES:
        raise MjcfError(
            f"a {nx}x{ny} lattice with {subdivisions} links per segment needs {est['bodies']} MuJoCo bodies; "
            f"MuJoCo compiles fewer than {MAX_BODIES} (bodies plus flexes): use a smaller --nx/--ny or fewer "
            f"--subdivisions (with 4 links per segment and ny = nx/6 the largest is about 204x34)")
    return est



def dof_stiffness(m: mujoco.MjModel, parts: bool = False):
    """Diagonal stiffness each dof sees at the reference pose, N/mm (slides) or N·mm (hinges).

    The sum of its joint stiffness, Σ coef²·k of the fixed tendons over it and
    the gains of joint actuators on it; dofs with none (free roots) get the
    median of their joint type.  With ``parts`` returns ``(total, joint, tendon)``.
    """
    kj = np.zeros(m.nv)
    kj[m.jnt_dofadr] += m.jnt_stiffness
    kt = np.zeros(m.nv)
    w = np.flatnonzero(m.wrap_type == mujoco.mjtWrap.mjWRAP_JOINT)
    if len(w):
        ten = np.searchsorted(m.tendon_adr, w, side="right") - 1
        np.add.at(kt, m.jnt_dofadr[m.wrap_objid[w]], m.tendon_stiffness[ten] * m.wrap_prm[w] ** 2)
    ka = np.zeros(m.nv)
    for a in range(m.nu):
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            ka[m.jnt_dofadr[m.actuator_trnid[a, 0]]] += abs(m.actuator_gainprm[a, 0])
    kd = kj + kt + ka
    jt = m.jnt_type[m.dof_jntid]
    for t in (_HINGE, _SLIDE):
        sel = jt == t
        pos = kd[sel & (kd > 0)]
        kd[sel & (kd <= 0)] = np.median(pos) if len(pos) else 1.0
    return (kd, kj, kt) if parts else kd


def _ang(v):
    """Direction angle of the planar vector v, rad."""
    return math.atan2(v[1], v[0])


def _wrap(a):
    """Angle a wrapped to [−π, π), rad."""
    return (a + math.pi) % (2 * math.pi) - math.pi
