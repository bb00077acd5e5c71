"""Base-model data from other code paths (MuJoCo twin, arc-length) agree with the fit's forward model."""
import numpy as np
import pytest

from panto_mj.discover.generators import base_prediction, base_recording
from panto_mj.errors import InputError
from panto_mj.model.lattice import paper_specimen

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def test_mujoco_and_arc_length_base_data_agree_with_the_forward_model_on_a_cycle():
    lat = paper_specimen()
    up = np.linspace(0.0, 12, 7)
    u = np.concatenate([up, up[::-1][1:]])                     # loading and unloading at equal u
    R_f, X_f = base_prediction(lat, BASE, u, "forward")
    for gen, tol_R, tol_x in (("riks", 1e-6, 1e-6), ("mujoco", 1e-4, 1e-2)):
        R, X = base_prediction(lat, BASE, u, gen)
        assert np.max(np.abs(R - R_f)) <= tol_R * np.max(np.abs(R_f)), gen
        assert np.max(np.abs(X - X_f)) <= tol_x, gen
        np.testing.assert_array_equal(R[:7], R[::-1][:7])      # path-independent: same R up and down
    assert R_f[0] == 0 and R_f[6] > 0.4


def test_a_base_recording_has_the_asked_noise_channels_and_metadata():
    lat = paper_specimen()
    u = np.linspace(0.5, 12, 40)
    pred = base_prediction(lat, BASE, u, "forward")
    rec = base_recording(lat, BASE, u, sigma_R=0.003, nodes="none", sigma_in_json=False, seed=1, prediction=pred)
    assert rec.xy is None and rec.sigma == {}
    assert 0.002 < np.std(rec.R_N - pred[0]) < 0.004
    rec = base_recording(lat, BASE, u, seed=2, prediction=pred)
    assert rec.sigma == {"R_N": 0.002, "xy_mm": 0.05} and rec.tracked_nodes == sorted(lat.pivots + 1)
    with pytest.raises(InputError, match="generator"):
        base_prediction(lat, BASE, u, "abaqus")
