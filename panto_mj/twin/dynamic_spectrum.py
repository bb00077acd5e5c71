"""The spectrum of a dynamic twin: the highest frequency (time step) and the lowest modes (issue 20).

Units: rad/s, Hz, s.  See :mod:`panto_mj.twin.dynamic` for how the step is used.
"""
from __future__ import annotations

import copy
import math

import mujoco
import numpy as np
import scipy.sparse.linalg as spla

from .spectrum import twin_stiffness

__all__ = ["omega_max", "choose_timestep", "twin_modes", "sheet_mass", "fixed_tendon_jacobian", "STABILITY",
           "INTEGRATOR_NAMES"]

STABILITY = {"euler": 2.0, "implicitfast": 2.0, "implicit": 2.0, "rk4": 2.8, "discrete": math.inf}
INTEGRATOR_NAMES = {int(mujoco.mjtIntegrator.mjINT_EULER): "euler", int(mujoco.mjtIntegrator.mjINT_RK4): "rk4",
                    int(mujoco.mjtIntegrator.mjINT_IMPLICIT): "implicit",
                    int(mujoco.mjtIntegrator.mjINT_IMPLICITFAST): "implicitfast",
                    int(mujoco.mjtIntegrator.mjINT_DISCRETE): "discrete"}


def sheet_mass(m) -> float:
    """Σ body masses, t (the sheet: the grip bodies carry only their points' shares)."""
    return float(np.sum(m.body_mass[1:]))


def omega_max(m: mujoco.MjModel, grip_dof: int | None = None) -> float:
    """Upper bound on the highest angular frequency of a twin, rad/s.

    Largest eigenvalue of M⁻¹K (Lanczos; M MuJoCo's mass matrix at qpos0, K
    :func:`~panto_mj.twin.spectrum.twin_stiffness`'s joint, tendon and servo
    stiffness) with the grip dof held and the constraints left out: a
    constraint restricts the motion to a subspace, so the constrained
    maximum is no larger.
    """
    K = twin_stiffness(m)[0].tocsr()
    nv = m.nv
    keep = np.ones(nv, bool)
    if grip_dof is not None:
        keep[grip_dof] = False
    idx = np.flatnonzero(keep)

    def full(x):
        y = np.zeros(nv)
        y[idx] = x
        return y

    if grip_dof is not None:
        m2 = copy.deepcopy(m)
        m2.dof_armature[grip_dof] += 1e12 * max(sheet_mass(m), 1e-30)
        d = mujoco.MjData(m2)
        d.qpos[:] = m2.qpos0
        mujoco.mj_forward(m2, d)
        mm = m2
    else:
        mm = m

    def op(x):
        y = full(x)
        f = K @ y
        out = np.zeros(nv)
        mujoco.mj_solveM(mm, d, out.reshape(1, -1), f.reshape(1, -1))
        return out[idx]

    A = spla.LinearOperator((len(idx), len(idx)), matvec=op, dtype=float)
    lam = spla.eigs(A, k=1, which="LM", tol=1e-4, return_eigenvectors=False, v0=np.ones(len(idx)))
    return float(np.sqrt(abs(lam[0].real)))


def choose_timestep(m: mujoco.MjModel, integrator: str, courant: float = 0.4, grip_dof=None,
                    accuracy_omega: float | None = None) -> tuple[float, float]:
    """(h s, ω_max rad/s): the step from the spectrum (module docstring)."""
    w = omega_max(m, grip_dof)
    lim = STABILITY[integrator]
    h = courant * lim / w if math.isfinite(lim) else 0.1 / w
    if accuracy_omega is not None:
        h = min(h, 0.1 / accuracy_omega)
    return h, w


def fixed_tendon_jacobian(m):
    """(ntendon, nv) sparse: the length rates of the fixed tendons per qvel (constant coefficients)."""
    import scipy.sparse as sp
    rows, cols, vals = [], [], []
    for t in range(m.ntendon):
        a, n = m.tendon_adr[t], m.tendon_num[t]
        for w in range(a, a + n):
            if m.wrap_type[w] != mujoco.mjtWrap.mjWRAP_JOINT:
                raise ValueError(f"tendon {t} is not a fixed tendon; the twin's tendons are fixed")
            rows.append(t)
            cols.append(int(m.jnt_dofadr[m.wrap_objid[w]]))
            vals.append(float(m.wrap_prm[w]))
    return sp.csr_matrix((vals, (rows, cols)), shape=(m.ntendon, m.nv))


def twin_modes(m: mujoco.MjModel, count: int = 10, grip_dof: int | None = None):
    """(frequencies Hz, shapes in qvel space) of the twin's ``count`` lowest modes at its reference pose.

    K φ = ω² M φ on the velocities the constraints allow (null space of the connects' and joint
    equalities' Jacobian, grip held): M MuJoCo's compiled mass matrix (``mj_fullM``), K the joint,
    tendon stiffness (:func:`~panto_mj.twin.spectrum.twin_stiffness`).  Dense: for models up to a
    few thousand dofs.
    """
    import scipy.linalg as sla
    d = mujoco.MjData(m)
    d.qpos[:] = m.qpos0
    mujoco.mj_forward(m, d)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    K, _kd, J = twin_stiffness(m)
    A = J.toarray()
    if grip_dof is not None:
        e = np.zeros((1, m.nv))
        e[0, grip_dof] = 1.0
        A = np.vstack([A, e])
    N = sla.null_space(A) if len(A) else np.eye(m.nv)
    Kr = N.T @ (K @ N)
    Mr = N.T @ M @ N
    w, V = sla.eigh(0.5 * (Kr + Kr.T), 0.5 * (Mr + Mr.T), subset_by_index=[0, count - 1])
    return np.sqrt(np.abs(w)) / (2 * np.pi), (N @ V).T
