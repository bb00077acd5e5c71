"""Plots of profile likelihoods (:mod:`panto_mj.identify.profile`) and of a plan's predicted information."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

__all__ = ["profile_figure", "write_profiles", "information_figure"]


def profile_figure(prof, thresholds, statistic="chi2"):
    """One parameter's profile: the statistic against the value, the 68 % / 95 % thresholds and intervals."""
    fig, ax = plt.subplots(figsize=(5.6, 3.8))
    v, d = np.asarray(prof.values), np.asarray(prof.delta)
    ax.plot(v, d, "o-", ms=3.5, color="k", lw=1.2, label="profile")
    ax.axvline(prof.estimate, color="tab:gray", lw=0.8, ls=":")
    colors = {"68": "tab:blue", "95": "tab:red"}
    for lv, thr in thresholds.items():
        ax.axhline(thr, color=colors.get(lv, "k"), lw=1, ls="--", label=f"{lv} % threshold ({thr:.3g})")
        lo, hi = prof.interval[lv]
        a = lo if lo is not None else (v.min() if len(v) else prof.bounds[0])
        b = hi if hi is not None else (v.max() if len(v) else prof.bounds[1])
        ax.axvspan(a, b, color=colors.get(lv, "k"), alpha=0.08 if lv == "95" else 0.12)
        for side, val in (("lower", lo), ("upper", hi)):
            if val is None:
                x = a if side == "lower" else b
                ax.annotate("open", (x, thr), textcoords="offset points", xytext=(4 if side == "lower" else -28, 4),
                            color=colors.get(lv, "k"), fontsize=8)
    if prof.log:
        ax.set_xscale("log")
    ylab = "Δχ²" if statistic == "chi2" else "Δχ² / (χ²_min/(n−p))"
    ax.set_ylabel(ylab)
    ax.set_xlabel(f"{prof.name} ({prof.unit})")
    top = max(thresholds.values()) * 2.0
    ax.set_ylim(-0.05 * top, max(top, float(np.nanmin([top, np.nanmax(d) if len(d) else top]))))
    ax.set_title(prof.text("95"), fontsize=10)
    ax.legend(fontsize=8, loc="upper center")
    fig.tight_layout()
    return fig


def write_profiles(result, outdir) -> list[str]:
    """``profile_<param>.png`` for every profile of a :class:`ProfileResult` into ``outdir``."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    wrote = []
    for name, prof in result.profiles.items():
        fig = profile_figure(prof, result.thresholds, result.statistic)
        path = out / f"profile_{name}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        wrote.append(str(path))
    return wrote


def information_figure(names, before, after, candidate, title=""):
    """Predicted relative standard errors (log scale) before and after a candidate, and the information it adds.

    ``before``/``after``: relative SE per parameter (–); ``candidate``: its information matrix
    (fit coordinates), shown as a correlation-style heat map of its normalised entries.
    """
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    k = np.arange(len(names))
    a1.bar(k - 0.2, before, 0.4, label="now")
    a1.bar(k + 0.2, after, 0.4, label="with the candidate")
    a1.set_xticks(k, names)
    a1.set_yscale("log")
    a1.set_ylabel("relative standard error (–)")
    a1.legend(fontsize=8)
    C = np.asarray(candidate, float)
    dg = np.sqrt(np.clip(np.diag(C), 1e-300, None))
    im = a2.imshow(C / np.outer(dg, dg), vmin=-1, vmax=1, cmap="RdBu_r")
    a2.set_xticks(k, names)
    a2.set_yticks(k, names)
    for i in range(len(names)):
        a2.text(i, i, f"{dg[i]:.3g}", ha="center", va="center", fontsize=8)
    a2.set_title("candidate's information (diag: √I, off: normalised)", fontsize=9)
    fig.colorbar(im, ax=a2, fraction=0.046)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
