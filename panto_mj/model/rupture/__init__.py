"""Rupture of pivots and fibers as a composable model modifier.

``criteria`` (when an element breaks: :class:`PivotRupture` by shear angle
or torque, :class:`FiberRupture` by axial strain or force), ``thresholds``
(uniform, per element, Weibull with a seed), ``breaks`` (applying a break:
stiffnesses zeroed, pivot nodes split into one point per fiber layer) and
``anchor`` (regularising springs for loose fragments).  The event-driven path
is :mod:`panto_mj.solve.rupture.path`.
"""
from .anchor import Anchor, anchor_free_fragments, carries_load, free_fragments
from .breaks import break_elements, extend_positions, split_points
from .criteria import BoundCriterion, FiberRupture, PivotRupture, bound_criteria, with_rupture
from .thresholds import DISTRIBUTIONS, RuptureError, Thresholds

__all__ = ["PivotRupture", "FiberRupture", "BoundCriterion", "bound_criteria", "with_rupture", "Thresholds",
           "RuptureError", "DISTRIBUTIONS", "break_elements", "extend_positions", "split_points", "Anchor",
           "anchor_free_fragments", "free_fragments", "carries_load"]
