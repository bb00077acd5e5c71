"""Results of a dynamic MuJoCo run (issue 20): the rows at the motion table's times, energies, CSV, recording."""
from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

from ..solve.dynamics import energy_balance, write_columns
from .read import Twin

__all__ = ["DynTwinStatus", "DynTwinResult"]


class DynTwinStatus(enum.Enum):
    COMPLETED = "completed"
    UNSTABLE = "unstable"         # the state became non-finite: use a smaller --courant


@dataclass
class DynTwinResult:
    """A dynamic MuJoCo run at the motion table's times (n rows).

    ``t_s`` (s), ``u_mm`` (mm: the grip's actual travel), ``R_N`` (N), energies (N·mm)
    ``work``, ``kinetic``, ``stored``, ``dissipated``, ``balance``; ``xy`` (n, n_main, 2)
    main-node positions (mm); ``steps``, ``timestep_s`` (the largest step), ``integrator``,
    ``seconds`` (wall time of the stepping), ``status``, ``message``.
    """

    t_s: np.ndarray
    u_mm: np.ndarray
    R_N: np.ndarray
    work: np.ndarray
    kinetic: np.ndarray
    stored: np.ndarray
    dissipated: np.ndarray
    xy: np.ndarray
    steps: int
    timestep_s: float
    integrator: str
    seconds: float
    status: DynTwinStatus
    message: str = ""
    twin: Twin | None = field(default=None, repr=False)
    X: np.ndarray | None = field(default=None, repr=False)

    @property
    def balance(self) -> np.ndarray:
        """W − (T − T₀) − (V − V₀) − D, N·mm: zero up to the integration error (T₀, V₀ the start's energies)."""
        return energy_balance(self.work, self.kinetic, self.stored, self.dissipated)

    @property
    def ok(self) -> bool:
        return self.status is DynTwinStatus.COMPLETED

    def columns(self) -> dict:
        """CSV columns: t_s, u_mm, R_N first, then the energies (N·mm)."""
        return {"t_s": self.t_s, "u_mm": self.u_mm, "R_N": self.R_N, "T_kinetic_Nmm": self.kinetic,
                "V_stored_Nmm": self.stored, "D_dissipated_Nmm": self.dissipated, "W_grip_Nmm": self.work,
                "balance_Nmm": self.balance}

    def write_csv(self, path) -> None:
        write_columns(path, self.columns())

    def to_recording(self, description: str = ""):
        """A :class:`panto_mj.io.recording.Recording` with ``t_s``, ``specimen.mass`` and the energy columns."""
        from ..io.recording import make_recording
        from .read import twin_test
        from ..model.inertia import Inertia
        test = twin_test(self.twin)
        return make_recording(test.lattice(self.twin.lattice).with_grips("both"), self.u_mm, self.R_N,
                              xy=self.xy, t_s=self.t_s, test=test, mass=Inertia.from_json(self.twin.meta["mass"]),
                              description=description or "MuJoCo dynamic simulation (panto_mj)",
                              extra_columns={"T_kinetic_Nmm": self.kinetic, "V_stored_Nmm": self.stored,
                                             "D_dissipated_Nmm": self.dissipated, "W_grip_Nmm": self.work})
