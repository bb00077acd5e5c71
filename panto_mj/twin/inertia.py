"""Mass and damping of the twin: the dynamic modifier of the MJCF (issue 20).

:func:`dynamic_spec` builds the quasi-static twin (:func:`~panto_mj.twin.spec.model_to_spec`)
and then rewrites its inertia and damping; nothing else of the spec changes
(springs, tendons, connects, names, metadata keys), so the dynamic twin reads
back with :func:`~panto_mj.twin.read.read_twin` like any other.

Mass (units: t, mm; 1 g = 1e-6 t).  Every link of rest length ℓ₀ between
points A (near end, on the parent body) and B (far end, the origin of the
link's body) is a uniform rod of mass m = μℓ₀ whose velocity is interpolated
linearly between its ends, i.e. the consistent rod mass matrix
(m/6)·[[2, 1], [1, 2]] per coordinate (issue 20).  Its kinetic energy is
exactly that of three point masses at A, at the link's midpoint and at B
with weights m/6, 2m/3, m/6 (Simpson's rule, exact for the quadratic
integrand ½μ|v(ξ)|²).  MuJoCo carries them as:

* m/6 at the origin of the parent body (point A), m/6 at the origin of the
  link's body (point B);
* 2m/3 on a *midpoint body* ``mid_<link body>``: a child of the link's body
  at −ℓ₀/2 on a slide along the link, held at half the link's stretch by a
  joint equality q_mid = −½·q_stretch, so it always sits at the current
  midpoint (A + B)/2 and moves with (v_A + v_B)/2.

For a rigid link this is exactly a rigid rod: mass μℓ₀ at its middle and
inertia 2·(m/6)(ℓ₀/2)² = μℓ₀³/12 about it; for a stretching link it is the
consistent mass matrix, also in the axial direction.  A rigid rod on the
link's body alone (``axial='rod'``: mass μℓ₀ at −ℓ₀/2, inertia μℓ₀³/12)
moves with the far end B, so its whole mass follows the link's stretch: the
axial mass is lumped at B (measured on the specimen: mass matrix 1.2 % off
the consistent one, eighth frequency 0.13 % off); it saves the midpoint
bodies and their equalities.  Pivots (non-grip main nodes where two fibers
meet) carry the point mass m_p at the origin of their primary body; grip
points, clamp points and a pinned node carry nothing extra.  Every body's
``inertial`` is written explicitly (``explicitinertial``): the point masses
and rods it carries, combined about their centre; MuJoCo requires mass and
inertia > 1e-15 of every moving body, so bodies whose masses all sit at
their origin get :data:`FLOOR` t·mm² of rotational inertia about z (the motion is planar: the
inertia about x and y never acts and is padded so MuJoCo's eigenvalue check passes) (1e-6 of a
specimen link's μℓ₀³/12) and massless bodies :data:`FLOOR` t.

Damping.  Kelvin–Voigt β (s): every joint spring gets joint damping β·k₁ and
every spring tendon tendon damping β·k₁ (k₁ its stiffness at rest, N/mm or
N·mm/rad): a dashpot on the spring's own coordinate rate, exact.  The
quasi-static armature and relaxation damping are removed (armature 0 on every
joint of the sheet; the grip slide ``grip_x``, prescribed by the driver, carries
the machine's crosshead, :data:`GRIP_MASS_RATIO` × the sheet's mass).
Mass-proportional α (1/s) is the force α·M·q̇ in the ground frame: MuJoCo has
no such element, so the dynamic driver applies it as the generalised force
``qfrc_applied = −α·M(q)·q̇`` (``mj_mulM``, MuJoCo's own mass matrix) before
every step (:mod:`panto_mj.twin.dynamic`); with the point masses above
M(q) = Jᵀ·M_consistent·J exactly, so this is α times the consistent mass
matrix acting on the point velocities.
"""
from __future__ import annotations

import json
import math

import mujoco
import numpy as np

from ..model.assembly import Model
from ..model.inertia import Damping, Inertia
from .options import TEXT_NAME, Dynamics, MjcfError, VisualOptions
from .plan import _Plan
from .registry import _MADE, remember
from .spec import model_to_spec

__all__ = ["AXIAL", "FLOOR", "GRIP_MASS_RATIO", "dynamic_spec", "link_masses", "mass_points"]

GRIP_MASS_RATIO = 1e6
"""Armature of the grip slide (the machine's crosshead) over the sheet's mass."""

AXIAL = ("consistent", "rod")
FLOOR = 2e-15
"""Mass (t) and inertia (t·mm²) floor of a moving body: MuJoCo's compiler refuses ≤ mjMINVAL = 1e-15."""


def link_masses(lattice, inertia: Inertia) -> np.ndarray:
    """Mass μ·ℓ₀ of every link, t."""
    X0 = lattice.X0
    i, j = lattice.links[:, 0], lattice.links[:, 1]
    return inertia.mu_t_per_mm * np.hypot(*(X0[j] - X0[i]).T)


def mass_points(plan: _Plan, inertia: Inertia, axial: str = "consistent"):
    """Where the sheet's mass sits in the twin.

    Returns ``(points, rods, mids)``: ``points[bi]`` a list of (mass t, local
    (x, y)) point masses of plan body ``bi``; ``rods[bi]`` a list of
    (mass t, local centre x, inertia t·mm²) rods along the body's x axis;
    ``mids`` a list of (link, body index, ℓ₀ mm, mass t) midpoint bodies to create.
    """
    if axial not in AXIAL:
        raise MjcfError(f"axial = {axial!r}: use 'consistent' (exact consistent mass, midpoint bodies) or "
                        f"'rod' (rigid rod on the link body, axial mass lumped at the far end)")
    lat = plan.lat
    X0 = lat.X0
    mass = link_masses(lat, inertia)
    points = {bi: [] for bi in range(len(plan.bodies))}
    rods = {bi: [] for bi in range(len(plan.bodies))}
    mids = []
    for k, (i, j) in enumerate(lat.links):
        bi = int(plan.link_carrier[k])
        if bi < 0:
            raise MjcfError(f"link {k} ({i}-{j}) has no body in the twin")
        body = plan.bodies[bi]
        b = body.point
        a = int(i) if int(j) == b else int(j)
        ell = float(np.hypot(*(X0[b] - X0[a])))
        m = float(mass[k])
        if axial == "rod":
            rods[bi].append((m, -ell / 2, m * ell * ell / 12))
            continue
        pb = body.parent
        if pb < 0:
            raise MjcfError(f"link {k}: its body {body.name!r} hangs from the world; the consistent mass "
                            f"needs the near end on a parent body (use layout 'star' or axial='rod')")
        par = plan.bodies[pb]
        c, s = math.cos(par.angle), math.sin(par.angle)
        d = X0[a] - par.pos
        points[pb].append((m / 6, (c * d[0] + s * d[1], -s * d[0] + c * d[1])))
        points[bi].append((m / 6, (0.0, 0.0)))
        mids.append((k, bi, ell, 2 * m / 3))
    mp = inertia.mp_t
    if mp > 0:
        for p in lat.pivots:
            kind, bi = plan.copies[int(p)][0]
            if kind != "body":
                raise MjcfError(f"pivot {int(p) + 1} is a site on a grip; it cannot carry a mass")
            points[bi].append((mp, (0.0, 0.0)))
    return points, rods, mids


def _inertial(points, rods):
    """(mass, com (3,), diagonal inertia (3,)) of point masses and x-rods in a body frame (planar)."""
    ms = [m for m, _ in points] + [m for m, _, _ in rods]
    xs = [p[0] for _, p in points] + [x for _, x, _ in rods]
    ys = [p[1] for _, p in points] + [0.0 for _ in rods]
    M = float(sum(ms))
    if M <= 0:
        return FLOOR, np.zeros(3), np.array([FLOOR, FLOOR, FLOOR])
    cx = float(np.dot(ms, xs)) / M
    cy = float(np.dot(ms, ys)) / M
    dx, dy, mm = np.array(xs) - cx, np.array(ys) - cy, np.array(ms)
    ixx = float(np.sum(mm * dy * dy))
    iyy = float(np.sum(mm * dx * dx)) + sum(i for _, _, i in rods)
    izz = float(np.sum(mm * (dx * dx + dy * dy))) + sum(i for _, _, i in rods)
    # the motion is planar (hinges about z, slides in the plane): a body turns about z only, so
    # only izz acts (ω = ω_z·ẑ: energy ½·izz·ω_z², gyroscopic ω × Iω = 0 with ixz = iyz = 0);
    # ixy and the values of ixx, iyy never act: diagonal inertia, ixx and iyy padded by izz
    pad = izz + FLOOR
    return M, np.array([cx, cy, 0.0]), np.array([ixx + pad, iyy + pad, izz + FLOOR])


def dynamic_spec(model: Model, inertia: Inertia, damping: Damping = Damping(), *, axial: str = "consistent",
                 layout: str = "star", visual: VisualOptions = VisualOptions(), name: str | None = None,
                 timestep_s: float | None = None, integrator: str = "implicitfast") -> mujoco.MjSpec:
    """The dynamic twin of ``model``: :func:`model_to_spec` with physical inertia and damping.

    Parameters
    ----------
    model : Model
        The lattice model (any effects :func:`model_to_spec` expresses).
    inertia : Inertia
        Line density μ (g/mm) and pivot mass m_p (g).
    damping : Damping
        α (1/s; applied by the driver, recorded here) and β (s; joint and tendon damping β·k).
    axial : {'consistent', 'rod'}
        Consistent rod mass with midpoint bodies (exact, default), or a rigid rod on each link body.
    layout : str
        Kinematic trees (``'star'`` or ``'layers'`` for ``axial='consistent'``).
    timestep_s : float, optional
        Time step written into the file, s (default: from the spectrum, :func:`panto_mj.twin.dynamic.choose_timestep`).
    integrator : {'implicitfast', 'euler', 'rk4', 'implicit', 'discrete'}
        MuJoCo integrator written into the file (the dynamic driver runs 'implicitfast', 'euler'
        and 'implicit').

    Raises
    ------
    MjcfError
        Unsupported layout or model, with what to use instead.
    """
    if not isinstance(inertia, Inertia):
        raise MjcfError(f"inertia must be a panto_mj.model.Inertia (μ g/mm, m_p g), got {type(inertia).__name__}")
    if not isinstance(damping, Damping):
        raise MjcfError(f"damping must be a panto_mj.model.Damping (α 1/s, β s), got {type(damping).__name__}")
    if axial == "consistent" and layout not in ("star", "layers"):
        raise MjcfError(f"layout {layout!r}: the consistent mass is built on the star trees (links hang from "
                        f"the body of their near end); use layout 'star' or 'layers', or axial='rod'")
    plan = _Plan(model, layout, visual)
    points, rods, mids = mass_points(plan, inertia, axial)
    slide_of = {}
    for bi, b in enumerate(plan.bodies):
        for jn, jt, _ax, _p in b.joints:
            if jt == mujoco.mjtJoint.mjJNT_SLIDE and b.link >= 0 and jn == plan.link_slide.get(b.link):
                slide_of[bi] = plan.joint_spring[jn][0] if jn in plan.joint_spring else jn
    mid_of = {bi: (ell, mm) for _k, bi, ell, mm in mids}
    new_b, new_j, pairs = [], [], []

    def add_mid(spec_, body, _pb, bi):
        """The midpoint body of the link carried by ``body``, made right after it (cheap: newest body)."""
        if bi not in mid_of:
            return
        ell, mm = mid_of[bi]
        mid = body.add_body(name=f"mid_{body.name}", pos=[-ell / 2, 0.0, 0.0], quat=[1.0, 0.0, 0.0, 0.0])
        jn = f"mid_{body.name}"
        mj = mid.add_joint(name=jn, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1.0, 0.0, 0.0], pos=[0.0, 0.0, 0.0],
                           armature=0.0, damping=[0.0, 0.0, 0.0])
        mid.explicitinertial = True
        mid.mass = mm
        mid.ipos = [0.0, 0.0, 0.0]
        mid.inertia = [FLOOR, FLOOR, FLOOR]
        mid.iquat = [1.0, 0.0, 0.0, 0.0]
        new_b.append(mid)
        new_j.append(mj)
        pairs.append((body.name, jn, slide_of[bi]))

    spec = model_to_spec(model, layout=layout, visual=visual, dynamics=Dynamics(), name=name, body_hook=add_mid)
    made = _MADE.get(spec)
    sb, sj = list(made["bodies"]), list(made["joints"])
    beta = float(damping.beta)
    for j in sj:                      # no artificial armature; Kelvin–Voigt β·k on every joint spring
        j.armature = 0.0
        k1 = float(j.stiffness[0]) if np.ndim(j.stiffness) else float(j.stiffness)
        j.damping = [beta * k1, 0.0, 0.0]
    for t in spec.tendons:
        k1 = float(t.stiffness[0]) if np.ndim(t.stiffness) else float(t.stiffness)
        if k1 > 0:                    # spring tendons; effect dampers keep their own damping
            t.damping = [beta * k1, 0.0, 0.0] if np.ndim(t.damping) else beta * k1
    for bname, jn, sl in pairs:
        eq = spec.add_equality(name=f"half_{bname}", type=mujoco.mjtEq.mjEQ_JOINT,
                               objtype=mujoco.mjtObj.mjOBJ_JOINT, name1=jn, name2=sl)
        eq.data[:5] = [0.0, -0.5, 0.0, 0.0, 0.0]
    for bi, body in enumerate(sb):
        M, com, full = _inertial(points[bi], rods[bi])
        body.explicitinertial = True
        body.mass = M
        body.ipos = com.tolist()
        body.inertia = full.tolist()
        body.iquat = [1.0, 0.0, 0.0, 0.0]
    remember(spec, sb + new_b, sj + new_j)
    # the machine's crosshead: the grip slide carries GRIP_MASS_RATIO × the sheet's mass as armature, so
    # the dynamic driver (panto_mj.twin.dynamic) prescribes u(t) through it without changing the
    # compiled constants (an mj_setConst of a 60x10 twin costs tens of seconds)
    sheet = sum(mm for pts in points.values() for mm, _ in pts) + sum(r[0] for rr in rods.values() for r in rr) \
        + sum(x[3] for x in mids)
    grip = next(j for j in sj if j.name == "grip_x")
    grip.armature = GRIP_MASS_RATIO * sheet
    # metadata: the dynamic block (the quasi-static keys unchanged)
    txt = next(t for t in spec.texts if t.name == TEXT_NAME)
    meta = json.loads(txt.data)
    meta["mass"] = inertia.to_json()
    meta["damping_params"] = {"alpha_per_s": float(damping.alpha), "beta_s": beta}
    meta["axial_mass"] = axial
    meta["dynamic"] = {"integrator": integrator}
    if timestep_s is not None:
        meta["dynamic"]["timestep_s"] = float(timestep_s)
    txt.data = json.dumps(meta, separators=(",", ":"))
    _set_integrator(spec.option, integrator, timestep_s)
    return spec


INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER, "rk4": mujoco.mjtIntegrator.mjINT_RK4,
               "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
               "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
               "discrete": mujoco.mjtIntegrator.mjINT_DISCRETE}


def _set_integrator(opt, integrator, timestep_s=None):
    if integrator not in INTEGRATORS:
        raise MjcfError(f"integrator = {integrator!r}: use one of {', '.join(INTEGRATORS)}")
    opt.integrator = INTEGRATORS[integrator]
    if timestep_s is not None:
        if not (np.isfinite(timestep_s) and timestep_s > 0):
            raise MjcfError(f"timestep_s = {timestep_s!r}: must be a finite number > 0 (s)")
        opt.timestep = float(timestep_s)
