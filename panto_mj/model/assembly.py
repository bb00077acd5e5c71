"""The enhanced Piola–Hencky model of a lattice: energy, reaction, tangent.

A :class:`Model` is a list of element families (:mod:`panto_mj.model.terms`) on
points ``X = X0 + λ·u_max·ū + T·q``: ``q`` are the free displacements
(mm), ``ū`` the grip's displacement pattern per mm of machine travel and
``T`` maps each point coordinate to at most one unknown (``dof[c]``, −1 when
prescribed).  Extra physics is a *modifier*: a function that returns a new
Model with families added or replaced, points added, or the dof map changed
(see :mod:`panto_mj.model.effects`); nothing here needs to know about it.

The total potential is the sum of Eqs. (1)–(3) of the seed paper; the
residual s = ∂E/∂q (Eq. 4) and the tangent K = ∂s/∂q (Eq. 6) are assembled
from the element contributions (Eq. 5) without Python loops over elements.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.sparse as sp

from ..errors import InputError
from .lattice import Lattice
from .loading import BIAS, LoadCase
from .laws import Cosine, Quadratic
from .terms import Angle, Axial, angle_terms

__all__ = ["Model", "Stiffness", "build_model", "Evaluation"]


@dataclass(frozen=True)
class Stiffness:
    """The paper's three stiffnesses.

    Parameters
    ----------
    a : float
        Axial stiffness of a link, N/mm (Eq. 2).
    b : float
        Bending stiffness of an elastic joint, N·mm (Eq. 1).
    s : float
        Shear (pivot torsion) stiffness per quadrant angle, N·mm (Eq. 3).
    """

    a: float = 6.5
    b: float = 2.0
    s: float = 2.2

    def __post_init__(self):
        for name in ("a", "b", "s"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"stiffness {name} = {v!r} must be finite and > 0 "
                                 f"({'N/mm' if name == 'a' else 'N·mm'})")

    def as_tuple(self):
        return (self.a, self.b, self.s)


@dataclass
class Evaluation:
    """Everything the model gives at one state (q, λ).

    Attributes: ``E`` total energy (N·mm), ``split`` dict kind → energy
    (N·mm), ``s`` residual ∂E/∂q (N or N·mm), ``K`` tangent (sparse), ``dsdl``
    ∂s/∂λ, ``R`` machine reaction along the test's direction (N; bias
    extension: along x, positive in tension), ``dRdl`` its partial ∂R/∂λ at
    fixed q (N, for load control).
    """

    E: float
    split: dict
    s: np.ndarray
    R: float
    K: sp.csr_matrix | None = None
    dsdl: np.ndarray | None = None
    dRdl: float | None = None


@dataclass(eq=False)
class Model:
    """An assembled discrete model; see the module docstring.

    Parameters
    ----------
    lattice : Lattice
        The sheet the points belong to (first ``lattice.n_nodes`` points).
    X0 : (n, 2) float
        Reference positions of all points, mm.
    families : list
        Element families (:class:`~panto_mj.model.terms.Axial`, :class:`~panto_mj.model.terms.Angle`, …).
    dof : (2n,) int
        Unknown index of each point coordinate, −1 if prescribed.
    ubar : (2n,) float
        Displacement of each coordinate per mm of machine travel (mm/mm).
    u_max : float
        Machine travel at λ = 1, mm.
    meta : dict
        Provenance: stiffnesses and effects applied.
    observe : (n_main, m) int, optional
        Points whose mean is main node k's position as a camera sees it
        (default: point k itself).  A modifier that splits a pivot into two
        layer points sets it to the pair (the format's "midway between the
        two fiber layers").
    inertia : Inertia, optional
        Mass of the sheet (μ g/mm, m_p g; :mod:`panto_mj.model.inertia`), set by the
        dynamics modifier (:func:`panto_mj.model.dynamic.with_dynamics`); None: quasi-static.
    damping : Damping, optional
        α (1/s) and β (s) of the sheet (:mod:`panto_mj.model.damping`); None: undamped.
    """

    lattice: Lattice
    X0: np.ndarray
    families: list
    dof: np.ndarray
    ubar: np.ndarray
    u_max: float = 12.0
    meta: dict = field(default_factory=dict)
    observe: np.ndarray | None = None
    inertia: object = None
    damping: object = None

    # ----------------------------------------------------------- structure
    @property
    def n(self) -> int:
        """Number of unknowns."""
        return int(self.dof.max()) + 1

    def replace(self, **changes) -> "Model":
        """A copy with fields changed (assembly caches are rebuilt)."""
        return dataclasses.replace(self, **changes)

    def positions(self, q, lam):
        """Point positions (n, 2), mm, at free displacements q (mm) and load factor λ."""
        x = self.X0.ravel() + (lam * self.u_max) * self.ubar
        m = self.dof >= 0
        x[m] += q[self.dof[m]]
        return x.reshape(-1, 2)

    def main_positions(self, X):
        """Main-node positions (…, n_main, 2), mm, from point positions X (…, points, 2)."""
        X = np.asarray(X)
        if self.observe is None:
            return X[..., : self.lattice.n_main, :]
        return X[..., self.observe, :].mean(axis=-2)

    def displacements(self, X, lam=None):
        """Inverse of :meth:`positions` for the unknowns: q (mm) from positions X (mm)."""
        q = np.zeros(self.n)
        d = (np.asarray(X, float).ravel() - self.X0.ravel())
        m = self.dof >= 0
        q[self.dof[m]] = d[m]
        return q

    @cached_property
    def _pattern(self):
        """Sparsity pattern and scatter maps of the Hessian, built once."""
        rows, cols = [], []
        for f in self.families:
            c = f.coords
            m = c.shape[1]
            rows.append(np.repeat(c, m, axis=1).ravel())
            cols.append(np.tile(c, (1, m)).ravel())
        rows, cols = np.concatenate(rows), np.concatenate(cols)
        gr, gc = self.dof[rows], self.dof[cols]
        qq = np.flatnonzero((gr >= 0) & (gc >= 0))
        key = gr[qq].astype(np.int64) * self.n + gc[qq]
        ukey, inv = np.unique(key, return_inverse=True)
        r, c = np.divmod(ukey, self.n)
        indptr = np.searchsorted(r, np.arange(self.n + 1))
        coup = np.flatnonzero((gr >= 0) & (self.ubar[cols] != 0))
        pp = np.flatnonzero((self.ubar[rows] != 0) & (self.ubar[cols] != 0))
        return dict(qq=qq, inv=inv, nnz=len(ukey), indices=c.astype(np.int32),
                    indptr=indptr.astype(np.int32), coup=coup,
                    coup_row=gr[coup], coup_w=self.ubar[cols[coup]] * self.u_max,
                    pp=pp, pp_w=self.ubar[rows[pp]] * self.ubar[cols[pp]] * self.u_max)

    @cached_property
    def _gcoords(self):
        c = np.concatenate([f.coords.ravel() for f in self.families])
        return c

    @cached_property
    def _fusable(self):
        """Per family: an angle spring whose ``evaluate`` is Angle's (evaluated together with the others
        by :func:`~panto_mj.model.terms.angle_terms`)."""
        return [isinstance(f, Angle) and type(f).evaluate is Angle.evaluate for f in self.families]

    @cached_property
    def _angles(self):
        """Indices of the fusable families and their stacked quadruples; None with fewer than two."""
        idx = [i for i, ok in enumerate(self._fusable) if ok]
        if len(idx) < 2:
            return None
        return idx, np.concatenate([self.families[i].quads for i in idx])

    # ---------------------------------------------------------- evaluation
    def family_terms(self, X, hessian=True, which=None) -> list:
        """(e, g, H) of the families ``which`` (indices; default all) at point positions X (mm), as each
        family's ``evaluate`` gives them; the angle families among them share one geometry pass."""
        fams = self.families
        if which is None:
            if self._angles is None:
                return [f.evaluate(X, hessian) for f in fams]
            which, (idx, quads) = range(len(fams)), self._angles
        else:
            which = list(which)
            idx = [i for i in which if self._fusable[i]]
            quads = np.concatenate([fams[i].quads for i in idx]) if len(idx) > 1 else None
        together = {}
        if len(idx) > 1:
            together = dict(zip(idx, angle_terms(X, quads, [(fams[i].rest, fams[i].k, fams[i].law) for i in idx],
                                                 hessian)))
        return [together[i] if i in together else fams[i].evaluate(X, hessian) for i in which]

    def evaluate(self, q, lam, hessian=True) -> Evaluation:
        """Energy split, residual, reaction and (optionally) tangent at (q, λ)."""
        X = self.positions(q, lam)
        es, gs, hs = [], [], []
        split = {}
        for f, (e, g, h) in zip(self.families, self.family_terms(X, hessian)):
            split[f.kind] = split.get(f.kind, 0.0) + float(e.sum())
            es.append(e)
            gs.append(g.ravel())
            hs.append(h)
        gfull = np.bincount(self._gcoords, np.concatenate(gs), minlength=self.dof.size)
        m = self.dof >= 0
        s = np.bincount(self.dof[m], gfull[m], minlength=self.n)
        R = float(self.ubar @ gfull)
        ev = Evaluation(E=sum(split.values()), split=split, s=s, R=R)
        if hessian:
            P = self._pattern
            hv = np.concatenate([h.ravel() for h in hs])
            data = np.bincount(P["inv"], hv[P["qq"]], minlength=P["nnz"])
            ev.K = sp.csr_matrix((data, P["indices"], P["indptr"]), shape=(self.n, self.n))
            ev.dsdl = np.bincount(P["coup_row"], hv[P["coup"]] * P["coup_w"], minlength=self.n)
            ev.dRdl = float(hv[P["pp"]] @ P["pp_w"])
        return ev

    def energy_split(self, q, lam) -> dict:
        """Energies by channel, N·mm: {'a': E_a, 'b': E_b, 's': E_s, …}."""
        return self.evaluate(q, lam, hessian=False).split

    def link_energy(self, q, lam) -> np.ndarray:
        """Strain energy per lattice link, N·mm.

        Axial energy goes to its link; every angle spring is shared equally by
        the two links that form its angle (the clamp spring by the one real
        link).  The sum over links is the total energy of the lattice families.
        """
        X = self.positions(q, lam)
        out = np.zeros(len(self.lattice.links))
        for f in self.families:
            if f.owners is None:
                continue
            e = f.evaluate(X, hessian=False)[0]
            own = np.asarray(f.owners)
            np.add.at(out, own[:, 0], 0.5 * e)
            np.add.at(out, own[:, 1], 0.5 * e)
        return out

    # ------------------------------------------------ solver interface
    def residual(self, q, lam):
        """s(q, λ) = ∂E/∂q (Eq. 4)."""
        return self.evaluate(q, lam, hessian=False).s

    def linearize(self, q, lam):
        """(s, K, ∂s/∂λ) at (q, λ) (Eqs. 4, 6)."""
        ev = self.evaluate(q, lam)
        return ev.s, ev.K, ev.dsdl


def build_model(lattice: Lattice, stiffness: Stiffness | tuple = Stiffness(), *,
                u_max: float = 12.0, bending: str = "cosine", test: LoadCase = BIAS) -> Model:
    """The paper's model of a lattice under one test (bias extension by default).

    Parameters
    ----------
    lattice : Lattice
        Sheet geometry (its grips are set to the test's: see :mod:`panto_mj.model.loading`).
    stiffness : Stiffness or (a, b, s)
        a in N/mm, b and s in N·mm.
    u_max : float
        Right-grip travel at λ = 1, mm (12 mm in the paper).
    bending : {'cosine', 'quadratic'}
        'cosine' is b(1 + cos β) of Eq. 1; 'quadratic' is ½bδ², its small-angle form.
    test : LoadCase
        Which points the machine holds and how they move per mm of travel.
    """
    if not isinstance(test, LoadCase):
        raise InputError(f"test = {test!r}: expected a panto_mj.model.loading.LoadCase")
    if not isinstance(stiffness, Stiffness):
        stiffness = Stiffness(*stiffness)
    if bending not in ("cosine", "quadratic"):
        raise InputError(f"bending = {bending!r}: use 'cosine' (Eq. 1) or 'quadratic'")
    if not (np.isfinite(u_max) and u_max != 0):
        raise InputError(f"u_max = {u_max!r} mm must be finite and non-zero")
    lat = test.lattice(lattice)
    X0 = lat.X0
    L = lat.links
    axial = Axial(L, np.full(len(L), lat.link_length_mm), np.full(len(L), stiffness.a),
                  kind="a", owners=np.stack([np.arange(len(L))] * 2, 1))        # Eq. 2
    B = lat.bends
    bend = Angle(np.stack([B[:, 0], B[:, 1], B[:, 1], B[:, 2]], 1), np.zeros(len(B)),
                 np.full(len(B), stiffness.b), Cosine() if bending == "cosine" else Quadratic(),
                 kind="b", owners=lat.bend_links)                                 # Eq. 1
    Q = lat.pivot_quads
    shear = Angle(np.stack([Q[:, 0], Q[:, 1], Q[:, 0], Q[:, 2]], 1), lat.quad_rest,
                  np.full(len(Q), stiffness.s), Quadratic(), kind="s", owners=lat.quad_links)  # Eq. 3, rest α or π − α
    npts = len(X0)
    held, ubar = test.boundary(lat)
    mask = np.ones(npts, bool)
    mask[held] = False
    free = np.flatnonzero(mask)
    dof = -np.ones(2 * npts, dtype=np.int64)
    dof[np.stack([2 * free, 2 * free + 1], 1).ravel()] = np.arange(2 * len(free))
    return Model(lat, X0.copy(), [axial, bend, shear], dof, ubar, float(u_max),
                 meta={"a_N_per_mm": stiffness.a, "b_Nmm": stiffness.b, "s_Nmm": stiffness.s,
                       "bending": bending, "effects": [], "test": test})
