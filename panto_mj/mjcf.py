"""The MuJoCo twin of a :class:`panto_mj.model.Model`, built with :class:`mujoco.MjSpec`.

Units of every generated model: length mm, force N, time s, so mass is in
tonnes (1 t = 1000 kg, N = t·mm/s²), energy N·mm, angles rad (the compiler
runs with ``angle="radian"``), axial stiffness N/mm, angular stiffness
N·mm/rad.  Mass and inertia matter only for the (quasi-static) dynamics.

Kinematics.  All motion is planar (hinges about z, slides in the plane).
Every point of the discrete model (main nodes, intermediate elastic joints)
is a body — or several bodies where kinematic trees meet, pinned together by
``connect`` equalities.  A link is a body at its far end with two joints: a
hinge about z at its near end (the turning angle of the fiber there) and a
slide along it (its stretch ℓ − ℓ₀).  Trees start on a grip body (left:
fixed; right: an x-slide driven by the position actuator ``grip_drive``) or
on a free planar root (slide x, slide y, hinge z).  Layouts:

* ``star`` (default): one tree per main node holding its half-segments, one
  connect per segment midpoint; shallow trees and short tendons; trees are
  declared in nested-dissection order (separators first) because MuJoCo's
  sparse Newton solver eliminates dofs from the last declared, which keeps
  the Cholesky fill-in of large lattices small;
* ``fiber``: one tree per fiber, connects at the pivots (deep trees);
* ``forest``: one tree per fiber segment.

The clamp points of :mod:`panto_mj.lattice` are sites on the grip bodies.

Energy.  Because the motion is planar, the rotation of any body is the
signed sum of the hinge angles on its path from the world, so every angle
spring of the model (bending, Eq. 1; pivot quadrant, Eq. 3) is a hinge
stiffness when its angle is exactly one hinge (coefficient ±1), and
otherwise a fixed tendon with coefficients ±1 over the hinges of the two
paths.  Every axial spring (Eq. 2) is a slide stiffness.  Spring laws map to
MuJoCo's cubic stiffness polynomial f(x) = k₁x + k₂x² + k₃x³ (energy
k₁x²/2 + k₂x³/3 + k₃x⁴/4; checked by experiment): quadratic → (k, 0, 0),
:class:`~panto_mj.laws.Polynomial` → (k, k·c3, k·c4) — both exact — and the
cosine law k(1 − cos x) → (k, 0, −k/6), its Taylor expansion to x⁴ (energy
error ≤ k·x⁶/720 per joint; 4e-6 of R on the paper specimen).
``mj_energyPos`` is then the model's energy (:func:`energy_check`).

Effects (:mod:`panto_mj.effects`).  :class:`~panto_mj.laws.Exponential`
k(e^{cx} − 1 − cx)/c² → (k, k·c/2, k·c²/6), its Taylor series to x⁴ (energy
error k·c³x⁵/120 + O(x⁶) per element).  Grip compliance (a
:class:`~panto_mj.terms.Tie` from the machine's point to the right grip):
the actuated slide ``grip_x`` moves a body ``grip_machine`` and the grip
body rides on it through a second x-slide named after the tie (``g<f>_0``,
stiffness k_g).  Pivot viscosity (:class:`~panto_mj.dissipative.ViscousAngle`)
and pivot friction (:class:`~panto_mj.dissipative.PrandtlAngle` in parallel,
kind 'f') become fixed tendons ``v<f>_<e>`` / ``f<f>_<e>`` over the same
hinges as the pivot spring, with ``damping`` c or ``frictionloss`` τ_f = k·x_y
and no stiffness (MuJoCo's frictionloss is a regularised dry friction,
without the reference's stick spring; its damping acts on the velocity where
the reference takes backward-Euler increments).  Not expressible, raising
:class:`MjcfError` with what would be needed: plasticity (PrandtlAngle as the
pivot spring: MuJoCo 4.0.1's ``springyield`` flows at a yield that depends on
the time step and damping, measured), pivot compliance (layer points on
their own bodies), any other law or family.

Mapping.  Every spring carrier (joint or tendon) is named after its element,
``<kind><family>_<element>`` (``a0_12`` axial element 12 of family 0,
``b1_7``, ``s2_20``; a trailing ``r`` marks a joint entered with coefficient
−1, which carries (k₁, −k₂, k₃)); bodies are ``N<k>`` for main node k
(shared numbering) and ``P<i>`` for model point i, with ``_c<n>`` for extra
copies; a ``<custom><text name="panto_mj">`` element holds JSON metadata
(lattice, grip travel, families and laws).  :func:`read_twin` reads it all
back from any MJCF of this form; :mod:`panto_mj.calibrate` turns it back
into stiffnesses.  Write files with :func:`write_model` / :func:`to_xml`:
``MjSpec.to_xml`` alone keeps only 6 significant digits.
"""
from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from .lattice import Lattice, LatticeError
from .dissipative import PrandtlAngle, ViscousAngle
from .laws import Cosine, Exponential, Polynomial, Quadratic
from .model import Model, Stiffness, build_model
from .terms import Angle, Axial, Tie

__all__ = ["LAYOUTS", "MjcfError", "VisualOptions", "Dynamics", "model_to_spec", "generate", "write_model",
           "write_scene", "to_xml", "read_twin", "Twin", "qpos_from_positions", "energy_check",
           "estimate_size", "check_size", "apply_dynamics", "dof_stiffness", "FORMAT", "TEXT_NAME"]

FORMAT = "panto-mjcf/1"
LAYOUTS = ("fiber", "forest", "star")
TEXT_NAME = "panto_mj"
_NAME = re.compile(r"^([a-z])(\d+)_(\d+)(r?)$")
_HINGE, _SLIDE = mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE


class MjcfError(ValueError):
    """The MJCF cannot express a model, or a file is not a panto_mj twin; the message says why."""


# --------------------------------------------------------------------------- options
@dataclass(frozen=True)
class VisualOptions:
    """Drawing of the twin (geometry only: contacts are off, masses are tiny).

    Parameters
    ----------
    beam_mm : float
        Side of the square beams, mm; links are capsules of this diameter.
    layer_gap_mm : float
        Distance between the planes of the two fiber families, mm (+45° fibers
        at z = +gap/2, −45° fibers at −gap/2).
    pivot_diameter_mm, pivot_height_mm : float
        Pivot cylinders, mm (paper: 0.9 mm across, 2 mm high).
    density_t_per_mm3 : float
        Density of the geoms, t/mm³ (1e-9 t/mm³ = 1 g/cm³, polyamide).
    """

    beam_mm: float = 1.0
    layer_gap_mm: float = 2.0
    pivot_diameter_mm: float = 0.9
    pivot_height_mm: float = 2.0
    density_t_per_mm3: float = 1.0e-9

    def __post_init__(self):
        for k in ("beam_mm", "layer_gap_mm", "pivot_diameter_mm", "pivot_height_mm", "density_t_per_mm3"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v > 0):
                raise MjcfError(f"visual option {k} = {v!r}: must be a finite number > 0")


@dataclass(frozen=True)
class Dynamics:
    """Heavily damped dynamics of the twin, written into the MJCF and used by the quasi-static driver.

    The ``discrete`` integrator of MuJoCo 4 is implicit in joint, tendon and
    actuator stiffness (effective metric M + hD + h²K), so the model is stable
    at any time step.  Every dof gets armature k·τ² and damping 2ζk·τ from the
    stiffness k it sees (:func:`dof_stiffness`), so all dofs share one time
    scale τ ≪ h and each step is close to a Newton step of the constrained
    energy.

    Parameters
    ----------
    timestep_s : float
        Time step h, s.
    tau_s : float
        Time scale τ of every dof, s.
    zeta : float
        Damping ratio ζ of every dof.
    root_armature : float
        Extra armature root_armature·h²·k on dofs whose stiffness is all in
        tendons (free-root rotations), so the tree-structured part of the
        metric preconditions MuJoCo's iterative metric solve (no warnings).
    grip_armature : float
        Extra armature grip_armature·h²·kp on the grip slide (kp its servo gain).
    constraint_timeconst_s : float
        ``solref`` time constant of the connects, s; small, so that a connect's
        steady-state gap is exactly regulariser × force (see :mod:`panto_mj.quasistatic`).
    solver_iterations : int
        ``opt.iterations`` (also caps the iterative metric solve).
    solver_tolerance : float
        ``opt.tolerance``.
    grip_kp_N_per_mm : float or None
        Position gain of the grip actuator, N/mm (None: 1000 × the largest axial stiffness).
    """

    timestep_s: float = 1.0
    tau_s: float = 3e-5
    zeta: float = 1.0
    root_armature: float = 0.1
    grip_armature: float = 0.0
    constraint_timeconst_s: float = 1e-6
    solver_iterations: int = 200
    solver_tolerance: float = 1e-10
    grip_kp_N_per_mm: float | None = None

    def __post_init__(self):
        for k in ("timestep_s", "tau_s", "constraint_timeconst_s", "solver_tolerance"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v > 0):
                raise MjcfError(f"dynamics {k} = {v!r}: must be a finite number > 0")


def _set_options(o, dyn: Dynamics) -> None:
    """Integrator, solver and flags of ``dyn`` on an ``MjModel.opt`` or an ``MjSpec.option`` (same fields)."""
    o.timestep = dyn.timestep_s
    o.integrator = mujoco.mjtIntegrator.mjINT_DISCRETE
    o.solver = mujoco.mjtSolver.mjSOL_NEWTON
    o.iterations = int(dyn.solver_iterations)
    o.tolerance = dyn.solver_tolerance
    o.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT) | int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)


def apply_dynamics(m: mujoco.MjModel, dyn: Dynamics, grip_dof: int | None = None,
                   grip_act: int | None = None, stiffness=None) -> None:
    """Set integrator, solver, per-dof armature and damping and connect softness of a compiled twin.

    Call :func:`mujoco.mj_setConst` afterwards when the model is already in use
    (armature changes the constants).  ``stiffness``: precomputed
    ``dof_stiffness(m, parts=True)``.
    """
    _set_options(m.opt, dyn)
    kd, kj, kt = stiffness if stiffness is not None else dof_stiffness(m, parts=True)
    h2 = dyn.timestep_s ** 2
    # free-root rotations (no joint spring, stiffness all in tendons) get
    # root_armature·h²·k_tendon, so the tree-structured part of the metric
    # preconditions MuJoCo's iterative metric solve (no warnings); root
    # translations are left light (an armature there slows every global mode)
    free = (kj <= 0) & (kt > 0)
    m.dof_armature[:] = kd * dyn.tau_s ** 2 + free * dyn.root_armature * h2 * kt
    if grip_dof is None:
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "grip_x")
        grip_dof = int(m.jnt_dofadr[jid]) if jid >= 0 else None
    if grip_act is None:
        grip_act = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "grip_drive")
    if grip_dof is not None and grip_act is not None and grip_act >= 0:
        m.dof_armature[grip_dof] += dyn.grip_armature * h2 * float(m.actuator_gainprm[grip_act, 0])
    m.dof_damping[:] = 2 * dyn.zeta * kd * dyn.tau_s
    if m.neq:
        m.eq_solref[:] = [dyn.constraint_timeconst_s, 1.0]
        m.eq_solimp[:, :2] = 0.9999


# --------------------------------------------------------------------------- sizes
def estimate_size(nx: int, ny: int, subdivisions: int) -> dict:
    """Counts and memory of a lattice's twin, from nx, ny and subdivisions alone (nothing is built).

    Main nodes: (nx + 1)(2ny + 1)/2; segments ≈ 2 per main node; MuJoCo dofs
    ≈ 2 per link + 3 per main node.  Memory ≈ 32 MiB + 24 kB per dof (the
    data arena reserved by :func:`model_to_spec`, the compiled model, the
    spec and the Python mapping; 60×10: 11k dofs, 0.26 GB measured).
    """
    nx, ny, subdivisions = int(nx), int(ny), int(subdivisions)
    n_main = ((nx + 1) * (2 * ny + 1) + 1) // 2
    n_seg = 2 * n_main
    n_links = n_seg * subdivisions
    nv = 2 * n_links + 3 * n_main
    return {"n_main": n_main, "n_links": n_links, "nv": nv, "bytes": 32 * 2**20 + 24_000 * nv}


def check_size(nx: int, ny: int, subdivisions: int, limit_bytes: int | None = None) -> dict:
    """Raise :class:`MjcfError` if a twin of this lattice would not fit in memory."""
    est = estimate_size(nx, ny, subdivisions)
    if limit_bytes is None:
        try:
            limit_bytes = int(0.5 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_AVPHYS_PAGES"))
        except (ValueError, OSError, AttributeError):  # pragma: no cover - non-POSIX
            limit_bytes = 8 << 30
    if est["bytes"] > limit_bytes:
        raise MjcfError(
            f"a {nx}x{ny} lattice with {subdivisions} links per segment needs about "
            f"{est['bytes'] / 2**30:.1f} GiB ({est['n_links']} links, {est['nv']} MuJoCo dofs); "
            f"only {limit_bytes / 2**30:.1f} GiB is available: use a smaller --nx/--ny or fewer --subdivisions")
    return est


# --------------------------------------------------------------------------- plan
@dataclass
class _Body:
    name: str
    point: int               # model point at the body origin (-1 for grip bodies)
    parent: int              # body index, -1 = world
    pos: np.ndarray          # reference world position (x, y), mm
    angle: float             # reference world orientation of the body frame, rad
    joints: list = field(default_factory=list)  # (name, type, axis, pos_local)
    link: int = -1           # link carried (drawn) by this body
    family_z: float = 0.0    # z of this body's link capsule, mm


def _ang(v):
    return math.atan2(v[1], v[0])


def _wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


class _Plan:
    """Bodies, joints, springs and equalities of a twin, before any MuJoCo object exists."""

    def __init__(self, model: Model, layout: str, visual: VisualOptions):
        lat = model.lattice
        self.model, self.lat, self.layout = model, lat, layout
        _check_boundary(model)
        X0 = lat.X0
        self.bodies: list[_Body] = []
        self.copies: dict[int, list] = {}          # point -> [(kind, index)], kind 'body'|'site'
        self.link_carrier = -np.ones(len(lat.links), int)
        self.link_slide: dict[int, str] = {}
        self.hinges: list[list] = []               # per body: hinge joint names from the world
        left, right = set(lat.left_grip.tolist()), set(lat.right_grip.tolist())
        self.grip_tie = _grip_tie(model)           # (family, machine point) of grip compliance, or None
        gr = 2 if self.grip_tie else 1             # body index of the right grip
        self.grip_of = {p: 0 for p in left} | {p: gr for p in right}
        self.site_points = {0: [], gr: []}

        cx = lambda pts: np.array([X0[sorted(pts), 0].mean(), 0.0])
        self._add_body(_Body("grip_left", -1, -1, cx(left), 0.0))
        if self.grip_tie:
            # grip compliance: the actuated slide moves the machine's point; the grip body
            # rides on it through a second x-slide, the tie spring k_g
            self._add_body(_Body("grip_machine", -1, -1, cx(right), 0.0,
                                 joints=[("grip_x", _SLIDE, (1, 0, 0), (0, 0, 0))]))
            self._add_body(_Body("grip_right", -1, 1, cx(right), 0.0,
                                 joints=[("grip_tie", _SLIDE, (1, 0, 0), (0, 0, 0))]))
        else:
            self._add_body(_Body("grip_right", -1, -1, cx(right), 0.0,
                                 joints=[("grip_x", _SLIDE, (1, 0, 0), (0, 0, 0))]))
        for g, pts in ((0, sorted(left)), (gr, sorted(right))):
            for p in pts:
                self.site_points[g].append(p)
                self.copies.setdefault(p, []).append(("site", g))

        link_of = {}
        for k, (i, j) in enumerate(lat.links):
            link_of[(int(i), int(j))] = k
            link_of[(int(j), int(i))] = k
        self.link_of = link_of
        dir_z = {}
        for f, nodes in enumerate(lat.fibers):
            d = X0[nodes[-1]] - X0[nodes[0]]
            dir_z[f] = (visual.layer_gap_mm / 2) * (1 if d[0] * d[1] > 0 else -1)

        if layout not in LAYOUTS:
            raise MjcfError(f"layout = {layout!r}: use one of {', '.join(LAYOUTS)}")
        if layout == "star":
            self._stars(dir_z)
        for f, nodes in enumerate(lat.fibers if layout != "star" else ()):
            nodes = [int(n) for n in nodes]
            if layout == "fiber":
                chains = [nodes]
            else:
                main = [m for m, n in enumerate(nodes) if n < lat.n_main]
                chains = [nodes[a:b + 1] for a, b in zip(main[:-1], main[1:])]
            for ch in chains:
                self._chain(ch, dir_z[f])

        # connects between copies of shared points
        self.connects = []
        for p, cps in sorted(self.copies.items()):
            prim = cps[0]
            for c in cps[1:]:
                self.connects.append((p, c, prim))
        self._springs()

    def _stars(self, dir_z):
        """One tree per main node: its half-segments as rays; connects at segment midpoints."""
        lat, X0 = self.lat, self.lat.X0
        rays = {c: [] for c in range(lat.n_main)}
        nsub = lat.subdivisions
        for f, nodes in enumerate(lat.fibers):
            nodes = [int(n) for n in nodes]
            main = [m for m, n in enumerate(nodes) if n < lat.n_main]
            for a, b in zip(main[:-1], main[1:]):
                pts = nodes[a:b + 1]
                mid = max(1, nsub // 2)
                rays[pts[0]].append((pts[:mid + 1], dir_z[f]))
                if len(pts) - 1 > mid:
                    rays[pts[-1]].append((pts[mid:][::-1], dir_z[f]))
        for c in _nd_order(lat):
            if not rays[c]:
                continue
            g = self.grip_of.get(c)
            if g is not None:
                for seq, z in rays[c]:
                    self._grow(seq, None, g, z)
                continue
            (seq1, z1), rest = rays[c][0], rays[c][1:]
            th = _ang(X0[seq1[1]] - X0[c])
            name = self._new_copy(c)
            root = self._add_body(_Body(name, c, -1, X0[c].copy(), th, joints=[
                (f"{name}_x", _SLIDE, (1, 0, 0), (0, 0, 0)),
                (f"{name}_y", _SLIDE, (0, 1, 0), (0, 0, 0)),
                (f"{name}_r", _HINGE, (0, 0, 1), (0, 0, 0))]))
            self._register(c, root)
            # the first ray's first link is rigid with the root: a slide only
            b1 = seq1[1]
            lk = self.link_of[(c, b1)]
            n1 = self._new_copy(b1)
            sl = f"slide_{n1}"
            first = self._add_body(_Body(n1, b1, root, X0[b1].copy(), th,
                                         joints=[(sl, _SLIDE, (1, 0, 0), (0, 0, 0))], link=lk, family_z=z1))
            self._register(b1, first)
            self.link_carrier[lk] = first
            self.link_slide[lk] = sl
            self._grow(seq1[1:], first, None, z1)
            for seq, z in rest:
                self._grow(seq, root, None, z)

    # ------------------------------------------------------------------ bodies
    def _add_body(self, b: _Body) -> int:
        self.bodies.append(b)
        par = self.hinges[b.parent] if b.parent >= 0 else []
        self.hinges.append(par + [j[0] for j in b.joints if j[1] == _HINGE])
        return len(self.bodies) - 1

    def _pname(self, p, copy):
        base = f"N{p + 1}" if p < self.lat.n_main else f"P{p}"
        return base if copy == 0 else f"{base}_c{copy}"

    def _new_copy(self, p):
        cps = self.copies.setdefault(p, [])
        n = sum(1 for c in cps if c[0] == "body") + (1 if cps and cps[0][0] == "site" else 0)
        return self._pname(p, n)

    def _register(self, p, bi):
        self.copies.setdefault(p, []).append(("body", bi))

    def _chain(self, nodes, z):
        X0 = self.lat.X0
        g0, g1 = self.grip_of.get(nodes[0]), self.grip_of.get(nodes[-1])
        if g0 is None and g1 is not None:
            nodes, g0 = nodes[::-1], g1
        if g0 is not None:
            # rooted on a grip: the hinge at the grip node is the clamp spring
            self._grow(nodes, None, g0, z)
            return
        # free chain: root link in the middle, free planar joints
        m = (len(nodes) - 2) // 2
        a, b = nodes[m], nodes[m + 1]
        lk = self.link_of[(a, b)]
        th = _ang(X0[b] - X0[a])
        rname = self._new_copy(b)
        root = self._add_body(_Body(rname, b, -1, X0[b].copy(), th, joints=[
            (f"{rname}_x", _SLIDE, (1, 0, 0), (0, 0, 0)),
            (f"{rname}_y", _SLIDE, (0, 1, 0), (0, 0, 0)),
            (f"{rname}_r", _HINGE, (0, 0, 1), (0, 0, 0))], link=lk, family_z=z))
        self._register(b, root)
        self.link_carrier[lk] = root
        # the near end of the root link: slide back along the link, same orientation
        aname = self._new_copy(a)
        sl = f"slide_{aname}"
        nb = self._add_body(_Body(aname, a, root, X0[a].copy(), th,
                                  joints=[(sl, _SLIDE, (-1, 0, 0), (0, 0, 0))]))
        self._register(a, nb)
        self.link_slide[lk] = sl
        self._grow(nodes[m + 1:], root, None, z)
        self._grow(nodes[:m + 1][::-1], nb, None, z)

    def _grow(self, seq, parent, grip, z):
        """Chain of link bodies along ``seq`` starting from ``parent`` (body at seq[0])."""
        X0 = self.lat.X0
        cur = parent if grip is None else grip
        for a, b in zip(seq[:-1], seq[1:]):
            lk = self.link_of[(a, b)]
            th = _ang(X0[b] - X0[a])
            name = self._new_copy(b)
            ell = float(np.hypot(*(X0[b] - X0[a])))
            hj, sj = f"hinge_{name}", f"slide_{name}"
            bi = self._add_body(_Body(name, b, cur, X0[b].copy(), th, joints=[
                (hj, _HINGE, (0, 0, 1), (-ell, 0, 0)), (sj, _SLIDE, (1, 0, 0), (0, 0, 0))],
                link=lk, family_z=z))
            self._register(b, bi)
            self.link_carrier[lk] = bi
            self.link_slide[lk] = sj
            cur = bi

    # ----------------------------------------------------------------- springs
    def _vector_carrier(self, a, b, where):
        lk = self.link_of.get((int(a), int(b)))
        if lk is not None:
            return int(self.link_carrier[lk])
        ga, gb = self.grip_of.get(int(a)), self.grip_of.get(int(b))
        if ga is not None and ga == gb:
            return ga
        raise MjcfError(f"{where}: the vector from point {a} to point {b} is neither a link nor "
                        f"fixed in one grip, so its angle is no sum of hinges; the MJCF cannot express it")

    def _springs(self):
        model, X0 = self.model, self.lat.X0
        self.joint_spring: dict[str, tuple] = {}   # joint name -> (elem name, poly, springref)
        self.tendons: list[tuple] = []             # (elem name, {joint: coef}, poly, springlength)
        self.families_meta = []
        self.dampers: list[tuple] = []             # (elem name, {joint: coef}, damping, frictionloss)
        cos_used = False
        for fi, fam in enumerate(model.families):
            where = f"family {fi} ({type(fam).__name__}, kind '{getattr(fam, 'kind', '?')}')"
            if isinstance(fam, Tie):
                self._tie(fi, fam, where)
                continue
            if isinstance(fam, PrandtlAngle) and not _parallel(model, fi):
                raise MjcfError(
                    f"{where}: the pivot spring with a slider (plasticity, Huber law, yield angle "
                    f"{float(np.max(fam.x_yield)):.4g} rad) has no MJCF form: MuJoCo 4.0.1's springyield "
                    f"is a yield angle, but its plastic flow depends on the time step and damping "
                    f"(measured: hinge k = 10, springyield 0.1 rad yields at 0.38 N·mm with damping 1 and "
                    f"h = 1 ms, 0.78 with damping 5, 0.58 with h = 0.5 ms), not the rate-independent "
                    f"Prandtl element k·min(|x|, x_y); it would need a rate-independent plastic spring")
            if isinstance(fam, (ViscousAngle, PrandtlAngle)):
                self._dissipative(fi, fam, where)
                continue
            if not isinstance(fam, (Axial, Angle)):
                raise MjcfError(f"{where}: element family {type(fam).__name__} has no MJCF form yet "
                                f"(supported: Axial springs on links, Angle springs between link "
                                f"directions, with Quadratic, Polynomial or Cosine laws)")
            poly, lawmeta = _law_poly(fam.law, where)
            cos_used |= isinstance(fam.law, Cosine)
            k = np.asarray(fam.k, float)
            if isinstance(fam, Axial):
                for e, (i, j) in enumerate(fam.pairs):
                    lk = self.link_of.get((int(i), int(j)))
                    if lk is None:
                        raise MjcfError(f"{where}, element {e}: points {i}-{j} are not a link; "
                                        f"only link springs are supported")
                    ell0 = float(np.hypot(*(X0[j] - X0[i])))
                    off = float(fam.rest[e]) - ell0
                    off = 0.0 if abs(off) < 1e-12 * ell0 else off
                    self._place(f"{fam.kind}{fi}_{e}", {self.link_slide[lk]: 1.0}, k[e] * poly, off)
            elif isinstance(fam, Angle):
                for e, (a, b, c, d) in enumerate(fam.quads):
                    w = f"{where}, element {e}"
                    B1, B2 = self._vector_carrier(a, b, w), self._vector_carrier(c, d, w)
                    coef = {}
                    for h in self.hinges[B2]:
                        coef[h] = coef.get(h, 0.0) + 1.0
                    for h in self.hinges[B1]:
                        coef[h] = coef.get(h, 0.0) - 1.0
                    coef = {h: v for h, v in coef.items() if v != 0.0}
                    if not coef:
                        raise MjcfError(f"{w}: both vectors move rigidly together; the spring stores no energy")
                    e1, e2 = X0[b] - X0[a], X0[d] - X0[c]
                    dref = math.atan2(e1[0] * e2[1] - e1[1] * e2[0], float(e1 @ e2))
                    off = _wrap(float(fam.rest[e]) - dref)
                    off = 0.0 if abs(off) < 1e-12 else off
                    self._place(f"{fam.kind}{fi}_{e}", coef, k[e] * poly, off)
            else:
                raise MjcfError(f"{where}: element family {type(fam).__name__} has no MJCF form "
                                f"(supported: Axial on links, Angle between link directions)")
            self.families_meta.append(dict(index=fi, cls=type(fam).__name__, kind=fam.kind,
                                           n=len(k), **lawmeta, structure=_structure_tag(model, fi)))
        self.cosine = "taylor4" if cos_used else None

    def _angle_coef(self, a, b, c, d, w):
        """Hinge coefficients of the angle from vector a→b to vector c→d."""
        B1, B2 = self._vector_carrier(a, b, w), self._vector_carrier(c, d, w)
        coef = {}
        for h in self.hinges[B2]:
            coef[h] = coef.get(h, 0.0) + 1.0
        for h in self.hinges[B1]:
            coef[h] = coef.get(h, 0.0) - 1.0
        return {h: v for h, v in coef.items() if v != 0.0}

    def _tie(self, fi, fam, where):
        """Grip compliance: the tie is the stiffness of the grip body's slide on the machine's."""
        if self.grip_tie is None or self.grip_tie[0] != fi:
            raise MjcfError(
                f"{where}: a Tie between points {fam.pairs.tolist()[:3]}… has no MJCF form here; only "
                f"grip compliance (one tie from the machine's point to the right grip) is expressed. "
                f"Pivot compliance would need each pivot's −45° layer point as its own body on two slide "
                f"joints (stiffness k_p) under the pivot's tree root, with the −45° links hung from it")
        name = f"{fam.kind}{fi}_0"
        self.joint_spring["grip_tie"] = (name, float(fam.k[0]) * np.array([1.0, 0.0, 0.0]), 0.0)
        self.families_meta.append(dict(index=fi, cls="Tie", kind=fam.kind, n=1, law="Quadratic",
                                       law_params={}, structure="grip_tie",
                                       machine_point=int(self.grip_tie[1])))

    def _dissipative(self, fi, fam, where):
        """Pivot viscosity (tendon damping) and pivot friction (tendon frictionloss).

        Each element becomes a fixed tendon over the same hinges, with the same
        coefficients, as the spring on its angle (a tendon even where the
        spring is a single hinge's stiffness: the quasi-static driver rewrites
        joint damping from the dofs' stiffness, :func:`apply_dynamics`, tendon
        damping it leaves alone).  The tendon's stiffness is 0.

        * :class:`~panto_mj.dissipative.ViscousAngle`: damping c (N·mm·s/rad),
          the torque c·dΔ/dt.  The reference solves it by backward Euler
          (incremental potential ½(c/Δt)(Δ − Δₙ₋₁)²); MuJoCo's damping acts on
          the velocity within its own (implicit) integrator, so the two agree
          as Δt → 0 and for the same time history, not step by step.
        * :class:`~panto_mj.dissipative.PrandtlAngle` in parallel with the pivot
          spring (dry friction, kind 'f'): frictionloss τ_f = k·x_y (N·mm).
          MuJoCo's frictionloss is a *regularised* dry friction (a soft
          constraint on the velocity) without the stick spring k of the
          reference's Prandtl element: a stuck pivot holds its angle through the
          constraint, not through an elastic range x_y.
        """
        visc = isinstance(fam, ViscousAngle)
        for e, (a, b, c, d) in enumerate(fam.quads):
            w = f"{where}, element {e}"
            coef = self._angle_coef(a, b, c, d, w)
            if not coef:
                raise MjcfError(f"{w}: both vectors move rigidly together; the element does nothing")
            if visc:
                self.dampers.append((f"{fam.kind}{fi}_{e}", coef, float(fam.c[e]), 0.0))
            else:
                xy = float(np.broadcast_to(np.asarray(fam.x_yield, float), (len(fam.k),))[e])
                self.dampers.append((f"{fam.kind}{fi}_{e}", coef, 0.0, float(fam.k[e]) * xy))
        meta = {"c": np.asarray(fam.c, float).tolist()} if visc else \
            {"tau_f": (np.asarray(fam.k, float) * np.asarray(fam.x_yield, float)).tolist()}
        self.families_meta.append(dict(index=fi, cls=type(fam).__name__, kind=fam.kind, n=len(fam.quads),
                                       law="damping" if visc else "frictionloss", law_params=meta,
                                       structure=_structure_tag(model=self.model, fi=fi)))

    def _place(self, name, coef, poly, off):
        """Spring on x = Σ coef·q − off: a joint stiffness if one joint, else a fixed tendon.

        A joint entered with coefficient −1 carries (k₁, −k₂, k₃) about −off and
        its name ends in 'r' (reversed), so the law can be read back.
        """
        if len(coef) == 1:
            (j, c), = coef.items()
            if abs(c) == 1.0 and j not in self.joint_spring:
                if c > 0:
                    self.joint_spring[j] = (name, poly, off)
                else:
                    self.joint_spring[j] = (name + "r", poly * np.array([1.0, -1.0, 1.0]), -off)
                return
        self.tendons.append((name, coef, poly, off))


def _nd_order(lat: Lattice) -> list:
    """Main nodes in nested-dissection order, separators first.

    MuJoCo's sparse Newton solver eliminates dofs from the last declared to the
    first, so trees declared first are eliminated last: declaring the
    separators of a recursive bisection of the node grid first keeps the
    Cholesky fill-in of the constraint Hessian small (O(n^1.5) instead of a
    band of width ∝ ny).  Nodes at (i, j) only touch nodes at (i ± 1, j ± 1),
    so one column (or row) of nodes separates the two sides.
    """
    ij = lat.main_ij

    def nd(idx):
        if len(idx) <= 6:
            return list(idx)
        ci, cj = ij[idx, 0], ij[idx, 1]
        axis = 0 if (ci.max() - ci.min()) >= (cj.max() - cj.min()) else 1
        v = ij[idx, axis]
        mid = np.sort(np.unique(v))[len(np.unique(v)) // 2]
        lo, sep, hi = idx[v < mid], idx[v == mid], idx[v > mid]
        if not len(lo) or not len(hi):
            return list(idx)
        return nd(lo) + nd(hi) + list(sep)          # elimination order

    return nd(np.arange(lat.n_main))[::-1]          # declaration order


def _law_poly(law, where):
    if isinstance(law, Quadratic):
        return np.array([1.0, 0.0, 0.0]), {"law": "Quadratic", "law_params": {}}
    if isinstance(law, Polynomial):
        return np.array([1.0, law.c3, law.c4]), {"law": "Polynomial",
                                                 "law_params": {"c3": law.c3, "c4": law.c4}}
    if isinstance(law, Cosine):
        return np.array([1.0, 0.0, -1.0 / 6.0]), {"law": "Cosine", "law_params": {}}
    if isinstance(law, Exponential):
        # k·(exp(cx) − 1 − cx)/c² = k·(x²/2 + c·x³/6 + c²·x⁴/24 + c³·x⁵/120 + …): MuJoCo's energy
        # k1·x²/2 + k2·x³/3 + k3·x⁴/4 matches it to x⁴ with (k, k·c/2, k·c²/6); the truncation
        # error is k·c³·x⁵/120 + O(x⁶) per element (relative (c·x)³/60 of the quadratic energy)
        c = float(law.c)
        return np.array([1.0, c / 2.0, c * c / 6.0]), {"law": "Exponential", "law_params": {"c": c},
                                                       "truncation": "taylor4"}
    raise MjcfError(f"{where}: spring law {law!r} has no MJCF form; MuJoCo's stiffness is a "
                    f"cubic polynomial of the strain (use Quadratic, Polynomial, Cosine or Exponential)")


def _grip_tie(model: Model):
    """(family index, machine point) when ``model`` has the grip-compliance layout, else None."""
    if len(model.X0) != model.lattice.n_nodes + 1:
        return None
    from .effects.grip_compliance import GripCompliance
    ref = GripCompliance().apply(build_model(model.lattice, (1.0, 1.0, 1.0), u_max=model.u_max),
                                 {"k_grip": 1.0})
    if not (np.allclose(model.X0, ref.X0, atol=1e-12) and np.array_equal(model.dof, ref.dof)
            and np.allclose(model.ubar, ref.ubar)):
        return None
    ties = [i for i, f in enumerate(model.families) if isinstance(f, Tie)]
    t = ref.families[-1]
    if len(ties) != 1 or not np.array_equal(model.families[ties[0]].pairs, t.pairs) \
            or np.any(model.families[ties[0]].offset != 0):
        return None
    return ties[0], int(t.pairs[0, 0])


def _parallel(model: Model, fi: int) -> bool:
    """True when family fi (a dissipative angle family) acts beside another spring on the same angles."""
    f = model.families[fi]
    return any(j != fi and isinstance(g, Angle) and not isinstance(g, (ViscousAngle, PrandtlAngle))
               and g.quads.shape == f.quads.shape and np.array_equal(g.quads, f.quads)
               for j, g in enumerate(model.families))


def _check_boundary(model: Model):
    lat = model.lattice
    if _grip_tie(model) is not None:
        return
    ref = build_model(lat, (1.0, 1.0, 1.0), u_max=model.u_max)
    if any(isinstance(f, Tie) for f in model.families) and len(model.X0) > lat.n_nodes:
        kinds = sorted({f.kind for f in model.families if isinstance(f, Tie)})
        raise MjcfError(f"Tie families of kind {kinds} on {len(model.X0) - lat.n_nodes} added points: only "
                        f"grip compliance (kind 'g') has an MJCF form; pivot compliance (kind 'p') would need "
                        f"each pivot's −45° layer point as its own body on two slide joints (stiffness k_p) "
                        f"under the pivot's tree root, with the −45° links hung from it")
    if model.X0.shape != lat.X0.shape or not np.allclose(model.X0, lat.X0, atol=1e-12):
        raise MjcfError(f"the model has {len(model.X0)} points, the lattice {lat.n_nodes}: points added "
                        f"by a modifier have no MJCF form yet")
    if not (np.array_equal(model.dof, ref.dof) and np.allclose(model.ubar, ref.ubar)):
        raise MjcfError("the model's boundary conditions differ from the bias-extension grips "
                        "(left fixed, right moving along x with clamped fiber ends); the MJCF "
                        "generator supports only those")


def _structure_tag(model: Model, fi: int):
    """'lattice:<i>' if family fi has the same elements as family i of build_model, else arrays."""
    fam = model.families[fi]
    ref = build_model(model.lattice, (1.0, 1.0, 1.0), u_max=model.u_max).families
    if isinstance(fam, (ViscousAngle, PrandtlAngle)):
        for i, r in enumerate(ref):
            if isinstance(r, Angle) and r.quads.shape == fam.quads.shape and np.array_equal(r.quads, fam.quads):
                return f"lattice:{i}"
        return {"points": np.asarray(fam.quads).tolist()}
    for i, r in enumerate(ref):
        if type(r) is type(fam) and r.kind == fam.kind:
            A = r.pairs if isinstance(r, Axial) else r.quads
            B = fam.pairs if isinstance(fam, Axial) else fam.quads
            if A.shape == B.shape and np.array_equal(A, B) and np.allclose(r.rest, fam.rest, atol=1e-14):
                return f"lattice:{i}"
    A = fam.pairs if isinstance(fam, Axial) else fam.quads
    return {"points": np.asarray(A).tolist(), "rest": np.asarray(fam.rest).tolist()}


# --------------------------------------------------------------------------- spec
def model_to_spec(model: Model, *, layout: str = "star", visual: VisualOptions = VisualOptions(),
                  dynamics: Dynamics = Dynamics(), name: str | None = None) -> mujoco.MjSpec:
    """Build the MuJoCo twin of ``model`` from its per-element stiffness arrays.

    Parameters
    ----------
    model : Model
        A lattice model (:func:`panto_mj.model.build_model`, possibly with
        per-element stiffnesses changed); stiffness N/mm (axial), N·mm (angles).
    layout : {'fiber', 'forest'}
        'fiber': one kinematic tree per fiber (few connects, deep trees, long
        pivot tendons); 'forest': one tree per fiber segment (shallow trees,
        a connect per extra copy of every main node); 'star': one tree per
        main node holding its half-segments (shallowest trees, short tendons,
        one connect per segment midpoint) — the cheapest on large lattices.
    visual : VisualOptions
        Drawing sizes, mm.
    dynamics : Dynamics
        Integrator settings and per-dof armature/damping time scale, s.
    name : str, optional
        Model name (default from the lattice).

    Raises
    ------
    MjcfError
        Naming the family and law that the MJCF cannot express.
    """
    if not isinstance(model, Model):
        raise MjcfError(f"model_to_spec needs a panto_mj Model, got {type(model).__name__}")
    check_size(model.lattice.nx, model.lattice.ny, model.lattice.subdivisions)
    plan = _Plan(model, layout, visual)
    lat = model.lattice
    spec = mujoco.MjSpec()
    spec.modelname = name or f"panto_{lat.nx}x{lat.ny}"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    opt = spec.option
    opt.gravity = [0.0, 0.0, 0.0]
    _set_options(opt, dynamics)
    opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_ENERGY)
    spec.stat.extent = float(max(lat.nx, 2 * lat.ny) * lat.pitch_mm)
    spec.stat.center = [lat.nx * lat.pitch_mm / 2, 0.0, 0.0]
    # MuJoCo's default arena heuristic reserves ~55·nv² bytes (6 GB at 60x10);
    # measured use is ~2.5 kB per dof: reserve 32 MiB + 16 kB per dof
    nv_est = 2 * len(lat.links) + 3 * lat.n_main + 1
    spec.memory = int(32 * 2**20 + 16_000 * nv_est)
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720

    # default classes
    main = spec.default
    main.geom.contype = 0
    main.geom.conaffinity = 0
    main.geom.density = visual.density_t_per_mm3
    main.joint.armature = 0.0
    main.equality.solref = [dynamics.constraint_timeconst_s, 1.0]
    main.equality.solimp = [0.9999, 0.9999, 0.001, 0.5, 2.0]
    r = visual.beam_mm / 2
    d_link = spec.add_default("link", main)
    d_link.geom.type = mujoco.mjtGeom.mjGEOM_CAPSULE
    d_link.geom.size = [r, 0, 0]
    d_link.geom.group = 1
    d_link.geom.rgba = [0.85, 0.75, 0.55, 1]
    d_piv = spec.add_default("pivot", main)
    d_piv.geom.type = mujoco.mjtGeom.mjGEOM_CYLINDER
    d_piv.geom.size = [visual.pivot_diameter_mm / 2, visual.pivot_height_mm / 2, 0]
    d_piv.geom.group = 1
    d_piv.geom.rgba = [0.3, 0.3, 0.35, 1]
    d_node = spec.add_default("node", main)
    d_node.geom.type = mujoco.mjtGeom.mjGEOM_SPHERE
    d_node.geom.size = [0.6 * r, 0, 0]
    d_node.geom.group = 2
    d_node.geom.rgba = [0.6, 0.5, 0.35, 1]
    d_vis = spec.add_default("visual", main)
    d_vis.geom.group = 2
    d_vis.geom.rgba = [0.5, 0.55, 0.6, 0.6]
    d_vis.geom.density = 0.0
    d_vis.site.group = 3
    d_vis.site.size = [0.3 * r, 0, 0]

    X0 = lat.X0
    jname = {jn: plan.joint_spring[jn][0] if jn in plan.joint_spring else jn
             for b in plan.bodies for jn, *_ in b.joints}
    pivots = set(lat.pivots.tolist())
    sb = []
    for bi, b in enumerate(plan.bodies):
        par = spec.worldbody if b.parent < 0 else sb[b.parent]
        if b.parent < 0:
            ppos, pang = np.zeros(2), 0.0
        else:
            pb = plan.bodies[b.parent]
            ppos, pang = pb.pos, pb.angle
        dl = b.pos - ppos
        c, s_ = math.cos(-pang), math.sin(-pang)
        rel = np.array([c * dl[0] - s_ * dl[1], s_ * dl[0] + c * dl[1], 0.0])
        da = b.angle - pang
        body = par.add_body(name=b.name, pos=rel.tolist(),
                            quat=[math.cos(da / 2), 0.0, 0.0, math.sin(da / 2)])
        sb.append(body)
        for jn, jt, ax, jp in b.joints:
            j = body.add_joint(name=jname[jn], type=jt, axis=list(ax), pos=list(jp))
            if jn in plan.joint_spring:
                _, poly, off = plan.joint_spring[jn]
                j.stiffness = poly.tolist()
                j.springref = off
        if b.point >= 0:  # every point body: a node sphere (also gives it a mass)
            body.add_geom(default=d_node, name=f"node_{b.name}")
        if b.link >= 0:
            i, k = lat.links[b.link]
            ell = float(np.hypot(*(X0[k] - X0[i])))
            body.add_geom(default=d_link, fromto=[-ell, 0, b.family_z, 0, 0, b.family_z],
                          name=f"link{b.link}")
        if 0 <= b.point < lat.n_main and b.point in pivots \
                and plan.copies[b.point][0] == ("body", bi):
            body.add_geom(default=d_piv, name=f"pivot{b.point + 1}")
        if b.name == "grip_machine":  # grip compliance: the machine's crosshead (needs a mass)
            body.add_geom(default=d_vis, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[visual.beam_mm, 0, 0],
                          density=1e-6, name="grip_machine")
        if bi in plan.site_points:
            pts = plan.site_points[bi]
            ys = X0[pts, 1]
            h = (ys.max() - ys.min()) / 2 + 2 * visual.beam_mm
            body.add_geom(default=d_vis, type=mujoco.mjtGeom.mjGEOM_BOX,
                          size=[visual.beam_mm, float(h), visual.layer_gap_mm], density=1e-6, name=b.name)
            for p in pts:
                rel = X0[p] - b.pos
                body.add_site(default=d_vis, name=f"site_{plan._pname(p, 0)}",
                              pos=[float(rel[0]), float(rel[1]), 0.0])

    for ename, coef, poly, off in plan.tendons:
        t = spec.add_tendon(name=ename, stiffness=poly.tolist(), springlength=[off, off])
        for h, cf in coef.items():
            t.wrap_joint(jname[h], float(cf))
    for ename, coef, damping, friction in plan.dampers:
        t = spec.add_tendon(name=ename, stiffness=[0.0, 0.0, 0.0], springlength=[0.0, 0.0])
        t.damping = [damping, 0.0, 0.0] if np.ndim(t.damping) else damping
        t.frictionloss = friction
        for h, cf in coef.items():
            t.wrap_joint(jname[h], float(cf))

    for p, (ck, ci), (pk, pi) in plan.connects:
        b1 = plan.bodies[ci].name
        if pk == "site":
            gb = plan.bodies[pi]
            rel = X0[p] - gb.pos
            b2, anchor2 = gb.name, [float(rel[0]), float(rel[1]), 0.0]
        else:
            b2, anchor2 = plan.bodies[pi].name, [0.0, 0.0, 0.0]
        eq = spec.add_equality(name=f"pin_{b1}", type=mujoco.mjtEq.mjEQ_CONNECT,
                               objtype=mujoco.mjtObj.mjOBJ_BODY, name1=b1, name2=b2)
        eq.data[:3] = [0.0, 0.0, 0.0]
        del anchor2  # the compiler computes the second anchor from the reference pose

    kp = dynamics.grip_kp_N_per_mm
    if kp is None:
        kp = 1e3 * max([float(np.max(f.k)) for f in model.families if isinstance(f, Axial)] + [1.0])
    act = spec.add_actuator(name="grip_drive", target="grip_x", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    act.set_to_position(kp=kp, kv=0.0)
    act.ctrlrange = [-10.0 * abs(model.u_max) - 1, 10.0 * abs(model.u_max) + 1]

    meta = {"format": FORMAT, "specimen": lat.spec(), "u_max_mm": float(model.u_max),
            "layout": layout, "cosine": plan.cosine,
            "stiffness": {k: model.meta[k] for k in ("a_N_per_mm", "b_Nmm", "s_Nmm") if k in model.meta},
            "bending": model.meta.get("bending"),
            "families": plan.families_meta,
            "dynamics": {"tau_s": dynamics.tau_s, "zeta": dynamics.zeta},
            "visual": {k: getattr(visual, k) for k in VisualOptions.__dataclass_fields__},
            "units": "length mm, force N, time s, mass t, energy N*mm, angle rad"}
    if plan.grip_tie is not None:
        meta["grip_tie"] = {"family": plan.grip_tie[0], "machine_point": plan.grip_tie[1]}
    spec.add_text(name=TEXT_NAME, data=json.dumps(meta, separators=(",", ":")))
    _apply_dynamics_spec(spec, dynamics)
    return spec


def _apply_dynamics_spec(spec, dyn: Dynamics):
    """Write :func:`apply_dynamics`'s per-dof armature and damping into the spec's joints."""
    m = spec.compile()
    apply_dynamics(m, dyn)
    for j in spec.joints:
        jid = j.id if hasattr(j, "id") and j.id >= 0 else mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j.name)
        dof = m.jnt_dofadr[jid]
        j.armature = float(m.dof_armature[dof])
        j.damping = [float(m.dof_damping[dof]), 0.0, 0.0]


def dof_stiffness(m: mujoco.MjModel, parts: bool = False):
    """Diagonal stiffness each dof sees at the reference pose, N/mm (slides) or N·mm (hinges).

    The sum of its joint stiffness, Σ coef²·k of the fixed tendons over it and
    the gains of joint actuators on it; dofs with none (free roots) get the
    median of their joint type.  With ``parts`` returns ``(total, joint, tendon)``.
    """
    kj = np.zeros(m.nv)
    kj[m.jnt_dofadr] += m.jnt_stiffness
    kt = np.zeros(m.nv)
    w = np.flatnonzero(m.wrap_type == mujoco.mjtWrap.mjWRAP_JOINT)
    if len(w):
        ten = np.searchsorted(m.tendon_adr, w, side="right") - 1
        np.add.at(kt, m.jnt_dofadr[m.wrap_objid[w]], m.tendon_stiffness[ten] * m.wrap_prm[w] ** 2)
    ka = np.zeros(m.nv)
    for a in range(m.nu):
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            ka[m.jnt_dofadr[m.actuator_trnid[a, 0]]] += abs(m.actuator_gainprm[a, 0])
    kd = kj + kt + ka
    jt = m.jnt_type[m.dof_jntid]
    for t in (_HINGE, _SLIDE):
        sel = jt == t
        pos = kd[sel & (kd > 0)]
        kd[sel & (kd <= 0)] = np.median(pos) if len(pos) else 1.0
    return (kd, kj, kt) if parts else kd


def generate(lattice: Lattice, a: float, b: float, s: float, *, u_max: float = 12.0,
             bending: str = "cosine", **options) -> mujoco.MjSpec:
    """Twin of the paper's model of ``lattice`` with stiffnesses a (N/mm), b and s (N·mm).

    ``u_max`` is the grip travel at λ = 1, mm; ``bending`` 'cosine' (Eq. 1) or
    'quadratic'; other options go to :func:`model_to_spec`.
    """
    return model_to_spec(build_model(lattice, Stiffness(a, b, s), u_max=u_max, bending=bending), **options)


def to_xml(spec: mujoco.MjSpec) -> str:
    """The MJCF of ``spec`` with every number that matters at full double precision.

    ``MjSpec.to_xml`` prints 6 significant digits, which would move the points
    by ~1e-6 mm and round stiffnesses such as −b/6; the attributes of named
    bodies, joints, sites and tendons are re-written here from the spec's own
    values (``repr`` of each double), so a file round trip is exact.
    """
    import xml.etree.ElementTree as ET

    spec.compile()
    root = ET.fromstring(spec.to_xml())
    num = lambda v: " ".join(repr(float(x)) for x in np.atleast_1d(v))

    def put(el, obj, always, nonzero):
        """Write attributes ``always``, and ``nonzero`` where any of their values is not 0."""
        for a in always:
            el.set(a, num(getattr(obj, a)))
        for a in nonzero:
            v = getattr(obj, a)
            if np.any(np.asarray(v) != 0):
                el.set(a, num(v))
    bodies = {b.name: b for b in spec.bodies if b.name}
    joints = {j.name: j for j in spec.joints if j.name}
    sites = {x.name: x for x in spec.sites if x.name}
    tendons = {t.name: t for t in spec.tendons if t.name}
    for el in root.iter():
        name = el.get("name")
        if name is None:
            continue
        if el.tag == "body" and name in bodies:
            b = bodies[name]
            el.set("pos", num(b.pos))
            el.set("quat", num(b.quat))
        elif el.tag == "joint" and name in joints and el.get("joint") is None:
            put(el, joints[name], ("pos", "axis"), ("stiffness", "springref", "armature", "damping"))
        elif el.tag == "site" and name in sites:
            el.set("pos", num(sites[name].pos))
        elif el.tag == "text" and el.text and el.get("data") is None:
            el.set("data", el.text.strip())     # CDATA does not survive ElementTree
            el.text = None
        elif el.tag == "fixed" and name in tendons:
            put(el, tendons[name], ("stiffness", "springlength"), ("damping", "frictionloss"))
    ET.indent(root, "  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def write_model(spec: mujoco.MjSpec, path) -> Path:
    """Write the MJCF of ``spec`` to ``path`` at full precision (:func:`to_xml`); returns the path."""
    path = Path(path)
    path.write_text(to_xml(spec))
    return path


def write_scene(model_path, scene_path=None, lattice: Lattice | None = None) -> Path:
    """A ``scene.xml`` next to the model that includes it and adds a light and a camera."""
    model_path = Path(model_path)
    scene_path = Path(scene_path) if scene_path else model_path.with_name("scene.xml")
    if lattice is None:
        lattice = read_twin(model_path).lattice
    w, h = lattice.nx * lattice.pitch_mm, 2 * lattice.ny * lattice.pitch_mm
    cx, dist = w / 2, 1.1 * max(w, 1.8 * h)
    rel = os.path.relpath(model_path, scene_path.parent)
    scene_path.write_text(f"""<mujoco model="scene">
  <include file="{rel}"/>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <global azimuth="90" elevation="-90"/>
  </visual>
  <worldbody>
    <light name="top" pos="{cx:g} 0 {dist:g}" dir="0 0 -1" directional="true"/>
    <camera name="front" pos="{cx:g} 0 {dist:g}" xyaxes="1 0 0 0 1 0" fovy="45"/>
  </worldbody>
</mujoco>
""")
    return scene_path


# --------------------------------------------------------------------------- reading back
@dataclass
class Twin:
    """A compiled twin and its mapping to the model's points and elements.

    Attributes
    ----------
    m : mujoco.MjModel
    meta : dict
        The JSON metadata written by :func:`model_to_spec`.
    lattice : Lattice
    point_body : (n_points,) int
        Body id holding each model point (−1 where it is a site on a grip).
    point_site : (n_points,) int
        Site id of each grip point (−1 elsewhere).
    copies : list of (point, body id)
        Every extra body copy of a shared point.
    grip_dof : int
        Dof address of the right grip's x-slide.
    grip_act : int
        Actuator id of the grip drive.
    elements : dict
        (family, element) → ('joint' | 'tendon', id).
    connects : (n_eq,) int
        Equality ids of the connects.
    """

    m: mujoco.MjModel
    meta: dict
    lattice: Lattice
    point_body: np.ndarray
    point_site: np.ndarray
    copies: list
    grip_dof: int
    grip_act: int
    elements: dict
    connects: np.ndarray
    path: Path | None = None

    def positions(self, d: mujoco.MjData) -> np.ndarray:
        """All model points (n_points, 2), mm; a shared point is the mean of its copies."""
        X = np.empty((len(self.point_body), 2))
        b = self.point_body >= 0
        X[b] = d.xpos[self.point_body[b], :2]
        X[~b] = d.site_xpos[self.point_site[~b], :2]
        if self.copies:
            cp = np.array([c[0] for c in self.copies])
            cb = np.array([c[1] for c in self.copies])
            acc = np.zeros_like(X)
            np.add.at(acc, cp, d.xpos[cb, :2])
            cnt = np.bincount(cp, minlength=len(X))[:, None]
            grip = ~b
            X = np.where((cnt > 0) & ~grip[:, None], (X + acc) / (1 + cnt), X)
        return X

    def element_stiffness(self, family: int) -> np.ndarray:
        """(n, 3) stiffness polynomial (k1, k2, k3) of every element of a family."""
        n = self.meta["families"][family]["n"]
        out = np.empty((n, 3))
        for e in range(n):
            kind, i = self.elements[(family, e)]
            if kind == "joint":
                out[e] = [self.m.jnt_stiffness[i], *self.m.jnt_stiffnesspoly[i]]
            else:
                out[e] = [self.m.tendon_stiffness[i], *self.m.tendon_stiffnesspoly[i]]
        return out


def read_twin(source) -> Twin:
    """Compile an MJCF file (path), an XML string, an MjSpec or MjModel of this form, and map it.

    Raises :class:`MjcfError` naming what is missing when the model is not a panto_mj twin.
    """
    path = None
    try:
        if isinstance(source, mujoco.MjModel):
            m = source
        elif isinstance(source, mujoco.MjSpec):
            m = source.compile()
        else:
            s = str(source)
            if s.lstrip().startswith("<"):
                m = mujoco.MjModel.from_xml_string(s)
            else:
                path = Path(s)
                if not path.is_file():
                    raise MjcfError(f"{path}: no such file; give the path of an MJCF written by panto-mj generate")
                m = mujoco.MjModel.from_xml_path(str(path))
    except ValueError as exc:
        if isinstance(exc, MjcfError):
            raise
        raise MjcfError(f"{path or 'model'}: MuJoCo cannot load it: {exc}") from None
    where = str(path) if path else "model"
    tid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TEXT, TEXT_NAME)
    if tid < 0:
        raise MjcfError(f"{where}: not a panto_mj twin (no <custom><text name=\"{TEXT_NAME}\"> metadata); "
                        f"write one with `panto-mj generate`")
    adr, size = m.text_adr[tid], m.text_size[tid]
    raw = bytes(m.text_data[adr:adr + size]).split(b"\0")[0].decode()
    try:
        meta = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise MjcfError(f"{where}: the panto_mj metadata text is not JSON ({exc}); regenerate the model") from None
    if meta.get("format") != FORMAT:
        raise MjcfError(f"{where}: metadata format {meta.get('format')!r}, expected {FORMAT!r}")
    try:
        lat = Lattice(**{k: meta["specimen"][k] for k in ("nx", "ny", "pitch_mm", "subdivisions")})
    except (KeyError, TypeError, LatticeError) as exc:
        raise MjcfError(f"{where}: metadata 'specimen' is not a lattice ({exc})") from None

    def bid(name, what):
        i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
        if i < 0:
            raise MjcfError(f"{where}: body {name!r} ({what}) is missing")
        return i

    def pname(p):
        return f"N{p + 1}" if p < lat.n_main else f"P{p}"

    grip_pts = set(lat.prescribed.tolist())
    point_body = -np.ones(lat.n_nodes, int)
    point_site = -np.ones(lat.n_nodes, int)
    for p in range(lat.n_nodes):
        if p in grip_pts:
            sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"site_{pname(p)}")
            if sid < 0:
                raise MjcfError(f"{where}: grip site 'site_{pname(p)}' is missing")
            point_site[p] = sid
        else:
            point_body[p] = bid(pname(p), f"point {p}")
    copies = []
    name_re = re.compile(r"^(N(\d+)|P(\d+))_c(\d+)$")
    for b in range(m.nbody):
        nm = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) or ""
        mt = name_re.match(nm)
        if mt:
            p = int(mt.group(2)) - 1 if mt.group(2) else int(mt.group(3))
            copies.append((p, b))
    jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "grip_x")
    if jid < 0 or m.jnt_type[jid] != _SLIDE:
        raise MjcfError(f"{where}: slide joint 'grip_x' of the right grip is missing")
    aid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "grip_drive")
    if aid < 0:
        raise MjcfError(f"{where}: actuator 'grip_drive' on the right grip is missing")
    elements = {}
    for objtype, kind, count in ((mujoco.mjtObj.mjOBJ_JOINT, "joint", m.njnt),
                                 (mujoco.mjtObj.mjOBJ_TENDON, "tendon", m.ntendon)):
        for i in range(count):
            nm = mujoco.mj_id2name(m, objtype, i) or ""
            mt = _NAME.match(nm)
            if mt:
                key = (int(mt.group(2)), int(mt.group(3)))
                if key in elements:
                    raise MjcfError(f"{where}: two springs are named {nm!r}")
                elements[key] = (kind, i)
    for f in meta["families"]:
        for e in range(f["n"]):
            if (f["index"], e) not in elements:
                raise MjcfError(f"{where}: element {e} of family {f['index']} (kind '{f['kind']}') has no "
                                f"joint or tendon named '{f['kind']}{f['index']}_{e}'")
    conn = np.flatnonzero(m.eq_type == mujoco.mjtEq.mjEQ_CONNECT)
    return Twin(m, meta, lat, point_body, point_site, copies, int(m.jnt_dofadr[jid]), aid, elements,
                conn, path)


# --------------------------------------------------------------------------- configurations
def _body_points(tw: Twin) -> dict:
    """body id -> model point at its origin (every body but the grips)."""
    bp = {int(b): p for p, b in enumerate(tw.point_body) if b >= 0}
    bp.update({int(b): p for p, b in tw.copies})
    return bp


def qpos_from_positions(tw: Twin, X: np.ndarray) -> np.ndarray:
    """The qpos that puts every body of the twin on the model points ``X`` (n_points, 2), mm.

    Hinges get the link turning angles, slides the link stretches, free roots
    their link's position and direction, the grip its x-displacement; all
    connects are then satisfied exactly (the inverse of :meth:`Twin.positions`).
    """
    m, lat = tw.m, tw.lattice
    X = np.asarray(X, float)
    X0 = lat.X0
    q = np.zeros(m.nq)
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)  # reference pose: qpos0 = 0
    ang0 = 2 * np.arctan2(d.xquat[:, 3], d.xquat[:, 0])
    bp = _body_points(tw)
    at = {(round(float(x), 6), round(float(y), 6)): p for p, (x, y) in enumerate(X0)}
    stretch_child = {}
    for b in range(1, m.nbody):
        if m.body_jntnum[b] == 1 and m.jnt_type[m.body_jntadr[b]] == _SLIDE and b in bp:
            stretch_child[int(m.body_parentid[b])] = b
    ang = np.zeros(m.nbody)
    gx = X[lat.right_grip[0], 0] - X0[lat.right_grip[0], 0]
    for b in range(1, m.nbody):
        par = int(m.body_parentid[b])
        jn = list(range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b]))
        types = [int(m.jnt_type[j]) for j in jn]
        adr = [int(m.jnt_qposadr[j]) for j in jn]
        p = bp.get(b)
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
        if p is None:  # a grip body
            if types == [_SLIDE]:
                tie = tw.meta.get("grip_tie")
                if tie and name == "grip_machine":     # the machine's point (grip compliance)
                    mp = tie["machine_point"]
                    q[adr[0]] = X[mp, 0] - X0[lat.right_grip[0], 0] if len(X) > mp else gx
                elif tie and name == "grip_right":     # the grip on its tie slide, relative to the machine
                    pj = m.body_jntadr[par]
                    q[adr[0]] = gx - q[m.jnt_qposadr[pj]]
                else:
                    q[adr[0]] = gx
            ang[b] = ang0[b]
        elif types == [_SLIDE, _SLIDE, _HINGE]:  # free root, oriented along its slide-only child's link
            o = bp[stretch_child[b]]
            sgn = 1.0 if abs(_wrap(_ang(X0[p] - X0[o]) - ang0[b])) < 1e-6 else -1.0
            dp = X[p] - X0[p]
            c, s = math.cos(ang0[b]), math.sin(ang0[b])
            q[adr[0]], q[adr[1]] = c * dp[0] + s * dp[1], -s * dp[0] + c * dp[1]
            ang[b] = _ang(sgn * (X[p] - X[o]))
            q[adr[2]] = _wrap(ang[b] - ang0[b])
        elif types == [_SLIDE]:  # near end of a free root link: slides back along it
            pp = bp[par]
            q[adr[0]] = np.hypot(*(X[pp] - X[p])) - np.hypot(*(X0[pp] - X0[p]))
            ang[b] = ang[par]
        elif types == [_HINGE, _SLIDE]:  # link body: hinge at the near end, then stretch
            xa = d.xanchor[jn[0], :2]
            near = at.get((round(float(xa[0]), 6), round(float(xa[1]), 6)))
            if near is None:
                raise MjcfError(f"body {name!r}: its hinge is not at a model point")
            ang[b] = _ang(X[p] - X[near])
            q[adr[0]] = _wrap(ang[b] - ang[par] - (ang0[b] - ang0[par]))
            q[adr[1]] = np.hypot(*(X[p] - X[near])) - np.hypot(*(X0[p] - X0[near]))
        else:
            raise MjcfError(f"body {name!r}: joints of types {types} are not of a panto_mj twin")
    return q


def energy_check(tw: Twin, model: Model, q: np.ndarray, lam: float) -> tuple[float, float]:
    """(E_mujoco, E_model) at the model state (q, λ): ``mj_energyPos`` vs :meth:`Model.evaluate`, N·mm."""
    X = model.positions(q, lam)
    d = mujoco.MjData(tw.m)
    d.qpos[:] = qpos_from_positions(tw, X)
    mujoco.mj_fwdPosition(tw.m, d)
    mujoco.mj_energyPos(tw.m, d)
    return float(d.energy[0]), float(model.evaluate(q, lam, hessian=False).E)
