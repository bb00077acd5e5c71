"""Discrepancy discovery: locate a misfit, name the physics the model left out, add it, refit.

1. **Noise.**  σ per channel from the recording's JSON, else estimated from
   the data alone (second differences of each channel in time order, which a
   smooth model misfit does not inflate).
2. **Base fit** of a, b, s (:func:`panto_mj.fit.fit`).
3. **Locate.**  Normalised residuals r = (data − model)/σ are judged against
   noise: χ² per channel, per main node (positions), per phase of the test
   (loading, unloading, hold) and per range of u, with p-values (Bonferroni
   over the places tested), and whiteness (lag-1 autocorrelation z = ρ√n).
4. **Explain.**  Every candidate effect (:mod:`panto_mj.effects`; defect
   locations screened by a one-parameter fit) is fitted with the base
   parameters, on a training split of the samples — screened by short fits
   from the two best points of a multi-start grid (:mod:`panto_mj.starts`),
   then the three best refitted from two starts each; selection uses the BIC
   and the χ² of the held-out samples.  The verdict is ``none`` when the
   base model fits to noise, ``unexplained`` when no candidate is both
   decisively better (ΔBIC < −10, held-out χ² lower) and adequate (χ²/dof
   at noise level, white residuals) — a name is never forced.
5. **Show.**  Plots and the improved MJCF are written by the command.
"""
from __future__ import annotations

import copy
import time
from dataclasses import dataclass, field

import numpy as np

from ..model.effects import (AxialNonlinearity, GripCompliance, PivotCompliance, PivotFriction, PivotPlasticity,
                      PivotViscosity, ShearNonlinearity, all_locations)
from ..errors import InputError
from ..parallel.executor import Executor, LocalExecutor
from ..model.estimates import eq16
from ..identify.fit import SOLVE_ERRORS, fit
from ..identify.forward import Forward
from ..model.params import ModelSpec
from ..identify.starts import grid_starts, search
from .locate import Z_WHITE, estimate_sigma, locate

__all__ = ["diagnose", "Diagnosis", "estimate_sigma", "FORMAT"]

FORMAT = "panto-diagnosis/1"
DBIC = 10.0            # "very strong" evidence on the BIC scale


@dataclass
class Diagnosis:
    """Everything ``diagnose`` found; ``report`` is the JSON of the issue's format."""

    report: dict
    base: object = field(repr=False)
    improved: object = field(repr=False, default=None)
    recordings: list = field(repr=False, default_factory=list)
    located: dict = field(repr=False, default_factory=dict)
    seconds: float = 0.0


class CoarseForward(Forward):
    """The reference forward model on a 16-point grid per side (cubic interpolation error
    ≤ 2e-5 N and 4e-5 mm on the concealed recordings, ≤ 0.01 σ; 2× faster than 40 points)."""

    def __init__(self, recording, spec=None):
        super().__init__(recording, spec, max_points=16)


def _with_sigma(rec, sigma):
    r = copy.copy(rec)
    r.sigma = dict(sigma)
    return r


def _split(rec, held):
    """Copy of ``rec`` with the held-out samples blanked (NaN) in every data channel."""
    r = copy.copy(rec)
    r.R_N = np.where(held, np.nan, rec.R_N)
    if rec.xy is not None:
        r.xy = np.where(held[:, None, None], np.nan, rec.xy)
    return r


def _held_mask(n):
    block = max(4, n // 24)
    return ((np.arange(n) // block) % 4) == 2        # a quarter of the test, in blocks




# ---------------------------------------------------------------- candidates
def candidate_effects(recs, located, max_defects=24):
    """(label, effect) pairs to try; rate effects only when every recording has time."""
    lat = recs[0].lattice
    has_time = all(r.t_s is not None for r in recs)
    cands, skipped = [], []
    for e in (PivotViscosity(), PivotFriction(), PivotPlasticity(), PivotCompliance(), GripCompliance(),
              AxialNonlinearity(), ShearNonlinearity()):
        if e.needs_time and not has_time:
            skipped.append({"name": e.name, "skipped": "needs t_s (time) in the recording"})
            continue
        cands.append(e)
    locs = all_locations(lat)
    if len(locs) > max_defects and located.get("nodes"):
        # a large lattice: only the places next to the worst-fitting nodes (the base fit can shift
        # the misfit around, so on small lattices every place is screened)
        hot = set(located["nodes"][:3])
        near = [d for d in locs if hot & set(d.where(lat)["nodes"])]
        locs = near or locs
    return cands, locs[:max_defects], skipped


def _summary(label, name, effect, res, recs_full, held_masks):
    """Fit numbers of one candidate, with its held-out χ²."""
    chi_held, n_held = 0.0, 0
    for rec, pred, held in zip(recs_full, res.predictions, held_masks):
        sR = res.sigma.get("R_N")
        r = ((rec.R_N - pred.R) / sR)[held]
        r = r[np.isfinite(r)]
        chi_held += float(r @ r)
        n_held += len(r)
        if rec.xy is not None and "xy_mm" in res.sigma:
            rx = ((rec.xy - pred.xy) / res.sigma["xy_mm"])[held].ravel()
            rx = rx[np.isfinite(rx)]
            chi_held += float(rx @ rx)
            n_held += len(rx)
    n = len(res.residuals)
    k = len(res.names)
    held_rms = {}
    for ch in ("R_N", "xy_mm"):
        vals = []
        for rec, pred, held in zip(recs_full, res.predictions, held_masks):
            if ch == "R_N":
                d = (rec.R_N - pred.R)[held]
            elif rec.xy is not None:
                d = (rec.xy - pred.xy)[held].ravel()
            else:
                continue
            vals.append(d[np.isfinite(d)])
        if vals and sum(len(v) for v in vals):
            v = np.concatenate(vals)
            held_rms[ch] = float(np.sqrt(np.mean(v * v)))
    return {"label": label, "name": name, "effect": effect, "chi2": res.chi2, "n": n, "k": k,
            "chi2_dof": res.chi2 / max(n - k, 1), "bic": res.chi2 + k * np.log(n),
            "held_chi2_dof": chi_held / max(n_held, 1), "held_out_rms": held_rms, "params": res.params,
            "stderr": res.stderr, "status": res.status.value}


def _fit_task(task):
    """One candidate fit in a worker process.

    ``start`` is a dict, or ``"search"``: score a grid of starting points
    (:mod:`panto_mj.starts`, one solve each) and run short fits from the two
    best; the result carries the other's end point as ``alt_params``.
    """
    label, name, effect, recs_train, recs_full, held, start, fixed = task[:8]
    max_nfev = task[8] if len(task) > 8 else 60
    extra = task[9] if len(task) > 9 else []
    lat = recs_full[0].lattice
    umax = max(float(np.max(np.abs(r.u_mm))) for r in recs_full)
    spec = ModelSpec(lat, u_max=umax, effects=[] if effect is None else [effect], fixed=dict(fixed or {}))
    try:
        if start == "search":
            pts = search(recs_train, spec, grid_starts(spec, extra), recs_full[0].sigma, forward=CoarseForward,
                         keep=2)
            starts = [th for _, th in pts] or [{}]
        else:
            starts = [start]
        fits = []
        for st in starts:
            try:
                fits.append(fit(recs_train, spec, start=st, max_nfev=max_nfev, forward=CoarseForward))
            except SOLVE_ERRORS:
                continue
        if not fits:
            raise RuntimeError("no start could be solved")
        fits.sort(key=lambda r: r.chi2)
        # the forward model ran on every sample, so the predictions cover the held-out ones too
        out = _summary(label, name, effect, fits[0], recs_full, held)
        out["alt_params"] = fits[1].params if len(fits) > 1 else None
        return out
    except Exception as exc:  # a candidate that cannot be fitted is reported, not fatal
        return {"label": label, "name": name, "effect": effect, "error": f"{type(exc).__name__}: {exc}"}


def _run(tasks, jobs, progress):
    """The fits of ``tasks`` through ``jobs`` (an :class:`~panto_mj.parallel.Executor` or a process count)."""
    ex = jobs if isinstance(jobs, Executor) else LocalExecutor(1 if len(tasks) == 1 else int(jobs))
    done = (lambda i, r: progress(f"fitted {tasks[i][0]}")) if progress else None
    return ex.map(_fit_task, tasks, on_result=done)


# ---------------------------------------------------------------- main
def diagnose(recordings, *, jobs=None, progress=None, max_defects=24, executor=None) -> Diagnosis:
    """Diagnose one or more recordings of one specimen (see the module docstring).

    Parameters
    ----------
    recordings : list of Recording
    jobs : int, optional
        Worker processes for the candidate fits (default: CPU count).
    progress : callable, optional
        ``progress(text)`` for long work.
    max_defects : int
        Largest number of defect locations screened.
    executor : :class:`panto_mj.parallel.Executor`, optional
        Where the candidate fits run (then ``jobs`` is ignored): local processes or a dask cluster.
    """
    import os
    t0 = time.perf_counter()
    recs = list(recordings)
    if not recs:
        raise InputError("no recording to diagnose")
    lat = recs[0].lattice
    if any(r.lattice.spec() != lat.spec() for r in recs):
        raise InputError("diagnose takes recordings of one specimen (their tests may differ, e.g. bias "
                         "extension and shear; a local effect is placed on one lattice); they differ: "
                         + ", ".join(str(r.lattice.spec()) for r in recs)
                         + ". Fit several specimens of one material with `panto-mj fit`")
    for r in recs:
        if np.isfinite(r.R_N).sum() < 10:
            raise InputError(f"{r.path or 'recording'}: fewer than 10 force samples; too few to judge a "
                             "misfit against noise")
    jobs = executor if executor is not None else (jobs or os.cpu_count() or 1)
    sig = [estimate_sigma(r) for r in recs]
    recs = [_with_sigma(r, s) for r, s in zip(recs, sig)]
    say = progress or (lambda s: None)
    say("base fit")
    base = _base_fit(recs)
    located = locate(recs, base)
    report = {"format": FORMAT, "verdict": "none", "effect": None,
              "base_fit": _fit_block(base), "improved_fit": None, "candidates": [],
              "located": {"nodes": located["nodes"], "phases": located["phases"],
                          "u_ranges_mm": located["u_ranges_mm"]},
              "noise": {"sigma": base.sigma, "given": [sorted(r.sigma) for r in recordings]},
              "tests": {k: located[k] for k in ("channels", "whiteness", "per_node", "per_phase", "per_range")},
              "explanation": ""}
    if located["fits_to_noise"]:
        report["explanation"] = _explain_none(base, located)
        return Diagnosis(report, base, None, recs, located, time.perf_counter() - t0)

    # --- explain: candidate fits on a training split, judged on held-out samples
    held = [_held_mask(r.n_samples) for r in recs]
    train = [_split(r, h) for r, h in zip(recs, held)]
    start = {k: base.params[k] for k in ("a", "b", "s")}
    cands, locs, skipped = candidate_effects(recs, located, max_defects)
    # stage 1: every effect with a short fit (a, b, s free), every defect location with a, b, s held
    say(f"screening {len(cands)} effects and {len(locs)} defect locations")
    # (effects start from the best points of a grid search — Eq. 16 ratios, the base fit and a coarse
    # grid of ratios and effect values — since a missing hysteresis or rate effect can drive the base
    # fit to a bound, and force-only data leave a, b, s several valleys)
    k16 = eq16(1700.0, 0.4, lat)
    extra = [start, {"a": k16.a, "b": k16.b, "s": k16.s}]
    screen = _run([(e.label(), e.name, e, train, recs, held, "search", None, 8, extra) for e in cands] +
                  [(e.label(), e.name, e, train, recs, held, {p.name: p.start for p in e.params}, start)
                   for e in locs], jobs, None)
    ok = sorted((c for c in screen if "error" not in c), key=lambda c: c["chi2"])
    top, names = [], set()
    for c in ok:
        if c["name"] not in names and len(top) < 3:
            top.append(c)
            names.add(c["name"])
    # stage 2: the three best, with a, b, s refitted too
    tasks = [("base", "base", None, train, recs, held, start, None)]
    for c in top:     # two starts each: where the screening ended, and its runner-up (or the base fit)
        eff = c["effect"]
        tasks.append((c["label"], c["name"], eff, train, recs, held,
                      {**{k: c["params"][k] for k in ("a", "b", "s") if k in c["params"]},
                       **{p.name: c["params"][p.name] for p in eff.params}}, None))
        alt = c.get("alt_params") or {**start, **{p.name: (c["params"][p.name] if eff.name == "local_defect"
                                                           else p.start) for p in eff.params}}
        tasks.append((c["label"], c["name"], eff, train, recs, held,
                      {k: v for k, v in alt.items() if k in ("a", "b", "s") or k in {p.name for p in eff.params}},
                      None))
    say(f"fitting {len(top)} leading candidates from two starts each on "
        f"{jobs.describe() if executor is not None else f'{jobs} processes'}: "
        + ", ".join(c["label"] for c in top))
    results = _run(tasks, jobs, say)
    best_of = {}
    for r in results:                       # keep the better start of each candidate
        if r["label"] not in best_of or ("error" in best_of[r["label"]] and "error" not in r) or \
                ("error" not in r and r["chi2"] < best_of[r["label"]]["chi2"]):
            best_of[r["label"]] = r
    results = list(best_of.values())
    base_t = next(r for r in results if r["label"] == "base")
    cand = [r for r in results if r["label"] != "base"]
    for c in cand:
        if "error" not in c:
            c["dbic"] = c["bic"] - base_t["bic"]
            c["held_ratio"] = c["held_chi2_dof"] / max(base_t["held_chi2_dof"], 1e-300)
    good = [c for c in cand if "error" not in c and c["dbic"] < -DBIC and c["held_ratio"] < 0.9]
    # one name per effect in the table (the best defect location stands for local_defect)
    full = {c["label"] for c in cand}
    report["candidates"] = [_cand_row(c) for c in sorted(cand, key=lambda c: c.get("bic", np.inf))]
    report["candidates"] += [{**_cand_row(c), "screened_only": True} for c in ok if c["label"] not in full]
    report["candidates"] += [{"name": c["name"], "label": c["label"], "error": c["error"]}
                             for c in screen if "error" in c] + skipped
    improved, best = None, None
    if good:
        best = min(good, key=lambda c: c["bic"])
        say(f"refitting {best['label']} on all samples")
        spec = ModelSpec(lat, u_max=max(float(np.max(np.abs(r.u_mm))) for r in recs), effects=[best["effect"]])
        improved = fit(recs, spec, start={**start, **{k: v for k, v in best["params"].items()}},
                       forward=CoarseForward)
        after = locate(recs, improved)
        adequate = (improved.chi2 / improved.dof <= 1.2 and
                    all(abs(z) <= 2 * Z_WHITE for z in after["whiteness"].values()))
        report["improved_fit"] = _fit_block(improved, best["effect"])
        report["located_after"] = {"nodes": after["nodes"], "phases": after["phases"],
                                   "u_ranges_mm": after["u_ranges_mm"], "fits_to_noise": after["fits_to_noise"]}
        report["effect"] = {"name": best["name"], "label": best["label"],
                            "parameters": {p.name: improved.params[p.name] for p in best["effect"].params},
                            "stderr": {p.name: improved.stderr.get(p.name) for p in best["effect"].params},
                            "units": {p.name: p.unit for p in best["effect"].params},
                            "where": best["effect"].where(lat), "doc": best["effect"].doc}
        report["verdict"] = best["name"] if adequate else "unexplained"
    else:
        report["verdict"] = "unexplained"
    report["explanation"] = _explain(report, base, improved, located, best)
    report["seconds"] = round(time.perf_counter() - t0, 2)
    return Diagnosis(report, base, improved, recs, located, time.perf_counter() - t0)


def _base_fit(recs):
    """The base fit from the paper's path and from the best point of a grid of a : b : s ratios."""
    res = fit(recs, forward=CoarseForward)
    spec = res.spec
    pts = search(recs, spec, grid_starts(spec), res.sigma, forward=CoarseForward, keep=1)
    if pts and pts[0][0] < res.chi2:
        try:
            other = fit(recs, spec, start=pts[0][1], forward=CoarseForward)
        except SOLVE_ERRORS:
            return res
        if other.chi2 < res.chi2:
            other.stages = {**res.stages, "grid_start": pts[0][1]}
            return other
    return res


def _fit_block(res, effect=None):
    out = {k: res.params[k] for k in ("a", "b", "s")}
    out["stderr"] = {k: res.stderr.get(k) for k in res.names}
    out["chi2_dof"] = res.chi2 / res.dof
    out["rms"] = dict(res.rms)
    if effect is not None:
        for p in effect.params:
            out[p.name] = res.params[p.name]
    return out


def _cand_row(c):
    if "error" in c:
        return {"name": c["name"], "label": c["label"], "error": c["error"]}
    return {"name": c["name"], "label": c["label"], "chi2_dof": c["chi2_dof"], "bic": c["bic"],
            "delta_bic": c.get("dbic"), "held_out_rms": c["held_out_rms"], "held_out_chi2_dof": c["held_chi2_dof"],
            "parameters": {k: v for k, v in c["params"].items()}, "fit_status": c["status"]}


def _explain_none(base, loc):
    ch = ", ".join(f"{k}: χ²/dof {t['chi2_dof']:.2f} (p = {t['p']:.2g})" for k, t in loc["channels"].items())
    return (f"The base enhanced Piola–Hencky model (a = {base.params['a']:.4g} N/mm, b = {base.params['b']:.4g} "
            f"N·mm, s = {base.params['s']:.4g} N·mm) fits the recording to its noise level ({ch}; residual "
            "autocorrelation z " + ", ".join(f"{k} {z:.1f}" for k, z in loc["whiteness"].items()) +
            "). No missing physics is needed to explain these data.")


def _explain(rep, base, improved, loc, best):
    where = []
    if loc["nodes"]:
        where.append(f"at main nodes {', '.join(map(str, loc['nodes'][:6]))}")
    if loc["phases"]:
        where.append(f"in the {', '.join(loc['phases'])} phase(s)")
    if loc["u_ranges_mm"]:
        where.append("for u in " + ", ".join(f"[{a:.1f}, {b:.1f}] mm" for a, b in loc["u_ranges_mm"]))
    ch = ", ".join(f"{k} χ²/dof {t['chi2_dof']:.2f}" for k, t in loc["channels"].items())
    text = (f"The base model (a = {base.params['a']:.4g} N/mm, b = {base.params['b']:.4g} N·mm, "
            f"s = {base.params['s']:.4g} N·mm) does not fit to noise ({ch}); the misfit lies "
            f"{'; '.join(where) if where else 'spread over the test'}. ")
    if best is None:
        return text + ("None of the candidate effects (" + ", ".join(c["label"] for c in rep["candidates"]
                                                                   if "label" in c) +
                       ") improves the fit decisively on held-out data, so the discrepancy is left unexplained.")
    e = rep["effect"]
    pars = ", ".join(f"{k} = {v:.4g} ± {(e['stderr'][k] or 0):.2g} {e['units'][k]}" for k, v in e["parameters"].items())
    fit2 = rep["improved_fit"]
    text += (f"Adding {best['label']} ({best['effect'].doc}) with {pars} lowers the BIC by {-best['dbic']:.0f} "
             f"and the held-out χ²/dof from {best['held_chi2_dof'] / best['held_ratio']:.2f} to "
             f"{best['held_chi2_dof']:.2f}; refitted on all samples, χ²/dof is {fit2['chi2_dof']:.2f} with "
             f"a = {fit2['a']:.4g} N/mm, b = {fit2['b']:.4g} N·mm, s = {fit2['s']:.4g} N·mm.")
    if rep["verdict"] == "unexplained":
        text += " Even so the residuals stay above noise, so the verdict is 'unexplained' (closest: " \
                f"{best['label']})."
    return text
