"""The reference path through rupture: displacement control, events located by bisection in u.

:func:`solve_rupture_path` follows λ in displacement control (Newton,
Eq. 7, from the tangent predictor) on the model with rupture criteria bound
(:mod:`panto_mj.model.rupture`).  After every converged increment each
intact element's criterion ratio (value / threshold) is checked; when some
ratio reaches 1 inside an increment [λ_a, λ_b]:

1. **locate** — the bracket in u is shrunk to width ≤ ``tol_mm`` (secant
   estimates of the crossing, probed at ±tol/2, with bisection as the
   safeguard: :mod:`panto_mj.solve.rupture.locate`; each trial solved from
   the lower end), then one secant step on the margin ratio − 1 of the
   element that crossed, inside the last bracket.  The located u has error
   O(tol²) for a smooth criterion (bisection alone would give O(tol));
   ``tests/test_rupture_path.py`` fits the rate;
2. **break** — the element is broken (:func:`~panto_mj.model.rupture.break_elements`)
   and the state re-solved at the *same* u (the force drop) by energy
   descent (:func:`~panto_mj.solve.relax.descend`), which cannot stop at a
   singular tangent;
3. **cascade** — while some intact element's ratio is ≥ 1 in the new state,
   the one with the largest ratio breaks and the state is re-solved, all at
   the same u: one event, its elements in break order
   (:func:`~panto_mj.solve.rupture.cascade.cascade`, shared with the MuJoCo run);
4. go on to λ_b and beyond.

Loose fragments: after each break, the points of every piece with no
element path to a grip get regularising anchors (:mod:`panto_mj.model.rupture.anchor`,
stiffness 1e-9 of the largest axial stiffness), which keeps the tangent
regular and cannot change R; mechanisms that remain are handled by the
shifted tangent of :func:`~panto_mj.solve.relax.descend`.

The result is a :class:`RupturePath`: a PathResult whose rows are the
increments plus, for each event, the state before and after the drop at
the same u (the sawtooth), positions on the final (split) model's points,
and the list of :class:`~panto_mj.solve.rupture.events.RuptureEvent`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...model.rupture import (RuptureError, anchor_free_fragments, bound_criteria, break_elements, carries_load,
                             extend_positions)
from ..reference import PathResult
from ..relax import descend, equilibrium
from .cascade import cascade
from .events import RuptureEvent
from .locate import Probe, secant_point, shrink, worst
from ..solvers import LinearSolver, NewtonOptions, Status

__all__ = ["RuptureOptions", "RupturePath", "solve_rupture_path"]


@dataclass(frozen=True)
class RuptureOptions:
    """Settings of the event-driven path.

    Parameters
    ----------
    tol_mm : float
        Bisection stops when the bracket in u is ≤ tol_mm, mm (> 0).
    max_events : int
        Stop after this many events.
    max_cascade : int
        Most elements that may break in one event.
    stop_when_separated : bool
        End the path once the sheet carries no load (|R| ≤ 1e-9 N after an
        event and no element path from grip to grip).
    """

    tol_mm: float = 1e-3
    max_events: int = 10_000
    max_cascade: int = 10_000
    stop_when_separated: bool = True

    def __post_init__(self):
        if not (np.isfinite(self.tol_mm) and self.tol_mm > 0):
            raise RuptureError(f"tol_mm = {self.tol_mm!r}: the event location tolerance must be a finite "
                               f"length > 0 mm (e.g. 1e-3)")
        for name in ("max_events", "max_cascade"):
            v = getattr(self, name)
            if not (isinstance(v, (int, np.integer)) and v >= 1):
                raise RuptureError(f"{name} = {v!r}: must be an integer ≥ 1")


@dataclass
class RupturePath(PathResult):
    """A :class:`~panto_mj.solve.reference.PathResult` with ``events``, a tag per row
    ('step', 'before' or 'after' an event) and every row's link energies (N·mm) on the model
    as broken at that row (``model`` is the final one: its broken springs are zero at every row)."""

    events: list = field(default_factory=list)
    tags: list = field(default_factory=list)
    row_link_energy: np.ndarray | None = None

    def link_energy(self, k: int) -> np.ndarray:
        """Strain energy per link at row k, N·mm, with the springs intact at that row."""
        if self.row_link_energy is not None:
            return self.row_link_energy[k]
        return super().link_energy(k)


class _Run:
    """The state of one event-driven solve (model as broken so far, criteria, recorded rows)."""

    def __init__(self, model, opts, ropts, progress):
        self.intact = model
        self.crit = bound_criteria(model)
        if not self.crit:
            raise RuptureError("the model has no rupture criteria: bind PivotRupture/FiberRupture with "
                               "panto_mj.model.rupture.with_rupture(model, ...) first")
        self.opts, self.ropts, self.progress = opts, ropts, progress
        lat = model.lattice
        br = model.meta.get("broken", {"pivots": [], "links": []})      # a model broken beforehand
        self.broken = {"pivot": [int(np.searchsorted(lat.pivots, c)) for c in br["pivots"]],
                       "link": [int(l) for l in br["links"]]}
        self.M, _ = anchor_free_fragments(model, model.X0)
        self.rows = []          # (lam, model, q, iterations, residual, tag)
        self.ls = LinearSolver()  # large sparse systems: CG preconditioned by a lagged factorisation
        self.events = []

    # ------------------------------------------------------------ pieces
    def ratios(self, M, q, lam):
        X = M.positions(q, lam)
        out = []
        for c in self.crit:
            r = c.ratio(M, X)
            r[self.broken[c.target]] = -np.inf
            out.append(r)
        return out

    worst = staticmethod(worst)

    def solve_at(self, q, lam, lam_new):
        """Equilibrium at lam_new from the converged state (q, lam): tangent predictor, Newton, descent."""
        M = self.M
        up = q
        try:
            _, K, dsdl = M.linearize(q, lam)
            up = q - self.ls(K)(dsdl) * (lam_new - lam)
        except (RuntimeError, np.linalg.LinAlgError):
            pass
        r = equilibrium(M, up, lam_new, self.opts, self.ls)
        if r.status is not Status.CONVERGED and up is not q:
            r = equilibrium(M, q, lam_new, self.opts, self.ls)
        return r

    def record(self, lam, q, its, res, tag):
        self.rows.append((float(lam), self.M, np.array(q), int(its), float(res), tag))

    def energy(self, q, lam):
        ev = self.M.evaluate(q, lam, hessian=False)
        return ev, sum(v for k, v in ev.split.items() if k != "r")

    def apply_break(self, target, e, q, lam):
        """Break element e of ``target`` ('pivot' or 'link'); return q on the new model."""
        X = self.M.positions(q, lam)
        self.broken[target].append(e)
        lat = self.intact.lattice
        M = break_elements(self.intact, pivots=[int(lat.pivots[p]) for p in self.broken["pivot"]],
                           links=self.broken["link"])
        X = extend_positions(X, self.M, M)
        M, _ = anchor_free_fragments(M, X)
        self.M = M
        self.ls = LinearSolver()            # the tangent changed (and may have grown): a fresh preconditioner
        return M.displacements(X)

    # ------------------------------------------------------------ one event
    def probe(self, lo, lam):
        """Solve at λ from the probe lo (its state: q at lo.u/u_max)."""
        u_max = self.M.u_max
        r = self.solve_at(lo.state, lo.u / u_max, lam)
        if r.status is not Status.CONVERGED:
            raise _Stop(r.status, f"no equilibrium at λ = {lam:.8g} while locating an event")
        return Probe(lam * u_max, r.u, self.ratios(self.M, r.u, lam))

    def event(self, lo, hi):
        """Locate, break and cascade inside the bracket lo = (λ, q) (below) … hi (crossed)."""
        u_max = self.M.u_max
        plo = Probe(lo[0] * u_max, lo[1], self.ratios(self.M, lo[1], lo[0]))
        phi = Probe(hi[0] * u_max, hi[1], self.ratios(self.M, hi[1], hi[0]))
        plo, phi, _ = shrink(plo, phi, lambda p, _hi, u: self.probe(p, u / u_max), self.ropts.tol_mm)
        width = phi.u - plo.u
        _, ci, e = worst(phi.ratios)
        lam = secant_point(plo, phi) / u_max                   # secant inside the last bracket
        r = self.solve_at(plo.state, plo.u / u_max, lam)
        q = r.u if r.status is Status.CONVERGED else phi.state
        if r.status is not Status.CONVERGED:
            lam = phi.u / u_max
        ev0, E0 = self.energy(q, lam)
        self.record(lam, q, r.iterations, r.residual, "before")
        row_before = len(self.rows) - 1
        state = {"q": q}

        def break_and_settle(target, e, info):
            qn = self.apply_break(target, e, state["q"], lam)
            d = descend(self.M, qn, lam, self.opts)
            if d.status is not Status.CONVERGED:
                raise _Stop(d.status, f"no equilibrium after breaking {info['kind']} {info['nodes']} "
                                      f"at u = {lam * self.M.u_max:.6g} mm (|s| = {d.residual:.3g})")
            state["q"] = d.u

        elements = cascade(self.crit, self.intact.lattice, (ci, e), lambda: self.ratios(self.M, state["q"], lam),
                           lambda: self.M.positions(state["q"], lam), lambda: self.M, break_and_settle,
                           self.ropts.max_cascade)
        q = state["q"]
        ev1, E1 = self.energy(q, lam)
        self.record(lam, q, 0, float(np.max(np.abs(ev1.s))) if len(ev1.s) else 0.0, "after")
        self.events.append(RuptureEvent(len(self.events) + 1, float(lam), float(lam * self.M.u_max), ev0.R, ev1.R,
                                        elements, E0, E1, E0 - E1, width, row_before, len(self.rows) - 1))
        if self.progress:
            from .events import describe
            self.progress(describe(self.events[-1]))
        return lam, q

    def separated(self, q, lam):
        """No load path is left from grip to grip (and R is zero)."""
        return abs(self.M.evaluate(q, lam, hessian=False).R) <= 1e-9 and not carries_load(self.M)


class _Stop(Exception):
    def __init__(self, status, message):
        super().__init__(message)
        self.status, self.message = status, message


def solve_rupture_path(model, points: int = 20, lam_end: float = 1.0, lams=None,
                       options: RuptureOptions = RuptureOptions(), opts: NewtonOptions = NewtonOptions(),
                       progress=None) -> RupturePath:
    """Equilibrium path of ``model`` (rupture criteria bound) from λ = 0 to ``lam_end`` through every break.

    Parameters
    ----------
    model : Model
        With criteria bound by :func:`panto_mj.model.rupture.with_rupture`; ``u_max`` in mm.
    points : int
        Increments of the λ grid (λ = k·lam_end/points); each event adds two rows.
    lams : array, optional
        Explicit increasing λ grid instead of ``points``.
    options : RuptureOptions
        Location tolerance (mm) and limits.
    progress : callable, optional
        Called with one line per event.
    """
    if lams is None:
        if not (isinstance(points, (int, np.integer)) and points >= 1):
            raise RuptureError(f"points = {points!r}: need an integer ≥ 1")
        lams = np.linspace(0.0, lam_end, points + 1)
    lams = np.asarray(lams, float)
    if len(lams) < 2 or np.any(np.diff(lams) <= 0):
        raise RuptureError("the λ grid must be increasing with at least two values")
    if not model.u_max > 0:
        raise RuptureError(f"u_max = {model.u_max:g} mm: rupture paths pull the grip (u_max > 0); the criteria "
                           f"break links in tension and the events are located in increasing u")
    run = _Run(model, opts, options, progress)
    status, message = Status.CONVERGED, ""
    r = equilibrium(run.M, np.zeros(run.M.n), float(lams[0]), opts)
    q, lam = r.u, float(lams[0])
    run.record(lam, q, r.iterations, r.residual, "step")
    try:
        for target in lams[1:]:
            while lam < target - 1e-14:
                r = run.solve_at(q, lam, target)
                if r.status is not Status.CONVERGED:
                    raise _Stop(r.status, f"no equilibrium at λ = {target:.8g} from λ = {lam:.8g} "
                                          f"({r.status.value}, |s| = {r.residual:.3g})")
                if run.worst(run.ratios(run.M, r.u, target))[0] < 1.0:
                    q, lam = r.u, float(target)
                    run.record(lam, q, r.iterations, r.residual, "step")
                    continue
                if len(run.events) >= options.max_events:
                    raise _Stop(Status.CONVERGED, f"stopped after max_events = {options.max_events} events")
                lam, q = run.event((lam, q), (float(target), r.u))
                if options.stop_when_separated and run.separated(q, lam):
                    raise _Stop(Status.CONVERGED, f"the sheet is separated after event {len(run.events)} "
                                                  f"(u = {lam * run.M.u_max:.6g} mm): no load path remains")
    except _Stop as stop:
        status, message = stop.status, stop.message
    if not message:
        message = f"reached λ = {lams[-1]:g} with {len(run.events)} events"
    return _result(run, status, message)


def _result(run, status, message) -> RupturePath:
    final = run.M
    lams = np.array([r[0] for r in run.rows])
    Xs, split, R, EL = [], [], [], []
    for lam, M, q, *_ in run.rows:
        ev = M.evaluate(q, lam, hessian=False)
        EL.append(M.link_energy(q, lam))
        R.append(ev.R)
        split.append(ev.split)
        Xs.append(extend_positions(M.positions(q, lam), M, final))
    X = np.array(Xs)
    kinds = sorted({k for d in split for k in d} - {"a", "b", "s"})
    col = lambda k: np.array([d.get(k, 0.0) for d in split])
    return RupturePath(
        lam=lams, u_mm=lams * final.u_max, R=np.array(R), Ea=col("a"), Eb=col("b"), Es=col("s"), X=X,
        q=np.array([final.displacements(x) for x in X]), iterations=np.array([r[3] for r in run.rows], int),
        residual=np.array([r[4] for r in run.rows]), status=status, message=message, method="newton-rupture",
        trace=None, model=final, extra={k: col(k) for k in kinds}, events=run.events,
        tags=[r[5] for r in run.rows], row_link_energy=np.array(EL))
