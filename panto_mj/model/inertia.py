"""Mass and damping of a sheet: the two modifiers that turn the quasi-static model into a dynamic one.

Mass (issue 20): every link between consecutive points of a fiber is a uniform rod of
mass μ·ℓ₀ with the consistent rod mass matrix (μℓ₀/6)·[[2, 1], [1, 2]] per coordinate
(for a rigid link exactly a rigid rod: mass μℓ₀ at its middle, inertia μℓ₀³/12); every
pivot (a non-grip main node where two fibers meet) carries a point mass m_p.  Grip-held
points, clamp points and a point-load test's pinned node carry nothing extra.

Damping, two parameters identified like a, b, s: mass-proportional α (the force α·M·q̇
in the ground frame) and Kelvin–Voigt β (a dashpot β·k_i in parallel with every spring,
on that spring's own coordinate rate; k_i the spring's stiffness at rest).

Interfaces speak grams; the code works in mm, N, s, so masses are converted to tonnes
(1 g = 1e-6 t) by :attr:`Inertia.mu_t_per_mm` and :attr:`Inertia.mp_t`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError

__all__ = ["Inertia", "Damping", "G_TO_T", "SPECIMEN_INERTIA"]

G_TO_T = 1e-6
"""Tonnes per gram (the model's mass unit is t, so that N = t·mm/s²)."""


def _check(name, value, unit, positive=False):
    ok = isinstance(value, (int, float)) and math.isfinite(value) and (value > 0 if positive else value >= 0)
    if not ok:
        raise InputError(f"{name} = {value!r}: must be a finite number {'> 0' if positive else '≥ 0'} ({unit})")
    return float(value)


@dataclass(frozen=True)
class Inertia:
    """Mass of the sheet.

    Parameters
    ----------
    line_density_g_per_mm : float
        Line density μ of a beam, g/mm (> 0).  The seed's polyamide specimen
        (1 mm × 1 mm beams): about 0.00101 g/mm.
    pivot_mass_g : float
        Point mass m_p of a pivot, g (≥ 0).  The seed's pivots (0.9 mm × 2 mm
        cylinders): about 0.00128 g.
    """

    line_density_g_per_mm: float
    pivot_mass_g: float = 0.0

    def __post_init__(self):
        _check("line density", self.line_density_g_per_mm, "g/mm", positive=True)
        _check("pivot mass", self.pivot_mass_g, "g")

    @property
    def mu_t_per_mm(self) -> float:
        """μ in the model's units, t/mm."""
        return self.line_density_g_per_mm * G_TO_T

    @property
    def mp_t(self) -> float:
        """m_p in the model's units, t."""
        return self.pivot_mass_g * G_TO_T

    def to_json(self) -> dict:
        """The recording format's ``specimen.mass`` object."""
        return {"line_density_g_per_mm": self.line_density_g_per_mm, "pivot_mass_g": self.pivot_mass_g}

    @classmethod
    def from_json(cls, d: dict) -> "Inertia":
        """From a recording's ``specimen.mass`` object (keys ``line_density_g_per_mm``, ``pivot_mass_g``)."""
        if not isinstance(d, dict) or "line_density_g_per_mm" not in d:
            raise InputError("specimen.mass must be an object with 'line_density_g_per_mm' (g/mm) and "
                             f"optionally 'pivot_mass_g' (g); got {d!r}")
        unknown = set(d) - {"line_density_g_per_mm", "pivot_mass_g"}
        if unknown:
            raise InputError(f"specimen.mass has unknown keys {sorted(unknown)}; allowed: "
                             "'line_density_g_per_mm' (g/mm), 'pivot_mass_g' (g)")
        return cls(d["line_density_g_per_mm"], d.get("pivot_mass_g", 0.0))


@dataclass(frozen=True)
class Damping:
    """Rayleigh-like damping of the sheet.

    Parameters
    ----------
    alpha : float
        Mass-proportional coefficient α, 1/s (≥ 0): the force α·M·q̇ in the ground frame.
    beta : float
        Kelvin–Voigt coefficient β, s (≥ 0): a dashpot β·k_i on every spring's own
        coordinate rate (k_i: a for a link's stretch, b for a bending angle, s for a
        pivot shear angle).
    """

    alpha: float = 0.0
    beta: float = 0.0

    def __post_init__(self):
        _check("alpha", self.alpha, "1/s")
        _check("beta", self.beta, "s")


SPECIMEN_INERTIA = Inertia(0.00101, 0.00128)
"""The seed's polyamide specimen: 1 mm × 1 mm beams, pivots 0.9 mm × 2 mm (issue 20)."""
