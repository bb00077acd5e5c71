"""Candidate fits of a diagnosis: the candidate list, one fit per task, and a pool of worker processes.

A task fits a base model plus a list of effects (composed as model
modifiers, :mod:`panto_mj.model.effects.compose`) to every sample of the
recordings, from given starting values or from the best points of a grid
search (:mod:`panto_mj.identify.starts`).  Defect locations are screened
with the global stiffness of their own family refitted (a pivot with s, a
segment with a and b), since the base fit has already absorbed part of any
defect into that global value.
"""
from __future__ import annotations

import warnings

import numpy as np
from scipy.linalg import LinAlgWarning

from ..identify.fit import SOLVE_ERRORS, fit
from ..identify.forward import Forward
from ..identify.starts import grid_starts, search
from ..errors import InputError
from ..model.effects import (AxialNonlinearity, CrossingFriction, GripCompliance, PivotCompliance, PivotFriction,
                             PivotPlasticity, PivotViscosity, ShearLocking, ShearNonlinearity, all_locations)
from ..model.effects.compose import compose
from ..model.params import ModelSpec
from ..parallel.executor import Executor, LocalExecutor
from .rupture.effect import is_rupture

__all__ = ["CoarseForward", "candidate_effects", "Task", "run_tasks", "run_split", "defect_fixed", "start_for",
           "thinned", "LIBRARIES", "BASE_KEYS", "base_values"]

#: The base model's parameters: a, b, s, and the damping α (1/s), β (s) of a dynamic recording.
BASE_KEYS = ("a", "b", "s", "alpha", "beta")


def base_values(params) -> dict:
    """The base parameters in ``params`` (a, b, s; α, β when the fit was dynamic): where a candidate's
    fit starts.  A dynamic candidate that started α, β at their defaults would spend its first
    iterations (a forward solve each) finding the damping again."""
    return {k: params[k] for k in BASE_KEYS if k in params}

#: The candidate effects a diagnosis screens, by the physics of the specimen.  ``default``: the
#: pantographic sheet (the library the selection threshold was calibrated on).  ``woven``: a woven
#: fabric in bias extension (yarns turning about their crossings): crossing friction with its stick
#: range in place of pivot friction and pivot plasticity (on loading it contains both: a fixed stick
#: range is pivot friction, a vanishing pivot spring beside it is plasticity; and unlike plasticity
#: it composes with a locking law), shear locking at a jam angle in place of the quartic shear law.
#: Six candidates against seven: the multiple-comparison load on the threshold is no larger.
LIBRARIES = {
    "default": (PivotViscosity, PivotFriction, PivotPlasticity, PivotCompliance, GripCompliance,
                AxialNonlinearity, ShearNonlinearity),
    "woven": (PivotViscosity, CrossingFriction, PivotCompliance, GripCompliance, AxialNonlinearity, ShearLocking),
}


class CoarseForward(Forward):
    """The reference forward model on a 16-point grid per side (cubic interpolation error
    ≤ 2e-5 N and 4e-5 mm on the concealed recordings, ≤ 0.01 σ; 2× faster than 40 points)."""

    def __init__(self, recording, spec=None):
        super().__init__(recording, spec, max_points=16)


def candidate_effects(recs, located, max_defects=24, base=None, places_per_kind=4, physics="default"):
    """(effects, defect locations, skipped) to try; rate effects only when every recording has time.

    ``physics``: a key of :data:`LIBRARIES` (the candidate effects).

    On a lattice with more than ``max_defects`` places, the ``places_per_kind`` pivots and segments
    that Rao's score test ranks best at the fit ``base`` are screened
    (:func:`panto_mj.discover.score.score_places`; without ``base``, or when it cannot be formed, the
    places next to the three worst-fitting nodes)."""
    lat = recs[0].lattice
    has_time = all(r.t_s is not None for r in recs)
    cands, skipped = [], []
    if physics not in LIBRARIES:
        raise InputError(f"physics = {physics!r}: use one of {', '.join(LIBRARIES)} (woven: a woven fabric, "
                         f"crossing friction and shear locking)")
    for e in (cls() for cls in LIBRARIES[physics]):
        if e.needs_time and not has_time:
            skipped.append({"name": e.name, "skipped": "needs t_s (time) in the recording"})
            continue
        cands.append(e)
    if not any(r.xy is not None for r in recs):
        # force alone cannot place a defect (many places give the same curve within noise)
        skipped.append({"name": "local_defect", "skipped": "needs node positions to be placed"})
        return cands, [], skipped
    locs = all_locations(lat)
    if len(locs) > max_defects and base is not None:
        from .score import best_places, score_places
        ranked = best_places(score_places(recs, base, [], locs, forward=CoarseForward), places_per_kind)
        if ranked:
            return cands, [d["place"] for d in ranked], skipped
    if len(locs) > max_defects and located.get("nodes"):
        # a large lattice: only the places next to the worst-fitting nodes
        hot = set(located["nodes"][:3])
        near = [d for d in locs if hot & set(d.where(lat)["nodes"])]
        locs = near or locs
    return cands, locs[:max_defects], skipped


SEARCH_SAMPLES = 48     # samples a history model's grid of starting points is scored on
SCREEN_NFEV = 8         # least-squares iterations of a screening fit (it ranks candidates)


def thinned(rec, max_samples=SEARCH_SAMPLES):
    """``rec`` at about ``max_samples`` of its samples: every k-th, the last, and the two samples at each
    change of phase (loading, unloading, hold), so every reversal and hold is kept; times stay the
    recorded ones (a rate effect sees the same Δt in total).  The recording itself when it is short."""
    n = len(rec.u_mm)
    if n <= max_samples:
        return rec
    import copy
    ph = rec.phases()
    change = np.flatnonzero(ph[1:] != ph[:-1])
    k = int(np.ceil(n / max_samples))
    keep = np.unique(np.concatenate([np.arange(0, n, k), [n - 1], change, change + 1]))
    out = copy.copy(rec)
    out.u_mm, out.R_N = rec.u_mm[keep], rec.R_N[keep]
    out.t_s = None if rec.t_s is None else rec.t_s[keep]
    out.xy = None if rec.xy is None else rec.xy[keep]
    out.extra_columns = {c: v[keep] for c, v in rec.extra_columns.items()}
    return out


def dynamic_grid(p, n=5):
    """Starting values of an effect parameter on a dynamic recording: log-spaced from just above its
    lower bound (the effect nearly off: the base fit is the best model without it) to the largest
    value of its quasi-static grid.  A quasi-static grid alone starts far too high for rate effects:
    over a test of milliseconds a pivot viscosity of 0.1 N·mm·s/rad (the smallest quasi-static start)
    is a hundred times the whole damping of the sheet."""
    hi = max(p.grid) if p.grid else (p.start if p.start is not None else p.upper / 3.0)
    lo = p.lower * 3.0
    if not (hi > lo > 0):
        return tuple(p.grid) or ((p.start,) if p.start is not None else ())
    return tuple(float(v) for v in np.geomspace(lo, hi, n))


def defect_fixed(defect, base_params):
    """Parameters held in a defect's screening fit: those of the other families (see the module docstring)."""
    keep = ("s",) if defect.pivot is not None else ("a", "b")
    return {k: base_params[k] for k in ("a", "b", "s") if k not in keep}


def start_for(effects, sources):
    """Starting values of a composed model: ``sources`` maps effect label → {inner name: value} (and 'base')."""
    st = dict(sources.get("base", {}))
    for e in compose(effects):
        inner = getattr(e, "inner", e)
        src = sources.get(inner.label(), {})
        for p, q in zip(inner.params, e.params):
            st[q.name] = src.get(p.name, p.start)
    return st


class Task:
    """One candidate fit: ``effects`` on the base model, from ``start`` (dict or 'search')."""

    def __init__(self, label, effects, recs, start, fixed=None, max_nfev=60, extra=None, forward=CoarseForward):
        self.label, self.effects, self.recs = label, list(effects), recs
        self.start, self.fixed, self.max_nfev = start, dict(fixed or {}), max_nfev
        self.extra, self.forward = list(extra or []), forward

    def __call__(self):
        if any(is_rupture(e) for e in self.effects):      # thresholds held, fitted through the breaks
            from .rupture import rupture_task_fit
            return rupture_task_fit(self)
        # a trial step far from equilibrium can overflow before the solver reports the failure, which the
        # fit handles (it steps back); the warnings of such failed solves are not the user's business
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", LinAlgWarning)     # a singular trial tangent: the solve fails
            return self._fit()

    @property
    def dynamic(self) -> bool:
        """Every recording is dynamic (``specimen.mass``): a forward solve is a time integration."""
        return all(getattr(r, "mass", None) is not None for r in self.recs)

    def _starts(self, spec):
        """The grid of starting points; on dynamic recordings only the effect's own grid at the given
        starts that carry the damping (the base fit's a, b, s, α, β: a dynamic solve costs a second
        where a quasi-static one costs milliseconds, and the base fit has found the valley of a : b : s)."""
        dyn = [e for e in self.extra if "alpha" in e]
        if not self.dynamic or not dyn:
            return grid_starts(spec, self.extra)
        eff = [p for p in spec.free_params if p.name not in BASE_KEYS]
        vals = [dynamic_grid(p) for p in eff]
        import itertools
        return [{**e, **{p.name: v for p, v in zip(eff, combo)}} for e in dyn for combo in itertools.product(*vals)]

    def _fit(self):
        recs = self.recs
        umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
        spec = ModelSpec(recs[0].lattice, u_max=umax, effects=compose(self.effects), fixed=self.fixed)
        out = {"label": self.label, "names": [e.name for e in self.effects], "effects": self.effects}
        try:
            if self.start == "search":
                # the grid only ranks starting points: a history model scores them on a thinned recording
                srecs = [thinned(r) for r in recs] if spec.stateful else recs
                pts = search(srecs, spec, self._starts(spec), recs[0].sigma, forward=self.forward,
                             keep=1 if self.dynamic else 2)
                starts = [th for _, th in pts] or [{}]
            else:
                starts = [self.start] if isinstance(self.start, dict) else list(self.start)
            fits = []
            for st in starts:
                try:
                    fits.append(fit(recs, spec, start={k: v for k, v in st.items() if k not in self.fixed},
                                    max_nfev=self.max_nfev, forward=self.forward,
                                    exact_final_jacobian=not (self.dynamic and self.max_nfev <= SCREEN_NFEV)))
                except SOLVE_ERRORS:
                    continue
            _best(out, fits)
        except Exception as exc:  # a candidate that cannot be fitted is reported, not fatal
            out["error"] = f"{type(exc).__name__}: {exc}"
        return out

    def split(self) -> list:
        """One task per starting point when ``start`` is a list of several (see :func:`run_split`)."""
        if self.start == "search" or isinstance(self.start, dict) or len(self.start) < 2 or \
                any(is_rupture(e) for e in self.effects):
            return [self]
        return [Task(f"{self.label} (start {j + 1}/{len(self.start)})", self.effects, self.recs, [st],
                     fixed=self.fixed, max_nfev=self.max_nfev, extra=self.extra, forward=self.forward)
                for j, st in enumerate(self.start)]


def _best(out, fits):
    """``out`` (a task's result dict) given the fits of its starts, in start order: the best by χ²."""
    if not fits:
        raise RuntimeError("no start could be solved")
    fits = sorted(fits, key=lambda r: r.chi2)        # stable: equal χ² keep the order of the starts
    fits[0].log = []                                  # keep what goes back through the process pool small
    out["res"] = fits[0]
    out["alt_params"] = fits[1].params if len(fits) > 1 else None


def run_split(tasks, jobs, progress=None):
    """:func:`run_tasks` with each multi-start task's starts fitted as separate tasks (spread over the
    workers), then merged: the same result as the task itself (the best fit by χ², the second's
    parameters as ``alt_params``; a start that cannot be solved is left out, and an error other than
    that is the task's error, as when its starts run one after another)."""
    parts = [t.split() for t in tasks]
    flat = run_tasks([p for ps in parts for p in ps], jobs, progress)
    out, i = [], 0
    for t, ps in zip(tasks, parts):
        got, i = flat[i:i + len(ps)], i + len(ps)
        if len(ps) == 1:
            out.append(got[0])
            continue
        o = {"label": t.label, "names": [e.name for e in t.effects], "effects": t.effects}
        bad = [g["error"] for g in got if "res" not in g and g["error"] != "RuntimeError: no start could be solved"]
        if bad:
            o["error"] = bad[0]
        else:
            try:
                _best(o, [g["res"] for g in got if "res" in g])
            except RuntimeError as exc:
                o["error"] = f"{type(exc).__name__}: {exc}"
        out.append(o)
    return out


def _call(task):
    return task()


def _cost_rank(task):
    """Submission rank: fits with a history effect (a step-by-step solve of every sample) go first."""
    return 0 if any(getattr(e, "stateful", False) for e in task.effects) else 1


def run_tasks(tasks, jobs, progress=None):
    """Results of ``tasks`` in order, through ``jobs``: an :class:`~panto_mj.parallel.executor.Executor`
    (local processes or a dask cluster) or a number of local processes.

    The tasks are handed out longest first (history fits before the others, longest-processing-time
    order), so that no worker is left with one long fit while the others wait; each task's result is
    the same whatever its order, and the results come back in the order of ``tasks``."""
    ex = jobs if isinstance(jobs, Executor) else LocalExecutor(1 if len(tasks) <= 1 else int(jobs))
    order = sorted(range(len(tasks)), key=lambda i: _cost_rank(tasks[i]))     # stable
    done = (lambda j, r: progress(f"fitted {tasks[order[j]].label}")) if progress else None
    got = ex.map(_call, [tasks[i] for i in order], on_result=done)
    out = [None] * len(tasks)
    for j, i in enumerate(order):
        out[i] = got[j]
    return out
