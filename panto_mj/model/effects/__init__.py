"""The library of physics the base model leaves out (see :mod:`panto_mj.model.effects.base`).

Each effect is one small module; :data:`EFFECTS` maps names to factories.
"""
from .base import Effect
from .crossing_friction import CrossingFriction
from .grip_compliance import GripCompliance
from .local_defect import LocalDefect, all_locations
from .nonlinearity import AxialNonlinearity, ShearNonlinearity
from .pivot_compliance import PivotCompliance
from .pivot_friction import PivotFriction
from .pivot_plasticity import PivotPlasticity
from .pivot_viscosity import PivotViscosity
from .shear_locking import ShearLocking

EFFECTS = {cls.name: cls for cls in (PivotViscosity, PivotFriction, PivotPlasticity, PivotCompliance,
                                      GripCompliance, LocalDefect, AxialNonlinearity, ShearNonlinearity,
                                      CrossingFriction, ShearLocking)}

__all__ = ["Effect", "EFFECTS", "all_locations"] + [c.__name__ for c in EFFECTS.values()]
