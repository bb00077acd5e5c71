"""``pivot_plasticity``: the pivot shear spring yields beyond an angle (permanent set)."""
from __future__ import annotations

import numpy as np

from ..dissipative import PrandtlAngle
from ..params import ParamSpec
from .base import Effect, family


class PivotPlasticity(Effect):
    name = "pivot_plasticity"
    doc = ("pivot torsion yields: the shear spring s acts up to |σ − π/2 − θ_p| = ψ_y (rad), then the "
           "torque stays at s·ψ_y and the pivot takes a permanent set θ_p that remains after unloading")
    params = (ParamSpec("psi_y", "rad", 1e-3, 1.5, doc="yield angle of the pivot shear spring", start=0.25,
                        grid=(0.05, 0.15, 0.4)),)
    stateful = True

    def apply(self, model, theta):
        i = family(model, "s")
        sh = model.families[i]
        n = len(sh.k)
        pl = PrandtlAngle(sh.quads.copy(), sh.rest.copy(), sh.k.copy(), kind="s", owners=sh.owners,
                          x_yield=np.full(n, theta["psi_y"]))
        fams = list(model.families)
        fams[i] = pl
        return model.replace(families=fams)

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
