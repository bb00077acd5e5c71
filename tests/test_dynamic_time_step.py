"""The dynamic forward model's time step is resolved against the noise (a lightly damped sheet whose
higher modes ring through the test needs more than the default 4 steps per sample); the score test of
defect places does not rank dynamic recordings with quasi-static predictions; a dynamic recording
without σ is warned about."""
import numpy as np

from panto_mj.discover.score import score_places
from panto_mj.model.effects.local_defect import all_locations
from panto_mj.identify.dynamic_forward import DynamicForward, resolve_substeps
from panto_mj.identify.fit import fit
from panto_mj.io.recording import make_recording
from panto_mj.model.dynamic import Dynamics
from panto_mj.model.inertia import SPECIMEN_INERTIA
from panto_mj.model.lattice import Lattice
from panto_mj.model.motion import ramp_and_hold
from panto_mj.model.params import ModelSpec
from panto_mj.solve.dynamics import solve_dynamic

SIGMA = 2e-4                                        # N
TRUE = {"a": 6.5, "b": 2.0, "s": 2.2}               # N/mm, N·mm, N·mm


def _recording(beta, lat=Lattice(4, 1, 12.0, 2), xy=False, seed=0, t_ramp=0.001):
    """1.5 mm in ``t_ramp`` (s), 1 ms hold, sampled every 0.1 ms; truth at 64 steps per sample."""
    mo = ramp_and_hold(1.5, t_ramp, 0.001, 1e-4)
    spec = ModelSpec(lat, u_max=1.5, dynamics=Dynamics(SPECIMEN_INERTIA))
    theta = {**TRUE, "alpha": 400.0, "beta": beta}
    r = solve_dynamic(spec.build(theta), mo, substeps=64)
    R = r.R_N + np.random.default_rng(seed).normal(0.0, SIGMA, len(r.R_N))
    rec = make_recording(lat, mo.u_mm, R, t_s=mo.t_s, sigma={"R_N": SIGMA}, mass=SPECIMEN_INERTIA,
                         xy=r.xy if xy else None, description="test")
    return rec, spec, theta, r.R_N


def test_resolved_step_brings_the_integrators_error_below_the_noise():
    rec, spec, theta, exact = _recording(beta=5e-6)
    coarse = DynamicForward(rec, spec).predict(theta).R            # the default 4 steps per sample
    e4 = np.mean(((coarse - exact) / SIGMA) ** 2)
    n, e = resolve_substeps(rec, spec, theta, SIGMA, tol=0.2)
    fine = DynamicForward(rec, spec, substeps=n).predict(theta).R
    e_n = np.mean(((fine - exact) / SIGMA) ** 2)
    assert e4 > 1.0                        # the default is too coarse here: the test has something to fix
    assert n > 4 and e_n <= 0.2            # the chosen step meets the tolerance against the 64-step truth
    assert 0.3 < e / e_n < 3.0             # and the Richardson estimate is the error it reports
    rec.substeps = n                       # set by the analysis: every later forward model uses it
    assert DynamicForward(rec, spec).substeps == n


def test_the_step_follows_the_noise():
    """The same recording: at ten times the noise the default is fine; the error scales as 1/σ²."""
    rec, spec, theta, _ = _recording(beta=1e-4, t_ramp=0.002)
    n, e = resolve_substeps(rec, spec, theta, 10 * SIGMA, tol=0.2)
    assert n == 4 and e <= 0.2
    n1, e1 = resolve_substeps(rec, spec, theta, SIGMA, tol=100 * e * 1.001)
    assert n1 == 4 and np.isclose(e1, 100 * e)


def test_score_test_of_places_does_not_rank_a_dynamic_recording_quasi_statically():
    """The score test needs dR/d(defect factor); the dynamic forward model has analytic sensitivities for
    a, b, s, α, β only, so on a dynamic recording it ranks nothing (the caller keeps its own order)
    instead of ranking with quasi-static predictions (which put a weak pivot 4 behind three others)."""
    rec, spec, theta, _ = _recording(beta=3e-5, lat=Lattice(4, 1, 10.0, 2), xy=True)
    res = fit([rec], start=theta, max_nfev=3)
    assert {"alpha", "beta"} <= set(res.params)
    assert score_places([rec], res, [], all_locations(rec.lattice)) == []


def test_a_dynamic_recording_without_sigma_is_warned_about():
    """The data-only σ assumes a response smooth over 16 samples; a ringing one is not: the report says
    so (the estimate is many times the true σ here) and asks for σ."""
    from panto_mj.discover.diagnose import _sigma_note
    from panto_mj.discover.locate import estimate_sigma
    rec, *_ = _recording(beta=5e-6, seed=3)
    given = dict(rec.sigma)
    rec.sigma = {}
    est = estimate_sigma(rec)
    assert est["R_N"] > 5 * given["R_N"]
    assert "Give σ in the recording" in _sigma_note([rec], est)
    rec.sigma = given
    assert "Give σ" not in _sigma_note([rec], given)
