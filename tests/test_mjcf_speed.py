"""Fast twin building and loading: the same compiled model as the slow paths, bit for bit."""
import mujoco
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.model.effects import EFFECTS
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.twin import cache, registry
from panto_mj.twin.options import Dynamics, apply_dynamics

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
CASES = {
    "star": (ModelSpec(paper_specimen()), {}, "star", Dynamics()),
    "fiber": (ModelSpec(paper_specimen()), {}, "fiber", Dynamics(grip_armature=0.3, root_armature=0.5)),
    "forest": (ModelSpec(Lattice(8, 2, 10.0, 3)), {}, "forest", Dynamics(tau_s=1e-4, zeta=0.7)),
    "grip": (ModelSpec(paper_specimen(), effects=[EFFECTS["grip_compliance"]()]), {"k_grip": 3.0}, "star",
             Dynamics(grip_armature=0.2)),
    "visc": (ModelSpec(Lattice(8, 2, 10.0, 3), effects=[EFFECTS["pivot_viscosity"]()]), {"c_visc": 0.5},
             "star", Dynamics()),
}


def arrays(m):
    out = {}
    for f in dir(m):
        if f.startswith("_"):
            continue
        try:
            v = getattr(m, f)
        except Exception:
            continue
        if isinstance(v, np.ndarray) and v.dtype != object:
            out[f] = v
    return out


@pytest.mark.parametrize("case", sorted(CASES))
def test_armature_and_damping_from_the_plan_equal_apply_dynamics(case):
    """The spec carries apply_dynamics' per-dof values, computed before any compile."""
    ms, theta, layout, dyn = CASES[case]
    spec = mjcf.model_to_spec(ms.build({**BASE, **theta}), layout=layout, dynamics=dyn)
    m = spec.compile()
    arm, damp = m.dof_armature.copy(), m.dof_damping.copy()
    m.dof_armature[:] = 0.0
    m.dof_damping[:] = 0.0
    apply_dynamics(m, dyn)
    assert np.all(arm > 0) and np.all(damp > 0)
    np.testing.assert_allclose(arm, m.dof_armature, rtol=1e-13, atol=0)
    np.testing.assert_allclose(damp, m.dof_damping, rtol=1e-13, atol=0)


def test_to_xml_with_remembered_elements_equals_listing_the_spec():
    ms, theta, layout, dyn = CASES["grip"]
    spec = mjcf.model_to_spec(ms.build({**BASE, **theta}), layout=layout, dynamics=dyn)
    fast = mjcf.to_xml(spec)
    registry._MADE.pop(spec)
    assert fast == mjcf.to_xml(spec)
    spec.worldbody.add_body(name="extra").add_geom(size=[1.0, 0, 0])   # edited after generation
    spec.joints[0].stiffness = [1.2345678901234, 0.0, 0.0]
    assert "1.2345678901234" in mjcf.to_xml(spec)


def test_cached_binary_model_is_the_compiled_model(tmp_path, monkeypatch):
    monkeypatch.setenv("PANTO_MJ_CACHE", str(tmp_path / "cache"))
    spec = mjcf.generate(Lattice(8, 2, 10.0, 3), 6.5, 2.0, 2.2)
    path = mjcf.write_model(spec, tmp_path / "m.xml")
    ref = mujoco.MjModel.from_xml_path(str(path))
    first = cache.load_model(path, min_bodies=0)
    files = list((tmp_path / "cache").glob("*.mjb"))
    assert len(files) == 1
    second = cache.load_model(path, min_bodies=0)     # from the .mjb
    for m in (first, second):
        a, b = arrays(ref), arrays(m)
        assert a.keys() == b.keys()
        for k in a:
            assert np.array_equal(a[k], b[k]), k
    # an edited file is a new key; small twins are not cached by default
    path.write_text(path.read_text().replace('<worldbody>', '<worldbody>\n<!-- edited -->', 1))
    cache.load_model(path, min_bodies=0)
    assert len(list((tmp_path / "cache").glob("*.mjb"))) == 2
    cache.load_model(tmp_path / "m.xml")
    assert len(list((tmp_path / "cache").glob("*.mjb"))) == 2
    monkeypatch.setenv("PANTO_MJ_CACHE", "off")
    assert cache.cache_dir() is None
    assert cache.load_model(path).nbody == ref.nbody


@pytest.mark.parametrize("case", ["fiber", "grip", "visc"])
def test_written_file_compiles_to_the_spec_model_bit_for_bit(case, tmp_path, monkeypatch):
    """write_model seeds the cache with the spec's model: it must be the file's model exactly."""
    monkeypatch.setenv("PANTO_MJ_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(cache, "MIN_BODIES", 0)
    ms, theta, layout, dyn = CASES[case]
    spec = mjcf.model_to_spec(ms.build({**BASE, **theta}), layout=layout, dynamics=dyn)
    path = mjcf.write_model(spec, tmp_path / "m.xml")
    assert len(list((tmp_path / "cache").glob("*.mjb"))) == 1
    ref, hit = arrays(mujoco.MjModel.from_xml_path(str(path))), arrays(cache.load_model(path))
    for k in ref:
        assert np.array_equal(ref[k], hit[k]), k
    assert len(list((tmp_path / "cache").glob("*.mjb"))) == 1


@pytest.mark.parametrize("tau_s", [3e-5, 1e-4])
def test_simulator_constants_are_current_with_or_without_a_recompute(tau_s):
    """The Simulator skips mj_setConst when its dynamics are the twin's own: the constants must then be
    exactly what a recompute gives (and are recomputed when the armature changes)."""
    import copy

    from panto_mj.twin.quasistatic import SimOptions, Simulator
    sim = Simulator(mjcf.generate(paper_specimen(), 6.5, 2.0, 2.2), SimOptions(tau_s=tau_s))
    m2 = copy.deepcopy(sim.m)
    mujoco.mj_setConst(m2, mujoco.MjData(m2))
    a, b = arrays(sim.m), arrays(m2)
    # body_invweight0 is scaled on purpose (stiffer connects: SimOptions.connect_compliance)
    np.testing.assert_array_equal(a.pop("body_invweight0"), sim.opt.connect_compliance * b.pop("body_invweight0"))
    assert all(np.array_equal(a[k], b[k]) for k in a), [k for k in a if not np.array_equal(a[k], b[k])]
