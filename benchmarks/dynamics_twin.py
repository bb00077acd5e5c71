"""MuJoCo twin vs the Newmark reference in dynamics (issue 20): accuracy of R(t) and time at matched accuracy.

For each lattice and motion: the reference (``panto_mj.solve.dynamics.solve_dynamic``) at s and 2s
substeps per table row, Richardson-extrapolated (Newmark is second order) as the "truth"; the
reference's own error at s substeps is |R_s − truth|; MuJoCo (``panto_mj.twin.dynamic``) at the
default courant 0.4 and at 0.9.  Errors are max |ΔR| / max |R|.  Times are wall seconds of the time
stepping (MuJoCo: the stepping loop after the model is compiled; the time-step choice from the
spectrum is listed separately; reference: the whole solve_dynamic call).

    python benchmarks/dynamics_twin.py                    # specimen and 20x3, ramp and harmonic
    python benchmarks/dynamics_twin.py --cases 60x10 --duration 0.01

Also prints the 10 lowest frequencies' largest relative difference (MuJoCo's mj_fullM and twin
stiffness against ``panto_mj.solve.modes``) for the cases up to 20x3.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from panto_mj.model.assembly import Stiffness, build_model
from panto_mj.model.dynamic import with_dynamics
from panto_mj.model.inertia import SPECIMEN_INERTIA, Damping
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.motion import harmonic, ramp_and_hold
from panto_mj.solve.dynamics import solve_dynamic
from panto_mj.twin.dynamic import DynamicTwin, DynTwinOptions, simulate_dynamic, twin_modes
from panto_mj.twin.inertia import dynamic_spec
from panto_mj.twin.read import read_twin

CASES = {"spec": paper_specimen, "20x3": lambda: Lattice(20, 3, 13.0, 4), "60x10": lambda: Lattice(60, 10, 13.0, 4)}
DAMPING = Damping(50.0, 1e-5)


def motions(duration):
    return {"ramp": ramp_and_hold(1.0, duration / 4, 3 * duration / 4, 1e-4),
            "harmonic": harmonic(0.5, 100.0, duration, 1e-4)}


def run(case, duration, substeps, courants, kinds):
    lat = CASES[case]()
    model = build_model(lat, Stiffness(6.5, 2.0, 2.2))
    md = with_dynamics(model, SPECIMEN_INERTIA, DAMPING)
    t0 = time.perf_counter()
    m = dynamic_spec(model, SPECIMEN_INERTIA, DAMPING).compile()
    t_build = time.perf_counter() - t0
    t0 = time.perf_counter()
    h = DynamicTwin(m).h_max
    t_spec = time.perf_counter() - t0
    rows = []
    freq = None
    if lat.n_nodes < 1500:
        from panto_mj.solve.modes import modes
        f_mj, _ = twin_modes(m, 10, read_twin(m).grip_dof)
        f_ref = modes(md, 10).frequencies_Hz
        freq = float(np.max(np.abs(f_mj / f_ref - 1)))
    for kind in kinds:
        mot = motions(duration)[kind]
        t0 = time.perf_counter()
        ra = solve_dynamic(md, mot, substeps=substeps)
        ta = time.perf_counter() - t0
        t0 = time.perf_counter()
        rb = solve_dynamic(md, mot, substeps=2 * substeps)
        tb = time.perf_counter() - t0
        truth = rb.R_N + (rb.R_N - ra.R_N) / 3
        Rm = float(np.max(np.abs(truth)))
        rows.append((case, kind, f"reference s={substeps}", float(np.max(np.abs(ra.R_N - truth))) / Rm, ta, ""))
        rows.append((case, kind, f"reference s={2 * substeps}", float(np.max(np.abs(rb.R_N - ra.R_N))) / Rm / 3,
                     tb, "(error estimate: s-difference/3)"))
        for c in courants:
            res = simulate_dynamic(m, mot, DynTwinOptions(courant=c, timestep_s=h * c / 0.4))
            err = float(np.max(np.abs(res.R_N - truth))) / Rm
            bal = float(np.max(np.abs(res.balance)) / max(np.max(np.abs(res.work)), 1e-300))
            rows.append((case, kind, f"MuJoCo c={c:g}", err, res.seconds,
                         f"{res.steps} steps, h={res.timestep_s:.2e} s, balance {bal:.1e} of W"))
    return rows, dict(case=case, nv=m.nv, build=t_build, spectrum=t_spec, h=h, freq=freq)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", default="spec,20x3")
    ap.add_argument("--kinds", default="ramp,harmonic")
    ap.add_argument("--duration", type=float, default=0.04, help="motion duration, s (default 0.04)")
    ap.add_argument("--substeps", type=int, default=4, help="reference substeps per 1e-4 s row (and twice)")
    ap.add_argument("--courant", default="0.4,0.9")
    a = ap.parse_args()
    courants = [float(c) for c in a.courant.split(",")]
    allrows, infos = [], []
    for case in a.cases.split(","):
        rows, info = run(case, a.duration, a.substeps, courants, a.kinds.split(","))
        allrows += rows
        infos.append(info)
        for r in rows:
            print(f"{r[0]:>6} {r[1]:>8} {r[2]:>16}  err {r[3]:.2e}  {r[4]:8.2f} s  {r[5]}", flush=True)
    print("\n| case | motion | solver | max abs(ΔR)/max abs(R) | time (s) | notes |")
    print("|---|---|---|---|---|---|")
    for r in allrows:
        print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.1e} | {r[4]:.2f} | {r[5]} |")
    print("\n| case | MuJoCo dofs | build (s) | step from spectrum (s) | h at c=0.4 (s) | 10 lowest f: max rel. diff |")
    print("|---|---|---|---|---|---|")
    for i in infos:
        fr = "—" if i["freq"] is None else f"{i['freq']:.1e}"
        print(f"| {i['case']} | {i['nv']} | {i['build']:.2f} | {i['spectrum']:.2f} | {i['h']:.2e} | {fr} |")


if __name__ == "__main__":
    main()
