"""The rupture half of ``panto-mj reference``: the event-driven path, its events beside the curve."""
from __future__ import annotations

from ..model.rupture import with_rupture
from ..solve.rupture.events import events_path, write_events_csv, write_events_json
from ..solve.rupture.path import RuptureOptions, solve_rupture_path
from ._common import UserError, print_table


def _clean(v, floor=1e-12):
    """Round-off of a vanished reaction (no load path: |R| ~ 1e-14 N) printed as 0."""
    return 0.0 if abs(v) < floor else v


def event_rows(events):
    return [(ev.index, ev.u_mm, _clean(ev.R_before_N), _clean(ev.R_after_N), ev.energy_released_Nmm,
             "; ".join(f"pivot {e['node']}" if e["kind"] == "pivot" else
                       f"link {e['link_in_segment']} of {e['segment'][0]}-{e['segment'][1]}" for e in ev.elements))
            for ev in events]


def print_events(events, file=None):
    if not events:
        print("no element reached its threshold", file=file)
        return
    print_table(["event", "u (mm)", "R before (N)", "R after (N)", "released (N·mm)", "broken"], event_rows(events),
                ["{}", "{:.4f}", "{:.6g}", "{:.6g}", "{:.4g}", "{}"], file=file)


def write_events(events, curve, meta):
    out = [events_path(curve, "csv"), events_path(curve, "json")]
    write_events_csv(events, out[0])
    write_events_json(events, out[1], meta)
    return out


# the options of `panto-mj reference` that fix a path through rupture (stored in NAME.events.json)
REBUILD_KEYS = ("a", "b", "s", "nx", "ny", "pitch", "subdivisions", "fiber_angle", "u_max", "points", "bending",
                "pivot_rupture", "pivot_threshold", "fiber_rupture", "fiber_threshold", "distribution",
                "thresholds", "weibull_modulus", "seed", "event_tol")


def rebuild_record(args) -> dict:
    """What re-solves the same path: the options of REBUILD_KEYS and the per-element thresholds inline."""
    from ._common import read_thresholds
    out = {k: getattr(args, k, None) for k in REBUILD_KEYS}
    out["thresholds_values"] = read_thresholds(args)
    return out


def rupture_source(curve):
    """The events JSON beside a curve ``NAME.csv`` written by ``panto-mj reference`` through rupture
    (it holds the options that re-solve the path), or None when the file is not such a curve."""
    import json
    from pathlib import Path
    p = Path(events_path(curve, "json"))
    if not p.exists():
        return None
    try:
        d = json.loads(p.read_text())
    except (OSError, ValueError) as exc:
        raise UserError(f"{p}: cannot read the rupture events ({exc})") from None
    if isinstance(d, dict) and d.get("solver") == "mujoco" and isinstance(d.get("events"), list):
        return d                                   # a recording of panto-mj simulate through rupture (see states_history)
    if not isinstance(d, dict) or not isinstance(d.get("rebuild"), dict):
        raise UserError(f"{p}: no 'rebuild' record (written by an older panto-mj reference, or by simulate); "
                        f"run panto-mj reference --pivot-rupture/--fiber-rupture ... --out {curve} again")
    return d


def rupture_path_from_record(d, progress=None):
    """Re-solve the path through rupture that ``panto-mj reference`` wrote (its events JSON ``d``); the
    events must come out as recorded (same u within 10 tolerances, same elements)."""
    from argparse import Namespace

    from ..model.assembly import build_model
    from ._common import lattice_from_args, rupture_criteria_from_args
    rb = d["rebuild"]
    missing = [k for k in REBUILD_KEYS if k not in rb]
    if missing:
        raise UserError(f"the rupture events' rebuild record lacks {', '.join(missing)}")
    args = Namespace(**{k: rb[k] for k in REBUILD_KEYS})
    lat = lattice_from_args(args)
    model = build_model(lat, (args.a, args.b, args.s), u_max=args.u_max, bending=args.bending)
    model = with_rupture(model, *rupture_criteria_from_args(args, rb.get("thresholds_values")))
    res = solve_rupture_path(model, args.points, options=RuptureOptions(tol_mm=args.event_tol), progress=progress)
    want = d.get("events", [])
    same = len(res.events) == len(want) and all(
        [e["kind"] + str(e["index"]) for e in ev.elements] == [x["kind"] + str(x["index"]) for x in w["elements"]]
        and abs(ev.u_mm - w["u_mm"]) <= 10 * args.event_tol for ev, w in zip(res.events, want))
    if not same:
        raise UserError(f"re-solving the path gave other events than the file ({len(res.events)} vs {len(want)}): "
                        f"was the curve written by another panto_mj version?")
    return res


def run_reference(args, lat, model, criteria) -> int:
    model = with_rupture(model, *criteria)
    ropts = RuptureOptions(tol_mm=args.event_tol)
    res = solve_rupture_path(model, args.points, options=ropts)
    res.write_csv(args.out)
    labels = [c.label for c in model.meta["rupture"]]
    print(f"{lat.describe()}\na = {args.a:g} N/mm, b = {args.b:g} N·mm, s = {args.s:g} N·mm; "
          f"{'; '.join(labels)}\nNewton through rupture: {res.status.value} — {res.message}")
    print_events(res.events)
    print(f"wrote {args.out}")
    meta = {"specimen": lat.spec(), "criteria": labels, "tol_mm": args.event_tol,
            "status": res.status.value, "message": res.message, "rebuild": rebuild_record(args)}
    for p in write_events(res.events, args.out, meta):
        print(f"wrote {p}")
    if args.plot:
        from ..viz.plots import save
        from ..viz.sawtooth import broken_lattice, sawtooth
        save(sawtooth([("reference", res)], res.events, title=lat.describe().split(":")[0]), args.plot)
        print(f"wrote {args.plot}")
        if res.events:
            last = res.events[-1].row_after
            extra = args.plot[:-4] + ".broken.png" if args.plot.lower().endswith(".png") else args.plot + ".broken.png"
            save(broken_lattice(res, last), extra)
            print(f"wrote {extra}")
    if args.animate:
        from ..viz.animation import write_animation
        from ..viz.sawtooth import rupture_frames
        write_animation(rupture_frames(res), args.animate, fps=6.0)
        print(f"wrote {args.animate}")
    if not res.ok:
        raise UserError(f"the path stopped early: {res.message} (the CSV holds the converged points)")
    return 0


def run_simulate(args, criteria) -> int:
    """``panto-mj simulate`` through rupture: the twin's model, its criteria, the MuJoCo run."""
    from pathlib import Path

    from ..io.recording import write_recording
    from ..twin.calibrate import twin_to_model
    from ..twin.results import SimOptions
    from ..twin.rupture import simulate_rupture
    model, _ = twin_to_model(args.model)
    if args.u_max is not None:
        model = model.replace(u_max=float(args.u_max))
    model = with_rupture(model, *criteria)
    opts = SimOptions(points=args.points, u_max_mm=args.u_max, tol_N=args.tol, max_steps=args.max_steps,
                      predictor=args.predictor, tau_s=args.tau)
    log = (lambda line: print(line, file=__import__("sys").stderr)) if args.progress else None
    res = simulate_rupture(model, opts, tol_mm=args.event_tol, progress=log)
    stem = Path(args.out)
    if stem.suffix in (".csv", ".json"):
        stem = stem.with_suffix("")
    rec = res.to_recording(f"MuJoCo quasi-static simulation of {Path(args.model).name} through rupture "
                           f"(panto_mj simulate)")
    paths = list(write_recording(rec, stem))
    labels = [c.label for c in model.meta["rupture"]]
    print(f"{model.lattice.describe()}\n{'; '.join(labels)}\nMuJoCo through rupture: {res.status.value} — "
          f"{res.message}; {res.steps} steps, {res.wall_s:.3f} s")
    print_events(res.events)
    meta = {"specimen": model.lattice.spec(), "criteria": labels, "tol_mm": args.event_tol,
            "status": res.status.value, "message": res.message, "solver": "mujoco"}
    paths += write_events(res.events, f"{stem}.csv", meta)
    from ..io.rupture_states import states_path, write_states
    paths.append(write_states(res, states_path(f"{stem}.csv")))      # every point, to draw the breaks
    if args.plot:
        from ..viz.plots import save
        from ..viz.sawtooth import sawtooth
        save(sawtooth([("MuJoCo", res)], res.events), args.plot)
        paths.append(args.plot)
    print("wrote " + ", ".join(str(x) for x in paths))
    if not res.ok:
        raise UserError(f"the run stopped early: {res.message}")
    return 0


def states_history(curve, d, frames, lambdas):
    """(frames, montage) Histories of a ``panto-mj simulate`` recording through rupture, from the states file
    beside it (every point, layers apart) and its events ``d``; None when there is no states file."""
    from ..io.recording import read_recording
    from ..io.rupture_states import read_states, states_path
    from ..viz.rupture_history import states_histories
    p = states_path(curve)
    if not p.exists():
        return None
    lat = read_recording(curve).lattice
    return states_histories(lat, read_states(p, lat), d["events"], frames, lambdas)
