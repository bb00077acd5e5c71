"""Break thresholds of rupture criteria: uniform, per element, or Weibull-distributed with a seed.

Real sheets break at their weakest elements: a Weibull draw gives each
element its own threshold t_e = scale·(−ln U_e)^(1/m), U_e uniform on (0, 1)
from ``numpy.random.default_rng(seed)``, so the median is scale·(ln 2)^(1/m)
and the scatter shrinks as the modulus m grows.  Thresholds carry the unit
of the criterion they belong to (rad, N·mm, – or N; see
:mod:`panto_mj.model.rupture.criteria`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import InputError

__all__ = ["RuptureError", "Thresholds", "DISTRIBUTIONS"]

DISTRIBUTIONS = ("uniform", "per_element", "weibull")


class RuptureError(InputError):
    """Impossible rupture settings; the message says which and what is allowed."""


@dataclass(frozen=True)
class Thresholds:
    """How the break threshold of each element is set.

    Parameters
    ----------
    distribution : {'uniform', 'per_element', 'weibull'}
        'uniform': every element breaks at ``scale``; 'per_element': element
        e breaks at ``values[e]``; 'weibull': drawn from a Weibull law of
        scale ``scale`` and modulus ``modulus`` with ``seed``.
    scale : float, optional
        Uniform threshold or Weibull scale, in the criterion's unit (> 0).
    values : sequence of float, optional
        Per-element thresholds, in the criterion's unit (all > 0).
    modulus : float
        Weibull modulus m (–, > 0); larger is less scatter.
    seed : int
        Seed of the Weibull draw (same seed, same sheet).
    """

    distribution: str = "uniform"
    scale: float | None = None
    values: tuple | None = None
    modulus: float = 10.0
    seed: int = 0

    def __post_init__(self):
        d = self.distribution
        if d not in DISTRIBUTIONS:
            raise RuptureError(f"threshold distribution = {d!r}: use one of {', '.join(DISTRIBUTIONS)}")
        if d == "per_element":
            if self.values is None:
                raise RuptureError("per_element thresholds need values=[t_1, …, t_n] (one per element)")
            v = np.asarray(self.values, float)
            if v.ndim != 1 or not np.all(np.isfinite(v) & (v > 0)):
                raise RuptureError(f"per_element thresholds must be a list of finite values > 0; got {self.values!r}")
            object.__setattr__(self, "values", tuple(float(x) for x in v))
            return
        if self.scale is None or not (np.isfinite(self.scale) and self.scale > 0):
            raise RuptureError(f"{d} threshold needs a finite scale > 0 (the break value in the criterion's "
                               f"unit); got {self.scale!r}")
        if d == "weibull" and not (np.isfinite(self.modulus) and self.modulus > 0):
            raise RuptureError(f"Weibull modulus = {self.modulus!r}: must be finite and > 0 (typical 5–30)")
        if d == "weibull" and not isinstance(self.seed, (int, np.integer)):
            raise RuptureError(f"Weibull seed = {self.seed!r}: must be an integer")

    def draw(self, n: int, what: str = "elements") -> np.ndarray:
        """The n thresholds, in the criterion's unit."""
        if self.distribution == "per_element":
            if len(self.values) != n:
                raise RuptureError(f"per_element thresholds: got {len(self.values)} values for {n} {what}; "
                                   f"give exactly one per element, in the shared numbering")
            return np.array(self.values, float)
        if self.distribution == "uniform":
            return np.full(n, float(self.scale))
        u = np.random.default_rng(int(self.seed)).random(n)
        return float(self.scale) * (-np.log1p(-u)) ** (1.0 / float(self.modulus))

    def describe(self, unit: str) -> str:
        if self.distribution == "uniform":
            return f"uniform {self.scale:g} {unit}"
        if self.distribution == "weibull":
            return f"Weibull scale {self.scale:g} {unit}, modulus {self.modulus:g}, seed {self.seed}"
        return f"per element ({len(self.values)} values, {min(self.values):g}–{max(self.values):g} {unit})"
