"""One picture of several tests of one material: the last state of each, on one colour scale.

Each source (a recording, a model.xml, a reference path, a History) gives its
final deformed state (λ = 1: the largest |u|), drawn as a panel of
:func:`panto_mj.viz.frames.render_montage` titled with its test; the panels
are stacked in one column and share the strain-energy-density colour scale
(N·mm/mm).
"""
from __future__ import annotations

import numpy as np

from .frames import _vmax, render_montage
from .history import load_history
from .scene import Style

__all__ = ["render_test_montage"]


def render_test_montage(sources, labels=None, width: int = 1280, style: Style = Style(), stiffness=None,
                        progress=None) -> np.ndarray:
    """(H, width, 3) uint8 image: the final state of every source, one panel each.

    Parameters
    ----------
    sources : list
        Recordings, paths of recordings or model.xml, PathResults or Histories.
    labels : list of str, optional
        Panel titles (default: each source's test and lattice).
    stiffness : (a, b, s), optional
        For recordings: the model of the points the camera did not see (N/mm, N·mm, N·mm).
    progress : callable, optional
        ``progress(k, n)`` after each source is loaded.
    """
    states = []
    for k, src in enumerate(sources):
        _, last = load_history(src, frames=1, lambdas=[1.0], stiffness=stiffness)
        states.append(last)
        if progress:
            progress(k + 1, len(sources))
    vmax = max(_vmax(h) for h in states)
    labels = labels or [_label(src, h) for src, h in zip(sources, states)]
    panels = [render_montage(h, width, style, vmax, title=lab) for h, lab in zip(states, labels)]
    return np.concatenate(panels, axis=0)


def _label(src, h) -> str:
    test = getattr(src, "test", None)
    if test is None and hasattr(h, "meta"):
        test = h.meta.get("test")
    kind = test.label() if hasattr(test, "label") else "bias_extension"
    lat = h.lattice
    return f"{kind} · {lat.nx}x{lat.ny} lattice"
