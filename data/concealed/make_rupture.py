"""Write the concealed rupture recordings (rec_36 … ; fixed seeds; one command).

    python data/concealed/make_rupture.py [OUTDIR] [--key KEYFILE]

Only the issue-21 set rec_43–45, from the repository root: ``python -c "import sys;
sys.path.insert(0, 'data/concealed'); import make_rupture as m; m.make_all('data/concealed',
'tests/concealed_key.json', sets=(2,))"``.

Extends data/concealed/ with bias-extension tests of sheets that break:
pivot rupture on |ψ| and on torque, fiber rupture on axial strain and on
force, thresholds drawn from a Weibull law (each sheet breaks at its weakest
elements), on the specimen, 12×2 and 20×3, with and without positions,
monotonic and loading–unloading–reloading protocols, one case with a weak
pivot as well, and a ``none`` case whose force falls a long way, smoothly,
on coarse unloading steps (softening by unloading, not rupture).  A test
stops three samples after the sheet separates (no load left).

Noise, dropped samples and metadata follow make_concealed.py (names and
metadata reveal nothing).  Truths are not made the way the diagnosis fits
(reference path on a 40-point envelope grid, events located to 0.01 mm):

* monotonic protocols are run in **MuJoCo through the breaks**
  (:func:`panto_mj.twin.rupture.simulate_rupture`: connects switched off,
  springs zeroed, settled at every sample; events located to 1e-3 mm);
* protocols that unload (the twin's rupture run only pulls) by the
  reference rupture path at every sample (events located to 1e-6 mm),
  unloading branches solved on the broken sheet at each sample.

The answer key is merged into ``--key``: ``effects`` (names), ``verdict``
(the name, 'compound' or 'none'), ``parameters`` (the first broken
element's threshold as ``<pname>_1`` in the truth's criterion, e.g.
``psi_break_1`` rad, ``tau_break_1`` N·mm, ``eps_break_1``, ``f_break_1`` N,
and any other effect's), ``where`` (nodes/segments of the elements broken in
the first event), ``events`` (u and elements of every event), ``rupture``
(criterion, Weibull scale, modulus, seed).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
sys.path.insert(0, str(HERE))

from make_concealed import BASE, command_line, merge_key, pivot_track  # noqa: E402
from panto_mj.io.recording import make_recording, write_recording  # noqa: E402
from panto_mj.model.effects import LocalDefect  # noqa: E402
from panto_mj.model.effects.compose import compose  # noqa: E402
from panto_mj.model.lattice import Lattice, paper_specimen  # noqa: E402
from panto_mj.model.params import ModelSpec  # noqa: E402
from panto_mj.model.rupture import FiberRupture, PivotRupture  # noqa: E402

FIRST = 36
PNAME = {"angle": "psi_break", "torque": "tau_break", "strain": "eps_break", "force": "f_break"}


def mono(n, umax):
    return np.linspace(0.0, umax, n)


def load_unload(n, umax, back=0.4, frac=0.55):
    """Pull to frac·umax, back to back·(that), then on to umax (n samples in all)."""
    n1, n2 = int(0.45 * n), int(0.15 * n)
    u1 = np.linspace(0, frac * umax, n1)
    u2 = np.linspace(frac * umax, back * frac * umax, n2)[1:]
    u3 = np.linspace(back * frac * umax, umax, n - n1 - n2 + 1)[1:]
    return np.concatenate([u1, u2, u3])


def coarse_cycles(umax=12.0):
    """Two cycles with coarse unloading steps (0.6 mm): the force falls far and fast, but smoothly."""
    up = np.linspace(0, umax, 100)
    down = np.linspace(umax, 0.0, 21)[1:]
    return np.concatenate([up, down, up[1:], down])


LAT = {"paper": paper_specimen, "12x2": lambda: Lattice(12, 2, 13.0, 4), "20x3": lambda: Lattice(20, 3, 13.0, 4)}

# (rupture criterion or None, other effects, their parameters, lattice, u, positions?, sigma in JSON?)
CASES = [
    (PivotRupture("angle", 0.30, distribution="weibull", modulus=12.0, seed=11), [], {}, "paper", mono(220, 13.0),
     True, True),
    (FiberRupture("strain", 0.009, distribution="weibull", modulus=10.0, seed=3), [], {}, "paper",
     mono(200, 13.0), False, True),
    (FiberRupture("force", 0.45, distribution="weibull", modulus=8.0, seed=5), [], {}, "12x2",
     load_unload(220, 20.0, back=0.5, frac=0.85), True, True),
    (PivotRupture("torque", 0.55, distribution="weibull", modulus=10.0, seed=7), [], {}, "12x2",
     mono(200, 20.0), False, False),
    (PivotRupture("angle", 0.22, distribution="weibull", modulus=15.0, seed=2), [], {}, "20x3", mono(180, 30.0),
     True, True),
    (FiberRupture("strain", 0.009, distribution="weibull", modulus=10.0, seed=4), [LocalDefect(pivot=7)],
     {"defect_factor": 0.2}, "paper", mono(220, 13.0), True, True),
    (None, [], {}, "paper", coarse_cycles(), False, True),
]

# issue 21 (rec_43 …): the cases rupture campaigns are made of.  The specimen with tracked nodes whose two
# central pivots break together (one event, a two-pivot cascade at u = 8.15 mm that separates the sheet);
# a 12×2 sheet with Weibull-scattered |ψ| thresholds breaking in five events (pivots 21, 18, then 12 and 11
# together, 17, 19 between u = 18 and 25 mm; the sheet still carries load at 26 mm), once force only and
# once with tracked nodes (same sheet, own noise).
FIRST_2 = 43
CASES_2 = [
    (PivotRupture("angle", 0.30, distribution="weibull", modulus=12.0, seed=3), [], {}, "paper", mono(200, 13.0),
     True, True),
    (PivotRupture("angle", 0.34, distribution="weibull", modulus=10.0, seed=42), [], {}, "12x2",
     mono(220, 26.0), False, True),
    (PivotRupture("angle", 0.34, distribution="weibull", modulus=10.0, seed=42), [], {}, "12x2",
     mono(220, 26.0), True, True),
]
SETS = {1: (CASES, FIRST, 3607), 2: (CASES_2, FIRST_2, 3608)}


def _events(ev_list, lat):
    return [{"u_mm": round(float(ev.u_mm), 6), "elements": [
        {k: e[k] for k in ("kind", "index", "node", "segment", "threshold")} for e in ev.elements]}
        for ev in ev_list]


def _truth(crit, effects, theta, lat, u):
    """(R, main-node xy, events) at the samples."""
    from panto_mj.identify.rupture.forward import RuptureForward
    from panto_mj.solve.prediction import Prediction
    spec = ModelSpec(lat, u_max=float(np.max(u)), effects=compose(effects) + ([crit] if crit else []))
    th = {**theta, **({crit.pname: crit.threshold} if crit else {})}
    model = spec.build(th)
    if crit is None:
        from panto_mj.identify.forward import Forward
        probe = make_recording(lat, u, np.zeros_like(u))
        return Forward(probe, spec, max_points=10 ** 6).predict(th), []
    if np.all(np.diff(u) > 0):
        from panto_mj.twin.results import SimOptions
        from panto_mj.twin.rupture import simulate_rupture
        sim = simulate_rupture(model, SimOptions(lams=tuple(u[1:] / spec.u_max), u_max_mm=spec.u_max),
                               tol_mm=1e-3, stop_when_separated=False)
        if not sim.ok:
            raise RuntimeError(f"MuJoCo truth did not settle: {sim.message}")
        keep = [i for i, t in enumerate(sim.tags) if t == "step"]
        if len(keep) != len(u):
            raise RuntimeError(f"MuJoCo rows {len(keep)} ≠ samples {len(u)}")
        xy = np.asarray(sim.xy)[keep]
        # the twin's first row is recorded before its kinematics are computed (its xy are zeros): the
        # sample at u = 0 is the undeformed sheet
        xy[0] = model.main_positions(model.X0)
        return Prediction(np.asarray(sim.R, float)[keep], xy), _events(sim.events, lat)
    probe = make_recording(lat, u, np.zeros_like(u))
    f = RuptureForward(probe, spec, max_points=10 ** 6, tol_mm=1e-6)
    pred = f.predict(th)
    return pred, _events(f.last_path.events, lat)


def make_all(outdir, key_path=None, sets=(1, 2)):
    """Every set of rupture recordings (``sets``: 1 = rec_36–42, 2 = rec_43–45; each set its own seed and
    order, so a set is the same whether or not the others are made)."""
    key = {}
    for k in sets:
        cases, first, seed = SETS[k]
        key.update(make_set(outdir, cases, first, seed))
    merge_key(key_path, key)
    return key


def make_set(outdir, cases, first_no, seed):
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(cases))
    key = {}
    for slot, ci in enumerate(order):
        crit, effects, theta, latname, u, with_xy, with_sigma = cases[ci]
        lat = LAT[latname]()
        pred, events = _truth(crit, effects, {**BASE, **theta}, lat, u)
        loaded = np.flatnonzero(np.abs(pred.R) > 1e-6)
        if crit is not None and len(loaded) and loaded[-1] + 4 < len(u):
            # the sheet separated: the machine stops three samples later (a separated sheet's pieces hang
            # in soft modes that neither solver pins, so later positions would say nothing)
            n = loaded[-1] + 4
            u, pred = u[:n], type(pred)(pred.R[:n], pred.xy[:n])
        r = np.random.default_rng(seed + 17 * (slot + 1))
        R = pred.R + 0.002 * r.standard_normal(len(u))
        xy = None
        if with_xy:
            xy = np.round(pivot_track(pred.xy, lat, r), 5)
        R[r.random(len(u)) < 0.01] = np.nan
        R = np.round(R, 6)
        sigma = ({"R_N": 0.002, "xy_mm": 0.05} if with_xy else {"R_N": 0.002}) if with_sigma else None
        name = f"rec_{first_no + slot:02d}"
        rec = make_recording(lat, np.round(u, 6), R, xy=xy, sigma=sigma, description="bias-extension test")
        write_recording(rec, outdir / name)
        names = [e.name for e in effects] + ([crit.name] if crit else [])
        params = dict(theta)
        where = {"nodes": sorted({n for e in effects for n in e.where(lat)["nodes"]}),
                 "segments": [s for e in effects for s in e.where(lat)["segments"]]}
        if crit and events:
            first = events[0]["elements"]
            params[f"{PNAME[crit.criterion]}_1"] = first[0]["threshold"]
            for e in first:
                if e["kind"] == "pivot":
                    where["nodes"].append(e["node"])
                else:
                    where["segments"].append(e["segment"])
        key[name] = {"verdict": "none" if not names else (names[0] if len(names) == 1 else "compound"),
                     "effects": names, "labels": names, "parameters": params, "base": BASE,
                     "lattice": lat.spec(), "where": where, "sparse": False, "events": events,
                     "rupture": None if crit is None else {
                         "criterion": crit.criterion, "scale": crit.threshold, "distribution": crit.dist,
                         "modulus": crit.modulus, "seed": crit.seed,
                         "truth_solver": "mujoco" if np.all(np.diff(u) > 0) else "reference"}}
        print(f"  {name}: {names or 'none'} on {latname}, {len(events)} events", file=sys.stderr, flush=True)
    return key


if __name__ == "__main__":
    command_line(make_all, __doc__)
