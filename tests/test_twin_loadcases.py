"""The MuJoCo twin of each test: the generator's grips, slides and actuators; MuJoCo vs the reference."""
import mujoco
import numpy as np
import pytest

from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.loading import LoadCase
from panto_mj.twin.calibrate import check
from panto_mj.twin.files import to_xml
from panto_mj.twin.quasistatic import SimOptions
from panto_mj.twin.read import read_twin, twin_test
from panto_mj.twin.spec import generate

CASES = {"shear": (LoadCase("shear"), 12.0), "point_load": (LoadCase("point_load"), 12.0),
         "compression": (LoadCase("compression", misalignment_deg=0.5), -12.0)}


def _twin(test, u_max, lat=None, **kw):
    return to_xml(generate(lat or paper_specimen(), 6.5, 2.0, 2.2, u_max=u_max, test=test, **kw))


@pytest.mark.parametrize("name", CASES)
def test_mujoco_matches_the_reference_on_the_specimen(name):
    test, u_max = CASES[name]
    rep = check(_twin(test, u_max), points=10, sim_options=SimOptions())
    assert rep.passed, rep.summary()
    assert rep.max_R_rel <= 1e-4                         # of the largest reaction on the path
    assert twin_test(rep.stiffness.twin) == test


# 60°: compression only up to −4 mm, where the 6×1 sheet is still stable (the lowest eigenvalue of the
# reference tangent turns negative near u = −5.5 mm: the displacement-controlled path is then a saddle)
CASES_60 = {"shear": (LoadCase("shear"), 12.0), "point_load": (LoadCase("point_load"), 12.0),
            "compression": (LoadCase("compression", misalignment_deg=0.5), -4.0)}
ALONG_FIBER = LoadCase("point_load", direction_deg=45.0)          # along the +45° fibers


@pytest.mark.parametrize("name", CASES_60)
def test_mujoco_matches_the_reference_for_60_degree_fibers_fast(name):
    test, u_max = CASES_60[name]
    rep = check(_twin(test, u_max, Lattice(6, 1, 13.0, 4, fiber_angle_deg=60.0)), points=10,
                sim_options=SimOptions())
    assert rep.passed, rep.summary()
    assert rep.max_R_rel <= 1e-4


def test_mujoco_matches_the_reference_for_a_point_load_along_a_fiber():
    rep = check(_twin(ALONG_FIBER, 12.0), points=10, sim_options=SimOptions())
    assert rep.passed, rep.summary()
    assert rep.max_R_rel <= 1e-4


def _model_residual_at_mujoco_state(connect_compliance, exact_forces=False):
    """max |∂E/∂q| of the reference model (N) at MuJoCo's settled state of the last point, and max dR/R."""
    from panto_mj.solve.reference import solve_path
    from panto_mj.twin.calibrate import twin_to_model
    from panto_mj.twin.quasistatic import simulate
    model, st = twin_to_model(_twin(ALONG_FIBER, 12.0))
    sim = simulate(st.twin, SimOptions(points=5, connect_compliance=connect_compliance,
                                       exact_forces=exact_forces))
    assert sim.ok, sim.message
    ev = model.evaluate(model.displacements(sim.X[-1]), sim.lam[-1], hessian=False)
    ref = solve_path(model, points=5, method="newton")
    return float(np.max(np.abs(ev.s))), float(np.max(np.abs(sim.R - ref.R[1:])) / abs(ref.R[-1]))


def test_stiffer_connects_make_mujocos_settled_state_an_equilibrium_of_the_model():
    """The cause of the old 2–5e-4 misfit: a connect's anchor, moved by its soft gap, puts the pin force
    on a wrong lever.  With MuJoCo's own regulariser (compliance 1) the state MuJoCo calls settled
    (its residual ≤ 1e-6 N) leaves a reference residual ~1e-4 N; scaling the regulariser by 1e-2
    cuts that residual and the R error by more than 10×."""
    s1, e1 = _model_residual_at_mujoco_state(1.0)
    s2, e2 = _model_residual_at_mujoco_state(1e-2)
    assert s1 > 3e-5 and e1 > 1e-4                       # the old failure is reproduced
    assert s2 < s1 / 10 and e2 < e1 / 10
    assert s2 < 1e-5 and e2 < 2e-5


def test_the_lever_correction_makes_the_settled_state_an_equilibrium_at_any_compliance():
    """The moved anchor's moment d × f put right on every step (twin/exact.py): even with MuJoCo's own
    regulariser (compliance 1, anchor shifts ~0.02 mm) the reference residual at MuJoCo's settled state
    is at the settling tolerance (1e-6 N), > 30× below the uncorrected one."""
    s0, e0 = _model_residual_at_mujoco_state(1.0)
    s1, e1 = _model_residual_at_mujoco_state(1.0, exact_forces=True)
    assert s1 < 2e-6 and s1 < s0 / 30
    assert e1 < 5e-6


def test_connect_compliance_is_checked():
    from panto_mj.twin.results import SimError
    for bad in (0.0, -1.0, 2.0, float("nan")):
        with pytest.raises(SimError, match="connect_compliance"):
            SimOptions(connect_compliance=bad)


def test_the_generator_writes_each_tests_grip():
    m = read_twin(_twin(LoadCase("shear"), 12.0)).m
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "grip_x")
    np.testing.assert_allclose(m.jnt_axis[j], [0, 1, 0])            # shear: the grip slides along +y
    tw = read_twin(_twin(LoadCase("point_load", direction_deg=30.0), 12.0))
    m = tw.m
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "grip_x")
    np.testing.assert_allclose(m.jnt_axis[j], [np.cos(np.pi / 6), np.sin(np.pi / 6), 0], atol=1e-12)
    # the loaded node 10 is a body on the machine's slide, with a hinge only (a pin); no right grip sites
    b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "N10")
    assert mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, m.body_parentid[b]) == "grip_right"
    assert m.body_jntnum[b] == 1 and m.jnt_type[m.body_jntadr[b]] == mujoco.mjtJoint.mjJNT_HINGE
    assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "site_N11") < 0
    assert tw.lattice.grips == "left"


@pytest.mark.slow
@pytest.mark.parametrize("name", ["bias_extension"])
def test_mujoco_matches_the_reference_for_60_degree_fibers(name):
    """Bias extension at 60° is tension-dominated: MuJoCo needs ~6000 steps (shear, point load and
    compression at 60° are in the fast test above)."""
    test = LoadCase(name)
    rep = check(_twin(test, 12.0, Lattice(6, 1, 13.0, 4, fiber_angle_deg=60.0)), points=10,
                sim_options=SimOptions(max_steps=6000))
    assert rep.passed, rep.summary()


def test_montage_of_three_tests_draws_each_deformed_specimen():
    from pathlib import Path
    from panto_mj.io.recording import read_recording
    from panto_mj.viz.montage_tests import render_test_montage
    data = Path(__file__).resolve().parents[1] / "data" / "tests"
    recs = [read_recording(data / n) for n in ("bias", "shear", "point")]
    img = render_test_montage(recs, width=480)
    assert img.shape[1] == 480 and img.ndim == 3
    # three panels stacked; each differs from the others (different specimens and deformations)
    h = img.shape[0] // 3
    panels = [img[k * h:(k + 1) * h].astype(float) for k in range(3)]
    for i in range(3):
        assert panels[i].std() > 10                    # something is drawn
        for j in range(i + 1, 3):
            assert np.abs(panels[i] - panels[j]).mean() > 5


def test_a_simulated_recording_says_its_test(tmp_path):
    from panto_mj.io.recording import read_recording, write_recording
    from panto_mj.twin.quasistatic import simulate
    test = LoadCase("point_load", direction_deg=60.0)
    sim = simulate(read_twin(_twin(test, 6.0)), SimOptions(points=3))
    write_recording(sim.to_recording(), tmp_path / "sim")
    rec = read_recording(tmp_path / "sim")
    assert rec.test == test and rec.lattice.spec() == paper_specimen().spec()
    np.testing.assert_allclose(rec.u_mm, [2.0, 4.0, 6.0], atol=1e-6)
