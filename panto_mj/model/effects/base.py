"""What an effect is: a named, documented modifier of a Model, with parameters.

An effect never edits the assembly or the solvers: ``apply(model, theta)``
returns a new :class:`~panto_mj.model.Model` with families added or
replaced (and, for topology changes, points and dofs added).  Subclasses
set ``name``, ``doc``, ``params`` (ParamSpec with units and bounds), and
``stateful`` when the response depends on the loading history or rate.
"""
from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["Effect", "family", "replace_family"]


class Effect:
    """Base class; see the module docstring."""

    name: str = "effect"
    doc: str = ""
    params: tuple = ()
    stateful: bool = False
    needs_time: bool = False

    def apply(self, model, theta):  # pragma: no cover - abstract
        raise NotImplementedError

    def where(self, lattice) -> dict:
        """Where the effect acts: main nodes and segments (shared numbering, 1-based)."""
        return {"nodes": [], "segments": []}

    def label(self) -> str:
        return self.name

    def __repr__(self):
        return f"<effect {self.label()}>"


def family(model, kind, cls=None):
    """Index of the first family of ``kind`` (and class name ``cls``)."""
    for i, f in enumerate(model.families):
        if f.kind == kind and (cls is None or type(f).__name__ == cls):
            return i
    raise KeyError(f"model has no family of kind {kind!r}")


def replace_family(model, i, **changes):
    """A model whose family ``i`` has fields changed (arrays copied)."""
    fams = list(model.families)
    fams[i] = dataclasses.replace(fams[i], **{k: (np.array(v) if isinstance(v, np.ndarray) else v)
                                              for k, v in changes.items()})
    return model.replace(families=fams)
