"""Prescribed grip motion u(t) for dynamic runs: a table of (t_s, u_mm) and named protocols.

Between rows u(t) is the not-a-knot cubic spline of the table (scipy's
``CubicSpline``), so velocity and acceleration are smooth; results are reported
at the table's times.  Times in s, travel in mm.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline

from ..errors import InputError

__all__ = ["Motion", "ramp_and_hold", "harmonic", "sine_sweep"]


@dataclass(frozen=True, eq=False)
class Motion:
    """Grip travel u(t) through the rows of a table.

    Parameters
    ----------
    t_s : array of float
        Times, s, strictly increasing, at least 2 rows (4 for a not-a-knot cubic; with
        2 or 3 rows the spline degrades as scipy's does).
    u_mm : array of float
        Grip travel at those times, mm.
    """

    t_s: np.ndarray
    u_mm: np.ndarray
    spline: CubicSpline = field(init=False, repr=False)

    def __post_init__(self):
        t = np.asarray(self.t_s, dtype=float).ravel()
        u = np.asarray(self.u_mm, dtype=float).ravel()
        if t.shape != u.shape:
            raise InputError(f"motion table: t_s has {t.size} rows but u_mm has {u.size}")
        if t.size < 2:
            raise InputError(f"motion table has {t.size} row(s): give at least 2 rows of (t_s, u_mm)")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(u))):
            bad = int(np.flatnonzero(~(np.isfinite(t) & np.isfinite(u)))[0])
            raise InputError(f"motion table row {bad}: t_s and u_mm must be finite numbers")
        dt = np.diff(t)
        if np.any(dt <= 0):
            k = int(np.flatnonzero(dt <= 0)[0])
            raise InputError(f"motion table not increasing in time: row {k + 1} has t_s = {float(t[k + 1])!r} "
                             f"after {float(t[k])!r} (times must strictly increase)")
        object.__setattr__(self, "t_s", t)
        object.__setattr__(self, "u_mm", u)
        object.__setattr__(self, "spline", CubicSpline(t, u, bc_type="not-a-knot"))

    @property
    def duration(self) -> float:
        """t_end − t_start, s."""
        return float(self.t_s[-1] - self.t_s[0])

    def u(self, t):
        """Travel at time(s) t, mm."""
        return self.spline(t)

    def v(self, t):
        """Velocity at time(s) t, mm/s."""
        return self.spline(t, 1)

    def acc(self, t):
        """Acceleration at time(s) t, mm/s²."""
        return self.spline(t, 2)

    @classmethod
    def read_csv(cls, path) -> "Motion":
        """From a CSV with a header naming columns ``t_s`` and ``u_mm`` (other columns ignored)."""
        import csv
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
        if not rows:
            raise InputError(f"{path}: empty motion file; expected a header 't_s,u_mm' and rows")
        head = [h.strip() for h in rows[0]]
        for need in ("t_s", "u_mm"):
            if need not in head:
                raise InputError(f"{path}: motion file has no column {need!r} (header: {','.join(head)}); "
                                 "write a header 't_s,u_mm'")
        it, iu = head.index("t_s"), head.index("u_mm")
        try:
            t = [float(r[it]) for r in rows[1:] if r]
            u = [float(r[iu]) for r in rows[1:] if r]
        except (ValueError, IndexError) as exc:
            raise InputError(f"{path}: a motion row is not two numbers: {exc}") from None
        return cls(np.array(t), np.array(u))

    def write_csv(self, path) -> None:
        """As a CSV ``t_s,u_mm``."""
        with open(path, "w") as fh:
            fh.write("t_s,u_mm\n")
            for t, u in zip(self.t_s, self.u_mm):
                fh.write(f"{t:.10g},{u:.10g}\n")


def _times(duration, dt):
    if not (duration > 0 and dt > 0 and math.isfinite(duration) and math.isfinite(dt)):
        raise InputError(f"duration = {duration!r} s and dt = {dt!r} s must be finite and > 0")
    n = int(round(duration / dt))
    return np.linspace(0.0, n * dt, n + 1)


def ramp_and_hold(u_max, t_ramp, t_hold, dt) -> Motion:
    """Smooth ramp 0 → ``u_max`` mm over ``t_ramp`` s (u = u_max·(t/T − sin(2πt/T)/2π)), then hold
    for ``t_hold`` s; rows every ``dt`` s."""
    if not t_ramp > 0:
        raise InputError(f"t_ramp = {t_ramp!r} s must be > 0")
    t = _times(t_ramp + t_hold, dt)
    x = np.clip(t / t_ramp, 0.0, 1.0)
    return Motion(t, u_max * (x - np.sin(2 * np.pi * x) / (2 * np.pi)))


def harmonic(amplitude, frequency_Hz, duration, dt, offset=0.0) -> Motion:
    """u = offset + amplitude·sin(2πft), mm; rows every ``dt`` s."""
    t = _times(duration, dt)
    return Motion(t, offset + amplitude * np.sin(2 * np.pi * frequency_Hz * t))


def sine_sweep(amplitude, f0_Hz, f1_Hz, duration, dt) -> Motion:
    """Linear chirp from f0 to f1 Hz over ``duration`` s: u = A·sin(2π(f0 t + (f1 − f0) t²/(2T))), mm."""
    t = _times(duration, dt)
    return Motion(t, amplitude * np.sin(2 * np.pi * (f0_Hz * t + (f1_Hz - f0_Hz) * t ** 2 / (2 * duration))))
