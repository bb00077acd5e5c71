"""The sawtooth: R against grip travel through rupture, every event marked and named."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

__all__ = ["sawtooth"]


def _short(ev):
    parts = [f"P{e['node']}" if e["kind"] == "pivot" else f"L{e['segment'][0]}-{e['segment'][1]}"
             for e in ev.elements]
    return ",".join(parts[:3]) + ("…" if len(parts) > 3 else "")


def sawtooth(curves, events=(), title=None, other_events=None):
    """R (N) against u (mm) for each (label, result) of ``curves``; the events (RuptureEvent list) of
    the first marked: a red triangle before each drop, a dot after, the event number and what broke.
    ``other_events`` (e.g. MuJoCo's) are drawn as open markers."""
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    for label, c in curves:
        ax.plot(c.u_mm, c.R, lw=1.5, label=label)
    for k, ev in enumerate(events):
        ax.plot([ev.u_mm, ev.u_mm], [ev.R_before_N, ev.R_after_N], color="tab:red", lw=1.0, ls=":")
        ax.plot(ev.u_mm, ev.R_before_N, "v", color="tab:red", ms=6, label="break" if k == 0 else None)
        ax.plot(ev.u_mm, ev.R_after_N, ".", color="tab:red", ms=6)
        ax.annotate(f"{ev.index}: {_short(ev)}", (ev.u_mm, ev.R_before_N), textcoords="offset points",
                    xytext=(3, 4), fontsize=7, color="tab:red")
    for k, ev in enumerate(other_events or ()):
        ax.plot(ev.u_mm, ev.R_before_N, "v", mfc="none", mec="k", ms=8, label="MuJoCo break" if k == 0 else None)
        ax.plot(ev.u_mm, ev.R_after_N, "o", mfc="none", mec="k", ms=5)
    ax.set_xlabel("u (mm)")
    ax.set_ylabel("R (N)")
    ax.set_xlim(0, max(float(np.nanmax(c.u_mm)) for _, c in curves))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or f"{len(events)} rupture events", fontsize=10)
    fig.tight_layout()
    return fig
