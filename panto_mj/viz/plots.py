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
from matplotlib.colors import LogNorm  # noqa: E402

from ..discover.locate import locate  # noqa: E402
from ..identify.abacus import NAMES, PARAMS, UNITS  # noqa: E402

__all__ = ["save", "reaction_and_energy", "draw_lattice", "lattice_map", "abacus_figure"]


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


def diagnosis_figure(diag):
    """Data, base fit and improved fit with normalised residuals (force; positions when recorded)."""
    recs, base, imp = diag.recordings, diag.base, diag.improved
    has_xy = any(r.xy is not None for r in recs) and "xy_mm" in base.sigma
    ncol = 2 if has_xy else 1
    fig, axes = plt.subplots(2, ncol, figsize=(6.0 * ncol, 6.4), squeeze=False, sharex="col",
                             gridspec_kw={"height_ratios": [2, 1.3]})
    label_imp = ("with " + " + ".join(e["label"] for e in diag.report.get("effects") or [diag.report["effect"]])
                 if imp is not None else None)
    for i, rec in enumerate(recs):
        u = rec.u_mm
        pb = base.predictions[i]
        ax, rx = axes[0, 0], axes[1, 0]
        ax.plot(u, rec.R_N, ".", ms=2.5, color="k", alpha=0.5, label="data" if i == 0 else None)
        ax.plot(u, pb.R, "-", color="tab:blue", lw=1.3, label="base fit" if i == 0 else None)
        rx.plot(u, (rec.R_N - pb.R) / base.sigma["R_N"], ".", ms=2.5, color="tab:blue", alpha=0.6,
                label="base" if i == 0 else None)
        if imp is not None:
            pi = imp.predictions[i]
            ax.plot(u, pi.R, "-", color="tab:red", lw=1.3, label=label_imp if i == 0 else None)
            rx.plot(u, (rec.R_N - pi.R) / imp.sigma["R_N"], ".", ms=2.5, color="tab:red", alpha=0.6,
                    label="improved" if i == 0 else None)
        if has_xy and rec.xy is not None:
            ax2, rx2 = axes[0, 1], axes[1, 1]
            nodes = np.array(rec.tracked_nodes) - 1
            for res, col, lab in ((base, "tab:blue", "base"), (imp, "tab:red", "improved")):
                if res is None:
                    continue
                d = (rec.xy[:, nodes] - res.predictions[i].xy[:, nodes]) / res.sigma["xy_mm"]
                rms = np.sqrt(np.nanmean(d.reshape(len(u), -1) ** 2, axis=1))
                rx2.plot(u, rms, ".", ms=2.5, color=col, alpha=0.6, label=lab if i == 0 else None)
            k = nodes[np.argmax(np.nanmax(np.abs(rec.xy[:, nodes, 0] - rec.lattice.X0[nodes, 0]), axis=0))]
            ax2.plot(u, rec.xy[:, k, 0] - rec.lattice.X0[k, 0], ".", ms=2.5, color="k", alpha=0.5,
                     label=f"data, node {k + 1} x" if i == 0 else None)
            ax2.plot(u, pb.xy[:, k, 0] - rec.lattice.X0[k, 0], "-", color="tab:blue", lw=1.2)
            if imp is not None:
                ax2.plot(u, imp.predictions[i].xy[:, k, 0] - rec.lattice.X0[k, 0], "-", color="tab:red", lw=1.2)
            ax2.set_ylabel("displacement (mm)")
            rx2.set_ylabel("position residual RMS / σ")
            rx2.axhline(1, color="0.5", ls="--", lw=0.8)
            rx2.set_xlabel("u (mm)")
            ax2.legend(fontsize=7)
    axes[0, 0].set_ylabel("R (N)")
    axes[1, 0].set_ylabel("(data − model) / σ")
    axes[1, 0].set_xlabel("u (mm)")
    for a in (-3, 3):
        axes[1, 0].axhline(a, color="0.5", ls="--", lw=0.8)
    for ax in axes.ravel():
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    rep = diag.report
    fig.suptitle(f"verdict: {rep['verdict']}   base χ²/dof {rep['base_fit']['chi2_dof']:.2f}" +
                 (f" → improved {rep['improved_fit']['chi2_dof']:.2f}" if rep.get("improved_fit") else ""),
                 fontsize=10)
    fig.tight_layout()
    return fig


def residual_map_figure(diag):
    """Per-node χ²/dof of the position residuals on the lattice, before and after (None without positions)."""
    recs = diag.recordings
    if not any(r.xy is not None for r in recs) or "xy_mm" not in diag.base.sigma:
        return None
    fits = [("base fit", diag.base)] + ([("improved fit", diag.improved)] if diag.improved is not None else [])
    fig, axes = plt.subplots(1, len(fits), figsize=(6.4 * len(fits), 3.8), squeeze=False)
    lat = recs[0].lattice
    i = int(np.argmax(np.abs(recs[0].u_mm)))
    vals_all = []
    for _, res in fits:
        loc = locate(recs, res)
        v = np.full(lat.n_main, np.nan)
        for k, t in loc["per_node"].items():
            v[k - 1] = t["chi2_dof"]
        vals_all.append(v)
    vmax = max(3.0, float(np.nanmax(np.concatenate(vals_all))))
    for ax, (title, res), v in zip(axes[0], fits, vals_all):
        pred = res.predictions[0]
        pts = lat.X0.copy()
        pts[: lat.n_main] = pred.xy[i]
        seg = pts[lat.segments]
        ax.add_collection(LineCollection(seg, colors="0.6", linewidths=1.5))
        m = np.isfinite(v)
        sc = ax.scatter(pts[: lat.n_main][m, 0], pts[: lat.n_main][m, 1], c=v[m], cmap="magma_r", s=70,
                        norm=LogNorm(0.5, vmax), edgecolors="k", linewidths=0.5, zorder=3)
        for k in np.flatnonzero(m):
            ax.annotate(str(k + 1), pts[k], fontsize=6, xytext=(4, 4), textcoords="offset points")
        ax.set_aspect("equal")
        ax.autoscale_view()
        ax.set_title(f"{title}: position χ²/dof per node (u = {recs[0].u_mm[i]:.1f} mm)", fontsize=9)
        fig.colorbar(sc, ax=ax, shrink=0.8, label="χ²/dof", format="%.3g")
    fig.tight_layout()
    return fig


def abacus_figure(ab, title=None, cmap="viridis"):
    """The abacus chart: log R (N) vs λ, one panel per swept parameter.

    Curves are coloured from low (dark) to high (bright) value on a log scale
    of the value; the legend gives each value with its unit.  The λ = 0 point
    (R = 0) is left out of the log axis.
    """
    from matplotlib import colormaps


    params = ab.params
    fig, axes = plt.subplots(1, len(params), figsize=(4.6 * len(params), 4.0), squeeze=False,
                             sharey=True)
    cm = colormaps[cmap]
    for ax, p in zip(axes[0], params):
        cs = ab.by_param(p)
        lv = np.log([c.value for c in cs])
        span = lv.max() - lv.min()
        for c, x in zip(cs, lv):
            frac = 0.5 if span == 0 else (x - lv.min()) / span
            m = (c.lam > 0) & (c.R > 0)
            ax.plot(c.lam[m], c.R[m], lw=1.8, color=cm(0.1 + 0.8 * frac),
                    label=c.label + ("" if c.ok else " (incomplete)"),
                    ls="-" if c.ok else "--")
        ax.set_yscale("log")
        ax.set_xlim(0, 1)
        ax.set_xlabel("λ (grip travel / u_max)")
        others = ", ".join(f"{q} = {getattr(ab.base, q):g} {UNITS[q]}" for q in PARAMS if q != p)
        ax.set_title(f"varying {p} ({NAMES[p]}); {others}", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    axes[0, 0].set_ylabel("R (N), log scale")
    fig.suptitle(title or f"abacus (seed paper Fig. 12): {ab.lattice.describe().split(':')[0]}, "
                 f"u_max = {ab.u_max:g} mm", fontsize=10)
    fig.tight_layout()
    return fig
