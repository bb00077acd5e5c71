"""Layer 1, the model: the enhanced Piola–Hencky lattice of the seed paper and what modifies it.

Holds the lattice geometry and numbering (``lattice``), spring laws (``laws``),
element families (``terms``), the assembled model with energy, gradient and
Hessian (``assembly``, Eqs. 1–3), Eq. 16 estimates (``estimates``), parameter
specs (``params``), dissipative elements (``dissipative``) and the effects
library (``effects``: model modifiers).  Imports nothing of panto_mj but
:mod:`panto_mj.errors`.

``from panto_mj.model import build_model, Model, Stiffness`` keeps working as
before the re-layout.
"""
from .assembly import Evaluation, Model, Stiffness, build_model

__all__ = ["Model", "Stiffness", "build_model", "Evaluation"]
