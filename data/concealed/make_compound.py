"""Write the compound, sparse and extra `none` concealed recordings (rec_21 … ; fixed seeds; one command).

    python data/concealed/make_compound.py [OUTDIR] [--key KEYFILE]

Extends data/concealed/ (made by make_concealed.py, whose protocols it
reuses) with

* recordings carrying **two effects at once** (nine different pairs of the
  library's effects, one of them one effect at two places), on both lattice
  sizes, on every protocol, with and without positions;
* **sparse digitised-like curves**: 30–60 force samples at slightly
  irregular u, rounded as a digitiser would, no t_s, no σ, no positions;
* more **none** cases on the protocols the first set lacked.

Noise, dropped samples and metadata follow make_concealed.py (names and
metadata reveal nothing).  The answer key is merged into ``--key``
(``effects``: the set of effect names, ``verdict``: 'none' or 'compound' or
the single effect's name, ``sparse`` for digitised-like curves).

Truths are not made the way the diagnosis fits (reference solver on a
16-point grid per side, cubic interpolation, one implicit step per sample):
history and rate effects are integrated with 8 implicit sub-steps per
sample interval; elastic effects the MuJoCo twin expresses are simulated in
MuJoCo; other elastic ones are solved by arc-length continuation through
every sample value (or Newton continuation into compression).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
sys.path.insert(0, str(HERE))

from make_concealed import (BASE, command_line, cycle, into_compression, merge_key, pivot_track, monotonic,  # noqa: E402
                            two_cycles, two_speeds)
from panto_mj.io.recording import make_recording, write_recording  # noqa: E402
from panto_mj.model.effects import (AxialNonlinearity, GripCompliance, LocalDefect, PivotCompliance,  # noqa: E402
                                    PivotFriction, PivotPlasticity, PivotViscosity, ShearNonlinearity)
from panto_mj.model.effects.compose import compose  # noqa: E402
from panto_mj.model.lattice import Lattice, paper_specimen  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402

FIRST = 21


def sparse(n, umax=12.0, u0=0.3, seed=0):
    """Digitised-like u: n points, spacing jittered by ±5 %, no time."""
    r = np.random.default_rng(seed)
    du = np.full(n - 1, (umax - u0) / (n - 1)) * (1 + 0.05 * r.uniform(-1, 1, n - 1))
    u = u0 + np.concatenate([[0.0], np.cumsum(du)])
    return u * (umax - u0) / (u[-1] - u0) + u0 * (1 - (umax - u0) / (u[-1] - u0)), None


# (effects, parameters, lattice, protocol, positions?, sigma in JSON?, sparse?)
CASES = [
    ([PivotViscosity(), PivotPlasticity()], {"c_visc": 2.0, "psi_y": 0.2}, "paper", cycle(dt=1.0), True, True, False),
    ([LocalDefect(pivot=4), PivotFriction()], {"defect_factor": 0.15, "tau_f": 0.02}, "paper", two_speeds(), True,
     False, False),
    ([GripCompliance(), ShearNonlinearity()], {"k_grip": 0.5, "kappa_shear": 4.0}, "10x2", monotonic(120), True,
     True, False),
    ([PivotFriction(), ShearNonlinearity()], {"tau_f": 0.03, "kappa_shear": 5.0}, "paper", two_cycles(), False,
     False, False),
    ([GripCompliance(), LocalDefect(segment=(4, 6))], {"k_grip": 1.0, "defect_factor": 0.2}, "paper", monotonic(),
     True, True, False),
    ([PivotViscosity(), GripCompliance()], {"c_visc": 1.5, "k_grip": 0.5}, "10x2", two_speeds(40), True, True,
     False),
    ([PivotPlasticity(), PivotCompliance()], {"psi_y": 0.25, "k_pivot": 0.15}, "paper", cycle(dt=1.0, hold=0), True,
     True, False),
    ([AxialNonlinearity(), LocalDefect(pivot=8)], {"k2_axial": 10.0, "defect_factor": 0.15}, "paper",
     into_compression(), True, False, False),
    ([LocalDefect(pivot=6), LocalDefect(pivot=19)], {"defect_factor": 0.15, "defect_factor_2": 0.2}, "10x2",
     monotonic(120), True, True, False),
    ([PivotFriction()], {"tau_f": 0.03}, "paper", sparse(40, seed=1), False, False, True),
    ([PivotFriction(), ShearNonlinearity()], {"tau_f": 0.03, "kappa_shear": 5.0}, "paper", sparse(52, seed=2), False,
     False, True),
    ([], {}, "paper", sparse(34, seed=3), False, False, True),
    ([], {}, "10x2", cycle(60, 10), True, True, False),
    ([], {}, "paper", two_cycles(), False, False, False),
    ([], {}, "paper", into_compression(), True, False, False),
]

MUJOCO_TRUTH = ("grip_compliance", "local_defect", "shear_nonlinearity")


def _truth(effects, theta, lat, u, t):
    from panto_mj.identify.forward import Forward
    from panto_mj.solve.history import solve_history
    from panto_mj.solve.prediction import Prediction
    from panto_mj.solve.reference import solve_path
    spec = ModelSpec(lat, u_max=float(np.max(np.abs(u))), effects=compose(effects))
    model = spec.build(theta)
    probe = make_recording(lat, u, np.zeros_like(u), t_s=t)
    if spec.stateful:
        return solve_history(model, probe, substeps=8)
    if effects and all(e.name in MUJOCO_TRUTH for e in effects) and np.all(u >= 0):
        from panto_mj.twin import model_to_spec
        from panto_mj.twin.quasistatic import SimStatus, simulate
        sim = simulate(model_to_spec(model), lams=tuple(u / spec.u_max), u_max_mm=spec.u_max)
        if sim.status is SimStatus.SETTLED:
            return Prediction(np.asarray(sim.R, float), sim.main_xy)
    if np.any(u < 0):
        return Forward(probe, spec, max_points=10**6).predict(theta)
    lam = np.unique(u[u > 0]) / spec.u_max
    res = solve_path(model, lams=np.concatenate([[0.0], lam]), method="riks", raise_on_failure=True)
    idx = np.searchsorted(np.concatenate([[0.0], lam]), u / spec.u_max)
    return Prediction(res.R[idx], res.main_xy[idx])


def make_all(outdir, key_path=None, seed=4051):
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(CASES))
    key = {}
    for slot, ci in enumerate(order):
        effects, theta, latname, (u, t), with_xy, with_sigma, is_sparse = CASES[ci]
        lat = paper_specimen() if latname == "paper" else Lattice(10, 2, 13.0, 4)
        base = {**BASE, "a": 1.0} if any(isinstance(e, AxialNonlinearity) for e in effects) else BASE
        pred = _truth(effects, {**base, **theta}, lat, u, t)
        r = np.random.default_rng(seed + 17 * (slot + 1))
        sR = 0.004 if is_sparse else 0.002
        R = pred.R + sR * r.standard_normal(len(u))
        xy = None
        if with_xy:
            xy = np.round(pivot_track(pred.xy, lat, r), 5)
        if not is_sparse:
            R[r.random(len(u)) < 0.01] = np.nan
        R = np.round(R, 3 if is_sparse else 6)
        sigma = ({"R_N": 0.002, "xy_mm": 0.05} if with_xy else {"R_N": 0.002}) if with_sigma else None
        name = f"rec_{FIRST + slot:02d}"
        rec = make_recording(lat, np.round(u, 3 if is_sparse else 6), R, xy=xy,
                             t_s=None if t is None else np.round(t, 5), sigma=sigma, description="bias-extension test")
        write_recording(rec, outdir / name)
        names = [e.name for e in effects]
        where = {"nodes": sorted({n for e in effects for n in e.where(lat)["nodes"]}),
                 "segments": [s for e in effects for s in e.where(lat)["segments"]]}
        key[name] = {"verdict": "none" if not names else (names[0] if len(names) == 1 else "compound"),
                     "effects": names, "labels": [e.label() for e in effects], "parameters": theta, "base": base,
                     "lattice": lat.spec(), "where": where, "sparse": is_sparse}
        print(f"  {name}", file=sys.stderr, flush=True)
    merge_key(key_path, key)
    return key


if __name__ == "__main__":
    command_line(make_all, __doc__)
