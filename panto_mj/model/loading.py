"""The tests a specimen is put through, as boundary-condition sets of one lattice model.

A :class:`LoadCase` says which points the machine holds and how they move per
mm of machine travel u (the model's ``ū``); the reaction R = ū·∂E/∂x is the
machine's force along its own direction (N), so ``u_mm``/``R_N`` of a
recording mean "travel and reaction along the test's direction" for every
test:

* ``bias_extension`` (the seed paper's test): both grips clamp (end nodes and
  end directions, :mod:`panto_mj.model.lattice`); the right grip moves along
  +x by u; R is its x reaction, positive in tension;
* ``shear``: both grips clamp; the right grip moves along +y by u; R is its
  y reaction;
* ``point_load``: the left grip clamps; there is no right grip (the i = nx
  nodes are ordinary edge nodes).  One main node ``node`` (1-based; default
  the right-edge node with the smallest |y|, ties to the lower number) has its
  position prescribed — u along ``direction_deg`` (from +x), 0 across it —
  with its fibers free to turn (a pin); R is its reaction along that
  direction;
* ``compression``: bias extension with u < 0, followed past the in-plane
  buckling limit point by the arc-length method (seed paper Eqs. 8–15).
  The perfect sheet is mirror-symmetric about y = 0, so its sideways
  buckling is a bifurcation; ``misalignment_deg`` (the angle between the
  grip's travel and the x axis, a machine imperfection) turns it into the
  limit point a real test shows.
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .lattice import Lattice

__all__ = ["LoadCase", "LoadCaseError", "KINDS", "BIAS", "test_of"]

KINDS = ("bias_extension", "shear", "point_load", "compression")
_OPTIONS = ("node", "direction_deg", "misalignment_deg")
_DIRECTION = {"bias_extension": 0.0, "shear": 90.0, "compression": 0.0}


class LoadCaseError(InputError):
    """A test was asked for with options it does not have or values it cannot take."""


def _real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


@dataclass(frozen=True)
class LoadCase:
    """One test of a specimen.

    Parameters
    ----------
    kind : str
        One of ``bias_extension``, ``shear``, ``point_load``, ``compression``.
    node : int, optional
        ``point_load`` only: the 1-based main node whose position the machine
        prescribes (default: right-edge node with the smallest |y|, ties to the lower number).
    direction_deg : float, optional
        ``point_load`` only: direction of the travel u, degrees from +x (default 90).
    misalignment_deg : float, optional
        ``compression`` only: angle of the grip's travel to the x axis, degrees (default 0).
    """

    kind: str = "bias_extension"
    node: int | None = None
    direction_deg: float | None = None
    misalignment_deg: float | None = None

    def __post_init__(self):
        if self.kind not in KINDS:
            raise LoadCaseError(f"test kind {self.kind!r} is unknown; use one of {', '.join(KINDS)}")
        own = {"point_load": ("node", "direction_deg"), "compression": ("misalignment_deg",)}
        extra = [k for k in _OPTIONS if getattr(self, k) is not None and k not in own.get(self.kind, ())]
        if extra:
            raise LoadCaseError(f"test {self.kind!r} takes no option {', '.join(extra)} (point_load has "
                                f"node and direction_deg, compression misalignment_deg)")
        m = self.misalignment_deg
        if m is not None and not (_real(m) and math.isfinite(m) and abs(m) < 45):
            raise LoadCaseError(f"compression misalignment_deg = {m!r}: expected a finite angle in degrees, "
                                f"|angle| < 45 (a small imperfection of the machine)")
        if self.kind != "point_load":
            return
        if self.node is not None and not (isinstance(self.node, (int, np.integer))
                                          and not isinstance(self.node, bool) and self.node >= 1):
            raise LoadCaseError(f"point_load node = {self.node!r}: expected a 1-based main-node number ≥ 1")
        if self.direction_deg is not None and not (_real(self.direction_deg)
                                                   and math.isfinite(self.direction_deg)):
            raise LoadCaseError(f"point_load direction_deg = {self.direction_deg!r}: expected a finite "
                                f"angle in degrees from +x")

    # ------------------------------------------------------------ geometry
    @property
    def grips(self) -> str:
        """Sides held by a grip: 'left' for the point load, else 'both'."""
        return "left" if self.kind == "point_load" else "both"

    @property
    def angle_deg(self) -> float:
        """Direction of the machine travel, degrees from +x."""
        if self.kind == "point_load":
            return 90.0 if self.direction_deg is None else float(self.direction_deg)
        if self.kind == "compression" and self.misalignment_deg is not None:
            return float(self.misalignment_deg)
        return _DIRECTION[self.kind]

    @property
    def direction(self) -> np.ndarray:
        """Unit vector of the machine travel (x, y)."""
        t = math.radians(self.angle_deg)
        if self.angle_deg == 0:
            return np.array([1.0, 0.0])
        if self.angle_deg == 90:
            return np.array([0.0, 1.0])
        return np.array([math.cos(t), math.sin(t)])

    @property
    def travel_sign(self) -> int:
        """−1 for compression (u < 0), +1 otherwise."""
        return -1 if self.kind == "compression" else 1

    def lattice(self, lattice: Lattice) -> Lattice:
        """The specimen with this test's grips."""
        return lattice.with_grips(self.grips)

    def loaded_node(self, lattice: Lattice) -> int:
        """0-based main node the point load acts on (point_load only)."""
        if self.kind != "point_load":
            raise LoadCaseError(f"test {self.kind!r} has no loaded node; its grip moves")
        ij, X = lattice.main_ij, lattice.X0
        if self.node is None:
            right = np.flatnonzero(ij[:, 0] == lattice.nx)
            return int(right[np.lexsort((right, np.abs(X[right, 1])))][0])
        k = int(self.node)
        if k > lattice.n_main:
            raise LoadCaseError(f"point_load node = {k}: the {lattice.nx}x{lattice.ny} lattice has main "
                                f"nodes 1..{lattice.n_main}")
        if ij[k - 1, 0] == 0:
            raise LoadCaseError(f"point_load node = {k} is held by the left grip (i = 0); choose a node "
                                f"with i > 0, e.g. the default (right edge, smallest |y|)")
        return k - 1

    def boundary(self, lattice: Lattice):
        """(prescribed point indices, ū (2·points,)) of this test on ``lattice`` (with its grips)."""
        lat = self.lattice(lattice)
        ubar = np.zeros(2 * lat.n_nodes)
        if self.kind == "point_load":
            k = self.loaded_node(lat)
            ubar[2 * k: 2 * k + 2] = self.direction
            return np.concatenate([lat.left_grip, [k]]).astype(int), ubar
        d = self.direction
        ubar[2 * lat.right_grip] = d[0]
        ubar[2 * lat.right_grip + 1] = d[1]
        return lat.prescribed, ubar

    # ------------------------------------------------------------- format
    def to_json(self) -> dict | None:
        """The recording's ``test`` object (None for bias extension: key absent)."""
        if self.kind == "bias_extension":
            return None
        out = {"kind": self.kind}
        if self.node is not None:
            out["node"] = int(self.node)
        for k in ("direction_deg", "misalignment_deg"):
            if getattr(self, k) is not None:
                out[k] = float(getattr(self, k))
        return out

    @classmethod
    def from_json(cls, obj) -> "LoadCase":
        """A LoadCase from a recording's ``test`` object (None: bias extension)."""
        if obj is None:
            return BIAS
        if not isinstance(obj, dict):
            raise LoadCaseError(f"'test' is {obj!r}; expected an object such as {{\"kind\": \"shear\"}}")
        allowed = ("kind",) + _OPTIONS
        unknown = [k for k in obj if k not in allowed]
        if unknown:
            raise LoadCaseError(f"'test' has unknown key(s) {', '.join(map(repr, unknown))}; allowed keys "
                                f"are {', '.join(allowed)}")
        if "kind" not in obj:
            raise LoadCaseError(f"'test' lacks 'kind'; expected one of {', '.join(KINDS)}")
        return cls(obj["kind"], **{k: obj.get(k) for k in _OPTIONS})

    def label(self) -> str:
        """Short human name, e.g. 'point_load (node 10, 90°)'."""
        if self.kind == "compression" and self.misalignment_deg:
            return f"compression (misaligned {self.misalignment_deg:g}°)"
        if self.kind != "point_load":
            return self.kind
        node = "default node" if self.node is None else f"node {self.node}"
        return f"point_load ({node}, {self.angle_deg:g}°)"


BIAS = LoadCase()


def test_of(model) -> LoadCase:
    """The LoadCase a model was built for (bias extension for models built before tests existed)."""
    return model.meta.get("test", BIAS)
