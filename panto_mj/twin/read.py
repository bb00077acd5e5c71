"""Reading a twin back: the compiled model, its mapping to points and elements, configurations.

Mapping.  Every spring carrier (joint or tendon) is named after its element,
``<kind><family>_<element>`` (``a0_12`` axial element 12 of family 0,
``b1_7``, ``s2_20``; a trailing ``r`` marks a joint entered with coefficient
−1, which carries (k₁, −k₂, k₃)); bodies are ``N<k>`` for main node k
(shared numbering) and ``P<i>`` for model point i, with ``_c<n>`` for extra
copies; a ``<custom><text name="panto_mj">`` element holds JSON metadata
(lattice, grip travel, families and laws).  :func:`read_twin` reads it all
back from any MJCF of this form; :mod:`panto_mj.twin.calibrate` turns it back
into stiffnesses.  Write files with :func:`write_model` / :func:`to_xml`:
``MjSpec.to_xml`` alone keeps only 6 significant digits.
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from ..model.assembly import Model
from ..model.lattice import Lattice, LatticeError
from ..model.loading import LoadCase
from .cache import load_model
from .options import _ang, _wrap, FORMAT, TEXT_NAME, _NAME, _HINGE, _SLIDE, MjcfError

__all__ = ['Twin', 'read_twin', 'qpos_from_positions', 'PositionMap', 'energy_check']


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
                m = load_model(path)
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
        lat = Lattice(**{k: meta["specimen"][k] for k in ("nx", "ny", "pitch_mm", "subdivisions")},
                      fiber_angle_deg=meta["specimen"].get("fiber_angle_deg", 90.0))
    except (KeyError, TypeError, LatticeError) as exc:
        raise MjcfError(f"{where}: metadata 'specimen' is not a lattice ({exc})") from None
    try:
        lat = LoadCase.from_json(meta.get("test")).lattice(lat)
    except ValueError as exc:
        raise MjcfError(f"{where}: metadata 'test' is not a test ({exc}); regenerate the model") from None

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
    One call builds a :class:`PositionMap`; keep one to map many configurations.
    """
    return PositionMap(tw)(X)


class PositionMap:
    """:func:`qpos_from_positions` of one twin, with everything that does not depend on the points computed once.

    The twin's structure (body kinds, the model point at each link's hinge, reference angles) is read
    here; a call is then a few vectorised NumPy operations over the bodies of each kind (links, free
    roots, their slide-only children, pinned roots) and a loop over the grips: ~0.2 ms on 20×3
    against ~9 ms for building the map (an MjData, the reference kinematics, a point lookup per link).
    """

    def __init__(self, tw: Twin, data: mujoco.MjData | None = None):
        m, lat = tw.m, tw.lattice
        self.tw = tw
        X0 = lat.X0
        if data is None:
            d = mujoco.MjData(m)
            mujoco.mj_kinematics(m, d)  # reference pose: qpos0 = 0
            xquat, xanchor = d.xquat, d.xanchor
        else:
            # the caller's data (a Simulator's: allocating one costs 1-15 ms on 20x3, its arena being
            # large); its qpos is put back, its kinematics are left at the reference pose
            d, q = data, data.qpos.copy()
            d.qpos[:] = m.qpos0
            mujoco.mj_kinematics(m, d)
            xquat, xanchor = d.xquat.copy(), d.xanchor.copy()
            d.qpos[:] = q
        ang0 = self.ang0 = 2 * np.arctan2(xquat[:, 3], xquat[:, 0])
        nb = m.nbody
        bp = -np.ones(nb, int)
        pb = np.asarray(tw.point_body, int)
        bp[pb[pb >= 0]] = np.flatnonzero(pb >= 0)
        if tw.copies:
            cp = np.array(tw.copies, int)
            bp[cp[:, 1]] = cp[:, 0]
        nj, ja = m.body_jntnum, m.body_jntadr
        jt = lambda k: np.where(nj > k, m.jnt_type[np.minimum(ja + k, m.njnt - 1)], -1)
        t0, t1, t2 = jt(0), jt(1), jt(2)
        qa = lambda k: m.jnt_qposadr[np.minimum(ja + k, m.njnt - 1)]
        self.qa = (qa(0), qa(1), qa(2))
        par = self.par = m.body_parentid
        idx = np.arange(nb)
        has = bp >= 0
        is_root = has & (nj == 3) & (t0 == _SLIDE) & (t1 == _SLIDE) & (t2 == _HINGE)
        is_pin = has & (nj == 1) & (t0 == _HINGE)
        is_sl = has & (nj == 1) & (t0 == _SLIDE)
        is_link = has & (nj == 2) & (t0 == _HINGE) & (t1 == _SLIDE)
        is_grip = ~has & (idx > 0)
        bad = idx[(idx > 0) & ~(is_root | is_pin | is_sl | is_link | is_grip)]
        if len(bad):
            b = int(bad[0])
            types = [int(m.jnt_type[j]) for j in range(ja[b], ja[b] + nj[b])]
            raise MjcfError(f"body {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)!r}: joints of types {types} "
                            f"are not of a panto_mj twin")
        stretch_child = -np.ones(nb, int)
        stretch_child[par[is_sl]] = idx[is_sl]
        test = twin_test(tw)
        self.ref = lat.right_grip[0] if len(lat.right_grip) else test.loaded_node(lat)
        self.direction = np.asarray(test.direction, float)
        tie = tw.meta.get("grip_tie")
        grips = []                                               # (body, what) in tree order
        for b in idx[is_grip]:
            what = None
            if nj[b] == 1 and t0[b] == _SLIDE:
                name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(b))
                what = ("machine" if tie and name == "grip_machine" else
                        "tied" if tie and name == "grip_right" else "grip")
            grips.append((int(b), what))
        self.grips, self.tie = grips, tie
        self.roots = []
        wrap = lambda a: (a + math.pi) % (2 * math.pi) - math.pi
        atan = lambda v: np.arctan2(v[:, 1], v[:, 0])
        for sel, free in ((is_root, True), (is_pin, False)):   # free roots / pinned roots, along their slide child
            b = idx[sel]
            if not len(b):
                continue
            p, o = bp[b], bp[stretch_child[b]]
            sgn = np.where(np.abs(wrap(atan(X0[p] - X0[o]) - ang0[b])) < 1e-6, 1.0, -1.0)
            self.roots.append((b, p, o, sgn, free))
        b = idx[is_link]                                         # link bodies: hinge at the near end, then stretch
        self.links = None
        if len(b):
            near = _point_at(X0, xanchor[ja[b], :2])
            if np.any(near < 0):
                k = int(b[np.flatnonzero(near < 0)[0]])
                raise MjcfError(f"body {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, k)!r}: its hinge is not "
                                f"at a model point")
            p = bp[b]
            self.links = (b, p, near, np.hypot(*(X0[p] - X0[near]).T))
        sl = idx[is_sl]                                          # near end of a free root link: slides back along it
        pp, p = bp[par[sl]], bp[sl]
        self.slides = (sl, pp, p, np.hypot(*(X0[pp] - X0[p]).T))
        self.nq, self.nbody = m.nq, nb

    def __call__(self, X: np.ndarray) -> np.ndarray:
        """qpos (nq,) putting the twin on the points ``X`` (n_points, 2), mm."""
        m, lat = self.tw.m, self.tw.lattice
        X = np.asarray(X, float)
        X0 = lat.X0
        q = np.zeros(self.nq)
        ang0, par = self.ang0, self.par
        qa0, qa1, qa2 = self.qa
        ang = np.zeros(self.nbody)
        wrap = lambda a: (a + math.pi) % (2 * math.pi) - math.pi
        atan = lambda v: np.arctan2(v[:, 1], v[:, 0])
        ref = self.ref
        gx = float((X[ref] - X0[ref]) @ self.direction)          # the machine's travel along its direction
        for b, what in self.grips:                               # grip bodies, in tree order
            ang[b] = ang0[b]
            if what == "machine":                                # the machine's point (grip compliance)
                mp = self.tie["machine_point"]
                q[qa0[b]] = X[mp, 0] - X0[lat.right_grip[0], 0] if len(X) > mp else gx
            elif what == "tied":                                 # the grip on its tie slide, relative to the machine
                q[qa0[b]] = gx - q[m.jnt_qposadr[m.body_jntadr[par[b]]]]
            elif what == "grip":
                q[qa0[b]] = gx
        for b, p, o, sgn, free in self.roots:
            ang[b] = atan(sgn[:, None] * (X[p] - X[o]))
            if free:
                dp = X[p] - X0[p]
                c, s_ = np.cos(ang0[b]), np.sin(ang0[b])
                q[qa0[b]], q[qa1[b]] = c * dp[:, 0] + s_ * dp[:, 1], -s_ * dp[:, 0] + c * dp[:, 1]
                q[qa2[b]] = wrap(ang[b] - ang0[b])
            else:
                q[qa0[b]] = wrap(ang[b] - ang0[b])
        if self.links is not None:
            b, p, near, L0 = self.links
            ang[b] = atan(X[p] - X[near])
            q[qa1[b]] = np.hypot(*(X[p] - X[near]).T) - L0
        sl, pp, p, L0 = self.slides
        q[qa0[sl]] = np.hypot(*(X[pp] - X[p]).T) - L0
        ang[sl] = ang[par[sl]]
        if self.links is not None:
            b = self.links[0]
            # a link's parent is a grip, a root, a slide-only body or a link: all angles are known now
            q[qa0[b]] = wrap(ang[b] - ang[par[b]] - (ang0[b] - ang0[par[b]]))
        return q


def _point_at(X0, P):
    """Index of the point of ``X0`` (n, 2) at each position of ``P`` (m, 2) to 1e-6 mm, −1 where none is
    (a sorted search on the rounded coordinates: a dict lookup per position cost ~5 ms on 20×3)."""
    def keys(A):
        r = np.round(np.asarray(A, float) * 1e6).astype(np.int64)
        return r[:, 0] * (1 << 32) + r[:, 1]        # |coordinates| < 2^31 µm·1e-3 = 2 km
    k0, kp = keys(X0), keys(P)
    order = np.argsort(k0, kind="stable")
    pos = np.clip(np.searchsorted(k0[order], kp), 0, len(k0) - 1)
    hit = k0[order][pos] == kp
    return np.where(hit, order[pos], -1)


def twin_test(tw):
    """The LoadCase of a twin (from its metadata; bias extension when absent)."""
    return LoadCase.from_json(tw.meta.get("test"))


def energy_check(tw: Twin, model: Model, q: np.ndarray, lam: float) -> tuple[float, float]:
    """(E_mujoco, E_model) at the model state (q, λ): ``mj_energyPos`` vs :meth:`Model.evaluate`, N·mm."""
    X = model.positions(q, lam)
    d = mujoco.MjData(tw.m)
    d.qpos[:] = qpos_from_positions(tw, X)
    mujoco.mj_fwdPosition(tw.m, d)
    mujoco.mj_energyPos(tw.m, d)
    return float(d.energy[0]), float(model.evaluate(q, lam, hessian=False).E)
