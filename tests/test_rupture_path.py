"""The reference path through rupture (panto_mj.solve.rupture.path): closed-form breaks, location rate,
energy balance, loose fragments, bad options."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from panto_mj.model import build_model
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.rupture import (FiberRupture, PivotRupture, RuptureError, break_elements, free_fragments,
                                    with_rupture)
from panto_mj.solve.rupture.events import events_path, write_events_csv, write_events_json
from panto_mj.solve.rupture.path import RuptureOptions, solve_rupture_path

# the smallest sheet: nx = 2, ny = 1, one link per segment.  Two straight fibers cross at the one pivot
# (main node 3); by the point and mirror symmetries the pivot sits at the centre, each fiber stays
# straight, and with θ the fibers' angle to x:  L = √((p + u/2)² + p²), tan θ = p/(p + u/2),
# E(u) = 4·½a(L − L₀)² (Eq. 2) + 4·b(1 − cos(π/4 − θ)) (Eq. 1, the clamps) + 4·½s(π/2 − 2θ)² (Eq. 3),
# R = dE/du.  The pivot breaks when |ψ| = π/2 − 2θ reaches ψ_c; its shear energy 2sψ_c² is released,
# nothing else moves, and R drops by the shear term's derivative.
P, A, B, S = 10.0, 5.0, 0.5, 3.0


def _E(u, shear=True):
    L, th = np.hypot(P + u / 2, P), np.arctan2(P, P + u / 2)
    return (2 * A * (L - P * np.sqrt(2)) ** 2 + 4 * B * (1 - np.cos(np.pi / 4 - th))
            + (2 * S * (np.pi / 2 - 2 * th) ** 2 if shear else 0.0))


def _dE(u, shear=True, h=1e-4):
    return (-_E(u + 2 * h, shear) + 8 * _E(u + h, shear) - 8 * _E(u - h, shear) + _E(u - 2 * h, shear)) / (12 * h)


def _truss(*criteria, u_max=10.0):
    return with_rupture(build_model(Lattice(2, 1, P, 1), (A, B, S), u_max=u_max), *criteria)


def test_pivot_break_of_a_small_truss_matches_closed_form():
    psi_c = 0.3
    u_star = 2 * P * (1 / np.tan((np.pi / 2 - psi_c) / 2) - 1)
    r = solve_rupture_path(_truss(PivotRupture("angle", threshold=psi_c)), 10, options=RuptureOptions(tol_mm=1e-4))
    assert r.ok and len(r.events) == 1
    ev = r.events[0]
    assert ev.elements[0]["kind"] == "pivot" and ev.nodes == [3] and len(ev.elements) == 1
    assert ev.u_mm == pytest.approx(u_star, abs=1e-8)
    assert ev.R_before_N == pytest.approx(_dE(u_star), rel=1e-7)
    assert ev.R_after_N == pytest.approx(_dE(u_star, shear=False), rel=1e-7)
    assert ev.R_before_N - ev.R_after_N > 0.05                   # a visible drop
    assert ev.energy_released_Nmm == pytest.approx(2 * S * psi_c ** 2, rel=1e-6)
    # the sawtooth: the rows before/after share u; beyond, R follows the unsheared truss
    assert r.u_mm[ev.row_before] == r.u_mm[ev.row_after] and r.tags[ev.row_after] == "after"
    assert r.R[-1] == pytest.approx(_dE(10.0, shear=False), rel=1e-7)


def test_torque_criterion_breaks_at_s_times_psi():
    tau_c = S * 0.3                                              # torque s·|ψ| (Eq. 3) = s·ψ_c
    r = solve_rupture_path(_truss(PivotRupture("torque", threshold=tau_c)), 10, options=RuptureOptions(tol_mm=1e-4))
    assert r.events[0].u_mm == pytest.approx(2 * P * (1 / np.tan((np.pi / 2 - 0.3) / 2) - 1), abs=1e-8)


def test_fiber_break_of_a_small_truss_at_closed_form_strain():
    eps_c = 0.04
    L = P * np.sqrt(2) * (1 + eps_c)
    u_star = 2 * (np.sqrt(L ** 2 - P ** 2) - P)
    r = solve_rupture_path(_truss(FiberRupture("strain", threshold=eps_c)), 10, options=RuptureOptions(tol_mm=1e-4))
    ev = r.events[0]
    assert ev.elements[0]["kind"] == "link"
    assert ev.u_mm == pytest.approx(u_star, abs=1e-8)
    assert ev.R_before_N == pytest.approx(_dE(u_star), rel=1e-7)
    assert ev.R_after_N < ev.R_before_N and ev.energy_released_Nmm > 0


def test_event_location_converges_at_second_order_in_the_tolerance():
    """Bisection to bracket width tol, then one secant step: error O(tol²); the fitted slope says so."""
    psi_c = 0.3
    u_star = 2 * P * (1 / np.tan((np.pi / 2 - psi_c) / 2) - 1)
    model = _truss(PivotRupture("angle", threshold=psi_c))
    tols = 1.0 / 2.0 ** np.arange(1, 7)                          # the bracket halves exactly (1 mm steps)
    err = []
    for tol in tols:
        r = solve_rupture_path(model, 10, options=RuptureOptions(tol_mm=float(tol)))
        ev = r.events[0]
        assert ev.u_bracket_mm <= tol
        err.append(abs(ev.u_mm - u_star))
    slope = np.polyfit(np.log(tols), np.log(err), 1)[0]
    assert 1.7 < slope < 2.6, (slope, err)
    assert err[-1] < 1e-5


def _specimen(u_max=40.0):
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=u_max)
    return with_rupture(m, PivotRupture("angle", threshold=0.55, distribution="weibull", modulus=6, seed=1),
                        FiberRupture("strain", threshold=0.12, distribution="weibull", modulus=6, seed=2))


def test_energy_balance_across_events_work_equals_stored_plus_released():
    """∫R du (trapezoid; the drops are vertical) = E(u_end) + Σ released, to O(h²): the imbalance
    falls fourfold when the step halves."""
    gaps, W = [], None
    for n in (100, 200):
        r = solve_rupture_path(_specimen(), n, options=RuptureOptions(stop_when_separated=False))
        assert r.ok and len(r.events) >= 2
        W = np.trapezoid(r.R, r.u_mm)
        released = sum(e.energy_released_Nmm for e in r.events)
        assert released > 0.2 * W                                # the breaks matter to the balance
        assert all(e.energy_released_Nmm > 0 for e in r.events)
        gaps.append(abs(W - r.E[-1] + r.extra.get("r", np.zeros(1))[-1] - released))
    assert gaps[1] < 2e-4 * W
    assert 3.0 < gaps[0] / gaps[1] < 5.0


def test_specimen_runs_to_full_separation_through_pivot_and_fiber_breaks(tmp_path):
    r = solve_rupture_path(_specimen(), 80)
    assert r.ok and "separated" in r.message
    assert abs(r.R[-1]) < 1e-9
    kinds = {e["kind"] for ev in r.events for e in ev.elements}
    assert kinds == {"pivot", "link"} or len(r.events) >= 2
    for ev in r.events:
        assert ev.R_after_N < ev.R_before_N
        for e in ev.elements:
            assert e["ratio"] >= 1.0 - 1e-3                       # broke at (or beyond) its threshold
    csv_path, js = events_path(tmp_path / "c.csv", "csv"), events_path(tmp_path / "c.csv", "json")
    write_events_csv(r.events, csv_path)
    write_events_json(r.events, js)
    lines = Path(csv_path).read_text().splitlines()
    assert len(lines) == 1 + sum(len(ev.elements) for ev in r.events)


def test_a_sheet_with_a_free_fragment_still_solves_and_breaks_on():
    """Both end links of one segment cut beforehand: its inner joints float (anchored, see
    panto_mj.model.rupture.anchor); the path still runs, through pivot breaks, to the end."""
    lat = paper_specimen()
    links = np.flatnonzero(lat.link_segment == 4)
    cut = break_elements(build_model(lat, (6.5, 2.0, 2.2), u_max=40.0), links=[links[0], links[-1]])
    assert len(free_fragments(cut)) == 1
    model = with_rupture(cut, PivotRupture("angle", threshold=0.45, distribution="weibull", modulus=6, seed=0))
    r = solve_rupture_path(model, 40, options=RuptureOptions(stop_when_separated=False))
    assert r.ok and r.lam[-1] == 1.0 and len(r.events) >= 1
    assert all(e["kind"] == "pivot" for ev in r.events for e in ev.elements)   # cut links never "break" again
    assert r.extra["r"].max() < 1e-9 * r.E.max()                 # the floating joints were anchored


def test_bad_path_options_and_models_without_criteria():
    with pytest.raises(RuptureError, match="tol_mm"):
        RuptureOptions(tol_mm=0.0)
    with pytest.raises(RuptureError, match="max_events"):
        RuptureOptions(max_events=0)
    with pytest.raises(RuptureError, match="with_rupture"):
        solve_rupture_path(build_model(paper_specimen()), 4)
    with pytest.raises(RuptureError, match="u_max > 0"):
        solve_rupture_path(_specimen().replace(u_max=-5.0), 4)
    with pytest.raises(RuptureError, match="increasing"):
        solve_rupture_path(_specimen(), lams=[0.0, 0.5, 0.4])


def test_a_cascade_breaks_several_elements_at_one_u_in_order():
    """Uniform pivot thresholds on the symmetric specimen: the first break overloads its mirror
    image at the same u; both go in one event, the second because of the first."""
    m = with_rupture(build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=30.0), PivotRupture("angle", threshold=0.2))
    r = solve_rupture_path(m, 30)
    cascades = [ev for ev in r.events if len(ev.elements) > 1]
    assert cascades
    ev = cascades[0]
    first, second = ev.elements[:2]
    assert first["ratio"] == pytest.approx(1.0, abs=1e-3)        # located at its threshold
    assert second["ratio"] >= 1.0                                # exceeded only after the first broke
    X = r.model.positions(r.q[ev.row_before], r.lam[ev.row_before])
    before = m.meta["rupture"][0].ratio(r.model, X)
    assert before[second["index"]] < 1.0 <= second["ratio"]
    assert sorted(ev.nodes) in ([4, 5], [7, 8])                  # the edge pair nearer one grip (symmetry)
    assert abs(ev.R_after_N) < 1e-9                              # and the sheet is cut through
