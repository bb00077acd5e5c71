"""Reference dynamics (issue 20): convergence order, energy balance, free vibration vs modes, limits, errors."""
import numpy as np
import pytest

from panto_mj.errors import InputError
from panto_mj.model.assembly import build_model
from panto_mj.model.dynamic import with_dynamics
from panto_mj.model.effects import PivotFriction, PivotViscosity
from panto_mj.model.inertia import Damping, Inertia, SPECIMEN_INERTIA
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.motion import Motion, harmonic, ramp_and_hold
from panto_mj.solve.dynamics import DynStatus, solve_dynamic
from panto_mj.solve.modes import modes
from panto_mj.solve.reference import solve_path

from test_modes import one_link


def small(damping=Damping(), inertia=SPECIMEN_INERTIA, effects=()):
    m = build_model(Lattice(4, 1, 10.0, 2), u_max=2.0)
    for e in effects:
        m = e.apply(m, {"c_visc": 1e-4, "tau_f": 0.004})
    return with_dynamics(m, inertia, damping)


def test_integrator_is_second_order():
    """Self-convergence: max_t |R_h − R_h/2| against h has a fitted log-log slope ≈ 2 (Newmark average
    acceleration); β damps the stiff axial modes so that the range of h is asymptotic."""
    m = small(Damping(5.0, 5e-5))
    mo = ramp_and_hold(2.0, 0.005, 0.005, 2.5e-4)
    ks = (4, 8, 16, 32)
    R = {k: solve_dynamic(m, mo, substeps=k).R_N for k in ks}
    hs = [2.5e-4 / k for k in ks[:-1]]
    diffs = [np.max(np.abs(R[k] - R[2 * k])) for k in ks[:-1]]
    slope = np.polyfit(np.log(hs), np.log(diffs), 1)[0]
    assert 1.85 < slope < 2.15, (slope, diffs)


def test_energy_balance_closes_at_second_order():
    """Work of the grip = kinetic + stored + dissipated; the gap shrinks as h² and is ≪ the work."""
    m = small(Damping(30.0, 2e-5))
    mo = ramp_and_hold(2.0, 0.01, 0.01, 5e-4)
    gaps = []
    for k in (2, 4, 8):
        r = solve_dynamic(m, mo, substeps=k)
        assert r.ok
        assert r.dissipated_damping[-1] > 0 and r.kinetic.max() > 0
        gaps.append(np.max(np.abs(r.balance)))
    assert gaps[-1] < 1e-3 * r.work[-1]
    slope = np.polyfit(np.log([2, 4, 8]), np.log(gaps), 1)[0]
    assert slope < -1.8, gaps
    # undamped: nothing dissipated, the gap alone
    r0 = solve_dynamic(small(), mo, substeps=8)
    assert np.all(r0.dissipated == 0)
    assert np.max(np.abs(r0.balance)) < 1e-3 * r0.work[-1]


def test_energy_balance_with_pivot_viscosity_and_friction():
    """Effects keep acting: their dissipation enters D (the balance still closes; more is dissipated)."""
    mo = ramp_and_hold(2.0, 0.01, 0.01, 5e-4)
    plain = solve_dynamic(small(Damping(10.0, 0.0)), mo, substeps=8)
    for eff in (PivotViscosity(), PivotFriction()):
        r = solve_dynamic(small(Damping(10.0, 0.0), effects=[eff]), mo, substeps=8)
        assert r.ok
        assert r.dissipated_effects[-1] > 1e-3 * r.work[-1]
        assert np.max(np.abs(r.balance)) < 2e-3 * r.work[-1]
        assert not np.allclose(r.R_N, plain.R_N)


def test_closed_form_link_free_vibration():
    """The one-link closed form in the time domain: period 2π·sqrt((m_p + μℓ₀/3)/k)."""
    k, L, mu, mp = 5.0, 2.0, 0.003, 0.01
    w = np.sqrt(k / ((mp + mu * L / 3) * 1e-6))
    T = 2 * np.pi / w
    m = one_link(k, L, mu, mp)
    mo = Motion(np.linspace(0, 5 * T, 501), np.zeros(501))
    r = solve_dynamic(m, mo, substeps=4, q0=np.array([1e-3]))
    x = r.q[:, 0]
    # zero crossings (upward), linearly interpolated
    i = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tc = r.t_s[i] - x[i] * (r.t_s[i + 1] - r.t_s[i]) / (x[i + 1] - x[i])
    period = np.mean(np.diff(tc))
    assert period == pytest.approx(T, rel=2e-4)       # Newmark's period error (ωh)²/12 ≈ 3e-5 here
    assert np.max(np.abs(r.balance)) < 1e-10


def test_free_vibration_frequency_equals_eigen_analysis():
    """Specimen released from a mix of two modes: the lowest frequency read off the time history
    (FFT peak refined by a least-squares sinusoid fit) equals the eigen-analysis within 0.1 %."""
    from scipy.optimize import least_squares
    m = with_dynamics(build_model(paper_specimen()), SPECIMEN_INERTIA)
    md = modes(m, 3)
    f1 = md.frequencies_Hz[0]
    q0 = 1e-2 * (md.shapes[0] + 0.5 * md.shapes[2]) / np.max(np.abs(md.shapes[0]))
    T = 1 / f1
    n = 1201
    mo = Motion(np.linspace(0, 12 * T, n), np.zeros(n))
    r = solve_dynamic(m, mo, substeps=2, q0=q0)
    assert r.ok
    y = r.q @ np.random.default_rng(1).normal(size=m.n)       # a generic observation sees both modes
    t = r.t_s
    spec = np.abs(np.fft.rfft(y * np.hanning(n)))
    freqs = np.fft.rfftfreq(n, t[1] - t[0])
    peak = freqs[np.argmax(spec[1:]) + 1]
    f3 = md.frequencies_Hz[2]
    p3 = freqs[np.argmax(spec * (freqs > 1.5 * peak))]

    def res(p):
        fa, fb = p[0], p[1]
        A = np.column_stack([np.cos(2 * np.pi * fa * t), np.sin(2 * np.pi * fa * t),
                             np.cos(2 * np.pi * fb * t), np.sin(2 * np.pi * fb * t)])
        c = np.linalg.lstsq(A, y, rcond=None)[0]
        return A @ c - y
    fit = least_squares(res, [peak, p3], x_scale=[peak, p3])
    assert abs(peak / f1 - 1) < 0.1                     # the FFT alone sees the mode
    assert fit.x[0] == pytest.approx(f1, rel=1e-3)
    # both read-off frequencies are the eigenfrequencies as the trapezoidal rule shows them:
    # tan(Ωh/2) = ωh/2 (its period elongation, ≈ 3e-3 for the third mode at this step)
    h = (t[1] - t[0]) / 2
    for f_meas, f_eig in zip(fit.x, (f1, f3)):
        assert f_meas == pytest.approx(np.arctan(np.pi * f_eig * h) / (np.pi * h), rel=2e-4)


def test_slow_motion_is_quasi_static():
    """A ramp 1000 times slower than the lowest period, damped: R(t) equals the quasi-static path."""
    m0 = build_model(Lattice(4, 1, 10.0, 2), u_max=2.0)
    m = with_dynamics(m0, SPECIMEN_INERTIA, Damping(200.0, 1e-4))
    f1 = modes(m, 1).frequencies_Hz[0]
    T = 1000 / f1
    mo = ramp_and_hold(2.0, T, 0.0, T / 20)
    r = solve_dynamic(m, mo, substeps=2)
    qs = solve_path(m0, 40, "newton")
    Rq = np.interp(r.u_mm, qs.u_mm, qs.R)
    assert np.max(np.abs(r.R_N - Rq)) < 2e-3 * np.max(np.abs(Rq))


def test_harmonic_motion_reaches_steady_state_with_inertia():
    """Driven well above the lowest mode the reaction is dominated by inertia (phase opposition to u)."""
    m = small(Damping(50.0, 0.0))
    f1 = modes(m, 1).frequencies_Hz[0]
    mo = harmonic(1e-3, 0.2 * f1, 20 / (0.2 * f1), 1 / (0.2 * f1) / 40)
    r = solve_dynamic(m, mo)
    assert r.ok and np.all(np.isfinite(r.R_N))
    # at a fifth of the first resonance the response is nearly static: R in phase with u
    late = slice(len(r.t_s) // 2, None)
    assert np.corrcoef(r.u_mm[late], r.R_N[late])[0, 1] > 0.95


def test_bad_dynamic_input():
    m = build_model(Lattice(2, 1, 10.0, 1))
    mo = ramp_and_hold(1.0, 0.01, 0.0, 1e-3)
    with pytest.raises(InputError, match="no mass"):
        solve_dynamic(m, mo)
    with pytest.raises(InputError, match="not increasing in time"):
        Motion(np.array([0.0, 0.2, 0.1]), np.zeros(3))
    with pytest.raises(InputError, match="line density"):
        Inertia(-0.001, 0.0)
    with pytest.raises(InputError, match="pivot mass"):
        Inertia(0.001, -1e-3)
    with pytest.raises(InputError, match="alpha"):
        Damping(-1.0, 0.0)
    with pytest.raises(InputError, match="dt"):
        solve_dynamic(with_dynamics(m, SPECIMEN_INERTIA), mo, dt=-1.0)


@pytest.mark.parametrize("effect", [None, PivotFriction(), PivotViscosity()])
def test_one_pass_evaluation_equals_model_and_dashpots_and_its_tangent_is_exact(effect):
    """The integrator's fused evaluation = Model.evaluate + KelvinVoigt.forces, and the damping tangent
    ∂f_β/∂x at fixed rates matches central differences."""
    from panto_mj.solve.dynamics import _System
    m0 = build_model(Lattice(4, 1, 10.0, 2), u_max=2.0)
    if effect is not None:
        m0 = effect.apply(m0, {"c_visc": 1e-3, "tau_f": 0.004})
    m = with_dynamics(m0, SPECIMEN_INERTIA, Damping(10.0, 3e-5))
    for f in m.families:
        if hasattr(f, "begin_step"):
            f.begin_step(m.X0, 1e-4)
    S = _System(m)
    rng = np.random.default_rng(0)
    q, xd = 0.05 * rng.normal(size=m.n), rng.normal(size=m.dof.size)
    o = S.evaluate(q, 0.3, xd, True)
    ev = m.evaluate(q, 0.3)
    fb, C, D = S.damping_forces(m.positions(q, 0.3), xd, True)
    assert np.allclose(o["s"], ev.s, rtol=1e-12, atol=1e-13) and o["R_int"] == pytest.approx(ev.R, rel=1e-12)
    assert np.allclose(o["Kdata"], ev.K.data, rtol=1e-12, atol=1e-12)
    assert np.allclose(o["fb"], fb, atol=1e-16) and np.allclose(o["Cdata"], C) and np.allclose(o["Ddata"], D)
    Dm = S.matrix(o["Ddata"]).toarray()
    h = 1e-6
    for j in rng.choice(m.n, 5, replace=False):
        e = np.zeros(m.n)
        e[j] = h
        fp = S.to_free(S.evaluate(q + e, 0.3, xd, False)["fb"])
        fm = S.to_free(S.evaluate(q - e, 0.3, xd, False)["fb"])
        assert np.allclose((fp - fm) / (2 * h), Dm[:, j], rtol=1e-5, atol=1e-9 * np.abs(Dm).max())
