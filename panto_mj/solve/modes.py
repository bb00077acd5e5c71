"""Modal analysis: K φ = ω² M φ at rest or at an equilibrium of a quasi-static path (issue 20).

K is the tangent of the seed paper's model (Eq. 6) at the equilibrium (q, u):
its geometric part (the pre-stress terms de/dx·∂²x/∂q²) is included, so the
spectrum follows the sheet as it is stretched.  M is the consistent mass
reduced to the free dofs (:mod:`panto_mj.model.mass`); the grip is held at u.
The lowest ``count`` pairs come from sparse shift-invert Lanczos (ARPACK through
``scipy.sparse.linalg.eigsh`` with ``sigma``), a dense ``eigh`` for small
systems.  Frequencies f = ω/2π in Hz (ω² in 1/s²: N/mm per t).  Shapes are
M-normalised (φᵀ M φ = 1, φ in mm/√t).

With Rayleigh damping at rest (C = α M + β K₀, which the model's damping is at
the rest configuration: :mod:`panto_mj.model.damping`) each mode has the damping
ratio ζ = α/(2ω) + β ω/2; away from rest it is an estimate (the dashpots do not
see the geometric stiffness).
"""
from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse.linalg as spl

from ..errors import InputError
from ..model.mass import mass_matrix
from .solvers import Status, newton_path

__all__ = ["Modes", "ModeStatus", "modes", "equilibrium", "modes_along_path"]

DENSE_BELOW = 400   # unknowns up to which a dense generalized eigensolver is used


class ModeStatus(enum.Enum):
    CONVERGED = "converged"
    UNSTABLE = "unstable"          # a negative ω²: the equilibrium is not stable (buckled, past a limit point)


@dataclass
class Modes:
    """The lowest modes of a model at one equilibrium.

    ``frequencies_Hz`` ascending (NaN for a negative ω²), ``omega2`` (1/s²),
    ``shapes`` (count, n_dofs) M-normalised, ``u_mm`` the grip travel of the
    equilibrium, ``damping_ratio`` per mode (None without damping), ``method``
    ('shift-invert' or 'dense'), ``seconds``; ``status``; ``log`` notes.
    """

    frequencies_Hz: np.ndarray
    omega2: np.ndarray
    shapes: np.ndarray
    u_mm: float
    q: np.ndarray
    status: ModeStatus
    method: str
    damping_ratio: np.ndarray | None = None
    seconds: float = 0.0
    log: list = field(default_factory=list)

    def point_shapes(self, model) -> np.ndarray:
        """(count, points, 2): each mode as a displacement of every point (prescribed ones 0)."""
        out = np.zeros((len(self.omega2), model.dof.size))
        m = model.dof >= 0
        out[:, m] = self.shapes[:, model.dof[m]]
        return out.reshape(len(self.omega2), -1, 2)

    def to_json(self, model=None) -> dict:
        d = {"frequencies_Hz": [None if not np.isfinite(f) else float(f) for f in self.frequencies_Hz],
             "omega2_per_s2": self.omega2.tolist(), "at_u_mm": self.u_mm, "status": self.status.value,
             "method": self.method, "seconds": round(self.seconds, 4),
             "normalisation": "phi^T M phi = 1 (phi in mm/sqrt(t), M in t)"}
        if self.damping_ratio is not None:
            d["damping_ratio"] = self.damping_ratio.tolist()
        if model is not None:
            P = self.point_shapes(model)[:, : model.lattice.n_main]
            d["shapes_main_nodes"] = {"note": "per mode, per main node (1-based order), (dx, dy), scaled to "
                                              "max |displacement| = 1", "values": []}
            for p in P:
                s = float(np.max(np.abs(p))) or 1.0
                d["shapes_main_nodes"]["values"].append(np.round(p / s, 8).tolist())
        d["shapes_dofs"] = self.shapes.tolist()
        return d


def equilibrium(model, u_mm: float, steps: int = 10):
    """Free displacements q (mm) of the quasi-static equilibrium at grip travel ``u_mm`` (Newton path from rest)."""
    if u_mm == 0:
        return np.zeros(model.n)
    lams = np.linspace(0.0, u_mm / model.u_max, steps + 1)[1:]
    tr = newton_path(model, lams)
    if tr.status is not Status.CONVERGED:
        raise InputError(f"no quasi-static equilibrium up to u = {u_mm:g} mm ({tr.message}); lower --at-u")
    return tr.u[-1]


def modes(model, count: int = 10, u_mm: float = 0.0, q=None, steps: int = 10) -> Modes:
    """The ``count`` lowest modes of ``model`` (it needs mass: ``model.inertia``) at grip travel ``u_mm``.

    Parameters
    ----------
    count : int
        Number of modes (≥ 1, < number of unknowns for the sparse path).
    u_mm : float
        Travel of the equilibrium, mm (0: the rest configuration).
    q : array, optional
        The equilibrium's free displacements (mm), if known; else solved by :func:`equilibrium`.
    """
    t0 = time.perf_counter()
    if not (isinstance(count, (int, np.integer)) and count >= 1):
        raise InputError(f"count = {count!r}: ask for at least one mode")
    if count > model.n:
        raise InputError(f"count = {count}: the model has only {model.n} unknowns")
    M = mass_matrix(model).qq
    q = equilibrium(model, u_mm, steps) if q is None else np.asarray(q, float)
    K = model.evaluate(q, u_mm / model.u_max).K
    K = 0.5 * (K + K.T)
    if model.n <= DENSE_BELOW or count >= model.n - 1:
        w, V = sla.eigh(K.toarray(), M.toarray(), subset_by_index=[0, count - 1])
        method = "dense"
    else:
        scale = float(np.mean(K.diagonal()) / np.mean(M.diagonal()))
        sigma = -1e-6 * scale           # just below 0: K − σM stays definite at a stable equilibrium
        w, V = spl.eigsh(K.tocsc(), k=count, M=M.tocsc(), sigma=sigma, which="LM")
        method = "shift-invert"
    order = np.argsort(w)
    w, V = w[order], V[:, order]
    V = V / np.sqrt(np.einsum("ij,ij->j", V, M @ V))
    status = ModeStatus.CONVERGED if np.all(w > 0) else ModeStatus.UNSTABLE
    f = np.where(w > 0, np.sqrt(np.abs(w)), np.nan) / (2 * np.pi)
    zeta = None
    d = getattr(model, "damping", None)
    if d is not None and (d.alpha or d.beta):
        om = np.sqrt(np.abs(w))
        zeta = d.alpha / (2 * om) + d.beta * om / 2
    return Modes(f, w, V.T.copy(), float(u_mm), q, status, method, zeta, time.perf_counter() - t0)


def modes_along_path(model, u_values, count: int = 6, steps_first: int = 5):
    """Lowest ``count`` frequencies (Hz) at the equilibria of a quasi-static path through ``u_values`` (mm).

    Returns (u (n,), frequencies (n, count)); rows past a path failure are NaN.
    """
    u_values = np.asarray(u_values, float)
    out = np.full((len(u_values), count), np.nan)
    lams = u_values / model.u_max
    nz = lams != 0
    qs = {}
    if nz.any():
        tr = newton_path(model, lams[nz])
        for lam, q in zip(lams[nz][: len(tr.u)], tr.u):
            qs[float(lam)] = q
    for i, (u, lam) in enumerate(zip(u_values, lams)):
        q = np.zeros(model.n) if lam == 0 else qs.get(float(lam))
        if q is None:
            continue
        out[i] = modes(model, count, float(u), q=q).frequencies_Hz
    return u_values, out
