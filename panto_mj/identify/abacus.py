"""The abacus of the seed paper (§3, Fig. 12): R(λ) families for swept stiffnesses.

One stiffness at a time is set to each of a list of values while the other
two stay at their base values; every set is solved along the bias-extension
path with :func:`panto_mj.solve.reference.solve_path`, and the reaction curves are
drawn on a logarithmic R axis, one panel per swept stiffness.  From such a
chart the paper reads how a (N/mm), b and s (N·mm) each shape R(λ).

Units: a in N/mm, b and s in N·mm, grip travel u in mm, reaction R in N
(positive in tension), λ = u / u_max dimensionless.

The solves are independent, so :func:`sweep` runs them through an executor
of :mod:`panto_mj.parallel` (``jobs`` local processes, ``jobs=1`` in-process,
or a dask cluster).  Each worker rebuilds the
lattice and model from plain numbers, so serial and parallel runs execute the
same arithmetic and give identical results.
"""
from __future__ import annotations

import csv
import math
import os
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from ..model.lattice import Lattice
from ..parallel.executor import LocalExecutor
from ..model.assembly import Stiffness, build_model
from ..solve.reference import solve_path

__all__ = ["PARAMS", "UNITS", "Curve", "Abacus", "AbacusError", "SweepError", "sweep",
           "sweep_values", "parse_values", "NAMES"]

PARAMS = ("a", "b", "s")
UNITS = {"a": "N/mm", "b": "N·mm", "s": "N·mm"}
NAMES = {"a": "axial", "b": "bending", "s": "shear"}


class AbacusError(ValueError):
    """A sweep that cannot be set up (unknown parameter, non-positive value, …)."""


class SweepError(RuntimeError):
    """Some solves of the sweep did not converge.

    ``failures`` lists the failing :class:`Curve` objects (their ``message``
    says why, their arrays hold the points that converged); ``abacus`` is the
    whole :class:`Abacus`, failed curves included.
    """

    def __init__(self, message, failures, abacus):
        super().__init__(message)
        self.failures = failures
        self.abacus = abacus


@dataclass
class Curve:
    """One R(λ) curve of the abacus.

    Attributes
    ----------
    param : str -- the swept stiffness, 'a', 'b' or 's'.
    value : float -- its value, N/mm for a, N·mm for b and s.
    stiffness : Stiffness -- the full set (a N/mm, b N·mm, s N·mm) solved.
    lam : (n,) -- load factor λ (–), from 0.
    u_mm : (n,) -- grip travel λ·u_max, mm.
    R : (n,) -- reaction on the right grip along x, N.
    ok : bool -- the path reached λ = 1.
    message : str -- the solver's message when not ok.
    seconds : float -- wall time of the solve, s.
    """

    param: str
    value: float
    stiffness: Stiffness
    lam: np.ndarray
    u_mm: np.ndarray
    R: np.ndarray
    ok: bool = True
    message: str = ""
    seconds: float = 0.0

    @property
    def label(self) -> str:
        """Legend text, e.g. ``'a = 10 N/mm'``."""
        return f"{self.param} = {self.value:g} {UNITS[self.param]}"


@dataclass
class Abacus:
    """All curves of a sweep, in the order (param, value) was asked for.

    Attributes
    ----------
    lattice : Lattice -- the specimen.
    base : Stiffness -- the fixed values of the parameters not being swept.
    curves : list of Curve.
    u_max : float -- grip travel at λ = 1, mm.
    points : int -- increments from λ = 0 to 1.
    method : str -- 'riks' or 'newton'.
    """

    lattice: Lattice
    base: Stiffness
    curves: list
    u_max: float = 12.0
    points: int = 20
    method: str = "riks"
    seconds: float = field(default=0.0)

    @property
    def params(self) -> list:
        """Swept parameters, in order."""
        return list(dict.fromkeys(c.param for c in self.curves))

    def by_param(self, param: str) -> list:
        """The curves sweeping ``param``, by increasing value."""
        return sorted((c for c in self.curves if c.param == param), key=lambda c: c.value)

    def curve(self, param: str, value: float) -> Curve:
        """The curve for ``param`` = ``value`` (N/mm or N·mm)."""
        for c in self.curves:
            if c.param == param and math.isclose(c.value, value, rel_tol=1e-12):
                return c
        raise KeyError(f"no curve {param} = {value:g} in the abacus")

    def write_csv(self, path) -> None:
        """Columns param, value, lam, u_mm, R_N: one row per point of every curve.

        ``value`` is in N/mm for param a, N·mm for b and s; u_mm in mm; R_N in N.
        """
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["param", "value", "lam", "u_mm", "R_N"])
            for c in self.curves:
                for lam, u, R in zip(c.lam, c.u_mm, c.R):
                    w.writerow([c.param, repr(float(c.value))] + [repr(float(v)) for v in (lam, u, R)])


# ------------------------------------------------------------------ setup
def parse_values(text) -> list:
    """``'1,3,10'`` (or a sequence of numbers) → sorted unique positive finite floats."""
    items = text.split(",") if isinstance(text, str) else list(text)
    out = []
    for item in items:
        if isinstance(item, str):
            item = item.strip()
            if not item:
                raise AbacusError(f"values = {text!r}: empty entry; give comma-separated numbers "
                                  f"like 1,3,10,30,100")
            try:
                v = float(item)
            except ValueError:
                raise AbacusError(f"values = {text!r}: cannot read {item!r} as a number") from None
        else:
            v = float(item)
        if not (math.isfinite(v) and v > 0):
            raise AbacusError(f"values = {text!r}: {v:g} is not a finite stiffness > 0 "
                              f"(a in N/mm, b and s in N·mm)")
        out.append(v)
    if not out:
        raise AbacusError("values = (): none given; give comma-separated numbers like 1,3,10,30,100")
    return sorted(set(out))


def _params(param) -> list:
    items = param.split(",") if isinstance(param, str) else list(param)
    items = [p.strip() for p in items]
    if items == ["all"]:
        return list(PARAMS)
    bad = [p for p in items if p not in PARAMS]
    if bad or not items:
        raise AbacusError(f"param = {param!r}: use a (axial, N/mm), b (bending, N·mm), "
                          f"s (shear, N·mm), a comma list of them, or all")
    return list(dict.fromkeys(items))


def sweep_values(param, values, base=Stiffness(), relative=False) -> list:
    """The (param, value, Stiffness) triples of a sweep.

    ``values`` are absolute stiffnesses in the parameter's unit (N/mm for a,
    N·mm for b and s), the same list for every swept parameter; with
    ``relative=True`` they are dimensionless multiples of each parameter's base
    value instead.  The parameters not swept keep their ``base`` values.
    """
    base = base if isinstance(base, Stiffness) else Stiffness(*base)
    vals = parse_values(values)
    out = []
    for p in _params(param):
        for v in vals:
            x = v * getattr(base, p) if relative else v
            out.append((p, x, Stiffness(**{**dict(zip(PARAMS, base.as_tuple())), p: x})))
    return out


# ------------------------------------------------------------------ solving
def _solve_task(args):
    """Executor task: :func:`_solve` of one argument tuple."""
    return _solve(*args)


def _solve(spec, abs_, u_max, points, method):
    """Worker: one path; plain arguments in, plain arrays out (picklable)."""
    t0 = time.perf_counter()
    model = build_model(Lattice(**spec), abs_, u_max=u_max)
    res = solve_path(model, points, method)
    return (res.lam, res.u_mm, res.R, bool(res.ok), res.message if not res.ok else "",
            time.perf_counter() - t0)


class _Progress:
    """Progress lines on stderr: one per finished curve (overwritten on a terminal)."""

    def __init__(self, total, stream=None):
        self.total, self.done, self.t0 = total, 0, time.perf_counter()
        self.stream = stream or sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()

    def __call__(self, curve):
        self.done += 1
        end = "\n" if (not self.tty or self.done == self.total) else ""
        tag = "" if curve.ok else "  NOT CONVERGED"
        cr = "\r" if self.tty else ""
        print(f"{cr}abacus: {self.done}/{self.total} curves, "
              f"{time.perf_counter() - self.t0:.1f} s  ({curve.label}{tag})",
              end=end, file=self.stream, flush=True)


def sweep(lattice: Lattice, param="all", values=(1, 3, 10, 30, 100), base=Stiffness(), *,
          relative=False, u_max=12.0, points=20, method="riks", jobs=None, progress=None,
          raise_on_failure=True, executor=None) -> Abacus:
    """Solve the R(λ) curve for every swept stiffness value.

    Parameters
    ----------
    lattice : Lattice -- the specimen.
    param : 'a', 'b', 's', 'all' or a comma list / sequence of them.
    values : str or sequence -- stiffness values (see :func:`sweep_values` for ``relative``).
    base : Stiffness or (a, b, s) -- values of the parameters not swept (N/mm, N·mm, N·mm).
    u_max : float -- grip travel at λ = 1, mm.
    points : int -- increments from λ = 0 to 1.
    method : 'riks' (arc length) or 'newton' (displacement control).
    jobs : int or None -- worker processes (None: ``os.cpu_count()``; 1: in-process).
    executor : :class:`panto_mj.parallel.Executor`, optional -- where the solves run (then
        ``jobs`` is ignored), e.g. ``get_executor("tcp://HOST:8786")``; same curves on every executor.
    progress : None, True or callable(Curve) -- True prints progress lines on stderr.
    raise_on_failure : bool -- raise :class:`SweepError` naming every value whose
        solve did not converge (otherwise the failed curves are returned with ``ok`` False).
    """
    if not (isinstance(points, (int, np.integer)) and points >= 1):
        raise AbacusError(f"points = {points!r}: need an integer ≥ 1 increment")
    if not (math.isfinite(u_max) and u_max > 0):
        raise AbacusError(f"u_max = {u_max!r}: need a grip travel > 0 mm")
    if method not in ("riks", "newton"):
        raise AbacusError(f"method = {method!r}: use 'riks' or 'newton'")
    base = base if isinstance(base, Stiffness) else Stiffness(*base)
    tasks = sweep_values(param, values, base, relative)
    if executor is None:
        if jobs is None:
            jobs = os.cpu_count() or 1
        if not (isinstance(jobs, (int, np.integer)) and jobs >= 1):
            raise AbacusError(f"jobs = {jobs!r}: need an integer ≥ 1 (1 runs in-process)")
        executor = LocalExecutor(min(int(jobs), max(len(tasks), 1)))
    if progress is True:
        progress = _Progress(len(tasks))
    spec = lattice.spec()
    args = [(spec, k.as_tuple(), float(u_max), int(points), method) for _, _, k in tasks]
    curves = [None] * len(tasks)
    t0 = time.perf_counter()

    def finish(i, out):
        p, v, k = tasks[i]
        lam, u, R, ok, msg, sec = out
        curves[i] = Curve(p, v, k, np.asarray(lam), np.asarray(u), np.asarray(R), ok, msg, sec)
        if progress:
            progress(curves[i])

    executor.map(_solve_task, args, on_result=finish)
    ab = Abacus(lattice, base, curves, float(u_max), int(points), method, time.perf_counter() - t0)
    failed = [c for c in curves if not c.ok]
    if failed and raise_on_failure:
        lines = "; ".join(f"{c.label} (a = {c.stiffness.a:g} N/mm, b = {c.stiffness.b:g} N·mm, "
                          f"s = {c.stiffness.s:g} N·mm): stopped at λ = "
                          f"{(c.lam[-1] if len(c.lam) else 0.0):.3g}: {c.message}" for c in failed)
        raise SweepError(f"{len(failed)} of {len(curves)} solves did not converge: {lines}",
                         failed, ab)
    return ab
