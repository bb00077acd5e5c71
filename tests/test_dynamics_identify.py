"""Dynamic recordings (specimen.mass) and identification of α, β (and a, b, s) from them (issue 20)."""
import functools
import json

import numpy as np
import pytest

from panto_mj.identify.dynamic_forward import DynamicForward
from panto_mj.identify.fit import fit
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import RecordingError, make_recording, read_recording, write_recording
from panto_mj.model.assembly import build_model
from panto_mj.model.dynamic import Dynamics, with_dynamics
from panto_mj.model.inertia import Damping, Inertia, SPECIMEN_INERTIA
from panto_mj.model.lattice import Lattice
from panto_mj.model.motion import ramp_and_hold
from panto_mj.model.params import ModelSpec
from panto_mj.solve.dynamics import solve_dynamic

LAT = Lattice(4, 1, 10.0, 2)
TRUE = {"a": 6.5, "b": 2.0, "s": 2.2, "alpha": 300.0, "beta": 1e-5}   # lowest mode ≈ 960 Hz: ζ₁ ≈ 0.03
SIGMA = 1e-4   # N


@functools.lru_cache(maxsize=4)
def dynamic_recording(theta=None, rows=(0.003, 0.004, 1e-4), seed=0, substeps=16):
    """Ramp-and-hold data from the reference integrator at a 4x finer step than the fit uses, with noise.

    The fit's own time step (4 per sample) leaves a model error of about the noise (χ²/dof ≈ 1.6–1.9 at
    σ = 1e-4 N): the tolerance on α, β is 3 % besides 4 standard errors."""
    theta = TRUE if theta is None else dict(theta)
    mo = ramp_and_hold(2.0, *rows)
    m = with_dynamics(build_model(LAT, (theta["a"], theta["b"], theta["s"]), u_max=2.0), SPECIMEN_INERTIA,
                      Damping(theta["alpha"], theta["beta"]))
    r = solve_dynamic(m, mo, substeps=substeps)
    R = r.R_N + np.random.default_rng(seed).normal(0, SIGMA, len(r.R_N))
    return make_recording(LAT, mo.u_mm, R, t_s=mo.t_s, sigma={"R_N": SIGMA}, mass=SPECIMEN_INERTIA,
                          description="synthetic ramp-and-hold")


def quasi_static(seed=0):
    return synthetic_recording(ModelSpec(LAT), {k: TRUE[k] for k in "abs"}, np.linspace(0, 2.0, 11),
                               sigma_R=SIGMA, nodes="none", seed=seed)


def test_recording_with_mass_round_trips(tmp_path):
    rec = dynamic_recording()
    write_recording(rec, tmp_path / "dyn")
    meta = json.loads((tmp_path / "dyn.json").read_text())
    assert meta["specimen"]["mass"] == {"line_density_g_per_mm": 0.00101, "pivot_mass_g": 0.00128}
    back = read_recording(tmp_path / "dyn")
    assert back.mass == SPECIMEN_INERTIA
    assert np.allclose(back.t_s, rec.t_s) and back.lattice.spec() == LAT.spec()


def test_recording_with_mass_needs_t_s(tmp_path):
    rec = dynamic_recording()
    write_recording(rec, tmp_path / "dyn")
    lines = (tmp_path / "dyn.csv").read_text().splitlines()
    head = lines[0].split(",")
    it = head.index("t_s")
    drop = [",".join(c for j, c in enumerate(l.split(",")) if j != it) for l in lines]
    (tmp_path / "dyn.csv").write_text("\n".join(drop) + "\n")
    with pytest.raises(RecordingError, match="specimen.mass .* no t_s column"):
        read_recording(tmp_path / "dyn")
    with pytest.raises(RecordingError, match="needs t_s"):
        make_recording(LAT, [0.0, 1.0], [0.0, 0.1], mass=SPECIMEN_INERTIA)


def test_negative_or_malformed_mass_is_a_clear_error(tmp_path):
    rec = dynamic_recording()
    write_recording(rec, tmp_path / "dyn")
    meta = json.loads((tmp_path / "dyn.json").read_text())
    for bad, msg in (({"line_density_g_per_mm": -0.001, "pivot_mass_g": 0.0}, "line density"),
                     ({"line_density_g_per_mm": 0.001, "pivot_mass_g": -1.0}, "pivot mass"),
                     ({"pivot_mass_g": 0.001}, "line_density_g_per_mm"),
                     ({"line_density_g_per_mm": 0.001, "mass_g": 1.0}, "unknown keys")):
        meta["specimen"]["mass"] = bad
        (tmp_path / "dyn.json").write_text(json.dumps(meta))
        with pytest.raises(RecordingError, match=msg):
            read_recording(tmp_path / "dyn")


def test_recording_without_mass_stays_quasi_static():
    rec = quasi_static(seed=1)
    assert rec.mass is None
    res = fit([rec], channels=["force"])
    assert "alpha" not in res.params and "beta" not in res.params
    assert res.to_json()["note"].startswith("elastic model")


def test_fit_recovers_alpha_and_beta():
    """a, b, s held at their values: α and β from a noisy ramp-and-hold (data at a 2x finer step)."""
    rec = dynamic_recording()
    spec = ModelSpec(LAT, u_max=2.0, fixed={k: TRUE[k] for k in "abs"}, dynamics=Dynamics(SPECIMEN_INERTIA))
    res = fit([rec], spec, channels=["force"])
    assert res.status.value == "converged"
    assert set(res.names) == {"alpha", "beta"}
    for k in ("alpha", "beta"):
        assert abs(res.params[k] - TRUE[k]) < max(4 * res.stderr[k], 0.03 * TRUE[k]), (k, res.params, res.stderr)
        assert res.stderr[k] < 0.05 * TRUE[k]
    out = res.to_json()
    assert out["units"]["alpha"] == "1/s" and out["units"]["beta"] == "s"
    assert out["note"].startswith("dynamic model")


@pytest.mark.slow
def test_fit_recovers_a_b_s_alpha_beta():
    rec = dynamic_recording()
    res = fit([rec], channels=["force"])
    assert res.status.value == "converged"
    assert set(res.names) == {"a", "b", "s", "alpha", "beta"}
    assert not res.identifiability
    for k, v in TRUE.items():
        assert abs(res.params[k] - v) < max(4 * res.stderr[k], 0.03 * v), (k, res.params, res.stderr)


@pytest.mark.slow
def test_joint_fit_of_a_quasi_static_and_a_dynamic_recording():
    qs = quasi_static(seed=3)
    dyn = dynamic_recording(seed=4)
    res = fit([qs, dyn], channels=["force"])
    assert res.status.value == "converged"
    assert set(res.names) == {"a", "b", "s", "alpha", "beta"}
    for k, v in TRUE.items():
        assert abs(res.params[k] - v) < max(4 * res.stderr[k], 0.03 * v), (k, res.params, res.stderr)
    # the quasi-static test pins a, b, s better than the dynamic one alone (smaller joint errors)
    alone = res.single[1]["stderr"]
    assert res.stderr["s"] <= alone["s"]


def test_dynamic_forward_errors():
    rec = make_recording(LAT, [0.0, 1.0, 2.0], [0.0, 0.1, 0.2])
    with pytest.raises(ValueError, match="t_s"):
        DynamicForward(rec)


def test_dynamic_sensitivities_match_central_differences():
    """Forward sensitivities of the Newmark steps (a, b, s, α, β) = central differences of solves, R and xy."""
    rec = dynamic_recording()
    fw = DynamicForward(rec, ModelSpec(LAT, u_max=2.0, dynamics=Dynamics(SPECIMEN_INERTIA)), substeps=2)
    th = dict(TRUE)
    base = fw.predict(th)
    names = ["a", "b", "s", "alpha", "beta"]
    sens = fw.jacobian(th, names, base)
    for j, nm in enumerate(names):
        h = 1e-5 * th[nm]
        pp, pm = fw.predict({**th, nm: th[nm] + h}), fw.predict({**th, nm: th[nm] - h})
        dR = (pp.R - pm.R) / (2 * h)
        dxy = (pp.xy - pm.xy) / (2 * h)
        assert np.max(np.abs(sens.R[:, j] - dR)) < 1e-5 * np.max(np.abs(dR)), nm
        assert np.max(np.abs(sens.xy[..., j] - dxy)) < 1e-5 * np.max(np.abs(dxy)), nm


def test_history_effects_fall_back_to_finite_differences():
    from panto_mj.model.effects import PivotViscosity
    from panto_mj.solve.sensitivity import SensitivityError
    rec = dynamic_recording()
    spec = ModelSpec(LAT, u_max=2.0, effects=[PivotViscosity()], dynamics=Dynamics(SPECIMEN_INERTIA))
    fw = DynamicForward(rec, spec, substeps=1)
    th = {**TRUE, "c_visc": 0.01}
    with pytest.raises(SensitivityError):
        fw.jacobian(th, ["a", "c_visc"], fw.predict(th))
