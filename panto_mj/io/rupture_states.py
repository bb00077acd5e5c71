"""The states of a run through rupture, beside its curve: ``NAME.states.npz``.

A recording (``shared/recording-format.md``) holds the main nodes only, and
a broken pivot's two fiber layers are one node there.  To draw the broken
elements where they are, ``panto-mj simulate`` through rupture also writes
every point of the model as broken at the end (a split pivot's −45° layer
has a point of its own), at every row of the curve:

===================  ==============================================================
``format``           ``"panto-rupture-states/1"``
``X_mm``             (rows, points, 2) positions, mm
``lam``              (rows,) load factor (–); ``u_mm`` (rows,) grip travel, mm
``R_N``              (rows,) reaction, N
``link_energy_Nmm``  (rows, links) strain energy per lattice link, N·mm
``tags``             (rows,) 'step', 'before' or 'after' (an event's drop)
``pairs``            (links, 2) the two points each link joins
``layers``           (k, 2) main node index (0-based) → its −45° layer point, per split pivot
===================  ==============================================================

Which elements are broken at which row is in the events JSON beside it
(:mod:`panto_mj.solve.rupture.events`).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError

__all__ = ["FORMAT", "states_path", "write_states", "read_states"]

FORMAT = "panto-rupture-states/1"
_KEYS = ("X_mm", "lam", "u_mm", "R_N", "link_energy_Nmm", "tags", "pairs", "layers")


def states_path(curve_path) -> Path:
    """NAME.states.npz beside NAME.csv."""
    s = str(curve_path)
    return Path((s[:-4] if s.lower().endswith(".csv") else s) + ".states.npz")


def _pairs(model) -> np.ndarray:
    lat = model.lattice
    fam = next((f for f in model.families if f.kind == "a" and len(f.pairs) == len(lat.links)), None)
    return np.asarray(lat.links if fam is None else fam.pairs, int)


def write_states(res, path) -> Path:
    """Write the rows of a run through rupture (``X``, ``lam``, ``u_mm``, ``R``, ``tags``, ``model``,
    ``link_energy(k)``: a RupturePath or a RuptureSimResult) to ``path``."""
    from ..model.rupture import split_points
    layers = np.array(sorted(split_points(res.model).items()), int).reshape(-1, 2)
    E = np.array([res.link_energy(k) for k in range(len(res.u_mm))])
    path = Path(path)
    with open(path, "wb") as fh:
        np.savez_compressed(fh, format=np.array(FORMAT), X_mm=np.asarray(res.X, float),
                            lam=np.asarray(res.lam, float), u_mm=np.asarray(res.u_mm, float),
                            R_N=np.asarray(res.R, float), link_energy_Nmm=E, tags=np.array(list(res.tags)),
                            pairs=_pairs(res.model), layers=layers)
    return path


def read_states(path, lattice=None) -> dict:
    """The arrays of a states file, checked (shapes agree with each other and with ``lattice``)."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            d = {k: z[k] for k in z.files}
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: not a readable states file ({exc}); write it again with panto-mj simulate "
                         f"--pivot-rupture/--fiber-rupture") from None
    if str(d.get("format", "")) != FORMAT:
        raise InputError(f"{path}: format {str(d.get('format', 'missing'))!r}, expected {FORMAT!r}")
    missing = [k for k in _KEYS if k not in d]
    if missing:
        raise InputError(f"{path}: lacks {', '.join(missing)}")
    n = len(d["u_mm"])
    X = d["X_mm"]
    bad = [k for k in ("lam", "R_N", "tags", "link_energy_Nmm") if len(d[k]) != n]
    if X.ndim != 3 or X.shape[0] != n or X.shape[2] != 2:
        bad.append("X_mm")
    if bad:
        raise InputError(f"{path}: {', '.join(bad)} do not have one entry per row ({n} rows)")
    if lattice is not None:
        nl = len(lattice.links)
        if d["pairs"].shape != (nl, 2) or d["link_energy_Nmm"].shape[1] != nl or X.shape[1] < lattice.n_nodes:
            raise InputError(f"{path}: its links and points do not belong to the recording's lattice "
                             f"({lattice.describe().split(':')[0]})")
    if not np.all(np.isfinite(X)):
        raise InputError(f"{path}: non-finite positions")
    d["tags"] = [str(t) for t in d["tags"]]
    return d
