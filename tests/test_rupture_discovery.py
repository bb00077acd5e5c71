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
