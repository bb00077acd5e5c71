"""Figures of the dynamics (issue 20): a run's R(t) and energy balance, the spectrum along a path, mode shapes."""
from __future__ import annotations

import numpy as np

from .plots import plt

__all__ = ["dynamic_run_figure", "frequencies_figure", "mode_montage"]


def dynamic_run_figure(res, title=None):
    """R(t) and u(t) (left), energies W, T, V, D and the balance (right) of a DynamicResult."""
    n = res.n_rows
    t = res.t_s[:n] * 1e3
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 4.0))
    ax = axes[0]
    ax.plot(t, res.R_N[:n], lw=1.6, color="C0")
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("R (N)", color="C0")
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(t, res.u_mm[:n], lw=1.0, color="0.4", ls="--")
    ax2.set_ylabel("u (mm)", color="0.4")
    ax = axes[1]
    for y, lab in ((res.work, "work of the grip W"), (res.kinetic - res.kinetic[0], "kinetic ΔT"),
                   (res.stored - res.stored[0], "stored ΔV"), (res.dissipated, "dissipated D"),
                   (res.balance, "W − ΔT − ΔV − D")):
        ax.plot(t, y[:n], lw=1.5, label=lab)
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("energy (N·mm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return fig


def frequencies_figure(u, F, title=None):
    """The lowest frequencies (Hz, columns of F) at the equilibria of a bias path (u in mm)."""
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    for k in range(F.shape[1]):
        ax.plot(u, F[:, k], "o-", ms=3, lw=1.4, label=f"mode {k + 1}")
    ax.set_xlabel("grip travel u (mm)")
    ax.set_ylabel("frequency (Hz)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    ax.set_title(title or "lowest frequencies along the quasi-static path (tangent with geometric stiffness)",
                 fontsize=9)
    fig.tight_layout()
    return fig


def mode_montage(model, modes, count=None, width=1280, amplitude_mm=None):
    """Mode shapes rendered offscreen with MuJoCo (:mod:`panto_mj.viz.frames`), one panel per mode.

    Each mode is drawn as the sheet displaced by ``amplitude_mm`` (default 15 % of the pitch) along
    its shape from the equilibrium it was computed at, coloured by the strain energy of that displacement.
    Returns an (H, width, 3) uint8 image.
    """
    from .frames import render_montage
    from .history import History
    count = len(modes.omega2) if count is None else min(count, len(modes.omega2))
    amp = amplitude_mm if amplitude_mm is not None else 0.15 * model.lattice.pitch_mm
    lam = modes.u_mm / model.u_max
    P = modes.point_shapes(model)
    X, E, notes = [], [], []
    for k in range(count):
        s = amp / max(float(np.max(np.abs(P[k]))), 1e-300)
        q = modes.q + s * modes.shapes[k]
        X.append(model.positions(q, lam))
        E.append(model.link_energy(q, lam) - model.link_energy(modes.q, lam))
        notes.append(f"mode {k + 1}: {modes.frequencies_Hz[k]:.4g} Hz")
    h = History(model.lattice, np.array(X), np.full(count, lam), np.full(count, modes.u_mm),
                np.full(count, np.nan), np.abs(np.array(E)),
                source=f"{model.lattice.describe()}; modes at u = {modes.u_mm:g} mm, shapes scaled to "
                       f"{amp:.3g} mm", notes=notes)
    return render_montage(h, width=width, title="Mode shapes (colour: strain energy of the mode displacement)")
