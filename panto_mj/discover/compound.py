"""Several effects at once: forward selection with joint refits, then a backward pass.

Forward: start from the base fit; add the candidate whose joint refit (all
parameters free) has the strongest evidence D against the current model
(:func:`panto_mj.discover.selection.evidence`); stop when no addition is
decisive (D ≥ −D_CRIT), when the fit is adequate, or at ``max_effects``.
Each step tries first the best pivot and the best segment place of a score
test at the current fit (:mod:`panto_mj.discover.score`; a place masked by
another defect in the base fit shows once that one is in), then the pool's
candidates (ordered by their single-effect evidence; one per kind, every
kind, then others up to ``max_trials``).
The trials run in batches of one per worker; once a decisive trial fits
every channel to noise (χ² per channel at p ≥ P_FLAG, white residuals) the
later batches are not run: a later trial could only improve on a fit at noise.
Backward: each selected effect is dropped in turn (the others refitted);
an effect whose removal costs less than D_CRIT is no longer needed and goes.
"""
from __future__ import annotations

import time

from ..model.effects import all_locations
from ..model.effects.compose import compatible
from .locate import Z_WHITE, locate
from .report import degeneracy
from .search import CoarseForward, Task, base_values, run_split, run_tasks, start_for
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
    out = {"base": base_values(res.params)}
    for e in compose(effects):
        inner = getattr(e, "inner", e)
        out[inner.label()] = {p.name: res.params[q.name] for p, q in zip(inner.params, e.params)}
    return out


def _workers(jobs) -> int:
    return max(1, int(getattr(jobs, "workers", jobs) or 1))


def _batches(tasks, jobs):
    """``tasks`` in consecutive batches of one task per worker (so the search can stop between them)."""
    n = _workers(jobs)
    return [tasks[i:i + n] for i in range(0, len(tasks), n)]


def _adequate_addition(recs, cur, options) -> bool:
    """True when some option so far is decisive against ``cur`` and fits to noise by the located tests
    (every channel's χ² at p ≥ P_FLAG and white; stricter than :func:`adequate` on many samples)."""
    return any(evidence(cur, res)["D"] < -D_CRIT and locate(recs, res)["fits_to_noise"] for _, res in options)


def _rescored(recs, cur, chosen, srcs, have):
    """Joint-refit tasks for the best pivot and the best segment place by the score test at ``cur``.

    The pool's places were ranked against the base fit, where one defect can mask another (the base
    a, b, s absorb both); at the current fit, with the chosen effects in, the next place shows."""
    if not any(r.xy is not None for r in recs):
        return []
    from .score import best_places, score_places
    out = []
    scored = score_places(recs, cur, chosen, all_locations(recs[0].lattice), forward=CoarseForward)
    for d in best_places(scored, 1):
        effs = chosen + [d["place"]]
        label = " + ".join(e.label() for e in effs)
        if label in have:
            continue
        st = start_for(effs, {**srcs, d["place"].label(): {"defect_factor": d["factor_start"]}})
        out.append(Task(label, effs, recs, st, max_nfev=JOINT_NFEV))
    return out


def forward_backward(recs, base, pool, *, screened=(), jobs=1, progress=None, max_effects=3, max_trials=6,
                     stop_when_adequate=True, rescore_places=True):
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
    src = {"base": base_values(base.params)}
    have = {p["effects"][0].label() for p in singles}
    extra = [p for p in screened if "res" in p and p["effects"][0].label() not in have
             and p["effects"][0].name != "local_defect"]
    for p in extra:
        p["evidence"] = evidence(base, p["res"])
    extra.sort(key=lambda p: p["evidence"]["D"])
    for p in singles + extra:
        src.update({k: v for k, v in _sources(p["res"], p["effects"]).items() if k != "base"})
    # single fits made against a base model with no proper fit (parameters at bounds) give an added effect
    # values that are no start for a joint refit: the effect then also starts at its own starting values
    degenerate = degeneracy(base) is not None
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
            # every kind gets its trial: an effect that alone explains nothing (its single fit runs to
            # the bound where it is off, because a soft a, b, s absorbed another effect) can be the one
            # needed next to that other effect; further places or starts fill up to max_trials
            tries = first + rest[:max(0, max_trials - len(first))]
            tasks = []
            srcs = {**src, **_sources(cur, chosen)}
            for p in tries:
                effs = chosen + p["effects"]
                st = start_for(effs, srcs)
                if degenerate:
                    own = start_for(effs, {**srcs, p["effects"][0].label(): {}})
                    st = [st, own] if own != st else st
                tasks.append(Task(" + ".join(e.label() for e in effs), effs, recs, st, max_nfev=JOINT_NFEV))
            if rescore_places:                        # the current fit's ranking of places goes first
                tasks = _rescored(recs, cur, chosen, srcs, set()) + tasks
                seen = set()
                tasks = [t for t in tasks if not (t.label in seen or seen.add(t.label))]
            say(f"forward step {len(chosen) + 1}: up to {len(tasks)} joint refits")
            options, done = [], 0
            for batch in _batches(tasks, jobs):
                done += len(batch)
                for t, o in zip(batch, run_split(batch, jobs, say)):
                    if "res" in o:
                        options.append((t.effects, o["res"]))
                        fits[tuple(sorted(e.label() for e in t.effects))] = o["res"]
                    else:
                        trials.append({"effects": [e.label() for e in t.effects], "error": o["error"]})
                if stop_when_adequate and _adequate_addition(recs, cur, options):
                    if done < len(tasks):
                        say(f"forward step {len(chosen) + 1}: a decisive addition fits to noise; "
                            f"{len(tasks) - done} further trials not needed")
                    break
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
        # the fits without one effect that are not at hand yet, all at once (one per worker)
        need = []
        for e in chosen:
            rest = [x for x in chosen if x is not e]
            if tuple(sorted(x.label() for x in rest)) not in fits:
                need.append(Task(" + ".join(x.label() for x in rest), rest, recs,
                                 start_for(rest, _sources(cur, chosen)), max_nfev=JOINT_NFEV))
        if need:
            say(f"backward pass: {len(need)} refits without one effect")
        for t, o in zip(need, run_tasks(need, jobs, say) if need else []):
            if "res" in o:
                fits[tuple(sorted(x.label() for x in t.effects))] = o["res"]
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
