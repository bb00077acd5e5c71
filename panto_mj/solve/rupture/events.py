"""Rupture events of a path: what broke, where, at which u, and what it cost; CSV and JSON writers.

One :class:`RuptureEvent` per force drop.  Its elements broke at the same
grip travel u, in the order listed (a cascade: each later element's
criterion was exceeded in the state left by the earlier ones).  Places are
in the shared numbering of ``shared/recording-format.md``: pivots by their
main node (1-based), links by the segment's two main nodes and the link's
place along it (1 = at the first node).
"""
from __future__ import annotations

import csv
import json
from dataclasses import asdict, dataclass, field

__all__ = ["RuptureEvent", "write_events_csv", "write_events_json", "events_path"]


@dataclass
class RuptureEvent:
    """One force drop.

    Attributes
    ----------
    index : int
        1-based event number along the path.
    lam, u_mm : float
        Load factor (–) and grip travel (mm) of the event.
    R_before_N, R_after_N : float
        Reaction just before the first break and after the cascade settled, N.
    elements : list of dict
        Each broken element: kind 'pivot' or 'link', its index, node/segment,
        the criterion, its value and threshold (criterion's unit), in break order.
    E_before_Nmm, E_after_Nmm : float
        Stored strain energy before and after, N·mm (regularising anchors excluded).
    energy_released_Nmm : float
        E_before − E_after, N·mm: at fixed u the machine does no work, so this
        is what the break dissipated (the broken springs' energy and the
        relaxation of the rest).
    u_bracket_mm : float
        Width of the last bisection bracket in u, mm (location tolerance).
    row_before, row_after : int
        Rows of the path result holding the states before and after.
    """

    index: int
    lam: float
    u_mm: float
    R_before_N: float
    R_after_N: float
    elements: list = field(default_factory=list)
    E_before_Nmm: float = 0.0
    E_after_Nmm: float = 0.0
    energy_released_Nmm: float = 0.0
    u_bracket_mm: float = 0.0
    row_before: int = -1
    row_after: int = -1

    @property
    def nodes(self) -> list:
        """Main nodes (1-based) touched by the event's breaks, in order, without repeats."""
        out = []
        for e in self.elements:
            for n in e["nodes"]:
                if n not in out:
                    out.append(n)
        return out

    @property
    def segments(self) -> list:
        """Segments [n1, n2] of the broken links, in order."""
        return [e["segment"] for e in self.elements if e["kind"] == "link"]

    def to_dict(self) -> dict:
        d = asdict(self)
        d["nodes"], d["segments"] = self.nodes, self.segments
        return d


def _where(e):
    if e["kind"] == "pivot":
        return f"pivot {e['node']}"
    return f"link {e['link_in_segment']} of segment {e['segment'][0]}-{e['segment'][1]}"


def write_events_csv(events, path) -> None:
    """One row per broken element: event, u_mm, R_before_N, R_after_N, energy_released_Nmm (per event),
    order in the cascade, kind, node, segment, link_in_segment, criterion, value, threshold."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["event", "u_mm", "R_before_N", "R_after_N", "energy_released_Nmm", "order", "kind",
                    "node", "segment", "link_in_segment", "criterion", "value", "threshold", "unit"])
        for ev in events:
            for k, e in enumerate(ev.elements, 1):
                seg = "" if e["segment"] is None else f"{e['segment'][0]}-{e['segment'][1]}"
                w.writerow([ev.index, f"{ev.u_mm:.10g}", f"{ev.R_before_N:.10g}", f"{ev.R_after_N:.10g}",
                            f"{ev.energy_released_Nmm:.10g}", k, e["kind"], e["node"] or "", seg,
                            e.get("link_in_segment", ""), e["criterion"], f"{e['value']:.10g}",
                            f"{e['threshold']:.10g}", e["unit"]])


def write_events_json(events, path, extra=None) -> None:
    """``{"events": [...], **extra}`` with every field of each event."""
    with open(path, "w") as fh:
        json.dump({**(extra or {}), "events": [e.to_dict() for e in events]}, fh, indent=1)
        fh.write("\n")


def events_path(curve_path, suffix) -> str:
    """NAME.events.csv / NAME.events.json beside NAME.csv."""
    s = str(curve_path)
    base = s[:-4] if s.lower().endswith(".csv") else s
    return f"{base}.events.{suffix}"


def describe(ev) -> str:
    """One line for a log."""
    what = ", ".join(_where(e) for e in ev.elements)
    return (f"event {ev.index}: u = {ev.u_mm:.4f} mm, R {ev.R_before_N:.5g} → {ev.R_after_N:.5g} N, "
            f"released {ev.energy_released_Nmm:.4g} N·mm: {what}")
