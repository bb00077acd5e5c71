"""MJCF export of effects: energies equal the reference model's, dissipative families land on the right carriers."""
import mujoco
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.model.effects import EFFECTS, LocalDefect
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.laws import Cosine, Exponential
from panto_mj.model.params import ModelSpec
from panto_mj.twin.quasistatic import SimOptions, simulate
from panto_mj.solve.reference import solve_path
from panto_mj.model.terms import Axial

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}
ELASTIC = {
    "grip_compliance": ([EFFECTS["grip_compliance"]()], {"k_grip": 3.0}),
    "local_defect_pivot": ([LocalDefect(pivot=6)], {"defect_factor": 0.4}),
    "local_defect_segment": ([LocalDefect(segment=(3, 4))], {"defect_factor": 2.5}),
    "shear_nonlinearity": ([EFFECTS["shear_nonlinearity"]()], {"kappa_shear": 4.0}),
    "axial_nonlinearity": ([EFFECTS["axial_nonlinearity"]()], {"k2_axial": 5.0}),
}


def build(effects, theta):
    return ModelSpec(paper_specimen(), effects=effects).build({**BASE, **theta})


def truncation_bound(model, X):
    """Largest energy difference the polynomial stiffness allows: cosine and exponential Taylor remainders."""
    b = 0.0
    for f in model.families:
        x = f.strain(X) if hasattr(f, "strain") else 0.0
        if isinstance(getattr(f, "law", None), Cosine):
            b += float(np.sum(f.k * x ** 6 / 720))
        if isinstance(getattr(f, "law", None), Exponential):
            c = abs(f.law.c)
            b += float(np.sum(f.k * c ** 3 * np.abs(x) ** 5 / 120 * np.exp(c * np.abs(x))))
    return b


@pytest.mark.parametrize("name", list(ELASTIC))
def test_energy_of_the_twin_equals_the_model(name):
    model = build(*ELASTIC[name])
    tw = mjcf.read_twin(mjcf.model_to_spec(model))
    rng = np.random.default_rng(3)
    for lam in (0.0, 0.3, 1.0):
        q = 0.03 * rng.standard_normal(model.n)
        E_mj, E_ref = mjcf.energy_check(tw, model, q, lam)
        bound = truncation_bound(model, model.positions(q, lam))
        assert abs(E_mj - E_ref) <= bound + 1e-9 * max(1.0, abs(E_ref)), (lam, E_mj, E_ref, bound)
        assert E_ref > 0


def test_exponential_law_coefficients():
    model = build(*ELASTIC["axial_nonlinearity"])
    tw = mjcf.read_twin(mjcf.model_to_spec(model))
    fi = [i for i, f in enumerate(model.families) if isinstance(f, Axial)][0]
    k = tw.element_stiffness(fi)
    c = 5.0
    np.testing.assert_allclose(k[:, 0], 6.5)
    np.testing.assert_allclose(np.abs(k[:, 1]), 6.5 * c / 2)
    np.testing.assert_allclose(k[:, 2], 6.5 * c * c / 6)


def test_grip_compliance_quasistatic_path_matches_the_reference():
    model = build(*ELASTIC["grip_compliance"])
    ref = solve_path(model, points=20, method="newton")
    res = simulate(mjcf.model_to_spec(model), SimOptions(points=20, tol_N=1e-9))
    assert res.ok, res.message
    sel = res.lam >= 0.1 - 1e-12
    assert np.max(np.abs(res.R[sel] - ref.R[1:][sel])) <= 1e-4 * ref.R[-1]
    assert np.max(np.abs(res.main_xy[sel] - ref.main_xy[1:][sel])) <= 0.01


def _carriers(m, name):
    """Joints (with coefficients) of a fixed tendon, or the joint itself."""
    tid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, name)
    if tid >= 0:
        a, n = m.tendon_adr[tid], m.tendon_num[tid]
        return {int(m.wrap_objid[w]): float(m.wrap_prm[w]) for w in range(a, a + n)}, tid
    for suffix, sg in (("", 1.0), ("r", -1.0)):
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name + suffix)
        if jid >= 0:
            return {jid: sg}, None
    raise AssertionError(f"no carrier named {name}")


@pytest.mark.parametrize("effect, theta, attr, value", [
    ("pivot_viscosity", {"c_visc": 0.37}, "tendon_damping", 0.37),
    ("pivot_friction", {"tau_f": 0.011}, "tendon_frictionloss", 0.011),
])
def test_dissipative_pivot_families_sit_on_the_pivot_springs_hinges(effect, theta, attr, value):
    model = build([EFFECTS[effect]()], theta)
    fi = len(model.families) - 1
    kind = model.families[fi].kind
    spec = mjcf.model_to_spec(model)
    m = spec.compile()
    n = len(model.families[fi].quads)
    for e in range(n):
        coef_s, _ = _carriers(m, f"s2_{e}")
        coef_d, tid = _carriers(m, f"{kind}{fi}_{e}")
        assert tid is not None
        assert coef_d == coef_s
        v = getattr(m, attr)[tid]
        assert float(np.ravel(v)[0]) == pytest.approx(value, rel=1e-12)
        assert m.tendon_stiffness[tid] == 0.0
    # a file round trip keeps them
    m2 = mujoco.MjModel.from_xml_string(mjcf.to_xml(spec))
    np.testing.assert_allclose(getattr(m2, attr), getattr(m, attr), rtol=1e-15)


@pytest.mark.parametrize("effect, theta, words", [
    ("pivot_plasticity", {"psi_y": 0.2}, ["springyield", "kind 's'", "PrandtlAngle"]),
    ("pivot_compliance", {"k_pivot": 30.0}, ["pivot compliance", "kind 'p'", "two slide joints"]),
])
def test_what_cannot_be_expressed_is_named(effect, theta, words):
    model = build([EFFECTS[effect]()], theta)
    with pytest.raises(mjcf.MjcfError) as exc:
        mjcf.model_to_spec(model)
    for w in words:
        assert w in str(exc.value)
