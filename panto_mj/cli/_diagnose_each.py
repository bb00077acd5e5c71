"""``panto-mj diagnose --each``: every recording diagnosed on its own, through the executor, with a summary table."""
from __future__ import annotations

import csv
import math
import sys
import time
from pathlib import Path

from ..io.recording import read_recording
from ..parallel.executor import ExecutorError, get_executor
from ..parallel.progress import ProgressLine
from ._common import UserError, dump_json, print_table

SUMMARY = ["recording", "status", "verdict", "effect", "base_chi2_dof", "improved_chi2_dof", "delta_bic",
           "parameters", "seconds", "report", "error"]


def diagnose_one(item) -> dict:
    """Executor task: diagnose one recording (candidate fits in this worker, one process)."""
    from ..discover.diagnose import diagnose
    rec, plots, write_outputs, *more = item
    physics = more[0] if more else "default"
    t0 = time.perf_counter()
    try:
        diag = diagnose([rec], jobs=1, physics=physics)
        rep = diag.report
        rep["recordings"] = [str(rec.path)]
        write_outputs(diag, plots)
        return {"report": rep, "seconds": time.perf_counter() - t0, "error": ""}
    except (ValueError, ArithmeticError, RuntimeError) as exc:   # one bad recording does not stop the batch
        return {"report": None, "seconds": time.perf_counter() - t0, "error": f"{type(exc).__name__}: {exc}"}


def _row(path, res, out_json):
    rep = res["report"]
    if rep is None:
        return {"recording": str(path), "status": "failed", "verdict": "", "effect": "", "base_chi2_dof": math.nan,
                "improved_chi2_dof": math.nan, "delta_bic": math.nan, "parameters": "",
                "seconds": res["seconds"], "report": "", "error": res["error"]}
    imp = rep.get("improved_fit") or {}
    eff = rep.get("effect")
    name = eff.get("name") if isinstance(eff, dict) else (eff or "")
    best = next((c for c in rep.get("candidates", []) if c.get("delta_bic") is not None), {})
    params = {k: v for k, v in imp.items() if isinstance(v, float) and k != "chi2_dof"} if imp else \
        {k: rep["base_fit"][k] for k in ("a", "b", "s")}
    return {"recording": str(path), "status": "ok", "verdict": rep.get("verdict", ""), "effect": name,
            "base_chi2_dof": rep["base_fit"]["chi2_dof"], "improved_chi2_dof": imp.get("chi2_dof", math.nan),
            "delta_bic": best.get("delta_bic", math.nan),
            "parameters": " ".join(f"{k}={v:.6g}" for k, v in params.items()),
            "seconds": res["seconds"], "report": str(out_json), "error": ""}


def run_each(args, write_outputs) -> int:
    """``write_outputs``: :func:`panto_mj.cli.diagnose.write_outputs` (plots of one diagnosis)."""
    out = Path(args.out)
    if out.suffix.lower() == ".json":
        raise UserError(f"--out {args.out}: with --each, --out is a folder (one report per recording "
                        f"and summary.csv), not a .json file")
    if args.write_model:
        raise UserError("--write-model takes one improved model; with --each leave it out")
    paths = [Path(p) for p in args.recordings]
    stems = [p.stem for p in paths]
    if len(set(stems)) != len(stems):
        dup = sorted({s for s in stems if stems.count(s) > 1})
        raise UserError(f"--each: several recordings are named {', '.join(dup)}; their reports would collide")
    recs = [read_recording(p) for p in paths]          # bad files are refused before any work starts
    out.mkdir(parents=True, exist_ok=True)
    physics = getattr(args, "physics", "default")
    items = [(r, str(Path(args.plots) / s) if args.plots else None, write_outputs, physics)
             for r, s in zip(recs, stems)]
    try:
        ex = get_executor(args.scheduler, args.jobs)
    except ExecutorError as e:
        raise UserError(str(e)) from None
    with ex:
        if not args.quiet:
            print(f"diagnosing {len(recs)} recordings on {ex.describe()}", file=sys.stderr, flush=True)
        results = ex.map(diagnose_one, items,
                         progress=None if args.quiet else ProgressLine("diagnose", label=lambda i: stems[i]))
    rows = []
    for p, s, res in zip(paths, stems, results):
        target = out / f"{s}.json"
        if res["report"] is not None:
            dump_json(res["report"], target)
        rows.append(_row(p, res, target if res["report"] is not None else ""))
    with open(out / "summary.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(SUMMARY)
        for r in rows:
            w.writerow([repr(float(r[k])) if isinstance(r[k], float) else r[k] for k in SUMMARY])
    print_table(["recording", "verdict", "effect", "base chi2/dof", "improved chi2/dof", "s"],
                [(Path(r["recording"]).name, r["verdict"] or r["status"], r["effect"], r["base_chi2_dof"],
                  r["improved_chi2_dof"], r["seconds"]) for r in rows],
                ["{}", "{}", "{}", "{:.3f}", "{:.3f}", "{:.0f}"])
    failed = [r for r in rows if r["status"] != "ok"]
    for r in failed:
        print(f"{r['recording']}: {r['error']}", file=sys.stderr)
    print(f"wrote {len(rows) - len(failed)} reports and {out / 'summary.csv'}")
    return 0 if not failed else 1
