"""Rupture in discovery: force drops, the forward model through breaks, threshold estimation, diagnose."""
import json
from pathlib import Path

import numpy as np
import pytest

from panto_mj.discover.rupture.drops import K_DROP, detect_drops, drop_statistics
from panto_mj.discover.locate import estimate_sigma
from panto_mj.discover.rupture import estimate_rupture, rupture_candidates
from panto_mj.discover.rupture.effect import NEVER, FoundRupture
from panto_mj.identify.rupture.forward import RuptureForward
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import make_recording, read_recording
from panto_mj.model.effects.compose import compatible
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.model.rupture import FiberRupture, bound_criteria
from panto_mj.solve.rupture.path import RuptureOptions, solve_rupture_path

ROOT = Path(__file__).resolve().parents[1]
BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
TRUTH = FiberRupture("strain", 0.009, distribution="weibull", seed=3)     # links 20 then 47 break (specimen)


def _exact(u, effect=TRUTH, theta=None):
    lat = paper_specimen()
    spec = ModelSpec(lat, u_max=float(np.max(u)), effects=[effect])
    f = RuptureForward(make_recording(lat, u, np.zeros_like(u)), spec, max_points=10 ** 6, tol_mm=1e-6)
    pred = f.predict({**BASE, effect.pname: effect.threshold, **(theta or {})})
    return pred, f.last_path


def _noisy(u, xy=True, seed=1):
    pred, path = _exact(u)
    r = np.random.default_rng(seed)
    R = pred.R + 0.002 * r.standard_normal(len(u))
    pos = pred.xy + 0.05 * r.standard_normal(pred.xy.shape) if xy else None
    sig = {"R_N": 0.002, **({"xy_mm": 0.05} if xy else {})}
    return make_recording(paper_specimen(), u, R, xy=pos, sigma=sig), path


def test_drops_of_a_synthetic_sawtooth_are_found_where_the_events_are():
    u = np.linspace(0, 13, 200)
    rec, path = _noisy(u)
    drops = detect_drops(rec, 0.002)
    assert len(path.events) == 2 and len(drops) == 2
    for d, ev in zip(drops, path.events):
        assert d.u_before_mm < ev.u_mm <= d.u_after_mm              # the event lies between the two samples
        assert d.size_N == pytest.approx(ev.R_before_N - ev.R_after_N, abs=0.03)
        assert d.z > K_DROP


def test_no_drop_on_elastic_loading_unloading_or_smooth_softening():
    lat = paper_specimen()
    up = np.linspace(0, 12, 80)
    u = np.concatenate([up, np.full(10, 12.0), up[::-1][1:], up[1:]])
    rec = synthetic_recording(ModelSpec(lat), BASE, u, seed=5)
    assert detect_drops(rec, estimate_sigma(rec)["R_N"]) == []
    # a large smooth decrease (the force falls from 0.41 N to 0 while the grip goes back) is no drop
    z = drop_statistics(rec, 0.002)
    assert z.min() > -K_DROP
    assert np.ptp(rec.R_N[~np.isnan(rec.R_N)]) > 100 * 0.002


def test_shipped_recordings_without_rupture_show_no_drop():
    key = json.loads((ROOT / "tests" / "concealed_key.json").read_text())
    n = 0
    for name, k in key.items():
        if any("rupture" in e for e in k.get("effects", [k["verdict"]])):
            continue
        rec = read_recording(ROOT / "data" / "concealed" / name)
        if rec.mass is not None:           # dynamic (rec_46 …): a ringing reaction; rupture is not estimated
            continue
        assert detect_drops(rec, estimate_sigma(rec)["R_N"]) == [], name
        n += 1
    assert n >= 35


def test_forward_through_breaks_matches_the_exact_path_and_unloads_elastically():
    up = np.linspace(0, 13, 120)
    u = np.concatenate([up[:90], np.linspace(up[89], 4.0, 25)[1:], np.linspace(4.0, 13.0, 60)[1:]])
    exact, path = _exact(u)
    lat = paper_specimen()
    coarse = RuptureForward(make_recording(lat, u, np.zeros_like(u)),
                            ModelSpec(lat, u_max=13.0, effects=[TRUTH]), max_points=40)
    pred = coarse.predict({**BASE, "eps_break": 0.009})
    assert np.max(np.abs(pred.R - exact.R)) < 2e-4                    # 40-point grid vs every sample, N
    # the unloading branch after the first break is elastic: reloading retraces it
    top = 89
    down = np.arange(top + 1, top + 25)
    back = np.arange(top + 25, len(u))
    for i in down[::6]:
        j = back[np.argmin(np.abs(u[back] - u[i]))]
        if abs(u[j] - u[i]) < 1e-9:
            assert exact.R[j] == pytest.approx(exact.R[i], abs=1e-7)
    assert np.all(np.diff(exact.R[down]) < 0)                         # force falls as the grip goes back
    ev = path.events[0]
    assert ev.R_after_N < ev.R_before_N


def test_found_rupture_breaks_only_its_elements_and_does_not_compose_with_the_other_target():
    lat = paper_specimen()
    eff = FoundRupture("link", "strain", [20, 47], [0.004, 0.007])
    m = ModelSpec(lat, u_max=13.0, effects=[eff]).build({**BASE, "eps_break_1": 0.004, "eps_break_2": 0.007})
    thr = bound_criteria(m)[0].thresholds
    assert thr[20] == 0.004 and thr[47] == 0.007 and np.sum(thr < NEVER) == 2
    assert eff.where(lat)["segments"] == [[9, 10], [9, 11]]
    assert not compatible([eff, FoundRupture("pivot", "angle", [3], [0.2])])
    p = solve_rupture_path(m, points=30, options=RuptureOptions(tol_mm=1e-4))
    assert [e["index"] for ev in p.events for e in ev.elements] == [20, 47]


def test_no_drop_means_no_rupture_candidate():
    rec = synthetic_recording(ModelSpec(paper_specimen()), BASE, np.linspace(0, 12, 60), seed=2)
    rec.sigma = {"R_N": 0.002}
    pool, skipped = rupture_candidates([rec])
    assert pool == [] and {s["name"] for s in skipped} == {"pivot_rupture", "fiber_rupture"}
    assert all("no force drop" in s["skipped"] for s in skipped)


@pytest.mark.slow
def test_threshold_and_element_recovered_within_the_stated_uncertainty():
    u = np.linspace(0, 13, 150)
    rec, path = _noisy(u, xy=True, seed=4)
    out = estimate_rupture(rec, "link")
    drops = out["effect"].info["drops"]
    assert len(drops) == len(path.events) == 2
    for d, ev in zip(drops, path.events):
        true = ev.elements[0]
        assert abs(d["threshold"] - true["threshold"]) <= 3 * d["stderr"]
        assert d["stderr"] < 0.1 * d["threshold"]
        # the element that broke is the one named, or among the equally plausible ones (same segment)
        assert true["index"] in [e["index"] for e in d["equally_plausible"]]
        assert d["element"]["segment"] == true["segment"]
    res = out["res"]
    assert res.chi2 / res.dof < 1.5                                   # the refit follows the sawtooth
    assert "eps_break_1" in res.names and res.stderr["eps_break_1"] > 0


@pytest.mark.slow
def test_without_positions_symmetric_links_are_reported_as_equally_plausible():
    u = np.linspace(0, 13, 150)
    rec, path = _noisy(u, xy=False, seed=4)
    out = estimate_rupture(rec, "link")
    d = out["effect"].info["drops"][0]
    segs = {tuple(e["segment"]) for e in d["equally_plausible"]}
    assert len(segs) >= 2                       # mirror images of the sheet give the same drop
    assert tuple(path.events[0].elements[0]["segment"]) in segs


@pytest.mark.slow
def test_diagnose_names_fiber_rupture_where_and_threshold():
    from panto_mj.discover.diagnose import diagnose
    u = np.linspace(0, 13, 200)
    rec, path = _noisy(u, xy=True, seed=1)
    rep = diagnose([rec], jobs=1).report
    assert rep["verdict"] == "explained"
    e = rep["effects"][0]
    assert e["name"] == "fiber_rupture" and e["units"]["eps_break_1"] == "–"
    assert e["where"]["segments"][0] == path.events[0].elements[0]["segment"]
    true = path.events[0].elements[0]["threshold"]
    assert abs(e["parameters"]["eps_break_1"] - true) <= 3 * e["stderr"]["eps_break_1"]
    rup = e["rupture"]
    for k in ("criterion", "drops", "ambiguous", "ambiguity_note", "criterion_note"):
        assert k in rup
    for k in ("u_after_mm", "size_N", "element", "threshold", "stderr", "bracket", "equivalent",
              "equally_plausible"):
        assert k in rup["drops"][0]
    assert "Rupture (fiber_rupture" in rep["explanation"]


@pytest.mark.slow
def test_rupture_with_a_weak_pivot_places_the_pivot_on_the_intact_samples():
    from panto_mj.discover.search import Task
    from panto_mj.discover.selection import evidence
    from panto_mj.model.effects import LocalDefect
    from panto_mj.model.effects.compose import compose
    lat = paper_specimen()
    u = np.linspace(0, 13, 200)
    truth = FiberRupture("strain", 0.009, distribution="weibull", seed=4)
    spec = ModelSpec(lat, u_max=13.0, effects=compose([LocalDefect(pivot=7)]) + [truth])
    f = RuptureForward(make_recording(lat, u, np.zeros_like(u)), spec, max_points=10 ** 6, tol_mm=1e-6)
    p = f.predict({**BASE, "defect_factor": 0.2, "eps_break": 0.009})
    r = np.random.default_rng(8)
    rec = make_recording(lat, u, p.R + 0.002 * r.standard_normal(len(u)),
                         xy=p.xy + 0.05 * r.standard_normal(p.xy.shape), sigma={"R_N": 0.002, "xy_mm": 0.05})
    alone = estimate_rupture(rec, "link")
    eff, res = alone["effect"], alone["res"]
    st = {**{k: res.params[k] for k in ("a", "b", "s")}, "defect_factor": 0.5,
          **{q.name: v for q, v in zip(eff.params, eff.values)}}
    out = Task("joint", [eff, LocalDefect(pivot=4)], [rec], st, max_nfev=25)()   # proposed at the wrong pivot
    joint = out["res"]
    assert "local_defect@pivot7" in [e.label() for e in joint.spec.effects]
    assert joint.params["defect_factor"] == pytest.approx(0.2, abs=0.03)
    assert evidence(res, joint)["D"] < -100
    assert joint.chi2 / joint.dof < 1.3


# ---- issue 21: cascades, breaks that pay for themselves, the element per drop from every channel ----

def _sheet(lat, effect, u, xy=True, seed=1):
    """A noisy recording of a sheet that breaks, made by the reference path at every sample (not the fit's
    40-point grid), cut three samples after the sheet separates; (recording, exact path)."""
    spec = ModelSpec(lat, u_max=float(np.max(u)), effects=[effect])
    f = RuptureForward(make_recording(lat, u, np.zeros_like(u)), spec, max_points=10 ** 6, tol_mm=1e-6)
    pred = f.predict({**BASE, effect.pname: effect.threshold})
    loaded = np.flatnonzero(np.abs(pred.R) > 1e-6)
    n = min(len(u), loaded[-1] + 4)
    r = np.random.default_rng(seed)
    R = pred.R[:n] + 0.002 * r.standard_normal(n)
    pos = pred.xy[:n] + 0.05 * r.standard_normal(pred.xy[:n].shape) if xy else None
    sig = {"R_N": 0.002, **({"xy_mm": 0.05} if xy else {})}
    return make_recording(lat, u[:n], R, xy=pos, sigma=sig), f.last_path


def _nodes(drop):
    return [x["element"]["node"] for x in drop["elements"]]


def test_counts_and_cascade_bounds_in_the_report():
    from panto_mj.discover.rupture.greedy import counts
    from panto_mj.discover.rupture.report import rupture_report
    lat = paper_specimen()
    el = lambda i: {"kind": "pivot", "index": i, "node": int(lat.pivots[i]) + 1, "nodes": [], "segment": None}
    eq = {"criterion": "torque", "threshold": 0.5, "bracket": [0.4, 0.6]}
    drops = [{"drop": 1, "u_after_mm": 8.2, "size_N": 0.2, "element": el(4), "threshold": 0.25, "stderr": 0.01,
              "equivalent": eq, "cascade": True, "equally_plausible": [el(4), el(5)],
              "elements": [{"element": el(4), "bound": "bracket", "threshold": 0.25},
                           {"element": el(5), "bound": "upper", "threshold": 0.3, "upper_bound": 0.3}]},
             {"drop": 2, "u_after_mm": 9.0, "size_N": 0.05, "element": None, "elements": [],
              "equally_plausible": []}]
    c = counts(drops)
    assert c == {"n_drops": 2, "n_events": 1, "n_elements": 2, "n_cascades": 1}
    eff = FoundRupture("pivot", "angle", [4, 5], [0.25, 0.28], {"drops": drops, "criterion": "angle",
                                                                "positions": True})
    rep = rupture_report({}, eff)
    assert (rep["n_drops"], rep["n_events"], rep["n_elements"], rep["unexplained_drops"]) == (2, 1, 2, [2])
    assert "upper bound" in rep["bound_note"] and "not the order" in rep["ambiguity_note"]


@pytest.mark.slow
def test_two_pivot_cascade_is_one_event_with_an_upper_bound_and_the_model_reproduces_it():
    from panto_mj.discover.report import chi2_dof_per_channel
    from panto_mj.model.rupture import PivotRupture
    truth = PivotRupture("angle", 0.30, distribution="weibull", modulus=12.0, seed=3)   # pivots 7, 8 at 8.15 mm
    rec, path = _sheet(paper_specimen(), truth, np.linspace(0, 13, 160), xy=True, seed=21)
    assert len(path.events) == 1 and len(path.events[0].elements) == 2
    out = estimate_rupture(rec, "pivot")
    info = out["effect"].info
    assert (info["n_drops"], info["n_events"], info["n_elements"], info["n_cascades"]) == (1, 1, 2, 1)
    d = info["drops"][0]
    true = {e["node"]: e["threshold"] for e in path.events[0].elements}
    assert set(_nodes(d)) == set(true)                                # the set of the cascade
    first, second = d["elements"]
    t_first = path.events[0].elements[0]["threshold"]
    assert abs(first["threshold"] - t_first) <= 3 * first["stderr"]
    assert second["bound"] == "upper" and second["upper_bound"] == second["threshold"]
    # the order inside the event is not identified (mirror pivots): whichever is named second, its true
    # threshold is below the bound, and the bound is tight (within 10 % of the larger true threshold)
    assert true[second["element"]["node"]] <= second["upper_bound"] + 2 * second["stderr"]
    # the bound is the criterion just after the previous break at the sample after the drop: on the true
    # sheet, the named first pivot broken there, the named second's |ψ| (a, b, s estimated: within 3 SE
    # of the propagated uncertainty of a, b, s, and 1 % for the location of the state)
    from panto_mj.model.rupture import anchor_free_fragments, break_elements
    from panto_mj.model.rupture.criteria import BoundCriterion
    from panto_mj.solve.relax import descend, equilibrium
    m = ModelSpec(paper_specimen(), u_max=float(np.max(rec.u_mm))).build(BASE)
    q, lam_a = np.zeros(m.n), d["u_after_mm"] / float(np.max(rec.u_mm))
    for lam in np.linspace(0, lam_a, 30)[1:]:
        q = equilibrium(m, q, lam).u
    X = m.positions(q, lam_a)
    mb = break_elements(m, pivots=[first["element"]["node"] - 1])
    from panto_mj.model.rupture import extend_positions
    X = extend_positions(X, m, mb)
    mb, _ = anchor_free_fragments(mb, X)
    qb = descend(mb, mb.displacements(X), lam_a).u
    crit = BoundCriterion("pivot", "angle", "rad", np.ones(len(m.lattice.pivots)), "")
    bound_true = crit.measure(mb, mb.positions(qb, lam_a))[second["index"]]
    assert abs(second["upper_bound"] - bound_true) <= 3 * second["stderr"] + 0.01 * bound_true
    assert {e["node"] for e in d["equally_plausible"]} >= set(true)
    rn = d["rejected_next"]                         # why the cascade stopped: no third break pays
    assert rn is not None and (rn["evidence_D"] is None or rn["evidence_D"] >= -20)
    # the improved model breaks both in one event, at the recorded drop
    res = out["res"]
    model = res.spec.build(res.params)
    p = solve_rupture_path(model, points=60, options=RuptureOptions(tol_mm=1e-3))
    assert len(p.events) == 1 and {e["node"] for e in p.events[0].elements} == set(true)
    assert d["u_before_mm"] < p.events[0].u_mm <= d["u_after_mm"]
    assert all(v <= 1.5 for v in chi2_dof_per_channel(res).values())


def _weibull_12x2():
    from panto_mj.model.lattice import Lattice
    from panto_mj.model.rupture import PivotRupture
    # pivots 18, 12, 11, then 23 and 24 together, 17 between u = 15 and 26 mm (reference path)
    return Lattice(12, 2, 13.0, 4), PivotRupture("angle", 0.34, distribution="weibull", modulus=10.0, seed=69)


@pytest.mark.slow
def test_five_event_weibull_sheet_with_positions_recovered_element_by_element_in_order():
    from panto_mj.discover.report import chi2_dof_per_channel
    lat, truth = _weibull_12x2()
    rec, path = _sheet(lat, truth, np.linspace(0, 26, 200), xy=True, seed=5)
    assert len(path.events) == 5
    out = estimate_rupture(rec, "pivot")
    info = out["effect"].info
    assert (info["n_events"], info["n_elements"]) == (5, 6)
    for d, ev in zip([d for d in info["drops"] if d["elements"]], path.events):
        assert d["u_before_mm"] < ev.u_mm <= d["u_after_mm"]
        assert set(_nodes(d)) == {e["node"] for e in ev.elements}
        if len(ev.elements) == 1:
            assert _nodes(d) == [ev.elements[0]["node"]]
    assert all(v <= 1.5 for v in chi2_dof_per_channel(out["res"]).values())


@pytest.mark.slow
def test_force_only_weibull_sheet_does_not_inflate_the_count_of_breaks():
    lat, truth = _weibull_12x2()
    rec, path = _sheet(lat, truth, np.linspace(0, 26, 200), xy=False, seed=6)
    out = estimate_rupture(rec, "pivot")
    info = out["effect"].info
    n_true = sum(len(ev.elements) for ev in path.events)
    assert info["n_events"] == len(path.events) == 5
    assert info["n_elements"] <= n_true
    # the first event: the named element or a mirror image of it broke (later events are not asserted: once
    # a mirror image is broken, force alone does not always follow the same image; measured: the second
    # event named one of pivots 13, 17, 23 for the true 12)
    d0 = next(d for d in info["drops"] if d["elements"])
    assert {e["node"] for e in path.events[0].elements} & {e["node"] for e in d0["equally_plausible"]}


def test_prescribed_breaks_between_samples_predict_what_the_thresholds_do_and_are_smooth_in_a():
    from panto_mj.identify.rupture.prescribed import PrescribedBreaks
    lat = paper_specimen()
    u = np.concatenate([np.linspace(0, 11, 60), np.linspace(11, 6, 8)[1:], np.linspace(6, 13, 20)[1:]])
    exact, path = _exact(u)
    events = []
    for ev in path.events:                        # anywhere between the two samples around the event
        i = int(np.searchsorted(u[:60], ev.u_mm)) if ev.u_mm < 11 else 60 + 7 + int(np.searchsorted(u[67:], ev.u_mm))
        lo, hi = u[i - 1], u[i]
        events.append((lo + 0.3 * (hi - lo), [], [e["index"] for e in ev.elements]))
    rec = make_recording(lat, u, np.zeros_like(u))
    f = PrescribedBreaks(rec, ModelSpec(lat, u_max=13.0), events=events, max_points=10 ** 6)
    pred = f.predict(BASE)
    assert np.max(np.abs(pred.R - exact.R)) < 1e-6                  # N
    on = u <= path.u_mm[-1]                       # the exact path stops once the sheet has separated
    assert np.max(np.abs(pred.xy[on] - exact.xy[on])) < 1e-5        # mm
    # smooth in a: the central second difference of R is O(h²) smaller than the first
    Rs = [f.predict({**BASE, "a": 6.5 + h}).R for h in (-1e-3, 0.0, 1e-3)]
    d1, d2 = np.abs(Rs[2] - Rs[0]).max(), np.abs(Rs[2] - 2 * Rs[1] + Rs[0]).max()
    assert d2 < 1e-2 * d1
