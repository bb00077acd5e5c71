"""Time step, damping and armature of the quasi-static twin chosen from the spectrum of its stiffness.

The settling loop (:mod:`panto_mj.twin.quasistatic`) steps MuJoCo's
``discrete`` integrator, which is implicit in joint, tendon and actuator
stiffness K and in the damping D: one step solves
(M + hD + h²K)·v' = M·v − h·K·x, then x' = x + h·v'.  It is stable for any
step h, so h is not bounded by the stiffest mode as in explicit dynamic
relaxation (h < 2/ω_max); what matters is how fast the *slowest* mode of the
constrained structure decays.  For one mode of stiffness k, mass m and
damping c the step is a 2×2 linear map of (x, h·v); with critical damping
c = 2√(km) both of its eigenvalues are 1/(1 + ωh), ω = √(k/m)
(:func:`implicit_contraction` computes the spectral radius for any damping).
So a step h = (1/ρ − 1)/ω_min shrinks the error of every mode by at least
ρ per step (:func:`relaxation_step`; stiffer, under-damped modes shrink
faster, by ≈ 1/(ωh)).

The twin gives every dof an armature k_d·τ² and a damping 2ζ·k_d·τ from the
stiffness k_d it sees (:func:`panto_mj.twin.options.dof_stiffness`), i.e.
M = τ²·D_k and D = 2ζτ·D_k with D_k = diag(k_d): the modes are those of the
Jacobi-scaled stiffness D_k^-½·K·D_k^-½ on the dofs the connects leave free,
with eigenvalues λ (dimensionless; ω = √λ/τ, modal damping ratio ζ/√λ).
:func:`scaled_spectrum` estimates λ_min by shift-invert Lanczos on the
constrained (KKT) system and bounds λ_max by Gershgorin (constraints only
lower it).  :func:`spectral_dynamics` then sets ζ = √λ_min (the slowest mode
critically damped) and, for the unit step h = 1 s (only τ/h matters),
τ = h·√λ_min·ρ/(1 − ρ): the slowest linear mode decays by ρ per step.
The geometric stiffness of the loaded connects is not in K (MuJoCo's step
linearises the constraints), which is why a settled point still takes 2–3
steps at ρ ≪ 1 (``benchmarks/scaling.py`` prints the chosen values and the
steps they take).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .options import MjcfError, dof_stiffness

__all__ = ["implicit_contraction", "relaxation_step", "scaled_spectrum", "Spectrum", "twin_stiffness",
           "plan_stiffness", "spectral_dynamics", "spectral_tau_zeta"]


def implicit_contraction(omega_h: float, zeta: float) -> float:
    """Spectral radius of one implicit step for a mode with ω·h = ``omega_h`` and damping ratio ζ.

    The map of (x, h·v) by (m + hc + h²k)·v' = m·v − h·k·x, x' = x + h·v',
    written with W = ωh and c = 2ζ√(km): [[1 − W²/a, 1/a], [−W²/a, 1/a]],
    a = 1 + 2ζW + W².  With ζ = 1 it is 1/(1 + W) (a double eigenvalue).
    """
    W, z = float(omega_h), float(zeta)
    if not (W >= 0 and z >= 0):
        raise ValueError(f"omega_h = {omega_h!r}, zeta = {zeta!r}: both must be ≥ 0")
    a = 1.0 + 2.0 * z * W + W * W
    G = np.array([[1.0 - W * W / a, 1.0 / a], [-W * W / a, 1.0 / a]])
    return float(np.max(np.abs(np.linalg.eigvals(G))))


def relaxation_step(omega_min: float, rho: float = 0.01) -> float:
    """Time step h (s) after which the slowest mode (ω_min, rad/s), critically damped, is down by ρ.

    h = (1/ρ − 1)/ω_min: proportional to √(m/k) of that mode.
    """
    if not (omega_min > 0 and 0 < rho < 1):
        raise ValueError(f"omega_min = {omega_min!r} rad/s must be > 0 and rho = {rho!r} in (0, 1)")
    return (1.0 / rho - 1.0) / float(omega_min)


@dataclass(frozen=True)
class Spectrum:
    """Extreme eigenvalues of a Jacobi-scaled constrained stiffness (dimensionless).

    lam_min : smallest eigenvalue (shift-invert Lanczos); lam_max_bound :
    Gershgorin bound on the largest; n_free : dofs minus independent
    constraint rows.
    """

    lam_min: float
    lam_max_bound: float
    n_free: int

    @property
    def condition(self) -> float:
        """Bound on the condition number λ_max/λ_min."""
        return self.lam_max_bound / self.lam_min


def scaled_spectrum(K, d, J=None) -> Spectrum:
    """Extreme eigenvalues of D^-½·K·D^-½ on the null space of J·D^-½ (D = diag(d)).

    Parameters
    ----------
    K : (n, n) symmetric sparse or dense matrix, positive definite on the null space of J
        Stiffness, in the units of the dofs (N/mm, N·mm/rad, mixed).
    d : (n,) positive array
        Diagonal scaling (the stiffness each dof sees), same units as diag(K).
    J : (c, n) sparse or dense matrix, optional
        Constraint Jacobian (rows of zeros are dropped).
    """
    K = sp.csc_matrix(K, dtype=float)
    d = np.asarray(d, float)
    n = K.shape[0]
    if K.shape != (n, n) or d.shape != (n,) or not np.all(d > 0):
        raise ValueError(f"K must be square ({K.shape}) and d ({d.shape}) positive of the same size")
    s = 1.0 / np.sqrt(d)
    Ks = sp.diags(s) @ K @ sp.diags(s)
    A = sp.csr_matrix((0, n))
    if J is not None:
        J = sp.csr_matrix(J, dtype=float)
        J = J[np.flatnonzero(np.abs(J).sum(axis=1).A1 > 0)]
        A = J @ sp.diags(s)
    c = A.shape[0]
    KKT = sp.bmat([[Ks, A.T], [A, None]], format="csc")
    try:
        lu = spla.splu(KKT)
    except RuntimeError as exc:
        raise MjcfError(f"the constrained stiffness is singular ({exc}): a rigid-body mode is left free "
                        f"(is a grip or the servo missing?)") from None

    def inv(y):
        return lu.solve(np.concatenate([y, np.zeros(c)]))[:n]

    op = spla.LinearOperator((n, n), matvec=inv, dtype=float)
    mu = spla.eigsh(op, k=1, which="LA", tol=1e-6, return_eigenvectors=False, v0=np.ones(n))
    lam_min = 1.0 / float(mu[0])
    lam_max = float(np.max(np.abs(Ks).sum(axis=1)))
    return Spectrum(lam_min, lam_max, n - c)


def twin_stiffness(m: mujoco.MjModel):
    """(K, d, J) of a compiled twin at its reference pose.

    K: joint stiffness + Σ k·c·cᵀ of the fixed tendons + the servo gains
    (their linear coefficients; N/mm, N·mm/rad); d: the diagonal
    :func:`~panto_mj.twin.options.dof_stiffness` that sets armature and
    damping; J: the connects' Jacobian rows at qpos0.
    """
    nv = m.nv
    kj = np.zeros(nv)
    kj[m.jnt_dofadr] += m.jnt_stiffness
    rows, cols, vals = [np.arange(nv)], [np.arange(nv)], [kj]
    for t in range(m.ntendon):
        a, k = m.tendon_adr[t], float(m.tendon_stiffness[t])
        w = np.arange(a, a + m.tendon_num[t])
        w = w[m.wrap_type[w] == mujoco.mjtWrap.mjWRAP_JOINT]
        if k == 0 or not len(w):
            continue
        dof, cf = m.jnt_dofadr[m.wrap_objid[w]], m.wrap_prm[w]
        rows.append(np.repeat(dof, len(dof)))
        cols.append(np.tile(dof, len(dof)))
        vals.append(k * np.outer(cf, cf).ravel())
    for a in range(m.nu):
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            dof = m.jnt_dofadr[m.actuator_trnid[a, 0]]
            rows.append([dof]), cols.append([dof]), vals.append([abs(float(m.actuator_gainprm[a, 0]))])
    K = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(nv, nv))
    dat = mujoco.MjData(m)
    dat.qpos[:] = m.qpos0
    mujoco.mj_forward(m, dat)
    ne = int(dat.ne)
    if ne == 0:
        J = sp.csr_matrix((0, nv))
    elif mujoco.mj_isSparse(m):
        nnz = dat.efc_J_rownnz[:ne]
        adr = dat.efc_J_rowadr[:ne]
        idx = np.concatenate([np.arange(a, a + k) for a, k in zip(adr, nnz)]) if nnz.sum() else np.zeros(0, int)
        J = sp.csr_matrix((dat.efc_J[idx], dat.efc_J_colind[idx], np.concatenate([[0], np.cumsum(nnz)])),
                          shape=(ne, nv))
    else:
        J = sp.csr_matrix(dat.efc_J[:ne * nv].reshape(ne, nv))
    return K, dof_stiffness(m), J


def plan_stiffness(plan, kp: float):
    """(K, d, J) of a twin from its plan (:class:`~panto_mj.twin.plan._Plan`), before anything is compiled.

    The same matrices as :func:`twin_stiffness` of the compiled twin, with the
    dofs in the plan's order: K from the joint springs, the fixed tendons and
    the servo gain ``kp`` (N/mm); d the stiffness each dof sees; J the x and y
    rows of every connect at the reference pose (a hinge at Q moves a point X
    by ẑ × (X − Q) per radian, a slide by its world axis).
    """
    from .joint_dynamics import plan_dof_stiffness
    _names, _hinge, kd, kj, _kt = plan_dof_stiffness(plan, kp)
    col, path = [], []                 # per joint: (type, world point or axis); per body: joint indices from the world
    index = {}
    for b in plan.bodies:
        c, s_ = math.cos(b.angle), math.sin(b.angle)
        own = []
        for jn, jt, ax, jp in b.joints:
            index[jn] = len(col)
            own.append(len(col))
            if jt == mujoco.mjtJoint.mjJNT_HINGE:
                col.append((True, np.array([b.pos[0] + c * jp[0] - s_ * jp[1], b.pos[1] + s_ * jp[0] + c * jp[1]])))
            else:
                col.append((False, np.array([c * ax[0] - s_ * ax[1], s_ * ax[0] + c * ax[1]])))
        path.append((path[b.parent] if b.parent >= 0 else []) + own)
    n = len(col)
    rows, cols, vals = [np.arange(n)], [np.arange(n)], [kj]
    for _name, coef, poly, _off in plan.tendons:
        dof = np.array([index[h] for h in coef])
        cf = np.array([float(v) for v in coef.values()])
        rows.append(np.repeat(dof, len(dof)))
        cols.append(np.tile(dof, len(dof)))
        vals.append(float(poly[0]) * np.outer(cf, cf).ravel())
    if "grip_x" in index:
        rows.append([index["grip_x"]]), cols.append([index["grip_x"]]), vals.append([abs(float(kp))])
    K = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    X0 = plan.lat.X0
    jr, jc, jv = [], [], []
    for r, (p, (_ck, ci), (_pk, pi)) in enumerate(plan.connects):
        X = X0[p]
        for body, sign in ((ci, 1.0), (pi, -1.0)):
            for j in path[body]:
                hinge, v = col[j]
                g = np.array([-(X[1] - v[1]), X[0] - v[0]]) if hinge else v
                jr += [2 * r, 2 * r + 1]
                jc += [j, j]
                jv += [sign * g[0], sign * g[1]]
    J = sp.csr_matrix((jv, (jr, jc)), shape=(2 * len(plan.connects), n))
    J.sum_duplicates()
    return K, kd, J


def spectral_tau_zeta(spectrum: Spectrum, rho: float = 0.1, timestep_s: float = 1.0) -> tuple[float, float]:
    """(τ s, ζ): the slowest linear mode critically damped (ζ = √λ_min) and down by ρ per step.

    τ = h·√λ_min·ρ/(1 − ρ) (module docstring), h = ``timestep_s``.
    """
    if not 0 < rho < 1:
        raise ValueError(f"rho = {rho!r}: the contraction per step must be in (0, 1)")
    root = math.sqrt(spectrum.lam_min)
    return timestep_s * root * rho / (1.0 - rho), root


def spectral_dynamics(m: mujoco.MjModel, rho: float = 0.1, timestep_s: float = 1.0):
    """(τ s, ζ, spectrum) of a compiled twin (:func:`spectral_tau_zeta` of :func:`twin_stiffness`)."""
    sp_ = scaled_spectrum(*twin_stiffness(m))
    return (*spectral_tau_zeta(sp_, rho, timestep_s), sp_)
