"""The kinematic plan of a twin: bodies, joints and connects, before any MuJoCo object exists.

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

The clamp points of :mod:`panto_mj.model.lattice` are sites on the grip bodies.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model.assembly import Model, build_model
from ..model.lattice import Lattice
from ..model.loading import test_of
from ..model.terms import Tie
from .effects import EffectCarriers, grip_tie as _grip_tie
from .options import _ang, _HINGE, _SLIDE, LAYOUTS, MjcfError, VisualOptions
from .springs import SpringCarriers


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




class _Plan(SpringCarriers, EffectCarriers):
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
        test = test_of(model)
        self.grip_tie = _grip_tie(model)           # (family, machine point) of grip compliance, or None
        gr = 2 if self.grip_tie else 1             # body index of the right grip
        axis = (float(test.direction[0]), float(test.direction[1]), 0.0)   # the machine's travel
        # point load: the machine holds one main node by a pin, on a slide along its direction
        self.pinned = test.loaded_node(lat) if test.kind == "point_load" else None
        if self.pinned is not None and (layout != "star" or self.grip_tie):
            raise MjcfError(f"point_load twins need layout 'star' and no grip compliance (got layout {layout!r})")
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
            at = X0[self.pinned].copy() if self.pinned is not None else cx(right)
            self._add_body(_Body("grip_right", -1, -1, at, 0.0, joints=[("grip_x", _SLIDE, axis, (0, 0, 0))]))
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
        if layout in ("star", "layers"):
            self._stars(dir_z, by_layer=layout == "layers")
        for f, nodes in enumerate(lat.fibers if layout not in ("star", "layers") else ()):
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

    def _stars(self, dir_z, by_layer=False):
        """One tree per main node: its half-segments as rays; connects at segment midpoints.

        ``by_layer`` (layout ``layers``): one tree per fiber layer at each pivot, the two pinned
        by a connect at the pivot, so a pivot can come apart at run time (rupture)."""
        lat = self.lat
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
            groups = [rays[c]]
            if by_layer:
                fam = lambda seq: int(lat.link_family[self.link_of[(seq[0], seq[1])]])
                groups = [[r for r in rays[c] if fam(r[0]) == k] for k in (0, 1)]
            for group in groups:
                if group:
                    self._star(c, group)

    def _star(self, c, group):
        """One free tree rooted at main node c holding the rays of ``group``."""
        X0 = self.lat.X0
        (seq1, z1), rest = group[0], group[1:]
        th = _ang(X0[seq1[1]] - X0[c])
        name = self._new_copy(c)
        if c == self.pinned:   # a pin on the machine's slide: the node turns, it does not translate
            root = self._add_body(_Body(name, c, 1, X0[c].copy(), th, joints=[
                (f"{name}_r", _HINGE, (0, 0, 1), (0, 0, 0))]))
        else:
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



def _check_boundary(model: Model):
    lat = model.lattice
    if _grip_tie(model) is not None:
        return
    ref = build_model(lat, (1.0, 1.0, 1.0), u_max=model.u_max, test=test_of(model))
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
        raise MjcfError(f"the model's boundary conditions differ from those of its test "
                        f"({test_of(model).label()}: see panto_mj.model.loading); the MJCF generator "
                        f"supports only those")
