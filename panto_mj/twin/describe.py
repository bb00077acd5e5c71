"""The model a MuJoCo twin describes: per-element stiffnesses and laws read back from the compiled twin.

:func:`read_stiffness` reads every spring of an MJCF of the :mod:`panto_mj.twin`
form — generated, or edited by hand — and returns the per-element stiffness of
each family, the recovered paper parameters a (N/mm), b and s (N·mm), and the
elements that break uniformity, named in the shared numbering
(``shared/recording-format.md``): main node k, segment (n1, n2).
:func:`twin_to_model` rebuilds the :class:`~panto_mj.model.Model` those
stiffnesses describe.  Here, apart from :mod:`panto_mj.twin.calibrate` (which
re-exports them and holds the MuJoCo-against-reference check), so that the
quasi-static driver's model correction (:mod:`panto_mj.twin.predict`) can use
them without an import cycle.
"""

import dataclasses
import functools
from dataclasses import dataclass, field

import numpy as np

from ..model.laws import Cosine, Polynomial, Quadratic
from ..model.lattice import Lattice
from .options import MjcfError
from .read import read_twin, twin_test, Twin
from ..model.assembly import Model, build_model
from ..model.terms import Angle, Axial

__all__ = ["Deviation", "Stiffnesses", "read_stiffness", "twin_to_model", "describe_element", "UNIFORM_RTOL"]


UNIFORM_RTOL = 1e-9  # relative spread below which a family counts as uniform
_PARAM = {"a": ("a", "N/mm"), "b": ("b", "N·mm"), "s": ("s", "N·mm")}


@dataclass
class Deviation:
    """One element whose spring differs from its family's common value.

    Attributes: ``family``, ``kind`` ('a', 'b', 's'), ``element`` index,
    ``carrier`` ('joint' or 'tendon') and its MJCF ``name``, ``k`` its linear
    stiffness and ``k_common`` the family's (N/mm or N·mm), ``what`` the
    element in the shared numbering, ``note`` (e.g. a nonlinear coefficient off).
    """

    family: int
    kind: str
    element: int
    carrier: str
    name: str
    k: float
    k_common: float
    what: str
    note: str = ""

    @property
    def ratio(self) -> float:
        return self.k / self.k_common if self.k_common else np.inf

    def __str__(self):
        unit = "N/mm" if self.kind == "a" else "N·mm"
        s = (f"{self.carrier} '{self.name}' ({self.what}): k = {self.k:.6g} {unit}, "
             f"{self.ratio:.4g}× the family's {self.k_common:.6g}")
        return s + (f"; {self.note}" if self.note else "")


@dataclass
class Stiffnesses:
    """What an MJCF says about the springs.

    Attributes
    ----------
    a, b, s : float
        The common (most frequent) stiffness of the axial, bending and shear
        families: N/mm, N·mm, N·mm (NaN if the family is missing).
    k : dict
        family index → (n,) per-element linear stiffness.
    poly : dict
        family index → (n, 3) stiffness polynomial as written (k₁, k₂, k₃).
    laws : dict
        family index → law object recovered from the metadata and coefficients.
    deviations : list of :class:`Deviation`
        Elements breaking uniformity (empty when uniform).
    twin : Twin
    """

    a: float
    b: float
    s: float
    k: dict
    poly: dict
    laws: dict
    deviations: list
    twin: Twin = field(repr=False)

    @property
    def uniform(self) -> bool:
        return not self.deviations

    def as_tuple(self):
        return (self.a, self.b, self.s)


def _common(v):
    """Most frequent value of v (ties: the median of the tied ones)."""
    u, c = np.unique(v, return_counts=True)
    best = u[c == c.max()]
    return float(np.median(best))


def describe_element(lat: Lattice, fam, e: int) -> str:
    """Element ``e`` of family ``fam`` in the shared numbering (main nodes 1-based)."""
    seg_of_point = _segment_of_points(lat)

    def pt(p):
        p = int(p)
        if p < lat.n_main:
            return f"main node {p + 1}"
        if p in seg_of_point:
            (n1, n2), m = seg_of_point[p]
            return f"joint {m} of segment ({n1 + 1}, {n2 + 1})"
        return f"clamp point {p}"

    if isinstance(fam, Axial):
        i, j = (int(x) for x in fam.pairs[e])
        k = _link_index(lat, i, j)
        if k is not None:
            n1, n2 = lat.segments[lat.link_segment[k]]
            first = np.flatnonzero(lat.link_segment == lat.link_segment[k]).tolist()
            return f"link {first.index(k) + 1} of segment ({n1 + 1}, {n2 + 1})"
        return f"spring {pt(i)} – {pt(j)}"
    a, b, c, d = (int(x) for x in fam.quads[e])
    if fam.kind == "s" or (a == c and b != d):
        def ray(r):
            if r in seg_of_point:
                (n1, n2), _ = seg_of_point[r]
                far = n2 if n1 == a else n1
                return f"segment to main node {far + 1}"
            return pt(r)
        return f"pivot at main node {a + 1}, quadrant between {ray(b)} and {ray(d)}"
    if a not in seg_of_point and a >= lat.n_main:
        return f"clamp bending at {pt(b)} (grip)"
    return f"bending at {pt(b)}"


@functools.lru_cache(maxsize=8)
def _segment_of_points(lat: Lattice) -> dict:
    """Intermediate point → ((n1, n2) segment main nodes, 0-based; position 1…subdivisions−1)."""
    out = {}
    by_seg = {}
    for l, sg in enumerate(lat.link_segment):
        by_seg.setdefault(int(sg), []).append(l)
    for s_idx, (n1, n2) in enumerate(lat.segments):
        links = by_seg.get(s_idx, [])
        chain = [int(n1)]
        for l in links:
            i, j = (int(x) for x in lat.links[l])
            chain.append(j if i == chain[-1] else i)
        for m, p in enumerate(chain[1:-1], start=1):
            out[p] = ((int(n1), int(n2)), m)
    return out


def _link_index(lat, i, j):
    hit = np.flatnonzero(((lat.links[:, 0] == i) & (lat.links[:, 1] == j)) |
                         ((lat.links[:, 0] == j) & (lat.links[:, 1] == i)))
    return int(hit[0]) if len(hit) else None


def _law_from(meta_f, poly, where):
    """Law of a family from its metadata; checks each element's coefficients against it."""
    law = meta_f["law"]
    k1 = poly[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        r2, r3 = poly[:, 1] / k1, poly[:, 2] / k1
    if law == "Quadratic":
        obj, e2, e3 = Quadratic(), 0.0, 0.0
    elif law == "Cosine":
        obj, e2, e3 = Cosine(), 0.0, -1.0 / 6.0
    elif law == "Polynomial":
        p = meta_f.get("law_params", {})
        obj, e2, e3 = Polynomial(float(p.get("c3", 0.0)), float(p.get("c4", 0.0))), p.get("c3", 0.0), p.get("c4", 0.0)
    else:
        raise MjcfError(f"{where}: law {law!r} in the metadata is not one panto_mj writes")
    bad = ~(np.isclose(r2, e2, rtol=1e-9, atol=1e-12) & np.isclose(r3, e3, rtol=1e-9, atol=1e-12))
    return obj, bad, (e2, e3)


def read_stiffness(source) -> Stiffnesses:
    """Per-element stiffness of every family of a twin, the recovered a, b, s, and what breaks uniformity.

    ``source``: MJCF path, XML string, MjSpec, MjModel or :class:`~panto_mj.twin.read.Twin`.
    Raises :class:`~panto_mj.twin.options.MjcfError` for a file that is not a twin.
    """
    tw = source if isinstance(source, Twin) else read_twin(source)
    ks, polys, laws, devs = {}, {}, {}, []
    base = build_model(tw.lattice, (1.0, 1.0, 1.0), u_max=tw.meta["u_max_mm"], test=twin_test(tw))
    common = {}
    for f in tw.meta["families"]:
        fi = f["index"]
        poly = tw.element_stiffness(fi).copy()
        # joints entered with coefficient −1 (name ending in 'r') carry (k1, −k2, k3)
        for e in range(f["n"]):
            kind_, i = tw.elements[(fi, e)]
            if kind_ == "joint" and _is_reversed(tw, i):
                poly[e, 1] = -poly[e, 1]
        where = f"family {fi} ('{f['kind']}', {f['law']})"
        if np.any(~np.isfinite(poly)) or np.any(poly[:, 0] <= 0):
            bad = np.flatnonzero(~np.isfinite(poly[:, 0]) | (poly[:, 0] <= 0))
            raise MjcfError(f"{where}: element(s) {bad[:5].tolist()} have a non-positive or non-finite "
                            f"linear stiffness; every spring needs k > 0")
        law, badlaw, _ = _law_from(f, poly, where)
        k = poly[:, 0]
        kc = _common(k)
        common.setdefault(f["kind"], kc)
        fam = _family_structure(base, f, where)
        for e in np.flatnonzero((np.abs(k - kc) > UNIFORM_RTOL * abs(kc)) | badlaw):
            kind_, i = tw.elements[(fi, int(e))]
            name = _carrier_name(tw, kind_, i)
            note = "its nonlinear coefficients do not follow the family's law" if badlaw[e] else ""
            devs.append(Deviation(fi, f["kind"], int(e), kind_, name, float(k[e]), kc,
                                  describe_element(tw.lattice, fam, int(e)), note))
        ks[fi], polys[fi], laws[fi] = k, poly, law
    nan = float("nan")
    return Stiffnesses(common.get("a", nan), common.get("b", nan), common.get("s", nan),
                       ks, polys, laws, devs, tw)


def _is_reversed(tw, jid):
    import mujoco
    return (mujoco.mj_id2name(tw.m, mujoco.mjtObj.mjOBJ_JOINT, jid) or "").endswith("r")


def _carrier_name(tw, kind, i):
    import mujoco
    obj = mujoco.mjtObj.mjOBJ_JOINT if kind == "joint" else mujoco.mjtObj.mjOBJ_TENDON
    return mujoco.mj_id2name(tw.m, obj, i) or f"#{i}"


def _family_structure(base: Model, f: dict, where: str):
    st = f["structure"]
    if isinstance(st, str) and st.startswith("lattice:"):
        ref = base.families[int(st.split(":")[1])]
        return dataclasses.replace(ref)
    pts = np.asarray(st["points"], int)
    rest = np.asarray(st["rest"], float)
    if f["cls"] == "Axial":
        return Axial(pts, rest, np.ones(len(rest)), kind=f["kind"])
    if f["cls"] == "Angle":
        return Angle(pts, rest, np.ones(len(rest)), kind=f["kind"])
    raise MjcfError(f"{where}: family class {f['cls']!r} unknown")


def twin_to_model(source) -> tuple[Model, Stiffnesses]:
    """The :class:`~panto_mj.model.Model` a twin describes (per-element stiffness and laws), and its :class:`Stiffnesses`.

    The cosine law is restored as the paper's b(1 + cos β) (the MJCF carries its
    Taylor polynomial), so the reference solver solves the paper's model.
    """
    st = source if isinstance(source, Stiffnesses) else read_stiffness(source)
    tw = st.twin
    meta = tw.meta
    base = build_model(tw.lattice, (1.0, 1.0, 1.0), u_max=meta["u_max_mm"], test=twin_test(tw))
    fams = []
    for f in meta["families"]:
        fi = f["index"]
        fam = _family_structure(base, f, f"family {fi}")
        fam.k = st.k[fi].copy()
        fam.law = st.laws[fi]
        fams.append(fam)
    mm = dict(base.meta)
    mm.update({"a_N_per_mm": st.a, "b_Nmm": st.b, "s_Nmm": st.s, "source": "mjcf",
               "bending": meta.get("bending")})
    return base.replace(families=fams, meta=mm), st


# --------------------------------------------------------------------------- check
