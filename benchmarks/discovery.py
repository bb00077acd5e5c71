"""Blind discovery on the concealed recordings: set-level confusion, false discoveries, parameter errors, times.

    python benchmarks/discovery.py [--only rec_01,rec_02] [--json out.json] [--scaling] [--calibrate N]

Runs ``diagnose`` on every recording of data/concealed/ without looking at
the answer key, then compares the set of effects found with the key's
(tests/concealed_key.json): right set / missing one / extra one / wrong,
the false-discovery rate on the ``none`` cases, recovered parameters, and
the time per recording by lattice (target: ≤ 2 min for the paper specimen,
≤ 5 min for 12×2, on 2 cores).  ``--scaling`` also diagnoses larger
lattices.  ``--calibrate N`` runs the parametric bootstrap of base fits
that calibrates the selection threshold (N replicates per seed recording)
and prints the false-discovery rate at the threshold in use.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from panto_mj.discover.diagnose import diagnose  # noqa: E402
from panto_mj.io.recording import read_recording  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--only", default="", help="comma-separated recording names ('-' for none)")
    ap.add_argument("--json", default=None, help="write per-recording results here")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--scaling", action="store_true", help="also time diagnoses of 20x3 recordings")
    ap.add_argument("--calibrate", type=int, default=0, metavar="N",
                    help="parametric bootstrap of base fits: N replicates per seed recording; prints the "
                         "null distribution of the smallest ΔBIC and the false-discovery rate at D_CRIT")
    args = ap.parse_args()
    if args.calibrate:
        calibration(args.calibrate, args.jobs or 1)
        return
    if args.scaling:
        scaling(args.jobs)
    recs = sorted(p.with_suffix("") for p in (ROOT / "data" / "concealed").glob("rec_*.csv"))
    if args.only:
        keep = set(args.only.split(","))
        recs = [r for r in recs if r.name in keep]
    results = {}
    for path in recs:                       # blind: the key is read only after every diagnosis
        t0 = time.perf_counter()
        d = diagnose([read_recording(path)], jobs=args.jobs)
        rep = d.report
        results[path.name] = {"verdict": rep["verdict"], "seconds": time.perf_counter() - t0,
                              "effects": rep["effects"], "improved_fit": rep["improved_fit"],
                              "base_fit": rep["base_fit"], "located": rep["located"],
                              "search_seconds": rep.get("selection", {}).get("search_seconds")}
        print(f"  {path.name}: {rep['verdict']} {[e['label'] for e in rep['effects']]} "
              f"({results[path.name]['seconds']:.0f} s)", file=sys.stderr, flush=True)
    if not results:
        return
    key = json.loads((ROOT / "tests" / "concealed_key.json").read_text())
    evaluate(results, key)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1, default=str))


def true_set(truth):
    return set(truth.get("effects", [truth["verdict"]])) - {"none"}


def found_set(r):
    return {e["name"] for e in r["effects"]} if r["verdict"] in ("explained", "partial") else set()


def outcome(truth, found):
    """Set-level outcome: right set / missing one / extra one / wrong."""
    if truth == found:
        return "right set"
    if found < truth and len(truth - found) == 1:
        return "missing one"
    if truth < found and len(found - truth) == 1:
        return "extra one"
    return "wrong"


def evaluate(results, key):
    """Print the set-level confusion, the false-discovery rate on none cases, parameter errors, times."""
    cols = ("right set", "missing one", "extra one", "wrong")
    groups = {}
    for n, r in results.items():
        t = true_set(key[n])
        g = "none" if not t else ("one effect" if len(t) == 1 else "two effects")
        if any("rupture" in e for e in t):
            g = "rupture" if len(t) == 1 else "rupture + another"
        if key[n].get("sparse"):
            g += " (sparse)"
        groups.setdefault(g, {c: 0 for c in cols})[outcome(t, found_set(r))] += 1
    w = max(len(g) for g in groups)
    print("set-level confusion (rows: truth, columns: outcome)")
    print(" " * (w + 1) + " ".join(f"{c:>11}" for c in cols))
    for g in sorted(groups):
        print(f"{g:>{w}} " + " ".join(f"{groups[g][c]:>11}" for c in cols))
    right = [n for n, r in results.items() if found_set(r) == true_set(key[n])]
    nones = [n for n in results if not true_set(key[n])]
    false = [n for n in nones if found_set(results[n])]
    print(f"\nright set {len(right)}/{len(results)} = {len(right) / max(len(results), 1):.0%}; "
          f"false discoveries on none cases: {len(false)}/{len(nones)}"
          + (f" = {len(false) / len(nones):.0%}" if nones else ""))
    verdicts = {}
    for r in results.values():
        verdicts[r["verdict"]] = verdicts.get(r["verdict"], 0) + 1
    print("verdicts: " + ", ".join(f"{k} {v}" for k, v in sorted(verdicts.items())))
    print(f"\n{'recording':>10} {'truth':>36} {'found':>36} {'param':>14} {'true':>8} {'found':>9} "
          f"{'err %':>6} {'s':>5}")
    for n in sorted(results):
        r, k = results[n], key[n]
        got = {p: v for e in r["effects"] for p, v in e["parameters"].items()}
        got.update(rupture_thresholds(r))
        rows = list(k["parameters"].items()) or [("-", None)]
        for pname, true in rows:
            found = got.get(pname.split("@")[0]) if true is not None else None
            err = f"{100 * (found - true) / true:6.1f}" if found is not None and true else "     -"
            print(f"{n:>10} {'+'.join(sorted(true_set(k))) or 'none':>36} "
                  f"{'+'.join(sorted(found_set(r))) or r['verdict']:>36} {pname:>14} "
                  f"{'' if true is None else f'{true:.4g}':>8} {'' if found is None else f'{found:.4g}':>9} "
                  f"{err} {r['seconds']:5.0f}")
    rupture_rows(results, key)
    print("\ntime per recording (s) by lattice:")
    by = {}
    for n, r in results.items():
        lat = key[n]["lattice"]
        by.setdefault(f"{lat['nx']}x{lat['ny']}", []).append(r["seconds"])
    for lat, ts in sorted(by.items()):
        print(f"  {lat:>6}: {len(ts)} recordings, median {np.median(ts):.0f}, max {max(ts):.0f}")
    comp = [r["search_seconds"] for n, r in results.items() if len(true_set(key[n])) > 1 and r["search_seconds"]]
    if comp:
        print(f"  compound searches (forward/backward selection only): median {np.median(comp):.0f} s, "
              f"max {max(comp):.0f} s")


PNAME = {"angle": "psi_break", "torque": "tau_break", "strain": "eps_break", "force": "f_break"}


def rupture_thresholds(r):
    """{<pname>_k: threshold} of every drop of a found rupture, in its criterion and the equivalent one."""
    out = {}
    for e in r["effects"]:
        rup = e.get("rupture") or {}
        for d in rup.get("drops", []):
            out[f"{PNAME[rup['criterion']]}_{d['drop']}"] = d["threshold"]
            out[f"{PNAME[d['equivalent']['criterion']]}_{d['drop']}"] = d["equivalent"]["threshold"]
    return out


def _place(el):
    return ("pivot", el["node"]) if el["kind"] == "pivot" else ("link", tuple(el["segment"]))


def rupture_rows(results, key):
    """Rupture cases: events in the truth vs drops found, and the first broken element: named, among the
    equally plausible ones (ambiguity stated), or missed."""
    rows = [n for n in sorted(results) if key[n].get("events")]
    if not rows:
        return
    print(f"\n{'recording':>10} {'events':>6} {'drops':>5} {'first broken (truth)':>22} {'named':>22} "
          f"{'plausible':>9} {'place':>10}")
    hits = 0
    for n in rows:
        truth = key[n]["events"][0]["elements"]
        tp = {_place(e) for e in truth}
        rup = next((e["rupture"] for e in results[n]["effects"] if e.get("rupture")), None)
        if rup is None:
            print(f"{n:>10} {len(key[n]['events']):>6} {'-':>5} {str(sorted(tp)[0]):>22} {'-':>22} {'-':>9} "
                  f"{'no rupture':>10}")
            continue
        d0 = rup["drops"][0]
        named = _place(d0["element"])
        plaus = {_place(e) for e in d0["equally_plausible"]}
        place = "named" if named in tp else ("ambiguous" if tp & plaus else "missed")
        hits += place != "missed"
        print(f"{n:>10} {len(key[n]['events']):>6} {len(rup['drops']):>5} {str(sorted(tp)[0]):>22} "
              f"{str(named):>22} {len(plaus):>9} {place:>10}")
    print(f"first broken element named or among the equally plausible: {hits}/{len(rows)}")


def calibration(n_per, jobs):
    """Threshold calibration on base-model data (panto_mj.discover.calibrate), written to calibration.json."""
    from panto_mj.discover.calibrate import calibrate
    from panto_mj.discover.selection import D_CRIT, FDR_TARGET
    from panto_mj.identify.synthetic import synthetic_recording
    from panto_mj.model.lattice import paper_specimen
    from panto_mj.model.params import ModelSpec
    up = np.linspace(0, 12, 70)
    u = np.concatenate([up, np.full(15, 12.0), up[::-1][1:]])
    cyc = synthetic_recording(ModelSpec(paper_specimen()), {"a": 6.5, "b": 2.0, "s": 2.2}, u,
                              t_s=np.arange(len(u)) * 1.0, seed=77, description="cycle with hold")
    cyc.path = Path("synthetic_cycle")
    seeds = [read_recording(ROOT / "data" / "paper_like"), read_recording(ROOT / "data" / "paper_like_force_only"),
             cyc]
    t0 = time.perf_counter()
    out = calibrate(seeds, n_per=n_per, jobs=jobs,
                    progress=lambda s: print("  " + s, file=sys.stderr, flush=True))
    vals = np.array([r["min_delta_bic"] for r in out["null"]], float)
    print(f"parametric bootstrap of base fits: {len(vals)} replicates from {len(seeds)} seed recordings "
          f"({time.perf_counter() - t0:.0f} s)")
    print("smallest ΔBIC over every candidate, quantiles: " +
          ", ".join(f"{q:.0%} {np.quantile(vals, q):.1f}" for q in (0.05, 0.25, 0.5)))
    print(f"threshold for ≤ {FDR_TARGET:.0%} false discoveries: D_crit = {out['D_crit']:.1f} "
          f"(in use: {D_CRIT:g}); at D_CRIT: {out['false_at_D_CRIT']}/{out['n']} = {out['rate_at_D_CRIT']:.1%} "
          f"(95 % upper bound {out['rate_upper95_at_D_CRIT']:.1%})")
    (ROOT / "benchmarks" / "calibration.json").write_text(json.dumps(out, indent=1))


def scaling(jobs):
    """Diagnosis time on larger lattices."""
    from panto_mj.model.effects import GripCompliance
    from panto_mj.model.lattice import Lattice
    from panto_mj.model.params import ModelSpec
    from panto_mj.identify.synthetic import synthetic_recording
    lat = Lattice(20, 3, 13.0, 4)
    u = np.linspace(0, 12, 80)
    rows = [("20x3 shipped (base model)", read_recording(ROOT / "data" / "lattice_20x3")),
            ("20x3 grip compliance 0.5 N/mm", synthetic_recording(
                ModelSpec(lat, u_max=12.0, effects=[GripCompliance()]),
                {"a": 6.5, "b": 2.0, "s": 2.2, "k_grip": 0.5}, u, seed=5))]
    print(f"{'recording':>32} {'dofs':>6} {'verdict':>18} {'s':>6}")
    for name, rec in rows:
        t0 = time.perf_counter()
        d = diagnose([rec], jobs=jobs)
        dofs = ModelSpec(rec.lattice, u_max=12.0).build({"a": 1, "b": 1, "s": 1}).n
        print(f"{name:>32} {dofs:>6} {d.report['verdict']:>18} {time.perf_counter() - t0:6.0f}", flush=True)


if __name__ == "__main__":
    main()
