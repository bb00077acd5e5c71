"""Benchmark of offscreen rendering: a deformation history of the paper specimen, end to end.

Run: ``python benchmarks/render.py [--quick]``.  Each case runs in a fresh
subprocess (imports, GL start-up and simulation included, as a user's
``panto-mj render`` would) and writes into a temporary folder.  Columns:
source, frames, size, seconds to get the states (MuJoCo simulation, reference
solve or recording posing), seconds to draw and write (frames, montage,
animation), total wall time of the call, frames per second of the drawing,
GL backend.  Target (issue 5): 50 frames at 1280×720 of the specimen, from
``model.xml`` with simulation, ≤ 10 s on this machine's CPU renderer.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASES = [("model.xml", 50, (1280, 720), "gif"), ("reference", 50, (1280, 720), "gif"),
         ("recording", 50, (1280, 720), "gif"), ("model.xml", 50, (640, 360), "gif"),
         ("model.xml", 50, (1920, 1080), "gif"), ("model.xml", 200, (1280, 720), "png")]


def one(source, frames, w, h, fmt):
    import time
    t0 = time.perf_counter()
    from panto_mj.model.lattice import paper_specimen
    from panto_mj.viz.render import BEST_FIT, render_history
    with tempfile.TemporaryDirectory() as tmp:
        if source == "model.xml":
            from panto_mj.twin import generate, write_model
            src = str(write_model(generate(paper_specimen(), *BEST_FIT), Path(tmp) / "model.xml"))
        elif source == "reference":
            from panto_mj.model import build_model
            from panto_mj.solve.reference import solve_path
            src = solve_path(build_model(paper_specimen(), BEST_FIT), frames - 1, "riks")
        else:
            src = str(ROOT / "data" / "paper_like.csv")
        t1 = time.perf_counter()
        res = render_history(src, Path(tmp) / "out", frames=frames, size=(w, h), fmt=fmt)
        t2 = time.perf_counter()
    return {"source": source, "frames": len(res["frames"]), "size": f"{w}x{h}", "fmt": fmt,
            "prep_s": t1 - t0, "states_s": res["seconds"]["states"], "render_s": res["seconds"]["render"],
            "total_s": t2 - t0, "fps": len(res["frames"]) / res["seconds"]["render"], "backend": res["backend"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="only the target case")
    ap.add_argument("--child", nargs=5, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        s, f, w, h, fmt = args.child
        print(json.dumps(one(s, int(f), int(w), int(h), fmt)))
        return
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    rows = []
    for s, f, (w, h), fmt in CASES[:1] if args.quick else CASES:
        out = subprocess.run([sys.executable, __file__, "--child", s, str(f), str(w), str(h), fmt],
                             capture_output=True, text=True, env=env)
        if out.returncode:
            sys.exit(f"case {s} {f} {w}x{h} failed:\n{out.stderr}")
        rows.append(json.loads(out.stdout.strip().splitlines()[-1]))
        print(f"  done {s} {f} frames {w}x{h}", file=sys.stderr, flush=True)
    hdr = (f"{'source':>10} {'frames':>6} {'size':>9} {'fmt':>4} {'states s':>8} {'draw s':>7} "
           f"{'total s':>8} {'fps':>6}  backend")
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        print(f"{r['source']:>10} {r['frames']:>6} {r['size']:>9} {r['fmt']:>4} {r['states_s']:>8.2f} "
              f"{r['render_s']:>7.2f} {r['total_s']:>8.2f} {r['fps']:>6.1f}  {r['backend']}")
    print("states: simulation (model.xml), re-solve on the frame grid (reference) or posing (recording); "
          "draw: render + PNG frames + montage + animation; total: the whole call in a fresh process "
          "(imports, twin writing, GL start-up included)")


if __name__ == "__main__":
    main()
