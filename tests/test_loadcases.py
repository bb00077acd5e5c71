"""The tests as boundary-condition sets: shear, point load, compression (limit point), bad options."""
import numpy as np
import pytest

from panto_mj.model import build_model
from panto_mj.model.estimates import eq16
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.loading import LoadCase, LoadCaseError
from panto_mj.solve.load_control import LoadControlled, solve_load_path
from panto_mj.solve.reference import solve_path
from panto_mj.solve.solvers import Status

CASES = [LoadCase("shear"), LoadCase("point_load"), LoadCase("point_load", node=9, direction_deg=30.0),
         LoadCase("compression", misalignment_deg=0.5)]
IDS = ["shear", "point_load", "point_load_9_30deg", "compression"]


def _fd(f, x, h=1e-6):
    return np.array([(f(x + h * e) - f(x - h * e)) / (2 * h) for e in np.eye(len(x))]).T


@pytest.mark.parametrize("alpha", [90.0, 60.0])
@pytest.mark.parametrize("test", CASES, ids=IDS)
def test_gradient_hessian_and_reaction_match_finite_differences(test, alpha):
    model = build_model(Lattice(4, 2, 5.0, 2, fiber_angle_deg=alpha), (6.5, 2.0, 2.2), u_max=3.0, test=test)
    rng = np.random.default_rng(7)
    for _ in range(2):
        q, lam = rng.normal(0, 0.3, model.n), rng.uniform(-0.5, 1.0)
        ev = model.evaluate(q, lam)
        g = _fd(lambda x: np.atleast_1d(model.evaluate(x, lam, False).E), q)[0]
        np.testing.assert_allclose(ev.s, g, atol=1e-6 * np.abs(g).max())
        H = _fd(lambda x: model.evaluate(x, lam, False).s, q)
        np.testing.assert_allclose(ev.K.toarray(), H, atol=1e-6 * np.abs(H).max())
        d = (model.residual(q, lam + 1e-6) - model.residual(q, lam - 1e-6)) / 2e-6
        np.testing.assert_allclose(ev.dsdl, d, atol=1e-6 * np.abs(d).max())
        # R is the work-conjugate of the travel along the test's direction: dE/du
        E = lambda l: model.evaluate(q, l, False).E
        np.testing.assert_allclose(ev.R * model.u_max, (E(lam + 1e-6) - E(lam - 1e-6)) / 2e-6, rtol=1e-6)
        R = lambda l: model.evaluate(q, l, False).R
        np.testing.assert_allclose(ev.dRdl, (R(lam + 1e-6) - R(lam - 1e-6)) / 2e-6, rtol=1e-6, atol=1e-9)
    # the load-controlled problem's bordered tangent too
    prob = LoadControlled(model, 0.7)
    z = np.append(rng.normal(0, 0.3, model.n), 0.8)
    s, K, ds = prob.linearize(z, 0.4)
    np.testing.assert_allclose(K.toarray(), _fd(lambda x: prob.residual(x, 0.4), z), atol=1e-6 * abs(K).max())


def test_boundary_sets_hold_what_each_test_says():
    lat = paper_specimen()
    shear = build_model(lat, test=LoadCase("shear"))
    right = lat.right_grip
    assert np.all(shear.ubar[2 * right] == 0) and np.all(shear.ubar[2 * right + 1] == 1)
    pl = build_model(lat, test=LoadCase("point_load"))
    assert pl.lattice.grips == "left" and len(pl.lattice.right_grip) == 0
    # default loaded node: right edge, smallest |y|, ties to the lower number -> node 10 of the specimen
    assert LoadCase("point_load").loaded_node(pl.lattice) == 9
    l62 = Lattice(6, 2, 13.0, 4).with_grips("left")
    assert tuple(l62.main_ij[LoadCase("point_load").loaded_node(l62)]) == (6, 0)
    held = np.flatnonzero(pl.dof[0::2] < 0)
    assert sorted(held) == sorted(list(pl.lattice.left_grip) + [9])
    np.testing.assert_array_equal(pl.ubar.reshape(-1, 2)[9], [0.0, 1.0])
    # the free right-edge node 11 is a fiber end: no pivot, no clamp point, but an unknown
    assert 10 not in pl.lattice.pivots and pl.dof[2 * 10] >= 0
    # a right-edge node where two fibers meet is an (edge) pivot with one quadrant at rest angle α
    lat60 = Lattice(6, 2, 13.0, 4, fiber_angle_deg=60).with_grips("left")
    k = int(np.flatnonzero((lat60.main_ij[:, 0] == 6) & (lat60.main_ij[:, 1] == 0))[0])
    assert k in lat60.pivots
    np.testing.assert_allclose(lat60.quad_rest[lat60.quad_pivot == k], [np.radians(60)])


@pytest.mark.parametrize("test", CASES[:3], ids=IDS[:3])
def test_newton_and_riks_agree_and_the_small_u_slope_is_the_condensed_stiffness(test):
    model = build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=12.0, test=test)
    rn, rr = solve_path(model, 20, "newton"), solve_path(model, 20, "riks")
    assert rn.ok and rr.ok
    np.testing.assert_allclose(rr.R, rn.R, atol=1e-8)
    np.testing.assert_allclose(rr.X, rn.X, atol=1e-7)
    # linear limit: R/u -> k = ∂R/∂u − (∂s/∂u)ᵀK⁻¹(∂s/∂u) (static condensation at the reference state)
    ev = model.evaluate(np.zeros(model.n), 0.0)
    um = model.u_max
    k = ev.dRdl / um - ev.dsdl @ np.linalg.solve(ev.K.toarray(), ev.dsdl) / um ** 2
    assert k > 0
    us = np.array([0.02, 0.04, 0.08])
    slope = solve_path(model, lams=np.concatenate([[0], us / 12.0]), method="newton").R[1:] / us
    err = np.abs(slope - k)
    assert err[0] < 0.02 * k                                   # R/u approaches k …
    rate = np.polyfit(np.log(us), np.log(err), 1)[0]
    assert 0.8 < rate < 2.2, rate                               # … at first or second order in u


def test_shear_reaction_is_odd_in_u_by_the_mirror_symmetry():
    model = build_model(Lattice(8, 2, 10.0, 3), (6.5, 2.0, 2.2), u_max=6.0, test=LoadCase("shear"))
    up = solve_path(model, lams=np.linspace(0, 1, 7), method="newton")
    down = solve_path(model, lams=-np.linspace(0, 1, 7), method="newton")
    assert up.ok and down.ok
    np.testing.assert_allclose(down.R, -up.R, atol=1e-9)
    assert np.all(np.diff(up.R) > 0)
    # mirrored shapes: (x, y) at −u is (x, −y) of the mirror node at +u
    lat = model.lattice
    mirror = np.array([int(np.flatnonzero((lat.main_ij[:, 0] == i) & (lat.main_ij[:, 1] == -j))[0])
                       for i, j in lat.main_ij])
    np.testing.assert_allclose(down.main_xy[-1], up.main_xy[-1][mirror] * [1, -1], atol=1e-8)


def test_the_point_load_pin_lets_fibers_turn():
    """A pin transmits no moment: the reaction of the moved node equals the sum of its fiber forces along u."""
    model = build_model(Lattice(6, 2, 13.0, 4), (6.5, 2.0, 2.2), u_max=8.0, test=LoadCase("point_load"))
    res = solve_path(model, 8, "newton")
    assert res.ok
    # the fibers at the loaded node turn (its bending/shear angles change), unlike at a clamp
    k = LoadCase("point_load").loaded_node(model.lattice)
    X0, X = model.X0, res.X[-1]
    nb = [int(b) for a, b in model.lattice.links if a == k] + [int(a) for a, b in model.lattice.links if b == k]
    turn = [np.arctan2(*(X[n] - X[k])[::-1]) - np.arctan2(*(X0[n] - X0[k])[::-1]) for n in nb]
    assert np.max(np.abs(turn)) > 0.05


def _compression_model(u_max=-60.0):
    lat = Lattice(16, 1, 13.0, 2)
    return build_model(lat, eq16(1700, 0.4, lat), u_max=u_max, test=LoadCase("compression", misalignment_deg=0.5))


def test_compression_passes_its_buckling_limit_point_where_newton_in_load_cannot():
    model = _compression_model()
    rr = solve_path(model, 30, "riks")
    rn = solve_path(model, 30, "newton")
    assert rr.ok and rn.ok
    np.testing.assert_allclose(rr.R, rn.R, atol=1e-8)
    i = int(np.argmin(rr.R))                                     # the largest push (R < 0)
    assert 0 < i < len(rr.R) - 1 and rr.R[-1] > rr.R[i] + 0.01   # an interior limit point of R(u)
    assert np.all(np.diff(rr.R[: i + 1]) < 0) and np.all(np.diff(rr.R[i:]) > 0)
    # the load-controlled tangent is singular there: dR/du changes sign along the path
    ref = solve_path(model, 120, "newton")
    F_lim = ref.R.min()
    # Newton in load cannot follow: it tracks the path up to the limit load, then either stops or
    # snaps to an equilibrium far away (a jump of the travel, no continuation through the limit)
    lp = solve_load_path(model, 1.1 * F_lim, "newton", points=22)
    on_path = np.abs(np.interp(-lp.u_mm, -ref.u_mm, ref.R) - lp.force_N) < 1e-3
    before = np.abs(lp.force_N) < abs(F_lim)
    assert on_path[before].all()
    if lp.ok:
        du = np.abs(np.diff(lp.u_mm))
        first_beyond = int(np.flatnonzero(~before)[0])
        assert du[first_beyond - 1] > 5 * np.median(du[: first_beyond - 1])
    # while the displacement-controlled path goes on, continuously, past the limit point
    assert np.max(np.abs(np.diff(ref.u_mm))) < 1.0 and ref.u_mm[-1] < ref.u_mm[int(np.argmin(ref.R))] - 5


def test_riks_under_a_given_force_passes_the_compression_limit_point_where_newton_in_load_cannot():
    """Load control (the travel an unknown): the arc-length method on the normal plane (C = I in Eq. 10)
    follows the 16x1 compression path up to the peak force, turns (λ falls) and goes on to −60 mm on
    the same path as displacement control; the paper's C = K corrector leaves the path there, and
    Newton in the force stops at the peak or snaps away."""
    from scipy.interpolate import CubicSpline
    model = _compression_model()
    ref = solve_path(model, 120, "newton")
    F_lim = ref.R.min()
    curve = CubicSpline(-ref.u_mm, ref.R)
    lp = solve_load_path(model, 1.1 * F_lim, "riks", points=20, travel_limit_mm=60.0)
    assert lp.ok, lp.message
    assert lp.passed_limit_point and lp.u_mm[-1] <= -60.0
    assert np.all(np.diff(lp.u_mm) < 0)                               # the travel goes on monotonically
    # same path: displacement control (Newton in the travel) at the travels Riks found gives the same R
    from panto_mj.solve.solvers import newton_path
    dc = newton_path(model, lp.u_mm / model.u_max)
    assert dc.status.value == "converged", dc.message
    R_dc = [model.evaluate(q, l, hessian=False).R for q, l in zip(dc.u, dc.lam)]
    np.testing.assert_allclose(lp.force_N, R_dc, atol=1e-8)
    np.testing.assert_allclose(lp.q, np.array(dc.u), atol=1e-6)
    peak = int(np.argmin(lp.force_N))
    assert abs(lp.force_N[peak] / F_lim - 1) < 1e-3                   # the limit load
    assert 0 < peak < len(lp.lam) - 1 and lp.force_N[-1] > lp.force_N[peak] + 0.01 * abs(F_lim)
    # each point is an equilibrium of the load-controlled problem
    prob = LoadControlled(model, 1.1 * F_lim)
    for k in (peak - 1, peak, peak + 1, len(lp.lam) - 1):
        z = np.append(lp.q[k], lp.u_mm[k])
        assert np.max(np.abs(prob.residual(z, lp.lam[k]))) < 1e-8
    # the paper's corrector (C = K) under the same force does not stay on the path past the peak
    from panto_mj.solve.solvers import LinearSolver, riks_path
    tr = riks_path(prob, 1.0 / 20, lam_end=1.0, max_steps=2000, linsolve=LinearSolver(),
                   stop=lambda z, lam: abs(z[-1]) >= 60.0, constraint="tangent")
    zt = np.array(tr.u)
    off = np.abs(np.array(tr.lam) * prob.F - curve(np.clip(-zt[:, -1], 0, 60)))
    assert off.max() > 1e-2 * abs(F_lim) or np.abs(zt[:, -1]).max() < 47.5
    # Newton in the force: on the path below the peak, then stops or jumps (no continuation)
    nt = solve_load_path(model, 1.1 * F_lim, "newton", points=22)
    below = np.abs(nt.force_N) < abs(F_lim)
    np.testing.assert_allclose(nt.force_N[below], curve(-nt.u_mm[below]), atol=1e-5 * abs(F_lim))
    if nt.ok:
        du = np.abs(np.diff(nt.u_mm))
        first = int(np.flatnonzero(~below)[0])
        assert du[first - 1] > 5 * np.median(du[: first - 1])
    else:
        assert np.abs(nt.force_N).max() <= abs(lp.force_N[peak]) * (1 + 1e-6)   # stopped at the peak


def test_without_misalignment_the_perfect_sheet_has_no_limit_point_on_its_symmetric_path():
    model = build_model(Lattice(16, 1, 13.0, 2), eq16(1700, 0.4, Lattice(16, 1, 13.0, 2)), u_max=-60.0,
                        test=LoadCase("compression"))
    res = solve_path(model, 30, "newton")
    assert res.ok and np.all(np.diff(res.R) < 0)
    lat = model.lattice                                  # the path keeps the mirror symmetry y -> −y
    mirror = [int(np.flatnonzero((lat.main_ij[:, 0] == i) & (lat.main_ij[:, 1] == -j))[0]) for i, j in lat.main_ij]
    np.testing.assert_allclose(res.main_xy[-1][mirror] * [1, -1], res.main_xy[-1], atol=1e-7)


@pytest.mark.parametrize("kwargs,word", [
    (dict(kind="tension"), "unknown"), (dict(kind="shear", node=3), "no option node"),
    (dict(kind="bias_extension", direction_deg=10.0), "no option direction_deg"),
    (dict(kind="point_load", node=0), "node"), (dict(kind="point_load", direction_deg=float("inf")), "direction"),
    (dict(kind="compression", misalignment_deg=60.0), "misalignment"),
    (dict(kind="point_load", misalignment_deg=1.0), "no option misalignment")])
def test_bad_test_options_are_refused_with_what_is_allowed(kwargs, word):
    with pytest.raises(LoadCaseError, match=word):
        LoadCase(**kwargs)


def test_a_point_load_on_a_gripped_or_missing_node_is_refused():
    lat = paper_specimen()
    with pytest.raises(LoadCaseError, match="left grip"):
        build_model(lat, test=LoadCase("point_load", node=1))
    with pytest.raises(LoadCaseError, match="1..11"):
        build_model(lat, test=LoadCase("point_load", node=12))
    with pytest.raises(ValueError, match="LoadCase"):
        build_model(lat, test="shear")


# ------------------------------------------------------------------ recording format: test, fiber angle
import json  # noqa: E402
from pathlib import Path  # noqa: E402

from panto_mj.io.recording import RecordingError, make_recording, read_recording, write_recording  # noqa: E402

DATA = Path(__file__).resolve().parents[1] / "data"


def _write(tmp_path, meta, csv="u_mm,R_N\n0,0\n1,0.1\n"):
    (tmp_path / "r.json").write_text(json.dumps(meta))
    (tmp_path / "r.csv").write_text(csv)
    return tmp_path / "r"


def test_old_recordings_keep_their_meaning_and_bytes(tmp_path):
    rec = read_recording(DATA / "paper_like")
    assert rec.test == LoadCase() and rec.lattice.fiber_angle_deg == 90 and rec.lattice.grips == "both"
    write_recording(rec, tmp_path / "p")
    assert (tmp_path / "p.json").read_text() == (DATA / "paper_like.json").read_text()
    assert "test" not in json.loads((tmp_path / "p.json").read_text())


@pytest.mark.parametrize("test", [LoadCase("shear"), LoadCase("point_load", node=17, direction_deg=45.0),
                                  LoadCase("compression", misalignment_deg=0.5)], ids=["shear", "point", "comp"])
def test_a_test_and_a_fiber_angle_round_trip(tmp_path, test):
    lat = Lattice(6, 2, 13.0, 4, fiber_angle_deg=60.0)
    u = -np.linspace(0, 3, 4) if test.kind == "compression" else np.linspace(0, 3, 4)
    rec = make_recording(lat, u, 0.01 * u, test=test)
    write_recording(rec, tmp_path / "t")
    meta = json.loads((tmp_path / "t.json").read_text())
    assert meta["specimen"]["fiber_angle_deg"] == 60.0 and meta["test"]["kind"] == test.kind
    back = read_recording(tmp_path / "t")
    assert back.test == test and back.lattice.fiber_angle_deg == 60.0
    np.testing.assert_array_equal(back.u_mm, u)


@pytest.mark.parametrize("test,word", [
    ({"kind": "shear", "speed": 1}, "unknown key.*'speed'.*allowed keys are kind"),
    ({"kind": "torsion"}, "unknown; use one of bias_extension, shear, point_load, compression"),
    ({"node": 3}, "lacks 'kind'"), ("shear", "expected an object"),
    ({"kind": "point_load", "node": 40}, "main nodes 1..11"),
    ({"kind": "point_load", "node": 2}, "left grip"),
    ({"kind": "shear", "direction_deg": 90}, "no option direction_deg")])
def test_bad_test_objects_are_clear_errors(tmp_path, test, word):
    path = _write(tmp_path, {"format": "panto-recording/1", "test": test,
                             "specimen": {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4}})
    with pytest.raises(RecordingError, match=f"r.json: key 'test': .*{word}"):
        read_recording(path)


def test_bad_specimen_keys_stay_clear_errors(tmp_path):
    spec = {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4, "fiber_angle": 60}
    with pytest.raises(RecordingError, match="unknown key.*'fiber_angle'.*fiber_angle_deg"):
        read_recording(_write(tmp_path, {"format": "panto-recording/1", "specimen": spec}))
    spec = {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4, "fiber_angle_deg": 190}
    with pytest.raises(RecordingError, match="fiber_angle_deg = 190"):
        read_recording(_write(tmp_path, {"format": "panto-recording/1", "specimen": spec}))


def test_a_compression_recording_that_goes_into_tension_is_refused(tmp_path):
    path = _write(tmp_path, {"format": "panto-recording/1", "test": {"kind": "compression"},
                             "specimen": {"nx": 6, "ny": 1, "pitch_mm": 13.0, "subdivisions": 4}},
                  csv="u_mm,R_N\n0,0\n-1,-0.1\n0.5,0.02\n")
    with pytest.raises(RecordingError, match=r"r.csv: line 4: u_mm = 0.5 mm > 0.*compression"):
        read_recording(path)
