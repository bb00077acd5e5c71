"""The reference solution: the equilibrium path of a lattice model under λū.

:func:`solve_path` runs Newton (Eq. 7) or the Riks arc-length scheme
(Eqs. 8–15) from :mod:`panto_mj.solve.solvers` and returns one
:class:`PathResult` for the whole path — the ground truth the MuJoCo model
and the identification are checked against.
"""
from __future__ import annotations

import csv
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..model.assembly import Model
from .solvers import LinearSolver, NewtonOptions, Status, Trace, newton, newton_path, riks_path

__all__ = ["PathResult", "solve_path", "SolveError", "write_curve_csv"]


def write_curve_csv(path, curve) -> None:
    """Write a path's columns lam, u_mm, R_N (N), Ea_Nmm, Eb_Nmm, Es_Nmm (N·mm), one row per point.

    ``curve`` is anything with those arrays as ``lam``, ``u_mm``, ``R``, ``Ea``,
    ``Eb``, ``Es`` (the reference path, a MuJoCo run, a path through rupture).
    """
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["lam", "u_mm", "R_N", "Ea_Nmm", "Eb_Nmm", "Es_Nmm"])
        for row in zip(curve.lam, curve.u_mm, curve.R, curve.Ea, curve.Eb, curve.Es):
            w.writerow([f"{v:.10g}" for v in row])


class SolveError(RuntimeError):
    """A path that could not be completed; ``.result`` holds the points that converged."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


@dataclass
class PathResult:
    """An equilibrium path, one entry per output point.

    Attributes
    ----------
    lam : (n,) load factor λ (–).
    u_mm : (n,) grip travel λ·u_max, mm.
    R : (n,) machine reaction along the test's direction, N (bias extension: right grip along x, positive in tension).
    u_mm is the machine travel along that direction (compression: u < 0).
    Ea, Eb, Es : (n,) axial, bending and shear energy, N·mm (Eqs. 2, 1, 3).
    X : (n, points, 2) positions of every model point, mm (main nodes first).
    q : (n, dofs) free displacements, mm.
    iterations : (n,) Newton loops spent on each output point.
    residual : (n,) final max |s| at each point, N.
    status : Status of the whole solve; ``message`` says why it stopped.
    trace : the raw solver trace (for Riks, its own arc-length points).
    """

    lam: np.ndarray
    u_mm: np.ndarray
    R: np.ndarray
    Ea: np.ndarray
    Eb: np.ndarray
    Es: np.ndarray
    X: np.ndarray
    q: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    status: Status
    message: str
    method: str
    trace: Trace = field(repr=False, default=None)
    model: Model = field(repr=False, default=None)
    extra: dict = field(default_factory=dict)  # other energy channels, N·mm

    @property
    def ok(self) -> bool:
        return self.status is Status.CONVERGED

    @property
    def main_xy(self) -> np.ndarray:
        """(n, n_main, 2) positions of the main nodes, mm, in the shared numbering."""
        return self.model.main_positions(self.X)

    @property
    def E(self) -> np.ndarray:
        """Total strain energy, N·mm."""
        return self.Ea + self.Eb + self.Es + sum(self.extra.values(), np.zeros_like(self.Ea))

    def link_energy(self, k: int) -> np.ndarray:
        """Strain energy per link at output point k, N·mm."""
        return self.model.link_energy(self.q[k], self.lam[k])

    def write_csv(self, path) -> None:
        """Columns lam, u_mm, R_N, Ea_Nmm, Eb_Nmm, Es_Nmm; one row per point."""
        write_curve_csv(path, self)


def _collect(model, us, lams, its, res, status, message, method, trace):
    R, split = [], []
    for u, lam in zip(us, lams):
        ev = model.evaluate(u, lam, hessian=False)
        R.append(ev.R)
        split.append(ev.split)
    lams = np.asarray(lams, float)
    kinds = sorted({k for d in split for k in d} - {"a", "b", "s"})
    col = lambda k: np.array([d.get(k, 0.0) for d in split])
    return PathResult(
        lam=lams, u_mm=lams * model.u_max, R=np.array(R), Ea=col("a"), Eb=col("b"), Es=col("s"),
        X=np.array([model.positions(u, l) for u, l in zip(us, lams)]).reshape(len(lams), -1, 2),
        q=np.array(us).reshape(len(lams), model.n), iterations=np.asarray(its, int),
        residual=np.asarray(res, float), status=status, message=message, method=method,
        trace=trace, model=model, extra={k: col(k) for k in kinds})


def solve_path(model: Model, points: int = 20, method: str = "riks", lam_end: float = 1.0,
               lams=None, opts: NewtonOptions = NewtonOptions(), raise_on_failure: bool = False
               ) -> PathResult:
    """Equilibrium path of ``model`` for λ from 0 to ``lam_end``.

    Parameters
    ----------
    model : Model
        The lattice model (its ``u_max``, mm, is the travel at λ = 1).
    points : int
        Number of increments; output at λ = k·lam_end/points, k = 0…points.
    method : {'riks', 'newton'}
        'riks' traces the path by arc-length (Eqs. 8–15) and then places the
        output points on the λ grid by a Newton correction started from the
        arc-length interpolation; 'newton' is displacement control (Eq. 7).
    lams : array, optional
        Explicit output λ values (increasing from 0), instead of ``points``.
    raise_on_failure : bool
        Raise :class:`SolveError` (carrying the partial result) instead of
        returning a result with a failed status.
    """
    if method not in ("riks", "newton"):
        raise InputError(f"method = {method!r}: use 'riks' or 'newton'")
    if lams is None:
        if not (isinstance(points, (int, np.integer)) and points >= 1):
            raise InputError(f"points = {points!r}: need an integer ≥ 1")
        lams = np.linspace(0.0, lam_end, points + 1)
    lams = np.asarray(lams, float)
    ls = LinearSolver()
    if method == "newton":
        tr = newton_path(model, lams, opts=opts, linsolve=ls)
        out = _collect(model, tr.u, tr.lam, [s.iterations for s in tr.log],
                       [s.residual for s in tr.log], tr.status, tr.message, method, tr)
    else:
        span = float(lams[-1] - lams[0]) if len(lams) > 1 else lam_end
        dl = max(float(np.min(np.diff(lams))), span / 200) if len(lams) > 1 else lam_end
        tr = riks_path(model, dl, lam_end=float(lams[-1]), max_steps=50 * len(lams) + 100, opts=opts, linsolve=ls)
        us, its, res, done = [], [], [], []
        tl = np.array(tr.lam)
        for target in lams:
            if len(tl) == 0 or target > tl.max() + 1e-6 * max(1.0, abs(lam_end)):
                break
            i = int(np.clip(np.searchsorted(tl, target) - 1, 0, max(len(tl) - 2, 0)))
            if abs(tl[i] - target) < 1e-13 or len(tl) == 1:
                u0, n0 = tr.u[i], 0
            elif abs(tl[i + 1] - target) < 1e-13:
                u0, n0 = tr.u[i + 1], 0
            else:  # interpolate (or extrapolate over the corrector's drift at the end)
                w = (target - tl[i]) / (tl[i + 1] - tl[i])
                u0, n0 = (1 - w) * tr.u[i] + w * tr.u[i + 1], None
            r = newton(model, u0, target, opts, ls) if n0 is None else None
            if r is not None and r.status is not Status.CONVERGED:
                tr.status, tr.message = r.status, f"could not place the output point λ = {target:g} ({r.status.value})"
                break
            us.append(u0 if r is None else r.u)
            its.append(0 if r is None else r.iterations)
            res.append(float(np.max(np.abs(model.residual(us[-1], target)))) if r is None else r.residual)
            done.append(target)
        out = _collect(model, us, done, its, res, tr.status, tr.message, method, tr)
    if out.status is not Status.CONVERGED and raise_on_failure:
        raise SolveError(out.message, out)
    return out
