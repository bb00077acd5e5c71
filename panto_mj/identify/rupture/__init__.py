"""Identification through rupture (layer 5): forward models of a recording that breaks.

``forward`` (:class:`RuptureForward`: the event-driven reference path on the
envelope of the protocol, mapped onto the samples; branches below the
envelope solved on the sheet as broken) and ``prescribed``
(:class:`PrescribedBreaks`: the same with the elements broken at given u,
smooth in the elastic parameters: the whole-curve fit of a sawtooth).
Estimation of which elements broke and at which threshold is discovery's
(:mod:`panto_mj.discover.rupture`).
"""
from .forward import OPTS, RuptureForward, broken_at, envelope, on_path, state_at
from .prescribed import PrescribedBreaks

__all__ = ["RuptureForward", "PrescribedBreaks", "envelope", "on_path", "state_at", "broken_at", "OPTS"]
