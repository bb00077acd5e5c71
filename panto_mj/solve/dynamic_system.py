"""The discrete equations of a dynamic model: mass M, damping C = αM + C_β, and one geometry pass that
gives the elastic forces and the Kelvin–Voigt dashpots together (used by :mod:`panto_mj.solve.dynamics`
and its sensitivities).  Units: mm, N, s, t; energies N·mm.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spl

from ..model.damping import KelvinVoigt
from ..model.inertia import Damping
from ..model.mass import mass_matrix
from ..model.terms import Angle, Axial, angle_terms

__all__ = ["_System", "_Ev", "_factor"]

class _System:
    """The discrete equations of one model: mass, damping, assembly helpers."""

    def __init__(self, model):
        self.model = model
        self.M = mass_matrix(model)
        d = model.damping if model.damping is not None else Damping()
        self.alpha, self.beta = float(d.alpha), float(d.beta)
        self.kv = KelvinVoigt(model)
        self.ub = np.asarray(model.ubar, float) * 1.0       # per mm of travel
        m = model.dof >= 0
        self.cfree = np.flatnonzero(m)
        self.dfree = model.dof[m]
        self.diss = [i for i, f in enumerate(model.families) if hasattr(f, "begin_step")]
        self.elastic_diss = [i for i in self.diss if type(model.families[i]).__name__ == "PrandtlAngle"]
        self._setup_fused()

    # ------------------------------------------------------------ one geometry pass for both
    def _setup_fused(self):
        """Families evaluated here from their strain coordinate's gradient and curvature (plain Axial and
        Angle laws), so that the elastic terms and the dashpots share one geometry pass."""
        from ..model.damping import DAMPED_KINDS, _Unit
        fams = self.model.families
        self.kind_ax = [i for i, f in enumerate(fams) if isinstance(f, Axial) and type(f).evaluate is Axial.evaluate]
        self.kind_an = [i for i, f in enumerate(fams) if isinstance(f, Angle) and type(f).evaluate is Angle.evaluate]
        self.other = [i for i in range(len(fams)) if i not in self.kind_ax and i not in self.kind_an]
        self.unit = _Unit()
        self.coords = [f.coords for f in fams]           # the topology does not change during a run
        self.k0 = {}
        for i in self.kind_ax + self.kind_an:
            f = fams[i]
            if f.kind in DAMPED_KINDS:
                self.k0[i] = np.asarray(f.law.terms(np.zeros(len(f.k)), np.asarray(f.k, float))[2], float)

    def evaluate(self, q, lam, xdot, tangent):
        """Elastic terms of the model and the β-dashpots at (q, λ) with point rates ``xdot`` (full, mm/s).

        Returns dict: s (free), R (N), split (N·mm per kind), fb (dashpot forces, full), and with
        ``tangent`` Kdata, Cdata, Ddata in the tangent's pattern (see :class:`~panto_mj.model.damping.KelvinVoigt`).
        """
        m = self.model
        fams = m.families
        X = m.positions(q, lam)
        nf = len(fams)
        g_el, h_el, fb_el, C_el, D_el = [None] * nf, [None] * nf, [None] * nf, [None] * nf, [None] * nf
        split = {}
        beta = self.beta
        V = xdot

        def finish(i, x, G, W, f):
            """From the strain coordinate x, its gradient G (n, m) and curvature W (n, m, m)."""
            e, de, d2e = f.law.terms(x, f.k)
            split[f.kind] = split.get(f.kind, 0.0) + float(np.sum(e))
            g_el[i] = de[:, None] * G
            GG = G[:, :, None] * G[:, None, :] if (tangent or (beta and i in self.k0)) else None
            if tangent:
                h_el[i] = (d2e[:, None, None] * GG + de[:, None, None] * W).reshape(len(x), -1)
            mm = G.shape[1]
            if beta and i in self.k0:
                v = V[self.coords[i]]
                bk = beta * self.k0[i]
                rate = np.einsum("ni,ni->n", G, v)
                fb_el[i] = (bk * rate)[:, None] * G
                if tangent:
                    C_el[i] = (bk[:, None, None] * GG).reshape(len(x), -1)
                    Wv = np.einsum("nij,nj->ni", W, v)                  # curvature of the strain coordinate
                    D_el[i] = (bk[:, None, None] * (G[:, :, None] * Wv[:, None, :]
                                                    + rate[:, None, None] * W)).reshape(len(x), -1)
            else:
                fb_el[i] = np.zeros((len(x), mm))
                if tangent:
                    C_el[i] = D_el[i] = np.zeros((len(x), mm * mm))

        for i in self.kind_ax:
            f = fams[i]
            d = X[f.pairs[:, 1]] - X[f.pairs[:, 0]]
            ell = np.hypot(d[:, 0], d[:, 1])
            n = d / ell[:, None]
            G = np.concatenate([-n, n], axis=1)
            W = None
            if tangent:
                A = (np.eye(2) - n[:, :, None] * n[:, None, :]) / ell[:, None, None]
                W = np.empty((len(ell), 4, 4))
                W[:, :2, :2] = A
                W[:, 2:, 2:] = A
                W[:, :2, 2:] = -A
                W[:, 2:, :2] = -A
            finish(i, ell - f.rest, G, W, f)
        if self.kind_an:
            quads = self._quads if hasattr(self, "_quads") else None
            if quads is None:
                self._quads = quads = np.concatenate([fams[i].quads for i in self.kind_an])
            need_h = tangent
            for i, (x, G, W) in zip(self.kind_an, angle_terms(X, quads, [(fams[i].rest, np.ones(len(fams[i].k)),
                                                                           self.unit) for i in self.kind_an],
                                                               need_h)):
                finish(i, x, G, None if W is None else W.reshape(len(x), 8, 8), fams[i])
        for i in self.other:
            f = fams[i]
            e, g, H = f.evaluate(X, tangent)
            split[f.kind] = split.get(f.kind, 0.0) + float(np.sum(e))
            g_el[i], h_el[i] = g, H
            c = self.coords[i]
            mm = c.shape[1]
            part = self.kv.parts[i]
            if beta and part is not None and part[0] == "tie":
                Ct = beta * part[1].reshape(len(c), mm, mm)
                fb_el[i] = np.einsum("nij,nj->ni", Ct, V[c])
                if tangent:
                    C_el[i], D_el[i] = Ct.reshape(len(c), -1), np.zeros((len(c), mm * mm))
            else:
                fb_el[i] = np.zeros((len(c), mm))
                if tangent:
                    C_el[i] = D_el[i] = np.zeros((len(c), mm * mm))
        gfull = np.bincount(m._gcoords, np.concatenate([g.ravel() for g in g_el]), minlength=m.dof.size)
        out = {"X": X, "split": split, "s": self.to_free(gfull), "R_int": float(self.ub @ gfull),
               "fb": np.bincount(m._gcoords, np.concatenate([g.ravel() for g in fb_el]), minlength=m.dof.size)}
        out["elements"] = dict(g=g_el, fb=fb_el, h=h_el, C=C_el, D=D_el)   # per family, for sensitivities
        if tangent:
            out["Kdata"] = self.assemble(h_el)
            out["Cdata"] = self.assemble(C_el)
            out["Ddata"] = self.assemble(D_el)
        return out

    def full_velocity(self, v, udot):
        x = self.ub * udot
        x[self.cfree] += v[self.dfree]
        return x

    def to_free(self, full):
        return np.bincount(self.dfree, full[self.cfree], minlength=self.model.n)

    def scatter(self, per_family):
        """Full coordinate vector from per-family element vectors (model order)."""
        g = np.concatenate([p.ravel() for p in per_family])
        return np.bincount(self.model._gcoords, g, minlength=self.model.dof.size)

    def assemble(self, per_family):
        """Data (in the tangent's sparsity pattern) of the free-dof matrix of per-family element blocks."""
        P = self.model._pattern
        hv = np.concatenate([h.ravel() for h in per_family])
        return np.bincount(P["inv"], hv[P["qq"]], minlength=P["nnz"])

    def pattern_data(self, A):
        """The entries of a free-dof sparse matrix A at the tangent's pattern positions (A's support ⊂ pattern)."""
        P = self.model._pattern
        A = sp.coo_matrix(A)
        ip, ix = P["indptr"], P["indices"]
        pos = np.empty(A.nnz, np.int64)
        for k, (r, c) in enumerate(zip(A.row, A.col)):
            lo, hi = ip[r], ip[r + 1]
            j = lo + int(np.searchsorted(ix[lo:hi], c))
            if j >= hi or ix[j] != c:
                raise ValueError(f"mass entry ({r}, {c}) outside the tangent's sparsity pattern")
            pos[k] = j
        return np.bincount(pos, A.data, minlength=P["nnz"])

    def matrix(self, data):
        P = self.model._pattern
        n = self.model.n
        return sp.csr_matrix((data, P["indices"], P["indptr"]), shape=(n, n))

    def damping_forces(self, X, xdot, tangent):
        """(f_β full, C_β free, ∂f_β/∂x free) at positions X (points, 2) and rates ẋ (full)."""
        if self.beta == 0:
            return np.zeros(self.model.dof.size), None, None
        parts = self.kv.forces(X, xdot.reshape(-1, 2), self.beta, tangent)
        f = self.scatter([p[0] for p in parts])
        if not tangent:
            return f, None, None
        return f, self.assemble([p[1] for p in parts]), self.assemble([p[2] for p in parts])

    def family_force(self, X):
        """Full-coordinate forces of the dissipative families at X (N), summed."""
        if not self.diss:
            return np.zeros(self.model.dof.size)
        terms = self.model.family_terms(X, False, self.diss)
        g = np.zeros(self.model.dof.size)
        for i, (_, gi, _) in zip(self.diss, terms):
            g += np.bincount(self.model.families[i].coords.ravel(), gi.ravel(), minlength=g.size)
        return g

    def stored(self, split, X):
        """Elastic energy (N·mm): every family but the dissipative ones, plus Prandtl elements' spring."""
        e = sum(split.values())
        if self.diss:
            terms = self.model.family_terms(X, False, self.diss)
            for i, (ei, _, _) in zip(self.diss, terms):
                if i not in self.elastic_diss:
                    e -= float(ei.sum())
        return e


@dataclass
class _Ev:
    """The elastic part of one evaluation: R (N), split (N·mm), s (free forces, N), K (pattern data) or None."""

    R: float
    split: dict
    s: np.ndarray
    K: np.ndarray | None


def _factor(J):
    if J.shape[0] <= 400:
        lu = sla.lu_factor(J.toarray(), check_finite=False)
        return lambda b: sla.lu_solve(lu, b, check_finite=False)
    return spl.splu(J.tocsc()).solve
