"""The consistent mass matrix of a lattice model (issue 20).

Every link — every element of the model's axial family (kind ``'a'``), so
that a modifier that re-points links (pivot compliance) carries its mass
along — is a uniform rod of mass μ·ℓ₀ with the consistent rod mass matrix

    M_link = (μ·ℓ₀/6)·[[2, 1], [1, 2]]      (per coordinate: x with x, y with y)

on its two end points; for a rigid link this is exactly a rigid rod (mass
μℓ₀ at its middle, moment of inertia μℓ₀³/12 about it).  Every pivot (a
non-grip main node where two fibers meet, ``lattice.pivots``) carries a point
mass m_p; when a modifier splits a pivot into the points a camera averages
(``Model.observe``) the mass is shared equally among them.  Grip-held points,
clamp points and a point-load test's pinned node carry nothing extra (the links
attached to them still contribute their entries).  Nothing here depends on the
dimension beyond the number of coordinates per point.

The full matrix M (all point coordinates, mass in t) is reduced through the
model's dof map: with x = X0 + u·ū + T·q (T maps each coordinate to at most
one unknown, ``Model.dof``; u the machine's travel in mm),

    M_qq = Tᵀ M T,    m_qu = Tᵀ M ū,    m_uu = ūᵀ M ū,

so that the inertia force on the free dofs is M_qq q̈ + m_qu ü and the
machine's inertial reaction along its travel is m_quᵀ q̈ + m_uu ü (the
consistent-mass coupling to the prescribed grip dofs is kept).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..errors import InputError
from .inertia import Inertia

__all__ = ["MassMatrix", "mass_matrix", "reduce_coordinates"]

DIM = 2   # coordinates per point (the model is planar)


@dataclass
class MassMatrix:
    """The mass of a model in its coordinates, t (1 t = 1e6 g; N = t·mm/s²).

    Attributes
    ----------
    full : (2N, 2N) sparse
        Over every point coordinate (prescribed ones included).
    qq : (n, n) sparse
        Reduced to the free dofs: Tᵀ M T.
    qu : (n,) float
        Coupling of the free dofs to the machine's travel, Tᵀ M ū (t per mm/mm).
    uu : float
        ūᵀ M ū, t: the inertia the travel itself carries (the links attached to the grip).
    total_t : float
        Σ μℓ₀ + Σ point masses, t (the mass a rigid translation moves).
    """

    full: sp.csr_matrix
    qq: sp.csr_matrix
    qu: np.ndarray
    uu: float
    total_t: float

    def kinetic(self, xdot) -> float:
        """½ ẋᵀ M ẋ, N·mm (ẋ: all point coordinates' velocities, mm/s)."""
        xdot = np.asarray(xdot, float).ravel()
        return 0.5 * float(xdot @ (self.full @ xdot))


def reduce_coordinates(model, A) -> sp.csr_matrix:
    """Tᵀ A T: a (2N, 2N) sparse matrix over point coordinates reduced to the model's unknowns."""
    T = _T(model)
    return (T.T @ A @ T).tocsr()


def _T(model):
    m = np.flatnonzero(model.dof >= 0)
    return sp.csr_matrix((np.ones(len(m)), (m, model.dof[m])), shape=(model.dof.size, model.n))


def mass_matrix(model, inertia: Inertia | None = None, pivots=None) -> MassMatrix:
    """The consistent mass matrix of ``model`` (see the module docstring).

    Parameters
    ----------
    model : Model
        Its axial family (kind 'a') gives the links (point pairs, rest lengths ℓ₀ in mm).
    inertia : Inertia, optional
        μ (g/mm) and m_p (g); default the model's own (``model.inertia``, set by
        :func:`panto_mj.model.dynamic.with_dynamics`).
    pivots : array of int, optional
        Points that carry m_p (default: ``model.meta['mass_points']`` when a hand-built model sets
        it, else the lattice's pivots, through ``model.observe``).
        Points all of whose coordinates are prescribed are skipped either way.
    """
    inertia = inertia if inertia is not None else getattr(model, "inertia", None)
    if inertia is None:
        raise InputError("the model has no mass: give an Inertia (line density μ in g/mm, pivot mass m_p "
                         "in g), e.g. with panto_mj.model.dynamic.with_dynamics(model, inertia)")
    if not isinstance(inertia, Inertia):
        raise InputError(f"inertia = {inertia!r}: expected a panto_mj.model.inertia.Inertia")
    axial = [f for f in model.families if f.kind == "a" and hasattr(f, "pairs") and hasattr(f, "rest")]
    if not axial:
        raise InputError("the model has no axial family (kind 'a'): its links, and so its mass, are unknown")
    npts = len(model.X0)
    rows, cols, vals = [], [], []
    for f in axial:
        pairs = np.asarray(f.pairs, int)
        m6 = inertia.mu_t_per_mm * np.asarray(f.rest, float) / 6.0     # μℓ₀/6 per link, t
        i, j = pairs[:, 0], pairs[:, 1]
        for c in range(DIM):                                             # per coordinate
            ci, cj = DIM * i + c, DIM * j + c
            rows += [ci, cj, ci, cj]
            cols += [ci, cj, cj, ci]
            vals += [2 * m6, 2 * m6, m6, m6]                             # (μℓ₀/6)·[[2, 1], [1, 2]]
    total = float(sum(inertia.mu_t_per_mm * np.sum(f.rest) for f in axial))
    if pivots is None and model.meta.get("mass_points") is not None:
        pivots = model.meta["mass_points"]
    if pivots is None:
        piv = np.asarray(model.lattice.pivots, int)
        carriers = ([(p, 1.0) for p in piv] if model.observe is None else
                    [(int(o), 1.0 / model.observe.shape[1]) for p in piv for o in model.observe[p]])
    else:
        carriers = [(int(p), 1.0) for p in np.asarray(pivots, int).ravel()]
    if inertia.mp_t > 0:
        for p, share in carriers:
            if not (0 <= p < npts):
                raise InputError(f"pivot point {p} is not a point of the model (0..{npts - 1})")
            if np.all(model.dof[DIM * p: DIM * p + DIM] < 0):
                continue                                                  # held (pinned node): nothing extra
            for c in range(DIM):
                rows.append(np.array([DIM * p + c]))
                cols.append(np.array([DIM * p + c]))
                vals.append(np.array([share * inertia.mp_t]))
            total += share * inertia.mp_t
    rows, cols, vals = (np.concatenate([np.atleast_1d(a) for a in x]) for x in (rows, cols, vals))
    full = sp.csr_matrix((vals, (rows, cols)), shape=(DIM * npts, DIM * npts))
    T = _T(model)
    ub = np.asarray(model.ubar, float)
    return MassMatrix(full=full, qq=(T.T @ full @ T).tocsr(), qu=np.asarray(T.T @ (full @ ub)).ravel(),
                      uu=float(ub @ (full @ ub)), total_t=total)
