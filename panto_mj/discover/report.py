"""The diagnosis report, schema ``panto-diagnosis/2``: verdict, effects, alternatives, explanation.

Verdicts: ``none`` (the base model fits to noise), ``explained`` (the
selected effects bring every channel to noise), ``partial`` (decisive
effects, a misfit remains: how much each channel lost and where the rest is
are stated), ``unexplained`` (nothing is decisive).  ``effects[0]`` is the
strongest effect and ``effect`` its alias for readers of
``panto-diagnosis/1``.  The explanation names at most three candidates.
"""
from __future__ import annotations

import numpy as np

from .selection import D_CRIT, FDR_TARGET, channel_chi2

__all__ = ["FORMAT", "fit_block", "effect_entry", "alternatives", "separating_test", "chi2_dof_per_channel",
           "explain", "removed_fraction", "ALT_WITHIN", "degeneracy"]

FORMAT = "panto-diagnosis/2"
ALT_WITHIN = 6.0        # BIC units: candidates this close to a chosen effect are alternatives

_POINTWISE = {"local_defect", "grip_compliance"}
_HISTORY = {"pivot_friction", "pivot_plasticity"}
_TESTS = {
    frozenset(("pivot_friction", "pivot_plasticity")):
        "an unloading branch separates pivot friction (hysteresis, the lattice springs back) from pivot "
        "plasticity (a permanent set at zero force)",
    frozenset(("pivot_viscosity", "pivot_friction")):
        "a hold or a second grip speed separates pivot viscosity (force relaxes, grows with speed) from "
        "pivot friction (rate-independent)",
    frozenset(("pivot_viscosity", "pivot_plasticity")):
        "a hold or a second grip speed separates pivot viscosity (rate-dependent) from pivot plasticity",
    frozenset(("local_defect", "grip_compliance")):
        "node positions separate a weak pivot or segment (a local distortion) from a soft grip (uniform)",
    frozenset(("axial_nonlinearity", "shear_nonlinearity")):
        "node positions (fibre stretch against pivot rotation) separate the axial from the shear law",
    frozenset(("grip_compliance", "axial_nonlinearity")):
        "node positions separate a soft grip (the lattice sees less travel) from a non-linear axial law",
    frozenset(("pivot_compliance", "grip_compliance")):
        "node positions near the pivots separate pivot compliance from a soft grip",
}


def separating_test(a: str, b: str, recs) -> str:
    """The measurement that would tell effect ``a`` from effect ``b``."""
    t = _TESTS.get(frozenset((a, b)))
    if t:
        return t
    if a == b == "local_defect":
        return "node positions at both places (the lattice distorts around the weaker one) separate them"
    if ({a, b} & _HISTORY) and not any((r.phases() == "unloading").any() for r in recs):
        return f"an unloading branch separates {a} (history-dependent) from {b}"
    if ({a, b} & _POINTWISE) and not any(r.xy is not None for r in recs):
        return f"node positions separate {a} from {b}"
    return f"a test with unloading and a hold, with node positions, separates {a} from {b}"


def chi2_dof_per_channel(res) -> dict:
    """χ²/n per channel of a FitResult."""
    return {ch: c / max(n, 1) for ch, (c, n) in channel_chi2(res).items()}


def removed_fraction(base, res) -> dict:
    """Per channel, the fraction of the base model's excess χ² (above its sample count) a fit removes."""
    out = {}
    c1 = channel_chi2(res)
    for ch, (c0, n) in channel_chi2(base).items():
        excess = c0 - n
        out[ch] = float(np.clip((c0 - c1[ch][0]) / excess, -1, 1)) if excess > 0 else 0.0
    return out


def degeneracy(res) -> dict | None:
    """How a fit is degenerate, or None: the parameters it ran to a bound of their range.

    A fit whose best point has a stiffness at a bound is not a measurement of it: any value beyond
    fits as well (or better), so the number is the bound.  The base fit of a curve the base model
    cannot make (a measured fabric curve, say) is typically of this kind.  Returns
    ``{"at_bounds": {name: "lower bound 0.001 N/mm"}, "note": text}``.
    """
    flags = getattr(res, "identifiability", None) or {}
    at = {}
    for k, v in flags.items():
        hit = [r for r in v.get("reasons", []) if r.startswith("at its ")]
        if hit:
            at[k] = hit[0][len("at its "):]
    if not at:
        return None
    names = ", ".join(f"{k} ({v})" for k, v in at.items())
    return {"at_bounds": at,
            "note": (f"degenerate fit: {names} ran to the edge of the range, so the values reported for "
                     f"{', '.join(at)} are bounds, not measurements; the model cannot make this curve with "
                     f"any value of {'it' if len(at) == 1 else 'them'}")}


def fit_block(res, effects=()):
    """a, b, s, effect parameters, their standard errors, χ²/dof (all and per channel), RMS, flags;
    ``status`` 'degenerate' with ``degenerate`` (:func:`degeneracy`) when parameters ran to bounds."""
    out = {k: res.params[k] for k in ("a", "b", "s")}
    for n in res.names:
        out.setdefault(n, res.params[n])
    out["stderr"] = {k: res.stderr.get(k) for k in res.names}
    out["chi2_dof"] = res.chi2 / res.dof
    out["chi2_dof_per_channel"] = chi2_dof_per_channel(res)
    out["rms"] = dict(res.rms)
    out["effects"] = [e.label() for e in effects]
    flags = getattr(res, "identifiability", None)
    if flags:
        out["not_identified"] = flags
    deg = degeneracy(res)
    out["status"] = "degenerate" if deg else "determined"
    if deg:
        out["degenerate"] = deg
    return out


def effect_entry(step, final, lattice, intervals=None):
    """One selected effect in the report (parameters from the final joint fit; ``intervals``: the final
    fit's profile-likelihood intervals, :func:`panto_mj.identify.profile_intervals`, when computed)."""
    from ..model.effects.compose import compose
    e = step["effect"]
    comp = next(c for c in compose(final.spec.effects) if getattr(c, "inner", c).label() == e.label()) \
        if any(getattr(c, "inner", c).label() == e.label() for c in final.spec.effects) else e
    pn = [p.name for p in comp.params]
    ev = step.get("in_final") or step["evidence"]
    return {"name": e.name, "label": e.label(), "doc": e.doc,
            "parameters": {p.name: final.params[q] for p, q in zip(e.params, pn)},
            "stderr": {p.name: final.stderr.get(q) for p, q in zip(e.params, pn)},
            "units": {p.name: p.unit for p in e.params},
            **({"intervals": {p.name: intervals.get(q) for p, q in zip(e.params, pn)}} if intervals else {}),
            "where": e.where(lattice), "delta_bic": ev["D"], "delta_bic_per_channel": ev["per_channel"],
            "chi2_dof_before": chi2_dof_per_channel(step["before"]),
            "chi2_dof_after": chi2_dof_per_channel(step["after"]),
            "cross_validation": {"delta_cv": step["cv"]["D_cv"], "per_channel": step["cv"]["per_channel"],
                                 "overfit_suspected": step["cv"]["overfit_suspected"]}}


def alternatives(selection, recs):
    """Single-effect candidates within ALT_WITHIN BIC units of a chosen effect, with separating tests."""
    out = []
    singles = {p["effects"][0].label(): p for p in selection["singles"]}
    for e in selection["effects"]:
        me = singles.get(e.label())
        if me is None:
            continue
        for lab, p in singles.items():
            if lab == e.label() or any(lab == x.label() for x in selection["effects"]):
                continue
            if abs(p["evidence"]["D"] - me["evidence"]["D"]) <= ALT_WITHIN and p["evidence"]["D"] < -D_CRIT:
                n = p["effects"][0].name
                out.append({"instead_of": e.label(), "name": n, "label": lab,
                            "delta_bic": p["evidence"]["D"] - me["evidence"]["D"],
                            "separating_test": separating_test(e.name, n, recs)})
    return out


def _where(loc):
    where = []
    if loc.get("nodes"):
        where.append(f"at main nodes {', '.join(map(str, loc['nodes'][:6]))}")
    if loc.get("phases"):
        where.append(f"in the {', '.join(loc['phases'])} phase(s)")
    if loc.get("u_ranges_mm"):
        where.append("for u in " + ", ".join(f"[{a:.1f}, {b:.1f}] mm" for a, b in loc["u_ranges_mm"]))
    return "; ".join(where) if where else "spread over the test"


def _channels(d):
    return ", ".join(f"{k} {v:.2f}" for k, v in d.items())


def _flags(block):
    f = block.get("not_identified") or {}
    if not f:
        return ""
    return " Not identified by this recording: " + "; ".join(
        f"{k} ({', '.join(v['reasons'])}; {v['would_identify']} would identify it)" for k, v in f.items()) + "."


def explain(rep, base, loc, sigma_note):
    """The paragraph for a lab note (names at most three candidates, counts the rest)."""
    ch = ", ".join(f"{k} χ²/dof {t['chi2_dof']:.2f}" for k, t in loc["channels"].items())
    deg = rep["base_fit"].get("degenerate")
    if deg:      # the base fit's a, b or s at a bound are not measurements: say so instead of quoting them
        rest = ", ".join(f"{k} = {base.params[k]:.4g} {u}" for k, u in (("a", "N/mm"), ("b", "N·mm"),
                                                                          ("s", "N·mm"))
                         if k not in deg["at_bounds"])
        text = (f"{sigma_note} The base model has no proper fit to this curve: its best fit is degenerate "
                f"({', '.join(f'{k} at its {v}' for k, v in deg['at_bounds'].items())}"
                + (f"; {rest}" if rest else "") + "), and it ")
    else:
        text = (f"{sigma_note} The base model (a = {base.params['a']:.4g} N/mm, b = {base.params['b']:.4g} N·mm, "
                f"s = {base.params['s']:.4g} N·mm) ")
    if rep["verdict"] == "none":
        return text + (f"fits the recording to its noise level ({ch}). No missing physics is needed to "
                       "explain these data.") + _flags(rep["base_fit"])
    text += f"does not fit to noise ({ch}); the misfit lies {_where(rep['located'])}. "
    cands = [c for c in rep["candidates"] if c.get("delta_bic") is not None]
    if rep["verdict"] == "unexplained":
        top = sorted(cands, key=lambda c: c["delta_bic"])[:3]
        names = ", ".join(f"{c['label']} (ΔBIC {c['delta_bic']:.0f})" for c in top)
        rest = len(rep["candidates"]) - len(top)
        return text + (f"No candidate effect is decisive (ΔBIC < −{D_CRIT:g}, a threshold giving ≤ "
                       f"{FDR_TARGET:.0%} false discoveries on base-model data); the closest are {names}"
                       + (f", and {rest} others fared worse" if rest > 0 else "") +
                       ". The discrepancy is left unexplained.") + _flags(rep["base_fit"])
    parts = []
    imp = rep["improved_fit"]
    for e in rep["effects"]:
        pars = ", ".join(f"{k} = {v:.4g} ± {(e['stderr'][k] or float('nan')):.2g} {e['units'][k]}"
                         for k, v in e["parameters"].items())
        cv = " (held-out folds do not confirm it: over-fitting suspected)" if \
            e["cross_validation"]["overfit_suspected"] else ""
        parts.append(f"{e['label']} ({pars}; ΔBIC {e['delta_bic']:.0f}){cv}")
    imp = rep["improved_fit"]
    text += ("Adding " + " and ".join(parts) + f" brings χ²/dof per channel from "
             f"{_channels(rep['base_fit']['chi2_dof_per_channel'])} to {_channels(imp['chi2_dof_per_channel'])} "
             f"(a = {imp['a']:.4g} N/mm, b = {imp['b']:.4g} N·mm, s = {imp['s']:.4g} N·mm). ")
    if rep["verdict"] == "explained":
        text += "Every channel is now at noise with white residuals: the misfit is explained."
    else:
        rem = ", ".join(f"{k} {100 * v:.0f} %" for k, v in rep["removed_fraction"].items())
        text += (f"This removes {rem} of the excess misfit, but a misfit remains "
                 f"{_where(rep['located_after'])}: the explanation is partial.")
    text += _flags(imp)
    if rep["alternatives"] and len(rep["effects"]) <= 2:      # at most three names in the paragraph
        a = rep["alternatives"][0]
        more = len(rep["alternatives"]) - 1
        text += (f" The data cannot tell {a['instead_of']} from {a['label']} (ΔBIC {a['delta_bic']:+.1f}); "
                 f"{a['separating_test']}." + (f" ({more} more alternatives in the report.)" if more else ""))
    return text
