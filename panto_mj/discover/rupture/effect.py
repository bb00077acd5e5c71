"""The rupture a diagnosis found: named elements with their own thresholds (a per-element rupture modifier).

:class:`FoundRupture` is the candidate effect ``pivot_rupture`` or
``fiber_rupture`` of :mod:`panto_mj.discover.rupture`: the elements that
broke in the recording, in break order, each with its threshold as a
parameter (``psi_break_1``, ``psi_break_2``, … in rad for pivots on |ψ|;
``eps_break_1``, … (–) for links on axial strain); every other element of the
family is given no threshold (it did not break within the recording; the
largest criterion it reached is a lower bound, reported).  It applies as a
:class:`~panto_mj.model.rupture.PivotRupture`/:class:`~panto_mj.model.rupture.FiberRupture`
with per-element values, so it composes with the other effects like any
modifier (:mod:`panto_mj.model.effects.compose`).

The thresholds are discontinuous parameters (a sample jumps across a drop
when a threshold moves past it): fits hold them fixed
(:func:`fixed_thresholds`) and :mod:`panto_mj.discover.rupture` estimates
them from the drops, with their standard errors in ``info``.
"""
from __future__ import annotations

import numpy as np

from ...model.effects.base import Effect
from ...model.params import ParamSpec
from ...model.rupture import FiberRupture, PivotRupture
from ...model.rupture.criteria import FIBER_CRITERIA, PIVOT_CRITERIA

__all__ = ["FoundRupture", "RUPTURE_NAMES", "fixed_thresholds", "is_rupture", "NEVER"]

RUPTURE_NAMES = ("pivot_rupture", "fiber_rupture")
NEVER = 1e12            # threshold of an element that did not break (criterion's unit)


def is_rupture(effect) -> bool:
    return getattr(getattr(effect, "inner", effect), "name", "") in RUPTURE_NAMES


class FoundRupture(Effect):
    """Elements ``elements`` (indices of ``lattice.pivots`` or ``lattice.links``) break at ``values``.

    Parameters
    ----------
    target : {'pivot', 'link'}
    criterion : str
        'angle' (rad) or 'torque' (N·mm) for pivots, 'strain' (–) or 'force' (N) for links.
    elements : list of int
        The broken elements in break order.
    values : list of float
        Their thresholds, in the criterion's unit.
    info : dict, optional
        What the estimation found (drops, brackets, standard errors, ambiguity), for the report.
    """

    stateful = True

    def __init__(self, target, criterion, elements=(), values=(), info=None):
        self.target, self.criterion = target, criterion
        self.name = "pivot_rupture" if target == "pivot" else "fiber_rupture"
        crit = PIVOT_CRITERIA if target == "pivot" else FIBER_CRITERIA
        pname, unit, lo, hi, _ = crit[criterion]
        self.pname, self.unit = pname, unit
        self.elements = [int(e) for e in elements]
        self.values = [float(v) for v in values]
        self.info = dict(info or {})
        self.doc = (PivotRupture.doc if target == "pivot" else FiberRupture.doc) + \
            f" (criterion {criterion}, one threshold per element that broke)"
        self.params = tuple(ParamSpec(f"{pname}_{k + 1}", unit, lo, hi, start=v,
                                      doc=f"{criterion} threshold of the element that broke {k + 1}"
                                          f"{'st' if k == 0 else 'th'}, {unit}")
                            for k, v in enumerate(self.values))

    def label(self) -> str:
        return self.name

    def thresholds(self, lattice, theta=None) -> np.ndarray:
        n = len(lattice.pivots) if self.target == "pivot" else len(lattice.links)
        t = np.full(n, NEVER)
        for p, e, v in zip(self.params, self.elements, self.values):
            t[e] = float((theta or {}).get(p.name, v))
        return t

    def criterion_effect(self, lattice, theta=None):
        cls = PivotRupture if self.target == "pivot" else FiberRupture
        return cls(self.criterion, distribution="per_element", values=self.thresholds(lattice, theta))

    def apply(self, model, theta):
        return self.criterion_effect(model.lattice, theta).apply(model, theta)

    def where(self, lattice) -> dict:
        if self.target == "pivot":
            return {"nodes": [int(lattice.pivots[e]) + 1 for e in self.elements], "segments": []}
        segs = [[int(v) + 1 for v in lattice.segments[int(lattice.link_segment[e])]] for e in self.elements]
        return {"nodes": sorted({n for s in segs for n in s}), "segments": segs}


def fixed_thresholds(effects) -> dict:
    """{parameter name: value} of every rupture threshold among ``effects`` (held fixed in fits)."""
    out = {}
    for e in effects:
        inner = getattr(e, "inner", e)
        if isinstance(inner, FoundRupture):
            for p, q, v in zip(inner.params, e.params, inner.values):
                out[q.name] = v
    return out
