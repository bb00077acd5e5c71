"""The MuJoCo twin in dynamics (issue 20): mass matrix, frequencies, free vibration, damping, R(t) vs the reference."""
from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest
import scipy.linalg as sla

from panto_mj.model.assembly import Stiffness, build_model
from panto_mj.model.dynamic import with_dynamics
from panto_mj.model.inertia import SPECIMEN_INERTIA, Damping, Inertia
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.mass import mass_matrix
from panto_mj.model.motion import Motion, harmonic, ramp_and_hold
from panto_mj.solve.modes import modes
from panto_mj.twin.dynamic import (DynTwinError, DynTwinOptions, DynamicTwin, simulate_dynamic, twin_modes)
from panto_mj.twin.inertia import dynamic_spec
from panto_mj.twin.options import MjcfError
from panto_mj.twin.read import read_twin
from panto_mj.twin.spectrum import twin_stiffness

ABS = Stiffness(6.5, 2.0, 2.2)


def _twin(lat, inertia=SPECIMEN_INERTIA, damping=Damping(), axial="consistent"):
    model = build_model(lat, ABS)
    return model, dynamic_spec(model, inertia, damping, axial=axial).compile()


def _point_jacobian(m, tw):
    """(2·n_points, nv): velocity of every model point (its primary copy) per qvel."""
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    n = tw.lattice.n_nodes
    Jp, jac = np.zeros((2 * n, m.nv)), np.zeros((3, m.nv))
    for p in range(n):
        if tw.point_body[p] >= 0:
            mujoco.mj_jacBody(m, d, jac, None, tw.point_body[p])
        else:
            mujoco.mj_jacSite(m, d, jac, None, tw.point_site[p])
        Jp[2 * p:2 * p + 2] = jac[:2]
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    return Jp, M


def _allowed(m, grip_dof):
    """Null space of the constraints (connects, midpoint equalities) with the grip held."""
    J = twin_stiffness(m)[2].toarray()
    e = np.zeros((1, m.nv))
    e[0, grip_dof] = 1.0
    return sla.null_space(np.vstack([J, e]))


@pytest.mark.parametrize("axial, tol", [("consistent", 1e-6), ("rod", None)])
def test_mass_matrix_is_the_consistent_one(axial, tol):
    """mj_fullM on the motions the constraints allow = Jᵀ M_consistent J of the model layer (Simpson masses)."""
    lat = paper_specimen()
    model, m = _twin(lat, axial=axial)
    tw = read_twin(m)
    Jp, M = _point_jacobian(m, tw)
    Mc = mass_matrix(with_dynamics(model, SPECIMEN_INERTIA)).full.toarray()
    N = _allowed(m, tw.grip_dof)
    A, B = N.T @ M @ N, N.T @ (Jp.T @ Mc @ Jp) @ N
    rel = np.max(np.abs(A - B)) / np.max(np.abs(B))
    if tol is not None:
        assert rel < tol
        # the sheet's total mass is the model's: Σ μℓ₀ + Σ m_p (the grip bodies carry their points' shares)
        assert np.isclose(np.sum(m.body_mass[1:]), mass_matrix(with_dynamics(model, SPECIMEN_INERTIA)).total_t,
                          rtol=1e-6)
    else:   # a rigid rod on the far-end body lumps the axial mass at the far end: measurably different
        assert rel > 1e-3


def test_inertial_is_explicit_and_file_round_trips(tmp_path):
    """Every body carries an explicit inertial; a written file compiles to the same masses bit for bit."""
    from panto_mj.twin.files import write_model
    lat = paper_specimen()
    model = build_model(lat, ABS)
    spec = dynamic_spec(model, SPECIMEN_INERTIA, Damping(10.0, 1e-5))
    m0 = spec.compile()
    p = write_model(spec, tmp_path / "m.xml")
    m1 = mujoco.MjModel.from_xml_path(str(p))
    assert np.array_equal(m0.body_mass, m1.body_mass)
    assert np.array_equal(m0.body_inertia[:, 2], m1.body_inertia[:, 2])
    tw = read_twin(p)
    arm = m1.dof_armature.copy()
    assert arm[tw.grip_dof] > 1e5 * np.sum(m1.body_mass)       # the crosshead on the prescribed grip only
    arm[tw.grip_dof] = 0.0
    assert not np.any(arm)                                      # no artificial armature on the sheet
    assert tw.meta["mass"] == SPECIMEN_INERTIA.to_json()
    assert tw.meta["damping_params"] == {"alpha_per_s": 10.0, "beta_s": 1e-5}


def test_kelvin_voigt_is_beta_times_stiffness():
    """β·k on every joint spring and every spring tendon, nothing else damped."""
    beta = 3e-5
    _, m = _twin(paper_specimen(), damping=Damping(0.0, beta))
    k = m.jnt_stiffness[m.dof_jntid]
    assert np.allclose(m.dof_damping, beta * k, rtol=1e-15, atol=0)
    spring = m.tendon_stiffness > 0
    assert spring.any()
    assert np.allclose(m.tendon_damping[spring], beta * m.tendon_stiffness[spring], rtol=1e-15, atol=0)


def _one_pivot():
    """2×1 lattice, one link per segment: one pivot held by four links clamped at the grips."""
    return Lattice(2, 1, 13.0, 1)


def test_clamped_links_with_point_mass_closed_form():
    """Pivot on four clamped links: ω² = k/(m_p + 4·μℓ₀/3) for each principal stiffness k of the pivot."""
    lat = _one_pivot()
    inertia = Inertia(0.00101, 0.00128)
    model, m = _twin(lat, inertia)
    f, _ = twin_modes(m, 2, read_twin(m).grip_dof)
    K = model.evaluate(np.zeros(model.n), 0.0).K.toarray()
    assert K.shape == (2, 2)
    ell = lat.link_length_mm
    meff = inertia.mp_t + 4 * inertia.mu_t_per_mm * ell / 3
    closed = np.sqrt(np.sort(np.linalg.eigvalsh(K)) / meff) / (2 * np.pi)
    assert np.allclose(f, closed, rtol=1e-6)


def _period(t, x):
    """Mean period of x(t) from its upward zero crossings (linear interpolation), s."""
    s = np.sign(x - np.mean(x))
    k = np.flatnonzero((s[:-1] < 0) & (s[1:] >= 0))
    tc = t[k] - (x[k] - np.mean(x)) * (t[k + 1] - t[k]) / (x[k + 1] - x[k])
    return float(np.mean(np.diff(tc)))


def test_free_vibration_frequency_equals_eigen_analysis():
    """The specimen released from its lowest mode shape rings at the reference eigen-analysis' f₁."""
    lat = paper_specimen()
    model, m = _twin(lat)
    md = with_dynamics(model, SPECIMEN_INERTIA)
    mo = modes(md, 2)
    f1 = float(mo.frequencies_Hz[0])
    shape = mo.point_shapes(md)[0]
    X = lat.X0 + 1e-3 * shape / np.max(np.abs(shape))
    T = 6 / f1
    rest = Motion(np.linspace(0.0, T, 601), np.zeros(601))
    res = simulate_dynamic(m, rest, DynTwinOptions(courant=0.5), initial=(X, None))
    assert res.ok
    k = int(np.argmax(np.abs(shape[:lat.n_main, 1])))
    f_td = 1.0 / _period(res.t_s, res.xy[:, k, 1])
    assert abs(f_td / f1 - 1) < 2e-3


@pytest.mark.parametrize("alpha, beta", [(200.0, 0.0), (0.0, 2e-5)])
def test_modal_decay_rate_is_alpha_and_beta(alpha, beta):
    """Free vibration of the one-pivot sheet decays as exp(−(α/2 + βω²/2)·t) (Rayleigh damping, exact)."""
    lat = _one_pivot()
    inertia = Inertia(0.00101, 0.00128)
    model, m = _twin(lat, inertia, Damping(alpha, beta))
    f, _ = twin_modes(m, 2, read_twin(m).grip_dof)
    w = 2 * np.pi * f[0]
    X = lat.X0.copy()
    piv = int(lat.pivots[0])
    X[piv, 0] += 1e-3
    T = 8 / f[0]
    rest = Motion(np.linspace(0.0, T, 2001), np.zeros(2001))
    res = simulate_dynamic(m, rest, DynTwinOptions(courant=0.3), initial=(X, None))
    x = res.X[:, piv, 0] - lat.X0[piv, 0]
    y = res.X[:, piv, 1] - lat.X0[piv, 1]
    assert np.max(np.abs(y)) < 1e-9                  # the x mode alone (symmetric sheet)
    # envelope: √(x² + (ẋ/ω)²) decays exactly at the modal rate
    xd = np.gradient(x, res.t_s)
    env = np.sqrt(x ** 2 + (xd / w) ** 2)
    sl = slice(200, 1800)
    rate = -np.polyfit(res.t_s[sl], np.log(env[sl]), 1)[0]
    expect = alpha / 2 + beta * w ** 2 / 2
    assert abs(rate / expect - 1) < 0.02


def test_alpha_force_is_minus_alpha_M_qdot():
    """The applied α force equals −α·mj_fullM·q̇ (the crosshead's armature row excluded)."""
    alpha = 37.0
    _, m = _twin(paper_specimen(), damping=Damping(alpha, 0.0))
    sim = DynamicTwin(m)
    d, mm = sim.d, sim.m
    rng = np.random.default_rng(1)
    d.qvel[:] = rng.normal(size=mm.nv)
    mujoco.mj_step1(mm, d)
    Mv = np.zeros(mm.nv)
    mujoco.mj_mulM(mm, d, Mv, d.qvel)
    M = np.zeros((mm.nv, mm.nv))
    mujoco.mj_fullM(mm, d, M)
    M[sim.g, sim.g] -= sim.A_g
    a, b = sim.alpha_force(Mv, d.qvel), -alpha * M @ d.qvel
    rows = np.arange(mm.nv) != sim.g
    assert np.allclose(a[rows], b[rows], rtol=1e-12, atol=1e-12 * np.abs(b).max())
    # the grip row: the crosshead (about 1e6 × the sheet) taken out, so agreement to round-off of A_g·v
    assert abs(a[sim.g] - b[sim.g]) < 1e-14 * alpha * sim.A_g * abs(d.qvel[sim.g])


def test_energy_balance_and_reaction_sign():
    """Ramp-and-hold with α and β: work of the grip = Δkinetic + Δstored + dissipated (to 2e-3 of the work)."""
    lat = paper_specimen()
    _, m = _twin(lat, damping=Damping(50.0, 1e-5))
    res = simulate_dynamic(m, ramp_and_hold(0.5, 0.005, 0.005, 1e-4))
    assert res.ok
    assert np.max(np.abs(res.balance)) < 2e-3 * res.work[-1]
    assert res.dissipated[-1] > 0 and np.all(np.diff(res.dissipated) >= -1e-15)
    assert res.R_N[len(res.R_N) // 2] > 0                   # tension while pulled
    assert np.allclose(res.u_mm, ramp_and_hold(0.5, 0.005, 0.005, 1e-4).u_mm, atol=1e-12)


def test_frequencies_match_reference_eigen_analysis_specimen():
    """The 10 lowest frequencies of the MuJoCo twin (mj_fullM, twin K) = the model's modes to 1e-6 (target 0.1 %)."""
    lat = paper_specimen()
    model, m = _twin(lat)
    f_mj, _ = twin_modes(m, 10, read_twin(m).grip_dof)
    f_ref = modes(with_dynamics(model, SPECIMEN_INERTIA), 10).frequencies_Hz
    assert np.max(np.abs(f_mj / f_ref - 1)) < 1e-6


@pytest.mark.slow
def test_frequencies_match_reference_eigen_analysis_20x3():
    lat = Lattice(20, 3, 13.0, 4)
    model, m = _twin(lat)
    f_mj, _ = twin_modes(m, 10, read_twin(m).grip_dof)
    f_ref = modes(with_dynamics(model, SPECIMEN_INERTIA), 10).frequencies_Hz
    assert np.max(np.abs(f_mj / f_ref - 1)) < 1e-6


def _reference_R(model, motion, damping, substeps):
    from panto_mj.solve.dynamics import solve_dynamic
    md = with_dynamics(model, SPECIMEN_INERTIA, damping)
    a = solve_dynamic(md, motion, substeps=substeps).R_N
    b = solve_dynamic(md, motion, substeps=2 * substeps).R_N
    return b + (b - a) / 3                    # Richardson: Newmark is second order


def test_reaction_matches_reference_short_ramp():
    """5 ms ramp of the specimen: MuJoCo R(t) within 1e-3 of max |R| of the (Richardson-extrapolated) Newmark
    reference at the default step, and the error falls as the step is refined."""
    lat = paper_specimen()
    model, m = _twin(lat)
    motion = ramp_and_hold(0.5, 0.005, 0.0, 1e-4)
    ref = _reference_R(model, motion, Damping(), 8)
    errs = []
    for c in (0.8, 0.4):
        res = simulate_dynamic(m, motion, DynTwinOptions(courant=c))
        errs.append(np.max(np.abs(res.R_N - ref)) / np.max(np.abs(ref)))
    assert errs[1] < 1e-3
    assert errs[1] < 0.6 * errs[0]


@pytest.mark.slow
@pytest.mark.parametrize("case", ["specimen", "20x3"])
@pytest.mark.parametrize("kind", ["ramp", "harmonic"])
def test_reaction_matches_reference_1e3(case, kind):
    """Issue 20 target: 40 ms, R(t) within 1e-3 of max |R| of the reference (α = 50 1/s, β = 1e-5 s)."""
    lat = paper_specimen() if case == "specimen" else Lattice(20, 3, 13.0, 4)
    dmp = Damping(50.0, 1e-5)
    model, m = _twin(lat, damping=dmp)
    motion = ramp_and_hold(1.0, 0.01, 0.03, 1e-4) if kind == "ramp" else harmonic(0.5, 100.0, 0.04, 1e-4)
    ref = _reference_R(model, motion, dmp, 4)
    res = simulate_dynamic(m, motion)
    assert res.ok
    assert np.max(np.abs(res.R_N - ref)) / np.max(np.abs(ref)) < 1e-3
    assert np.max(np.abs(res.balance)) < 1e-3 * np.max(np.abs(res.work))


def test_bad_dynamic_input_is_named():
    lat = paper_specimen()
    model = build_model(lat, ABS)
    from panto_mj.twin.spec import model_to_spec
    with pytest.raises(DynTwinError, match="no mass"):
        simulate_dynamic(model_to_spec(model).compile(), ramp_and_hold(1.0, 0.01, 0.0, 1e-3))
    m = dynamic_spec(model, SPECIMEN_INERTIA).compile()
    with pytest.raises(DynTwinError, match="u_mm = 0"):
        simulate_dynamic(m, Motion([0.0, 1e-3, 2e-3, 3e-3], [0.1, 0.2, 0.3, 0.4]))
    with pytest.raises(ValueError, match="not increasing in time"):
        Motion([0.0, 2e-3, 1e-3, 3e-3], [0.0, 0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="line density"):
        Inertia(-1.0, 0.0)
    with pytest.raises(MjcfError, match="layout"):
        dynamic_spec(model, SPECIMEN_INERTIA, layout="fiber")
    with pytest.raises(DynTwinError, match="courant"):
        DynTwinOptions(courant=1.5)
    with pytest.raises(DynTwinError, match="RK4 as Euler"):
        DynTwinOptions(integrator="rk4")


def test_cli_generate_and_simulate_dynamic(tmp_path, capsys):
    from panto_mj.cli.main import main
    xml = tmp_path / "m.xml"
    assert main(["generate", "--a", "6.5", "--b", "2", "--s", "2.2", "--line-density", "0.00101",
                 "--pivot-mass", "0.00128", "--alpha", "20", "--beta", "1e-5", "-o", str(xml)]) == 0
    mot = tmp_path / "motion.csv"
    ramp_and_hold(0.5, 0.004, 0.002, 2e-4).write_csv(mot)
    out = tmp_path / "sim"
    assert main(["simulate", str(xml), "--dynamic", "--motion", str(mot), "--out", str(out)]) == 0
    head = (tmp_path / "sim.run.csv").read_text().splitlines()[0].split(",")
    assert head[:3] == ["t_s", "u_mm", "R_N"] and "T_kinetic_Nmm" in head and "D_dissipated_Nmm" in head
    meta = json.loads((tmp_path / "sim.json").read_text())
    assert meta["specimen"]["mass"] == {"line_density_g_per_mm": 0.00101, "pivot_mass_g": 0.00128}
    from panto_mj.io.recording import read_recording
    rec = read_recording(out)
    assert rec.mass == Inertia(0.00101, 0.00128) and rec.t_s is not None and len(rec.t_s) == 31
    rec_head = (tmp_path / "sim.csv").read_text().splitlines()[0].split(",")
    assert rec_head[:3] == ["t_s", "u_mm", "R_N"]
    # errors a user can fix: a quasi-static twin, no motion, a bad table
    q = tmp_path / "q.xml"
    assert main(["generate", "--a", "6.5", "--b", "2", "--s", "2.2", "-o", str(q)]) == 0
    assert main(["simulate", str(q), "--dynamic", "--protocol", "harmonic", "--out", str(out)]) == 2
    assert "no mass" in capsys.readouterr().err
    assert main(["simulate", str(xml), "--dynamic", "--out", str(out)]) == 2
    assert "--motion" in capsys.readouterr().err
    assert main(["simulate", str(xml), "--dynamic", "--motion", str(tmp_path / "none.csv"), "--out", str(out)]) == 2
    assert "no such file" in capsys.readouterr().err
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,u_mm\n0,0\n0.002,0.1\n0.001,0.2\n0.003,0.3\n")
    assert main(["simulate", str(xml), "--dynamic", "--motion", str(bad), "--out", str(out)]) == 2
    assert "not increasing" in capsys.readouterr().err
    assert main(["generate", "--a", "6.5", "--b", "2", "--s", "2.2", "--line-density", "-1", "-o", str(xml)]) == 2


def test_animation_of_a_wave_at_the_stated_slow_motion(tmp_path):
    """A fast ramp of 20x3: the energy front starts at the moving grip and the GIF plays at the slow motion
    asked for (frame duration = run time between frames × factor)."""
    from panto_mj.viz.gl import RenderError
    from panto_mj.viz.dynamic_animation import animate_dynamic, history_from_dynamic
    lat = Lattice(20, 3, 13.0, 4)
    _, m = _twin(lat)
    res = simulate_dynamic(m, ramp_and_hold(0.5, 5e-4, 1e-4, 2e-5))
    h = history_from_dynamic(res, frames=31)
    # at the end of the ramp the strain energy sits near the right grip, not yet at the left one
    x_mid = lat.X0[lat.links].mean(axis=1)[:, 0]
    k = int(np.argmin(np.abs(res.t_s[np.linspace(0, len(res.t_s) - 1, 31).round().astype(int)] - 5e-4)))
    dens = h.density[k]
    right, left = x_mid > 0.75 * x_mid.max(), x_mid < 0.25 * x_mid.max()
    assert dens[right].mean() > 20 * dens[left].mean()
    try:
        path, factor = animate_dynamic(res, tmp_path / "wave.gif", frames=11, slowmo=5000.0, size=(320, 180))
    except RenderError as exc:
        pytest.skip(f"no OpenGL backend for offscreen rendering: {exc}")
    from PIL import Image
    im = Image.open(path)
    assert im.n_frames == 11 and factor == 5000.0
    dt_run = (res.t_s[-1] - res.t_s[0]) / 10
    assert abs(im.info["duration"] - 1000 * dt_run * 5000.0) <= 1


def test_too_long_a_step_is_reported_unstable():
    """Beyond the spectrum's stability limit the run stops with status UNSTABLE (not a silently reset state)."""
    lat = paper_specimen()
    _, m = _twin(lat)
    h = DynamicTwin(m).h_max / 0.4            # the stability limit 2/ω_max
    res = simulate_dynamic(m, ramp_and_hold(1.0, 0.002, 0.002, 1e-4), DynTwinOptions(timestep_s=4 * h))
    assert not res.ok and "courant" in res.message
    assert np.isnan(res.R_N[-1])


def test_pivot_viscosity_acts_in_the_dynamic_twin():
    """Pivot viscosity (tendon damping c of the effects library) keeps acting in dynamics: MuJoCo's R(t)
    approaches the reference's as the reference's step is refined (its viscous increments are backward
    Euler: first order), within 2.5e-3 of max |R| of the first-order extrapolated reference."""
    from panto_mj.model.effects.pivot_viscosity import PivotViscosity
    from panto_mj.solve.dynamics import solve_dynamic
    model = PivotViscosity().apply(build_model(paper_specimen(), ABS), {"c_visc": 1e-3})
    motion = ramp_and_hold(0.5, 0.005, 0.005, 1e-4)
    m = dynamic_spec(model, SPECIMEN_INERTIA, Damping()).compile()
    res = simulate_dynamic(m, motion)
    assert res.ok and res.dissipated[-1] > 0
    md = with_dynamics(model, SPECIMEN_INERTIA, Damping())
    R = {s: solve_dynamic(md, motion, substeps=s).R_N for s in (4, 8, 16)}
    scale = np.max(np.abs(R[16]))
    err = [np.max(np.abs(res.R_N - R[s])) / scale for s in (4, 8, 16)]
    assert err[0] > err[1] > err[2]
    assert np.max(np.abs(res.R_N - (2 * R[16] - R[8]))) / scale < 2.5e-3
    assert np.max(np.abs(res.balance)) < 1e-3 * res.work[-1]
