"""Advice that is true of the recording: what a flagged parameter would need that the data lack.

:func:`identifiability_flags` says *which* parameters a fit does not
determine; this module says *what to add*, looking at the recordings
themselves: it names only what they do not have — a channel that is absent
(or present but not fitted), a test kind not yet run, a larger u than the
largest reached, an unloading branch, a hold, times, another aspect ratio or
fiber angle — never a channel they already have.  When positions are fitted,
it says by how much their σ would have to shrink for the parameter to be
determined (relative standard error ≤ :data:`TARGET_REL_SE` and every
|correlation| ≤ :data:`~panto_mj.identify.identifiability.CORR_LIMIT`, from the
Fisher information of the fit with the position rows scaled by f²).

For a ranking of concrete next experiments by predicted standard errors
see :mod:`panto_mj.identify.design` (``panto-mj plan``).
"""
from __future__ import annotations

import re

import numpy as np

from .identifiability import CORR_LIMIT

__all__ = ["recording_facts", "remedies", "sigma_shrink", "advise", "TARGET_REL_SE"]

TARGET_REL_SE = 0.10        # a parameter counts as determined at ≤ 10 % relative standard error
MAX_SHRINK = 1e4            # largest σ reduction factor searched

TEST_NAMES = {"bias_extension": "bias extension", "shear": "shear", "point_load": "point load",
              "compression": "compression"}


def recording_facts(recs, chans) -> dict:
    """What the recordings hold: channels fitted and present, tests, specimens, u reached, phases, times."""
    fitted = {c.name for c in chans}
    facts = {
        "force_fitted": "R_N" in fitted,
        "positions_fitted": "xy_mm" in fitted,
        "positions_present": any(r.has_positions for r in recs),
        "force_present": any(np.isfinite(r.R_N).any() for r in recs),
        "tests": sorted({r.test.kind for r in recs}),
        "aspect": sorted({round(r.lattice.nx / max(r.lattice.ny, 1), 6) for r in recs}),
        "lattices": sorted({f"{r.lattice.nx}x{r.lattice.ny}" for r in recs}),
        "angles": sorted({float(r.lattice.fiber_angle_deg) for r in recs}),
        "u_max": {},
        "unloading": any((r.phases() == "unloading").any() for r in recs),
        "hold": any((r.phases() == "hold")[1:].any() for r in recs if r.n_samples > 2),
        "times": all(r.t_s is not None for r in recs),
        "speeds": set(),
        "pivots_tracked": False,
    }
    for r in recs:
        k = TEST_NAMES.get(r.test.kind, r.test.kind)
        facts["u_max"][k] = max(facts["u_max"].get(k, 0.0), float(np.max(np.abs(r.u_mm))))
        if r.t_s is not None and r.n_samples > 2:
            v = np.abs(np.diff(r.u_mm) / np.diff(r.t_s))
            v = v[v > 1e-9]
            if len(v):
                facts["speeds"].update(np.round(np.unique(np.round(v, 4)), 3).tolist())
        if r.has_positions:
            piv = set(int(i) + 1 for i in r.lattice.pivots)
            facts["pivots_tracked"] |= bool(piv & set(r.tracked_nodes))
    facts["speeds"] = sorted(facts["speeds"])
    return facts


def _missing_tests(f, prefer):
    return [TEST_NAMES[k] for k in prefer if k not in f["tests"]]


def _u_text(f):
    return ", ".join(f"{k} to |u| = {v:.3g} mm" for k, v in f["u_max"].items())


def remedies(name: str, f: dict) -> list[str]:
    """What would identify parameter ``name`` that the recordings described by ``f`` lack (noun phrases)."""
    base = re.sub(r"_\d+$", "", name)
    out = []

    def positions(what):
        if not f["positions_present"]:
            out.append(f"node positions ({what}); this recording has force only")
        elif not f["positions_fitted"]:
            out.append(f"fitting the node positions the recording already has ({what}): "
                       f"--channels force,positions")

    def tests(prefer, why):
        miss = _missing_tests(f, prefer)
        if miss:
            out.append(f"a {' or '.join(miss)} test ({why}); the recordings have only "
                       f"{', '.join(TEST_NAMES[t] for t in f['tests'])}")

    def geometry(why):
        out.append(f"a specimen of another aspect ratio or fiber angle ({why}); the recordings have "
                   f"{', '.join(f['lattices'])} at {', '.join(f'{a:g}°' for a in f['angles'])}")

    def larger_u(why):
        out.append(f"a test to larger u ({why}); the recordings reach {_u_text(f)}")

    if base == "a":
        positions("the fibre stretch")
        larger_u("where the fibres stretch")
        tests(("point_load", "shear", "bias_extension"), "loads the fibres along their length differently")
    elif base == "b":
        positions("the bending shape of the fibres")
        geometry("weighs bending against pivot shear differently")
        tests(("shear", "point_load", "bias_extension"), "bends the fibres more than it shears the pivots")
    elif base == "s":
        positions("the pivot angles")
        geometry("weighs pivot shear against bending differently")
        tests(("bias_extension", "shear", "point_load"), "shears the pivots more than it bends the fibres")
    elif base == "c_visc":
        if not f["times"]:
            out.append("time stamps t_s (a rate effect needs times; this recording is quasi-static)")
        if len(f["speeds"]) < 2:
            out.append("a second grip speed" + (f" (this recording runs at {f['speeds'][0]:.3g} mm/s)"
                                                 if f["speeds"] else ""))
        if not f["hold"]:
            out.append("a hold (force relaxation at constant u)")
    elif base == "tau_f":
        if not f["unloading"]:
            out.append("an unloading branch (the hysteresis loop); this recording only loads")
        if not f["hold"]:
            out.append("a hold")
    elif base == "psi_y":
        if not f["unloading"]:
            out.append("an unloading branch after a shear beyond the yield angle (the permanent set)")
        larger_u("a shear beyond the yield angle")
    elif base == "k_grip":
        positions("the lattice's own travel against the machine's")
        out.append("a stiffer specimen (shorter or wider), whose force the grip spring limits more")
    elif base == "k_pivot":
        if not (f["positions_present"] and f["positions_fitted"]):
            positions("at the pivots under load")
        elif not f["pivots_tracked"]:
            out.append("positions of the pivots (the tracked nodes include none)")
    elif base == "defect_factor":
        positions("around the defect, the local distortion")
    elif base == "k2_axial":
        larger_u("stretching the fibres further")
        positions("the fibre stretch")
    elif base == "kappa_shear":
        larger_u("larger shear angles, the locking rise")
    if not out:
        out.append("a recording that exercises this effect more (see panto-mj plan for a ranking)")
    return out


def sigma_shrink(J, pos_rows, i, rel, target=TARGET_REL_SE, corr_limit=CORR_LIMIT):
    """Smallest factor f ≥ 1 by which the positions' σ must shrink for parameter i to be determined.

    ``J``: whitened Jacobian (rows: residuals/σ) in fit coordinates; ``pos_rows``: bool mask of the
    position rows; ``rel``: callable (SE in fit coordinates → relative SE).  Determined: relative SE ≤
    ``target`` and every |corr| with the others ≤ ``corr_limit``.  Returns f, 1.0 when already so, or
    None when no f ≤ :data:`MAX_SHRINK` does.
    """
    Jp, Jo = J[pos_rows], J[~pos_rows]
    Ip, Io = Jp.T @ Jp, Jo.T @ Jo

    def ok(f):
        cov = np.linalg.pinv(Io + f * f * Ip)
        sd = np.sqrt(np.clip(np.diag(cov), 0, None))
        if not sd[i] > 0 or rel(sd[i]) > target:
            return False
        c = cov[i] / (sd[i] * np.where(sd > 0, sd, np.inf))
        c[i] = 0.0
        return bool(np.all(np.abs(c) <= corr_limit))

    if ok(1.0):
        return 1.0
    # not monotone in f: precise positions alone fix only the ratios a : b : s (a common scale of the
    # stiffnesses leaves every equilibrium unchanged), so a very large f brings the correlations back to 1.
    # Scan log-spaced factors for the first that works, then bisect below it.
    grid = np.exp(np.linspace(0.0, np.log(MAX_SHRINK), 81))
    good = next((j for j, f in enumerate(grid) if ok(f)), None)
    if good is None:
        return None
    lo, hi = np.log(grid[good - 1]), np.log(grid[good])
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(np.exp(mid)) else (mid, hi)
    return float(np.exp(hi))


def advise(flags: dict, recs, chans, free, J, theta: dict, channel_sigma, estimated_scale: float = 1.0) -> dict:
    """``flags`` with, for each flagged parameter, ``would_identify`` (what the recording lacks, a noun
    phrase), ``lacks`` (the list) and ``advice`` (one sentence, with the σ shrink when positions are fitted)."""
    if not flags:
        return flags
    f = recording_facts(recs, chans)
    names = [p.name for p in free]
    rows = []
    for c in chans:
        rows.extend([c.name == "xy_mm"] * len(c.data))
    pos_rows = np.array(rows, bool)
    Js = J / np.sqrt(estimated_scale) if J is not None else None
    pos_sig = [s for c, s in zip(chans, channel_sigma) if c.name == "xy_mm"]
    out = {}
    for k, fl in flags.items():
        fl = dict(fl)
        lacks = remedies(k, f)
        fl["lacks"] = lacks
        fl["would_identify"] = "; or ".join(lacks)
        text = f"would be identified by {fl['would_identify']}"
        if Js is not None and pos_rows.any() and k in names:
            i = names.index(k)
            p = free[i]
            v = theta.get(k, 1.0)
            rel = (lambda sd: sd) if p.log else (lambda sd, v=v: sd / max(abs(v), 1e-300))
            shrink = sigma_shrink(Js, pos_rows, i, rel)
            s0 = float(np.mean(pos_sig)) if pos_sig else float("nan")
            if shrink is None:
                text += (f". The positions it has cannot do it at any precision (σ shrunk up to "
                         f"{MAX_SHRINK:g}×): in this test they do not separate {k} from the others")
                fl["sigma_shrink"] = None
            elif shrink > 1.0:
                text += (f". With the positions this recording has, their σ would have to shrink "
                         f"{shrink:.3g}× (from {s0:.3g} mm to {s0 / shrink:.3g} mm) for {k} to be determined "
                         f"(relative SE ≤ {TARGET_REL_SE:.0%}, |correlation| ≤ {CORR_LIMIT})")
                fl["sigma_shrink"] = shrink
        fl["advice"] = text
        out[k] = fl
    return out
