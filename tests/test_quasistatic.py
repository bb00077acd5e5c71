"""Quasi-static MuJoCo runs agree with the reference solver; recordings and logs are complete."""
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.cli import main
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model import build_model
from panto_mj.twin.quasistatic import SimOptions, SimStatus, simulate
from panto_mj.io.recording import read_recording
from panto_mj.solve.reference import solve_path

BEST = (6.5, 2.0, 2.2)          # N/mm, N·mm, N·mm
EQ16 = (369.9, 23.12, 4.888)


def compare(lat, abs_, bending="cosine", layout="star", **kw):
    model = build_model(lat, abs_, bending=bending)
    ref = solve_path(model, points=20, method="newton")
    res = simulate(mjcf.model_to_spec(model, layout=layout), SimOptions(points=20, **kw))
    sel = res.lam >= 0.1 - 1e-12
    dR = np.max(np.abs(res.R[sel] - ref.R[1:][sel])) / ref.R[-1]
    dX = np.max(np.abs(res.main_xy[sel] - ref.main_xy[1:][sel]))
    return res, ref, dR, dX


@pytest.mark.parametrize("abs_", [BEST, EQ16], ids=["best-fit", "eq16"])
def test_specimen_path_meets_the_accuracy_target(abs_):
    res, ref, dR, dX = compare(paper_specimen(), abs_)
    assert res.status is SimStatus.SETTLED, res.message
    assert dR <= 1e-4                       # target: max |R_mj − R_ref| / R_ref(1) over λ ∈ [0.1, 1]
    assert dX <= 0.01                       # mm
    assert np.max(res.gap_mm) < 1e-3        # mm
    # the paper's known reactions (best fit) at λ = 0.25, 0.5, 0.75, 1
    if abs_ == BEST:
        for lam, R in zip((0.25, 0.5, 0.75, 1.0), (0.0648037, 0.146478, 0.254785, 0.407395)):
            assert res.R[np.argmin(abs(res.lam - lam))] == pytest.approx(R, rel=2e-5)


@pytest.mark.parametrize("layout, bound", [("fiber", 1e-8), ("star", 1e-6)])
def test_quadratic_bending_path_agrees_to_the_settling_tolerance(layout, bound):
    """With exact (quadratic) springs the only error left is the settling tolerance (1e-10 N here)."""
    res, ref, dR, dX = compare(paper_specimen(), BEST, bending="quadratic", layout=layout, tol_N=1e-10, tol_rel=0.0)
    assert dR < bound and dX < 10 * bound
    assert np.max(res.gap_mm) < 1e-9
    for mine, theirs in ((res.Ea, ref.Ea), (res.Eb, ref.Eb), (res.Es, ref.Es)):
        np.testing.assert_allclose(mine, theirs[1:], rtol=100 * bound, atol=1e-10)


@pytest.mark.parametrize("layout", ["fiber", "forest"])
def test_other_layouts_reach_the_same_path(layout):
    res, ref, dR, dX = compare(paper_specimen(), BEST, layout=layout)
    assert res.ok and dR <= 1e-4 and dX <= 0.01


def test_quadratic_extrapolation_is_exact_on_a_quadratic_path_and_saves_steps():
    """Lagrange extrapolation of three states reproduces q(λ) = q0 + λ·q1 + λ²·q2 exactly (secant: not);
    on 20x3 the quadratic predictor reaches the reference path with fewer steps than the secant."""
    from panto_mj.twin.quasistatic import Simulator
    sim = Simulator(mjcf.generate(paper_specimen(), *BEST))
    rng = np.random.default_rng(3)
    q0, q1, q2 = (rng.normal(size=sim.m.nq) for _ in range(3))
    a0, a1, a2 = (rng.normal(size=(len(sim.C), 3)) for _ in range(3))
    path = lambda lam: (q0 + lam * q1 + lam ** 2 * q2, np.zeros(sim.m.nv), a0 + lam * a1 + lam ** 2 * a2,
                        1.0 + lam - 2.0 * lam ** 2, 0.0)
    hist = [(lam, path(lam)) for lam in (0.1, 0.25, 0.3)]
    R = sim.extrapolate(hist, 0.45, 2)
    want = path(0.45)
    np.testing.assert_allclose(sim.d.qpos, want[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(sim.m.eq_data[sim.C, 3:6], want[2], rtol=1e-12, atol=1e-12)
    assert R == pytest.approx(want[3], rel=1e-12)
    sim.extrapolate(hist, 0.45, 1)
    assert np.max(np.abs(sim.d.qpos - want[0])) > 1e-3
    # from rest (q = 0) with the tangent dq/dλ at rest, one state suffices for the same quadratic
    rest = (np.zeros(sim.m.nq), np.zeros(sim.m.nv), a0, 1.0, 0.0)
    path0 = lambda lam: (lam * q1 + lam ** 2 * q2, np.zeros(sim.m.nv), a0 + lam * a1, 1.0 + lam, 0.0)
    sim.extrapolate([(0.0, rest), (0.2, path0(0.2))], 0.5, 2, tangent=q1)
    np.testing.assert_allclose(sim.d.qpos, path0(0.5)[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(sim.m.eq_data[sim.C, 3:6], path0(0.5)[2], rtol=1e-12, atol=1e-12)
    steps = {}
    for pred in ("quadratic", "secant"):       # with plain damped steps (the Anderson mixing narrows the gap)
        res, ref, dR, dX = compare(Lattice(20, 3, 13.0, 4), BEST, predictor=pred, driver="damped")
        assert res.ok and dR <= 1e-4 and dX <= 0.01
        steps[pred] = res.steps
    assert steps["quadratic"] < 0.85 * steps["secant"]


def test_without_predictor_the_driven_grip_also_settles():
    res, ref, dR, dX = compare(paper_specimen(), BEST, predictor="none")
    assert res.ok and dR <= 1e-4


def test_per_point_log_and_status():
    res = simulate(mjcf.generate(paper_specimen(), *BEST), SimOptions(points=5))
    assert len(res.log) == 5 and res.ok
    o = res.options
    for p, R in zip(res.log, res.R):      # the criterion: tol_N + tol_rel·|R|
        assert p.settled and p.steps >= 1 and p.residual_N <= o.tol_N + o.tol_rel * abs(R) and p.gap_mm < 1e-6
    assert res.steps == sum(p.steps for p in res.log)
    np.testing.assert_allclose(res.u_mm, res.lam * 12.0, atol=1e-8)    # the grip sits at its target
    # a hopeless budget is reported, not hidden
    bad = simulate(mjcf.generate(paper_specimen(), *BEST), SimOptions(points=2, max_steps=1, tol_N=1e-14))
    assert bad.status is SimStatus.NOT_SETTLED
    assert "did not settle" in bad.message and not bad.log[0].settled


def test_simulate_command_writes_a_recording_with_energy_columns(tmp_path, capsys):
    model = tmp_path / "m.xml"
    mjcf.write_model(mjcf.generate(paper_specimen(), *BEST), model)
    assert main(["simulate", str(model), "--points", "4", "--out", str(tmp_path / "run")]) == 0
    out = capsys.readouterr().out
    assert "steps" in out and "residual" in out
    rec = read_recording(tmp_path / "run")
    assert rec.n_samples == 4 and rec.tracked_nodes == list(range(1, 12))
    assert {"Ea_Nmm", "Eb_Nmm", "Es_Nmm"} <= set(rec.extra_columns)
    np.testing.assert_allclose(rec.u_mm, [3, 6, 9, 12], atol=1e-8)
    assert rec.R_N[-1] == pytest.approx(0.407395, rel=2e-5)
    assert main(["simulate", str(tmp_path / "nope.xml"), "--out", str(tmp_path / "x")]) == 2


@pytest.mark.slow
def test_lattice_20x3_agrees_with_reference():
    res, ref, dR, dX = compare(Lattice(20, 3, 13.0, 4), BEST)
    assert res.ok and dR <= 1e-4 and dX <= 0.01 and np.max(res.gap_mm) < 1e-3


def test_command_defaults_match_the_library():
    """The CLI modules do not import MuJoCo at load time, so they repeat the defaults: keep them equal."""
    from panto_mj.cli import generate as G
    from panto_mj.cli import simulate as S
    assert (S.TOL_N, S.MAX_STEPS, S.TAU_S) == (SimOptions.tol_N, SimOptions.max_steps, SimOptions.tau_s)
    assert set(G.LAYOUTS) == set(mjcf.LAYOUTS)


def test_a_tall_tension_dominated_lattice_settles_with_heavier_damping():
    """Fibers from grip to grip (ny = nx): the steps lack the tensed links' geometric stiffness, so
    the plain damped driver escalates τ (logged per point) and still lands on the reference path; the
    adaptive driver's Anderson mixing supplies that stiffness and lands there in fewer steps."""
    lat = Lattice(2, 2, 10.0, 2)
    model = build_model(lat, BEST, bending="quadratic", u_max=2.0)
    ref = solve_path(model, points=10, method="newton")
    spec = mjcf.model_to_spec(model)
    res = simulate(spec, SimOptions(points=10, driver="damped"))
    assert res.ok, res.message
    assert np.max(np.abs(res.R - ref.R[1:])) / ref.R[-1] < 1e-4
    assert max(p.tau_s for p in res.log) > SimOptions.tau_s        # the fallback was used
    fast = simulate(spec, SimOptions(points=10))
    assert fast.ok, fast.message
    assert np.max(np.abs(fast.R - ref.R[1:])) / ref.R[-1] < 1e-4
    assert fast.steps < res.steps


@pytest.mark.slow
def test_60x10_points_cost_the_one_step_that_checks_them():
    """Quadratic predictor from the post-confirmation states: from the third point on, the predicted state is
    already settled (one step per point), and the path stays within 1e-4 of the reference."""
    model = build_model(Lattice(60, 10, 13.0, 4), BEST)
    ref = solve_path(model, points=10, method="newton")
    res = simulate(mjcf.model_to_spec(model), SimOptions(points=10))
    assert res.ok
    assert all(p.steps == 1 for p in res.log[2:])
    assert np.max(np.abs(res.R - ref.R[1:])) <= 1e-4 * ref.R[-1]
