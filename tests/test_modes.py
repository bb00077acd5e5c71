"""Modal analysis (issue 20): closed form, sparse vs dense, geometric stiffness, Rayleigh damping at rest."""
import numpy as np
import pytest

from panto_mj.errors import InputError
from panto_mj.model.assembly import Model, build_model
from panto_mj.model.damping import KelvinVoigt
from panto_mj.model.dynamic import with_dynamics
from panto_mj.model.inertia import Damping, Inertia, SPECIMEN_INERTIA
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.terms import Axial
from panto_mj.solve.dynamics import _System
from panto_mj.solve.modes import modes, modes_along_path


def one_link(k=5.0, L=2.0, mu=0.003, mp=0.01):
    """A link along x, point 0 clamped, point 1 free along x only, carrying m_p."""
    X0 = np.array([[0.0, 0.0], [L, 0.0]])
    m = Model(paper_specimen(), X0, [Axial(np.array([[0, 1]]), np.array([L]), np.array([k]))],
              np.array([-1, -1, 0, -1]), np.zeros(4), meta={"mass_points": [1]})
    return with_dynamics(m, Inertia(mu, mp))


@pytest.mark.parametrize("k,L,mu,mp", [(5.0, 2.0, 0.003, 0.01), (6.5, 4.596, 0.00101, 0.00128), (1.0, 1.0, 0.1, 0.0)])
def test_clamped_link_with_point_mass_closed_form(k, L, mu, mp):
    """ω² = k / (m_p + μℓ₀/3), masses in t (1 g = 1e-6 t)."""
    r = modes(one_link(k, L, mu, mp), 1)
    w2 = k / ((mp + mu * L / 3) * 1e-6)
    assert r.omega2[0] == pytest.approx(w2, rel=1e-12)
    assert r.frequencies_Hz[0] == pytest.approx(np.sqrt(w2) / (2 * np.pi), rel=1e-12)


def test_shift_invert_matches_dense():
    lat = Lattice(16, 4, 13.0, 3)
    m = with_dynamics(build_model(lat), SPECIMEN_INERTIA)
    assert m.n > 400
    sparse = modes(m, 8)
    assert sparse.method == "shift-invert"
    import scipy.linalg as sla
    from panto_mj.model.mass import mass_matrix
    K = m.evaluate(np.zeros(m.n), 0.0).K.toarray()
    w = sla.eigh(K, mass_matrix(m).qq.toarray(), eigvals_only=True, subset_by_index=[0, 7])
    assert np.allclose(sparse.omega2, w, rtol=1e-9)
    # M-orthonormal shapes that satisfy K φ = ω² M φ
    M = mass_matrix(m).qq
    V = sparse.shapes.T
    assert np.allclose(V.T @ (M @ V), np.eye(8), atol=1e-8)
    assert np.allclose(K @ V, (M @ V) * sparse.omega2, rtol=1e-7, atol=1e-6 * np.max(sparse.omega2) * 1e-9)


def test_stretching_raises_the_spectrum_and_the_tangent_is_used():
    """Geometric stiffness: under tension the lowest frequencies rise (the pre-stressed fibres stiffen)."""
    m = with_dynamics(build_model(paper_specimen()), SPECIMEN_INERTIA)
    u, f = modes_along_path(m, [0.0, 3.0, 6.0], 4)
    assert np.all(np.diff(f[:, 0]) > 0)
    # the frequency at u = 6 differs from a (wrong) rest-tangent analysis at the stretched configuration
    r6 = modes(m, 1, 6.0)
    assert r6.frequencies_Hz[0] == pytest.approx(f[2, 0], rel=1e-10)
    assert abs(r6.frequencies_Hz[0] / f[0, 0] - 1) > 0.05


def test_kelvin_voigt_at_rest_is_beta_times_the_tangent():
    """At the rest configuration C_β = β·K₀ (the geometric part of K vanishes there)."""
    lat = Lattice(4, 1, 10.0, 2)
    beta = 3e-5
    m = with_dynamics(build_model(lat), SPECIMEN_INERTIA, Damping(0.0, beta))
    S = _System(m)
    X = m.positions(np.zeros(m.n), 0.0)
    _, C, D = S.damping_forces(X, np.zeros(m.dof.size), True)
    K0 = m.evaluate(np.zeros(m.n), 0.0).K
    assert np.allclose(S.matrix(C).toarray(), beta * K0.toarray(), rtol=1e-12, atol=1e-15)
    assert abs(D).max() == 0.0          # at rest (ẋ = 0) the dashpot directions do not matter


def test_rayleigh_damping_ratio():
    m = with_dynamics(build_model(paper_specimen()), SPECIMEN_INERTIA, Damping(20.0, 2e-5))
    r = modes(m, 3)
    om = 2 * np.pi * r.frequencies_Hz
    assert np.allclose(r.damping_ratio, 20.0 / (2 * om) + 2e-5 * om / 2)


def test_modes_need_mass_and_a_sensible_count():
    m = build_model(paper_specimen())
    with pytest.raises(InputError, match="no mass"):
        modes(m, 2)
    with pytest.raises(InputError, match="at least one"):
        modes(with_dynamics(m, SPECIMEN_INERTIA), 0)
