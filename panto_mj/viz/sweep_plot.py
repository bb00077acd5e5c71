"""Figure of a parameter grid (:mod:`panto_mj.identify.grid`): the curves and R(λ = 1) against the grid."""
from __future__ import annotations

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

__all__ = ["sweep_figure"]


def sweep_figure(result, title=None, max_curves=60):
    """Left: R(λ) of up to ``max_curves`` grid points; right: R(λ = 1) against the first parameter
    that varies (one line per combination of the others; sizes in the legend)."""
    rows, curves = result.rows, result.curves
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    cmap = plt.get_cmap("viridis")
    n = min(len(rows), max_curves)
    for k, (r, (lam, _u, R)) in enumerate(zip(rows[:n], curves[:n])):
        if len(lam):
            ax1.plot(lam, R, color=cmap(k / max(n - 1, 1)), lw=1)
    ax1.set_xlabel("λ (–)")
    ax1.set_ylabel("R (N)")
    ax1.set_title(f"R(λ) of {n} of {len(rows)} points" if n < len(rows) else f"R(λ) of {n} points")
    ax1.grid(alpha=0.3)
    keys = ["nx", "ny", *(["test"] if rows and "test" in rows[0] else []), *result.names]
    varying = [k for k in keys if len({r[k] for r in rows}) > 1]
    x = next((k for k in varying if k in result.names), varying[0] if varying else keys[-1])
    others = [k for k in varying if k != x]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    for g, rs in list(groups.items())[:12]:
        rs = sorted(rs, key=lambda r: r[x])
        ax2.plot([r[x] for r in rs], [r["R_end_N"] for r in rs], "o-",
                 label=", ".join(f"{k}={v:g}" if isinstance(v, (int, float)) else f"{v}"
                                 for k, v in zip(others, g)) or None)
    if x in result.names and len({r[x] for r in rows}) > 1 and min(r[x] for r in rows) > 0:
        ax2.set_xscale("log")
        ax2.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax2.set_yscale("log") if all(np.isfinite(r["R_end_N"]) and r["R_end_N"] > 0 for r in rows) else None
    ax2.set_xlabel(x)
    ax2.set_ylabel("R(λ = 1) (N)")
    ax2.grid(alpha=0.3, which="both")
    if others:
        ax2.legend(fontsize=7)
    fig.suptitle(title or f"sweep: {len(rows)} points")
    fig.tight_layout()
    return fig
