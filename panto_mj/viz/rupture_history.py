"""The states of a path through rupture to draw: every event, before and after its force drop.

:func:`history_from_rupture` turns a :class:`~panto_mj.solve.rupture.path.RupturePath`
into a :class:`~panto_mj.viz.history.History` that knows, at every row, which
links and pivots are broken: links are joined to the points of the final
(split) model, so a broken pivot's two fiber layers part in the picture, and
each row's link energies are those of the model as broken at that row.
:func:`rupture_histories` picks the frames (every row holding an event, the
increments evenly thinned to the number asked) and the montage (one panel
per event, the sheet after its drop).
"""
from __future__ import annotations

import numpy as np

from .history import History, _fmt_stiffness, _lattice_text

__all__ = ["history_from_rupture", "rupture_histories", "broken_at_rows", "history_from_states", "states_histories"]


def _what(elements) -> str:
    parts = [f"pivot {e['node']}" if e["kind"] == "pivot" else
             f"link {e['link_in_segment']} of {e['segment'][0]}-{e['segment'][1]}" for e in elements]
    return ", ".join(parts[:3]) + (f" … ({len(parts)} elements)" if len(parts) > 3 else "")


def broken_at_rows(res):
    """(rows, links) bool of broken links and (rows, n_main) int of broken pivots' −45° layer points
    (−1: intact) at every row of the rupture path ``res`` (an element is broken from its event's
    'after' row on)."""
    from ..model.rupture import split_points
    return _broken(res.model.lattice, len(res.u_mm), [ev.to_dict() for ev in res.events],
                   split_points(res.model))


def _broken(lat, n, events, layer):
    """The arrays of :func:`broken_at_rows` from event dicts (row_after, elements with kind, node, index);
    ``layer`` maps a pivot's main node to its −45° layer point (absent: the node itself)."""
    links = np.zeros((n, len(lat.links)), bool)
    pivots = np.full((n, lat.n_main), -1, int)
    for ev in events:
        for e in ev["elements"]:
            if e["kind"] == "pivot":
                c = int(e["node"]) - 1
                pivots[ev["row_after"]:, c] = layer.get(c, c)
            else:
                links[ev["row_after"]:, int(e["index"])] = True
    return links, pivots


def _notes(n, events):
    notes = [""] * n
    for ev in events:
        what = _what(ev["elements"])
        notes[ev["row_before"]] = f"before event {ev['index']}"
        notes[ev["row_after"]] = f"after event {ev['index']}: {what}"
    return notes


def _pairs(model) -> np.ndarray:
    """(links, 2) points each lattice link joins in ``model`` (its axial family, layers split)."""
    lat = model.lattice
    fam = next((f for f in model.families if f.kind == "a" and len(f.pairs) == len(lat.links)), None)
    return np.asarray(lat.links if fam is None else fam.pairs, int)


def history_from_rupture(res) -> History:
    """Every row of the rupture path ``res`` as a History with its broken elements and a note per row."""
    model = res.model
    lat = model.lattice
    links, pivots = broken_at_rows(res)
    E = np.array([res.link_energy(k) for k in range(len(res.u_mm))])
    tags = list(res.tags) if res.tags else ["step"] * len(res.u_mm)
    notes = _notes(len(tags), [ev.to_dict() for ev in res.events])
    meta = model.meta
    src = "reference model through rupture"
    if {"a_N_per_mm", "b_Nmm", "s_Nmm"} <= set(meta):
        src += ", " + _fmt_stiffness(meta["a_N_per_mm"], meta["b_Nmm"], meta["s_Nmm"])
    src += f", {len(res.events)} events · {_lattice_text(lat)}"
    return History(lat, np.asarray(res.X), np.asarray(res.lam, float), np.asarray(res.u_mm, float),
                   np.asarray(res.R, float), E, src, {"kind": "rupture", "tags": tags},
                   pairs=_pairs(model), broken_links=links, broken_pivots=pivots, notes=notes)


def history_from_states(lattice, states, events, source="MuJoCo twin through rupture") -> History:
    """A History from a states file (:func:`panto_mj.io.rupture_states.read_states`) and the event dicts
    of its events JSON (each with row_after and its elements)."""
    n = len(states["u_mm"])
    if any(not (0 <= int(ev["row_before"]) < n and 0 <= int(ev["row_after"]) < n) for ev in events):
        from ..errors import InputError
        raise InputError(f"the events name rows beyond the {n} rows of the states file: the two files are "
                         f"not of one run")
    layer = {int(c): int(p) for c, p in states["layers"]}
    links, pivots = _broken(lattice, n, events, layer)
    return History(lattice, np.asarray(states["X_mm"], float), np.asarray(states["lam"], float),
                   np.asarray(states["u_mm"], float), np.asarray(states["R_N"], float),
                   np.asarray(states["link_energy_Nmm"], float),
                   f"{source}, {len(events)} events · {_lattice_text(lattice)}",
                   {"kind": "rupture", "tags": list(states["tags"])}, pairs=np.asarray(states["pairs"], int),
                   broken_links=links, broken_pivots=pivots, notes=_notes(n, events))


def states_histories(lattice, states, events, frames: int = 50, lambdas=()):
    """(frames History, montage History) of a states file, as :func:`rupture_histories`."""
    return _select(history_from_states(lattice, states, events), events, frames, lambdas)


def rupture_histories(res, frames: int = 50, lambdas=()):
    """(frames History, montage History) of a rupture path.

    Frames: every row before and after each event, and the other rows (the
    increments) evenly thinned so that there are about ``frames`` in all
    (never fewer than the event rows), in path order.  Montage: the state
    after each event; without events, the rows nearest to ``lambdas``.
    """
    h = history_from_rupture(res)
    return _select(h, [ev.to_dict() for ev in res.events], frames, lambdas)


def _select(h, events, frames, lambdas):
    ev_rows = sorted({r for ev in events for r in (ev["row_before"], ev["row_after"])})
    others = [k for k in range(len(h)) if k not in set(ev_rows)]
    room = max(int(frames) - len(ev_rows), min(2, len(others)))
    if len(others) > room:
        pick = np.unique(np.linspace(0, len(others) - 1, room).round().astype(int)) if room > 1 else [len(others) - 1]
        others = [others[i] for i in pick]
    fi = sorted(set(ev_rows) | set(others))
    if events:
        mi = [ev["row_after"] for ev in events]
    else:
        hi = float(np.max(h.lam)) or 1.0
        mi = [h.nearest(min(float(x), hi)) for x in lambdas]
    return h.take(fi), h.take(mi)
