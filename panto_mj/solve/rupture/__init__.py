"""The reference path through rupture (layer 2): displacement control with events located in u.

``path`` (:func:`solve_rupture_path`, the sawtooth as a :class:`RupturePath`),
``locate`` (bracketing an event: secant steps with bisection as safeguard),
``follow`` (:func:`advance`: from one grip travel to the next with a tangent
predictor or a warm start), ``cascade`` (further breaks at the same u, shared with the MuJoCo run) and
``events`` (:class:`RuptureEvent`, CSV/JSON event files).  The criteria and
the break modifier are :mod:`panto_mj.model.rupture`.
"""
from .cascade import cascade
from .follow import advance, predicted
from .events import RuptureEvent, describe, events_path, write_events_csv, write_events_json
from .locate import Probe, secant_point, shrink, worst
from .path import RuptureOptions, RupturePath, solve_rupture_path

__all__ = ["RuptureOptions", "RupturePath", "solve_rupture_path", "RuptureEvent", "describe", "events_path",
           "write_events_csv", "write_events_json", "cascade", "advance", "predicted", "Probe", "secant_point", "shrink", "worst"]
