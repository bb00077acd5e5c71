"""``pivot_compliance``: the two fiber layers at a pivot shift in-plane against a spring."""
from __future__ import annotations

import dataclasses

import numpy as np

from ..params import ParamSpec
from ..terms import Tie
from .base import Effect, family


class PivotCompliance(Effect):
    name = "pivot_compliance"
    doc = ("the pivots' flexural deformability (neglected in the paper): at every pivot the −45° "
           "fiber layer has its own point, tied to the +45° layer's by an isotropic spring k_p (N/mm); "
           "a camera sees the midpoint")
    params = (ParamSpec("k_pivot", "N/mm", 1e-3, 1e5, doc="in-plane stiffness of a pivot between its layers", start=30.0,
                        grid=(0.05, 0.5, 5.0)),)

    def apply(self, model, theta):
        lat = model.lattice
        piv = lat.pivots
        n0 = len(model.X0)
        new = n0 + np.arange(len(piv))
        remap = np.arange(n0 + len(piv))
        remap[piv] = new                                     # a pivot's −45° layer point
        fam1 = lat.link_family == 1
        fams = list(model.families)
        ia, ib, i_s = family(model, "a"), family(model, "b"), family(model, "s")
        A = fams[ia]
        pairs = A.pairs.copy()
        pairs[fam1] = remap[pairs[fam1]]
        fams[ia] = dataclasses.replace(A, pairs=pairs)
        B = fams[ib]
        quads = B.quads.copy()
        bfam = fam1[lat.bend_links[:, 0]]
        quads[bfam] = remap[quads[bfam]]
        fams[ib] = dataclasses.replace(B, quads=quads)
        for i, f in enumerate(fams):                         # every pivot-angle family (shear and its companions)
            if f.kind in ("s", "v", "f") and len(f.quads) == len(lat.pivot_quads):
                qd = f.quads.copy()
                for half, col in ((0, 0), (1, 2)):            # ray 1 centre = column 0, ray 2 centre = column 2
                    m = fam1[lat.quad_links[:, half]]
                    qd[m, col] = remap[qd[m, col]]
                fams[i] = dataclasses.replace(f, quads=qd)
        X0 = np.vstack([model.X0, model.X0[piv]])
        dof = np.concatenate([model.dof, model.n + np.arange(2 * len(piv))])
        ubar = np.concatenate([model.ubar, np.zeros(2 * len(piv))])
        tie = Tie(np.stack([piv, new], 1), np.zeros((len(piv), 2)), np.full(len(piv), theta["k_pivot"]),
                  kind="p")
        observe = np.stack([np.arange(lat.n_main), np.arange(lat.n_main)], 1)
        observe[piv, 1] = new
        return model.replace(X0=X0, dof=dof, ubar=ubar, families=fams + [tie], observe=observe)

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
