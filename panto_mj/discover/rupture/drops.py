"""Force drops in a recording: the signature of rupture (a sudden loss of load while the grip pulls on).

Rule.  With σ_R the force noise (N) of the recording, consecutive finite
force samples j < i (NaN samples skipped) form a **drop** when

* the grip did not go back: s·(u_i − u_j) ≥ 0 with s = sign(u_i) (s = +1 in
  tension; a hold counts, an unloading step does not), and
* the force fell against the loading direction, below the rise the recent
  trend predicts, by more than ``K_DROP`` noise widths of a difference of
  two samples:  z = −[s·(R_i − R_j) − rise]/(√2·σ_R) > K_DROP, with rise =
  max(0, median dR/du of the up to ``TREND`` = 8 previous strictly loading
  pairs)·s·(u_i − u_j) (0 in a hold; the trend restarts after a reversal).

An elastic sheet in displacement control stiffens as it is pulled, so its
force never falls while |u| grows; smooth force decreases come from
unloading (excluded by the first condition) or from relaxation in holds,
which is gradual.  For Gaussian noise alone a pair is flagged with
probability Φ(−K_DROP) = 1·10⁻⁹ (K_DROP = 6).  Calibration
(``benchmarks/rupture_drops.py``): on the 36 shipped concealed recordings
without rupture (every effect of the library, holds, cycles, compression,
sparse digitised curves, one with coarse unloading steps; σ_R given or
estimated) the largest z is 4.3 (a defect with friction at a reversal; the
viscous holds reach 3.5): 0/36 recordings with a false drop (exact upper 95 %
bound 8 %).  The trend term and K_DROP = 6 (first 8, without the trend)
were set after looking at the 20×3 rupture recording rec_40, whose pivot
breaks drop 4–7 noise widths: that choice is not independent of it, only
the no-rupture rate is.  A drop below K_DROP widths is not seen: such a break
is left to the other candidates (a misfit, not a rupture).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Drop", "detect_drops", "drop_statistics", "K_DROP"]

K_DROP = 6.0            # noise widths (of a two-sample difference) a drop must exceed
TREND = 8               # previous loading pairs whose median slope gives the expected rise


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


def _statistics(rec, sigma_R):
    """(j, i, z) of every loading or holding pair: z = −[s·(R_i − R_j) − rise]/(√2 σ_R), where rise ≥ 0 is
    the median slope dR/du of the up to ``TREND`` previous strictly loading pairs times u_i − u_j."""
    u, R = np.asarray(rec.u_mm, float), np.asarray(rec.R_N, float)
    j, i = _pairs(rec)
    out, slopes = [], []
    for a, b in zip(j, i):
        s = np.sign(u[b])
        du = s * (u[b] - u[a])
        if s == 0 or du < 0:
            slopes.clear()                                   # a reversal: the trend starts again
            continue
        rise = max(float(np.median(slopes)), 0.0) * du if slopes and du > 0 else 0.0
        z = -(s * (R[b] - R[a]) - rise) / (np.sqrt(2.0) * sigma_R)
        out.append((int(a), int(b), float(z)))
        if du > 0:
            slopes.append(s * (R[b] - R[a]) / du)
            del slopes[:-TREND]
    return out


def drop_statistics(rec, sigma_R: float) -> np.ndarray:
    """−z of every loading or holding pair of consecutive finite samples (–; a drop has −z < −K_DROP)."""
    return -np.array([z for _, _, z in _statistics(rec, sigma_R)])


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
    out = []
    for a, b, z in _statistics(rec, sigma_R):
        if z > k:
            s = np.sign(u[b])
            out.append(Drop(a, b, float(u[a]), float(u[b]), float(R[a]), float(R[b]),
                            float(-s * (R[b] - R[a])), z))
    return out
