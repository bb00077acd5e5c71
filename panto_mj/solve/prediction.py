"""What a model predicts at the samples of a recording (the result type of every forward model)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Prediction"]


@dataclass
class Prediction:
    """Model output at a recording's samples: ``R`` (n,) in N, ``xy`` (n, n_main, 2) in mm."""

    R: np.ndarray
    xy: np.ndarray
    states: object = None      # solver states, for warm starts
    extra: dict = None         # other model outputs per sample (energies, N·mm)
    steps: list = None         # history models: every increment taken, (sample, λ, Δt in s, q in mm)
    tangent: dict = None       # set by Forward.jacobian: θ, names and d(states)/dθ, for extrapolated warm starts
    theta: dict = None         # the parameters predicted (set by Forward.predict)
