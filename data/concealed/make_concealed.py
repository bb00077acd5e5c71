"""Write the concealed recordings of data/concealed/ (fixed seeds; one command).

    python data/concealed/make_concealed.py [OUTDIR] [--key KEYFILE]

Every recording is a bias-extension test of a specimen with one effect of
:mod:`panto_mj.model.effects` (or none), with realistic noise: Gaussian force
(σ 0.002 N) and position (σ 0.05 mm) noise, a few dropped camera frames
(NaN), sometimes no positions, sometimes no σ in the JSON.  File names and
metadata reveal nothing; the answer key is written to ``--key`` (the tests
keep it in tests/concealed_key.json).

The truth is not produced the way the diagnosis fits (which uses the
reference solver on a 16-point grid per side with cubic interpolation,
and one implicit step per sample):

* elastic cases the MuJoCo twin can express exactly (no effect, grip
  compliance, a local defect, the quartic shear law) are simulated in
  MuJoCo (:mod:`panto_mj.twin.mjcf` + :mod:`panto_mj.twin.quasistatic`, settled at
  every sample) — another code path and another solver; it agrees with the
  reference model to ≤ 1e-5 N and 2e-4 mm, far below the noise;
* the exponential axial law (MuJoCo holds it only to x⁴, an error of up to
  1 σ) and pivot compliance (no MJCF form) are solved at the exact samples
  by arc-length continuation (or Newton continuation into compression);
* history and rate effects are integrated with 8 implicit sub-steps per
  sample interval.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from panto_mj.model.effects import (AxialNonlinearity, GripCompliance, LocalDefect, PivotCompliance,  # noqa: E402
                              PivotFriction, PivotPlasticity, PivotViscosity, ShearNonlinearity)
from panto_mj.model.lattice import Lattice, paper_specimen  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402
from panto_mj.io.recording import make_recording, write_recording  # noqa: E402

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def monotonic(n=200, umax=12.0, speed=0.1):
    u = np.linspace(0, umax, n)
    return u, u / speed


def cycle(n=80, hold=20, umax=12.0, dt=1.0, back_to=0.0):
    up = np.linspace(0, umax, n)
    down = np.linspace(umax, back_to, n)[1:]
    u = np.concatenate([up, np.full(hold, umax), down])
    return u, np.arange(len(u)) * dt


def two_cycles(n=50, umax=(8.0, 12.0), dt=1.0, hold=10):
    parts = [np.linspace(0, umax[0], n), np.full(hold, umax[0]), np.linspace(umax[0], 0, n)[1:],
             np.linspace(0, umax[1], n)[1:], np.full(hold, umax[1]), np.linspace(umax[1], 0, n)[1:]]
    u = np.concatenate(parts)
    return u, np.arange(len(u)) * dt


def into_compression(n=300, umax=12.0, umin=-6.0, dt=0.5):
    u = np.concatenate([np.linspace(0, umax, n // 3), np.linspace(umax, umin, n // 2)[1:],
                        np.linspace(umin, 0, n // 6)[1:]])
    return u, np.arange(len(u)) * dt


def two_speeds(n=60, umax=12.0, dts=(2.0, 0.25), hold=15):
    up = np.linspace(0, umax, n)
    down = np.linspace(umax, 0, n)[1:]
    u1 = np.concatenate([up, np.full(hold, umax), down])
    t1 = np.arange(len(u1)) * dts[0]
    u2 = np.concatenate([up[1:], np.full(hold, umax), down])
    t2 = t1[-1] + 5.0 + np.arange(len(u2)) * dts[1]
    return np.concatenate([u1, u2]), np.concatenate([t1, t2])


# (effect or None, parameters, lattice, protocol, positions?, sigma in JSON?)
CASES = [
    (None, {}, "paper", monotonic(), True, True),
    (None, {}, "paper", cycle(dt=0.5), False, True),
    (None, {}, "paper", two_speeds(), True, False),
    (None, {}, "10x2", monotonic(160), True, True),
    (PivotViscosity(), {"c_visc": 3.0}, "paper", cycle(dt=1.0), True, True),
    (PivotViscosity(), {"c_visc": 1.5}, "paper", two_speeds(), False, True),
    (PivotFriction(), {"tau_f": 0.02}, "paper", cycle(dt=1.0), True, True),
    (PivotFriction(), {"tau_f": 0.04}, "paper", two_speeds(), False, False),
    (PivotPlasticity(), {"psi_y": 0.2}, "paper", cycle(dt=1.0, hold=0), True, True),
    (PivotPlasticity(), {"psi_y": 0.28}, "paper", two_cycles(), False, True),
    (PivotCompliance(), {"k_pivot": 0.15}, "paper", monotonic(), True, True),
    (PivotCompliance(), {"k_pivot": 0.1}, "paper", cycle(dt=0.5), True, False),
    (GripCompliance(), {"k_grip": 1.0}, "paper", monotonic(), True, True),
    (GripCompliance(), {"k_grip": 0.3}, "10x2", cycle(60, 10), True, True),
    (LocalDefect(pivot=4), {"defect_factor": 0.1}, "paper", monotonic(), True, True),
    (LocalDefect(segment=(4, 6)), {"defect_factor": 0.2}, "paper", cycle(dt=0.5), True, True),
    (AxialNonlinearity(), {"k2_axial": 10.0}, "paper", monotonic(), True, True),
    (AxialNonlinearity(), {"k2_axial": 5.0}, "paper", into_compression(), True, False),
    (ShearNonlinearity(), {"kappa_shear": 4.0}, "paper", monotonic(), True, True),
    (ShearNonlinearity(), {"kappa_shear": 8.0}, "paper", cycle(dt=0.5), True, False),
]


MUJOCO_TRUTH = (type(None), GripCompliance, LocalDefect, ShearNonlinearity)


def _truth(effect, theta, lat, u, t):
    from panto_mj.identify.forward import Forward, Prediction
    from panto_mj.solve.history import solve_history
    from panto_mj.twin.mjcf import model_to_spec
    from panto_mj.twin.quasistatic import SimStatus, simulate
    from panto_mj.solve.reference import solve_path
    spec = ModelSpec(lat, u_max=float(np.max(np.abs(u))), effects=[] if effect is None else [effect])
    model = spec.build(theta)
    probe = make_recording(lat, u, np.zeros_like(u), t_s=t)
    if spec.stateful:
        return solve_history(model, probe, substeps=8)
    if isinstance(effect, MUJOCO_TRUTH):
        sim = simulate(model_to_spec(model), lams=tuple(u / spec.u_max), u_max_mm=spec.u_max)
        if sim.status is not SimStatus.SETTLED:
            raise RuntimeError(f"MuJoCo truth did not settle: {sim.message}")
        return Prediction(np.asarray(sim.R, float), sim.main_xy)
    if np.any(u < 0):        # excursions into compression: the path-independent model, exact at the samples
        return Forward(probe, spec, max_points=10**6).predict(theta)
    # elastic: arc-length path through every distinct sample value, no interpolation
    lam = np.unique(u[u > 0]) / spec.u_max
    res = solve_path(model, lams=np.concatenate([[0.0], lam]), method="riks", raise_on_failure=True)
    idx = np.searchsorted(np.concatenate([[0.0], lam]), u / spec.u_max)
    return Prediction(res.R[idx], res.main_xy[idx])


def pivot_track(xy_true, lat, r):
    """Pivot positions as a camera tracks them: 0.05 mm noise, 2 % of the samples lost (NaN), other
    nodes untracked (NaN); ``r`` a NumPy Generator (its draws in this order keep the shipped files)."""
    n = len(xy_true)
    xy = np.full((n, lat.n_main, 2), np.nan)
    piv = lat.pivots
    xy[:, piv] = xy_true[:, piv] + 0.05 * r.standard_normal((n, len(piv), 2))
    lost = r.random((n, len(piv))) < 0.02            # camera lost the node
    sub = xy[:, piv]
    sub[lost] = np.nan
    xy[:, piv] = sub
    return xy


def make_all(outdir, key_path=None, seed=2026):
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(CASES))
    key = {}
    for slot, ci in enumerate(order):
        effect, theta, latname, (u, t), with_xy, with_sigma = CASES[ci]
        lat = paper_specimen() if latname == "paper" else Lattice(10, 2, 13.0, 4)
        base = {**BASE, "a": 1.0} if isinstance(effect, AxialNonlinearity) else BASE   # soft links stretch
        pred = _truth(effect, {**base, **theta}, lat, u, t)
        r = np.random.default_rng(seed + 17 * (slot + 1))
        R = pred.R + 0.002 * r.standard_normal(len(u))
        xy = None
        if with_xy:
            xy = pivot_track(pred.xy, lat, r)
        drop = r.random(len(u)) < 0.01                             # dropped force samples
        R[drop] = np.nan
        R = np.round(R, 6)
        if xy is not None:
            xy = np.round(xy, 5)
        sigma = ({"R_N": 0.002, "xy_mm": 0.05} if with_xy else {"R_N": 0.002}) if with_sigma else None
        name = f"rec_{slot + 1:02d}"
        rec = make_recording(lat, np.round(u, 6), R, xy=xy, t_s=np.round(t, 5), sigma=sigma,
                             description="bias-extension test")
        write_recording(rec, outdir / name)
        key[name] = {"verdict": "none" if effect is None else effect.name,
                     "parameters": theta, "base": base, "lattice": lat.spec(),
                     "where": {} if effect is None else effect.where(lat)}
    merge_key(key_path, key)
    return key


def merge_key(key_path, key) -> None:
    """Merge ``key`` into the answer key file (the other generators' entries stay)."""
    if key_path:
        kp = Path(key_path)
        old = json.loads(kp.read_text()) if kp.exists() else {}
        old.update(key)
        kp.write_text(json.dumps(old, indent=1, sort_keys=True) + "\n")


def command_line(make_all, doc) -> None:
    """``python make_X.py [OUTDIR] [--key tests/concealed_key.json]`` of every generator here."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir", nargs="?", default=str(HERE))
    ap.add_argument("--key", default=str(HERE.parents[1] / "tests" / "concealed_key.json"))
    a = ap.parse_args()
    k = make_all(a.outdir, a.key)
    print(f"wrote {len(k)} recordings to {a.outdir}; answer key merged into {a.key}")


if __name__ == "__main__":
    command_line(make_all, __doc__)
