"""Rupture in discovery (layer 6): force drops, the elements that broke, their thresholds, the report.

``drops`` (:func:`detect_drops`: the signature of a break in a recording),
``effect`` (:class:`FoundRupture`: named elements with their own thresholds,
a per-element rupture modifier), ``greedy`` (drop by drop: candidates,
evidence per break, cascades, bounds), ``estimate`` (the candidates
``pivot_rupture``/``fiber_rupture`` of a diagnosis: intact fit, passes,
the whole-curve fit) and ``report`` (the ``rupture`` block of a diagnosis
report).  How a sawtooth is read: docs/guide/rupture.md.
"""
from .drops import K_DROP, Drop, detect_drops, drop_statistics
from .effect import NEVER, RUPTURE_NAMES, FoundRupture, fixed_thresholds, is_rupture
from .estimate import (AMBIGUOUS_DCHI2, CAND_WITHIN, RUPTURE_NFEV, TARGETS, WINDOW, estimate_rupture, has_rupture,
                       rupture_candidates, rupture_task_fit)
from .report import attach_rupture, rupture_report

__all__ = ["Drop", "detect_drops", "drop_statistics", "K_DROP", "FoundRupture", "RUPTURE_NAMES", "NEVER",
           "fixed_thresholds", "is_rupture", "estimate_rupture", "rupture_candidates", "rupture_task_fit",
           "has_rupture", "CAND_WITHIN", "AMBIGUOUS_DCHI2", "WINDOW", "TARGETS", "RUPTURE_NFEV",
           "attach_rupture", "rupture_report"]
