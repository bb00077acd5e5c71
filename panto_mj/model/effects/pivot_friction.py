"""``pivot_friction``: dry friction in the pivots (a stiff Prandtl element in parallel)."""
from __future__ import annotations

import numpy as np

from ..dissipative import PrandtlAngle
from ..params import ParamSpec
from .base import Effect, family

STICK_RANGE_RAD = 2e-3  # elastic range of the stuck contact, rad (regularises the stick state)


class PivotFriction(Effect):
    name = "pivot_friction"
    doc = ("dry friction in the pivots: a friction torque τ_f (N·mm) resists each quadrant angle's "
           "motion once it slips; rate-independent hysteresis, stuck states hold force in holds")
    params = (ParamSpec("tau_f", "N·mm", 1e-5, 10.0, doc="friction torque per quadrant angle", start=0.005,
                        grid=(0.002, 0.01, 0.05)),)
    stateful = True

    def apply(self, model, theta):
        sh = model.families[family(model, "s")]
        n = len(sh.k)
        tau = theta["tau_f"]
        fr = PrandtlAngle(sh.quads.copy(), sh.rest.copy(), np.full(n, tau / STICK_RANGE_RAD), kind="f",
                          owners=sh.owners, x_yield=np.full(n, STICK_RANGE_RAD))
        return model.replace(families=model.families + [fr])

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
