"""Locating a break inside an increment: a bracket in u shrunk to the tolerance, then one secant step.

Shared by the reference path (:mod:`panto_mj.solve.rupture.path`) and the
MuJoCo run (:mod:`panto_mj.twin.rupture`).  The bracket [u_lo, u_hi] holds
the crossing: at u_lo every intact element's criterion ratio is < 1, at u_hi
some ratio is ≥ 1.  Each round estimates the crossing u_s by the secant of
the margin (ratio − 1) of the element that crossed at u_hi, and solves at
u_s − tol/2 and u_s + tol/2 (inside the bracket): when the secant is good,
two solves close the bracket to width tol.  A round that does not at least
halve the bracket is followed by a bisection step, so the bracket always
shrinks at least as fast as bisection's every other solve.  The caller then
takes one more secant step inside the final bracket, whose error is
O(width²) ≤ O(tol²) for a smooth criterion.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Probe", "worst", "shrink", "secant_point"]


@dataclass
class Probe:
    """A solved state at grip travel u (mm) with its criterion ratios (one array per criterion)."""

    u: float
    state: object
    ratios: list

    @property
    def crossed(self) -> bool:
        return worst(self.ratios)[0] >= 1.0


def worst(rs):
    """(largest ratio, criterion index, element) over every criterion's ratios."""
    best = (-np.inf, -1, -1)
    for ci, r in enumerate(rs):
        if len(r):
            e = int(np.argmax(r))
            if r[e] > best[0]:
                best = (float(r[e]), ci, e)
    return best


def secant_point(lo: Probe, hi: Probe) -> float:
    """Where the margin of hi's most exceeded element crosses zero, by linear interpolation in u."""
    _, ci, e = worst(hi.ratios)
    g_lo, g_hi = lo.ratios[ci][e] - 1.0, hi.ratios[ci][e] - 1.0
    w = float(np.clip(-g_lo / (g_hi - g_lo), 0.0, 1.0)) if g_hi > g_lo else 0.5
    return lo.u + w * (hi.u - lo.u)


def shrink(lo: Probe, hi: Probe, solve, tol: float):
    """Shrink the bracket (lo, hi) to width ≤ tol (mm); ``solve(lo, hi, u) -> Probe`` solves at u
    from lo (hi may serve a predictor).

    Returns the final (lo, hi) and the number of solves.
    """
    n = 0
    while hi.u - lo.u > tol:
        width = hi.u - lo.u
        us = secant_point(lo, hi)
        a, b = max(us - tol / 2, lo.u), min(us + tol / 2, hi.u)
        for x in (a, b):
            if not lo.u < x < hi.u:
                continue
            p = solve(lo, hi, x)
            n += 1
            if p.crossed:
                hi = p
                break
            lo = p
        if hi.u - lo.u > 0.5 * width and hi.u - lo.u > tol:
            p = solve(lo, hi, 0.5 * (lo.u + hi.u))
            n += 1
            lo, hi = (lo, p) if p.crossed else (p, hi)
    return lo, hi, n
