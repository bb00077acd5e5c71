"""The sawtooth: R against grip travel through rupture, every event marked and named."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from matplotlib.collections import LineCollection  # noqa: E402

__all__ = ["sawtooth", "broken_lattice", "rupture_frames"]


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


def _broken_at(result, row):
    """(broken pivots as main node indices, broken links) at a row of a rupture path."""
    row = row % len(result.u_mm)
    piv, links = [], []
    for ev in result.events:
        if ev.row_after <= row:
            for e in ev.elements:
                if e["kind"] == "pivot":
                    piv.append(e["node"] - 1)
                else:
                    links.append(e["index"])
    return piv, links


def broken_lattice(result, row=-1, ax=None):
    """The sheet at one row of a rupture path (default: the last), broken elements shown.

    Links are drawn between the points the model joins them to, so a broken
    pivot shows its two fiber layers apart (the gap); intact links are grey,
    broken ones red and dashed; broken pivots get a red ring at each layer.
    """
    model = result.model
    lat = model.lattice
    X = result.X[row]
    axial = next(f for f in model.families if f.kind == "a" and len(f.pairs) == len(lat.links))
    piv, links = _broken_at(result, row)
    broken_links = np.zeros(len(lat.links), bool)
    broken_links[links] = True
    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(7.2, 3.4))
    seg = X[axial.pairs]
    ax.add_collection(LineCollection(seg[~broken_links], colors="0.45", linewidths=1.6))
    if broken_links.any():
        ax.add_collection(LineCollection(seg[broken_links], colors="tab:red", linewidths=1.4, linestyles="--"))
    obs = model.observe
    for c in piv:
        pts = [c] if obs is None else sorted(set(int(v) for v in obs[c]))
        ax.scatter(X[pts, 0], X[pts, 1], s=40, facecolors="none", edgecolors="tab:red", linewidths=1.4, zorder=4)
    intact = [int(c) for c in lat.pivots if int(c) not in piv]
    ax.scatter(X[intact, 0], X[intact, 1], s=8, c="k", zorder=3)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"u = {result.u_mm[row]:.3g} mm: {len(piv)} pivots, {len(links)} links broken (red)", fontsize=10)
    if own:
        fig.tight_layout()
        return fig
    return ax


def rupture_frames(result, size=(960, 720)):
    """One RGB frame (h, w, 3 uint8) per row of a rupture path — every increment and the states
    before and after each event: the sawtooth with the current point above, the sheet below."""
    w, h = size
    frames = []
    lo = result.X.reshape(-1, 2).min(0)
    hi = result.X.reshape(-1, 2).max(0)
    pad = 0.05 * (hi - lo).max()
    for k in range(len(result.u_mm)):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(w / 100, h / 100), dpi=100,
                                     gridspec_kw={"height_ratios": [1, 1.3]})
        a1.plot(result.u_mm, result.R, color="0.6", lw=1.2)
        a1.plot(result.u_mm[: k + 1], result.R[: k + 1], color="tab:blue", lw=1.6)
        a1.plot(result.u_mm[k], result.R[k], "o", color="tab:blue")
        for ev in result.events:
            if ev.row_after <= k:
                a1.plot(ev.u_mm, ev.R_before_N, "v", color="tab:red", ms=6)
        a1.set_xlabel("u (mm)")
        a1.set_ylabel("R (N)")
        a1.grid(alpha=0.3)
        broken_lattice(result, k, ax=a2)
        a2.set_xlim(lo[0] - pad, hi[0] + pad)
        a2.set_ylim(lo[1] - pad, hi[1] + pad)
        fig.tight_layout()
        fig.canvas.draw()
        frames.append(np.asarray(fig.canvas.buffer_rgba())[..., :3].copy())
        plt.close(fig)
    return frames
