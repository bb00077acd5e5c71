"""Scaling study of the twin and the executors, measured in one run; prints tables.

    python benchmarks/scaling.py [--sizes 6x1,20x3,60x10,120x20] [--points 10] [--sweep 100] [--skip-dask]

For each lattice (p = 13 mm, 4 links per segment, a = 6.5 N/mm, b = 2.0 N·mm,
s = 2.2 N·mm), in a fresh subprocess so that its peak memory is its own:

* building the MjSpec (``generate``), compiling it, writing the MJCF
  (``write_model``: compile + full-precision XML) and loading it back
  (``read_twin``: first load from the .mjb cache that ``write_model`` seeds;
  a cold parse of the XML is timed apart when ``--cold`` is given);
* the reference path (``solve_path(model, points, 'newton')``) and the
  quasi-static MuJoCo run at 1e-6 N (``simulate``: stepping, and the
  Simulator set-up apart), with the largest reaction error relative to R(λ=1);
* the peak resident memory of the subprocess (MiB).

Then the fitted growth exponents (time ∝ nv^k, least squares over the
lattices), and the throughput of a ``--sweep``-point grid (``panto-mj
sweep``'s engine) on 2 local processes vs a 2-worker ``LocalCluster``, and of
``simulate_batch`` (mujoco.rollout) vs sequential runs of 16 stiffness sets
(paper specimen and 20×3).
Times are wall-clock seconds of this machine in this run (CPU time in
brackets where other jobs share the cores).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
ROOT = _HERE.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

ABS = (6.5, 2.0, 2.2)


def one_lattice(nx, ny, points, cold):
    """Runs in a subprocess: every time of one lattice, as a JSON line on stdout."""
    import resource

    import mujoco

    from panto_mj.model.lattice import Lattice
    from panto_mj.solve.reference import solve_path
    from panto_mj.twin.calibrate import twin_to_model
    from panto_mj.twin.files import write_model
    from panto_mj.twin.quasistatic import SimOptions, Simulator, simulate
    from panto_mj.twin.read import read_twin
    from panto_mj.twin.spec import generate

    out = {"lattice": f"{nx}x{ny}"}

    def timed(key, fn):
        t, c = time.perf_counter(), time.process_time()
        r = fn()
        out[key], out[key + "_cpu"] = time.perf_counter() - t, time.process_time() - c
        return r

    lat = Lattice(nx, ny, 13.0, 4)
    spec = timed("build_s", lambda: generate(lat, *ABS))
    m = timed("compile_s", spec.compile)
    out["nv"], out["nbody"], out["ntendon"], out["neq"] = int(m.nv), int(m.nbody), int(m.ntendon), int(m.neq)
    with tempfile.TemporaryDirectory() as d:
        os.environ["PANTO_MJ_CACHE"] = str(Path(d) / "cache")
        path = Path(d) / "model.xml"
        timed("write_s", lambda: write_model(spec, path))
        tw = timed("load_s", lambda: read_twin(path))
        if cold:
            timed("parse_s", lambda: mujoco.MjModel.from_xml_path(str(path)))
    model, _ = twin_to_model(tw)
    ref = timed("ref_s", lambda: solve_path(model, points, "newton"))
    timed("sim_setup_s", lambda: Simulator(tw, SimOptions(points=points)))
    res = timed("sim_total_s", lambda: simulate(tw, SimOptions(points=points)))
    out["sim_s"], out["steps"], out["status"] = res.wall_s, int(res.steps), res.status.value
    out["R_err"] = float(np.max(np.abs(res.R - ref.R[1:])) / abs(ref.R[-1]))
    out["ref_loops"] = int(np.sum(ref.iterations))
    out["peak_MiB"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps(out), flush=True)


def slope(x, y):
    x, y = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    return float(np.polyfit(x, y, 1)[0]) if len(x) >= 2 else float("nan")


def table(head, rows):
    w = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    print("  ".join(h.rjust(n) for h, n in zip(head, w)))
    for r in rows:
        print("  ".join(v.rjust(n) for v, n in zip(r, w)))


def sweep_throughput(n_points):
    import distributed

    from panto_mj.identify.grid import expand, run_grid
    from panto_mj.parallel import DaskExecutor, LocalExecutor
    s_vals = list(np.geomspace(0.5, 8.0, n_points // 4))
    grid = expand([(6, 1)], {"a": [3.0, 6.5], "b": [1.0, 2.0], "s": s_vals}, points=10)
    rows, tabs = [], {}
    for label, make in (("1 process", lambda: LocalExecutor(1)), ("2 local processes", lambda: LocalExecutor(2))):
        ex = make()
        t = time.perf_counter()
        res = run_grid(grid, ex)
        rows.append((label, len(grid), time.perf_counter() - t))
        tabs[label] = res.rows
    t = time.perf_counter()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c, \
            DaskExecutor(c) as ex:
        t_up = time.perf_counter() - t
        t = time.perf_counter()
        res = run_grid(grid, ex)
        rows.append((f"LocalCluster 2 workers (+{t_up:.1f} s start)", len(grid), time.perf_counter() - t))
        tabs["dask"] = res.rows
    same = all(tabs[k] == tabs["1 process"] for k in tabs)
    return rows, same


def batch_throughput(nset=16, points=10, lattice=None):
    from panto_mj.model.lattice import paper_specimen
    from panto_mj.twin.batch import scaled_twin, simulate_batch
    from panto_mj.twin.quasistatic import SimOptions, simulate
    from panto_mj.twin.read import read_twin
    from panto_mj.twin.spec import generate
    tw = read_twin(generate(lattice or paper_specimen(), *ABS))
    sets = [(6.5 * f, 2.0, 2.2 * g) for f in (0.5, 1.0, 1.5, 2.0) for g in (0.25, 0.5, 1.0, 2.0)][:nset]
    opt = SimOptions(points=points)
    t = time.perf_counter()
    seq = [simulate(scaled_twin(tw, s), opt) for s in sets]
    t_seq = time.perf_counter() - t
    t = time.perf_counter()
    b = simulate_batch(tw, sets, opt)
    t_b = time.perf_counter() - t
    ok = np.array([r.status.value == "settled" for r in seq]) & b.settled.all(axis=1)
    Rs = np.array([r.R for r in seq])
    err = float(np.max(np.abs(b.R[ok] - Rs[ok]) / np.abs(Rs[ok, -1:]))) if ok.any() else float("nan")
    return [("sequential simulate", nset, t_seq, sum(r.steps for r in seq)),
            (f"simulate_batch (rollout, {b.threads} threads)", nset, t_b, int(b.steps.sum()))], err, int(ok.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="6x1,20x3,60x10,120x20")
    ap.add_argument("--points", type=int, default=10, help="load points of each path (default 10)")
    ap.add_argument("--sweep", type=int, default=100, help="points of the sweep throughput test (default 100)")
    ap.add_argument("--skip-dask", action="store_true", help="no sweep/batch throughput part")
    ap.add_argument("--cold", action="store_true", help="also time a cold XML parse of every lattice")
    ap.add_argument("--json", default=None, help="write the lattice rows here")
    ap.add_argument("--one", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.one:
        nx, ny = (int(v) for v in args.one.split("x"))
        return one_lattice(nx, ny, args.points, args.cold)
    rows = []
    for size in args.sizes.split(","):
        cmd = [sys.executable, __file__, "--one", size, "--points", str(args.points)] + (["--cold"] if args.cold else [])
        p = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
        if p.returncode:
            print(f"{size}: failed ({p.stderr.strip().splitlines()[-1] if p.stderr.strip() else p.returncode})",
                  file=sys.stderr)
            continue
        r = json.loads(p.stdout.strip().splitlines()[-1])
        rows.append(r)
        print(f"{size}: nv {r['nv']}, build {r['build_s']:.2f} s, compile {r['compile_s']:.2f} s, ref "
              f"{r['ref_s']:.2f} s, mujoco {r['sim_s']:.2f} s", file=sys.stderr, flush=True)
    pts = args.points
    print(f"\nTwin generation, loading and {pts}-point quasi-static paths (wall s, [CPU s]); "
          f"a = 6.5 N/mm, b = 2 N·mm, s = 2.2 N·mm")
    fmt = lambda r, k: f"{r[k]:.2f} [{r[k + '_cpu']:.2f}]"
    for r in rows:   # generate + load: what `panto-mj generate` and a first read_twin of its file cost
        r["genload_s"] = r["build_s"] + r["write_s"] + r["load_s"]
        r["genload_s_cpu"] = r["build_s_cpu"] + r["write_s_cpu"] + r["load_s_cpu"]
    table(["lattice", "nv", "bodies", "build", "compile", "write", "load", "gen+load", "ref/pt", "mujoco/pt",
           "setup", "ratio", "ratio CPU", "steps", "R err", "peak MiB"],
          [[r["lattice"], str(r["nv"]), str(r["nbody"]), fmt(r, "build_s"), fmt(r, "compile_s"), fmt(r, "write_s"),
            fmt(r, "load_s"), fmt(r, "genload_s"), f"{r['ref_s'] / pts:.3f}", f"{r['sim_s'] / pts:.3f}",
            f"{r['sim_setup_s']:.2f}", f"{r['sim_s'] / r['ref_s']:.2f}",
            f"{r['sim_total_s_cpu'] / r['ref_s_cpu']:.2f}", str(r["steps"]), f"{r['R_err']:.1e}",
            f"{r['peak_MiB']:.0f}"]
           for r in rows])
    print("write = compile + MjSpec.to_file + full-precision rewrite (one compile); load = read_twin of the "
          "file (from the .mjb cache write seeds); ratio = MuJoCo stepping / reference Newton (wall; CPU with "
          "the Simulator set-up)")
    if len(rows) >= 2:
        nv = [r["nv"] for r in rows]
        print("\nfitted exponents k of CPU time ∝ nv^k over these lattices:")
        table(["quantity", "k"], [[q, f"{slope(nv, [max(r[q + '_cpu'], 1e-4) for r in rows]):.2f}"]
                                  for q in ("build_s", "compile_s", "write_s", "load_s", "genload_s", "ref_s",
                                            "sim_total_s")]
              + [["mujoco stepping (wall)", f"{slope(nv, [r['sim_s'] for r in rows]):.2f}"],
                 ["peak memory", f"{slope(nv, [r['peak_MiB'] for r in rows]):.2f}"]])
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))
    if args.skip_dask:
        return 0
    srows, same = sweep_throughput(args.sweep)
    print(f"\n{args.sweep}-point sweep (6x1, 10 Newton points each; identical tables: {same})")
    table(["executor", "points", "s", "points/s"], [[a, str(n), f"{t:.2f}", f"{n / t:.1f}"] for a, n, t in srows])
    from panto_mj.model.lattice import Lattice
    for name, lat in (("paper specimen", None), ("20x3", Lattice(20, 3, 13.0, 4))):
        brows, err, nok = batch_throughput(lattice=lat)
        print(f"\nbatch MuJoCo runs, {name}, 16 stiffness sets x 10 points "
              f"(max |ΔR|/R(1) vs sequential over the {nok} sets both settled: {err:.1e})")
        table(["run", "sets", "s", "curves/s", "steps"],
              [[a, str(n), f"{t:.2f}", f"{n / t:.2f}", str(st)] for a, n, t, st in brows])
    return 0


if __name__ == "__main__":
    sys.exit(main())
