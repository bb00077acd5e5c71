"""MJCF generator: the MuJoCo potential is the model's energy, round trips are exact, bad input is named."""
from dataclasses import dataclass

import mujoco
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.twin.calibrate import read_stiffness
from panto_mj.cli import main
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.laws import Polynomial
from panto_mj.model import build_model
from panto_mj.model.terms import Angle, Axial

BEST = (6.5, 2.0, 2.2)          # N/mm, N·mm, N·mm
EQ16 = (369.9, 23.12, 4.888)


def twin(model, **kw):
    return mjcf.read_twin(mjcf.to_xml(mjcf.model_to_spec(model, **kw)))


@pytest.mark.parametrize("layout", mjcf.LAYOUTS)
@pytest.mark.parametrize("abs_", [BEST, EQ16])
def test_energy_pos_equals_model_energy_at_random_configurations(layout, abs_):
    """Quadratic bending: every spring is exact, so mj_energyPos = E(q, λ) to round-off."""
    model = build_model(paper_specimen(), abs_, bending="quadratic")
    tw = twin(model, layout=layout)
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = rng.normal(scale=0.4, size=model.n)     # mm: large, well beyond the paper's path
        lam = rng.uniform(-0.5, 1.5)
        e_mj, e_ref = mjcf.energy_check(tw, model, q, lam)
        assert e_ref > 1.0
        assert abs(e_mj - e_ref) <= 1e-9 * e_ref


def test_energy_exact_with_polynomial_laws_and_per_element_stiffness():
    """Nonlinear (Polynomial) laws and a hand-made defect map to the cubic stiffness polynomial exactly."""
    lat = Lattice(8, 2, 10.0, 3)
    model = build_model(lat, BEST, bending="quadratic")
    fams = list(model.families)
    fams[0] = Axial(fams[0].pairs, fams[0].rest, fams[0].k * np.linspace(0.5, 1.5, len(fams[0].k)),
                    law=Polynomial(c3=0.3, c4=2.0), kind="a", owners=fams[0].owners)
    fams[2] = Angle(fams[2].quads, fams[2].rest, fams[2].k, law=Polynomial(c3=-0.4, c4=1.5), kind="s",
                    owners=fams[2].owners)
    model = model.replace(families=fams)
    tw = twin(model)
    rng = np.random.default_rng(3)
    for _ in range(4):
        q = rng.normal(scale=0.2, size=model.n)
        e_mj, e_ref = mjcf.energy_check(tw, model, q, rng.uniform(0, 1))
        assert abs(e_mj - e_ref) <= 1e-9 * e_ref


def test_cosine_bending_is_carried_to_fourth_order():
    """b(1 − cos δ) → polynomial (b, 0, −b/6): the error is the x⁶/720 remainder."""
    lat = paper_specimen()
    model = build_model(lat, BEST, bending="cosine")
    tw = twin(model)
    rng = np.random.default_rng(11)
    q = rng.normal(scale=0.1, size=model.n)
    e_mj, e_ref = mjcf.energy_check(tw, model, q, 0.5)
    X = model.positions(q, 0.5)
    delta = model.families[1].strain(X)
    bound = np.sum(2.0 * delta ** 6 / 720) * 1.01 + 1e-12
    assert abs(e_mj - e_ref) <= bound
    assert abs(e_mj - e_ref) > 0          # and it is not exact: the quartic is a truncation


def test_positions_and_qpos_are_inverse_and_connects_closed():
    model = build_model(Lattice(10, 2, 13.0, 4), BEST)
    tw = twin(model)
    q = np.random.default_rng(5).normal(scale=0.3, size=model.n)
    X = model.positions(q, 0.7)
    d = mujoco.MjData(tw.m)
    d.qpos[:] = mjcf.qpos_from_positions(tw, X)
    mujoco.mj_forward(tw.m, d)
    assert np.abs(tw.positions(d) - X).max() < 1e-10
    assert np.abs(d.efc_pos).max() < 1e-10                 # every connect is satisfied
    split = {k: v for k, v in model.energy_split(q, 0.7).items()}
    from panto_mj.twin.quasistatic import element_energies
    mj = element_energies(tw, d)
    assert mj["a"] == pytest.approx(split["a"], rel=1e-10)
    assert mj["s"] == pytest.approx(split["s"], rel=1e-10)


@pytest.mark.parametrize("abs_", [BEST, EQ16, (6.123456789012345, 1 / 3, np.pi)])
def test_round_trip_through_the_file_is_exact(tmp_path, abs_):
    spec = mjcf.generate(paper_specimen(), *abs_)
    path = mjcf.write_model(spec, tmp_path / "m.xml")
    st = read_stiffness(path)
    assert (st.a, st.b, st.s) == tuple(abs_)      # bit-exact, not approx
    assert st.uniform


def test_per_element_stiffness_round_trip_and_element_names():
    model = build_model(paper_specimen(), BEST)
    k = model.families[2].k.copy()
    k[5] *= 0.37
    fams = list(model.families)
    fams[2] = Angle(fams[2].quads, fams[2].rest, k, law=fams[2].law, kind="s", owners=fams[2].owners)
    st = read_stiffness(mjcf.to_xml(mjcf.model_to_spec(model.replace(families=fams))))
    np.testing.assert_array_equal(st.k[2], k)
    assert [d.element for d in st.deviations] == [5]
    assert st.deviations[0].name == "s2_5"
    assert "pivot at main node" in st.deviations[0].what


def test_spec_has_the_required_structure():
    spec = mjcf.generate(paper_specimen(), *BEST)
    m = spec.compile()
    assert m.opt.gravity.tolist() == [0.0, 0.0, 0.0]
    assert m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_DISCRETE
    names = {spec.default.name} | {d.name for d in [spec.find_default(n) for n in ("link", "pivot", "visual")]}
    assert {"link", "pivot", "visual"} <= names
    caps = [i for i in range(m.ngeom) if m.geom_type[i] == mujoco.mjtGeom.mjGEOM_CAPSULE]
    assert len(caps) == len(paper_specimen().links)
    assert np.allclose(m.geom_size[caps, 0], 0.5)                       # 1 mm beams
    z = np.unique(np.round(m.geom_pos[caps, 2], 9))
    assert z.tolist() == [-1.0, 1.0]                                      # two planes 2 mm apart
    cyl = [i for i in range(m.ngeom) if m.geom_type[i] == mujoco.mjtGeom.mjGEOM_CYLINDER]
    assert len(cyl) == len(paper_specimen().pivots)
    act = m.actuator("grip_drive")
    assert m.actuator_biastype[act.id] == mujoco.mjtBias.mjBIAS_AFFINE   # position servo
    assert m.jnt_type[m.joint("grip_x").id] == mujoco.mjtJoint.mjJNT_SLIDE
    kinds = {int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)}
    assert set(int(t) for t in m.jnt_type) <= kinds                     # planar joints only
    hinge = m.jnt_type == mujoco.mjtJoint.mjJNT_HINGE
    assert np.allclose(m.jnt_axis[hinge], [0, 0, 1])


def test_no_mujoco_warning_when_stepping_a_generated_model():
    m = mjcf.generate(Lattice(10, 2, 13.0, 4), *BEST).compile()
    d = mujoco.MjData(m)
    for i in range(10):
        d.ctrl[0] = 0.3 * (i + 1)
        mujoco.mj_step(m, d)
    assert sum(w.number for w in d.warning) == 0
    assert np.isfinite(d.qpos).all()


class Weird:
    """A spring law MuJoCo's polynomial cannot carry."""

    def terms(self, x, k):
        return k * np.abs(x), k * np.sign(x), 0 * x


def test_inexpressible_law_is_named():
    model = build_model(paper_specimen(), BEST)
    fams = list(model.families)
    fams[2] = Angle(fams[2].quads, fams[2].rest, fams[2].k, law=Weird(), kind="s")
    with pytest.raises(mjcf.MjcfError, match=r"family 2 \(Angle, kind 's'\).*Weird.*polynomial"):
        mjcf.model_to_spec(model.replace(families=fams))


def test_inexpressible_family_is_named():
    @dataclass
    class Dashpot:
        quads: np.ndarray
        k: np.ndarray
        kind: str = "v"
        law: object = None

    model = build_model(paper_specimen(), BEST)
    extra = Dashpot(model.families[2].quads, np.ones(len(model.families[2].k)))
    with pytest.raises(mjcf.MjcfError, match="family 3 .*Dashpot.* has no MJCF form"):
        mjcf.model_to_spec(model.replace(families=list(model.families) + [extra]))


def test_not_a_twin_is_refused_with_a_fix(tmp_path):
    p = tmp_path / "other.xml"
    p.write_text('<mujoco><worldbody><body><joint/><geom size="1"/></body></worldbody></mujoco>')
    with pytest.raises(mjcf.MjcfError, match="not a panto_mj twin.*panto-mj generate"):
        mjcf.read_twin(p)
    q = tmp_path / "garbage.xml"
    q.write_text("this is not xml")
    with pytest.raises(mjcf.MjcfError, match="MuJoCo cannot load it"):
        mjcf.read_twin(q)
    with pytest.raises(mjcf.MjcfError, match="no such file"):
        mjcf.read_twin(tmp_path / "missing.xml")


def test_a_lattice_too_large_for_memory_is_refused_before_building_it(capsys, tmp_path):
    with pytest.raises(mjcf.MjcfError, match=r"GiB.*smaller --nx/--ny"):
        mjcf.check_size(4000, 2000, 4)
    rc = main(["generate", "--nx", "4000", "--ny", "2000", "--a", "6.5", "--b", "2", "--s", "2.2",
               "-o", str(tmp_path / "huge.xml")])
    assert rc == 2
    err = capsys.readouterr().err
    assert "GiB" in err and "available" in err
    assert not (tmp_path / "huge.xml").exists()


def test_generate_command_writes_model_and_scene(tmp_path, capsys):
    out = tmp_path / "model.xml"
    assert main(["generate", "--nx", "4", "--ny", "1", "--a", "6.5", "--b", "2", "--s", "2.2",
                 "-o", str(out), "--scene"]) == 0
    m = mujoco.MjModel.from_xml_path(str(tmp_path / "scene.xml"))
    assert m.nlight >= 1 and m.ncam >= 1
    assert read_stiffness(out).as_tuple() == (6.5, 2.0, 2.2)
    assert main(["generate", "--a", "6.5", "--b", "2", "--s", "-1", "-o", str(out)]) == 2
    assert "stiffness must be > 0" in capsys.readouterr().err


def test_mujocos_body_limit_is_named_before_building():
    """MuJoCo compiles fewer than 65534 bodies: 240x40 (86,482) is refused by check_size with the count; the
    body estimate is exact for the star layout."""
    from panto_mj.twin.options import MAX_BODIES, estimate_size
    with pytest.raises(mjcf.MjcfError, match=r"86482 MuJoCo bodies.*65534"):
        mjcf.check_size(240, 40, 4, limit_bytes=1 << 40)
    assert estimate_size(120, 20, 4)["bodies"] < MAX_BODIES
    for lat in (paper_specimen(), Lattice(20, 3, 13.0, 4), Lattice(8, 2, 10.0, 3)):
        m = mjcf.generate(lat, 6.5, 2.0, 2.2).compile()
        assert estimate_size(lat.nx, lat.ny, lat.subdivisions)["bodies"] == m.nbody
