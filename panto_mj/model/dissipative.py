"""Angle springs with history: viscous and Prandtl (spring + slider) elements.

Both are solved incrementally (:mod:`panto_mj.solve.history`): over a step from
t_{n−1} to t_n the element contributes an *incremental potential* whose
minimiser together with the elastic energy is the backward-Euler update —
so every step is an ordinary Newton solve on a Model.

* :class:`ViscousAngle`: torque c·dΔ/dt, incremental potential
  ½·(c/Δt)·(Δ − Δ_{n−1})²  (Kelvin–Voigt dashpot in parallel with the spring).
* :class:`PrandtlAngle`: a spring k in series with a slider of yield torque
  k·x_y; the slider position θ_p is the state.  Energy at frozen slider is
  the Huber law of Δ − Δ₀ − θ_p; after convergence the slider moves by the
  excess over x_y (return mapping).  In parallel with the pivot spring it is
  dry friction (stiff k); as the pivot spring itself it is plasticity.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .laws import Huber, Quadratic
from .terms import Angle

__all__ = ["ViscousAngle", "PrandtlAngle"]


def _angle(fam, X):
    q = fam.quads
    e1, e2 = X[q[:, 1]] - X[q[:, 0]], X[q[:, 3]] - X[q[:, 2]]
    return np.arctan2(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0], (e1 * e2).sum(1))


@dataclass
class ViscousAngle(Angle):
    """Dashpots on angles.

    Parameters beyond :class:`~panto_mj.model.terms.Angle`'s:

    Parameters
    ----------
    c : (n,) float
        Viscosity per angle, N·mm·s/rad.
    """

    c: np.ndarray = None
    law: object = field(default_factory=Quadratic)
    kind: str = "v"

    def begin_step(self, X_prev, dt):
        """Freeze the previous angle and set k = c/Δt (Δt in s); Δt = None means no rate (k = 0)."""
        self.rest = _angle(self, X_prev)
        self.k = np.zeros_like(self.c) if not dt else self.c / dt

    def end_step(self, X):
        pass

    def get_state(self):
        """The family's own history variables: none (its memory is the previous configuration,
        which the stepper passes to :meth:`begin_step`); an empty array."""
        return np.zeros(0)

    def set_state(self, z):
        """Inverse of :meth:`get_state` (accepts only an empty array)."""
        if np.size(z):
            raise ValueError(f"ViscousAngle has no state variables; got {np.size(z)} values")


@dataclass
class PrandtlAngle(Angle):
    """Spring in series with a slider on angles.

    Parameters beyond :class:`~panto_mj.model.terms.Angle`'s:

    Parameters
    ----------
    x_yield : (n,) float
        Elastic range of the spring before the slider moves, rad.
    slip : (n,) float
        Slider position θ_p, rad (state; starts at 0).
    rest0 : (n,) float
        Reference angle Δ₀, rad.
    """

    x_yield: np.ndarray = None
    slip: np.ndarray = None
    rest0: np.ndarray = None
    kind: str = "s"

    def __post_init__(self):
        self.rest0 = np.array(self.rest, float) if self.rest0 is None else self.rest0
        self.slip = np.zeros(len(self.k)) if self.slip is None else self.slip
        self.law = Huber(self.x_yield)
        self.rest = self.rest0 + self.slip

    def begin_step(self, X_prev, dt):
        pass

    def end_step(self, X):
        """Return mapping: move the slider by the excess of |Δ − Δ₀ − θ_p| over x_y."""
        x = np.remainder(_angle(self, X) - self.rest + np.pi, 2 * np.pi) - np.pi
        over = np.abs(x) - self.x_yield
        self.slip = self.slip + np.where(over > 0, np.sign(x) * over, 0.0)
        self.rest = self.rest0 + self.slip

    def get_state(self):
        """The history variables: a copy of the slider positions θ_p (n,), rad."""
        return np.array(self.slip, float)

    def set_state(self, z):
        """Set the slider positions θ_p (n,), rad (and the rest angle Δ₀ + θ_p with them)."""
        z = np.asarray(z, float)
        if z.shape != (len(self.k),):
            raise ValueError(f"PrandtlAngle state has {len(self.k)} slider positions; got shape {z.shape}")
        self.slip = z.copy()
        self.rest = self.rest0 + self.slip
