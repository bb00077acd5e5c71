"""Forward models: what a model predicts for the samples of one recording.

* elastic models are path-independent: the recorded u(t), with its loading,
  unloading and holds, is mapped onto equilibria at the distinct values of u
  (solved by continuation from u = 0 on each side, at the samples themselves
  or on a grid with cubic interpolation for long recordings);
* models with history or rate effects (``ModelSpec.stateful``) are solved
  step by step along the recorded sequence by :mod:`panto_mj.history`.

A warm start (the states of a nearby parameter set) lets a finite-difference
Jacobian cost one or two Newton loops per point.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from .errors import InputError
from .params import ModelSpec
from .solvers import NewtonOptions, Status, newton, newton_path

__all__ = ["Prediction", "Forward", "ForwardError"]


class ForwardError(RuntimeError):
    """The forward model could not be solved for a parameter set."""


@dataclass
class Prediction:
    """Model output at a recording's samples: ``R`` (n,) in N, ``xy`` (n, n_main, 2) in mm."""

    R: np.ndarray
    xy: np.ndarray
    states: object = None      # solver states, for warm starts
    extra: dict = None         # other model outputs per sample (energies, N·mm)


class Forward:
    """Predicts one recording from parameter values.

    Parameters
    ----------
    recording : Recording
        Gives u (mm), t (s, optional) and the lattice.
    spec : ModelSpec, optional
        Defaults to the base model with u_max = the recording's largest |u|.
    max_points : int
        Distinct u values solved exactly up to this number; beyond, a grid of
        this many points per side with cubic interpolation.
    """

    def __init__(self, recording, spec: ModelSpec | None = None, max_points: int = 40):
        self.rec = recording
        u = np.asarray(recording.u_mm, float)
        umax = float(np.max(np.abs(u))) if len(u) else 0.0
        if not umax > 0:
            raise InputError(f"{_name(recording)}: u_mm never leaves 0; nothing to fit")
        self.spec = spec or ModelSpec(recording.lattice, u_max=umax)
        if self.spec.lattice.spec() != recording.lattice.spec():
            raise InputError(f"{_name(recording)}: specimen {recording.lattice.spec()} differs from the "
                             f"model's {self.spec.lattice.spec()}")
        self.lam = u / self.spec.u_max
        self.max_points = max_points
        self._grid = {}
        for side in (1, -1):
            vals = np.unique(self.lam[self.lam * side > 0] * side)
            if len(vals) == 0:
                continue
            if len(vals) > max_points:
                vals = np.linspace(0, vals.max(), max_points + 1)[1:]
            self._grid[side] = np.concatenate([[0.0], vals]) * side

    def _to_samples(self, side, lams, Rg, Xg, Eg, R, xy, extra):
        """Copy (or, on a coarser grid, interpolate) grid values onto this side's samples, in place."""
        mask = self.lam * side > 0
        x = self.lam[mask] * side
        key = lams * side
        if len(lams) - 1 == len(np.unique(x)) and np.allclose(np.sort(np.unique(x)), key[1:]):
            idx = np.searchsorted(key, x)
            R[mask], xy[mask] = Rg[idx], Xg[idx]
            for k, v in Eg.items():
                extra.setdefault(k, np.zeros(len(self.lam)))[mask] = v[idx]
        else:
            R[mask] = CubicSpline(key, Rg)(x)
            xy[mask] = CubicSpline(key, Xg, axis=0)(x)
            for k, v in Eg.items():
                extra.setdefault(k, np.zeros(len(self.lam)))[mask] = CubicSpline(key, v)(x)

    def predict(self, theta: dict, warm: Prediction | None = None) -> Prediction:
        """Channels at the recording's samples for parameters ``theta`` (dict, units of ModelSpec)."""
        model = self.spec.build(theta)
        if self.spec.stateful:
            from .history import solve_history
            return solve_history(model, self.rec, warm)
        R = np.zeros(len(self.lam))
        xy = np.zeros((len(self.lam), model.lattice.n_main, 2))
        extra = {}
        states = {}
        for side, lams in self._grid.items():
            qs = self._solve(model, lams, None if warm is None else warm.states.get(side))
            states[side] = qs
            evs = [model.evaluate(q, l, hessian=False) for q, l in zip(qs, lams)]
            Rg = np.array([e.R for e in evs])
            Xg = model.main_positions(np.array([model.positions(q, l) for q, l in zip(qs, lams)]))
            Eg = {k: np.array([e.split.get(k, 0.0) for e in evs]) for k in evs[-1].split}
            self._to_samples(side, lams, Rg, Xg, Eg, R, xy, extra)
        zero = self.lam == 0
        if zero.any():
            X0 = model.main_positions(model.positions(np.zeros(model.n), 0.0))
            xy[zero] = X0
        return Prediction(R, xy, states, extra)

    def _solve(self, model, lams, warm):
        if warm is not None and len(warm) == len(lams):
            qs, ok = [], True
            for q0, lam in zip(warm, lams):
                r = newton(model, q0, lam, NewtonOptions(max_iter=8))
                if r.status is not Status.CONVERGED:
                    ok = False
                    break
                qs.append(r.u)
            if ok:
                return qs
        tr = newton_path(model, lams)
        if tr.status is not Status.CONVERGED:
            raise ForwardError(f"no equilibrium path for {_theta_text(model)}: {tr.message}")
        return tr.u


def _theta_text(model):
    m = model.meta
    return (f"a = {m.get('a_N_per_mm', float('nan')):.4g} N/mm, b = {m.get('b_Nmm', float('nan')):.4g} N·mm, "
            f"s = {m.get('s_Nmm', float('nan')):.4g} N·mm, effects {m.get('effects', [])}")


def _name(rec):
    return str(rec.path) if getattr(rec, "path", None) else "recording"
