"""Regularising anchors for loose fragments: how a broken model keeps a regular tangent.

After a break a piece of the sheet may hang on nothing (no element path to
a grip): its rigid-body motions have zero stiffness and the tangent
(Eq. 6) is singular.  Every point of such a *free fragment* gets a spring of
stiffness ``k`` (N/mm, tiny: 1e-9 of the largest axial stiffness by default)
to where it was when it came loose.  A free fragment has no element path to
the right grip, so these springs cannot change the reaction R; they only
pick one of the fragment's equally valid rigid placements, and the energy
they store (channel 'r') is reported beside the physical channels.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from ..terms import _coords

__all__ = ["Anchor", "free_fragments", "anchor_free_fragments", "carries_load", "REG_FACTOR"]

REG_FACTOR = 1e-9   # anchor stiffness / largest axial stiffness


@dataclass
class Anchor:
    """Springs from points to fixed places: e = ½·k·|x_p − x̂_p|².

    Parameters
    ----------
    points : (n,) int
        Point indices.
    target : (n, 2) float
        Anchor positions x̂, mm.
    k : (n,) float
        Stiffness, N/mm.
    kind : str
        Energy channel ('r': regularisation).
    """

    points: np.ndarray
    target: np.ndarray
    k: np.ndarray
    kind: str = "r"
    owners: np.ndarray | None = None

    @property
    def coords(self):
        return _coords(self.points)

    def strain(self, X):
        """Distance from the anchor, mm."""
        d = X[self.points] - self.target
        return np.hypot(d[:, 0], d[:, 1])

    def evaluate(self, X, hessian=True):
        d = X[self.points] - self.target
        e = 0.5 * self.k * (d * d).sum(1)
        g = self.k[:, None] * d
        if not hessian:
            return e, g, None
        H = np.zeros((len(e), 2, 2))
        H[:, 0, 0] = H[:, 1, 1] = self.k
        return e, g, H.reshape(len(e), 4)


def _points_of(f):
    c = np.asarray(f.coords)
    return c[:, ::2] // 2


def _components(model):
    """Component label of every point under the live elements (k not all zero; anchors excluded)."""
    n = len(model.X0)
    rows, cols = [], []
    for f in model.families:
        if f.kind == "r" or isinstance(f, Anchor):
            continue
        k = getattr(f, "k", None)
        live = np.ones(len(f.coords), bool) if k is None else (np.asarray(k) != 0)
        P = _points_of(f)[live]
        if P.size:
            rows.append(np.repeat(P[:, :1], P.shape[1], axis=1).ravel())
            cols.append(P.ravel())
    r = np.concatenate(rows) if rows else np.zeros(0, int)
    c = np.concatenate(cols) if cols else np.zeros(0, int)
    G = sp.coo_matrix((np.ones(len(r)), (r, c)), shape=(n, n))
    return connected_components(G, directed=False)


def carries_load(model) -> bool:
    """True while some chain of live elements joins the left grip to the right grip."""
    _, lab = _components(model)
    lat = model.lattice
    return bool(set(lab[lat.left_grip].tolist()) & set(lab[lat.right_grip].tolist()))


def free_fragments(model) -> list:
    """Point sets (arrays) of the pieces with no element path to a prescribed point.

    Elements count when their stiffness ``k`` is not all zero (broken
    elements have k = 0); anchors (kind 'r') never count.
    """
    n = len(model.X0)
    ncomp, lab = _components(model)
    fixed = (model.dof.reshape(-1, 2) < 0).all(axis=1)
    held = np.zeros(ncomp, bool)
    held[lab[fixed]] = True
    used = np.zeros(n, bool)
    used[np.flatnonzero((model.dof.reshape(-1, 2) >= 0).any(axis=1))] = True
    out = []
    for comp in np.flatnonzero(~held):
        pts = np.flatnonzero((lab == comp) & used)
        if len(pts):
            out.append(pts)
    return out


def anchor_free_fragments(model, X, k=None):
    """``model`` with an :class:`Anchor` family on every point of its free fragments, anchored at X (mm).

    ``k`` (N/mm) defaults to REG_FACTOR × the largest axial stiffness.  Any
    earlier anchor family is replaced.  Returns (model, number of anchored points).
    """
    fams = [f for f in model.families if not isinstance(f, Anchor)]
    base = model.replace(families=fams)
    frags = free_fragments(base)
    if not frags:
        return base, 0
    if k is None:
        ks = [float(np.max(f.k)) for f in fams if f.kind == "a" and len(getattr(f, "k", []))]
        k = REG_FACTOR * max(ks + [1.0])
    pts = np.concatenate(frags)
    anc = Anchor(pts, np.asarray(X, float)[pts].copy(), np.full(len(pts), float(k)))
    return base.replace(families=fams + [anc]), len(pts)
