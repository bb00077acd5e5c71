"""The MuJoCo twin breaks too (panto_mj.twin.rupture): same events as the reference, same R after each."""
from __future__ import annotations

import mujoco
import numpy as np
import pytest

from panto_mj.cli.main import main
from panto_mj.model import build_model
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.rupture import FiberRupture, PivotRupture, RuptureError, break_elements, with_rupture
from panto_mj.solve.rupture.path import solve_rupture_path
from panto_mj.twin.results import SimOptions
from panto_mj.twin.rupture import _Run, simulate_rupture


def _places(events):
    return [[(e["kind"], e["index"]) for e in ev.elements] for ev in events]


def _compare(model, points, max_steps=1000, u_tol_mm=2e-3):
    ref = solve_rupture_path(model, points)
    mj = simulate_rupture(model, SimOptions(points=points, max_steps=max_steps))
    assert ref.ok and mj.ok, (ref.message, mj.message)
    assert len(ref.events) >= 2
    assert _places(mj.events) == _places(ref.events)                 # same elements, same order
    Rmax = float(np.max(np.abs(ref.R)))
    for a, b in zip(ref.events, mj.events):
        assert abs(a.R_after_N - b.R_after_N) <= 1e-3 * Rmax
        assert abs(a.R_before_N - b.R_before_N) <= 1e-3 * Rmax
        assert abs(a.u_mm - b.u_mm) <= u_tol_mm                       # both located to 1e-3 mm brackets
    return ref, mj


def _specimen():
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=40.0)
    return with_rupture(m, PivotRupture("angle", threshold=0.55, distribution="weibull", modulus=6, seed=1),
                        FiberRupture("strain", threshold=0.12, distribution="weibull", modulus=6, seed=2))


def test_specimen_breaks_in_mujoco_as_in_the_reference():
    ref, mj = _compare(_specimen(), 40)
    assert "separated" in mj.message and mj.R[-1] == pytest.approx(0.0, abs=1e-9)


def test_specimen_fibers_break_in_mujoco_as_in_the_reference():
    m = with_rupture(build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=40.0),
                     FiberRupture("strain", threshold=0.02, distribution="weibull", modulus=6, seed=2))
    ref, mj = _compare(m, 40)
    assert {e["kind"] for ev in ref.events for e in ev.elements} == {"link"}


def test_breaking_switches_the_connect_off_and_zeroes_the_springs():
    m = _specimen()
    run = _Run(m, SimOptions(points=4, u_max_mm=40.0), 1e-3, 1000, None)
    tw = run.tw
    c = int(m.lattice.pivots[3])                                      # main node 6
    eqs = run.pivot_eq[c]
    assert len(eqs) == 1 and all(run.sim.d.eq_active[e] for e in eqs)
    run.apply_break("pivot", 3)
    assert not any(run.sim.d.eq_active[e] for e in eqs)
    zeroed = [e for e in np.flatnonzero(m.lattice.quad_pivot == c)]
    for e in zeroed:
        kind, i = tw.elements[(2, int(e))]
        k = tw.m.jnt_stiffness[i] if kind == "joint" else tw.m.tendon_stiffness[i]
        assert k == 0.0
    run.apply_break("link", 10)
    ref = break_elements(m, pivots=[c], links=[10])
    for fi, f in enumerate(ref.families[:3]):
        for e, k in enumerate(f.k):
            kind, i = tw.elements[(fi, e)]
            kk = tw.m.jnt_stiffness[i] if kind == "joint" else tw.m.tendon_stiffness[i]
            assert (kk == 0.0) == (k == 0.0)
    assert mujoco.mj_name2id(tw.m, mujoco.mjtObj.mjOBJ_EQUALITY, f"pin_N{c + 1}_c1") in eqs


def test_twin_criteria_read_each_fibers_own_geometry():
    """Before any break the twin's criteria equal the reference's at the same (settled) state."""
    m = _specimen()
    run = _Run(m, SimOptions(points=4, u_max_mm=40.0), 1e-3, 1000, None)
    run.settle(8.0)
    ref = solve_rupture_path(m, lams=[0.0, 0.2])
    X = ref.model.positions(ref.q[-1], 0.2)
    for c, r in zip(run.crit, run.ratios()):
        assert np.allclose(r, c.ratio(m, X), rtol=1e-5, atol=1e-6)


def test_simulate_rupture_refuses_bad_input():
    with pytest.raises(RuptureError, match="with_rupture"):
        simulate_rupture(build_model(paper_specimen()))
    with pytest.raises(RuptureError, match="tol_mm"):
        simulate_rupture(_specimen(), tol_mm=-1.0)


@pytest.mark.slow
def test_simulate_command_with_rupture_writes_recording_and_events(tmp_path, capsys):
    xml = tmp_path / "spec.xml"
    assert main(["generate", "--a", "6.5", "--b", "2", "--s", "2.2", "--u-max", "16", "-o", str(xml)]) == 0
    out = tmp_path / "sim"
    assert main(["simulate", str(xml), "--points", "8", "--pivot-rupture", "angle", "--pivot-threshold", "0.45",
                 "--out", str(out), "--plot", str(tmp_path / "saw.png")]) == 0
    from panto_mj.io.recording import read_recording
    rec = read_recording(out)
    assert (tmp_path / "sim.events.csv").exists() and (tmp_path / "sim.events.json").exists()
    assert (tmp_path / "sim.states.npz").exists()
    text = capsys.readouterr().out
    assert "pivot" in text
    ev = __import__("json").loads((tmp_path / "sim.events.json").read_text())["events"]
    assert ev and np.sum(np.isclose(rec.u_mm, ev[0]["u_mm"])) == 2    # before and after the drop, at one u


@pytest.mark.slow
def test_20x3_breaks_in_mujoco_as_in_the_reference():
    """All 8 events (7 single pivots, then a cascade of 2) in the same order, R before and after each
    within 1e-3 of max R.  Needs the geometric armature of the tensed links (twin.rupture: without it
    MuJoCo stalls at u = 48 mm).  The events' u agree to 0.02 mm, not to the 1e-3 mm brackets: the
    twin's settled states are 1e-4 of R off the reference already intact at u = 42 mm (last run: 1.3e-4,
    7.6e-5 without the armature) and the pivots' shear moves with them."""
    m = build_model(Lattice(20, 3, 13.0, 4), (6.5, 2.0, 2.2), u_max=60.0)
    m = with_rupture(m, PivotRupture("angle", threshold=0.5, distribution="weibull", modulus=8, seed=1),
                     FiberRupture("strain", threshold=0.12, distribution="weibull", modulus=8, seed=2))
    ref, mj = _compare(m, 30, max_steps=2000, u_tol_mm=0.02)
    assert len(ref.events) == 8 and mj.ok


def test_layers_layout_reaches_the_reference_path_intact():
    """The rupture twin's layout (star trees split per fiber layer at the pivots) is the same sheet."""
    from panto_mj.solve.reference import solve_path
    from panto_mj.twin.quasistatic import simulate
    from panto_mj.twin.spec import model_to_spec
    model = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    res = simulate(model_to_spec(model, layout="layers"), SimOptions(points=10))
    ref = solve_path(model, 10, "newton")
    assert res.ok
    assert np.max(np.abs(res.R - ref.R[1:])) < 1e-5 * ref.R[-1]
    assert np.max(np.abs(res.main_xy - ref.main_xy[1:])) < 1e-4
