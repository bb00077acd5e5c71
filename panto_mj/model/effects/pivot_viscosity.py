"""``pivot_viscosity``: a viscous torque c·dψ/dt on every pivot quadrant angle."""
from __future__ import annotations

import numpy as np

from ..dissipative import ViscousAngle
from ..params import ParamSpec
from .base import Effect, family


class PivotViscosity(Effect):
    name = "pivot_viscosity"
    doc = ("rate-dependent pivot torsion: a dashpot c (N·mm·s/rad) in parallel with each pivot's "
           "shear spring; force grows with speed, loops open on unloading, force relaxes in holds")
    # lower bound 1e-6: in a test of milliseconds the relevant c is 1e-5–1e-3 (c/s ≈ 45 µs at c = 1e-4),
    # of the order of the base model's own pivot damping β·s; a bound at 1e-4 missed c = 5e-5
    params = (ParamSpec("c_visc", "N·mm·s/rad", 1e-6, 1e4, doc="pivot viscosity per quadrant angle", start=0.3,
                        grid=(0.1, 1.0, 10.0)),)
    stateful = True
    needs_time = True

    def apply(self, model, theta):
        sh = model.families[family(model, "s")]
        v = ViscousAngle(sh.quads.copy(), np.zeros(len(sh.k)), np.zeros(len(sh.k)), kind="v",
                         owners=sh.owners, c=np.full(len(sh.k), theta["c_visc"]))
        return model.replace(families=model.families + [v])

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
