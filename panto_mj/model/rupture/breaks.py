"""Applying breaks to a model: the rupture modifier.

``break_elements(model, pivots, links)`` returns a new Model (the input is
not touched), so it composes with every effect of :mod:`panto_mj.model.effects`:

* a broken **link** l: every element that needs l (its ``owners`` contain
  l) gets stiffness 0 — its axial spring (Eq. 2), the bending springs at
  both of its ends (Eq. 1, clamp springs included) and any pivot quadrant
  (Eq. 3) whose ray it is; the fiber ends are free;
* a broken **pivot** at main node c: its quadrant springs (Eq. 3, and any
  companion family on the same angles: viscosity, friction) get stiffness
  0, and the node splits into one point per fiber layer: the +45° fiber
  keeps point c, the −45° fiber gets a new point (two new unknowns),
  created where c is.  If the model already has a layer point for c
  (pivot compliance), the tie between the layers is zeroed instead.  The
  camera sees the midpoint of the two layers (``observe``), as the
  recording format says.

Elements are zeroed, not removed, so element e of every family is still
element e of the intact model (criteria, reports and the MuJoCo twin share
one numbering).  Points are only ever appended: positions of a model
before a split map onto the split model by :func:`extend_positions`.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..terms import Angle, Axial, Tie
from .thresholds import RuptureError

__all__ = ["break_elements", "extend_positions", "split_points"]

_PIVOT_KINDS = ("s", "v", "f")


def _zero(f, mask):
    changes = {"k": np.where(mask, 0.0, np.asarray(f.k, float))}
    if getattr(f, "c", None) is not None:                # dashpots (ViscousAngle)
        changes["c"] = np.where(mask, 0.0, np.asarray(f.c, float))
    return dataclasses.replace(f, **changes)


def _remap_layer(f, lat, c, new):
    """Point c → new in the columns of family f that belong to a −45° link."""
    if f.owners is None or not isinstance(f, (Axial, Angle)):
        return f
    own = np.asarray(f.owners)
    fam1 = lat.link_family[own] == 1                     # (n, 2)
    if isinstance(f, Axial):
        P = f.pairs.copy()
        m = fam1[:, :1] & (P == c)
        P[m] = new
        return dataclasses.replace(f, pairs=P)
    Q = f.quads.copy()
    m = np.concatenate([np.repeat(fam1[:, :1], 2, 1), np.repeat(fam1[:, 1:], 2, 1)], 1) & (Q == c)
    Q[m] = new
    return dataclasses.replace(f, quads=Q)


def split_points(model) -> dict:
    """{main node index c: point of its −45° layer} for every pivot already split in ``model``."""
    if model.observe is None or model.observe.shape[1] < 2:
        return {}
    o = model.observe
    return {int(c): int(o[c, 1]) for c in range(len(o)) if o[c, 1] != o[c, 0]}


def break_elements(model, pivots=(), links=()):
    """The model with the given pivots (main node indices, 0-based) and links (indices) broken.

    Already broken elements may be named again (nothing changes for them).
    """
    lat = model.lattice
    piv_set = set(lat.pivots.tolist())
    for c in pivots:
        if int(c) not in piv_set:
            raise RuptureError(f"main node {int(c) + 1} is not a pivot (pivots: {list(lat.pivots + 1)})")
    for l in links:
        if not 0 <= int(l) < len(lat.links):
            raise RuptureError(f"link {l} does not exist (0 ≤ link < {len(lat.links)})")
    fams = list(model.families)
    links = np.asarray(list(links), int)
    if len(links):
        for i, f in enumerate(fams):
            if f.owners is not None and getattr(f, "k", None) is not None:
                m = np.isin(np.asarray(f.owners), links).any(axis=1)
                if m.any():
                    fams[i] = _zero(f, m)
    X0, dof, ubar = model.X0, model.dof, model.ubar
    observe = None if model.observe is None else model.observe.copy()
    nq = len(lat.pivot_quads)
    for c in (int(v) for v in pivots):
        quad = lat.quad_pivot == c
        for i, f in enumerate(fams):
            if isinstance(f, Angle) and f.kind in _PIVOT_KINDS and len(f.quads) == nq:
                fams[i] = _zero(f, quad)
        split = split_points(model.replace(observe=observe))
        if c in split:                                   # layers already apart: cut their tie
            for i, f in enumerate(fams):
                if isinstance(f, Tie):
                    m = ((f.pairs[:, 0] == c) & (f.pairs[:, 1] == split[c])) | \
                        ((f.pairs[:, 1] == c) & (f.pairs[:, 0] == split[c]))
                    if m.any():
                        fams[i] = _zero(f, m)
            continue
        new = len(X0)
        fams = [_remap_layer(f, lat, c, new) for f in fams]
        X0 = np.vstack([X0, X0[c]])
        dof = np.concatenate([dof, int(dof.max()) + 1 + np.arange(2)])
        ubar = np.concatenate([ubar, np.zeros(2)])
        if observe is None:
            observe = np.stack([np.arange(lat.n_main)] * 2, 1)
        elif observe.shape[1] < 2:
            observe = np.concatenate([observe, observe[:, :1]], 1)
        observe[c, 1] = new
    meta = dict(model.meta)
    br = meta.get("broken", {"pivots": [], "links": []})
    meta["broken"] = {"pivots": br["pivots"] + [int(c) for c in pivots if int(c) not in br["pivots"]],
                      "links": br["links"] + [int(l) for l in links if int(l) not in br["links"]]}
    return model.replace(X0=X0, dof=dof, ubar=ubar, families=fams, observe=observe, meta=meta)


def extend_positions(X, model, target):
    """Positions X (mm) of ``model``'s points, extended to the points of ``target`` (a split of it).

    A layer point created by a split sits where its pivot was.
    """
    X = np.asarray(X, float)
    n0, n1 = X.shape[-2], len(target.X0)
    if n1 == n0:
        return X
    out = np.concatenate([X, np.zeros(X.shape[:-2] + (n1 - n0, 2))], axis=-2)
    for c, p in split_points(target).items():
        if p >= n0:
            out[..., p, :] = X[..., c, :]
    return out
