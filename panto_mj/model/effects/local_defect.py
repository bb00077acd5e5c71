"""``local_defect``: one pivot or one fiber segment weaker or stiffer than the rest."""
from __future__ import annotations

import numpy as np

from ...errors import InputError
from ..params import ParamSpec
from .base import Effect, family, replace_family


class LocalDefect(Effect):
    """A stiffness factor at one place.

    Parameters
    ----------
    pivot : int, optional
        Main node number (1-based) of the defective pivot: its shear stiffness s is scaled.
    segment : (int, int), optional
        Main node numbers of a fiber segment: its links' a and joints' b are scaled.
    """

    name = "local_defect"
    params = (ParamSpec("defect_factor", "–", 0.02, 50.0, doc="stiffness factor at the defect (1 = sound)", start=0.7),)

    def __init__(self, pivot=None, segment=None):
        if (pivot is None) == (segment is None):
            raise InputError("local_defect needs exactly one of pivot=k or segment=(n1, n2)")
        self.pivot, self.segment = pivot, None if segment is None else tuple(int(v) for v in segment)
        self.doc = ("one place differs from the rest: the shear stiffness of pivot "
                    f"{pivot} is scaled by a factor" if pivot else
                    f"one place differs from the rest: axial and bending stiffness of segment {segment} "
                    "are scaled by a factor")

    def label(self):
        return f"local_defect@pivot{self.pivot}" if self.pivot else \
            f"local_defect@segment{self.segment[0]}-{self.segment[1]}"

    def _segment_index(self, lat):
        a, b = self.segment[0] - 1, self.segment[1] - 1
        hit = np.flatnonzero(((lat.segments[:, 0] == a) & (lat.segments[:, 1] == b)) |
                             ((lat.segments[:, 0] == b) & (lat.segments[:, 1] == a)))
        if not len(hit):
            raise InputError(f"main nodes {self.segment} are not the ends of one fiber segment")
        return int(hit[0])

    def apply(self, model, theta):
        f = theta["defect_factor"]
        lat = model.lattice
        if self.pivot is not None:
            if self.pivot - 1 not in set(lat.pivots.tolist()):
                raise InputError(f"main node {self.pivot} is not a pivot (pivots: {list(lat.pivots + 1)})")
            i = family(model, "s")
            k = model.families[i].k.copy()
            k[lat.quad_pivot == self.pivot - 1] *= f
            return replace_family(model, i, k=k)
        seg = self._segment_index(lat)
        links = lat.link_segment == seg
        ia = family(model, "a")
        ka = model.families[ia].k.copy()
        ka[links] *= f
        model = replace_family(model, ia, k=ka)
        ib = family(model, "b")
        kb = model.families[ib].k.copy()
        inner = links[lat.bend_links[:, 0]] & links[lat.bend_links[:, 1]]   # joints inside the segment
        kb[inner] *= f
        return replace_family(model, ib, k=kb)

    def where(self, lattice):
        if self.pivot is not None:
            return {"nodes": [self.pivot], "segments": []}
        return {"nodes": list(self.segment), "segments": [list(self.segment)]}


def all_locations(lattice):
    """Every candidate defect: each pivot and each segment."""
    out = [LocalDefect(pivot=int(k) + 1) for k in lattice.pivots]
    out += [LocalDefect(segment=(int(a) + 1, int(b) + 1)) for a, b in lattice.segments]
    return out
