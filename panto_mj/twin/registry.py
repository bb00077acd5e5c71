"""The bodies and joints a generator created in a spec, kept beside it.

Listing ``MjSpec.bodies`` or ``MjSpec.joints`` costs MuJoCo 4.0.1 time
proportional to the model per element (2.7 s at 60×10), so the writer of a
full-precision MJCF (:func:`~panto_mj.twin.files.to_xml`) asks here first:
:func:`remember` stores the objects :func:`~panto_mj.twin.spec.model_to_spec`
made, :func:`named` returns them by name when their number still matches the
compiled model, and lists the spec otherwise (edited by hand after generation).
"""
from __future__ import annotations

import weakref

import mujoco

__all__ = ["remember", "named"]

_MADE: "weakref.WeakKeyDictionary[mujoco.MjSpec, dict]" = weakref.WeakKeyDictionary()


def remember(spec: mujoco.MjSpec, bodies: list, joints: list) -> None:
    """Keep the body and joint objects created in ``spec`` (no copy)."""
    _MADE[spec] = {"bodies": bodies, "joints": joints}


def named(spec: mujoco.MjSpec, m: mujoco.MjModel) -> tuple[dict, dict]:
    """``({name: body}, {name: joint})`` of ``spec``; ``m`` is its compiled model (counts check)."""
    made = _MADE.get(spec)
    if made is not None and len(made["bodies"]) == m.nbody - 1 and len(made["joints"]) == m.njnt:
        bodies, joints = made["bodies"], made["joints"]
    else:
        bodies, joints = spec.bodies, spec.joints
    return ({b.name: b for b in bodies if b.name}, {j.name: j for j in joints if j.name})
