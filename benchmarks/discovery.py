"""Blind discovery on the concealed recordings: set-level confusion, false discoveries, parameter errors, times.

    python benchmarks/discovery.py [--only rec_01,rec_02] [--set all|static|dynamic] [--json out.json] [--scaling]
                                   [--calibrate N [--resume]]

Runs ``diagnose`` on every recording of data/concealed/ without looking at
the answer key, then compares the set of effects found with the key's
(tests/concealed_key.json): right set / missing one / extra one / wrong,
the false-discovery rate on the ``none`` cases, recovered parameters, and
the time per recording by lattice (target: ≤ 2 min for the paper specimen,
≤ 5 min for 12×2, on 2 cores).  ``--scaling`` also diagnoses larger
lattices.  ``--calibrate N`` runs the parametric bootstrap of base fits
that calibrates the selection threshold (N replicates per seed recording)
and prints the false-discovery rate at the threshold in use; with ``--resume``
it keeps the replicates already in benchmarks/calibration.json and runs only
the missing ones (the same noise seeds, so the union is what one run gives).
``--set dynamic`` diagnoses only the dynamic recordings (rec_46 …: ``specimen.mass`` in their JSON,
data/concealed/make_dynamic.py), ``--set static`` only the others; the confusion table gives the
dynamic ones their own rows.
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
    ap.add_argument("--set", default="all", choices=("all", "static", "dynamic"),
                    help="which concealed recordings: all (default), static (no specimen.mass) or dynamic")
    ap.add_argument("--scaling", nargs="?", const="all", default="",
                    help="also time diagnoses of 12x2 and 20x3 recordings (optionally only those whose name "
                         "starts with one of these comma-separated prefixes, e.g. 12x2)")
    ap.add_argument("--calibrate", type=int, default=0, metavar="N",
                    help="parametric bootstrap of base fits: N replicates per seed recording; prints the "
                         "null distribution of the smallest ΔBIC and the false-discovery rate at D_CRIT")
    ap.add_argument("--resume", action="store_true",
                    help="with --calibrate: keep the replicates in benchmarks/calibration.json, run the rest")
    args = ap.parse_args()
    if args.calibrate:
        calibration(args.calibrate, args.jobs or 1, resume=args.resume)
        return
    if args.scaling:
        scaling(args.jobs, None if args.scaling == "all" else args.scaling.split(","))
    recs = sorted(p.with_suffix("") for p in (ROOT / "data" / "concealed").glob("rec_*.csv"))
    if args.only:
        keep = set(args.only.split(","))
        recs = [r for r in recs if r.name in keep]
    if args.set != "all":                   # by the recording's own metadata (specimen.mass), not the key
        recs = [r for r in recs if is_dynamic_file(r) == (args.set == "dynamic")]
    results = {}
    for path in recs:                       # blind: the key is read only after every diagnosis
        t0, c0 = time.perf_counter(), cpu_seconds()
        d = diagnose([read_recording(path)], jobs=args.jobs)
        rep = d.report
        results[path.name] = {"verdict": rep["verdict"], "seconds": time.perf_counter() - t0,
                              "cpu_seconds": cpu_seconds() - c0,
                              "effects": rep["effects"], "improved_fit": rep["improved_fit"],
                              "base_fit": rep["base_fit"], "located": rep["located"],
                              "search_seconds": rep.get("selection", {}).get("search_seconds")}
        print(f"  {path.name}: {rep['verdict']} {[e['label'] for e in rep['effects']]} "
              f"({results[path.name]['seconds']:.0f} s)", file=sys.stderr, flush=True)
        if args.json:                       # as it goes, so a stopped run keeps what it measured
            Path(args.json).write_text(json.dumps(results, indent=1, default=str))
    if not results:
        return
    key = json.loads((ROOT / "tests" / "concealed_key.json").read_text())
    evaluate(results, key)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1, default=str))


def is_dynamic_file(path) -> bool:
    """True for a recording whose JSON has ``specimen.mass`` (a dynamic test)."""
    meta = json.loads(Path(path).with_suffix(".json").read_text())
    return "mass" in meta.get("specimen", {})


def cpu_seconds():
    """CPU time (s) of this process and of its finished worker processes: the cost of a diagnosis
    whatever else loads the machine (the wall time on shared cores depends on the other jobs)."""
    import resource
    return sum(getattr(resource.getrusage(w), f) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
               for f in ("ru_utime", "ru_stime"))


def true_set(truth):
    return set(truth.get("effects", [truth["verdict"]])) - {"none"}


def found_set(r):
    return {e["name"] for e in r["effects"]} if r["verdict"] in ("explained", "partial") else set()


def true_list(truth):
    """The key's effects as a list (one entry per effect: a defect at two places counts twice)."""
    return sorted(e for e in truth.get("effects", [truth["verdict"]]) if e != "none")


def found_list(r, truth):
    """Found effects as a list; a defect placed where the key has none is marked 'local_defect (misplaced)'."""
    if r["verdict"] not in ("explained", "partial"):
        return []
    where = truth.get("where") or {}
    out = []
    for e in r["effects"]:
        name = e["name"]
        if name == "local_defect":
            w = e.get("where", {})
            segs = [sorted(s) for s in where.get("segments", [])]
            ok = (w.get("segments") and sorted(w["segments"][0]) in segs) or \
                (not w.get("segments") and set(w.get("nodes", [])) <= set(where.get("nodes", [])))
            name = name if ok else "local_defect (misplaced)"
        out.append(name)
    return sorted(out)


def outcome(truth, found):
    """Outcome on the effects as multisets (defects with their places): right set / missing one /
    extra one / wrong."""
    from collections import Counter
    t, f = Counter(truth), Counter(found)
    if t == f:
        return "right set"
    if not (f - t) and sum((t - f).values()) == 1:
        return "missing one"
    if not (t - f) and sum((f - t).values()) == 1:
        return "extra one"
    return "wrong"


def evaluate(results, key):
    """Print the set-level confusion, the false-discovery rate on none cases, parameter errors, times."""
    cols = ("right set", "missing one", "extra one", "wrong")
    groups = {}
    for n, r in results.items():
        t = true_list(key[n])
        g = "none" if not t else ("one effect" if len(t) == 1 else "two effects")
        if any("rupture" in e for e in t):
            g = "rupture" if len(t) == 1 else "rupture + another"
        if key[n].get("sparse"):
            g += " (sparse)"
        if key[n].get("dynamic"):
            g = "dynamic: " + g
        groups.setdefault(g, {c: 0 for c in cols})[outcome(true_list(key[n]), found_list(r, key[n]))] += 1
    w = max(len(g) for g in groups)
    print("set-level confusion (rows: truth, columns: outcome)")
    print(" " * (w + 1) + " ".join(f"{c:>11}" for c in cols))
    for g in sorted(groups):
        print(f"{g:>{w}} " + " ".join(f"{groups[g][c]:>11}" for c in cols))
    right = [n for n, r in results.items() if outcome(true_list(key[n]), found_list(r, key[n])) == "right set"]
    nones = [n for n in results if not true_set(key[n])]
    false = [n for n in nones if found_set(results[n])]
    print("(defects count with their places: one at a place the key does not name is 'misplaced')")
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
        got, seen = {}, {}
        for e in sorted(r["effects"], key=lambda e: e["label"]):   # the key's suffixes follow label order
            for p, v in e["parameters"].items():
                base = p.rsplit("_", 1)[0] if p[-2:-1] == "_" and p[-1].isdigit() else p
                seen[base] = seen.get(base, 0) + 1
                got[base if seen[base] == 1 else f"{base}_{seen[base]}"] = v
        got.update(rupture_thresholds(r))
        rows = list(k["parameters"].items()) or [("-", None)]
        for pname, true in rows:
            found = got.get(pname) if true is not None else None
            err = f"{100 * (found - true) / true:6.1f}" if found is not None and true else "     -"
            print(f"{n:>10} {'+'.join(true_list(k)) or 'none':>36} "
                  f"{'+'.join(found_list(r, k)) or r['verdict']:>36} {pname:>14} "
                  f"{'' if true is None else f'{true:.4g}':>8} {'' if found is None else f'{found:.4g}':>9} "
                  f"{err} {r['seconds']:5.0f}")
    rupture_rows(results, key)
    print("\ntime per recording (s) by lattice (wall; CPU of all processes, which the load does not change):")
    by = {}
    for n, r in results.items():
        lat = key[n]["lattice"]
        by.setdefault(f"{lat['nx']}x{lat['ny']}", []).append((r["seconds"], r.get("cpu_seconds", np.nan)))
    for lat, ts in sorted(by.items()):
        w, c = np.array(ts).T
        print(f"  {lat:>6}: {len(ts)} recordings, wall median {np.median(w):.0f}, max {max(w):.0f}; "
              f"CPU median {np.median(c):.0f}, max {np.max(c):.0f}")
    comp = [r["search_seconds"] for n, r in results.items() if len(true_list(key[n])) > 1 and r["search_seconds"]]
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
            if not d.get("elements"):                  # a drop no break paid for
                continue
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
        d0 = next(d for d in rup["drops"] if d.get("elements"))
        named = _place(d0["element"])
        plaus = {_place(e) for e in d0["equally_plausible"]}
        place = "named" if named in tp else ("ambiguous" if tp & plaus else "missed")
        hits += place != "missed"
        print(f"{n:>10} {len(key[n]['events']):>6} {len(rup['drops']):>5} {str(sorted(tp)[0]):>22} "
              f"{str(named):>22} {len(plaus):>9} {place:>10}")
    print(f"first broken element named or among the equally plausible: {hits}/{len(rows)}")
    rupture_sequences(results, key, rows)


def _event_places(d):
    return {_norm(_place(x["element"])) for x in d.get("elements", [])}


def _norm(place):
    kind, where = place
    return (kind, tuple(sorted(where)) if kind == "link" else where)


def _mirrors(spec):
    """Node maps (1-based main nodes) of the sheet's mirror images: identity, left-right, up-down, both."""
    from panto_mj.model.lattice import Lattice
    lat = Lattice(spec["nx"], spec["ny"], spec["pitch_mm"], spec["subdivisions"])
    X = lat.X0[:lat.n_main]
    c = 0.5 * (X.min(0) + X.max(0))
    maps = []
    for flip in ((1, 1), (-1, 1), (1, -1), (-1, -1)):
        Y = c + (X - c) * np.array(flip, float)
        d = np.linalg.norm(X[None, :, :] - Y[:, None, :], axis=2)
        maps.append({i + 1: int(np.argmin(d[i])) + 1 for i in range(len(X))})
    return maps


def _mapped(places, m):
    return {(k, m[w]) if k == "pivot" else (k, tuple(sorted(m[v] for v in w))) for k, w in places}


def rupture_sequences(results, key, rows):
    """Every event of the truth against the events found, in order: 'named' when the event's set of elements
    is the one found, 'mirror' when the whole sequence found is one mirror image of the truth (the same map
    for every event: what force alone can tell), '-' otherwise; the counts of events and elements, the
    verdict and χ²/dof per channel after."""
    print(f"\n{'recording':>10} {'verdict':>9} {'events t/f':>10} {'elements t/f':>12} {'in order':>8} "
          f"{'chi2/dof after':>24}  events (truth -> found)")
    for n in rows:
        r, truth = results[n], key[n]["events"]
        rup = next((e["rupture"] for e in r["effects"] if e.get("rupture")), None)
        ch = r.get("improved_fit", {}).get("chi2_dof_per_channel", {}) if r.get("improved_fit") else {}
        chs = " ".join(f"{k} {v:.2f}" for k, v in ch.items()) or "-"
        nt = sum(len(ev["elements"]) for ev in truth)
        if rup is None:
            print(f"{n:>10} {r['verdict']:>9} {len(truth):>4}/{'-':<5} {nt:>5}/{'-':<6} {'-':>8} {chs:>24}")
            continue
        found = [d for d in rup["drops"] if d.get("elements")]
        tsets = [{_norm(_place(e)) for e in ev["elements"]} for ev in truth]
        fsets = [_event_places(d) for d in found]
        maps = _mirrors(key[n]["lattice"])
        score = [sum(_mapped(f, m) == t for f, t in zip(fsets, tsets)) for m in maps]
        g = 0 if score[0] == max(score) else int(np.argmax(score))
        marks = ["named" if f == t else ("mirror" if _mapped(f, maps[g]) == t else "-")
                 for f, t in zip(fsets, tsets)] + ["-"] * max(0, len(tsets) - len(fsets))
        ok = len(found) == len(truth) and all(m != "-" for m in marks)
        nf = sum(len(d["elements"]) for d in found)
        show = lambda ps: sorted(str(w) for _, w in ps)
        seq = "; ".join(f"{show(t)}->{show(f)}({m})" for t, f, m in zip(tsets, fsets, marks))
        print(f"{n:>10} {r['verdict']:>9} {len(truth):>4}/{len(found):<5} {nt:>5}/{nf:<6} {'yes' if ok else 'no':>8} "
              f"{chs:>24}  {seq}")


def calibration(n_per, jobs, resume=False):
    """Threshold calibration on base-model data (panto_mj.discover.calibrate), written to calibration.json.

    Seeds, each a protocol the diagnosis meets, made and replicated by a code path other than the fit's:
    A: paper specimen, monotonic to 12 mm at 0.1 mm/s (48 samples, time, force and pivot positions, σ
    given), MuJoCo twin; B: paper specimen, a load-unload cycle (59 samples, force only, no time, no σ:
    estimated), arc-length path; C: 10×2 lattice, monotonic (40 samples, force and positions, σ given),
    MuJoCo twin, N/3 replicates (a 10×2 diagnosis costs several times more).
    """
    from panto_mj.discover.calibrate import calibrate
    from panto_mj.discover.generators import base_recording
    from panto_mj.model.lattice import Lattice, paper_specimen
    th = {"a": 6.5, "b": 2.0, "s": 2.2}
    lat = paper_specimen()
    uA = np.linspace(0.25, 12, 48)
    up = np.linspace(0.4, 12, 30)
    uB = np.concatenate([up, up[::-1][1:]])
    uC = np.linspace(0.3, 12, 40)
    seeds = [("A: 6x1 monotonic, force+positions, time (MuJoCo)", "mujoco", n_per,
              base_recording(lat, th, uA, t_s=uA / 0.1, seed=77, generator="mujoco")),
             ("B: 6x1 cycle, force only, no time, no sigma (arc-length)", "riks", n_per,
              base_recording(lat, th, uB, sigma_R=0.003, nodes="none", sigma_in_json=False, seed=78,
                             generator="riks")),
             ("C: 10x2 monotonic, force+positions (MuJoCo)", "mujoco", max(1, n_per // 3),
              base_recording(Lattice(10, 2, 13.0, 4), th, uC, seed=79, generator="mujoco"))]
    t0 = time.perf_counter()
    old = json.loads((ROOT / "benchmarks" / "calibration.json").read_text())["null"] if resume else []
    rows = []
    for k, (name, gen, n, rec) in enumerate(seeds):
        have = [r for r in old if r["seed_recording"] == name]
        rows += have
        first = 1 + max((r["replicate"] for r in have), default=-1)
        if first < n:
            out = calibrate([rec], n_per=n - first, jobs=jobs, seed=1000 + 100 * k, generator=gen, names=[name],
                            start=first, progress=lambda s: print("  " + s, file=sys.stderr, flush=True))
            rows += out["null"]
        _calibration_table(rows, [s[0] for s in seeds[:k + 1]], time.perf_counter() - t0)   # after every seed


def _calibration_table(rows, names, seconds):
    """Print the null distribution so far and write it to benchmarks/calibration.json."""
    from panto_mj.discover.selection import D_CRIT, FDR_TARGET, threshold_from_null
    vals = np.array([r["min_delta_bic"] for r in rows], float)
    out = {"null": rows, **threshold_from_null(vals)}
    print(f"parametric bootstrap of base fits: {len(vals)} replicates from {len(names)} seed recordings "
          f"({seconds:.0f} s); base-model data from the MuJoCo twin and the arc-length path, "
          f"not the fit's forward model")
    print(f"{'seed':>58} {'n':>4} {'5 %':>7} {'median':>7} {'min':>7} {'< -D_CRIT':>9}")
    for name in names:
        v = np.array([r["min_delta_bic"] for r in rows if r["seed_recording"] == name], float)
        if len(v):
            print(f"{name:>58} {len(v):>4} {np.quantile(v, 0.05):7.1f} {np.median(v):7.1f} {v.min():7.1f} "
                  f"{int(np.sum(v < -D_CRIT)):>9}")
    print("smallest ΔBIC over every candidate, quantiles: " +
          ", ".join(f"{q:.0%} {np.quantile(vals, q):.1f}" for q in (0.05, 0.25, 0.5)))
    print(f"threshold for ≤ {FDR_TARGET:.0%} false discoveries: D_crit = {out['D_crit']:.1f} "
          f"(in use: {D_CRIT:g}); at D_CRIT: {out['false_at_D_CRIT']}/{out['n']} = {out['rate_at_D_CRIT']:.1%} "
          f"(exact one-sided 95 % upper bound, Clopper–Pearson: {out['rate_upper95_at_D_CRIT']:.1%})\n",
          flush=True)
    (ROOT / "benchmarks" / "calibration.json").write_text(json.dumps(out, indent=1))


def scaling(jobs, only=None):
    """Diagnosis time on larger lattices (``only``: prefixes of the row names to run)."""
    from panto_mj.model.effects import GripCompliance, PivotViscosity
    from panto_mj.model.lattice import Lattice
    from panto_mj.model.params import ModelSpec
    from panto_mj.identify.synthetic import synthetic_recording
    lat = Lattice(20, 3, 13.0, 4)
    u = np.linspace(0, 12, 80)
    up = np.linspace(0, 12, 60)
    hold = np.concatenate([up, np.full(20, 12.0), up[::-1][1:]])      # a cycle with a 20 s hold
    # c_visc = 2 N·mm·s/rad, as in rec_21: with 1.0 the hold relaxes by less than the noise and the
    # recording fits to noise (measured: `none` in 23 s), so it timed no search
    rows = [("12x2 cycle + hold, pivot viscosity", synthetic_recording(
                ModelSpec(Lattice(12, 2, 13.0, 4), u_max=12.0, effects=[PivotViscosity()]),
                {"a": 6.5, "b": 2.0, "s": 2.2, "c_visc": 2.0}, hold, t_s=np.arange(len(hold)) * 1.0, seed=7)),
            ("12x2 cycle + hold, base model", synthetic_recording(
                ModelSpec(Lattice(12, 2, 13.0, 4), u_max=12.0), {"a": 6.5, "b": 2.0, "s": 2.2}, hold,
                t_s=np.arange(len(hold)) * 1.0, seed=8)),
            ("20x3 shipped (base model)", read_recording(ROOT / "data" / "lattice_20x3")),
            ("20x3 grip compliance 0.5 N/mm", synthetic_recording(
                ModelSpec(lat, u_max=12.0, effects=[GripCompliance()]),
                {"a": 6.5, "b": 2.0, "s": 2.2, "k_grip": 0.5}, u, seed=5))]
    print(f"{'recording':>36} {'dofs':>6} {'verdict':>12} {'effects':>24} {'wall s':>7} {'CPU s':>6}")
    for name, rec in rows:
        if only and not any(name.startswith(o) for o in only):
            continue
        t0, c0 = time.perf_counter(), cpu_seconds()
        d = diagnose([rec], jobs=jobs)
        dofs = ModelSpec(rec.lattice, u_max=12.0).build({"a": 1, "b": 1, "s": 1}).n
        eff = "+".join(e["label"] for e in d.report["effects"]) or "-"
        print(f"{name:>36} {dofs:>6} {d.report['verdict']:>12} {eff:>24} {time.perf_counter() - t0:7.0f} "
              f"{cpu_seconds() - c0:6.0f}", flush=True)


if __name__ == "__main__":
    main()
