"""First estimates of a, b, s from the material and the section: seed paper Eq. (16).

    a = Y·A/ℓ,   b = (1 − ℓ/L)·Y·I/ℓ,   4·s = G·I_p/ℓ_p,   G = Y / (2(1 + ν))

with A, I the area and second moment of the (square) beam section, ℓ the
link length, L the fiber-segment length, I_p = π d⁴/32 the polar moment of
the pivot and ℓ_p its height.

Non-orthogonal fibers (angle α between the families, :mod:`panto_mj.model.lattice`):
Eq. 16 keeps its form; only the link length changes, ℓ = p / (cos(α/2)·n)
with n links per segment, so a and b scale as cos(α/2)/cos 45° against the
90° lattice of the same pitch p (1 − ℓ/L = 1 − 1/n does not change), and s,
a property of the pivot, does not change.  What α changes in the energy is
the rest angle of each quadrant in Eq. 3 (α or 180° − α instead of 90°).
"""
from __future__ import annotations

import numpy as np

from ..errors import InputError

from .lattice import Lattice
from .assembly import Stiffness

__all__ = ["eq16"]


def eq16(young_MPa: float, poisson: float, lattice: Lattice, *, section_mm: float = 1.0,
         pivot_diameter_mm: float = 0.9, pivot_height_mm: float = 2.0) -> Stiffness:
    """Saint-Venant estimates of the stiffnesses (Eq. 16).

    Parameters
    ----------
    young_MPa : float
        Young's modulus Y, MPa (= N/mm²).
    poisson : float
        Poisson's ratio ν (−1 < ν < 0.5).
    lattice : Lattice
        Gives the link length ℓ and segment length L, mm (both ∝ 1/cos(α/2)).
    section_mm : float
        Side of the square beam section, mm (1 mm in the paper).
    pivot_diameter_mm, pivot_height_mm : float
        Pivot cylinder diameter d and height ℓ_p, mm (0.9 mm and 2 mm).

    Returns
    -------
    Stiffness with a in N/mm, b and s in N·mm.
    """
    for name, v in (("young_MPa", young_MPa), ("section_mm", section_mm),
                    ("pivot_diameter_mm", pivot_diameter_mm), ("pivot_height_mm", pivot_height_mm)):
        if not (np.isfinite(v) and v > 0):
            raise InputError(f"{name} = {v!r} must be finite and > 0")
    if not (-1.0 < poisson < 0.5):
        raise InputError(f"poisson = {poisson!r}: a Poisson's ratio lies in (−1, 0.5)")
    ell, L = lattice.link_length_mm, lattice.segment_length_mm
    A = section_mm**2
    I = section_mm**4 / 12.0
    G = young_MPa / (2.0 * (1.0 + poisson))
    Ip = np.pi * pivot_diameter_mm**4 / 32.0
    a = young_MPa * A / ell                               # Eq. 16a
    b = (1.0 - ell / L) * young_MPa * I / ell             # Eq. 16b
    s = G * Ip / pivot_height_mm / 4.0                    # Eq. 16c
    return Stiffness(float(a), float(b), float(s))
