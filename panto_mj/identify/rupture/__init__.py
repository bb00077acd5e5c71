"""Identification through rupture (layer 5): the forward model of a recording that breaks.

``forward`` (:class:`RuptureForward`: the event-driven reference path on the
envelope of the protocol, mapped onto the samples; branches below the
envelope solved on the sheet as broken).  Estimation of which elements broke
and at which threshold is discovery's (:mod:`panto_mj.discover.rupture`).
"""
from .forward import OPTS, RuptureForward, broken_at, envelope, on_path, state_at

__all__ = ["RuptureForward", "envelope", "on_path", "state_at", "broken_at", "OPTS"]
