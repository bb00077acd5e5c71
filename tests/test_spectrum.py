"""Time step and damping from the spectrum: analytic chains, MuJoCo's implicit step, the twin's constrained modes."""
import math

import mujoco
import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

from panto_mj.twin.spectrum import (implicit_contraction, relaxation_step, scaled_spectrum, spectral_dynamics,
                                    twin_stiffness)


def chain(n, k=1.0):
    """n masses between two walls, springs k: K = k·tridiag(−1, 2, −1)."""
    return sp.diags([-k * np.ones(n - 1), 2 * k * np.ones(n), -k * np.ones(n - 1)], [-1, 0, 1])


@pytest.mark.parametrize("n", [5, 40])
def test_jacobi_scaled_chain_has_the_analytic_extreme_eigenvalues(n):
    s = scaled_spectrum(chain(n, 3.0), 6.0 * np.ones(n))
    assert s.lam_min == pytest.approx(1 - math.cos(math.pi / (n + 1)), rel=1e-8)
    exact_max = 1 + math.cos(math.pi / (n + 1))
    assert exact_max <= s.lam_max_bound <= 2.0 + 1e-12       # Gershgorin bounds the largest from above
    assert s.n_free == n


def test_a_connect_joining_two_half_chains_gives_the_whole_chain():
    """Two fixed-free chains of n+1 dofs pinned at their free ends = one fixed-fixed chain of 2n+1 dofs."""
    n = 7
    half = sp.diags([-np.ones(n), np.r_[2 * np.ones(n), 1.0], -np.ones(n)], [-1, 0, 1])
    K = sp.block_diag([half, half])
    d = K.diagonal()
    J = np.zeros((2, 2 * n + 2))
    J[1, n], J[1, 2 * n + 1] = 1.0, -1.0                  # row 0 all zero (like a planar connect's z row)
    s = scaled_spectrum(K, d, J)
    assert s.n_free == 2 * n + 1
    assert s.lam_min == pytest.approx(1 - math.cos(math.pi / (2 * n + 2)), rel=1e-8)


@pytest.mark.parametrize("rho", [0.1, 0.01])
def test_relaxation_step_follows_sqrt_m_over_k_on_a_chain(rho):
    """h = (1/ρ − 1)/ω_min with ω_min = 2√(k/m)·sin(π/(2(n+1))) of the fixed-fixed chain."""
    n = 12
    hs = {}
    for m_, k in ((1.0, 1.0), (4.0, 1.0), (1.0, 4.0), (9.0, 0.25)):
        omega = math.sqrt(scaled_spectrum(chain(n, k), m_ * np.ones(n)).lam_min)   # eig of M^-1 K
        assert omega == pytest.approx(2 * math.sqrt(k / m_) * math.sin(math.pi / (2 * (n + 1))), rel=1e-8)
        hs[m_, k] = relaxation_step(omega, rho)
    assert hs[4.0, 1.0] / hs[1.0, 1.0] == pytest.approx(2.0, rel=1e-8)
    assert hs[1.0, 4.0] / hs[1.0, 1.0] == pytest.approx(0.5, rel=1e-8)
    assert hs[9.0, 0.25] / hs[1.0, 1.0] == pytest.approx(6.0, rel=1e-8)
    # the critically damped slowest mode is then down by exactly rho per step
    assert implicit_contraction(hs[1.0, 1.0] * 2 * math.sin(math.pi / (2 * (n + 1))), 1.0) == pytest.approx(rho, rel=1e-6)


def test_contraction_is_that_of_mujocos_discrete_integrator():
    """A spring-mass-damper slide under MuJoCo's discrete integrator shrinks by implicit_contraction per step."""
    for W, zeta in ((3.0, 3.0), (20.0, 0.05 * 20 ** 0.5), (0.5, 2.0)):
        k, mass, h = 50.0, 2e-3, 1e-2
        omega = W / h
        arm = k / omega ** 2 - mass
        xml = f"""<mujoco><option timestep="{h}" integrator="discrete" gravity="0 0 0"/>
          <worldbody><body><joint name="x" type="slide" axis="1 0 0" stiffness="{k}" armature="{arm!r}"
            damping="{2 * zeta * math.sqrt(k * k / omega ** 2)!r}"/>
            <geom type="sphere" size="0.1" mass="{mass}"/></body></worldbody></mujoco>"""
        m = mujoco.MjModel.from_xml_string(xml)
        d = mujoco.MjData(m)
        d.qpos[0] = 1.0
        xs = []
        for _ in range(400):
            mujoco.mj_step(m, d)
            xs.append(math.hypot(d.qpos[0], h * d.qvel[0]))
        i, j = 60, 160
        assert xs[j] > 1e-250
        measured = (xs[j] / xs[i]) ** (1.0 / (j - i))
        assert measured == pytest.approx(implicit_contraction(W, zeta), rel=2e-2)


def test_twin_constrained_modes_equal_a_dense_null_space_computation():
    """Lanczos on the KKT system = dense eigenvalues of Zᵀ K Z against Zᵀ D Z (Z spans null(J))."""
    from panto_mj.model.lattice import paper_specimen
    from panto_mj.twin.read import read_twin
    from panto_mj.twin.spec import generate
    tw = read_twin(generate(paper_specimen(), 6.5, 2.0, 2.2))
    K, d, J = twin_stiffness(tw.m)
    s = scaled_spectrum(K, d, J)
    assert s.n_free == 86 + 1                 # the reference model's free dofs and the grip slide
    Z = sla.null_space(J.toarray())
    lam = sla.eigh(Z.T @ K.toarray() @ Z, Z.T @ np.diag(d) @ Z, eigvals_only=True)
    assert len(lam) == s.n_free
    assert s.lam_min == pytest.approx(lam[0], rel=1e-6)
    assert lam[-1] <= s.lam_max_bound
    tau, zeta, _ = spectral_dynamics(tw.m, rho=0.1)
    assert zeta == pytest.approx(math.sqrt(lam[0]), rel=1e-6)
    assert implicit_contraction(math.sqrt(lam[0]) / tau, zeta / math.sqrt(lam[0])) == pytest.approx(0.1, rel=1e-5)  # a double root: ~√eps


def test_generated_spectrum_dynamics_match_the_compiled_twin_and_need_no_setconst():
    """Dynamics(rule='spectrum') at generation (plan matrices) = the rule on the compiled twin (MuJoCo's
    own Jacobian); simulate(twin_dynamics=True) then runs on the file's constants."""
    from panto_mj.model.lattice import Lattice
    from panto_mj.twin.options import Dynamics, apply_dynamics
    from panto_mj.twin.quasistatic import SimOptions, Simulator
    from panto_mj.twin.read import read_twin
    from panto_mj.twin.spec import generate
    for layout in ("star", "fiber"):
        dyn = Dynamics(rule="spectrum", rho=0.3)
        tw = read_twin(generate(Lattice(8, 2, 10.0, 3), 6.5, 2.0, 2.2, layout=layout, dynamics=dyn))
        meta = tw.meta["dynamics"]
        tau, zeta, s = spectral_dynamics(tw.m, rho=0.3)
        assert meta["rule"] == "spectrum"
        assert meta["tau_s"] == pytest.approx(tau, rel=1e-10) and meta["zeta"] == pytest.approx(zeta, rel=1e-10)
        m = tw.m
        arm, damp = m.dof_armature.copy(), m.dof_damping.copy()
        apply_dynamics(m, Dynamics(tau_s=meta["tau_s"], zeta=meta["zeta"]))
        np.testing.assert_allclose(arm, m.dof_armature, rtol=1e-13, atol=0)
        np.testing.assert_allclose(damp, m.dof_damping, rtol=1e-13, atol=0)
        sim = Simulator(tw, SimOptions(twin_dynamics=True))
        assert sim.tau == meta["tau_s"] and np.array_equal(sim.m.dof_armature, arm)


def test_spectrum_dynamics_settle_a_case_the_hand_set_ones_do_not():
    """20x3 point load with the Eq. 16 stiffnesses (a held-out case of benchmarks/spectrum.py), secant
    predictor: the hand-set tau = 3e-5 s, zeta = 1 stall there; the spectrum rule settles within 1e-4 of
    the reference (the quadratic predictor, the default, rescues the hand-set values too)."""
    from panto_mj.model import build_model
    from panto_mj.model.lattice import Lattice
    from panto_mj.model.loading import LoadCase
    from panto_mj.solve.reference import solve_path
    from panto_mj.twin.options import Dynamics
    from panto_mj.twin.quasistatic import SimOptions, simulate
    from panto_mj.twin.read import read_twin
    from panto_mj.twin.spec import model_to_spec
    model = build_model(Lattice(20, 3, 13.0, 4), (369.871239, 23.116952, 4.888446), u_max=12.0,
                        test=LoadCase("point_load"))
    ref = solve_path(model, 20, "newton")
    tw = read_twin(model_to_spec(model, dynamics=Dynamics(rule="spectrum")))
    res = simulate(tw, SimOptions(points=20, twin_dynamics=True, predictor="secant"))
    assert res.ok, res.message
    assert np.max(np.abs(res.R - ref.R[1:])) <= 1e-4 * np.max(np.abs(ref.R))
    assert max(p.steps for p in res.log) <= 30
    # the hand-set dynamics on the same twin, plain damped steps: none of the first points settles in
    # twice those steps (the adaptive driver, the default, settles them: tests/test_robustness.py)
    hand = simulate(tw, SimOptions(points=20, max_steps=60, predictor="secant", driver="damped",
                                   lams=tuple(np.linspace(0.05, 0.25, 5))))
    assert not any(p.settled for p in hand.log)


def test_cli_generate_spectrum_then_simulate_with_the_twin_dynamics(tmp_path, capsys):
    import json

    from panto_mj.cli import main
    from panto_mj.twin.read import read_twin
    out = tmp_path / "m.xml"
    assert main(["generate", "--a", "6.5", "--b", "2.0", "--s", "2.2", "--dynamics", "spectrum",
                 "--rho", "0.3", "-o", str(out)]) == 0
    meta = read_twin(out).meta["dynamics"]
    tau, zeta, _ = spectral_dynamics(read_twin(out).m, rho=0.3)
    assert meta["tau_s"] == pytest.approx(tau, rel=1e-10) and meta["zeta"] == pytest.approx(zeta, rel=1e-10)
    assert main(["simulate", str(out), "--points", "4", "--twin-dynamics", "--quiet",
                 "--out", str(tmp_path / "sim")]) == 0
    assert json.loads((tmp_path / "sim.json").read_text())
    assert main(["generate", "--a", "6.5", "--b", "2.0", "--s", "2.2", "--dynamics", "spectrum",
                 "--rho", "1.5", "-o", str(out)]) == 2
    assert "--rho 1.5" in capsys.readouterr().err
