"""Rupture criteria: when a pivot or a fiber link breaks.

* :class:`PivotRupture` — a pivot breaks when its shear angle |ψ| (criterion
  ``'angle'``, rad; ψ = σ − π/2 of Eq. 3 for each of its quadrant angles σ,
  the largest over its quadrants) or its shear torque |∂e/∂ψ| (``'torque'``,
  N·mm, the torque of the quadrant spring, e.g. s·|ψ| with Eq. 3) reaches
  the pivot's threshold.  After the break the two fibers that crossed there
  are no longer joined (:mod:`panto_mj.model.rupture.breaks`).
* :class:`FiberRupture` — a link breaks when its axial strain (ℓ − ℓ₀)/ℓ₀
  (``'strain'``, –) or its axial force ∂e/∂ℓ (``'force'``, N; a(ℓ − ℓ₀)
  with Eq. 2) reaches the link's threshold.  Tension only: a compressed
  link never breaks.

Both are effects (:class:`~panto_mj.model.effects.base.Effect`): ``apply``
binds the thresholds to the model's elements and records the bound
criterion in ``model.meta['rupture']``; the event-driven path solver
(:mod:`panto_mj.solve.rupture.path`) reads it.  Elements are numbered as the
lattice numbers them: pivots in the order of ``lattice.pivots`` (main nodes
in the shared numbering), links in the order of ``lattice.links``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..effects.base import Effect
from ..params import ParamSpec
from ..terms import Angle, Axial
from .thresholds import RuptureError, Thresholds

__all__ = ["PivotRupture", "FiberRupture", "BoundCriterion", "bound_criteria", "with_rupture",
           "PIVOT_CRITERIA", "FIBER_CRITERIA"]

PIVOT_CRITERIA = {"angle": ("psi_break", "rad", 1e-3, 1.5, 0.3),
                  "torque": ("tau_break", "N·mm", 1e-6, 1e3, 0.5)}
FIBER_CRITERIA = {"strain": ("eps_break", "–", 1e-5, 2.0, 0.05),
                  "force": ("f_break", "N", 1e-6, 1e4, 1.0)}


def shear_family(model):
    """Index of the pivot shear family (kind 's', one angle per quadrant of ``lattice.pivot_quads``)."""
    nq = len(model.lattice.pivot_quads)
    for i, f in enumerate(model.families):
        if f.kind == "s" and isinstance(f, Angle) and len(f.quads) == nq:
            return i
    raise RuptureError("pivot rupture needs the model's pivot shear family (kind 's', Eq. 3), "
                       "which this model does not have")


def axial_family(model):
    """Index of the link axial family (kind 'a', one spring per lattice link, Eq. 2)."""
    nl = len(model.lattice.links)
    for i, f in enumerate(model.families):
        if f.kind == "a" and isinstance(f, Axial) and len(f.pairs) == nl:
            return i
    raise RuptureError("fiber rupture needs the model's link axial family (kind 'a', Eq. 2), "
                       "which this model does not have")


@dataclass
class BoundCriterion:
    """A criterion with one threshold per element of a model.

    Attributes: ``target`` 'pivot' or 'link'; ``criterion`` its name;
    ``unit``; ``thresholds`` (n,) in ``unit``; ``label`` for reports.
    """

    target: str
    criterion: str
    unit: str
    thresholds: np.ndarray
    label: str

    def measure(self, model, X) -> np.ndarray:
        """The criterion's value per element at positions X (mm), in ``unit``."""
        lat = model.lattice
        if self.target == "pivot":
            f = model.families[shear_family(model)]
            q = f.quads
            e1, e2 = X[q[:, 1]] - X[q[:, 0]], X[q[:, 3]] - X[q[:, 2]]
            ang = np.arctan2(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0], (e1 * e2).sum(1))
            if self.criterion == "angle":
                v = np.abs(np.remainder(ang - np.pi / 2 + np.pi, 2 * np.pi) - np.pi)   # |ψ| of Eq. 3
            else:
                v = np.abs(f.law.terms(f.strain(X), f.k)[1])                          # torque of Eq. 3
            out = np.zeros(len(lat.pivots))
            np.maximum.at(out, np.searchsorted(lat.pivots, lat.quad_pivot), v)
            return out
        f = model.families[axial_family(model)]
        x = f.strain(X)
        if self.criterion == "strain":
            return x / f.rest                                                          # (ℓ − ℓ₀)/ℓ₀
        return f.law.terms(x, f.k)[1]                                                  # force of Eq. 2

    def ratio(self, model, X) -> np.ndarray:
        """measure / threshold per element (≥ 1: the element breaks)."""
        return self.measure(model, X) / self.thresholds

    def describe_element(self, lattice, e) -> dict:
        """Where element e is, in the shared numbering (1-based main nodes)."""
        if self.target == "pivot":
            node = int(lattice.pivots[e]) + 1
            return {"kind": "pivot", "index": int(e), "node": node, "nodes": [node], "segment": None}
        seg = int(lattice.link_segment[e])
        a, b = (int(v) + 1 for v in lattice.segments[seg])
        along = int(e - np.flatnonzero(lattice.link_segment == seg)[0]) + 1
        return {"kind": "link", "index": int(e), "node": None, "nodes": [a, b], "segment": [a, b],
                "link_in_segment": along}


class _Rupture(Effect):
    target = ""
    CRITERIA: dict = {}
    stateful = True

    def __init__(self, criterion, threshold=None, distribution="uniform", values=None, modulus=10.0, seed=0):
        if criterion not in self.CRITERIA:
            raise RuptureError(f"{self.name} criterion = {criterion!r}: use one of {', '.join(self.CRITERIA)}")
        pname, unit, lo, hi, start = self.CRITERIA[criterion]
        self.criterion, self.unit, self.pname = criterion, unit, pname
        self.threshold = threshold
        if distribution == "per_element":
            self.thr = Thresholds("per_element", values=values)
            self.params = ()
        else:
            if values is not None:
                raise RuptureError(f"values=… are per-element thresholds: use distribution='per_element' "
                                   f"(got distribution={distribution!r})")
            if threshold is not None:
                Thresholds(distribution, scale=threshold, modulus=modulus, seed=seed)   # validate now
            self.thr = None
            self.dist, self.modulus, self.seed = distribution, modulus, seed
            self.params = (ParamSpec(pname, unit, lo, hi, doc=f"{self.name} threshold "
                                     f"({'Weibull scale' if distribution == 'weibull' else 'value'})",
                                     start=start),)

    def thresholds(self, theta=None) -> Thresholds:
        if self.thr is not None:
            return self.thr
        scale = (theta or {}).get(self.pname, self.threshold)
        if scale is None:
            raise RuptureError(f"{self.name}: no threshold given (threshold=… or parameter {self.pname}, "
                               f"{self.unit})")
        return Thresholds(self.dist, scale=scale, modulus=self.modulus, seed=self.seed)

    def _count(self, lattice):  # pragma: no cover - overridden
        raise NotImplementedError

    def bind(self, model, theta=None) -> BoundCriterion:
        thr = self.thresholds(theta)
        n = self._count(model.lattice)
        (shear_family if self.target == "pivot" else axial_family)(model)        # has the family?
        what = "pivots" if self.target == "pivot" else "links"
        return BoundCriterion(self.target, self.criterion, self.unit, thr.draw(n, what),
                              f"{self.name} ({self.criterion}, {thr.describe(self.unit)})")

    def apply(self, model, theta):
        meta = dict(model.meta)
        meta["rupture"] = list(meta.get("rupture", [])) + [self.bind(model, theta)]
        return model.replace(meta=meta)


class PivotRupture(_Rupture):
    """Pivots break at a shear angle |ψ| (rad) or shear torque (N·mm); see the module docstring.

    Parameters
    ----------
    criterion : {'angle', 'torque'}
    threshold : float, optional
        Break value (uniform) or Weibull scale: rad for 'angle', N·mm for 'torque'.
    distribution : {'uniform', 'per_element', 'weibull'}
    values : sequence, optional
        Per-pivot thresholds (order of ``lattice.pivots``), same unit.
    modulus, seed : Weibull modulus (–) and seed.
    """

    name = "pivot_rupture"
    doc = ("pivots break: when a pivot's shear angle |ψ| (or torque) reaches its threshold the two "
           "fibers crossing there separate and its shear springs are gone")
    target = "pivot"
    CRITERIA = PIVOT_CRITERIA

    def _count(self, lattice):
        return len(lattice.pivots)

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}


class FiberRupture(_Rupture):
    """Links break at an axial strain (–) or axial force (N), in tension; see the module docstring.

    Parameters as :class:`PivotRupture`, with criterion {'strain', 'force'}
    and per-link ``values`` (order of ``lattice.links``).
    """

    name = "fiber_rupture"
    doc = ("fibers break: when a link's axial strain (or force) reaches its threshold its axial spring "
           "and the bending springs that need it are gone, and the fiber ends are free")
    target = "link"
    CRITERIA = FIBER_CRITERIA

    def _count(self, lattice):
        return len(lattice.links)

    def where(self, lattice):
        return {"nodes": [], "segments": [[int(a) + 1, int(b) + 1] for a, b in lattice.segments]}


def bound_criteria(model) -> list:
    """The rupture criteria bound to ``model`` (``meta['rupture']``), empty if none."""
    return list(model.meta.get("rupture", []))


def with_rupture(model, *criteria, theta=None):
    """``model`` with the given :class:`PivotRupture`/:class:`FiberRupture` criteria bound."""
    for c in criteria:
        if not isinstance(c, _Rupture):
            raise RuptureError(f"with_rupture takes PivotRupture or FiberRupture criteria, got {c!r}")
        model = c.apply(model, theta or {})
    return model
