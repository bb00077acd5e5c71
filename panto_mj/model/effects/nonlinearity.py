"""``axial_nonlinearity`` and ``shear_nonlinearity``: spring laws beyond quadratic."""
from __future__ import annotations

from ..laws import Exponential, Polynomial
from ..params import ParamSpec
from .base import Effect, family, replace_family


class AxialNonlinearity(Effect):
    name = "axial_nonlinearity"
    doc = ("the axial law stiffens in tension and softens in compression (k2 > 0), or the reverse "
           "(k2 < 0): tangent stiffness a·exp(k2·x), x = ℓ − ℓ0 in mm, k2 in 1/mm")
    params = (ParamSpec("k2_axial", "1/mm", -200.0, 200.0, log=False,
                        doc="relative change of the axial stiffness per mm of stretch", start=0.0,
                        grid=(-3.0, 3.0, 10.0)),)

    def apply(self, model, theta):
        return replace_family(model, family(model, "a"), law=Exponential(c=theta["k2_axial"]))


class ShearNonlinearity(Effect):
    name = "shear_nonlinearity"
    doc = ("the pivot shear law stiffens at large angles (locking): torque = s·ψ·(1 + κ·ψ²), "
           "ψ = σ − π/2 in rad, κ in 1/rad²")
    params = (ParamSpec("kappa_shear", "1/rad²", 1e-3, 1e3, doc="locking coefficient of the pivot shear law", start=0.3,
                        grid=(0.5, 5.0)),)

    def apply(self, model, theta):
        return replace_family(model, family(model, "s"), law=Polynomial(c4=theta["kappa_shear"]))

    def where(self, lattice):
        return {"nodes": [int(k) + 1 for k in lattice.pivots], "segments": []}
