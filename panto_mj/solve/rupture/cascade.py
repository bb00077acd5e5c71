"""One rupture event at a fixed grip travel: the cascade of breaks, shared by both solvers.

Shared by the reference path (:mod:`panto_mj.solve.rupture.path`) and the
MuJoCo run (:mod:`panto_mj.twin.rupture`); each passes its own ways to read
the criterion ratios and positions of its current state and to break one
element and settle again at the same u.

The element that crossed inside the located bracket breaks first, even when
the secant step left its ratio a hair below 1 (the event *is* its crossing).
Then, while some intact element's ratio is ≥ 1 in the settled state, the
one with the largest ratio breaks and the state is settled again: one
event, its elements in break order, at most ``max_cascade`` of them.
"""
from __future__ import annotations

from .locate import worst

__all__ = ["cascade"]


def cascade(crit, lattice, first, ratios, positions, model, break_and_settle, max_cascade=10_000):
    """Break elements at one u until no intact element's criterion is exceeded.

    Parameters
    ----------
    crit : list of BoundCriterion
        The rupture criteria (:func:`panto_mj.model.rupture.bound_criteria`).
    lattice : Lattice
        The intact lattice (its numbering names the elements).
    first : (int, int)
        (criterion index, element) of the element that crossed in the bracket.
    ratios : callable
        ``ratios()`` → one array of value / threshold per criterion in the current state
        (−inf for broken elements).
    positions : callable
        ``positions()`` → points (mm) of ``model()`` in the current state.
    model : callable
        ``model()`` → the model as broken so far.
    break_and_settle : callable
        ``break_and_settle(target, element, info)`` breaks one element ('pivot' or 'link') and
        settles at the same u; raises to stop the path.
    max_cascade : int
        Most elements broken in one event.

    Returns
    -------
    list of dict
        The broken elements in break order: kind, index, node/segment, criterion, unit,
        value and threshold (the criterion's unit), ratio (–).
    """
    ci, e = first
    value = ratios()[ci][e]
    elements = []
    while True:
        c = crit[ci]
        info = c.describe_element(lattice, e)
        info.update(criterion=c.criterion, unit=c.unit, value=float(c.measure(model(), positions())[e]),
                    threshold=float(c.thresholds[e]), ratio=float(value))
        elements.append(info)
        break_and_settle(c.target, e, info)
        if len(elements) >= max_cascade:
            return elements
        value, ci, e = worst(ratios())
        if value < 1.0:
            return elements
