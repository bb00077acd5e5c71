"""``grip_compliance``: a series spring between the machine's displacement and the clamped ends."""
from __future__ import annotations

import numpy as np

from ..params import ParamSpec
from ..terms import Tie
from .base import Effect


class GripCompliance(Effect):
    name = "grip_compliance"
    doc = ("the grips are not rigid: the right grip (all the fiber ends and directions it clamps) "
           "moves as one body along x, tied to the machine's displacement u by a spring k_g (N/mm) "
           "that stands for both grips in series")
    params = (ParamSpec("k_grip", "N/mm", 1e-3, 1e4, doc="series stiffness of the grips", start=5.0,
                        grid=(0.1, 1.0, 10.0)),)

    def apply(self, model, theta):
        lat = model.lattice
        grip = lat.right_grip
        X0 = np.vstack([model.X0, model.X0[grip[0]]])          # the machine's point, at the grip's place
        mpt = len(X0) - 1
        dof = np.concatenate([model.dof, [-1, -1]])
        ubar = np.concatenate([model.ubar, [1.0, 0.0]])
        g = model.n                                            # new unknown: grip x-travel, mm
        dof[2 * grip] = g
        ubar[2 * grip] = 0.0
        tie = Tie(np.array([[mpt, grip[0]]]), np.zeros((1, 2)), np.array([theta["k_grip"]]), kind="g")
        return model.replace(X0=X0, dof=dof, ubar=ubar, families=model.families + [tie])

    def where(self, lattice):
        nodes = [int(k) + 1 for k in np.flatnonzero(lattice.main_ij[:, 0] == lattice.nx)]
        return {"nodes": nodes, "segments": []}
