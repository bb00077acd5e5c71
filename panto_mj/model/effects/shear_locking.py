"""``shear_locking``: the pivot shear stiffness rises steeply as the crossing angle approaches a jam angle."""
from __future__ import annotations

from ..laws import Jam
from ..params import ParamSpec
from .base import Effect, family, replace_family


class ShearLocking(Effect):
    """Shear locking of a woven fabric (or of a pantographic sheet whose beams come into contact).

    The pivot shear law of seed paper Eq. 3 becomes :class:`~panto_mj.model.laws.Jam`: torque
    s·ψ/(1 − (ψ/ψ_j)²), ψ = σ − π/2 in rad, the quadratic law s·ψ at small angles and a barrier at
    the jam angle ψ_j.  One parameter, like :class:`~panto_mj.model.effects.ShearNonlinearity`
    (the quartic law is this law's Taylor series to ψ⁴ with κ = 1/ψ_j²), but the shape of a
    locking rise: stiffness that grows without bound near ψ_j rather than as ψ².
    """

    name = "shear_locking"
    doc = ("the pivot shear law locks at a jam angle: torque = s·ψ/(1 − (ψ/ψ_j)²), ψ = σ − π/2 in rad; "
           "stiffness s at small angles, rising without bound as |ψ| approaches the jam angle ψ_j (rad)")
    params = (ParamSpec("psi_jam", "rad", 0.05, 3.0, doc="jam angle of the pivot shear law (crossing angle change "
                        "at which the shear stiffness diverges)", start=1.0, grid=(0.5, 1.0, 1.6)),)

    def apply(self, model, theta):
        return replace_family(model, family(model, "s"), law=Jam(x_jam=float(theta["psi_jam"])))

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
