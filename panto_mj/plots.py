"""Figures people look at: R–λ curves, the energy split, the deformed lattice.

All functions draw with matplotlib's Agg backend (no display needed) and
return the Figure; ``save(fig, path)`` writes and closes it.
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

__all__ = ["save", "reaction_and_energy", "draw_lattice", "lattice_map"]


def save(fig, path, dpi=130):
    """Write ``fig`` to ``path`` (format from the suffix) and close it."""
    fig.savefig(path, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return path


def reaction_and_energy(curves, energy=None, title=None):
    """R–λ curves (left, like the paper's Figs. 10–13) and an energy split (right, Fig. 14).

    Parameters
    ----------
    curves : list of (label, PathResult-like)
        Objects with ``lam`` and ``R`` (N); drawn on one axis.
    energy : PathResult-like, optional
        Object with ``lam``, ``Ea``, ``Eb``, ``Es`` (N·mm) for the split panel.
    """
    ncol = 2 if energy is not None else 1
    fig, axes = plt.subplots(1, ncol, figsize=(5.2 * ncol, 4.0), squeeze=False)
    ax = axes[0, 0]
    for label, c in curves:
        ax.plot(c.lam, c.R, lw=1.8, label=label)
    ax.set_xlabel("λ (grip travel / u_max)")
    ax.set_ylabel("R (N)")
    ax.set_xlim(0, max(float(np.max(c.lam)) for _, c in curves))
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if energy is not None:
        ax = axes[0, 1]
        for key, label in (("Ea", "axial $E_a$"), ("Eb", "bending $E_b$"), ("Es", "shear $E_s$")):
            ax.plot(energy.lam, getattr(energy, key), lw=1.8, label=label)
        ax.set_xlabel("λ")
        ax.set_ylabel("energy (N·mm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title("energy split", fontsize=10)
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return fig


def draw_lattice(ax, lattice, X, link_values=None, cmap="viridis", vmin=None, vmax=None,
                 node_values=None, lw=2.2, label=None):
    """Draw the links of ``lattice`` at positions X (points × 2, mm) on ``ax``.

    ``link_values`` (one per link) colours the links; ``node_values`` (one per
    main node) colours the main nodes.  Returns the colour-mapped artist (for
    a colour bar) or None.
    """
    seg = X[lattice.links]
    mappable = None
    if link_values is not None:
        lc = LineCollection(seg, cmap=cmap, linewidths=lw)
        lc.set_array(np.asarray(link_values, float))
        lc.set_clim(vmin, vmax)
        mappable = ax.add_collection(lc)
    else:
        ax.add_collection(LineCollection(seg, colors="0.35", linewidths=lw))
    main = X[: lattice.n_main]
    grips = np.concatenate([np.flatnonzero(lattice.main_ij[:, 0] == 0),
                            np.flatnonzero(lattice.main_ij[:, 0] == lattice.nx)])
    if node_values is not None:
        sc = ax.scatter(main[:, 0], main[:, 1], c=node_values, cmap=cmap, s=36, zorder=3,
                        vmin=vmin, vmax=vmax, edgecolors="k", linewidths=0.4)
        mappable = mappable or sc
    else:
        ax.scatter(main[lattice.pivots, 0], main[lattice.pivots, 1], s=10, c="k", zorder=3)
    ax.scatter(main[grips, 0], main[grips, 1], marker="s", s=28, c="tab:red", zorder=4,
               label=label)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    return mappable


def lattice_map(lattice, X, values, *, per="link", title="", cbar_label="", cmap="viridis",
                reference_X=None):
    """A single deformed-lattice map coloured by ``values`` (per link or per main node)."""
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    if reference_X is not None:
        ax.add_collection(LineCollection(reference_X[lattice.links], colors="0.85", linewidths=1))
    kw = {"link_values": values} if per == "link" else {"node_values": values}
    m = draw_lattice(ax, lattice, X, cmap=cmap, **kw)
    if m is not None:
        fig.colorbar(m, ax=ax, label=cbar_label, shrink=0.8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def fit_figure(result, recordings, title="fit"):
    """Data against fit and the residuals, one column per channel (force; positions)."""
    chans = sorted({c.name for c in result.channels}, key=["R_N", "xy_mm"].index)
    fig, axes = plt.subplots(2, len(chans), figsize=(5.6 * len(chans), 6.0), squeeze=False,
                             gridspec_kw={"height_ratios": [2.2, 1]}, sharex="col")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for j, name in enumerate(chans):
        top, bot = axes[0, j], axes[1, j]
        for c in (c for c in result.channels if c.name == name):
            rec, pred = recordings[c.rec], result.predictions[c.rec]
            u = rec.u_mm
            tag = f" ({rec.path.name})" if getattr(rec, "path", None) and len(recordings) > 1 else ""
            if name == "R_N":
                m = np.isfinite(rec.R_N)
                top.plot(u[m], rec.R_N[m], ".", ms=3, color="k", alpha=0.6, label="data" + tag)
                order = np.argsort(u, kind="stable")
                top.plot(u[order], pred.R[order], "-", color="tab:red", lw=1.6, label="fit" + tag)
                bot.plot(u[m], (rec.R_N - pred.R)[m] * 1e3, ".", ms=3, color="k")
                top.set_ylabel("R (N)")
                bot.set_ylabel("data − fit (mN)")
                sig = c.sigma * 1e3
            else:
                for i, k in enumerate(rec.tracked_nodes):
                    col = colors[i % len(colors)]
                    for comp, mk in ((0, "."), (1, "x")):
                        d = rec.xy[:, k - 1, comp]
                        m = np.isfinite(d)
                        disp = d - rec.lattice.X0[k - 1, comp]
                        top.plot(u[m], disp[m], mk, ms=2.5, color=col, alpha=0.5)
                        top.plot(u, pred.xy[:, k - 1, comp] - rec.lattice.X0[k - 1, comp], "-", lw=1,
                                 color=col, label=f"node {k}" if comp == 0 else None)
                        bot.plot(u[m], (d - pred.xy[:, k - 1, comp])[m], mk, ms=2, color=col, alpha=0.6)
                top.set_ylabel("node displacement x (•), y (×)  (mm)")
                bot.set_ylabel("data − fit (mm)")
                sig = c.sigma
        bot.axhline(sig, color="0.5", ls="--", lw=0.8)
        bot.axhline(-sig, color="0.5", ls="--", lw=0.8, label="±σ")
        bot.set_xlabel("u (mm)")
        rms = result.rms.get(name)
        unit = "N" if name == "R_N" else "mm"
        top.set_title(f"{'force' if name == 'R_N' else 'node positions'}: RMS residual {rms:.3g} {unit}",
                      fontsize=10)
        top.legend(fontsize=7, ncol=2 if name != "R_N" else 1)
        for ax in (top, bot):
            ax.grid(alpha=0.3)
    p = result.params
    txt = ", ".join(f"{k} = {p[k]:.4g} ± {result.stderr.get(k, 0):.2g} {result.units[k]}" for k in result.names)
    fig.suptitle(f"{title}: {txt}", fontsize=10)
    fig.tight_layout()
    return fig
