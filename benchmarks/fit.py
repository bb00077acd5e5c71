"""Fit of data/paper_like.csv with each forward model: solves, wall time, a, b, s.

    python benchmarks/fit.py [--recording data/paper_like.csv] [--json out.json]

Rows: ``reference`` (panto_mj.identify.forward.Forward, the Newton solver) and
``mujoco`` (panto_mj.identify.mujoco_forward.MujocoForward, the quasi-static MuJoCo
twin compiled once, stiffnesses updated in place, warm-started).  Target:
the MuJoCo fit in ≤ 30 s.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

# keep this folder off the path (scripts here must not shadow installed packages)
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]
ROOT = _HERE.parent
sys.path.insert(0, str(ROOT))

from panto_mj.identify.fit import fit  # noqa: E402
from panto_mj.identify.forward import Forward  # noqa: E402
from panto_mj.identify.mujoco_forward import MujocoForward  # noqa: E402
from panto_mj.io.recording import read_recording  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--recording", default=str(ROOT / "data" / "paper_like.csv"))
    ap.add_argument("--json", default=None, help="write the rows here")
    args = ap.parse_args()
    rec = read_recording(args.recording)
    rows = []
    for name, fw in (("reference", Forward), ("mujoco", MujocoForward)):
        t = time.perf_counter()
        res = fit([rec], forward=fw)
        dt = time.perf_counter() - t
        rows.append({"model": name, "forward_solves": res.n_solves, "seconds": round(dt, 2),
                     "status": res.status.value,
                     **{k: res.params[k] for k in "abs"}, **{f"se_{k}": res.stderr[k] for k in "abs"}})
    print(f"fit of {args.recording}")
    print(f"{'model':<10} {'solves':>6} {'seconds':>8} {'a N/mm':>14} {'b N·mm':>14} {'s N·mm':>14}")
    for r in rows:
        print(f"{r['model']:<10} {r['forward_solves']:>6} {r['seconds']:>8.2f} "
              + " ".join(f"{r[k]:>7.4f}±{r['se_' + k]:<6.4f}" for k in "abs"))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
