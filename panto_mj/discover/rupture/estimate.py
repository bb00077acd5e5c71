"""Rupture as a candidate of a diagnosis: which elements broke, at which threshold, with what uncertainty.

A threshold makes χ² discontinuous (a sample jumps across a drop when the
threshold moves past it), so it is never handed to a finite-difference
least-squares Jacobian.  Instead, for each target (pivots on |ψ|, rad;
links on axial strain, –):

1. **Drops.**  :func:`panto_mj.discover.rupture.drops.detect_drops` (no drop: both
   candidates are skipped with that reason; nothing else changes).
2. **Intact fit** of a, b, s on the samples before the first drop.
3. **Drop by drop** (greedy, in order; :mod:`panto_mj.discover.rupture.greedy`): the model as broken so far is
   followed to the sample before the drop; every intact element's criterion
   is evaluated there (c_b) and at the sample after (c_a, same broken set).
   The candidates are the elements within ``CAND_WITHIN_XY`` (50 %) of the
   largest c_a when positions are recorded (the element that broke may be a
   weak one well below the most loaded: a Weibull modulus of 10 puts the
   weakest of 30 elements near 0.7 of the median, and the tracked nodes can
   tell it), within ``CAND_WITHIN`` (15 %) on force alone (on a force-only
   12×2 sawtooth 50 % let near-equivalent elements in and broke 8 elements
   for 6; force cannot tell a weak element from a more loaded one).  Each
   candidate is broken in turn at the sample after the drop and the sheet
   followed over the samples up to the next drop (≤ ``WINDOW`` samples);
   its χ² there — the drop itself and every later sample of the window,
   force and positions (the split nodes move apart), the first drop
   included — ranks it (more than ``SCREEN`` candidates: first ranked on the
   ``SCREEN_SAMPLES`` samples after the drop).  The best is taken; every
   candidate within ``AMBIGUOUS_DCHI2`` (6, a likelihood ratio of 20) of it
   is **equally plausible**, and the report says so (without positions,
   mirror-image elements give the same drop).
   A candidate must be admissible: loaded now beyond the largest criterion
   it carried at any earlier state of the model as broken so far (else it
   would have broken then); that largest value is also the lower end of its
   bracket.
   **Each break pays for itself**: the best candidate is broken only if its
   evidence against breaking nothing more, D = χ²_window(break) −
   χ²_window(no further break) + ln n (n the recording's residuals: the BIC
   penalty of its one threshold, σ known), is below −``D_CRIT`` (the
   calibrated threshold of every other effect).  A drop whose best break
   is not decisive stays unexplained (reported); after a break the next
   element is tried the same way in the state left by the earlier ones,
   at the same sample: a **cascade** is one event, several elements at one
   u, as many as pay for themselves (≤ ``MAX_CASCADE``).  Within a cascade
   the data fix the set of elements, not their order (the state after the
   event is the same): every element of the set is equally plausible as
   the first.  For links, every link of the best one's segment is listed
   too: which link along a segment broke changes only the bending and pivot
   torques at the segment's ends, which the fitted b, s pin too loosely to
   claim it (the report names the segment).
   **Force only: a beam over the drops.**  Without positions the window of
   one drop rarely tells the element that broke from a near-equivalent one,
   and an early wrong pick conditions every later one (on the 12×2 Weibull
   sheet rec_44 the greedy reading ended at χ²/dof 11.6 while the true
   elements, or any mirror image of them, fit at 1.04).  The drops are then
   read by :func:`panto_mj.discover.rupture.greedy.beam`: ``BEAM_WIDTH``
   (3) hypotheses are kept drop by drop, each continued by its greedy
   cascade and by the cascades started from its ``BEAM_ALTERNATIVES`` (4)
   next-ranked first elements that pay for themselves (a weak element that
   breaks first and overloads a neighbour is not the best single break),
   scored by the sum of their window χ² plus ln n per element; every
   hypothesis is then fitted on the whole curve (step 5's prescribed-break
   fit) and the smallest χ² wins.  The fitted alternatives are reported
   (``hypotheses``, with their Δχ² to the chosen one).  With positions the
   greedy reading is kept (it names the elements; the beam would cost 3–5×).
4. **Threshold.**  The first element of an event broke between the two
   samples, so its threshold lies in [c_b, c_a]: the estimate is the middle,
   its standard error the bracket's width/√12 (uniform within the bracket)
   combined with the propagated uncertainty of a, b, s (first-order, from
   the intact fit's covariance — not the whole-curve fit's, which holds the
   thresholds and so ties a, b, s to the event timing — and finite
   differences of the criterion, at the first drop; the same relative error
   at later drops).  A **later element of a cascade** broke at the same u as
   the previous one, with no sample between: its threshold is only bounded
   above, by its criterion just after the previous break at the sample after
   the drop (``bound: 'upper'``, ``upper_bound``; its criterion before the
   drop is reported as ``lower_bound``).  The model needs a value: the middle
   of the interval (criterion just before, just after the previous break) at
   the model's own event, found on the model's path, so the improved model
   breaks it in the same event (any value there does; the middle is the
   one farthest from both ends when a, b, s are refitted).
   Strain and angle thresholds inherit the weak identification of a (the
   fibers barely stretch before breaking); the equivalent force or torque
   threshold, fixed by equilibrium, is much better determined.
   The same state gives the equivalent threshold in the other criterion of
   the target (torque for pivots, N·mm; force for links, N): with the
   linear laws of Eqs. 2–3 the two criteria predict the same breaks, so the
   data cannot tell them apart, and the report says so.
5. **Whole curve.**  a, b, s are refitted on every sample with the
   thresholds held, through the rupture path
   (:class:`panto_mj.identify.rupture.forward.RuptureForward`), so the fit
   follows the sawtooth; its evidence D against the base fit is that of
   every other candidate, with one parameter per broken element.  The
   numbers of drops, events and broken elements are reported.  Steps 3–5
   run twice (``PASSES``): the second time from the whole-curve a, b, s, which
   the drop sizes pin better than the samples before the first drop (when the
   second pass names the same elements at the same drops, its whole-curve fit
   would be the first one's — same prescribed breaks, started at its optimum —
   and is not run again).  The intact fit is shared by the two targets.
"""
from __future__ import annotations

import dataclasses
import warnings

import numpy as np
from scipy.linalg import LinAlgWarning

from ...identify.fit import SOLVE_ERRORS, fit
from ...identify.forward import Forward
from ...identify.starts import grid_starts, search as grid_search
from ...identify.rupture.forward import RuptureForward
from ...identify.rupture.prescribed import PrescribedBreaks
from ...model.params import ModelSpec
from ..selection import D_CRIT, evidence
from .drops import K_DROP, detect_drops
from .effect import RUPTURE_NAMES, FoundRupture, fixed_thresholds, is_rupture
from .greedy import _FWD_TOL_MM, AMBIGUOUS_DCHI2, CAND_WITHIN, WINDOW, _Greedy, beam, counts

__all__ = ["rupture_candidates", "estimate_rupture", "rupture_task_fit", "CAND_WITHIN", "AMBIGUOUS_DCHI2",
           "WINDOW", "TARGETS", "RUPTURE_NFEV"]

RUPTURE_NFEV = 2        # least-squares iterations of the final fit through the rupture path (finite differences)
PRESCRIBED_NFEV = 12    # least-squares iterations of the whole-curve fit with the breaks prescribed at the drops
PASSES = 2              # drop-by-drop estimation from the intact fit, then again from the whole-curve fit
BEAM_WIDTH = 3          # force only: hypotheses kept drop by drop (greedy.beam), each then fitted on the whole curve
BEAM_ALTERNATIVES = 4   # force only: next-ranked first elements whose cascades are followed at each drop
JOINT_RUPTURE_NFEV = 2  # the same in a joint refit with another effect (after its prescribed-break fit)
TARGETS = (("pivot", "angle", "torque"), ("link", "strain", "force"))


def _truncate(rec, n):
    """The first n samples of a recording."""
    cut = lambda a: None if a is None else np.asarray(a)[:n]
    return dataclasses.replace(rec, u_mm=cut(rec.u_mm), R_N=cut(rec.R_N), t_s=cut(rec.t_s), xy=cut(rec.xy),
                               extra_columns={k: cut(v) for k, v in rec.extra_columns.items()})


class _Coarse(Forward):
    """The intact sheet's forward model of a diagnosis (16-point grid, as ``search.CoarseForward``)."""

    def __init__(self, recording, spec=None):
        super().__init__(recording, spec, max_points=16)


class _Forward(RuptureForward):
    def __init__(self, recording, spec=None):
        super().__init__(recording, spec, max_points=40, tol_mm=_FWD_TOL_MM)


def _cov(res):
    names = ("a", "b", "s")
    if not all(n in res.names for n in names):
        return None
    ix = [res.names.index(n) for n in names]
    sd = np.array([res.stderr[n] or 0.0 for n in names])
    C = np.asarray(res.corr)[np.ix_(ix, ix)]
    if not np.all(np.isfinite(C)):
        return None
    return C * np.outer(sd, sd)


def estimate_rupture(rec, target="pivot", criterion=None, progress=None, intact=None) -> dict:
    """Estimate the rupture of one recording (σ in ``rec.sigma``) for one target (see the module docstring).

    ``intact``: the intact fit of the same recording (the ``'intact'`` of an earlier call, e.g. for the
    other target: the samples before the first drop do not depend on the target), else fitted here.
    Returns {'effect': FoundRupture, 'res': FitResult (whole curve, thresholds held), 'intact': FitResult
    (pre-drop samples), 'drops': [Drop]}; raises ValueError when the recording has no drop.
    """
    say = progress or (lambda s: None)
    crit, other = {"pivot": ("angle", "torque"), "link": ("strain", "force")}[target]
    criterion = criterion or crit
    if criterion != crit:
        crit, other = criterion, crit
    drops = detect_drops(rec, rec.sigma["R_N"])
    if not drops:
        raise ValueError("the recording shows no force drop (see panto_mj.discover.rupture.drops): nothing broke")
    pre = _truncate(rec, drops[0].before + 1)
    if np.isfinite(pre.R_N).sum() < 10:
        raise ValueError(f"only {np.isfinite(pre.R_N).sum()} force samples before the first drop "
                         f"(u = {drops[0].u_after_mm:.4g} mm): too few to fit the intact sheet")
    if intact is None:
        say(f"{target} rupture: intact fit on the {drops[0].before + 1} samples before the first drop")
        intact = _intact_fit(pre)
    theta = {k: intact.params[k] for k in ("a", "b", "s")}
    cov = _cov(intact)
    best, fitted = None, {}
    width, n_alt = (1, 0) if rec.xy is not None and rec.tracked_nodes else (BEAM_WIDTH, BEAM_ALTERNATIVES)
    for rnd in range(PASSES):
        if width == 1 and n_alt == 0:
            g = _Greedy(rec, drops, theta, cov, target, crit, other)
            for k, d in enumerate(drops):
                g.step(k, d)
                say(f"{target} rupture (pass {rnd + 1}): drop {k + 1} at u = {d.u_after_mm:.4g} mm → "
                    + _said(g, g.per_drop[-1]))
            hyps = [g]
        else:
            hyps = beam(rec, drops, theta, cov, target, crit, other, width, n_alt)
            for j, h in enumerate(hyps):
                say(f"{target} rupture (pass {rnd + 1}): hypothesis {j + 1} of the beam (window χ² + ln n per "
                    f"element {h.score:.1f}): " + "; ".join(f"drop {r['drop']} → {_said(h, r)}" for r in h.per_drop))
        hyps = [h for h in hyps if h.elements]
        if not hyps:
            raise ValueError(f"no {target} break pays for itself at any of the {len(drops)} drops "
                             f"(evidence D ≥ −{D_CRIT:g} for each)")
        new = [h for h in hyps if tuple(_events(h)) not in fitted]
        if not new:
            break                                  # the same breaks at the same drops: the same whole-curve fits
        for j, h in enumerate(new):
            say(f"{target} rupture (pass {rnd + 1}): whole-curve fit with the breaks at the drops"
                + (f" (hypothesis {hyps.index(h) + 1})" if len(hyps) > 1 else ""))
            whole = _prescribed_fit([rec], [], h, theta, {}, PRESCRIBED_NFEV)
            fitted[tuple(_events(h))] = whole
            if best is None or whole.chi2 < best[1].chi2:
                best = (h, whole, rnd + 1)
        theta = {k: best[1].params[k] for k in ("a", "b", "s")}
    g0, whole, rnd = best
    theta = {k: whole.params[k] for k in ("a", "b", "s")}
    # the thresholds at the fitted a, b, s: brackets, bounds and model values of the same elements
    g = _Greedy(rec, drops, theta, cov, target, crit, other, fixed=g0.per_drop)
    for k, d in enumerate(drops):
        g.step(k, d)
    info = {"drops": g.per_drop, "stderr_per_element": g.se, "criterion": crit, "k_drop": K_DROP,
            "positions": g.positions, "intact_fit": {k: intact.params[k] for k in ("a", "b", "s")}, "passes": rnd,
            "parameters_used": dict(theta), "intact_samples": int(drops[0].before + 1), **counts(g.per_drop),
            "hypotheses": [{"elements": [[g._where(e) for e in ev] for ev in evs], "chi2": float(w.chi2),
                            "delta_chi2": float(w.chi2 - whole.chi2)}
                           for evs, w in sorted(fitted.items(), key=lambda kv: kv[1].chi2)]}
    eff = FoundRupture(target, crit, g.elements, g.values, info)
    say(f"{target} rupture: whole-curve fit through the rupture path, thresholds held")
    res = _fit_through([rec], [eff], theta, RUPTURE_NFEV)
    return {"effect": eff, "res": res, "intact": intact, "drops": drops}


def _said(g, row):
    """One drop of an estimation in words (progress lines)."""
    if not row["elements"]:
        return "no break pays for it"
    return (", ".join(str(g._where(x["index"])) for x in row["elements"])
            + f" ({len(row['equally_plausible'])} equally plausible)")


def _events(g):
    """The broken elements per drop of a drop-by-drop estimation (what its whole-curve fit prescribes)."""
    return [tuple(x["index"] for x in d["elements"]) for d in g.per_drop]


def _intact_fit(pre, keep=4):
    """Base fit of the samples before the first drop: from the paper's path and from the ``keep`` best
    points of a grid of a : b : s ratios (one start can land in a wrong minimum), the smallest χ²."""
    best = fit([pre], forward=_Coarse)
    pts = grid_search([pre], best.spec, grid_starts(best.spec), best.sigma, forward=_Coarse, keep=keep)
    for _, st in pts:
        try:
            other = fit([pre], best.spec, start=st, forward=_Coarse)
        except SOLVE_ERRORS:
            continue
        if other.chi2 < best.chi2:
            best = other
    return best


def _intact_with(pre, others, start, fixed, max_nfev):
    """(effects, FitResult) of the other effects fitted on the samples before the first drop.

    A local defect is placed there too: every place of its kind (pivot or segment) is fitted briefly
    and the best kept, since the screening that proposed it saw the drops, not the intact sheet."""
    from ...model.effects import LocalDefect, all_locations
    from ...model.effects.compose import compose
    lat = pre.lattice
    umax = float(np.max(np.abs(pre.u_mm)))

    def one(effs, nfev):
        spec = ModelSpec(lat, u_max=umax, effects=compose(effs), fixed=dict(fixed))
        names = {p.name for p in spec.free_params}
        st = {k: v for k, v in start.items() if k in names}
        return fit([pre], spec, start=st, max_nfev=nfev, forward=_Coarse)

    defects = [e for e in others if isinstance(e, LocalDefect)]
    if len(defects) == 1:
        d0 = defects[0]
        rest = [e for e in others if e is not d0]
        places = [d for d in all_locations(lat) if (d.pivot is None) == (d0.pivot is None)]
        best = None
        for d in places:
            try:
                r = one(rest + [d], 8)
            except SOLVE_ERRORS:
                continue
            if best is None or r.chi2 < best[1].chi2:
                best = (d, r)
        if best is not None:
            others = rest + [best[0]]
    return others, one(others, max_nfev)


def _prescribed_fit(recs, others, g, start, fixed, max_nfev):
    """Fit of a, b, s (and the other effects' parameters) on the whole curve with the elements of ``g``
    broken at the middle of their drops (:class:`panto_mj.identify.rupture.prescribed.PrescribedBreaks`:
    χ² smooth in the parameters, since no event crosses a sample)."""
    from functools import partial

    from ...model.effects.compose import compose
    lat = recs[0].lattice
    events = []
    for d in g.per_drop:
        if d["elements"]:
            ix = [x["index"] for x in d["elements"]]
            piv = [int(lat.pivots[i]) for i in ix] if g.target == "pivot" else []
            events.append((0.5 * (d["u_before_mm"] + d["u_after_mm"]), piv, [] if g.target == "pivot" else ix))
    umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
    spec = ModelSpec(lat, u_max=umax, effects=compose(others), fixed=dict(fixed or {}))
    names = {p.name for p in spec.free_params}
    return fit(recs, spec, start={k: v for k, v in start.items() if k in names}, max_nfev=max_nfev,
               forward=partial(PrescribedBreaks, events=events, max_points=40))


def _fit_through(recs, effects, start, max_nfev, fixed=None):
    """Fit of every free parameter but the thresholds through the rupture path; thresholds added to
    ``names`` (they count in the evidence penalty) with their standard errors from the estimation."""
    from ...model.effects.compose import compose
    comp = compose(effects)
    thr = fixed_thresholds(comp)
    umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
    spec = ModelSpec(recs[0].lattice, u_max=umax, effects=comp, fixed={**(fixed or {}), **thr})
    res = fit(recs, spec, start={k: v for k, v in start.items() if k not in spec.fixed}, max_nfev=max_nfev,
              forward=_Forward)
    se = {}
    for e in comp:
        inner = getattr(e, "inner", e)
        if isinstance(inner, FoundRupture):
            for p, q, v in zip(inner.params, e.params, inner.info.get("stderr_per_element", [])):
                se[q.name] = v
    res.names = list(res.names) + list(thr)
    res.stderr = {**res.stderr, **se}
    res.units = {**res.units, **{p.name: p.unit for p in spec.params}}
    return res


def rupture_candidates(recs, progress=None, jobs=None):
    """(pool entries, skipped rows) of the rupture candidates of a diagnosis (σ already set on ``recs``).

    ``jobs``: an :class:`~panto_mj.parallel.executor.Executor` or a number of local processes; with more
    than one the two targets (pivot, link) are estimated side by side after their shared intact fit
    (the same computations as one after the other: the results do not depend on the worker count)."""
    if len(recs) != 1:
        why = "rupture is estimated on one recording (each specimen breaks its own way)"
        return [], [{"name": n, "skipped": why} for n in RUPTURE_NAMES]
    rec = recs[0]
    if getattr(rec, "mass", None) is not None:
        why = ("rupture is not estimated on a dynamic recording (specimen.mass): its reaction rises and falls "
               "with the sheet's modes, which the drop test (quasi-static loading steps) would take for breaks")
        return [], [{"name": n, "skipped": why} for n in RUPTURE_NAMES]
    if np.any(np.asarray(rec.u_mm) < 0):
        return [], [{"name": n, "skipped": "rupture is followed in tension only (the recording has u < 0)"}
                    for n in RUPTURE_NAMES]
    drops = detect_drops(rec, rec.sigma["R_N"])
    if not drops:
        why = (f"no force drop (no loading step with a force fall beyond {K_DROP:g}·√2·σ_R): nothing broke")
        return [], [{"name": n, "skipped": why} for n in RUPTURE_NAMES]
    from ...parallel.executor import Executor, LocalExecutor
    parallel = isinstance(jobs, Executor) or (jobs is not None and int(jobs) > 1)
    intact = None
    if parallel:
        pre = _truncate(rec, drops[0].before + 1)
        if np.isfinite(pre.R_N).sum() >= 10:
            (progress or (lambda t: None))(f"rupture: intact fit on the {drops[0].before + 1} samples before "
                                           f"the first drop; then the pivot and link targets side by side")
            try:
                with np.errstate(over="ignore", invalid="ignore", divide="ignore"), warnings.catch_warnings():
                    warnings.simplefilter("ignore", LinAlgWarning)
                    intact = _intact_fit(pre)
            except SOLVE_ERRORS:
                intact = None
    if parallel and intact is not None:
        ex = jobs if isinstance(jobs, Executor) else LocalExecutor(2)
        pool = ex.map(_target_entry, [(rec, target, crit, intact) for target, crit, _ in TARGETS])
        for e in pool:
            e.pop("_intact", None)
        return pool, []
    pool = []
    for target, crit, _ in TARGETS:
        entry = _target_entry((rec, target, crit, intact), progress)
        pool.append(entry)
        got = entry.pop("_intact", None)
        intact = got if got is not None else intact      # one intact fit serves both targets
    return pool, []


def _target_entry(args, progress=None) -> dict:
    """The pool entry of one rupture target: (rec, target, criterion, intact fit or None) → dict."""
    rec, target, crit, intact = args
    name = "pivot_rupture" if target == "pivot" else "fiber_rupture"
    try:
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", LinAlgWarning)   # mechanisms of a broken sheet: descent handles them
            out = estimate_rupture(rec, target, crit, progress, intact=intact)
        return {"label": name, "names": [name], "effects": [out["effect"]], "res": out["res"],
                "_intact": out["intact"]}
    except (ValueError, RuntimeError, *SOLVE_ERRORS) as exc:
        return {"label": name, "names": [name], "effects": [], "error": f"{type(exc).__name__}: {exc}"}


def rupture_task_fit(task) -> dict:
    """A :class:`panto_mj.discover.search.Task` whose effects include a found rupture (a joint refit).

    The other effects' parameters and a, b, s are fitted on the samples before the first drop (the
    intact sheet, fast sensitivities; a local defect is placed there, :func:`_intact_with`); unless that
    is decisive there against the plain intact fit (ΔBIC < −D_CRIT, the selection's own threshold), the
    trial stops with that reason (the whole-curve refit costs minutes on 12×2); otherwise the drops
    are estimated again on that model (elements and thresholds: the other effect changes which break
    explains a drop and the criterion at it); the whole curve is then fitted through the rupture path
    with ``JOINT_RUPTURE_NFEV`` least-squares iterations, the thresholds held.
    """
    out = {"label": task.label, "names": [e.name for e in task.effects], "effects": task.effects}
    try:
        rup = [getattr(e, "inner", e) for e in task.effects if is_rupture(e)]
        others = [getattr(e, "inner", e) for e in task.effects if not is_rupture(e)]
        if len(rup) != 1 or len(task.recs) != 1:
            raise ValueError("a rupture fit takes one found rupture and one recording")
        r, rec = rup[0], task.recs[0]
        start = task.start if isinstance(task.start, dict) else (list(task.start) or [{}])[0]
        if not isinstance(start, dict):
            raise ValueError("a rupture fit needs starting values (the thresholds come from the drops)")
        drops = detect_drops(rec, rec.sigma["R_N"])
        if len(drops) != len(r.info.get("drops", [])):
            raise ValueError(f"{len(drops)} drops but {len(r.info.get('drops', []))} estimated")
        pre = _truncate(rec, drops[0].before + 1)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", LinAlgWarning)
            others, intact = _intact_with(pre, others, start, task.fixed, task.max_nfev)
            plain = fit([pre], ModelSpec(rec.lattice, u_max=float(np.max(np.abs(pre.u_mm))), fixed=dict(task.fixed)),
                        start={k: v for k, v in r.info.get("intact_fit", start).items() if k not in task.fixed},
                        max_nfev=8, forward=_Coarse)
            d_pre = evidence(plain, intact)["D"]
            if d_pre >= -D_CRIT:                       # nothing to add on the intact sheet: no costly refit
                raise ValueError(f"{', '.join(e.label() for e in others)} is not decisive on the "
                                 f"{len(pre.u_mm)} samples before the first drop (ΔBIC {d_pre:.1f})")
            theta = {k: v for k, v in intact.params.items()}
            other = {"angle": "torque", "torque": "angle", "strain": "force", "force": "strain"}[r.criterion]
            # the elements are chosen again: the other effect changes which break explains each drop best
            g = _Greedy(rec, drops, theta, _cov(intact), r.target, r.criterion, other, others=others)
            for k, d in enumerate(drops):
                g.step(k, d)
            if not g.elements:
                raise ValueError("with the other effect no break pays for itself at any drop")
            info = {**r.info, "drops": g.per_drop, "intact_fit": dict(theta), "stderr_per_element": g.se,
                    **counts(g.per_drop)}
            whole = _prescribed_fit(task.recs, others, g, {**start, **theta}, task.fixed, PRESCRIBED_NFEV)
            theta = dict(whole.params)
            g = _Greedy(rec, drops, theta, _cov(intact), r.target, r.criterion, other, others=others,
                        fixed=g.per_drop)
            for k, d in enumerate(drops):
                g.step(k, d)
            info = {**info, "drops": g.per_drop, "stderr_per_element": g.se, "parameters_used": dict(theta)}
            eff = FoundRupture(r.target, r.criterion, g.elements, g.values, info)
            res = _fit_through(task.recs, others + [eff], theta, JOINT_RUPTURE_NFEV, task.fixed)
        res.log = []
        out["res"], out["alt_params"] = res, None
    except Exception as exc:  # a candidate that cannot be fitted is reported, not fatal
        out["error"] = f"{type(exc).__name__}: {exc}"
    return out


def has_rupture(effects) -> bool:
    return any(is_rupture(e) for e in effects)


__all__ += ["has_rupture"]
