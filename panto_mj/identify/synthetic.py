"""Synthetic recordings from known parameters (for tests, data and benchmarks)."""
from __future__ import annotations

import numpy as np

from .forward import Forward
from ..model.params import ModelSpec
from ..io.recording import make_recording

__all__ = ["synthetic_recording"]


def synthetic_recording(spec: ModelSpec, theta: dict, u_mm, *, t_s=None, sigma_R=0.002, sigma_xy=0.05,
                        nodes="pivots", seed=0, description="synthetic", max_points=None):
    """A recording of ``spec`` at parameters ``theta`` with Gaussian noise.

    Parameters
    ----------
    spec : ModelSpec
        Truth model (its lattice; ``u_max`` is reset to max |u|).
    theta : dict
        Parameter values, units of ``spec.params``.
    u_mm : array
        Imposed grip displacement per sample, mm.
    t_s : array, optional
        Times, s (needed by rate effects).
    sigma_R, sigma_xy : float
        Noise σ of force (N) and positions (mm); 0 for none.
    nodes : 'pivots', 'none' or list of int
        Main nodes (1-based) whose positions are recorded.
    seed : int
        Seed of the noise generator.
    """
    lat = spec.lattice
    u_mm = np.asarray(u_mm, float)
    spec.u_max = float(np.max(np.abs(u_mm)))
    probe = make_recording(lat, u_mm, np.zeros_like(u_mm), t_s=t_s, test=spec.test)
    fw = Forward(probe, spec, **({} if max_points is None else {"max_points": max_points}))
    pred = fw.predict(theta)
    rng = np.random.default_rng(seed)
    R = pred.R + sigma_R * rng.standard_normal(len(u_mm))
    xy = None
    if not (isinstance(nodes, str) and nodes == "none"):
        idx = lat.pivots if isinstance(nodes, str) else np.asarray(nodes, int) - 1
        xy = np.full((len(u_mm), lat.n_main, 2), np.nan)
        xy[:, idx] = pred.xy[:, idx] + sigma_xy * rng.standard_normal((len(u_mm), len(idx), 2))
    sigma = {"R_N": sigma_R} if sigma_R > 0 else {}
    if xy is not None and sigma_xy > 0:
        sigma["xy_mm"] = sigma_xy
    return make_recording(lat, u_mm, R, xy=xy, t_s=t_s, sigma=sigma, description=description, test=spec.test)
