"""Model selection with a stated error rate: per-channel likelihood, interleaved K-fold CV, calibrated threshold.

* **Per-channel likelihood.**  Each channel c (force R_N, positions xy_mm)
  has its own noise level; with σ_c profiled out of the Gaussian likelihood,
  −2 log L = Σ_c n_c log(χ²_c / n_c) + const, so the evidence of a larger
  model M1 against a nested M0 is

      D = Σ_c n_c · log(χ²_c(M1) / χ²_c(M0)) + (k1 − k0) · log n        (BIC form)

  An effect that removes a force misfit counts by the force channel's own
  relative improvement, however many position samples fit to noise, and a
  σ that the data had to estimate enters only through ratios.
* **Interleaved K-fold cross-validation.**  Samples are cut into short
  blocks; fold f holds every K-th block (f, f + K, …), so no fold is the end
  of the test and no fold measures extrapolation.  The held-out residuals
  of each fold come from one Gauss–Newton step from the full fit with that
  fold removed (exact for a model linear in its parameters; no refit).  The
  CV score is a check against over-fitting (reported, never a veto).
* **Calibrated threshold.**  ``D < −D_CRIT`` is decisive.  ``D_CRIT`` was
  calibrated by a parametric bootstrap of base fits (reference-solver
  recordings of the base model with Gaussian noise at the fitted σ,
  ``benchmarks/discovery.py --calibrate``): the smallest D over every
  candidate of a diagnosis, on base-model data, is below −D_CRIT in at most
  5 % of replicates (false-discovery rate ≤ 5 %).  The benchmark re-measures
  the rate on the concealed ``none`` recordings, made by another code path.
"""
from __future__ import annotations

import numpy as np

__all__ = ["channel_chi2", "evidence", "interleaved_folds", "cv_channel_chi2", "cv_evidence",
           "threshold_from_null", "D_CRIT", "FDR_TARGET", "CHI2_ADEQUATE"]

FDR_TARGET = 0.05       # largest false-discovery rate on base-model data
D_CRIT = 20.0           # decisive evidence: D < −D_CRIT (calibrated, see the module docstring)
CHI2_ADEQUATE = 1.25    # a channel fits to noise when χ²/dof ≤ this (and its residuals are white)
K_FOLDS = 5


def channel_chi2(res) -> dict:
    """χ² and sample count per channel name of a FitResult: {'R_N': (χ², n), 'xy_mm': (χ², n)}."""
    out, i = {}, 0
    for c in res.channels:
        r = res.residuals[i:i + len(c.data)]
        i += len(c.data)
        chi, n = out.get(c.name, (0.0, 0))
        out[c.name] = (chi + float(r @ r), n + len(r))
    return out


def _profile_d(before: dict, after: dict) -> dict:
    """n_c log(χ²_c after / before) per channel (the −2 log likelihood ratio with σ_c profiled)."""
    out = {}
    for ch, (c0, n) in before.items():
        c1 = after.get(ch, (c0, n))[0]
        out[ch] = float(n * np.log(max(c1, 1e-300) / max(c0, 1e-300)))
    return out


def evidence(before, after) -> dict:
    """Evidence D of fit ``after`` against the nested fit ``before`` (FitResults; see the module docstring).

    Returns {'D': total, 'per_channel': {ch: n_c log ratio}, 'k_extra': k1 − k0, 'penalty': Δk log n}.
    """
    c0, c1 = channel_chi2(before), channel_chi2(after)
    per = _profile_d(c0, c1)
    n = sum(v[1] for v in c0.values())
    dk = len(after.names) - len(before.names)
    pen = dk * np.log(max(n, 2))
    return {"D": float(sum(per.values()) + pen), "per_channel": per, "k_extra": dk, "penalty": float(pen)}


def interleaved_folds(n_samples: int, k: int = K_FOLDS) -> np.ndarray:
    """Fold index (0 … k−1) of each time sample: blocks of ~n/(10k) samples, fold = block mod k."""
    block = max(1, int(round(n_samples / (10 * k))))
    return (np.arange(n_samples) // block) % k


def _sample_index(res):
    """Time-sample index and recording of every residual of a FitResult (channel order)."""
    idx, rec = [], []
    for c in res.channels:
        idx.append(np.asarray(c.where[0]))
        rec.append(np.full(len(c.data), c.rec))
    return np.concatenate(idx), np.concatenate(rec)


def cv_channel_chi2(res, k: int = K_FOLDS, ridge: float = 1e-3) -> dict:
    """Held-out χ² and count per channel from interleaved K-fold CV, linearised at the full fit.

    For fold f: Δx = −(J₋ᶠᵀJ₋ᶠ + λI)⁻¹ J₋ᶠᵀ r₋ᶠ (one damped Gauss–Newton step without the fold, on
    columns scaled to unit norm; λ = ``ridge`` keeps directions the data barely fix — a parameter at
    its bound — from swinging; λ → 0 is exact for a linear model), held-out residuals r_f + J_f Δx.
    Needs ``res.jacobian`` (whitened ∂r/∂x at the solution).
    """
    J, r = res.jacobian, res.residuals
    if J is None:
        raise ValueError("the fit carries no Jacobian; refit with panto_mj.identify.fit.fit")
    s_idx, rec = _sample_index(res)
    n_per = {}
    for i, rr in zip(s_idx, rec):
        n_per[rr] = max(n_per.get(rr, 0), int(i) + 1)
    fold = np.empty(len(r), int)
    for rr, n in n_per.items():
        m = rec == rr
        fold[m] = interleaved_folds(n, k)[s_idx[m]]
    names = np.concatenate([[c.name] * len(c.data) for c in res.channels])
    out = {}
    scale = np.maximum(np.sqrt(np.sum(J * J, 0)), 1e-300)
    Js = J / scale
    for f in range(k):
        ho = fold == f
        tr = ~ho
        if not ho.any() or tr.sum() <= J.shape[1]:
            continue
        A = Js[tr].T @ Js[tr] + ridge * np.eye(J.shape[1])
        dx = -np.linalg.solve(A, Js[tr].T @ r[tr])
        pred = r[ho] + Js[ho] @ dx
        for ch in np.unique(names[ho]):
            m = names[ho] == ch
            chi, n = out.get(ch, (0.0, 0))
            out[ch] = (chi + float(pred[m] @ pred[m]), n + int(m.sum()))
    return out


def cv_evidence(before, after, k: int = K_FOLDS) -> dict:
    """Held-out analogue of :func:`evidence` (no penalty): D_cv = Σ_c n_c log(CV χ²_c ratio).

    D_cv > 0 means the larger model predicts the held-out folds worse: over-fitting suspected.
    """
    per = _profile_d(cv_channel_chi2(before, k), cv_channel_chi2(after, k))
    return {"D_cv": float(sum(per.values())), "per_channel": per,
            "overfit_suspected": bool(sum(per.values()) > 0)}


def threshold_from_null(d_min_null, rate: float = FDR_TARGET) -> dict:
    """Threshold from a null sample of the smallest D per diagnosis (base-model data).

    Returns {'D_crit', 'n', 'rate'}: −D_crit is the ``rate`` quantile of the null sample
    (so at most ``rate`` of base-model replicates would have been given an effect), and the
    exact upper 95 % binomial bound on the false-discovery rate at D_CRIT.
    """
    from scipy.stats import beta
    d = np.sort(np.asarray(d_min_null, float))
    n = len(d)
    if n < 5:
        raise ValueError(f"{n} null replicates are too few to calibrate a threshold; use ≥ 20")
    q = float(np.quantile(d, rate))
    hits = int(np.sum(d < -D_CRIT))
    upper = float(beta.ppf(0.95, hits + 1, n - hits)) if hits < n else 1.0
    return {"D_crit": max(-q, 0.0), "n": n, "false_at_D_CRIT": hits, "rate_at_D_CRIT": hits / n,
            "rate_upper95_at_D_CRIT": upper}
