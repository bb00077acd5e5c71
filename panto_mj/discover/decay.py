"""Which law damps a ringing: dry friction (linear envelope) or viscous damping (exponential envelope).

The classic test (den Hartog): a single mode of a system with Coulomb friction
of constant torque τ_f loses the same amplitude every half cycle,
ΔA = 2 τ_f / k per half cycle, so its envelope falls *linearly* in time and
the ringing stops in a finite time; with viscous damping (α, β, a pivot
dashpot) it loses the same *fraction*, an *exponential* envelope that never
reaches zero.

:func:`decay_law` takes a ringdown (a reaction R(t) after a ramp-and-hold,
or a free vibration) and fits the sequence of half-cycle heights
h_k = |R_{k+1} − R_k| between consecutive extrema (each located to sub-sample
precision by a parabola through the three samples around it) with both laws,

* linear      h(t) = h₀ − r t              (dry friction),
* exponential h(t) = h₀ e^{−λ t}           (viscous),

each by weighted least squares with σ_h = √2·σ (the noise of a difference
of two extrema).  Heights between consecutive extrema do not depend on the
unknown level the ringing settles to (under friction that level is any
point of the stick band).  Both laws have two parameters, so the evidence is
the log-likelihood ratio Δ = ½(χ²_exp − χ²_lin) (positive: friction); a law is
named when |Δ| ≥ ``decisive`` (default 3, a likelihood ratio of 20), else
``undecided``.  The mixed law dA/dt = −λA − r (both mechanisms) is fitted too
and reported, as is the χ²/dof of each fit: when neither law fits to noise the
ringing is not one mode damped by one mechanism (several modes beating, a
stick band larger than the amplitude) and the verdict says so.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from ..errors import InputError

__all__ = ["DecayLaw", "decay_law", "extrema"]


@dataclass
class DecayLaw:
    """Outcome of :func:`decay_law`.

    ``law``: 'friction' (linear envelope), 'viscous' (exponential) or 'undecided';
    ``evidence`` Δ = ½(χ²_exp − χ²_lin) (positive favours friction); ``linear`` {h0 (N), rate (N/s),
    chi2_dof}, ``exponential`` {h0 (N), lambda (1/s), chi2_dof}, ``mixed`` {h0, lambda, rate, chi2_dof};
    ``t_s``, ``heights_N`` the half-cycle heights used; ``adequate`` whether the chosen law fits to noise
    (χ²/dof ≤ 2); ``note`` a sentence for a report.
    """

    law: str
    evidence: float
    linear: dict
    exponential: dict
    mixed: dict
    t_s: np.ndarray = field(repr=False)
    heights_N: np.ndarray = field(repr=False)
    sigma_N: float = 0.0
    adequate: bool = False
    note: str = ""

    def to_json(self) -> dict:
        return {"law": self.law, "evidence": self.evidence, "linear": self.linear,
                "exponential": self.exponential, "mixed": self.mixed, "sigma_N": self.sigma_N,
                "n_half_cycles": int(len(self.heights_N)), "adequate": self.adequate, "note": self.note}


def extrema(t, y, min_height=0.0):
    """Times and values of the local extrema of ``y(t)`` (parabola through each extremum's 3 samples),
    alternating maxima and minima; an extremum closer than ``min_height`` to its predecessor is noise
    and is merged away."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    d = np.diff(y)
    k = np.flatnonzero(np.sign(d[1:]) * np.sign(d[:-1]) < 0) + 1
    out_t, out_y = [], []
    for i in k:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        den = y0 - 2 * y1 + y2
        s = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        s = float(np.clip(s, -1.0, 1.0))
        h = 0.5 * (t[i + 1] - t[i - 1])
        out_t.append(t[i] + s * h)
        out_y.append(y1 - 0.25 * (y0 - y2) * s)
    tt, yy = [], []
    for a, b in zip(out_t, out_y):
        if yy and (abs(b - yy[-1]) < min_height or (len(yy) > 1 and np.sign(b - yy[-1]) == np.sign(yy[-1] - yy[-2]))):
            # noise wiggle or two extrema of one kind in a row: keep the more extreme of the pair
            if len(yy) > 1 and np.sign(b - yy[-1]) == np.sign(yy[-1] - yy[-2]):
                tt[-1], yy[-1] = a, b
            continue
        tt.append(a)
        yy.append(b)
    return np.array(tt), np.array(yy)


def _fit(fun, x0, lo, hi):
    r = least_squares(fun, x0, bounds=(lo, hi), method="trf", x_scale="jac")
    return r.x, float(2 * r.cost)


def decay_law(t_s, R_N, *, t_start: float | None = None, sigma: float | None = None, decisive: float = 3.0,
              min_half_cycles: int = 4) -> DecayLaw:
    """Fit the envelope of a ringdown with the friction (linear) and viscous (exponential) laws.

    Parameters
    ----------
    t_s, R_N : arrays
        Times (s) and the ringing signal (N; e.g. the reaction during a hold).
    t_start : float, optional
        Ignore samples before this time, s (e.g. the start of the hold).
    sigma : float, optional
        Noise σ of ``R_N``, N (default: estimated from second differences of the samples).
    decisive : float
        |Δ| from which a law is named.
    min_half_cycles : int
        Fewest half-cycle heights to judge from.

    Returns
    -------
    DecayLaw
    """
    t, R = np.asarray(t_s, float), np.asarray(R_N, float)
    if t.shape != R.shape or t.ndim != 1:
        raise InputError(f"t_s and R_N must be 1-D arrays of one length; got {t.shape} and {R.shape}")
    keep = np.isfinite(R) & np.isfinite(t)
    if t_start is not None:
        keep &= t >= t_start
    t, R = t[keep], R[keep]
    if len(t) < 3 * (min_half_cycles + 1) or np.any(np.diff(t) <= 0):
        raise InputError(f"a ringdown needs ≥ {3 * (min_half_cycles + 1)} finite samples at increasing times "
                         f"(got {len(t)}): record a longer hold or sample faster")
    if sigma is None:
        d2 = R[2:] - 2 * R[1:-1] + R[:-2]
        sigma = float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / np.sqrt(6.0))
    sigma = max(float(sigma), 1e-15)
    te, ye = extrema(t, R, min_height=3.0 * sigma)
    h = np.abs(np.diff(ye))
    th = 0.5 * (te[1:] + te[:-1])
    big = h > 3.0 * sigma                          # heights lost in the noise end the ringing
    if not big.all():
        stop = int(np.argmin(big))
        h, th = h[:stop], th[:stop]
    if len(h) < min_half_cycles:
        raise InputError(f"only {len(h)} half cycles stand above 3σ = {3 * sigma:.3g} N (need {min_half_cycles}):"
                         " no ringdown to judge; excite the sheet harder or record less noise")
    sh = np.sqrt(2.0) * sigma
    tr = th - th[0]
    h0 = float(h[0])
    span = max(float(tr[-1]), 1e-12)
    xl, cl = _fit(lambda p: (p[0] - p[1] * tr - h) / sh, [h0, max(h0 - h[-1], 0) / span], [0, -np.inf], [np.inf, np.inf])
    lam0 = max(np.log(max(h0, 1e-30) / max(h[-1], 1e-30)) / span, 1e-6)
    xe, ce = _fit(lambda p: (p[0] * np.exp(-p[1] * tr) - h) / sh, [h0, lam0], [0, -np.inf], [np.inf, np.inf])

    def mixed(p):
        a0, lam, r = p
        lamr = lam * tr
        grow = np.where(np.abs(lamr) > 1e-8, np.expm1(-lamr) / np.where(lam != 0, lam, 1.0), -tr)
        return (a0 * np.exp(-lamr) + r * grow - h) / sh
    xm, cm = _fit(mixed, [h0, lam0 * 0.5, max(xl[1], 0.0) * 0.5], [0, 0, 0], [np.inf, np.inf, np.inf])
    n = len(h)
    ev = 0.5 * (ce - cl)
    law = "friction" if ev >= decisive else "viscous" if ev <= -decisive else "undecided"
    best = min(cl, ce) / max(n - 2, 1)
    adequate = best <= 2.0
    lin = {"h0_N": float(xl[0]), "rate_N_per_s": float(xl[1]), "chi2_dof": cl / max(n - 2, 1)}
    exp = {"h0_N": float(xe[0]), "lambda_per_s": float(xe[1]), "chi2_dof": ce / max(n - 2, 1)}
    mix = {"h0_N": float(xm[0]), "lambda_per_s": float(xm[1]), "rate_N_per_s": float(xm[2]),
           "chi2_dof": cm / max(n - 3, 1)}
    if law == "undecided":
        note = f"{n} half cycles: the linear and exponential envelopes fit alike (Δ = {ev:.2g})"
    else:
        note = (f"{n} half cycles: the envelope is {'linear (dry friction)' if law == 'friction' else 'exponential (viscous)'}"
                f", Δ = {ev:.3g} (χ²/dof linear {lin['chi2_dof']:.3g}, exponential {exp['chi2_dof']:.3g})")
    if not adequate:
        note += "; neither law fits to noise: not a single mode damped by one mechanism (modes beating, or both " \
                "mechanisms: see the mixed fit)"
    return DecayLaw(law, float(ev), lin, exp, mix, th, h, sigma, adequate, note)
