"""Element families of the Piola–Hencky energy, vectorised over elements.

Every energy term of the seed paper is one of two kinds:

* :class:`Axial` — a spring on the distance between two points,
  e = k·f(ℓ − ℓ₀)  (Eq. 2 with the quadratic law);
* :class:`Angle` — a spring on the signed angle Δ from vector e₁ = x_b − x_a
  to vector e₂ = x_d − x_c, e = k·f(Δ − Δ₀).  Bending at a joint (Eq. 1) takes
  e₁, e₂ the two links (x = turning angle, cosine law); a pivot quadrant
  (Eq. 3) takes e₁, e₂ the two rays from the pivot (Δ₀ = π/2, quadratic law).

``evaluate(X)`` returns per-element energy, gradient and Hessian with
respect to the element's own point coordinates (``coords``, flattened
``2·point + component`` indices into the full position vector), so that one
assembler serves every family — and any family a modifier adds.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .laws import Quadratic

__all__ = ["Axial", "Angle"]


def _coords(points):
    points = np.asarray(points)
    return np.stack([2 * points, 2 * points + 1], axis=-1).reshape(len(points), -1)


@dataclass
class Axial:
    """Springs on point distances.

    Parameters
    ----------
    pairs : (n, 2) int
        Point indices (i, j).
    rest : (n,) float
        Rest length ℓ₀, mm.
    k : (n,) float
        Stiffness, N/mm for the quadratic law.
    law : object
        A law from :mod:`panto_mj.model.laws` (default quadratic, Eq. 2).
    kind : str
        Energy channel the family reports to ('a', 'b' or 's').
    owners : (n, 2) int
        Links the element's energy is shared by (for per-link maps).
    """

    pairs: np.ndarray
    rest: np.ndarray
    k: np.ndarray
    law: object = field(default_factory=Quadratic)
    kind: str = "a"
    owners: np.ndarray | None = None

    @property
    def coords(self):
        return _coords(self.pairs)

    def strain(self, X):
        """ℓ − ℓ₀ per element, mm."""
        d = X[self.pairs[:, 1]] - X[self.pairs[:, 0]]
        return np.hypot(d[:, 0], d[:, 1]) - self.rest

    def evaluate(self, X, hessian=True):
        d = X[self.pairs[:, 1]] - X[self.pairs[:, 0]]
        ell = np.hypot(d[:, 0], d[:, 1])
        e, de, d2e = self.law.terms(ell - self.rest, self.k)
        n = d / ell[:, None]
        gd = de[:, None] * n
        g = np.concatenate([-gd, gd], axis=1)
        if not hessian:
            return e, g, None
        nn = n[:, :, None] * n[:, None, :]
        Hd = d2e[:, None, None] * nn + (de / ell)[:, None, None] * (np.eye(2) - nn)
        H = np.empty((len(e), 4, 4))
        H[:, :2, :2] = Hd
        H[:, 2:, 2:] = Hd
        H[:, :2, 2:] = -Hd
        H[:, 2:, :2] = -Hd
        return e, g, H.reshape(len(e), 16)


# dΔ/dx_(a,b,c,d) = (g1, −g1, −g2, g2) with g_v = ∂θ_v/∂e_v; the curvature blocks of Δ = θ2 − θ1 are
# ∓M_v on the diagonal pairs of e_v's points and ±M_v off it (M_v = ∂²θ_v/∂e_v²).
_G_SIGN = np.array([1.0, -1.0, -1.0, 1.0])
_G_VEC = np.array([0, 0, 1, 1])


def _curvature_pattern():
    """(row, column, sign, source) of the 32 Hessian entries that the two angle curvatures fill."""
    rows, cols, sign, src = [], [], [], []
    for v, (i, j, sg) in enumerate(((0, 1, -1.0), (2, 3, 1.0))):
        for p, r, s in ((i, i, sg), (j, j, sg), (i, j, -sg), (j, i, -sg)):
            for k in range(2):
                for m in range(2):
                    rows.append(2 * p + k)
                    cols.append(2 * r + m)
                    sign.append(s)
                    src.append(4 * v + 2 * k + m)
    return np.array(rows), np.array(cols), np.array(sign), np.array(src)


_H_ROW, _H_COL, _H_SIGN, _H_SRC = _curvature_pattern()


def _curvature_map():
    """(8, 64) matrix taking the 8 curvature values W of an element to its flattened Hessian: each of the
    32 entries gets exactly one ±W (no entry twice), so W @ map equals the scatter, bit for bit."""
    C = np.zeros((8, 64))
    C[_H_SRC, _H_ROW * 8 + _H_COL] = _H_SIGN
    return C


_H_MAP = _curvature_map()


@dataclass
class Angle:
    """Springs on the signed angle from e₁ = x_b − x_a to e₂ = x_d − x_c.

    Parameters
    ----------
    quads : (n, 4) int
        Point indices (a, b, c, d).
    rest : (n,) float
        Rest angle Δ₀, rad (0 for a straight joint, π/2 for a pivot quadrant).
    k : (n,) float
        Stiffness, N·mm (per element; Eq. 1 ``b``, Eq. 3 ``s``).
    law : object
        A law from :mod:`panto_mj.model.laws`.
    kind : str
        Energy channel ('b' bending, 's' shear).
    owners : (n, 2) int
        Links the element's energy is shared by (for per-link maps).
    """

    quads: np.ndarray
    rest: np.ndarray
    k: np.ndarray
    law: object = field(default_factory=Quadratic)
    kind: str = "b"
    owners: np.ndarray | None = None

    @property
    def coords(self):
        return _coords(self.quads)

    def strain(self, X):
        """Δ − Δ₀ per element, rad, wrapped to (−π, π]."""
        q = self.quads
        e1, e2 = X[q[:, 1]] - X[q[:, 0]], X[q[:, 3]] - X[q[:, 2]]
        ang = np.arctan2(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0], (e1 * e2).sum(1))
        return np.angle(np.exp(1j * (ang - self.rest)))

    def evaluate(self, X, hessian=True):
        return angle_terms(X, self.quads, [(self.rest, self.k, self.law)], hessian)[0]


def angle_terms(X, quads, parts, hessian=True):
    """Energy, gradient and Hessian of angle springs of several families in one pass over the geometry.

    ``quads`` (n, 4) stacks the families' point quadruples; ``parts`` gives, in the same order, each
    family's (rest angle Δ₀ in rad, stiffness k in N·mm, law) for its rows.  Returns one (e, g, H)
    per part, as :meth:`Angle.evaluate` would (the same numbers: every operation is per element).
    """
    P = X[quads]                                    # (n, 4, 2): points a, b, c, d
    E = P[:, 1::2] - P[:, 0::2]                     # (n, 2, 2): e1 = x_b − x_a, e2 = x_d − x_c
    ex, ey = E[..., 0], E[..., 1]
    ang = np.arctan2(ex[:, 0] * ey[:, 1] - ey[:, 0] * ex[:, 1], ex[:, 0] * ex[:, 1] + ey[:, 0] * ey[:, 1])
    n = len(ang)
    if len(parts) == 1:
        rest, k, law = parts[0]
        e, de, d2e = law.terms(np.remainder(ang - rest + np.pi, 2 * np.pi) - np.pi, k)
        bounds = [0, n]
    else:
        e, de, d2e = np.empty(n), np.empty(n), np.empty(n)
        bounds = [0]
        for rest, k, law in parts:
            lo, hi = bounds[-1], bounds[-1] + len(k)
            x = np.remainder(ang[lo:hi] - rest + np.pi, 2 * np.pi) - np.pi
            e[lo:hi], de[lo:hi], d2e[lo:hi] = law.terms(x, k)
            bounds.append(hi)
    r2 = ex * ex + ey * ey
    g = np.stack([-ey / r2, ex / r2], axis=-1)      # (n, 2, 2): ∂θ_v/∂e_v, θ_v the polar angle of e_v
    G = (g[:, _G_VEC] * _G_SIGN[:, None]).reshape(n, 8)   # dΔ/d(x_a, x_b, x_c, x_d)
    grad = de[:, None] * G
    if hessian:
        r4 = r2 * r2
        m0, m1 = 2 * ex * ey / r4, (ey * ey - ex * ex) / r4       # ∂²θ_v/∂e_v² = [[m0, m1], [m1, −m0]]
        W = np.stack([m0, m1, m1, -m0], axis=-1).reshape(n, 8) * de[:, None]
        H = ((d2e[:, None] * G)[:, :, None] * G[:, None, :]).reshape(n, 64)
        H += W @ _H_MAP                             # the curvature entries (a product, not a fancy-index scatter)
    return [(e[lo:hi], grad[lo:hi], H[lo:hi] if hessian else None) for lo, hi in zip(bounds[:-1], bounds[1:])]


@dataclass
class Tie:
    """Linear springs between two points: e = ½·k·|x_j − x_i − d₀|².

    Parameters
    ----------
    pairs : (n, 2) int
        Point indices (i, j).
    offset : (n, 2) float
        Rest offset d₀, mm (0 for two layers of one pivot).
    k : (n,) float
        Stiffness, N/mm.
    kind : str
        Energy channel (e.g. 'p' pivot compliance, 'g' grip compliance).
    """

    pairs: np.ndarray
    offset: np.ndarray
    k: np.ndarray
    kind: str = "p"
    owners: np.ndarray | None = None

    @property
    def coords(self):
        return _coords(self.pairs)

    def strain(self, X):
        """Offset change |x_j − x_i − d₀| per element, mm."""
        d = X[self.pairs[:, 1]] - X[self.pairs[:, 0]] - self.offset
        return np.hypot(d[:, 0], d[:, 1])

    def evaluate(self, X, hessian=True):
        d = X[self.pairs[:, 1]] - X[self.pairs[:, 0]] - self.offset
        e = 0.5 * self.k * (d * d).sum(1)
        gd = self.k[:, None] * d
        g = np.concatenate([-gd, gd], axis=1)
        if not hessian:
            return e, g, None
        H = np.zeros((len(e), 4, 4))
        for c in range(2):
            H[:, c, c] = H[:, 2 + c, 2 + c] = self.k
            H[:, c, 2 + c] = H[:, 2 + c, c] = -self.k
        return e, g, H.reshape(len(e), 16)
