"""The pantographic lattice of ``docs/recording-format.md`` (any fiber angle α).

Main nodes sit at (i·p, j·p·tan(α/2)) for 0 ≤ i ≤ nx, −ny ≤ j ≤ ny,
i + j − ny even; α = ``fiber_angle_deg`` is the angle between the two fiber
families (90° by default: the ±45° bias specimen of
``shared/recording-format.md``, main nodes at (i·p, j·p)).  Fibers run along
i − j = const (at +α/2 to x) and i + j = const (at −α/2); a segment is
p/cos(α/2) long.  Each pivot quadrant has the rest angle it has in the
reference configuration: α for the quadrants that contain the ±x directions,
180° − α for those that contain ±y (seed paper Eq. 3 measured from its own
rest angle).  Each fiber segment between neighbouring main nodes is cut into
``subdivisions`` equal rigid-but-extensible links (the paper's
h-refinement, seed paper §2.1).

``grips`` says which sides are clamped: ``"both"`` (bias extension, shear,
compression) or ``"left"`` (point load): then the i = nx nodes are ordinary
edge nodes — a pivot where two fibers meet, a free fiber end where one ends.

Node arrays hold *every* point of the discrete model, in this order:

1. main nodes, in the format's numbering (index k − 1 is main node k),
2. intermediate elastic joints, fiber by fiber,
3. clamp points: for every fiber end held by a grip, a point one link
   behind the end along the fiber's reference direction.  It moves rigidly
   with the grip, so the bending spring at the end joint (Eq. 1) holds the
   end direction: this is how a grip "clamps the end direction".
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Lattice", "LatticeError", "paper_specimen"]


class LatticeError(ValueError):
    """An impossible lattice was asked for."""


@dataclass(frozen=True, eq=False)
class Lattice:
    """Topology and reference geometry of a pantographic bias-extension sheet.

    Parameters
    ----------
    nx : int
        Number of pitches along x (even, ≥ 2).  The grips sit at i = 0 and i = nx.
    ny : int
        Half-height in pitches (≥ 1): main nodes span −ny ≤ j ≤ ny.
    pitch_mm : float
        Pitch p between main-node rows and columns, mm (> 0).
    subdivisions : int
        Links per fiber segment (≥ 1); ``subdivisions − 1`` intermediate joints.
    fiber_angle_deg : float
        Angle α between the two fiber families, degrees (0 < α < 180; 90 = ±45° fibers).
    grips : {'both', 'left'}
        Sides held by a grip (``'left'``: no right grip, as in the point-load test).
    """

    nx: int = 6
    ny: int = 1
    pitch_mm: float = 13.0
    subdivisions: int = 4
    fiber_angle_deg: float = 90.0
    grips: str = "both"
    # derived, filled in __post_init__
    X0: np.ndarray = field(init=False, repr=False)
    main_ij: np.ndarray = field(init=False, repr=False)
    fibers: tuple = field(init=False, repr=False)
    links: np.ndarray = field(init=False, repr=False)
    link_segment: np.ndarray = field(init=False, repr=False)
    link_family: np.ndarray = field(init=False, repr=False)
    segments: np.ndarray = field(init=False, repr=False)
    bends: np.ndarray = field(init=False, repr=False)
    bend_links: np.ndarray = field(init=False, repr=False)
    pivot_quads: np.ndarray = field(init=False, repr=False)
    quad_pivot: np.ndarray = field(init=False, repr=False)
    quad_links: np.ndarray = field(init=False, repr=False)
    quad_rest: np.ndarray = field(init=False, repr=False)
    pivots: np.ndarray = field(init=False, repr=False)
    left_grip: np.ndarray = field(init=False, repr=False)
    right_grip: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        _validate(self.nx, self.ny, self.pitch_mm, self.subdivisions, self.fiber_angle_deg, self.grips)
        _build(self)

    # ------------------------------------------------------------------ sizes
    @property
    def n_main(self) -> int:
        """Number of main nodes (grip nodes and pivots)."""
        return len(self.main_ij)

    @property
    def n_nodes(self) -> int:
        """Number of points of the discrete model, clamp points included."""
        return len(self.X0)

    @property
    def alpha_rad(self) -> float:
        """Angle α between the fiber families, rad."""
        return float(np.deg2rad(self.fiber_angle_deg))

    @property
    def row_spacing_mm(self) -> float:
        """y spacing of main-node rows, p·tan(α/2), mm (exactly p at α = 90°)."""
        return float(self.pitch_mm * _tan_half(self.fiber_angle_deg))

    @property
    def link_length_mm(self) -> float:
        """Reference link length ℓ = p / (cos(α/2) · subdivisions), mm (p·√2/subdivisions at 90°)."""
        return self.segment_length_mm / self.subdivisions

    @property
    def segment_length_mm(self) -> float:
        """Reference length L = p / cos(α/2) of one fiber segment between main nodes, mm."""
        return float(self.pitch_mm * np.sqrt(1.0 + _tan_half(self.fiber_angle_deg) ** 2))

    @property
    def prescribed(self) -> np.ndarray:
        """Indices of points moved by the grips (grip main nodes and clamp points)."""
        return np.concatenate([self.left_grip, self.right_grip])

    @property
    def free(self) -> np.ndarray:
        """Indices of points whose positions are unknowns."""
        mask = np.ones(self.n_nodes, bool)
        mask[self.prescribed] = False
        return np.flatnonzero(mask)

    def describe(self) -> str:
        """One line: counts of nodes, pivots, fibers, segments, links."""
        ang = "" if self.fiber_angle_deg == 90 else f"α = {self.fiber_angle_deg:g}°, "
        return (f"{self.nx}x{self.ny} lattice, p = {self.pitch_mm:g} mm, {ang}"
                f"{self.subdivisions} links/segment: {self.n_main} main nodes, "
                f"{len(self.pivots)} pivots, {len(self.fibers)} fibers, "
                f"{len(self.segments)} segments, {len(self.links)} links, "
                f"{2 * len(self.free)} free dofs")

    def spec(self) -> dict:
        """The ``specimen`` dict of the recording format (``fiber_angle_deg`` only when ≠ 90)."""
        out = {"nx": self.nx, "ny": self.ny, "pitch_mm": float(self.pitch_mm),
               "subdivisions": self.subdivisions}
        if self.fiber_angle_deg != 90:
            out["fiber_angle_deg"] = float(self.fiber_angle_deg)
        return out

    def with_grips(self, grips: str) -> "Lattice":
        """The same specimen held on the sides ``grips`` ('both' or 'left')."""
        if grips == self.grips:
            return self
        return Lattice(self.nx, self.ny, self.pitch_mm, self.subdivisions, self.fiber_angle_deg, grips)


def paper_specimen() -> Lattice:
    """The seed paper's specimen: nx = 6, ny = 1, p = 13 mm, 4 links per segment."""
    return Lattice(6, 1, 13.0, 4)


GRIPS = ("both", "left")


def _tan_half(alpha_deg) -> float:
    """tan(α/2), exactly 1 for α = 90° (so the default lattice is the ±45° one to the last bit)."""
    return 1.0 if alpha_deg == 90 else float(np.tan(np.deg2rad(alpha_deg) / 2.0))


def _validate(nx, ny, pitch_mm, subdivisions, fiber_angle_deg=90.0, grips="both"):
    problems = []
    if not (isinstance(nx, (int, np.integer)) and nx >= 2 and nx % 2 == 0):
        problems.append(f"nx = {nx!r}: must be an even integer ≥ 2 (the grips sit at i = 0 and i = nx)")
    if not (isinstance(ny, (int, np.integer)) and ny >= 1):
        problems.append(f"ny = {ny!r}: must be an integer ≥ 1 (nodes span −ny ≤ j ≤ ny)")
    if not (np.isscalar(pitch_mm) and np.isfinite(pitch_mm) and pitch_mm > 0):
        problems.append(f"pitch_mm = {pitch_mm!r}: must be a finite length > 0 mm")
    if not (isinstance(subdivisions, (int, np.integer)) and subdivisions >= 1):
        problems.append(f"subdivisions = {subdivisions!r}: must be an integer ≥ 1 (links per fiber segment)")
    if not (np.isscalar(fiber_angle_deg) and not isinstance(fiber_angle_deg, (bool, str))
            and np.isfinite(fiber_angle_deg) and 0 < fiber_angle_deg < 180):
        problems.append(f"fiber_angle_deg = {fiber_angle_deg!r}: must be an angle strictly between 0 and "
                        f"180 degrees (90 = fibers at ±45°)")
    if grips not in GRIPS:
        problems.append(f"grips = {grips!r}: use 'both' (grips at i = 0 and i = nx) or 'left' (point load)")
    if problems:
        raise LatticeError("impossible lattice: " + "; ".join(problems))


def _angle(v):
    return np.arctan2(v[..., 1], v[..., 0])


def _build(lat: Lattice):
    nx, ny, p, nsub = lat.nx, lat.ny, float(lat.pitch_mm), lat.subdivisions
    h = p * _tan_half(lat.fiber_angle_deg)     # row spacing p·tan(α/2)
    ij = [(i, j) for i in range(nx + 1) for j in range(-ny, ny + 1) if (i + j - ny) % 2 == 0]
    ij.sort(key=lambda t: (t[0], -t[1]))  # by x, ties by decreasing y
    main_ij = np.array(ij, dtype=int)
    index = {t: k for k, t in enumerate(ij)}
    pts = [(p * float(t[0]), h * float(t[1])) for t in ij]

    # fibers: chains of main nodes along the two diagonal families
    chains, families = [], []
    for fam, d in enumerate(((1, 1), (1, -1))):
        starts = [t for t in ij if (t[0] - d[0], t[1] - d[1]) not in index]
        for t in starts:
            chain = [t]
            while (chain[-1][0] + d[0], chain[-1][1] + d[1]) in index:
                chain.append((chain[-1][0] + d[0], chain[-1][1] + d[1]))
            if len(chain) >= 2:
                chains.append([index[c] for c in chain])
                families.append(fam)

    fibers, links, link_seg, segments, bends, bend_links, link_fam = [], [], [], [], [], [], []
    for chain, fam in zip(chains, families):
        nodes = [chain[0]]
        for a, b in zip(chain[:-1], chain[1:]):
            segments.append((a, b))
            xa, xb = np.array(pts[a]), np.array(pts[b])
            for m in range(1, nsub):
                pts.append(tuple(xa + (xb - xa) * m / nsub))
                nodes.append(len(pts) - 1)
            nodes.append(b)
            for k in range(nsub):
                links.append((nodes[-nsub - 1 + k], nodes[-nsub + k]))
                link_seg.append(len(segments) - 1)
                link_fam.append(fam)
        fibers.append(np.array(nodes))
    links = np.array(links, dtype=int)
    link_of = {(int(a), int(b)): k for k, (a, b) in enumerate(links)}
    link_of.update({(b, a): k for (a, b), k in list(link_of.items())})

    # bending triples along fibers (Eq. 1); clamp points at grip ends
    right_held = lat.grips == "both"
    left = [k for k, t in enumerate(ij) if t[0] == 0]
    right = [k for k, t in enumerate(ij) if t[0] == nx] if right_held else []
    clamp_left, clamp_right = [], []
    for nodes in fibers:
        for m in range(1, len(nodes) - 1):
            bends.append((nodes[m - 1], nodes[m], nodes[m + 1]))
            bend_links.append((link_of[(int(nodes[m - 1]), int(nodes[m]))],
                               link_of[(int(nodes[m]), int(nodes[m + 1]))]))
        for end, nxt in ((nodes[0], nodes[1]), (nodes[-1], nodes[-2])):
            side = (clamp_left if ij[end][0] == 0 else
                    clamp_right if ij[end][0] == nx and right_held else None)
            if side is None:
                continue
            xe, xn = np.array(pts[end]), np.array(pts[nxt])
            pts.append(tuple(2 * xe - xn))
            side.append(len(pts) - 1)
            lk = link_of[(int(end), int(nxt))]
            bends.append((len(pts) - 1, end, nxt))
            bend_links.append((lk, lk))
    X0 = np.array(pts, float)

    # pivots: every non-grip main node where two fibers meet (a free fiber end, one ray, is
    # no pivot); quadrant angles between cyclic rays, rest angle as in the reference (Eq. 3)
    nbrs = {k: [] for k in range(len(ij))}
    for nodes in fibers:
        for m, n in enumerate(nodes):
            if n < len(ij):
                if m > 0:
                    nbrs[int(n)].append(int(nodes[m - 1]))
                if m < len(nodes) - 1:
                    nbrs[int(n)].append(int(nodes[m + 1]))
    gripped = set(left) | set(right)
    pivots = np.array([k for k, t in enumerate(ij) if k not in gripped and len(nbrs[k]) >= 2], dtype=int)
    alpha = lat.alpha_rad
    quads, quad_piv, quad_links, quad_rest = [], [], [], []
    for c in pivots:
        ray = sorted(nbrs[c], key=lambda n: _angle(X0[n] - X0[c]) % (2 * np.pi))
        if len(ray) not in (2, 4):  # pragma: no cover - impossible by construction
            raise LatticeError(f"main node {c + 1} has {len(ray)} fiber rays; expected 2 or 4")
        pairs = list(zip(ray, ray[1:] + ray[:1])) if len(ray) == 4 else [tuple(ray)]
        for r1, r2 in pairs:
            turn = (_angle(X0[r2] - X0[c]) - _angle(X0[r1] - X0[c])) % (2 * np.pi)
            if len(ray) == 2 and turn > np.pi:
                r1, r2 = r2, r1
                turn = 2 * np.pi - turn
            quads.append((c, r1, r2))
            # rest angle α (quadrant holding ±x) or 180° − α (holding ±y); π/2 exactly at 90°
            quad_rest.append(alpha if abs(turn - alpha) <= abs(turn - (np.pi - alpha)) else np.pi - alpha)
            quad_piv.append(c)
            quad_links.append((link_of[(int(c), r1)], link_of[(int(c), r2)]))

    object.__setattr__(lat, "X0", X0)
    object.__setattr__(lat, "main_ij", main_ij)
    object.__setattr__(lat, "fibers", tuple(fibers))
    object.__setattr__(lat, "links", links)
    object.__setattr__(lat, "link_segment", np.array(link_seg, dtype=int))
    object.__setattr__(lat, "link_family", np.array(link_fam, dtype=int))  # 0: +α/2, 1: −α/2
    object.__setattr__(lat, "segments", np.array(segments, dtype=int))
    object.__setattr__(lat, "bends", np.array(bends, dtype=int))
    object.__setattr__(lat, "bend_links", np.array(bend_links, dtype=int))
    object.__setattr__(lat, "pivot_quads", np.array(quads, dtype=int))
    object.__setattr__(lat, "quad_pivot", np.array(quad_piv, dtype=int))
    object.__setattr__(lat, "quad_links", np.array(quad_links, dtype=int))
    object.__setattr__(lat, "quad_rest", np.array(quad_rest, float))
    object.__setattr__(lat, "pivots", pivots)
    object.__setattr__(lat, "left_grip", np.array(left + clamp_left, dtype=int))
    object.__setattr__(lat, "right_grip", np.array(right + clamp_right, dtype=int))
