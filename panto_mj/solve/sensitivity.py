"""Parameter sensitivities of equilibria: dq/dθ = −K⁻¹ ∂s/∂θ without re-solving.

At a converged equilibrium s(q, θ) = 0 the implicit-function theorem gives
dq/dθ_j = −K⁻¹ ∂s/∂θ_j, with K = ∂s/∂q (seed paper Eq. 6) factorised once
per point and shared by every parameter.  The explicit partials ∂s/∂θ_j
and ∂R/∂θ_j are one-sided differences (relative step :data:`REL_STEP`) of
the element forces of the families θ_j changes, at the converged q — a
force evaluation, not a solve; dR/dq comes from the element Hessians.
Used by :meth:`panto_mj.identify.forward.Forward.jacobian` (elastic grid points) and
:func:`panto_mj.solve.history.history_jacobian` (increment by increment).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.linalg import lapack

from .solvers import SPARSE_ABOVE, factorize

__all__ = ["Sensitivity", "SensitivityError", "REL_STEP"]

REL_STEP = 1e-7   # relative parameter step of the force differences inside a sensitivity pass


class SensitivityError(RuntimeError):
    """Sensitivities could not be computed (callers fall back to finite differences of solves)."""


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

    DENSE_UP_TO = SPARSE_ABOVE   # unknowns; above, family tangents are sparse (CSR) and SuperLU solves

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

    def at(self, model, X, where):
        """At converged positions X (mm): element evaluations, family operators, K⁻¹· and family forces.

        Raises SensitivityError when X is not an equilibrium or K is singular (``where`` names the point).
        """
        evs = model.family_terms(X, True)
        ops = self.operators([e[2] for e in evs])
        solve = _factor(self.total(ops), where)
        forces = [self.force(i, e[1]) for i, e in enumerate(evs)]
        _check_converged(forces, where)
        return evs, ops, solve, forces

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
    against 16 µs; measured); sparse K: :func:`panto_mj.solve.solvers.factorize`.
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
        evs, ops, solve, base = asm.at(m, X, f"λ = {lam:.6g}")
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


