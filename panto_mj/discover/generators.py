"""Base-model data made by a code path other than the fit's own forward model (for the threshold calibration).

A false-discovery rate measured on data that the fit's own forward model
made can hide a bias of that model (its coarse λ grid, its interpolation,
its solver tolerance): the fit would then see exactly its own numbers.  The
calibration therefore draws its base-model recordings from

* ``"mujoco"``: the MuJoCo twin (:mod:`panto_mj.twin`, the MJCF of the model
  built with ``mujoco.MjSpec`` and settled quasi-statically at every
  distinct u; force and main-node positions), or
* ``"riks"``: the arc-length path of the reference solver (seed paper
  Eqs. 8–15, :func:`panto_mj.solve.reference.solve_path`) placed at every
  distinct u (force and positions), or
* ``"forward"``: the fit's own forward model (for comparison).

The base model is elastic, hence path-independent: loading, unloading and
holds at equal u give the same state, so each distinct |u| is solved once
(u ≥ 0: bias extension; the generators refuse compression).
"""
from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..identify.forward import Forward
from ..io.recording import make_recording
from ..model.params import ModelSpec

__all__ = ["GENERATORS", "base_prediction", "base_recording"]

GENERATORS = ("mujoco", "riks", "forward")


def base_prediction(lattice, theta: dict, u_mm, generator: str = "mujoco"):
    """(R in N per sample, main-node xy in mm (n, n_main, 2)) of the base model at parameters ``theta``.

    Parameters
    ----------
    lattice : Lattice
    theta : dict
        a (N/mm), b (N·mm), s (N·mm).
    u_mm : array
        Grip travel per sample, mm (≥ 0).
    generator : {'mujoco', 'riks', 'forward'}
        The code path (see the module docstring).
    """
    u = np.asarray(u_mm, float)
    if generator not in GENERATORS:
        raise InputError(f"generator {generator!r}: use one of {', '.join(GENERATORS)}")
    if np.any(u < 0):
        raise InputError("base-model generators take bias extension with u ≥ 0 mm")
    umax = float(np.max(u))
    spec = ModelSpec(lattice, u_max=umax)
    if generator == "forward":
        pred = Forward(make_recording(lattice, u, np.zeros_like(u)), spec).predict(theta)
        return pred.R, pred.xy
    model = spec.build(theta)
    lev = np.unique(u[u > 0]) / umax
    if generator == "mujoco":
        from ..twin import model_to_spec
        from ..twin.quasistatic import SimStatus, simulate
        sim = simulate(model_to_spec(model), lams=tuple(lev), u_max_mm=umax)
        if sim.status is not SimStatus.SETTLED:
            raise RuntimeError(f"the MuJoCo twin did not settle: {sim.message}")
        Rg, Xg = np.asarray(sim.R, float), np.asarray(sim.main_xy, float)
    else:
        from ..solve.reference import solve_path
        res = solve_path(model, lams=np.concatenate([[0.0], lev]), method="riks", raise_on_failure=True)
        Rg, Xg = np.asarray(res.R, float)[1:], np.asarray(res.main_xy, float)[1:]
    X0 = model.main_positions(model.positions(np.zeros(model.n), 0.0))
    R = np.zeros(len(u))
    xy = np.repeat(X0[None], len(u), axis=0)
    pos = u > 0
    idx = np.searchsorted(lev, u[pos] / umax)
    R[pos], xy[pos] = Rg[idx], Xg[idx]
    return R, xy


def base_recording(lattice, theta, u_mm, *, t_s=None, sigma_R=0.002, sigma_xy=0.05, nodes="pivots",
                   sigma_in_json=True, seed=0, generator="mujoco", prediction=None):
    """A base-model recording with Gaussian noise (σ_R in N, σ_xy in mm; ``nodes``: 'pivots' or 'none').

    ``prediction``: a (R, xy) of :func:`base_prediction` already at hand (replicates share one solve).
    ``sigma_in_json``: False leaves σ out, so the diagnosis estimates it as for a digitised curve.
    """
    R0, X0 = prediction if prediction is not None else base_prediction(lattice, theta, u_mm, generator)
    rng = np.random.default_rng(seed)
    R = R0 + sigma_R * rng.standard_normal(len(R0))
    xy = None
    if nodes != "none":
        xy = np.full(X0.shape, np.nan)
        piv = lattice.pivots
        xy[:, piv] = X0[:, piv] + sigma_xy * rng.standard_normal((len(R0), len(piv), 2))
    sigma = None
    if sigma_in_json:
        sigma = {"R_N": sigma_R, **({"xy_mm": sigma_xy} if xy is not None else {})}
    return make_recording(lattice, np.asarray(u_mm, float), R, xy=xy, t_s=t_s, sigma=sigma,
                          description=f"base-model replicate ({generator})")
