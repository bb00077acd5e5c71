"""Forward models: what a model predicts for the samples of one recording.

* elastic models are path-independent: the recorded u(t), with its loading,
  unloading and holds, is mapped onto equilibria at the distinct values of u
  (solved by continuation from u = 0 on each side, at the samples themselves
  or on a grid with cubic interpolation for long recordings);
* models with history or rate effects (``ModelSpec.stateful``) are solved
  step by step along the recorded sequence by :mod:`panto_mj.history`.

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
(:func:`panto_mj.history.history_jacobian`).  The state sensitivities are
kept on the prediction, so a later ``predict`` seeded with it starts every
Newton solve from the first-order extrapolated states (q + dq/dθ·Δθ).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.interpolate import CubicSpline
from scipy.linalg import lapack

from .errors import InputError
from .params import ModelSpec
from .solvers import NewtonOptions, Status, factorize, newton, newton_path

__all__ = ["Prediction", "Forward", "ForwardError", "Sensitivity", "SensitivityError"]

REL_STEP = 1e-7   # relative parameter step of the force differences inside a sensitivity pass
EXTRAPOLATE_UP_TO = 1.0   # largest parameter change (in fit units: log for log-parameters) extrapolated


class ForwardError(RuntimeError):
    """The forward model could not be solved for a parameter set."""


class SensitivityError(RuntimeError):
    """Sensitivities could not be computed (callers fall back to finite differences of solves)."""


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


@dataclass
class Sensitivity:
    """Derivatives of a :class:`Prediction` with respect to parameters ``names`` (θ units).

    ``R`` (n, k): dR/dθ_j, N per unit of θ_j; ``xy`` (n, n_main, 2, k):
    dxy/dθ_j, mm per unit of θ_j.
    """

    names: list
    R: np.ndarray
    xy: np.ndarray
    states: object = None      # d(states)/dθ: per sample (n_unknowns, k) arrays, or per grid side a list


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
        :func:`panto_mj.fit.fit` uses finite differences of its solves.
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
            from .history import history_jacobian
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

    def predict(self, theta: dict, warm: Prediction | None = None) -> Prediction:
        """Channels at the recording's samples for parameters ``theta`` (dict, units of ModelSpec).

        ``warm``, a prediction at nearby parameters, seeds every Newton solve;
        when :meth:`jacobian` has been computed on it, the seeds are its states
        extrapolated to ``theta`` to first order (q + dq/dθ·Δθ).  When ``warm``
        carries no sensitivities (e.g. a trial point the optimiser rejected),
        the last prediction :meth:`jacobian` was computed on is extrapolated
        instead when that is expected to be closer (distance d in the fit's
        coordinates: d_last ≤ :data:`EXTRAPOLATE_UP_TO` and d_last² < d_warm).
        Only the seeds change: the solution is the same to the solver's tolerance.
        """
        model = self.spec.build(theta)
        warm = self._seed(theta, warm)
        if self.spec.stateful:
            from .history import solve_history
            pred = solve_history(model, self.rec, warm)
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


# ------------------------------------------------------------------ sensitivities
def _same(a, b) -> bool:
    """Structural equality of two family objects (dataclasses of arrays, laws and scalars)."""
    if a is b:
        return True
    if type(a) is not type(b):
        return False
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and bool(np.array_equal(a, b))
    if dataclasses.is_dataclass(a):
        return all(_same(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    try:
        return bool(a == b)
    except (TypeError, ValueError):
        return False


def _geometry_same(m1, m2) -> bool:
    return (m1.u_max == m2.u_max and np.array_equal(m1.X0, m2.X0) and np.array_equal(m1.ubar, m2.ubar)
            and (m1.observe is None) == (m2.observe is None)
            and (m1.observe is None or np.array_equal(m1.observe, m2.observe)))


@dataclass
class _Perturbation:
    """The model at θ + h·e_j and which of its families differ from the base model's."""

    name: str
    h: float              # parameter step, units of the parameter
    model: object
    changed: list         # family indices whose forces depend on θ_j (or on state)
    geometry: bool        # X0, ū, u_max and the observed points equal the base model's


def _perturbed(spec, theta, names, rel_step, base_model, always=()):
    """One :class:`_Perturbation` per parameter; ``always``: family indices treated as changed."""
    out = []
    for name in names:
        v = float(theta[name])
        h = rel_step * (abs(v) if v != 0 else 1.0)
        mj = spec.build({**theta, name: v + h})
        if (mj.n != base_model.n or not np.array_equal(mj.dof, base_model.dof)
                or len(mj.families) != len(base_model.families)
                or any(type(a) is not type(b) for a, b in zip(mj.families, base_model.families))):
            raise SensitivityError(f"the model's structure (unknowns or element families) changes with "
                                   f"{name}: no linearisation about a common state")
        geo = _geometry_same(mj, base_model)
        changed = [i for i, (f, fj) in enumerate(zip(base_model.families, mj.families))
                   if not geo or i in always or not _same(f, fj)]
        out.append(_Perturbation(name, h, mj, changed, geo))
    return out


class _Assembly:
    """Scatter maps of one model's element families (shared by its perturbed copies).

    The assembly is that of :meth:`panto_mj.model.Model.evaluate`: residual
    s = Σ_e Tᵀ g_e (Eq. 5), reaction R = ū·Σ_e g_e, tangent K = Σ_e Tᵀ H_e T
    (Eq. 6), kept here family by family.
    """

    DENSE_UP_TO = 600   # unknowns; above, family tangents are sparse (CSR)

    def __init__(self, model):
        self.n = n = model.n
        self.dof = model.dof
        self.free = model.dof >= 0
        self.maps = []
        for f in model.families:
            c = f.coords
            d = model.dof[c]
            ok = d >= 0
            ne, m = d.shape
            idx = np.flatnonzero(ok.ravel())
            ub = model.ubar[c]
            pair = (ok[:, :, None] & ok[:, None, :]).ravel()
            rows = np.broadcast_to(d[:, :, None], (ne, m, m)).ravel()[pair]
            cols = np.broadcast_to(d[:, None, :], (ne, m, m)).ravel()[pair]
            rpair = ((ub != 0)[:, :, None] & ok[:, None, :]).ravel()          # ∂R/∂q: ū-weighted rows
            rw = np.broadcast_to(ub[:, :, None], (ne, m, m)).ravel()[rpair]
            rcol = np.broadcast_to(d[:, None, :], (ne, m, m)).ravel()[rpair]
            ridx = np.flatnonzero(ub.ravel())
            self.maps.append(dict(idx=idx, row=d.ravel()[idx], ridx=ridx, rval=ub.ravel()[ridx], pair=pair,
                                  rows=rows, cols=cols,
                                  key=rows.astype(np.int64) * n + cols, rpair=rpair, rw=rw, rcol=rcol))

    def force(self, i, g):
        """Residual (n,) and reaction (N) of family ``i`` from its element gradients g (ne, m)."""
        mp = self.maps[i]
        g = g.ravel()
        return np.bincount(mp["row"], g[mp["idx"]], minlength=self.n), float(g[mp["ridx"]] @ mp["rval"])

    def operators(self, Hs):
        """Per family (K_f, r_f) from element Hessians: tangent K_f (n, n) and r_f = ∂R_f/∂q (n,).

        K_f is dense up to :attr:`DENSE_UP_TO` unknowns, else CSR; r_f·V is the
        first-order change of the family's grip reaction (N) for unknown changes V.
        """
        out = []
        n = self.n
        for H, mp in zip(Hs, self.maps):
            h = H.ravel()
            if n <= self.DENSE_UP_TO:
                Kf = np.bincount(mp["key"], h[mp["pair"]], minlength=n * n).reshape(n, n)
            else:
                Kf = sp.csr_matrix((h[mp["pair"]], (mp["rows"], mp["cols"])), shape=(n, n))
            rf = np.bincount(mp["rcol"], h[mp["rpair"]] * mp["rw"], minlength=n)
            out.append((Kf, rf))
        return out

    @staticmethod
    def total(ops):
        """K = Σ_f K_f."""
        K = ops[0][0]
        for Kf, _ in ops[1:]:
            K = K + Kf
        return K

    def displacements(self, V):
        """Point-position changes (points, 2, k) for unknown changes V (n, k), mm."""
        out = np.zeros((self.dof.size, V.shape[1]))
        out[self.free] = V[self.dof[self.free]]
        return out.reshape(-1, 2, V.shape[1])


def _check_converged(base_forces, where):
    """Refuse to linearise at a point that is not an equilibrium (a base of other parameters)."""
    s = sum(f[0] for f in base_forces)
    scale = max(float(np.max(np.abs(f[0]))) if len(f[0]) else 0.0 for f in base_forces)
    r = float(np.max(np.abs(s))) if len(s) else 0.0
    if not r <= 1e-6 * (1.0 + scale):
        raise SensitivityError(f"max |s| = {r:.3g} N at {where}: the base prediction is not the solution "
                               "for these parameters")


def _factor(K, where):
    """K⁻¹· for (n, k) right-hand sides.

    Dense K: LAPACK getrf/getrs on a Fortran-ordered right-hand side (with
    threaded OpenBLAS on busy cores a C-ordered 86 × 4 solve took 3–8 ms
    against 16 µs; measured); sparse K: :func:`panto_mj.solvers.factorize`.
    """
    if isinstance(K, np.ndarray):
        lu, piv, info = lapack.dgetrf(K)
        if info != 0 or not np.all(np.isfinite(lu)):
            raise SensitivityError(f"singular tangent at {where} (getrf info {info})")

        def solve(B):
            x, info = lapack.dgetrs(lu, piv, np.asfortranarray(B))
            if info != 0 or not np.all(np.isfinite(x)):
                raise SensitivityError(f"singular tangent at {where}: non-finite solution")
            return np.ascontiguousarray(x)
        return solve
    try:
        fac = factorize(K)
    except (RuntimeError, np.linalg.LinAlgError) as exc:
        raise SensitivityError(f"singular tangent at {where}: {exc}") from exc

    def solve_sparse(B):
        x = np.column_stack([fac(np.ascontiguousarray(B[:, j])) for j in range(B.shape[1])])
        if not np.all(np.isfinite(x)):
            raise SensitivityError(f"singular tangent at {where}: non-finite solution")
        return x
    return solve_sparse


def _main_change(model, dX):
    """Main-node position changes (n_main, 2, k) from point changes (points, 2, k), mm."""
    return np.moveaxis(model.main_positions(np.moveaxis(dX, -1, 0)), 0, -1)


class _Linearization:
    """dR/dθ and dxy/dθ at equilibria of one elastic model (no state): see the module docstring."""

    def __init__(self, model, perts):
        self.model, self.perts = model, perts
        self.asm = _Assembly(model)

    def equilibrium(self, q, lam):
        """(dR/dθ (k,), dxy/dθ (n_main, 2, k), dq/dθ (n, k)) at the converged point (q mm, λ)."""
        m, asm, perts = self.model, self.asm, self.perts
        k = len(perts)
        X = m.positions(q, lam)
        evs = [f.evaluate(X, True) for f in m.families]
        ops = asm.operators([e[2] for e in evs])
        solve = _factor(asm.total(ops), f"λ = {lam:.6g}")
        base = [asm.force(i, e[1]) for i, e in enumerate(evs)]
        _check_converged(base, f"λ = {lam:.6g}")
        rhs = np.zeros((m.n, k))
        Rx = np.zeros(k)
        for j, p in enumerate(perts):
            Xj = X if p.geometry else p.model.positions(q, lam)
            for i in p.changed:
                sj, Rj = asm.force(i, p.model.families[i].evaluate(Xj, False)[1])
                rhs[:, j] += (sj - base[i][0]) / p.h
                Rx[j] += (Rj - base[i][1]) / p.h
        dQ = -solve(rhs)
        dR = Rx + sum(rf for _, rf in ops) @ dQ
        dxy = _main_change(m, asm.displacements(dQ))
        for j, p in enumerate(perts):
            if not p.geometry:
                Xj = p.model.positions(q + p.h * dQ[:, j], lam)
                dxy[..., j] = (p.model.main_positions(Xj) - m.main_positions(X)) / p.h
        return dR, dxy, dQ


def _theta_text(model):
    m = model.meta
    return (f"a = {m.get('a_N_per_mm', float('nan')):.4g} N/mm, b = {m.get('b_Nmm', float('nan')):.4g} N·mm, "
            f"s = {m.get('s_Nmm', float('nan')):.4g} N·mm, effects {m.get('effects', [])}")


def _name(rec):
    return str(rec.path) if getattr(rec, "path", None) else "recording"
