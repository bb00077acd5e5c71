"""The report of a found rupture (``panto-diagnosis/2``, an effect entry's ``rupture`` block).

For each force drop: where (grip travel before/after, size, the element
named in the shared numbering, every element of a cascade), the threshold
with its standard error and bracket (the first element of an event) or its
upper bound (the later elements of a cascade: ``bound: 'upper'``), the
equivalent threshold in the other criterion of the target, the evidence D
of each break, and the elements equally plausible with it (the ambiguity,
stated in words: without positions, mirror-image elements give the same
drop; within a cascade the data fix the set of elements, not their order).
The block counts the drops, the events (drops a break explains) and the
broken elements; on force-only recordings it lists the sequences of breaks
the beam over the drops kept (``hypotheses``: elements per drop, whole-curve
χ² and Δχ² to the chosen one).  See :mod:`panto_mj.discover.rupture` for how they are found.
"""
from __future__ import annotations

from .effect import FoundRupture

__all__ = ["rupture_report", "attach_rupture"]


def rupture_report(entry, effect) -> dict:
    """The report fields of a found rupture (added to its effect entry)."""
    info = effect.info
    drops = info.get("drops", [])
    amb = [d for d in drops if len(d["equally_plausible"]) > 1]
    ev = [d for d in drops if d.get("elements")]
    return {"criterion": info.get("criterion"), "drops": drops,
            "n_drops": len(drops), "n_events": len(ev), "n_elements": sum(len(d["elements"]) for d in ev),
            "n_cascades": sum(1 for d in ev if len(d["elements"]) > 1),
            "unexplained_drops": [d["drop"] for d in drops if not d.get("elements")],
            # force only: the sequences of breaks the beam kept, each fitted on the whole curve (Δχ² to the chosen)
            "hypotheses": info.get("hypotheses", []),
            "criterion_note": (f"with the linear laws of Eqs. 2–3 the {info.get('criterion')} criterion and "
                               f"its equivalent ({ev[0]['equivalent']['criterion']}) predict the same breaks; "
                               f"each drop lists the equivalent threshold") if ev else "",
            "bound_note": ("the later elements of a cascade break at the same u as the first, with no sample "
                           "between: their thresholds are upper bounds (≤ the criterion just after the previous "
                           "break), bound 'upper'; the model uses a value inside the bound that reproduces the "
                           "cascade") if any(len(d["elements"]) > 1 for d in ev) else "",
            "ambiguous": bool(amb),
            "ambiguity_note": ("; ".join(
                f"drop {d['drop']}: {len(d['equally_plausible'])} elements are equally plausible "
                f"({', '.join(_elem(x) for x in d['equally_plausible'][:8])}"
                f"{', …' if len(d['equally_plausible']) > 8 else ''}) — "
                + ("one cascade: the data fix the set, not the order" if d.get("cascade") and
                   len(d["equally_plausible"]) <= len(d["elements"]) else
                   "the drop sizes cannot tell them apart (no positions)" if not info.get("positions")
                   else "positions do not tell them apart") for d in amb) or "each drop names one element")}


def _placed(report, improved, lattice):
    """A defect whose place a joint rupture fit moved (it is placed on the intact samples): the entry
    takes the label, place and parameters of the effect in the final model."""
    final = [getattr(e, "inner", e) for e in improved.spec.effects]
    labels = {e.label() for e in final}
    for ent in report.get("effects", []):
        if ent["label"] in labels:
            continue
        same = [e for e in final if e.name == ent["name"] and not any(x["label"] == e.label()
                                                                       for x in report["effects"])]
        if len(same) == 1:
            e = same[0]
            report["explanation"] = report.get("explanation", "").replace(ent["label"], e.label())
            ent.update(label=e.label(), doc=e.doc, where=e.where(lattice))
            ent["moved_by_rupture_fit"] = True


def _sentence(t):
    return t[:1].upper() + t[1:]


def _elem(d):
    return f"pivot {d['node']}" if d["kind"] == "pivot" else \
        f"link {d['link_in_segment']} of segment {d['segment'][0]}-{d['segment'][1]}"


def attach_rupture(report, improved, lattice) -> None:
    """Add the ``rupture`` block (drops, elements, thresholds ± SE, ambiguity) to every selected rupture
    effect of a diagnosis report, its broken elements as ``where``, and one sentence per rupture to the
    explanation."""
    if improved is None:
        return
    found = {}
    for e in improved.spec.effects:
        inner = getattr(e, "inner", e)
        if isinstance(inner, FoundRupture):
            found[inner.name] = inner
    lines = []
    _placed(report, improved, lattice)
    for ent in report.get("effects", []):
        eff = found.get(ent["name"])
        if eff is None:
            continue
        ent["rupture"] = rupture_report(ent, eff)
        ent["where"] = eff.where(lattice)
        drops = eff.info.get("drops", [])
        unit = eff.unit
        parts = []
        ev = [d for d in drops if d.get("elements")]
        for d in ev[:3]:
            eq = d["equivalent"]
            later = d["elements"][1:]
            parts.append(f"drop {d['drop']} at u = {d['u_after_mm']:.3g} mm ({d['size_N']:.3g} N): {_elem(d['element'])}"
                         f" at {eff.criterion} {d['threshold']:.4g} ± {d['stderr']:.2g} {unit}"
                         f" (≡ {eq['criterion']} {eq['threshold']:.4g})"
                         + (f", then in the same event (cascade) " + ", ".join(
                             f"{_elem(x['element'])} at ≤ {x['upper_bound']:.4g}" for x in later) if later else ""))
        more = f"; {len(ev) - 3} more events in the report" if len(ev) > 3 else ""
        rb = ent["rupture"]
        lines.append(f"Rupture ({eff.name}, {rb['n_drops']} force drop{'s' if rb['n_drops'] != 1 else ''}, "
                     f"{rb['n_events']} event{'s' if rb['n_events'] != 1 else ''}, {rb['n_elements']} broken "
                     f"element{'s' if rb['n_elements'] != 1 else ''}): "
                     + "; ".join(parts) + more + ". " + _sentence(ent["rupture"]["ambiguity_note"]) + ".")
    if lines:
        report["explanation"] = (report.get("explanation", "") + " " + " ".join(lines)).strip()

