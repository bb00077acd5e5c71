"""Discovery on dynamic recordings (issue 20, item 8): the decay-law test, the concealed dynamic set."""
from pathlib import Path

import numpy as np
import pytest

from panto_mj.discover.decay import decay_law, extrema
from panto_mj.errors import InputError
from panto_mj.model.assembly import build_model
from panto_mj.model.dynamic import with_dynamics
from panto_mj.model.effects import PivotFriction
from panto_mj.model.inertia import SPECIMEN_INERTIA, Damping
from panto_mj.model.lattice import Lattice
from panto_mj.model.motion import Motion
from panto_mj.solve.dynamics import solve_dynamic

ROOT = Path(__file__).resolve().parents[1]
ONE_PIVOT = Lattice(2, 1, 13.0, 1)      # one pivot on four clamped links: a single in-plane x mode
AMP = 0.5                               # mm: pivot angle ≈ 0.05 rad, 25× the friction's stick range
SIGMA = 2e-3                            # N (≈ 4e-4 of the 4.9 N ringing)
REST = Motion(np.linspace(0.0, 0.01, 501), np.zeros(501))      # 10 ms at 20 µs: ≈ 35 cycles


def _model(tau_f, alpha):
    m = build_model(ONE_PIVOT, (6.5, 2.0, 2.2), u_max=1.0)
    if tau_f:
        m = PivotFriction().apply(m, {"tau_f": tau_f})
    return m


def _released(R, seed):
    return R + np.random.default_rng(seed).normal(0.0, SIGMA, len(R))


def reference_ringdown(tau_f, alpha, seed=0):
    """R(t) of the one-pivot sheet released from its pivot pulled AMP along x (grip held), reference solver."""
    m = with_dynamics(_model(tau_f, alpha), SPECIMEN_INERTIA, Damping(alpha, 0.0))
    q0 = np.zeros(m.n)
    q0[m.dof[2 * int(ONE_PIVOT.pivots[0])]] = AMP
    r = solve_dynamic(m, REST, q0=q0)
    assert r.ok
    return r.t_s, _released(r.R_N, seed)


def twin_ringdown(tau_f, alpha, seed=0):
    """The same ringdown in the MuJoCo twin (friction as tendon frictionloss, α on MuJoCo's mass matrix)."""
    from panto_mj.twin.dynamic import DynTwinOptions, simulate_dynamic
    from panto_mj.twin.inertia import dynamic_spec
    mj = dynamic_spec(_model(tau_f, alpha), SPECIMEN_INERTIA, Damping(alpha, 0.0)).compile()
    X = ONE_PIVOT.X0.copy()
    X[int(ONE_PIVOT.pivots[0]), 0] += AMP
    res = simulate_dynamic(mj, REST, DynTwinOptions(courant=0.3), initial=(X, None))
    assert res.ok
    return res.t_s, _released(res.R_N, seed)


CASES = [("friction", 0.05, 0.0), ("friction", 0.03, 0.0), ("viscous", 0.0, 150.0), ("viscous", 0.0, 60.0)]
TWIN_FRICTION = pytest.mark.xfail(strict=True, reason=(
    "the twin's pivot friction (tendon frictionloss) does not dissipate this free vibration: the ringing "
    "decays as without friction (measured: linear rate 4.6 N/s with τ_f = 0.05 N·mm, 5.0 N/s without), "
    "so the envelope is flat and the test is undecided"))
RUNS = [pytest.param(solver, *c, id=f"{name}-{c[0]}-{c[1] or c[2]:g}",
                     marks=[TWIN_FRICTION] if (name == "mujoco" and c[0] == "friction") else [])
        for name, solver in (("reference", reference_ringdown), ("mujoco", twin_ringdown)) for c in CASES]


@pytest.mark.parametrize("solver, law, tau_f, alpha", RUNS)
def test_decay_law_names_the_mechanism(solver, law, tau_f, alpha):
    """Dry pivot friction decays a single mode linearly, mass-proportional damping exponentially at α/2."""
    t, R = solver(tau_f, alpha)
    d = decay_law(t, R, sigma=SIGMA)
    assert d.law == law, d.note
    assert abs(d.evidence) > 10
    if law == "viscous":
        assert d.exponential["lambda_per_s"] == pytest.approx(alpha / 2, rel=0.05)


def test_decay_law_on_a_sinusoid_with_each_envelope():
    """Analytic envelopes: a linear and an exponential decay of a 1 kHz sinusoid, σ = 1e-3 of the amplitude."""
    t = np.linspace(0, 0.01, 1001)
    rng = np.random.default_rng(3)
    lin = np.clip(1.0 - 80.0 * t, 0, None) * np.cos(2 * np.pi * 1000 * t) + 0.3
    exp = np.exp(-120.0 * t) * np.cos(2 * np.pi * 1000 * t) + 0.3
    dl = decay_law(t, lin + 1e-3 * rng.standard_normal(len(t)), sigma=1e-3)
    de = decay_law(t, exp + 1e-3 * rng.standard_normal(len(t)))          # σ estimated
    assert dl.law == "friction" and dl.linear["rate_N_per_s"] == pytest.approx(2 * 80.0, rel=0.03)
    assert de.law == "viscous" and de.exponential["lambda_per_s"] == pytest.approx(120.0, rel=0.03)
    assert de.sigma_N == pytest.approx(1e-3, rel=0.3)


def test_extrema_are_located_between_samples():
    t = np.linspace(0, 0.005, 61)
    te, ye = extrema(t, np.cos(2 * np.pi * 1000 * t + 0.3))
    assert np.allclose(np.abs(ye), 1.0, atol=5e-3)
    assert np.allclose(np.diff(te), 5e-4, atol=5e-6)


def test_decay_law_bad_input():
    with pytest.raises(InputError, match="one length"):
        decay_law(np.arange(10.0), np.arange(9.0))
    with pytest.raises(InputError, match="half cycles"):
        decay_law(np.linspace(0, 1, 200), 1e-6 * np.random.default_rng(0).standard_normal(200) + 1.0, sigma=1e-3)


def test_ramp_and_hold_friction_sticks_so_the_envelope_is_not_linear():
    """The 4×1 ramp-and-hold with pivot friction: during the hold the pivot angles ring by less than the
    friction element's stick range (2e-3 rad), so the pivots stick, friction dissipates nothing, and the
    ringing (several modes, α and β) is not the linear decay of dry friction."""
    from panto_mj.model.dissipative import _angle
    from panto_mj.model.dynamic import Dynamics
    from panto_mj.model.effects.pivot_friction import STICK_RANGE_RAD
    from panto_mj.model.motion import ramp_and_hold
    from panto_mj.model.params import ModelSpec
    lat = Lattice(4, 1, 10.0, 2)
    mo = ramp_and_hold(3.0, 0.003, 0.006, 1e-4)
    spec = ModelSpec(lat, u_max=3.0, effects=[PivotFriction()], dynamics=Dynamics(SPECIMEN_INERTIA))
    m = spec.build({"a": 6.5, "b": 2.0, "s": 2.2, "tau_f": 0.01, "alpha": 300.0, "beta": 1e-5})
    r = solve_dynamic(m, mo, substeps=4)
    hold = r.t_s >= 0.003
    fam = next(f for f in m.families if f.kind == "f")
    ang = np.array([_angle(fam, m.positions(q, u / 3.0)) for q, u in zip(r.q[hold], r.u_mm[hold])])
    assert np.median(0.5 * np.ptp(ang, axis=0)) < 0.5 * STICK_RANGE_RAD
    d = decay_law(r.t_s, r.R_N + np.random.default_rng(0).normal(0, 2e-4, len(r.R_N)),
                  t_start=0.003, sigma=2e-4)
    assert d.law != "friction"


def test_diagnosis_reports_the_decay_law_of_a_dynamic_recordings_hold():
    """rec_46 (concealed, MuJoCo truth with pivot viscosity): its hold rings down exponentially; a
    quasi-static recording gets no decay test."""
    from panto_mj.discover.diagnose import _decay_tests
    from panto_mj.discover.locate import estimate_sigma
    from panto_mj.io.recording import read_recording
    rec = read_recording(ROOT / "data" / "concealed" / "rec_46")
    rec.sigma = estimate_sigma(rec)
    got = _decay_tests([rec])["decay_law"][0]
    assert got["law"] == "viscous" and got["evidence"] < -10
    assert _decay_tests([read_recording(ROOT / "data" / "concealed" / "rec_01")]) == {}


def test_dynamic_screening_starts_reach_down_to_the_effect_nearly_off():
    from panto_mj.discover.search import dynamic_grid
    from panto_mj.model.effects import PivotViscosity
    p = PivotViscosity.params[0]
    g = dynamic_grid(p)
    # from just above the bound, below the smallest viscosity of the dynamic calibration (5e-5 N·mm·s/rad,
    # which a bound at 1e-4 could not reach), up to the quasi-static grid's top
    assert g[0] == pytest.approx(3 * p.lower) and g[0] < 5e-5 and g[-1] == pytest.approx(10.0) and len(g) == 5
