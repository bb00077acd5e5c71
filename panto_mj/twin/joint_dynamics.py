"""Per-joint armature and damping of a twin computed from its plan, before anything is compiled.

:func:`~panto_mj.twin.options.apply_dynamics` derives the armature and
damping of every dof from the stiffness it sees at the reference pose
(:func:`~panto_mj.twin.options.dof_stiffness`: joint stiffness, Σ coef²·k of
the fixed tendons over it, the grip servo gain; dofs with none get the
median of their joint type).  Every quantity of that rule is already known
in the plan, so the spec can carry the final values from the start: building
a twin then needs no extra compile (one compile of a 60×10 twin costs
seconds, most of it in MuJoCo's ``mj_setConst``).  ``tests/test_mjcf_speed.py``
checks the values against ``apply_dynamics`` on the compiled model.
"""
from __future__ import annotations

import numpy as np

from .options import _HINGE, Dynamics

__all__ = ["joint_dynamics", "plan_dof_stiffness"]


def plan_dof_stiffness(plan, kp: float):
    """(joint names, hinge mask, k_d, k_joint, k_tendon) of every joint of ``plan``, in the plan's order.

    k_d is :func:`~panto_mj.twin.options.dof_stiffness` of the compiled twin, computed from the plan
    (N/mm on slides, N·mm/rad on hinges); ``kp``: the grip servo gain, N/mm.
    """
    names, types = [], []
    for b in plan.bodies:
        for jn, jt, _ax, _pos in b.joints:
            names.append(plan.joint_spring[jn][0] if jn in plan.joint_spring else jn)
            types.append(jt)
    index = {n: i for i, n in enumerate(names)}
    rename = {jn: plan.joint_spring[jn][0] for jn in plan.joint_spring}
    kj = np.zeros(len(names))
    for jn, (ename, poly, _off) in plan.joint_spring.items():
        kj[index[ename]] += float(poly[0])
    kt = np.zeros(len(names))
    for _name, coef, poly, _off in plan.tendons:
        for h, c in coef.items():
            kt[index[rename.get(h, h)]] += float(poly[0]) * float(c) ** 2
    ka = np.zeros(len(names))
    grip = index.get(rename.get("grip_x", "grip_x"))
    if grip is not None:
        ka[grip] += abs(float(kp))
    kd = kj + kt + ka
    hinge = np.array([t == _HINGE for t in types], bool)
    for sel in (hinge, ~hinge):
        pos = kd[sel & (kd > 0)]
        kd[sel & (kd <= 0)] = np.median(pos) if len(pos) else 1.0
    return names, hinge, kd, kj, kt


def joint_dynamics(plan, dyn: Dynamics, kp: float) -> dict:
    """``{joint name: (armature, damping)}`` of every joint of ``plan`` (a :class:`~panto_mj.twin.plan._Plan`).

    ``kp``: position gain of the grip actuator on ``grip_x``, N/mm.  Armature in
    t (slides) or t·mm² (hinges), damping in N·s/mm or N·mm·s/rad; the rule is
    :func:`~panto_mj.twin.options.apply_dynamics`'s, written per joint.
    """
    names, _hinge, kd, kj, kt = plan_dof_stiffness(plan, kp)
    index = {n: i for i, n in enumerate(names)}
    grip = index.get(plan.joint_spring["grip_x"][0] if "grip_x" in plan.joint_spring else "grip_x")
    h2 = dyn.timestep_s ** 2
    free = (kj <= 0) & (kt > 0)
    arm = kd * dyn.tau_s ** 2 + free * dyn.root_armature * h2 * kt
    if grip is not None:
        arm[grip] += dyn.grip_armature * h2 * float(kp)
    damp = 2 * dyn.zeta * kd * dyn.tau_s
    return {n: (float(arm[i]), float(damp[i])) for i, n in enumerate(names)}
