"""The report of a found rupture (``panto-diagnosis/2``, an effect entry's ``rupture`` block).

For each force drop: where (grip travel before/after, size, the element
named in the shared numbering, every element of a cascade), the threshold
with its standard error and bracket, the equivalent threshold in the other
criterion of the target, and the elements equally plausible with it (the
ambiguity, stated in words: without positions, mirror-image elements give
the same drop).  See :mod:`panto_mj.discover.rupture` for how they are found.
"""
from __future__ import annotations

from .effect import FoundRupture

__all__ = ["rupture_report", "attach_rupture"]


def rupture_report(entry, effect) -> dict:
    """The report fields of a found rupture (added to its effect entry)."""
    info = effect.info
    drops = info.get("drops", [])
    amb = [d for d in drops if len(d["equally_plausible"]) > 1]
    return {"criterion": info.get("criterion"), "drops": drops,
            "criterion_note": (f"with the linear laws of Eqs. 2–3 the {info.get('criterion')} criterion and "
                               f"its equivalent ({drops[0]['equivalent']['criterion']}) predict the same breaks; "
                               f"each drop lists the equivalent threshold") if drops else "",
            "ambiguous": bool(amb),
            "ambiguity_note": ("; ".join(
                f"drop {d['drop']}: {len(d['equally_plausible'])} elements are equally plausible "
                f"({', '.join(_elem(x) for x in d['equally_plausible'][:8])}"
                f"{', …' if len(d['equally_plausible']) > 8 else ''}) — "
                + ("the drop sizes cannot tell them apart (no positions)" if not info.get("positions")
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
        for d in drops[:3]:
            eq = d["equivalent"]
            parts.append(f"drop {d['drop']} at u = {d['u_after_mm']:.3g} mm ({d['size_N']:.3g} N): {_elem(d['element'])}"
                         f" at {eff.criterion} {d['threshold']:.4g} ± {d['stderr']:.2g} {unit}"
                         f" (≡ {eq['criterion']} {eq['threshold']:.4g})"
                         + (f", then {len(d['elements']) - 1} more in a cascade" if len(d.get("elements", [])) > 1
                            else ""))
        more = f"; {len(drops) - 3} more drops in the report" if len(drops) > 3 else ""
        lines.append(f"Rupture ({eff.name}, {len(drops)} force drop{'s' if len(drops) != 1 else ''}): "
                     + "; ".join(parts) + more + ". " + _sentence(ent["rupture"]["ambiguity_note"]) + ".")
    if lines:
        report["explanation"] = (report.get("explanation", "") + " " + " ".join(lines)).strip()

