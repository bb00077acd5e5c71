"""Scalar spring laws e = k·f(x), vectorised, with f′ and f″.

``x`` is the strain measure of one element: ℓ − ℓ₀ (mm) for an axial spring,
an angle change (rad) for a bending or pivot spring.  ``k`` is the stiffness
per element (N/mm for axial, N·mm for angular).  A law is a tiny object
with ``terms(x, k) -> (e, de/dx, d²e/dx²)``; new physics (stiffening,
softening, locking) is a new law, never an edit of the assembly.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Quadratic", "Cosine", "Polynomial", "Huber", "Exponential", "Jam"]


@dataclass(frozen=True)
class Quadratic:
    """e = ½·k·x² — the paper's axial (Eq. 2) and pivot shear (Eq. 3) law."""

    def terms(self, x, k):
        return 0.5 * k * x * x, k * x, k * np.ones_like(x)


@dataclass(frozen=True)
class Cosine:
    """e = k·(1 − cos x) = k·(1 + cos β) with β = π − x — the paper's bending law (Eq. 1).

    ``x`` is the turning angle between consecutive links (rad), 0 when straight.
    """

    def terms(self, x, k):
        c = np.cos(x)
        return k * (1.0 - c), k * np.sin(x), k * c


@dataclass(frozen=True)
class Polynomial:
    """e = k·(x²/2 + c3·x³/3 + c4·x⁴/4): a quadratic spring that stiffens or softens.

    Parameters
    ----------
    c3 : float
        Cubic coefficient, 1/[x] (1/mm axial, 1/rad angular); sign makes the
        law asymmetric (tension stiffer than compression when > 0).
    c4 : float
        Quartic coefficient, 1/[x]² (1/mm² or 1/rad²); > 0 stiffens both ways
        (locking), < 0 softens.
    """

    c3: float = 0.0
    c4: float = 0.0

    def terms(self, x, k):
        x2 = x * x
        e = k * (0.5 * x2 + self.c3 * x2 * x / 3.0 + self.c4 * x2 * x2 / 4.0)
        de = k * (x + self.c3 * x2 + self.c4 * x2 * x)
        d2e = k * (1.0 + 2.0 * self.c3 * x + 3.0 * self.c4 * x2)
        return e, de, d2e


@dataclass(frozen=True)
class Huber:
    """Spring in series with a slider (Prandtl element), incremental energy at frozen slip.

    e = ½·k·x² for |x| ≤ x_y, else k·x_y·(|x| − x_y/2): the force k·x saturates
    at the yield force k·x_y.  ``x`` is measured from the slider's current
    position; :class:`~panto_mj.model.dissipative.PrandtlAngle` moves the slider
    after each converged increment.

    Parameters
    ----------
    x_yield : float or array
        Elastic range x_y (rad for angle springs, mm for axial), > 0.
    """

    x_yield: object = 1.0

    def terms(self, x, k):
        xy = np.broadcast_to(np.asarray(self.x_yield, float), np.shape(x))
        ax = np.abs(x)
        el = ax <= xy
        e = np.where(el, 0.5 * k * x * x, k * xy * (ax - 0.5 * xy))
        de = np.where(el, k * x, k * xy * np.sign(x))
        d2e = np.where(el, k, 0.0) * np.ones_like(x)
        return e, de, d2e


@dataclass(frozen=True)
class Exponential:
    """e = k·(exp(c·x) − 1 − c·x)/c²: force k·(exp(c·x) − 1)/c, tangent k·exp(c·x) > 0.

    A smooth, everywhere-stable asymmetric law: with c > 0 it stiffens in
    tension and softens in compression (c < 0 the reverse); c → 0 is the
    quadratic law.

    Parameters
    ----------
    c : float
        Rate of change of the tangent stiffness with x, 1/[x] (1/mm axial).
    """

    c: float = 0.0

    def terms(self, x, k):
        c = self.c
        if abs(c) < 1e-12:
            return Quadratic().terms(x, k)
        cx = c * x
        ex = np.exp(cx)
        return k * (np.expm1(cx) - cx) / c**2, k * np.expm1(cx) / c, k * ex


@dataclass(frozen=True)
class Jam:
    """Locking at a jam angle: e = −½·k·x_j²·ln(1 − (x/x_j)²), torque k·x/(1 − (x/x_j)²).

    A woven fabric sheared towards its jam angle (the yarns of one family touch their neighbours):
    the tangent stiffness k·(1 + r²)/(1 − r²)², r = x/x_j, is k at x = 0 (the quadratic pivot law,
    seed paper Eq. 3) and rises without bound as |x| → x_j — a barrier, where a quartic law
    (:class:`Polynomial`, c4 = 1/x_j² is this law's Taylor series to x⁴) stays finite.  Beyond
    |x| = :attr:`cap`·x_j the law continues with the energy's second-order Taylor series at that
    point (C² continuous, tangent k·(1 + ρ²)/(1 − ρ²)² ≈ 190·k for ρ = 0.95), so a Newton step that
    overshoots the jam angle sees a finite, convex energy instead of a logarithm of a negative number.

    Parameters
    ----------
    x_jam : float
        Jam angle x_j (rad for a pivot angle, measured from the rest angle), > 0.
    """

    x_jam: float = 1.0
    cap: float = 0.95

    def terms(self, x, k):
        xj = float(self.x_jam)
        if not xj > 0:
            raise ValueError(f"Jam law: x_jam = {xj!r} rad, need > 0")
        x = np.asarray(x, float)
        xc = self.cap * xj
        ax = np.abs(x)
        inside = ax <= xc
        xi = np.where(inside, x, np.sign(x) * xc)              # the point where the barrier is evaluated
        r2 = (xi / xj) ** 2
        e = -0.5 * k * xj * xj * np.log1p(-r2)
        de = k * xi / (1.0 - r2)
        d2e = k * (1.0 + r2) / (1.0 - r2) ** 2
        d = x - xi                                              # 0 inside; beyond the cap, the overshoot
        return e + de * d + 0.5 * d2e * d * d, de + d2e * d, d2e * np.ones_like(x)
