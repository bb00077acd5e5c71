"""Forward models: what a model predicts for the samples of one recording.

* elastic models are path-independent: the recorded u(t), with its loading,
  unloading and holds, is mapped onto equilibria at the distinct values of u
  (solved by continuation from u = 0 on each side, at the samples themselves
  or on a grid with cubic interpolation for long recordings);
* models with history or rate effects (``ModelSpec.stateful``) are solved
  step by step along the recorded sequence by :mod:`panto_mj.solve.history`.

A warm start (the states of a nearby parameter set) lets a finite-difference
Jacobian cost one or two Newton loops per point.

:meth:`Forward.jacobian` gives the parameter sensitivities dR/dθ and
dxy/dθ without re-solving: at a converged equilibrium s(q, θ) = 0 the
implicit-function theorem gives dq/dθ_j = −K⁻¹ ∂s/∂θ_j (K = ∂s/∂q, Eq. 6 of
the seed paper, factorised once per point and shared by every parameter).
The explicit partials ∂s/∂θ_j and ∂R/∂θ_j are one-sided differences of
element forces of the families that θ_j changes, at the converged q (a
force evaluation, not a solve); dR/dq comes from the element Hessians.
History models propagate the same linearisation increment by increment
(:func:`panto_mj.solve.history.history_jacobian`).  The state sensitivities are
kept on the prediction, so a later ``predict`` seeded with it starts every
Newton solve from the first-order extrapolated states (q + dq/dθ·Δθ).
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from ..errors import InputError
from ..model.loading import BIAS
from ..model.params import ModelSpec
from ..solve.history import history_jacobian, solve_history
from ..solve.prediction import Prediction
from ..solve.sensitivity import REL_STEP, Sensitivity, SensitivityError, _Linearization, _perturbed
from ..solve.solvers import NewtonOptions, Status, newton, newton_path

__all__ = ["Prediction", "Forward", "ForwardError", "Sensitivity", "SensitivityError"]

EXTRAPOLATE_UP_TO = 1.0   # largest parameter change (in fit units: log for log-parameters) extrapolated


class ForwardError(RuntimeError):
    """The forward model could not be solved for a parameter set."""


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
        test = getattr(recording, "test", BIAS)
        self.spec = spec or ModelSpec(recording.lattice, u_max=umax, test=test)
        if self.spec.lattice.spec() != recording.lattice.spec():
            raise InputError(f"{_name(recording)}: specimen {recording.lattice.spec()} differs from the "
                             f"model's {self.spec.lattice.spec()}")
        if self.spec.test != test:
            raise InputError(f"{_name(recording)}: test {test.label()} differs from the "
                             f"model's {self.spec.test.label()}")
        self.lam = u / self.spec.u_max
        self.max_points = max_points
        self._last_tangent = None       # the last prediction jacobian() was computed on (warm starts)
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
        self._grid_to_samples(side, lams, Rg, R)
        self._grid_to_samples(side, lams, Xg, xy)
        for k, v in Eg.items():
            self._grid_to_samples(side, lams, v, extra.setdefault(k, np.zeros(len(self.lam))))

    def _grid_to_samples(self, side, lams, G, out):
        """Grid values G (n_grid, …) onto this side's samples of ``out`` (n, …), in place.

        Exact copy when the grid is the samples' distinct λ, else a cubic spline
        along the grid axis.  Both are linear in G, so sensitivities map the same way.
        """
        mask = self.lam * side > 0
        x = self.lam[mask] * side
        key = lams * side
        if len(lams) - 1 == len(np.unique(x)) and np.allclose(np.sort(np.unique(x)), key[1:]):
            out[mask] = G[np.searchsorted(key, x)]
        else:
            out[mask] = CubicSpline(key, G, axis=0)(x)

    @property
    def analytic_jacobian(self) -> bool:
        """True when :meth:`jacobian` differentiates this object's own :meth:`predict`.

        A subclass that replaces ``predict`` (e.g. the MuJoCo twin) but not
        ``jacobian`` predicts something else: it gets False, and
        :func:`panto_mj.identify.fit.fit` uses finite differences of its solves.
        """
        cls = type(self)
        return cls.predict is Forward.predict or cls.jacobian is not Forward.jacobian

    def jacobian(self, theta: dict, names, base: Prediction | None = None,
                 rel_step: float = REL_STEP) -> Sensitivity:
        """Sensitivities of :meth:`predict` with respect to the parameters ``names``.

        Parameters
        ----------
        theta : dict
            Parameter values (units of ModelSpec: N/mm, N·mm, N·mm·s/rad, rad, …).
        names : list of str
            Parameters to differentiate by (k of them).
        base : Prediction, optional
            ``predict(theta)`` if already at hand (its converged states are
            linearised; no equilibrium is solved again).
        rel_step : float
            Relative step of the force differences (θ_j·rel_step; rel_step for θ_j = 0).

        Returns
        -------
        Sensitivity with dR/dθ (n, k) in N per unit and dxy/dθ (n, n_main, 2, k) in mm per unit.
        ``base.tangent`` is set to (θ, names, dq/dθ of its states): a later
        ``predict(θ', warm=base)`` starts from the extrapolated states.

        Raises
        ------
        SensitivityError
            When a tangent is singular, the model's structure changes with a
            parameter, or ``base`` does not hold what the linearisation needs.
        """
        if not self.analytic_jacobian:
            raise SensitivityError(f"{type(self).__name__} replaces predict(): its sensitivities are not "
                                   "those of the reference solver")
        names = list(names)
        known = {p.name for p in self.spec.params}
        bad = [nm for nm in names if nm not in known]
        if bad:
            raise InputError(f"jacobian: unknown parameter(s) {bad}; the model has {sorted(known)}")
        th = {**self.spec.fixed, **theta}
        if base is None:
            base = self.predict(theta)
        if self.spec.stateful:
            sens = history_jacobian(self.spec, th, names, self.rec, base, rel_step)
            base.tangent = {"theta": th, "names": names, "dstates": sens.states}
            self._last_tangent = base
            return sens
        model = self.spec.build(th)
        lin = _Linearization(model, _perturbed(self.spec, th, names, rel_step, model))
        k = len(names)
        n = len(self.lam)
        dR = np.zeros((n, k))
        dxy = np.zeros((n, model.lattice.n_main, 2, k))
        states = base.states if isinstance(base.states, dict) else {}
        dstates = {}
        for side, lams in self._grid.items():
            qs = states.get(side)
            if qs is None or len(qs) != len(lams):
                raise SensitivityError(f"the base prediction holds no equilibria for the λ grid of side {side:+d}")
            dRg = np.zeros((len(lams), k))
            dXg = np.zeros((len(lams), model.lattice.n_main, 2, k))
            dstates[side] = []
            for g, (q, lam) in enumerate(zip(qs, lams)):
                dRg[g], dXg[g], dQ = lin.equilibrium(q, lam)
                dstates[side].append(dQ)
            self._grid_to_samples(side, lams, dRg, dR)
            self._grid_to_samples(side, lams, dXg, dxy)
        base.tangent = {"theta": th, "names": names, "dstates": dstates}
        self._last_tangent = base
        return Sensitivity(names, dR, dxy, dstates)

    def predict(self, theta: dict, warm: Prediction | None = None, monitor=None) -> Prediction:
        """Channels at the recording's samples for parameters ``theta`` (dict, units of ModelSpec).

        ``warm``, a prediction at nearby parameters, seeds every Newton solve;
        when :meth:`jacobian` has been computed on it, the seeds are its states
        extrapolated to ``theta`` to first order (q + dq/dθ·Δθ).  When ``warm``
        carries no sensitivities (e.g. a trial point the optimiser rejected),
        the last prediction :meth:`jacobian` was computed on is extrapolated
        instead when that is expected to be closer (distance d in the fit's
        coordinates: d_last ≤ :data:`EXTRAPOLATE_UP_TO` and d_last² < d_warm).
        Only the seeds change: the solution is the same to the solver's tolerance.

        ``monitor`` (history models only; ignored by path-independent ones): called after each sample,
        see :func:`panto_mj.solve.history.solve_history` (it may abandon the solve).
        """
        model = self.spec.build(theta)
        warm = self._seed(theta, warm)
        if self.spec.stateful:
            pred = solve_history(model, self.rec, warm, monitor=monitor)
            pred.theta = {**self.spec.fixed, **theta}
            return pred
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
        return Prediction(R, xy, states, extra, theta={**self.spec.fixed, **theta})

    def _seed(self, theta, warm):
        """The warm start for ``theta``: see :meth:`predict`."""
        if warm is None:
            return None
        if getattr(warm, "tangent", None):
            return self._extrapolated(theta, warm)
        last = self._last_tangent
        if last is None or getattr(warm, "theta", None) is None:
            return warm
        d_last = self._distance(theta, last.tangent["theta"])
        if d_last <= EXTRAPOLATE_UP_TO and d_last ** 2 < self._distance(theta, warm.theta):
            return self._extrapolated(theta, last)
        return warm

    def _distance(self, theta, other):
        """Largest parameter change from ``other`` to ``theta`` in the fit's coordinates (log θ or θ)."""
        full = {**self.spec.fixed, **theta}
        d = 0.0
        for p in self.spec.params:
            v0, v1 = float(other[p.name]), float(full[p.name])
            if p.log and v0 > 0 and v1 > 0:
                d = max(d, abs(np.log(v1 / v0)))
            else:
                d = max(d, abs(v1 - v0) / max(abs(v0), 1.0))
        return d

    def _extrapolated(self, theta, warm):
        """``warm`` with its states moved to first order towards ``theta`` (it carries a tangent).

        The change is taken in the fit's coordinates (log θ for log-parameters,
        θ otherwise) and only up to :data:`EXTRAPOLATE_UP_TO` in each; beyond,
        the states are used as they are.
        """
        tg = warm.tangent
        if self._distance(theta, tg["theta"]) > EXTRAPOLATE_UP_TO:
            return warm
        full = {**self.spec.fixed, **theta}
        pspec = {p.name: p for p in self.spec.params}
        step = np.zeros(len(tg["names"]))
        for j, nm in enumerate(tg["names"]):
            v0, v1 = float(tg["theta"][nm]), float(full[nm])
            # dq/dθ·Δθ with Δθ = θ0·Δlog θ for log-parameters: first order in the fit's coordinates
            step[j] = v0 * np.log(v1 / v0) if (pspec[nm].log and v0 > 0 and v1 > 0) else v1 - v0
        D = tg["dstates"]
        if isinstance(warm.states, dict):
            states = {side: [q + d @ step for q, d in zip(qs, D[side])] for side, qs in warm.states.items()}
        else:
            states = [q + d @ step for q, d in zip(warm.states, D)]
        return Prediction(warm.R, warm.xy, states, warm.extra)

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
