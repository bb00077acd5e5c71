"""``crossing_friction``: rate-independent friction at the yarn crossings, with its stick range."""
from __future__ import annotations

import numpy as np

from ..dissipative import PrandtlAngle
from ..params import ParamSpec
from .base import Effect, family


class CrossingFriction(Effect):
    """Dry (Coulomb) friction at each crossing, in parallel with the elastic pivot spring.

    Each quadrant angle of a pivot carries a Prandtl element (a stick spring in series with a
    slider): it resists the angle's change with a torque that rises over the stick range ψ_c and then
    stays at the friction torque τ_c whatever the speed (rate-independent; reversing the motion
    unloads it elastically and it slips the other way at −τ_c).  Beside the pivot spring s of seed
    paper Eq. 3 and any law it has (e.g. :class:`~panto_mj.model.effects.ShearLocking`).

    :class:`~panto_mj.model.effects.PivotFriction` is the special case of a fixed stick range
    (2e-3 rad); here the stick range is measured too: in a woven fabric the crossings roll and the
    yarns flatten before they slip, which is the steep initial rise of a bias-extension curve.
    In the MuJoCo twin the element is tendon ``frictionloss`` τ_c (MuJoCo's regularised dry friction,
    which has no stick spring; :mod:`panto_mj.twin.effects`).
    """

    name = "crossing_friction"
    doc = ("rate-independent friction at the crossings: each pivot quadrant angle resists its change with a "
           "torque rising over the stick range ψ_c (rad) to the friction torque τ_c (N·mm), constant while it "
           "slips; in parallel with the pivot shear spring")
    params = (ParamSpec("tau_c", "N·mm", 1e-5, 100.0, doc="friction torque per quadrant angle at a crossing",
                        start=0.01, grid=(0.003, 0.03, 0.3)),
              ParamSpec("psi_c", "rad", 1e-4, 0.5, doc="stick range: angle change over which the friction "
                        "torque builds up before the crossing slips", start=0.01, grid=(0.002, 0.02)))
    stateful = True

    def apply(self, model, theta):
        sh = model.families[family(model, "s")]
        n = len(sh.k)
        tau, psi = float(theta["tau_c"]), float(theta["psi_c"])
        fr = PrandtlAngle(sh.quads.copy(), np.array(getattr(sh, "rest0", sh.rest), float).copy(),
                          np.full(n, tau / psi), kind="f", owners=sh.owners, x_yield=np.full(n, psi))
        return model.replace(families=model.families + [fr])

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
