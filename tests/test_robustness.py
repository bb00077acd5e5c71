"""The MuJoCo twin settles with its defaults wherever the reference converges (issue 19).

Fast: the hard cells of ``benchmarks/robustness.py`` that failed with the plain damped driver, the
exact-force corrections (cosine law, moved-anchor lever) and the instability diagnosis.  Slow: the
whole matrix (tests × fiber angles × lattices).
"""
import sys
from pathlib import Path

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.model import build_model
from panto_mj.model.lattice import Lattice
from panto_mj.model.loading import LoadCase
from panto_mj.solve.reference import solve_path
from panto_mj.twin.files import to_xml
from panto_mj.twin.quasistatic import SimOptions, SimStatus, simulate
from panto_mj.twin.read import read_twin
from panto_mj.twin.spec import model_to_spec

BEST = (6.5, 2.0, 2.2)
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


def _run(lat, test, u_max, points=20, **kw):
    model = build_model(lat, BEST, u_max=u_max, test=test)
    ref = solve_path(model, points, "newton")
    sim = simulate(read_twin(to_xml(model_to_spec(model))), SimOptions(points=points, **kw))
    return model, ref, sim


def _errors(ref, sim, u_max):
    dR = np.max(np.abs(sim.R - ref.R[1:])) / np.max(np.abs(ref.R))
    dX = np.max(np.abs(sim.main_xy - ref.main_xy[1:])) / abs(u_max)
    return dR, dX


@pytest.mark.parametrize("name, test", [("bias 60°", LoadCase()),
                                        ("point load along a 60° fiber", LoadCase("point_load", direction_deg=30.0))])
def test_hard_specimen_cells_settle_with_the_defaults(name, test):
    """α = 60° bias extension (every point from λ = 0.65 on hit the 500-step default before) and a point
    load along a fiber at 60° (stalled from λ ≈ 0.7): all settle, within 1e-4 of the reference, and the
    plain damped driver (the old default) does not settle the bias case."""
    lat = Lattice(6, 1, 13.0, 4, fiber_angle_deg=60.0)
    model, ref, sim = _run(lat, test, 12.0)
    assert sim.ok, sim.message
    dR, dX = _errors(ref, sim, 12.0)
    assert dR <= 1e-4 and dX <= 1e-4
    assert np.median([p.steps for p in sim.log]) <= 50
    assert all(p.outcome == "settled" for p in sim.log)
    if test.kind == "bias_extension":
        old = simulate(sim.twin, SimOptions(points=20, driver="damped"))
        assert not old.ok and sum(p.steps for p in old.log) > 5 * sim.steps


def test_the_issue_reproduction_exits_zero(tmp_path, capsys):
    """`panto-mj generate --fiber-angle 60` then `panto-mj simulate m.xml --points 20` (exited 1)."""
    xml = tmp_path / "m.xml"
    assert main(["generate", "--fiber-angle", "60", "--a", "6.5", "--b", "2.0", "--s", "2.2", "-o", str(xml)]) == 0
    assert main(["simulate", str(xml), "--points", "20", "--out", str(tmp_path / "r")]) == 0
    assert "all 20 points settled" in capsys.readouterr().out


def test_a_20x3_point_load_along_a_30_degree_fiber_settles():
    """R up to 13 N: Anderson mixing of 8 steps stagnated near 1e-5 N at u = 38 mm; 16 or 24 (the default) settle it."""
    lat = Lattice(20, 3, 13.0, 4, fiber_angle_deg=30.0)
    model, ref, sim = _run(lat, LoadCase("point_load", direction_deg=15.0), 40.0)
    assert sim.ok, sim.message
    dR, dX = _errors(ref, sim, 40.0)
    assert dR <= 1e-4 and dX <= 1e-4


def test_the_twins_equilibrium_is_the_references_on_20x3_at_large_travel():
    """Root cause of the 20×3 drift: MuJoCo holds the cosine bending law as its x⁴ Taylor polynomial and
    the moved connect anchors put the pin force on a lever off by the soft gap.  With both put right
    (twin/exact.py) the reference model's residual at the twin's settled state is at the settling
    tolerance (1e-8 N here), without them 100× above it at u = 36 mm."""
    lat = Lattice(20, 3, 13.0, 4)
    model = build_model(lat, BEST, u_max=36.0)
    tw = read_twin(to_xml(model_to_spec(model)))
    out = {}
    for exact in (True, False):
        sim = simulate(tw, SimOptions(lams=(0.25, 0.5, 0.75, 0.9, 1.0), tol_N=1e-8, tol_rel=0.0,
                                      exact_forces=exact))
        assert sim.ok, sim.message
        out[exact] = float(np.max(np.abs(model.residual(model.displacements(sim.X[-1]), 1.0))))
    assert out[True] <= 2e-8
    assert out[False] >= 100 * out[True]


def test_the_cosine_correction_gives_the_gradient_of_the_cosine_energy():
    """qfrc_spring + the correction = −∂E/∂q with E the springs' energy under the exact cosine law
    (polynomial energies + Exact.cosine_energy), by central differences at turning angles up to 0.6 rad;
    without the correction the force misses it by ≈ b·x⁵/120."""
    import mujoco
    from panto_mj.twin.quasistatic import Simulator, element_energies
    sim = Simulator(model_to_spec(build_model(Lattice(6, 1, 13.0, 4), BEST)))
    ex, m, d = sim.exact, sim.m, sim.d
    rng = np.random.default_rng(3)
    q0 = m.qpos0 + rng.uniform(-0.6, 0.6, m.nq) * (m.jnt_type[m.dof_jntid] == mujoco.mjtJoint.mjJNT_HINGE)

    def energy(q):
        d.qpos[:] = q
        mujoco.mj_fwdPosition(m, d)
        e = element_energies(sim.tw, d)
        for k, v in ex.cosine_energy(q).items():
            e[k] = e.get(k, 0.0) + v
        return sum(e.values())

    d.qpos[:] = q0
    mujoco.mj_forward(m, d)
    f_mj = d.qfrc_spring.copy()
    f = f_mj + ex.cosine_force(q0)
    dofs = np.unique(np.concatenate([ex.jv, ex.Tv.indices if len(ex.tid) else []]).astype(int))[:40]
    h = 1e-6
    g = np.array([(energy(q0 + h * np.eye(m.nq)[i]) - energy(q0 - h * np.eye(m.nq)[i])) / (2 * h) for i in dofs])
    np.testing.assert_allclose(f[dofs], -g, atol=1e-6 * np.max(np.abs(g)))
    assert np.max(np.abs(f_mj[dofs] + g)) > 1e3 * np.max(np.abs(f[dofs] + g))


def test_the_cosine_correction_follows_stiffness_edits():
    """Exact caches its coefficients; after the stiffnesses are edited and set_tau is called (as rupture and
    identification do) the correction scales with them, and an element set to zero gets none."""
    import mujoco
    from panto_mj.twin.quasistatic import Simulator
    sim = Simulator(model_to_spec(build_model(Lattice(6, 1, 13.0, 4), BEST)))
    ex, m = sim.exact, sim.m
    rng = np.random.default_rng(5)
    q = m.qpos0 + rng.uniform(-0.5, 0.5, m.nq) * (m.jnt_type[m.dof_jntid] == mujoco.mjtJoint.mjJNT_HINGE)
    f1 = ex.cosine_force(q)
    m.jnt_stiffness[ex.jid] *= 2.0
    m.jnt_stiffnesspoly[ex.jid] *= 2.0
    m.tendon_stiffness[ex.tid] *= 2.0
    m.tendon_stiffnesspoly[ex.tid] *= 2.0
    np.testing.assert_array_equal(ex.cosine_force(q), f1)          # cached until refreshed
    sim.set_tau(sim.tau, setconst=False)
    np.testing.assert_allclose(ex.cosine_force(q), 2.0 * f1, rtol=1e-12, atol=1e-15)
    owns = ex._remainder(q[ex.jq] - m.qpos_spring[ex.jq], m.jnt_stiffness[ex.jid], *m.jnt_stiffnesspoly[ex.jid, :2].T)
    i = int(np.argmax(np.abs(owns)))                                # the joint turned furthest
    j, dof, own = ex.jid[i], ex.jv[i], owns[i]
    m.jnt_stiffness[j] = 0.0
    m.jnt_stiffnesspoly[j] = 0.0
    sim.set_tau(sim.tau, setconst=False)
    expected = 2.0 * f1
    expected[dof] += own                                            # its own remainder gone, tendons' kept
    assert abs(own) > 1e-6
    np.testing.assert_allclose(ex.cosine_force(q), expected, rtol=1e-12, atol=1e-12)


def test_the_anderson_normal_equations_match_least_squares():
    """_gram_solve (Cholesky of the scaled Gram matrix, eigen-solve fallback) against numpy's SVD least
    squares: the same γ on independent secants, the same (minimal) residual on dependent ones."""
    from panto_mj.twin.quasistatic import _least_squares
    rng = np.random.default_rng(11)
    dF = rng.normal(size=(24, 300)) * np.logspace(0, -4, 24)[:, None]
    f = rng.normal(size=300)
    ref = np.linalg.lstsq(dF.T, f, rcond=None)[0]
    np.testing.assert_allclose(_least_squares(dF, f), ref, rtol=1e-8, atol=1e-10 * np.max(np.abs(ref)))
    dF[5] = dF[3] + 1e-13 * dF[7]                                   # nearly dependent: the fallback
    best = np.linalg.norm(f - dF.T @ np.linalg.lstsq(dF.T, f, rcond=None)[0])
    assert np.linalg.norm(f - dF.T @ _least_squares(dF, f)) <= best * (1 + 1e-8)


def test_the_geometric_armature_cuts_steps_and_keeps_the_equilibrium():
    """α = 30° bias extension on the specimen, Anderson mixing alone (no model correction): with the
    geometric armature (SimOptions.geometric_armature) fewer MuJoCo steps (151 without, 112 with,
    measured), the same equilibria (both within 1e-4 of the reference, within 2e-6 of max R of each
    other).  With the model correction (the default) it is not needed: 28 steps without, 111 with."""
    model = build_model(Lattice(6, 1, 13.0, 4, fiber_angle_deg=30.0), BEST, u_max=12.0)
    ref = solve_path(model, 20, "newton")
    xml = to_xml(model_to_spec(model))
    off, on = (simulate(read_twin(xml), SimOptions(points=20, geometric_armature=g, model_correction=False))
               for g in (False, True))
    assert on.ok and off.ok
    for sim in (on, off):
        assert max(_errors(ref, sim, 12.0)) <= 1e-4
    assert np.max(np.abs(on.R - off.R)) <= 2e-6 * np.max(np.abs(ref.R))
    assert on.steps < 0.9 * off.steps


def test_a_genuine_instability_is_reported_with_the_points_before_it_kept():
    """Compression of the 60° specimen past u ≈ −5.5 mm, where the lowest eigenvalue of the tangent turns
    negative: the mixing would converge on the saddle; the twin stops there, says so and what would help,
    keeps the settled points (equal to the reference's), and `simulate` exits non-zero."""
    lat = Lattice(6, 1, 13.0, 4, fiber_angle_deg=60.0)
    model, ref, sim = _run(lat, LoadCase("compression", misalignment_deg=0.5), -8.0, points=16)
    assert sim.status is SimStatus.UNSTABLE
    assert "negative eigenvalue" in sim.message and "riks" in sim.message
    kept = [p.settled for p in sim.log]
    n = kept.index(False)
    assert n >= 8 and len(kept) == n + 1
    assert np.max(np.abs(sim.R[:n] - ref.R[1:n + 1])) <= 1e-4 * np.max(np.abs(ref.R[1:n + 1]))
    assert abs(sim.lam[n] * -8.0) > 5.0


@pytest.mark.slow
@pytest.mark.parametrize("lattice", ["6x1", "12x2", "20x3"])
def test_robustness_matrix(lattice):
    """Every test × fiber angle of benchmarks/robustness.py on one lattice, defaults: every cell settles or
    stops at a detected instability (negative tangent eigenvalue, compression only), R and node positions
    within 1e-4 of the reference on every settled point, median steps per point ≤ 50."""
    import robustness as rb
    for angle in rb.ANGLES:
        for test in rb.TESTS:
            r = rb.run_cell(test, angle, lattice, 20)
            where = f"{test} {angle}° {lattice}: {r['message']}"
            assert r["settled"] or (test == "compression" and r["unstable_at_mm"] is not None), where
            assert r["R_err"] <= 1e-4 and r["X_err"] <= 1e-4, where
            assert r["steps_median"] <= 50, where


def test_the_model_correction_cuts_steps_and_keeps_the_equilibrium():
    """α = 30° bias extension on the specimen: starting each point on the equilibrium of the model the twin
    describes (SimOptions.model_correction, the default) takes a fifth of the MuJoCo steps (151 without,
    28 with, measured), most points settle on their first step, and the equilibria are MuJoCo's: both runs
    within 1e-4 of the reference and within 2e-6 of max R of each other, every connect closed to ≤ 1e-6 mm."""
    model = build_model(Lattice(6, 1, 13.0, 4, fiber_angle_deg=30.0), BEST, u_max=12.0)
    ref = solve_path(model, 20, "newton")
    xml = to_xml(model_to_spec(model))
    off, on = (simulate(read_twin(xml), SimOptions(points=20, model_correction=c)) for c in (False, True))
    assert on.ok and off.ok
    for sim in (on, off):
        assert max(_errors(ref, sim, 12.0)) <= 1e-4
        assert max(p.gap_mm for p in sim.log) <= 1e-6
    assert np.max(np.abs(on.R - off.R)) <= 2e-6 * np.max(np.abs(ref.R))
    assert on.steps < 0.4 * off.steps
    assert sum(p.steps == 1 for p in on.log) >= 10
    assert any(p.corrected for p in on.log) and not any(p.corrected for p in off.log)
