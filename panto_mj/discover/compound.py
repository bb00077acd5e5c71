"""Several effects at once: forward selection with joint refits, then a backward pass.

Forward: start from the base fit; add the candidate whose joint refit (all
parameters free) has the strongest evidence D against the current model
(:func:`panto_mj.discover.selection.evidence`); stop when no addition is
decisive (D ≥ −D_CRIT), when the fit is adequate, or at ``max_effects``.
Backward: each selected effect is dropped in turn (the others refitted);
an effect whose removal costs less than D_CRIT is no longer needed and goes.
"""
from __future__ import annotations

import time

from ..model.effects.compose import compatible
from .locate import Z_WHITE, locate
from .search import Task, run_tasks, start_for
from .selection import CHI2_ADEQUATE, D_CRIT, cv_evidence, evidence

__all__ = ["forward_backward", "adequate", "JOINT_NFEV"]

JOINT_NFEV = 25         # least-squares iterations of a joint refit (it starts from the fitted parts)


def adequate(recs, res) -> tuple[bool, dict]:
    """True when every channel fits to noise (χ²/dof ≤ CHI2_ADEQUATE) with white residuals."""
    loc = locate(recs, res)
    ok = all(t["chi2_dof"] <= CHI2_ADEQUATE for t in loc["channels"].values()) and \
        all(abs(z) <= 2 * Z_WHITE for z in loc["whiteness"].values())
    return ok, loc


def _sources(res, effects):
    """label → {inner param name: value} of a fit, plus 'base' → a, b, s."""
    from ..model.effects.compose import compose
    out = {"base": {k: res.params[k] for k in ("a", "b", "s")}}
    for e in compose(effects):
        inner = getattr(e, "inner", e)
        out[inner.label()] = {p.name: res.params[q.name] for p, q in zip(inner.params, e.params)}
    return out


def forward_backward(recs, base, pool, *, screened=(), jobs=1, progress=None, max_effects=3, max_trials=6):
    """Select effects from ``pool`` (single-effect results: dicts with 'effects', 'res').

    ``screened``: further single-effect results of short screening fits (not refitted); from the second
    step on they are tried too (an effect that alone explains little can complete another), starting
    from their screening values.

    Returns {'steps': [...], 'effects': [Effect], 'res': FitResult, 'trials': [...], 'dropped': [...],
    'seconds': float}; each step holds the effect added, the evidence D (per channel), the CV check and
    the χ²/dof per channel before and after.
    """
    t0 = time.perf_counter()
    say = progress or (lambda s: None)
    singles = [p for p in pool if "res" in p]
    for p in singles:
        p["evidence"] = evidence(base, p["res"])
    singles.sort(key=lambda p: p["evidence"]["D"])
    src = {"base": {k: base.params[k] for k in ("a", "b", "s")}}
    have = {p["effects"][0].label() for p in singles}
    extra = [p for p in screened if "res" in p and p["effects"][0].label() not in have
             and p["effects"][0].name != "local_defect"]
    for p in extra:
        p["evidence"] = evidence(base, p["res"])
    extra.sort(key=lambda p: p["evidence"]["D"])
    for p in singles + extra:
        src.update({k: v for k, v in _sources(p["res"], p["effects"]).items() if k != "base"})
    chosen, cur, steps, trials = [], base, [], []
    fits = {(): base}                                 # fitted effect sets (by labels) → FitResult
    for p in singles:
        fits[(p["effects"][0].label(),)] = p["res"]
    while len(chosen) < max_effects:
        ok, _ = adequate(recs, cur)
        if chosen and ok:
            break
        if not chosen:
            options = [(p["effects"], p["res"]) for p in singles]
        else:
            ok = sorted((p for p in singles + extra if compatible(chosen + p["effects"])),
                        key=lambda p: p["evidence"]["D"])
            kinds, first, rest = set(), [], []
            for p in ok:                               # one trial per kind of effect first, then the others
                e = p["effects"][0]
                kind = (e.name, getattr(e, "pivot", None) is not None)
                (rest if kind in kinds else first).append(p)
                kinds.add(kind)
            tries = (first + rest)[:max_trials]
            tasks = []
            for p in tries:
                effs = chosen + p["effects"]
                srcs = {**src, **_sources(cur, chosen)}
                tasks.append(Task(" + ".join(e.label() for e in effs), effs, recs, start_for(effs, srcs),
                                  max_nfev=JOINT_NFEV))
            say(f"forward step {len(chosen) + 1}: {len(tasks)} joint refits")
            outs = run_tasks(tasks, jobs, say)
            options = []
            for t, o in zip(tasks, outs):
                if "res" in o:
                    options.append((t.effects, o["res"]))
                    fits[tuple(sorted(e.label() for e in t.effects))] = o["res"]
                else:
                    trials.append({"effects": [e.label() for e in t.effects], "error": o["error"]})
        scored = []
        for effs, res in options:
            ev = evidence(cur, res)
            scored.append((ev["D"], effs, res, ev))
            if chosen:
                trials.append({"effects": [e.label() for e in effs], "delta_bic": ev["D"]})
        if not scored:
            break
        scored.sort(key=lambda s: s[0])
        d, effs, res, ev = scored[0]
        if d >= -D_CRIT:
            break
        added = effs[-1]
        steps.append({"effect": added, "evidence": ev, "cv": cv_evidence(cur, res), "before": cur, "after": res})
        say(f"selected {added.label()} (D = {d:.1f})")
        chosen, cur = list(effs), res
    dropped = []
    if len(chosen) >= 2:                               # backward pass
        for e in list(chosen):
            rest = [x for x in chosen if x is not e]
            key = tuple(sorted(x.label() for x in rest))
            res0 = fits.get(key)
            if res0 is None:
                t = Task(" + ".join(x.label() for x in rest), rest, recs,
                         start_for(rest, _sources(cur, chosen)), max_nfev=JOINT_NFEV)
                o = run_tasks([t], 1)[0]
                res0 = o.get("res")
                if res0 is None:
                    continue
                fits[key] = res0
            ev = evidence(res0, cur)
            if ev["D"] >= -D_CRIT:
                say(f"backward: {e.label()} is no longer needed (D = {ev['D']:.1f})")
                dropped.append({"effect": e.label(), "delta_bic": ev["D"]})
                chosen, cur = rest, res0
                steps = [s for s in steps if s["effect"] is not e]
        for s in steps:                                # the evidence of each effect within the final model
            rest = [x for x in chosen if x is not s["effect"]]
            res0 = fits.get(tuple(sorted(x.label() for x in rest)))
            if res0 is not None:
                s["in_final"] = evidence(res0, cur)
    return {"steps": steps, "effects": chosen, "res": cur, "trials": trials, "dropped": dropped,
            "singles": singles, "seconds": time.perf_counter() - t0}
