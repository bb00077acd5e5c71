"""Wall time of the slow diagnosis cases of issue 22, old code against new, with what each decided.

    python benchmarks/campaign_speed.py [--old PATH] [--sides old,new] [--cases real20x5,...]
                                        [--jobs 2] [--json out.json] [--timeout S]

Each case is diagnosed in a fresh process whose ``PYTHONPATH`` is this checkout (``new``) or
``--old PATH`` (a checkout of the code to compare with, e.g. ``git worktree add ../old 8f24209``);
both read the recordings of this checkout.  The cases: the measured curves of ``data/real/``
(20 × 5 and 30 × 5, ``--physics woven``), the 12 × 2 load–unload cycle of
``benchmarks/profile_discovery.py`` (pivot plasticity + a weak pivot, positions) and concealed
recordings (``rec_NN``, default library).  Prints per case the wall seconds of each side, the
speed-up, and whether verdict, effects (names and places) agree; ``--json`` keeps every row (and is
read back and extended, so the two sides can be run at different times: ``--sides old`` then
``--sides new``).
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CASES = {
    "real20x5": ("real", "cao2008_glass_plain_115x230", "woven"),
    "real30x5": ("real", "cao2008_glass_plain_150x450", "woven"),
    "cycle12x2": ("cycle12x2", None, "default"),
}

CHILD = r"""
import json, sys, time
sys.argv = ["x"]
kind, name, physics, jobs, root, report_to = {args!r}
from pathlib import Path
root = Path(root)
from panto_mj.discover.diagnose import diagnose
from panto_mj.io.recording import read_recording
if kind == "real":
    rec = read_recording(root / "data" / "real" / name)
elif kind == "concealed":
    rec = read_recording(root / "data" / "concealed" / name)
else:                      # benchmarks/profile_discovery.py's case (not imported: it puts its tree on sys.path)
    import numpy as np
    from panto_mj.identify.synthetic import synthetic_recording
    from panto_mj.model.effects import LocalDefect, PivotPlasticity
    from panto_mj.model.lattice import Lattice
    from panto_mj.model.params import ModelSpec
    up = np.linspace(0, 12, 31)
    u = np.concatenate([up, up[::-1][1:]])
    spec = ModelSpec(Lattice(12, 2, 13.0, 4), u_max=12.0, effects=[PivotPlasticity(), LocalDefect(pivot=16)])
    rec = synthetic_recording(spec, {{"a": 6.5, "b": 2.0, "s": 2.2, "psi_y": 0.2, "defect_factor": 0.15}},
                              u, seed=11, description="12x2 cycle: pivot plasticity + weak pivot 16")
t0 = time.perf_counter()
kw = {{"physics": physics}} if physics != "default" else {{}}
d = diagnose([rec], jobs=jobs, **kw)
import panto_mj
wall = time.perf_counter() - t0
r = d.report
eff = [{{"label": e["label"], "name": e["name"], "parameters": e.get("parameters")}} for e in r["effects"]]
imp = r["improved_fit"] or {{}}
if report_to:
    Path(report_to).write_text(json.dumps(r, indent=1, default=str))
print("RESULT " + json.dumps({{"seconds": wall, "tree": str(Path(panto_mj.__file__).resolve().parents[1]), "verdict": r["verdict"], "effects": eff,
                             "chi2_dof": imp.get("chi2_dof_per_channel"),
                             "base_chi2_dof": r["base_fit"].get("chi2_dof_per_channel")}}, default=str))
"""


def _cpu():
    """CPU seconds (user + system) of the finished child processes and their reaped descendants."""
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def run_case(tree, case, jobs, timeout, report_to=None):
    kind, name, physics = CASES.get(case, ("concealed", case, "default"))
    env = {**os.environ, "PYTHONPATH": str(tree), "OMP_NUM_THREADS": "1"}
    code = CHILD.format(args=(kind, name, physics, jobs, str(ROOT), report_to))
    t0, c0 = time.perf_counter(), _cpu()
    try:
        # cwd = the tree: ``python -c`` puts the working directory before PYTHONPATH on sys.path
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                             timeout=timeout, cwd=str(tree))
    except subprocess.TimeoutExpired:
        return {"seconds": time.perf_counter() - t0, "timeout": True}
    for line in out.stdout.splitlines():
        if line.startswith("RESULT "):
            res = json.loads(line[7:])
            res["cpu_seconds"] = _cpu() - c0
            if Path(res["tree"]) != Path(tree).resolve():
                raise SystemExit(f"{case}: the diagnosis ran the code of {res['tree']}, not of {tree}")
            return res
    return {"seconds": time.perf_counter() - t0, "error": out.stderr[-2000:]}


def same(a, b):
    """Same verdict and the same effects (labels name the places of defects), in order."""
    if not a or not b or "verdict" not in a or "verdict" not in b:
        return None
    return a["verdict"] == b["verdict"] and [e["label"] for e in a["effects"]] == [e["label"] for e in b["effects"]]


def param_change(a, b):
    """Largest relative change of an effect parameter between two results (None when not comparable)."""
    if not same(a, b):
        return None
    d = 0.0
    for ea, eb in zip(a["effects"], b["effects"]):
        for k, v in (ea.get("parameters") or {}).items():
            w = (eb.get("parameters") or {}).get(k)
            if isinstance(v, (int, float)) and isinstance(w, (int, float)):
                d = max(d, abs(v - w) / max(abs(v), 1e-300))
    return d


def _secs(r):
    if not r:
        return "–"
    if r.get("timeout"):
        return f"> {r['seconds']:.0f} (stopped)"
    return f"{r['seconds']:.0f} [{r['cpu_seconds']:.0f}]" if "cpu_seconds" in r else f"{r['seconds']:.0f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--old", default=None, help="checkout of the code to compare with")
    ap.add_argument("--sides", default="old,new")
    ap.add_argument("--cases", default="real20x5,real30x5,cycle12x2,rec_32,rec_07,rec_21,rec_26")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", default=None)
    ap.add_argument("--timeout", type=float, default=3600.0)
    ap.add_argument("--reports", default=None, help="directory for the full diagnosis reports (CASE-SIDE.json)")
    args = ap.parse_args()
    rows = json.loads(Path(args.json).read_text()) if args.json and Path(args.json).exists() else {}
    sides = args.sides.split(",")
    if "old" in sides and not args.old:
        raise SystemExit("--sides old needs --old PATH (a checkout of the code to compare with)")
    for case in args.cases.split(","):
        for side in sides:
            tree = ROOT if side == "new" else Path(args.old)
            rep = None if not args.reports else str(Path(args.reports).resolve() / f"{case}-{side}.json")
            res = run_case(tree, case, args.jobs, args.timeout, rep)
            rows.setdefault(case, {})[side] = res
            print(f"  {case} [{side}]: {res.get('verdict', res.get('error', 'timeout'))[:200]} "
                  f"{[e['label'] for e in res.get('effects', [])]} ({res['seconds']:.0f} s)", file=sys.stderr,
                  flush=True)
            if args.json:
                Path(args.json).write_text(json.dumps(rows, indent=1))
    print("| case | old s [CPU s] | new s [CPU s] | speed-up (wall) | verdict (new) | effects (new) | same decision "
          "| largest parameter change |")
    print("|---|---:|---:|---:|---|---|---|---:|")
    for case, r in rows.items():
        o, n = r.get("old", {}), r.get("new", {})
        so, sn = _secs(o), _secs(n)
        sp = f"{o['seconds'] / n['seconds']:.2f}×" if o and n and not o.get("timeout") and not n.get("timeout") \
            else "–"
        eff = ", ".join(e["label"] for e in n.get("effects", [])) or "–"
        ok, dp = same(o, n), param_change(o, n)
        print(f"| {case} | {so} | {sn} | {sp} | {n.get('verdict', '–')} | {eff} | "
              f"{'–' if ok is None else ('yes' if ok else 'NO')} | {'–' if dp is None else f'{dp:.1e}'} |")


if __name__ == "__main__":
    main()
