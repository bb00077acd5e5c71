"""``panto-mj diagnose``: locate a misfit, name the missing physics, refit, show the improvement."""
from __future__ import annotations

import sys
from pathlib import Path

from ..discover.diagnose import diagnose
from ..io.recording import read_recording
from ._common import dump_json, print_table

NAME = "diagnose"
HELP = "find where a recording departs from the model, which physics is missing, and refit with it"
ORDER = 50


def add_arguments(p):
    p.add_argument("recordings", nargs="+", help="NAME.csv of each recording (one specimen)")
    p.add_argument("--out", required=True, help="report.json to write (format panto-diagnosis/2)")
    p.add_argument("--plots", help="folder for the plots (fits before/after, residual map)")
    p.add_argument("--write-model", help="MJCF of the improved model")
    p.add_argument("--jobs", type=int, default=None, help="processes for the candidate fits (default: CPUs)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--each", action="store_true",
                   help="diagnose every recording on its own (--out is then a folder: NAME.json per "
                        "recording and summary.csv; --jobs recordings at a time, --plots PLOTS/NAME/)")
    p.add_argument("--physics", default="default", choices=["default", "woven"],
                   help="candidate effects: default (pantographic sheets) or woven (a woven fabric: crossing "
                        "friction with its stick range and shear locking at a jam angle)")
    p.add_argument("--scheduler", default=None, metavar="tcp://HOST:8786",
                   help="with --each: run the diagnoses on a dask.distributed cluster (default: "
                        "$DASK_SCHEDULER_ADDRESS if set, else local processes)")


def write_outputs(diag, plots=None, write_model=None):
    """Plots and the improved MJCF; returns the files written (also listed in the report)."""
    wrote = []
    if plots:
        from ..viz.plots import diagnosis_figure, residual_map_figure, save
        d = Path(plots)
        d.mkdir(parents=True, exist_ok=True)
        wrote.append(str(save(diagnosis_figure(diag), d / "fits.png")))
        fig = residual_map_figure(diag)
        if fig is not None:
            wrote.append(str(save(fig, d / "residual_map.png")))
        else:
            diag.report.setdefault("notes", []).append("no node positions recorded: no residual map on the lattice")
    if write_model:
        from ..twin.files import write_improved_model
        wrote.append(str(write_improved_model(diag, write_model)))
    diag.report["files"] = wrote
    return wrote


def run(args) -> int:
    if args.each:
        from ._diagnose_each import run_each
        return run_each(args, write_outputs)
    recs = [read_recording(r) for r in args.recordings]
    progress = None if args.quiet else (lambda t: print("  " + t, file=sys.stderr, flush=True))
    diag = diagnose(recs, jobs=args.jobs, progress=progress, physics=args.physics)
    rep = diag.report
    rep["recordings"] = [str(r.path) for r in recs]
    wrote = write_outputs(diag, args.plots, args.write_model)
    dump_json(rep, args.out)
    print(f"verdict: {rep['verdict']}  ({diag.seconds:.1f} s)")
    rows = [(c["label"], c.get("chi2_dof", float("nan")), c.get("delta_bic") if c.get("delta_bic") is not None
             else float("nan"), "screened" if c.get("screened_only") else "refitted")
            for c in rep["candidates"] if "chi2_dof" in c][:8]
    if rows:
        print_table(["candidate", "chi2/dof", "dBIC", "fit"], rows, ["{}", "{:.3f}", "{:.1f}", "{}"])
    for e in rep.get("effects", []):
        cv = e["cross_validation"]
        print(f"selected {e['label']}: dBIC {e['delta_bic']:.1f}, held-out (5-fold) dCV {cv['delta_cv']:.1f}"
              + ("  (over-fitting suspected)" if cv["overfit_suspected"] else ""))
    print(rep["explanation"])
    if rep.get("numerical_warnings", {}).get("summary"):
        print(rep["numerical_warnings"]["summary"], file=sys.stderr)
    for w in wrote + [args.out]:
        print(f"wrote {w}")
    return 0
