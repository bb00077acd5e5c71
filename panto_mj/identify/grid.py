"""Parameter grids: the reference path at every combination of a, b, s, effect parameters, lattice sizes and tests.

:func:`run_grid` expands a grid (every combination, in a fixed order: sizes
outermost, then the tests (:mod:`panto_mj.model.loading`), then a, b, s, then
the effect parameters in the order given),
solves each point with :func:`panto_mj.solve.reference.solve_path` through
an executor of :mod:`panto_mj.parallel` and returns a :class:`GridResult`:
one row per point (R at λ = 0.5 and 1, the energies of Eqs. 1–3 at λ = 1,
Newton loops, status) and the curves.  Every task rebuilds its lattice and
model from plain numbers, so the table is the same on every executor.

Units: a in N/mm, b and s in N·mm, effect parameters in their own units
(:mod:`panto_mj.model.effects`), lengths mm, forces N, energies N·mm.
"""
from __future__ import annotations

import csv
import enum
import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..model.effects import EFFECTS
from ..model.lattice import Lattice
from ..model.loading import BIAS, LoadCase, LoadCaseError
from ..model.params import ModelSpec
from ..parallel.executor import LocalExecutor
from ..solve.reference import solve_path

__all__ = ["GridError", "GridPoint", "GridResult", "PointStatus", "expand", "run_grid", "solve_point"]

BASE_KEYS = ("a", "b", "s")


class GridError(InputError):
    """A grid that cannot be run (unknown effect or parameter, empty values, a stateful effect)."""


class PointStatus(enum.Enum):
    CONVERGED = "converged"
    NOT_CONVERGED = "not_converged"
    FAILED = "failed"


@dataclass(frozen=True)
class GridPoint:
    """One combination: lattice (nx, ny, pitch mm, subdivisions), parameter values, effect names, test.

    ``u_max`` is the travel at λ = 1 (mm); a compression test runs it as −|u_max|.
    """

    index: int
    lattice: tuple
    theta: tuple                  # ((name, value), …): a N/mm, b N·mm, s N·mm, effect parameters
    effects: tuple = ()
    u_max: float = 12.0           # grip travel at λ = 1, mm
    points: int = 10              # increments from λ = 0 to 1
    method: str = "newton"
    test: LoadCase = BIAS         # the test (boundary conditions) of this point


@dataclass
class GridResult:
    """Rows (dicts, grid order) and curves (λ, u mm, R N) of a grid run."""

    names: list
    rows: list
    curves: list = field(repr=False, default_factory=list)
    seconds: float = 0.0

    @property
    def columns(self) -> list:
        return ["index", "nx", "ny", "test", *self.names, "status", "loops", "R_half_N", "R_end_N",
                "Ea_end_Nmm", "Eb_end_Nmm", "Es_end_Nmm", "message"]

    def write_csv(self, path) -> None:
        """The table, one row per grid point, numbers at full precision."""
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(self.columns)
            for r in self.rows:
                w.writerow([_cell(r[c]) for c in self.columns])

    def write_curves(self, path) -> None:
        """Long table index, lam, u_mm, R_N of every curve."""
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["index", "lam", "u_mm", "R_N"])
            for r, (lam, u, R) in zip(self.rows, self.curves):
                for x in zip(lam, u, R):
                    w.writerow([r["index"], *(repr(float(v)) for v in x)])

    def write_parquet(self, path) -> bool:
        """The table as Parquet when pyarrow is installed; returns False (nothing written) otherwise."""
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            return False
        pq.write_table(pa.table({c: [r[c] for r in self.rows] for c in self.columns}), str(path))
        return True


def _cell(v):
    if isinstance(v, float):
        return repr(v)
    return v


def expand(sizes, values: dict, effects=(), *, pitch_mm=13.0, subdivisions=4, u_max=12.0, points=10,
           method="newton", tests=(BIAS,)) -> list:
    """Every combination of ``sizes`` [(nx, ny), …], ``tests`` and ``values`` {name: [v, …]} as GridPoints.

    ``values`` must hold a, b and s (N/mm, N·mm, N·mm) and every parameter of
    the named ``effects`` (elastic effects of :data:`panto_mj.model.effects.EFFECTS`);
    ``tests``: :class:`~panto_mj.model.loading.LoadCase` objects or test kinds
    ('bias_extension', 'shear', 'point_load', 'compression').
    """
    effects = tuple(effects)
    try:
        tests = tuple(t if isinstance(t, LoadCase) else LoadCase(str(t)) for t in tests)
    except LoadCaseError as exc:
        raise GridError(str(exc)) from None
    if not tests:
        raise GridError("no test; give e.g. bias_extension,shear")
    if len({t.label() for t in tests}) < len(tests):
        raise GridError(f"tests {[t.label() for t in tests]}: each test may appear once")
    for e in effects:
        if e not in EFFECTS:
            raise GridError(f"effect {e!r}: use one of {', '.join(sorted(EFFECTS))}")
        try:
            EFFECTS[e]()
        except TypeError as exc:
            raise GridError(f"effect {e!r} needs a location ({exc}); the sweep takes effects acting on the "
                            f"whole lattice") from None
        if EFFECTS[e].stateful:
            raise GridError(f"effect {e!r} depends on the loading history; the sweep solves the elastic "
                            f"path only (elastic effects: "
                            f"{', '.join(sorted(k for k, v in EFFECTS.items() if not v.stateful))})")
    need = list(BASE_KEYS) + [p.name for e in effects for p in EFFECTS[e].params]
    extra = sorted(set(values) - set(need))
    if extra:
        raise GridError(f"parameter(s) {', '.join(extra)} belong to no chosen effect; the grid takes "
                        f"{', '.join(need)}")
    missing = [k for k in need if k not in values]
    if missing:
        raise GridError(f"no values for {', '.join(missing)}")
    for k in need:
        vs = list(values[k])
        if not vs or not all(isinstance(v, (int, float)) and math.isfinite(v) and v > 0 for v in vs):
            raise GridError(f"{k} = {vs!r}: need one or more finite values > 0")
    if not sizes:
        raise GridError("no lattice size; give e.g. 6x1,20x3")
    if method not in ("riks", "newton"):
        raise GridError(f"method = {method!r}: use 'riks' or 'newton'")
    if not (isinstance(points, int) and points >= 1):
        raise GridError(f"points = {points!r}: need an integer ≥ 1")
    out = []
    for (nx, ny), test, combo in itertools.product(sizes, tests,
                                                   itertools.product(*(list(values[k]) for k in need))):
        lat = Lattice(int(nx), int(ny), float(pitch_mm), int(subdivisions))   # refuses impossible sizes now
        if test.kind == "point_load":
            try:
                test.loaded_node(lat)
            except (LoadCaseError, ValueError) as exc:
                raise GridError(f"{nx}x{ny}: {exc}") from None
        out.append(GridPoint(len(out), (int(nx), int(ny), float(pitch_mm), int(subdivisions)),
                             tuple(zip(need, map(float, combo))), effects, float(u_max), int(points), method,
                             test))
    return out


def solve_point(pt: GridPoint) -> dict:
    """Executor task: the reference path at one grid point; plain values out (picklable)."""
    nx, ny, pitch, sub = pt.lattice
    theta = dict(pt.theta)
    row = {"index": pt.index, "nx": nx, "ny": ny, "test": pt.test.label(), **theta}
    u_max = -abs(pt.u_max) if pt.test.kind == "compression" else pt.u_max
    try:
        spec = ModelSpec(Lattice(nx, ny, pitch, sub), u_max=u_max, effects=[EFFECTS[e]() for e in pt.effects],
                         test=pt.test)
        res = solve_path(spec.build(theta), pt.points, pt.method)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        row.update(status=PointStatus.FAILED.value, loops=0, R_half_N=math.nan, R_end_N=math.nan,
                   Ea_end_Nmm=math.nan, Eb_end_Nmm=math.nan, Es_end_Nmm=math.nan,
                   message=f"{type(exc).__name__}: {exc}")
        return {"row": row, "curve": ([], [], [])}
    ok = bool(res.ok) and len(res.lam) and abs(res.lam[-1] - 1.0) < 1e-9
    end = lambda a: float(a[-1]) if ok else math.nan
    row.update(status=(PointStatus.CONVERGED if ok else PointStatus.NOT_CONVERGED).value,
               loops=int(np.sum(res.iterations)),
               R_half_N=float(np.interp(0.5, res.lam, res.R)) if ok else math.nan,
               R_end_N=end(res.R), Ea_end_Nmm=end(res.Ea), Eb_end_Nmm=end(res.Eb), Es_end_Nmm=end(res.Es),
               message="" if ok else res.message)
    return {"row": row, "curve": (res.lam.tolist(), res.u_mm.tolist(), res.R.tolist())}


def run_grid(points: list, executor=None, progress=None) -> GridResult:
    """Solve every :class:`GridPoint` (default: in this process); rows in grid order."""
    import time
    t0 = time.perf_counter()
    executor = executor or LocalExecutor(1)
    out = executor.map(solve_point, points, progress=progress)
    names = [k for k, _ in points[0].theta] if points else list(BASE_KEYS)
    return GridResult(names, [o["row"] for o in out], [tuple(np.asarray(c) for c in o["curve"]) for o in out],
                      time.perf_counter() - t0)
