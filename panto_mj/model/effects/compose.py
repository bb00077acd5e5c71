"""Composition of effects: several modifiers on one model (two effects, or one effect at two places).

Effects are applied in a fixed physical order — changes of a family's
stiffness (defects) and of its law first, then replacements of the pivot
spring (plasticity), then elements in parallel with it (friction,
viscosity), then topology changes (grips, pivot layers), which carry every
pivot-angle family along — so the result does not depend on the order in
which a search found them.  A second effect with the same parameter name
(a second defect) gets its parameters suffixed ``_2``, ``_3`` …
"""
from __future__ import annotations

from dataclasses import replace

from ...errors import InputError
from .base import Effect

__all__ = ["Tagged", "compose", "compatible", "ORDER"]

ORDER = ("local_defect", "axial_nonlinearity", "shear_nonlinearity", "shear_locking", "pivot_plasticity",
         "pivot_friction", "crossing_friction", "pivot_viscosity", "grip_compliance", "pivot_compliance")

# pairs that cannot act together: plasticity replaces the pivot spring's law, the locking laws set it
# (and two locking laws are two accounts of one law); pivots and fibers breaking are two accounts of the
# same drops: one rupture per model
INCOMPATIBLE = {frozenset(("pivot_plasticity", "shear_nonlinearity")), frozenset(("pivot_rupture", "fiber_rupture")),
                frozenset(("pivot_plasticity", "shear_locking")), frozenset(("shear_nonlinearity", "shear_locking"))}


class Tagged(Effect):
    """``effect`` with every parameter renamed ``name_tag`` (the same physics at a second place)."""

    def __init__(self, effect, tag):
        self.inner, self.tag = effect, str(tag)
        self.name, self.doc = effect.name, effect.doc
        self.stateful, self.needs_time = effect.stateful, effect.needs_time
        self.params = tuple(replace(p, name=f"{p.name}_{self.tag}") for p in effect.params)

    def apply(self, model, theta):
        th = dict(theta)
        for p, q in zip(self.inner.params, self.params):
            th[p.name] = theta[q.name]
        return self.inner.apply(model, th)

    def where(self, lattice):
        return self.inner.where(lattice)

    def label(self):
        return self.inner.label()


def _untag(e):
    return e.inner if isinstance(e, Tagged) else e


def compatible(effects) -> bool:
    """True when the effects can act on one model (no repeated label, no incompatible pair)."""
    base = [_untag(e) for e in effects]
    labels = [e.label() for e in base]
    if len(set(labels)) != len(labels):
        return False
    names = {e.name for e in base}
    return not any(pair <= names for pair in INCOMPATIBLE)


def compose(effects) -> list:
    """The effects in physical order, duplicated parameter names suffixed (see the module docstring)."""
    base = [_untag(e) for e in effects]
    if not compatible(base):
        raise InputError("effects cannot act together: " + ", ".join(e.label() for e in base) +
                         " (one place twice, or pivot plasticity with the shear locking law)")
    rank = {n: i for i, n in enumerate(ORDER)}
    base.sort(key=lambda e: (rank.get(e.name, len(ORDER)), e.label()))
    out, seen = [], {}
    for e in base:
        names = tuple(p.name for p in e.params)
        count = max((seen.get(n, 0) for n in names), default=0)
        for n in names:
            seen[n] = seen.get(n, 0) + 1
        out.append(Tagged(e, count + 1) if count else e)
    return out
