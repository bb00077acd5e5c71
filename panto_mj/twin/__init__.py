"""Layer 4, the MuJoCo twin: MJCF generation with :class:`mujoco.MjSpec`, reading a twin back,
quasi-static simulation, and the calibration map and check.  May import model, solve and io.

Units of every generated model: length mm, force N, time s (so mass in t),
energy N·mm, angles rad.  Modules: ``options`` (errors, visual and dynamics
options, sizes), ``plan`` (kinematic trees), ``springs`` (Eqs. 1–3 as joint
stiffness and fixed tendons), ``effects`` (MJCF form of the effects
library), ``spec`` (the MjSpec), ``files`` (MJCF at full precision, scene),
``read`` (a twin read back), ``quasistatic``, ``calibrate``; ``joint_dynamics``
(armature and damping from the plan), ``registry`` (the elements a spec was
built with), ``cache`` (compiled ``.mjb`` of large MJCF files), ``batch``
(many stiffness sets through ``mujoco.rollout``); ``inertia`` (mass and damping: the
dynamic modifier of the MJCF) and ``dynamic`` (dynamic runs under a prescribed grip motion u(t)).

The names of the former ``panto_mj.twin`` module are re-exported here.
"""
from .files import to_xml, write_improved_model, write_model, write_scene
from .options import (FORMAT, LAYOUTS, TEXT_NAME, Dynamics, MjcfError, VisualOptions, apply_dynamics,
                      check_size, dof_stiffness, estimate_size)
from .read import Twin, energy_check, qpos_from_positions, read_twin
from .spec import generate, model_to_spec

__all__ = ["LAYOUTS", "MjcfError", "VisualOptions", "Dynamics", "model_to_spec", "generate", "write_model",
           "write_scene", "to_xml", "read_twin", "Twin", "qpos_from_positions", "energy_check",
           "estimate_size", "check_size", "apply_dynamics", "dof_stiffness", "FORMAT", "TEXT_NAME",
           "write_improved_model"]
