"""The MuJoCo twin as forward model: agrees with the reference solver, fits like it, runs from the CLI."""
import json

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.model.effects import EFFECTS
from panto_mj.errors import InputError
from panto_mj.identify.fit import fit
from panto_mj.identify.forward import Forward
from panto_mj.model.lattice import paper_specimen
from panto_mj.identify.mujoco_forward import MujocoForward
from panto_mj.model.params import ModelSpec
from panto_mj.io.recording import make_recording, write_recording
from panto_mj.identify.synthetic import synthetic_recording

TRUTH = {"a": 6.5, "b": 2.0, "s": 2.2}


def probe(u):
    lat = paper_specimen()
    u = np.asarray(u, float)
    return make_recording(lat, u, np.zeros_like(u)), ModelSpec(lat, u_max=float(np.max(np.abs(u))))


@pytest.fixture(scope="module")
def small():
    u = np.linspace(0.0, 12.0, 31)
    return synthetic_recording(ModelSpec(paper_specimen()), TRUTH, u, seed=7)


@pytest.mark.parametrize("u", [np.linspace(0, 12, 25), np.linspace(0, 12, 200),
                               np.r_[np.linspace(0, 12, 30), np.linspace(0, 12, 30)[::-1][1:]]],
                         ids=["exact-grid", "spline-grid", "load-unload"])
def test_predictions_agree_with_the_reference(u):
    rec, spec = probe(u)
    ref = Forward(rec, spec).predict(TRUTH)
    mj = MujocoForward(rec, spec).predict(TRUTH)
    R1 = ref.R[np.argmax(np.abs(u))]
    assert np.max(np.abs(mj.R - ref.R)) <= 1e-4 * abs(R1)
    assert np.max(np.abs(mj.xy - ref.xy)) <= 0.01            # mm
    assert set(mj.extra) >= {"a", "b", "s"}
    i = np.argmax(u)
    assert mj.extra["s"][i] == pytest.approx(ref.extra["s"][i], rel=1e-3)


def test_stiffness_change_updates_the_compiled_twin_in_place():
    rec, spec = probe(np.linspace(0, 12, 13))
    mf = MujocoForward(rec, spec)
    p0 = mf.predict(TRUTH)
    theta = {"a": 9.0, "b": 1.2, "s": 3.1}
    p1 = mf.predict(theta, p0)                       # warm start from another parameter set
    assert len(mf._cache) == 1                        # one structure, compiled once
    ref = Forward(rec, spec).predict(theta)
    assert np.max(np.abs(p1.R - ref.R)) <= 1e-4 * ref.R[-1]
    assert np.max(np.abs(p1.xy - ref.xy)) <= 0.01
    fresh = MujocoForward(rec, spec).predict(theta)   # same as a twin generated at theta
    assert np.max(np.abs(p1.R - fresh.R)) <= 1e-7 * ref.R[-1]


def test_compression_side_agrees_with_the_reference():
    rec, spec = probe(np.linspace(0, -3, 7))
    ref = Forward(rec, spec).predict(TRUTH)
    mj = MujocoForward(rec, spec).predict(TRUTH)
    assert np.max(np.abs(mj.R - ref.R)) <= 1e-4 * abs(ref.R[-1])
    assert np.max(np.abs(mj.xy - ref.xy)) <= 0.01


def test_stateful_specs_are_refused():
    lat = paper_specimen()
    u = np.linspace(0, 12, 13)
    rec = make_recording(lat, u, np.zeros_like(u), t_s=u / 0.1)
    spec = ModelSpec(lat, u_max=12.0, effects=[EFFECTS["pivot_friction"]()])
    with pytest.raises(InputError, match="pivot_friction"):
        MujocoForward(rec, spec)


def test_fit_with_the_mujoco_forward_recovers_the_truth_and_matches_the_reference(small):
    mj = fit([small], forward=MujocoForward)
    ref = fit([small])
    assert mj.status.value == "converged"
    for k, v in TRUTH.items():
        assert abs(mj.params[k] - v) <= 3 * mj.stderr[k], (k, mj.params[k], mj.stderr[k])
        assert abs(mj.params[k] - ref.params[k]) <= 0.02 * ref.stderr[k], k
        assert mj.stderr[k] == pytest.approx(ref.stderr[k], rel=0.02)


def test_cli_fit_with_mujoco_model(small, tmp_path):
    write_recording(small, tmp_path / "rec")
    out = tmp_path / "fit.json"
    assert main(["fit", str(tmp_path / "rec.csv"), "--model", "mujoco", "--out", str(out), "--quiet",
                 "--no-intervals"]) == 0   # profiles with the twin: tests/test_profile.py (slow)
    res = json.loads(out.read_text())
    assert res["model"] == "mujoco"
