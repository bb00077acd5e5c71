"""Building the twin's :class:`mujoco.MjSpec` from a model's per-element stiffnesses.
"""
from __future__ import annotations

import dataclasses
import json
import math

import mujoco
import numpy as np

from ..model.assembly import Model, Stiffness, build_model
from ..model.loading import BIAS, test_of
from ..model.lattice import Lattice
from ..model.terms import Axial
from .options import FORMAT, TEXT_NAME, Dynamics, VisualOptions, _set_options, check_size, MjcfError
from .joint_dynamics import joint_dynamics
from .plan import _Plan
from .registry import remember
from .spectrum import plan_stiffness, scaled_spectrum, spectral_tau_zeta

__all__ = ['model_to_spec', 'generate']


# --------------------------------------------------------------------------- spec
def model_to_spec(model: Model, *, layout: str = "star", visual: VisualOptions = VisualOptions(),
                  dynamics: Dynamics = Dynamics(), name: str | None = None, body_hook=None) -> mujoco.MjSpec:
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
    dynamics : panto_mj.twin.options.Dynamics
        Integrator settings and per-dof armature/damping time scale, s.
    name : str, optional
        Model name (default from the lattice).
    body_hook : callable, optional
        ``body_hook(spec, body, plan_body, index)`` right after each body and its joints are made
        (a modifier adds children there: MuJoCo's ``add_body`` under an older body costs time
        proportional to the spec, under the newest body it does not).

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

    kp = dynamics.grip_kp_N_per_mm
    if kp is None:
        kp = 1e3 * max([float(np.max(f.k)) for f in model.families if isinstance(f, Axial)] + [1.0])
    dyn_meta = {}
    if dynamics.rule == "spectrum":               # τ and ζ from the plan's constrained stiffness
        spectrum = scaled_spectrum(*plan_stiffness(plan, kp))
        tau, zeta = spectral_tau_zeta(spectrum, dynamics.rho, dynamics.timestep_s)
        dynamics = dataclasses.replace(dynamics, tau_s=tau, zeta=zeta)
        dyn_meta = {"rule": "spectrum", "rho": dynamics.rho, "lam_min": spectrum.lam_min}
    jdyn = joint_dynamics(plan, dynamics, kp)     # final armature and damping: no compile needed
    X0 = lat.X0
    jname = {jn: plan.joint_spring[jn][0] if jn in plan.joint_spring else jn
             for b in plan.bodies for jn, *_ in b.joints}
    pivots = set(lat.pivots.tolist())
    sb, sj = [], []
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
            arm, damp = jdyn[jname[jn]]
            j = body.add_joint(name=jname[jn], type=jt, axis=list(ax), pos=list(jp), armature=arm,
                               damping=[damp, 0.0, 0.0])
            sj.append(j)
            if jn in plan.joint_spring:
                _, poly, off = plan.joint_spring[jn]
                j.stiffness = poly.tolist()
                j.springref = off
        if body_hook is not None:
            body_hook(spec, body, b, bi)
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
        if bi in plan.site_points and not plan.site_points[bi]:   # point load: the machine's pin
            body.add_geom(default=d_vis, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[visual.beam_mm, 0, 0],
                          density=1e-6, name=b.name)
        elif bi in plan.site_points:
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

    act = spec.add_actuator(name="grip_drive", target="grip_x", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    act.set_to_position(kp=kp, kv=0.0)
    act.ctrlrange = [-10.0 * abs(model.u_max) - 1, 10.0 * abs(model.u_max) + 1]

    meta = {"format": FORMAT, "specimen": lat.spec(), "u_max_mm": float(model.u_max),
            "layout": layout, "cosine": plan.cosine,
            "stiffness": {k: model.meta[k] for k in ("a_N_per_mm", "b_Nmm", "s_Nmm") if k in model.meta},
            "bending": model.meta.get("bending"),
            **({} if (tj := test_of(model).to_json()) is None else {"test": tj}),
            "families": plan.families_meta,
            "dynamics": {"tau_s": dynamics.tau_s, "zeta": dynamics.zeta, **dyn_meta},
            "visual": {k: getattr(visual, k) for k in VisualOptions.__dataclass_fields__},
            "units": "length mm, force N, time s, mass t, energy N*mm, angle rad"}
    if plan.grip_tie is not None:
        meta["grip_tie"] = {"family": plan.grip_tie[0], "machine_point": plan.grip_tie[1]}
    spec.add_text(name=TEXT_NAME, data=json.dumps(meta, separators=(",", ":")))
    remember(spec, sb, sj)
    return spec



def generate(lattice: Lattice, a: float, b: float, s: float, *, u_max: float = 12.0,
             bending: str = "cosine", test=BIAS, **options) -> mujoco.MjSpec:
    """Twin of the paper's model of ``lattice`` with stiffnesses a (N/mm), b and s (N·mm).

    ``u_max`` is the grip travel at λ = 1, mm; ``bending`` 'cosine' (Eq. 1) or
    'quadratic'; other options go to :func:`model_to_spec`.
    """
    return model_to_spec(build_model(lattice, Stiffness(a, b, s), u_max=u_max, bending=bending, test=test),
                         **options)
