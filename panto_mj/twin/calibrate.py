"""The calibration map back from a MuJoCo twin to the model's stiffnesses, and the twin check.

:func:`read_stiffness` reads every spring of an MJCF of the :mod:`panto_mj.twin`
form — generated, or edited by hand — and returns the per-element stiffness of
each family, the recovered paper parameters a (N/mm), b and s (N·mm), and the
elements that break uniformity, named in the shared numbering
(``shared/recording-format.md``): main node k, segment (n1, n2).
:func:`twin_to_model` rebuilds the :class:`~panto_mj.model.Model` those
stiffnesses describe, and :func:`check` runs MuJoCo and the reference solver on
it and compares the reaction R (N) and the node positions (mm).
"""
from __future__ import annotations
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

import numpy as np

from .describe import UNIFORM_RTOL, Deviation, Stiffnesses, describe_element, read_stiffness, twin_to_model

__all__ = ["Deviation", "Stiffnesses", "read_stiffness", "twin_to_model", "describe_element",
           "CheckReport", "check", "UNIFORM_RTOL"]


@dataclass
class CheckReport:
    """Result of :func:`check`.

    Attributes
    ----------
    stiffness : Stiffnesses
    lam : (n,) load factors compared.
    R_mj, R_ref : (n,) reactions, N.
    max_R_rel : float
        max |R_mj − R_ref| / |R_ref(λ_end)| over λ ≥ lam_min.
    max_xy_mm : float
        Largest main-node position error, mm (λ ≥ lam_min).
    max_gap_mm : float
        Largest distance between copies of a shared point, mm.
    tol_R_rel, tol_xy_mm, tol_gap_mm : float
        Tolerances.
    passed : bool
    sim_status, ref_status : str
    wall_mj_s, wall_ref_s : float
        Wall times, s.
    steps : int
        MuJoCo steps.
    """

    stiffness: Stiffnesses
    lam: np.ndarray
    R_mj: np.ndarray
    R_ref: np.ndarray
    max_R_rel: float
    max_xy_mm: float
    max_gap_mm: float
    tol_R_rel: float
    tol_xy_mm: float
    tol_gap_mm: float
    passed: bool
    sim_status: str
    ref_status: str
    wall_mj_s: float
    wall_ref_s: float
    steps: int
    messages: list = field(default_factory=list)

    def to_dict(self) -> dict:
        st = self.stiffness
        return {
            "model": str(st.twin.path) if st.twin.path else None,
            "specimen": st.twin.lattice.spec(),
            "a_N_per_mm": st.a, "b_Nmm": st.b, "s_Nmm": st.s,
            "uniform": st.uniform,
            "deviations": [{"family": d.family, "kind": d.kind, "element": d.element, "carrier": d.carrier,
                            "name": d.name, "k": d.k, "k_common": d.k_common, "ratio": d.ratio,
                            "element_description": d.what, "note": d.note} for d in st.deviations],
            "lam": self.lam.tolist(), "R_mujoco_N": self.R_mj.tolist(), "R_reference_N": self.R_ref.tolist(),
            "max_R_rel": self.max_R_rel, "max_xy_mm": self.max_xy_mm, "max_gap_mm": self.max_gap_mm,
            "tolerances": {"R_rel": self.tol_R_rel, "xy_mm": self.tol_xy_mm, "gap_mm": self.tol_gap_mm},
            "passed": self.passed, "mujoco_status": self.sim_status, "reference_status": self.ref_status,
            "wall_mujoco_s": self.wall_mj_s, "wall_reference_s": self.wall_ref_s, "mujoco_steps": self.steps,
            "messages": self.messages,
        }

    def summary(self) -> str:
        st = self.stiffness
        lines = [f"recovered a = {st.a:.10g} N/mm, b = {st.b:.10g} N·mm, s = {st.s:.10g} N·mm"]
        if st.uniform:
            lines.append("uniform: every element of each family has the same stiffness")
        else:
            lines.append(f"NOT uniform: {len(st.deviations)} element(s) differ:")
            lines += [f"  - {d}" for d in st.deviations[:20]]
            if len(st.deviations) > 20:
                lines.append(f"  … and {len(st.deviations) - 20} more")
        ok = lambda v, t: "ok" if v <= t else "FAIL"
        lines += [
            f"MuJoCo ({self.sim_status}, {self.steps} steps, {self.wall_mj_s:.3f} s) vs reference "
            f"({self.ref_status}, {self.wall_ref_s:.3f} s) at {len(self.lam)} points:",
            f"  max |R_mj − R_ref| / R_ref(end) = {self.max_R_rel:.3e}  (tol {self.tol_R_rel:g}) "
            f"{ok(self.max_R_rel, self.tol_R_rel)}",
            f"  max node position error        = {self.max_xy_mm:.3e} mm (tol {self.tol_xy_mm:g} mm) "
            f"{ok(self.max_xy_mm, self.tol_xy_mm)}",
            f"  max loop gap                   = {self.max_gap_mm:.3e} mm (tol {self.tol_gap_mm:g} mm) "
            f"{ok(self.max_gap_mm, self.tol_gap_mm)}",
            "PASS" if self.passed else "FAIL"]
        lines += self.messages
        return "\n".join(lines)


def check(source, *, points: int = 20, lam_min: float = 0.1, tol_R_rel: float = 1e-4,
          tol_xy_mm: float = 0.01, tol_gap_mm: float = 1e-3, sim_options=None,
          reference_method: str = "newton") -> CheckReport:
    """Recover a, b, s from a twin, run MuJoCo and the reference solver, compare.

    Parameters
    ----------
    source : MJCF path, XML string, MjSpec, MjModel or Twin
    points : int
        Load increments up to λ = 1.
    lam_min : float
        Compare only λ ≥ lam_min (R is tiny near λ = 0).
    tol_R_rel : float
        Tolerance on max |R_mj − R_ref| / R_ref(λ = 1).
    tol_xy_mm, tol_gap_mm : float
        Tolerances on main-node position error and on loop gaps, mm.
    sim_options : :class:`~panto_mj.twin.quasistatic.SimOptions`, optional
    reference_method : {'newton', 'riks'}
        Reference solver (falls back to 'riks' if Newton fails).
    """
    from .quasistatic import SimOptions, simulate
    from ..solve.reference import solve_path

    model, st = twin_to_model(source)
    opts = sim_options or SimOptions()
    opts = dataclasses.replace(opts, points=points, lams=None)
    t = time.perf_counter()
    ref = solve_path(model, points=points, method=reference_method)
    if not ref.ok and reference_method == "newton":
        ref = solve_path(model, points=points, method="riks")
    wall_ref = time.perf_counter() - t
    sim = simulate(st.twin, opts)
    lam = sim.lam
    # reference on the simulation's grid (λ = k/points, k ≥ 1)
    rl = np.asarray(ref.lam)
    idx = [int(np.argmin(np.abs(rl - l))) for l in lam]
    have = np.array([abs(rl[i] - l) < 1e-9 for i, l in zip(idx, lam)])
    R_ref = np.where(have, np.asarray(ref.R)[idx], np.nan)
    Xr = np.asarray(ref.main_xy)[idx]
    sel = (lam >= lam_min - 1e-12) & have & np.isfinite(sim.R)
    msgs = []
    if not ref.ok:
        msgs.append(f"reference solver: {ref.message}")
    if not sim.ok:
        msgs.append(f"MuJoCo: {sim.message}")
    scale = abs(R_ref[have][-1]) if have.any() else np.nan
    if sel.any() and scale > 0:
        dR = float(np.max(np.abs(sim.R[sel] - R_ref[sel])) / scale)
        dX = float(np.nanmax(np.abs(sim.main_xy[sel] - Xr[sel])))
    else:
        dR = dX = float("inf")
        msgs.append("no load point could be compared (reference or simulation failed)")
    gap = float(np.nanmax(sim.gap_mm)) if np.isfinite(sim.gap_mm).any() else float("inf")
    passed = bool(dR <= tol_R_rel and dX <= tol_xy_mm and gap <= tol_gap_mm and sim.ok and ref.ok)
    return CheckReport(st, lam, sim.R, R_ref, dR, dX, gap, tol_R_rel, tol_xy_mm, tol_gap_mm, passed,
                       sim.status.value, ref.status.value, sim.wall_s, wall_ref, sim.steps, msgs)
