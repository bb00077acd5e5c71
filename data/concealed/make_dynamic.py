"""Write the concealed dynamic recordings (rec_46 … ; fixed seeds; one command).

    python data/concealed/make_dynamic.py [OUTDIR] [--key KEYFILE]

Issue 20, item 8.  Extends data/concealed/ with dynamic tests (``specimen.mass``
set, ``t_s`` the time of every sample): a small sheet pulled by a fast
ramp-and-hold of its grip (a few mm in 2–3 ms, then held), sampled every
0.1 ms, so the reaction rings at the sheet's lowest in-plane modes (≈ 1 kHz)
and decays through the damping α, β and whatever effect the sheet has: none,
pivot friction, pivot viscosity, a weak pivot.  Small lattices (4×1, 6×1 with
two links per segment) keep a diagnosis to minutes.

**The truth is made by the MuJoCo twin** (:func:`panto_mj.twin.dynamic.simulate_dynamic`
on :func:`panto_mj.twin.inertia.dynamic_spec`), not by the fit's forward model
(the reference Newmark integrator, :mod:`panto_mj.solve.dynamics`): another
integrator (MuJoCo's semi-implicit ``implicitfast``, the step from the twin's
spectrum tightened to 3 kHz accuracy), another inertia (bodies with explicit
``inertial`` and midpoint bodies), α applied as MuJoCo's own mass matrix times
the velocity, β as joint/tendon damping, and the effects in MuJoCo's own forms:
pivot friction is tendon ``frictionloss`` (MuJoCo's regularised dry friction,
no stick spring: not the reference's stiff Prandtl element), pivot viscosity
a tendon ``damping`` on the exact rate (the reference takes backward-Euler
increments).  On the base model the two agree to ≤ 5e-5 N (0.25 σ); with an
effect they differ by as much as the two laws do (up to 0.02 N for friction),
as a real sheet would differ from either.

Noise: force σ 2e-4 N (about 5e-4 of max |R|); on some cases the pivots are
tracked (σ 0.01 mm, a high-speed camera), on some the σ is not in the JSON;
names and metadata reveal nothing.  The answer key is merged into ``--key``
as for the other sets (``verdict``, ``effects``, ``parameters``, ``base``,
``lattice``, ``where``) with ``dynamic`` (mass, α, β, motion, truth solver).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
sys.path.insert(0, str(HERE))

from make_concealed import BASE, command_line, merge_key  # noqa: E402
from panto_mj.io.recording import make_recording, write_recording  # noqa: E402
from panto_mj.model.effects import LocalDefect, PivotFriction, PivotViscosity  # noqa: E402
from panto_mj.model.inertia import SPECIMEN_INERTIA, Damping  # noqa: E402
from panto_mj.model.lattice import Lattice  # noqa: E402
from panto_mj.model.motion import ramp_and_hold  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402

FIRST = 46
SIGMA_R = 2e-4      # N
SIGMA_XY = 0.01     # mm
LAT = {"4x1": lambda: Lattice(4, 1, 10.0, 2), "6x1": lambda: Lattice(6, 1, 10.0, 2)}

# (effect, its parameters, lattice, (u_max mm, t_ramp s, t_hold s), (α 1/s, β s), positions, σ in JSON)
CASES = [
    (None, {}, "4x1", (3.0, 0.003, 0.003), (300.0, 1e-5), False, True),
    (None, {}, "6x1", (2.5, 0.002, 0.003), (200.0, 2e-5), True, True),
    (None, {}, "4x1", (2.0, 0.0015, 0.0035), (500.0, 5e-6), False, False),
    (PivotFriction(), {"tau_f": 0.01}, "4x1", (3.0, 0.003, 0.003), (300.0, 1e-5), False, True),
    (PivotFriction(), {"tau_f": 0.005}, "6x1", (2.5, 0.002, 0.003), (200.0, 2e-5), False, False),
    (PivotViscosity(), {"c_visc": 0.0003}, "4x1", (3.0, 0.003, 0.003), (300.0, 1e-5), False, True),
    (PivotViscosity(), {"c_visc": 0.0002}, "6x1", (2.5, 0.002, 0.003), (200.0, 2e-5), True, True),
    (LocalDefect(pivot=8), {"defect_factor": 0.3}, "6x1", (2.5, 0.002, 0.003), (200.0, 2e-5), True, True),
]


def twin_truth(effect, theta, lat, motion, alpha, beta):
    """R (N) and main-node positions (mm) at the motion's times, from the MuJoCo twin's dynamics."""
    from panto_mj.twin.dynamic import DynTwinOptions, simulate_dynamic
    from panto_mj.twin.inertia import dynamic_spec
    spec = ModelSpec(lat, u_max=float(np.max(motion.u_mm)), effects=[] if effect is None else [effect])
    mj = dynamic_spec(spec.build(theta), SPECIMEN_INERTIA, Damping(alpha, beta)).compile()
    res = simulate_dynamic(mj, motion, DynTwinOptions(accuracy_omega=2 * np.pi * 3000.0))
    if not res.ok:
        raise RuntimeError(f"MuJoCo truth failed: {res.message}")
    return np.asarray(res.R_N, float), np.asarray(res.xy, float)


def make_all(outdir, key_path=None, seed=2046):
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    order = np.random.default_rng(seed).permutation(len(CASES))
    key = {}
    for slot, ci in enumerate(order):
        effect, theta, latname, (umax, t_ramp, t_hold), (alpha, beta), with_xy, with_sigma = CASES[ci]
        lat = LAT[latname]()
        motion = ramp_and_hold(umax, t_ramp, t_hold, 1e-4)
        R, xy_true = twin_truth(effect, {**BASE, **theta}, lat, motion, alpha, beta)
        r = np.random.default_rng(seed + 17 * (slot + 1))
        R = np.round(R + SIGMA_R * r.standard_normal(len(R)), 7)
        xy = None
        if with_xy:
            xy = np.full_like(xy_true, np.nan)
            piv = lat.pivots
            xy[:, piv] = np.round(xy_true[:, piv] + SIGMA_XY * r.standard_normal((len(R), len(piv), 2)), 5)
        sigma = ({"R_N": SIGMA_R, "xy_mm": SIGMA_XY} if with_xy else {"R_N": SIGMA_R}) if with_sigma else None
        name = f"rec_{FIRST + slot:02d}"
        rec = make_recording(lat, np.round(motion.u_mm, 7), R, xy=xy, t_s=np.round(motion.t_s, 7), sigma=sigma,
                             description="bias-extension test", mass=SPECIMEN_INERTIA)
        write_recording(rec, outdir / name)
        key[name] = {"verdict": "none" if effect is None else effect.name,
                     "effects": [] if effect is None else [effect.name],
                     "parameters": theta, "base": BASE, "lattice": lat.spec(),
                     "where": {} if effect is None else effect.where(lat),
                     "dynamic": {"mass": SPECIMEN_INERTIA.to_json(), "alpha_per_s": alpha, "beta_s": beta,
                                 "motion": {"protocol": "ramp-and-hold", "u_max_mm": umax, "t_ramp_s": t_ramp,
                                            "t_hold_s": t_hold, "dt_s": 1e-4},
                                 "truth_solver": "mujoco"}}
    merge_key(key_path, key)
    return key


if __name__ == "__main__":
    command_line(make_all, __doc__)
