"""Benchmark of the reference solver: size, dofs, points, Newton loops, time, peak memory.

Run: ``python benchmarks/reference.py [--quick]``.  Prints one table, measured
in this run, and the fitted growth exponent of the cost per Newton loop
with the number of dofs.  Each case runs in a fresh subprocess so that its
peak memory (ru_maxrss) is its own.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys

import numpy as np

CASES = [((6, 1), 50), ((20, 3), 20), ((60, 10), 20), ((120, 20), 20)]


def one(nx, ny, points, method):
    import resource
    import time

    from panto_mj.model.lattice import Lattice
    from panto_mj.model import build_model
    from panto_mj.solve.reference import solve_path

    model = build_model(Lattice(nx, ny, 13.0, 4), (6.5, 2.0, 2.2))
    solve_path(build_model(Lattice(2, 1, 13.0, 4)), 2)          # warm-up (imports, caches)
    t0 = time.perf_counter()
    res = solve_path(model, points, method)
    dt = time.perf_counter() - t0
    loops = int(res.iterations.sum()) + sum(s.iterations for s in res.trace.log) * (method == "riks")
    return {"size": f"{nx}x{ny}", "dofs": model.n, "points": points, "method": method, "loops": loops,
            "seconds": dt, "s_per_point": dt / points, "s_per_loop": dt / max(loops, 1),
            "peak_MiB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, "status": res.status.value,
            "R1_N": float(res.R[-1])}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="skip the 120x20 lattice")
    ap.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        nx, ny, pts, method = args.child
        print(json.dumps(one(int(nx), int(ny), int(pts), method)))
        return
    rows = []
    for (nx, ny), pts in CASES[:3] if args.quick else CASES:
        for method in ("newton", "riks"):
            out = subprocess.run([sys.executable, __file__, "--child", str(nx), str(ny), str(pts), method],
                                 capture_output=True, text=True, check=True)
            rows.append(json.loads(out.stdout))
            print(f"  done {rows[-1]['size']} {method}", file=sys.stderr, flush=True)
    hdr = f"{'lattice':>8} {'dofs':>6} {'points':>6} {'method':>6} {'loops':>6} {'wall s':>8} {'s/point':>8} {'ms/loop':>8} {'peak MiB':>9}  R(1) N"
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        print(f"{r['size']:>8} {r['dofs']:>6} {r['points']:>6} {r['method']:>6} {r['loops']:>6} "
              f"{r['seconds']:8.3f} {r['s_per_point']:8.4f} {1e3 * r['s_per_loop']:8.2f} {r['peak_MiB']:9.0f}  {r['R1_N']:.6f}")
    newt = [r for r in rows if r["method"] == "newton" and r["dofs"] > 500]
    if len(newt) >= 2:
        k = np.polyfit(np.log([r["dofs"] for r in newt]), np.log([r["s_per_loop"] for r in newt]), 1)[0]
        print(f"\ncost per Newton loop grows like N^{k:.2f} over {newt[0]['dofs']}..{newt[-1]['dofs']} dofs "
              "(target: ≤ N^1.3)")
        a, b = newt[-2], newt[-1]
        k2 = np.log(b["s_per_loop"] / a["s_per_loop"]) / np.log(b["dofs"] / a["dofs"])
        print(f"between the two largest ({a['dofs']} and {b['dofs']} dofs): N^{k2:.2f}")


if __name__ == "__main__":
    main()
