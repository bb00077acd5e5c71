"""Force drops in a recording: the signature of rupture (a sudden loss of load while the grip pulls on).

Rule.  With σ_R the force noise (N) of the recording, consecutive finite
force samples j < i (NaN samples skipped) form a **drop** when

* the grip did not go back: s·(u_i − u_j) ≥ 0 with s = sign(u_i) (s = +1 in
  tension; a hold counts, an unloading step does not), and
* the force fell against the loading direction by more than ``K_DROP``
  noise widths of a difference of two samples:  s·(R_i − R_j) < −K_DROP·√2·σ_R.

An elastic sheet in displacement control stiffens as it is pulled, so its
force never falls while |u| grows; smooth force decreases come from
unloading (excluded by the first condition) or from relaxation in holds,
which is gradual.  For Gaussian noise alone a pair is flagged with
probability Φ(−K_DROP) = 6·10⁻¹⁶ (K_DROP = 8), i.e. never on recordings of a
few hundred samples even when σ_R is under-estimated by a factor 2
(Φ(−4) = 3·10⁻⁵ per pair).  Calibration (``benchmarks/rupture_drops.py``):
on the 35 shipped concealed recordings without rupture (every effect of the
library, holds, cycles, compression, sparse digitised curves; σ_R given or
estimated), the most negative loading-or-holding pair statistic
s·ΔR/(√2·σ_R) is −3.5 (the onset of relaxation in the holds of the pivot
viscosity cases); none reaches −K_DROP: 0/35 recordings with a false drop
(exact upper 95 % bound 8 %).  The rule was set before the rupture
recordings were made; their drops are 27–80 noise widths on the specimen.  A drop smaller than K_DROP·√2·σ_R (plus the rise the slope would have
given) is not seen: such a break is reported as unexplained misfit, not as
rupture.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Drop", "detect_drops", "drop_statistics", "K_DROP"]

K_DROP = 8.0            # noise widths (of a two-sample difference) a drop must exceed


@dataclass(frozen=True)
class Drop:
    """One force drop between samples ``before`` and ``after`` (indices into the recording).

    ``u_before_mm``/``u_after_mm`` the grip travel (mm) of the two samples, ``R_before_N``/``R_after_N``
    the recorded forces (N), ``size_N`` = R_before − R_after in the loading direction (N, > 0),
    ``z`` = size/(√2 σ_R) (–).
    """

    before: int
    after: int
    u_before_mm: float
    u_after_mm: float
    R_before_N: float
    R_after_N: float
    size_N: float
    z: float


def _pairs(rec):
    """(j, i) for consecutive finite force samples."""
    idx = np.flatnonzero(np.isfinite(np.asarray(rec.R_N, float)))
    return idx[:-1], idx[1:]


def drop_statistics(rec, sigma_R: float) -> np.ndarray:
    """s·(R_i − R_j)/(√2 σ_R) of every loading or holding pair of consecutive finite samples (–)."""
    u, R = np.asarray(rec.u_mm, float), np.asarray(rec.R_N, float)
    j, i = _pairs(rec)
    s = np.sign(u[i])
    ok = (s != 0) & (s * (u[i] - u[j]) >= 0)
    return (s * (R[i] - R[j]) / (np.sqrt(2.0) * sigma_R))[ok]


def detect_drops(rec, sigma_R: float, k: float = K_DROP) -> list:
    """The force drops of ``rec`` (see the module docstring), in sample order.

    Parameters
    ----------
    rec : Recording
    sigma_R : float
        Force noise σ_R, N (> 0): given in the recording or estimated
        (:func:`panto_mj.discover.locate.estimate_sigma`).
    k : float
        Threshold in noise widths of a two-sample difference (–).
    """
    if not (np.isfinite(sigma_R) and sigma_R > 0):
        raise ValueError(f"sigma_R = {sigma_R!r}: the force noise must be a finite value > 0 N")
    u, R = np.asarray(rec.u_mm, float), np.asarray(rec.R_N, float)
    j, i = _pairs(rec)
    out = []
    for a, b in zip(j, i):
        s = np.sign(u[b])
        if s == 0 or s * (u[b] - u[a]) < 0:
            continue
        z = -s * (R[b] - R[a]) / (np.sqrt(2.0) * sigma_R)
        if z > k:
            out.append(Drop(int(a), int(b), float(u[a]), float(u[b]), float(R[a]), float(R[b]),
                            float(-s * (R[b] - R[a])), float(z)))
    return out
