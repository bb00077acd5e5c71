"""The consistent mass matrix (issue 20): rigid-body mass and inertia, grips, reduction, errors."""
import numpy as np
import pytest

from panto_mj.errors import InputError
from panto_mj.model.assembly import Model, build_model
from panto_mj.model.inertia import Inertia, SPECIMEN_INERTIA
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.loading import LoadCase
from panto_mj.model.mass import mass_matrix
from panto_mj.model.terms import Axial


def _rigid(model, v):
    """Velocities of every point coordinate for a rigid translation v (mm/s)."""
    out = np.zeros((len(model.X0), 2))
    out[:] = v
    return out.ravel()


def test_rigid_translation_moves_links_and_pivots():
    lat = paper_specimen()
    model = build_model(lat)
    M = mass_matrix(model, SPECIMEN_INERTIA)
    mu, mp = SPECIMEN_INERTIA.mu_t_per_mm, SPECIMEN_INERTIA.mp_t
    expect = mu * lat.link_length_mm * len(lat.links) + mp * len(lat.pivots)
    assert M.total_t == pytest.approx(expect, rel=1e-12)
    for v in ((1.0, 0.0), (0.0, 1.0), (0.6, -0.8)):
        assert M.kinetic(_rigid(model, v)) == pytest.approx(0.5 * expect, rel=1e-12)


def test_link_is_a_rigid_rod_in_rotation():
    """A link spinning about its middle at ω: T = ½(μℓ³/12)ω² (consistent mass = rigid rod)."""
    L, mu, om = 3.7, 0.002, 5.0
    lat = paper_specimen()
    X0 = np.array([[0.0, 0.0], [L, 0.0]])
    m = Model(lat, X0, [Axial(np.array([[0, 1]]), np.array([L]), np.array([1.0]))],
              np.arange(4), np.zeros(4))
    M = mass_matrix(m, Inertia(mu, 0.0), pivots=[])
    v = np.array([0.0, -om * L / 2, 0.0, om * L / 2])
    assert M.kinetic(v) == pytest.approx(0.5 * (mu * 1e-6 * L ** 3 / 12) * om ** 2, rel=1e-12)
    # and the consistent block itself, per coordinate
    assert M.full.toarray()[np.ix_([0, 2], [0, 2])] == pytest.approx(mu * 1e-6 * L / 6 * np.array([[2, 1], [1, 2]]))


def test_clamped_link_with_point_mass():
    """One end clamped, the other free along the link with m_p: M_qq = m_p + μℓ₀/3 (the closed form's mass)."""
    L, mu, mp = 2.0, 0.003, 0.01
    X0 = np.array([[0.0, 0.0], [L, 0.0]])
    dof = np.array([-1, -1, 0, -1])
    m = Model(paper_specimen(), X0, [Axial(np.array([[0, 1]]), np.array([L]), np.array([5.0]))], dof, np.zeros(4))
    M = mass_matrix(m, Inertia(mu, mp), pivots=[1])
    assert M.qq.shape == (1, 1)
    assert M.qq[0, 0] == pytest.approx((mp + mu * L / 3) * 1e-6, rel=1e-12)


def test_reduction_and_grip_coupling():
    lat = Lattice(4, 1, 10.0, 2)
    model = build_model(lat)
    M = mass_matrix(model, SPECIMEN_INERTIA)
    F = M.full.toarray()
    free = np.flatnonzero(model.dof >= 0)
    order = np.argsort(model.dof[free])
    assert np.allclose(M.qq.toarray(), F[np.ix_(free[order], free[order])], rtol=0, atol=1e-20)
    # coupling to the travel: the right grip's x coordinates, summed
    gx = 2 * lat.right_grip
    assert np.allclose(M.qu, F[np.ix_(free[order], gx)].sum(1), rtol=0, atol=1e-22)
    assert M.qu.any() and M.uu > 0
    # grip and clamp points carry only link entries: no point mass there
    mu = SPECIMEN_INERTIA.mu_t_per_mm
    deg = np.bincount(lat.links.ravel(), minlength=lat.n_nodes)
    diag = np.diag(F)[0::2]
    links_only = 2 * mu * lat.link_length_mm / 6 * deg
    held = lat.prescribed
    assert np.allclose(diag[held], links_only[held], rtol=1e-12)
    assert np.allclose(diag[lat.pivots], links_only[lat.pivots] + SPECIMEN_INERTIA.mp_t, rtol=1e-12)


def test_point_load_pinned_node_carries_nothing_extra():
    lat = Lattice(4, 1, 10.0, 1, grips="left")
    test = LoadCase("point_load")
    model = build_model(lat, test=test)
    k = test.loaded_node(test.lattice(lat))
    M = mass_matrix(model, Inertia(0.001, 0.5))
    F = M.full.toarray()
    deg = np.bincount(model.lattice.links.ravel(), minlength=len(model.X0))
    assert F[2 * k, 2 * k] == pytest.approx(2 * 0.001e-6 * model.lattice.link_length_mm / 6 * deg[k])


def test_pivot_compliance_shares_the_pivot_mass():
    from panto_mj.model.effects import PivotCompliance
    lat = Lattice(4, 1, 10.0, 2)
    base = build_model(lat)
    split = PivotCompliance().apply(base, {"k_pivot": 10.0})
    M0, M1 = mass_matrix(base, SPECIMEN_INERTIA), mass_matrix(split, SPECIMEN_INERTIA)
    assert M1.total_t == pytest.approx(M0.total_t, rel=1e-12)
    assert M1.kinetic(_rigid(split, (1.0, 2.0))) == pytest.approx(M0.kinetic(_rigid(base, (1.0, 2.0))), rel=1e-12)


def test_no_mass_is_a_clear_error():
    with pytest.raises(InputError, match="no mass"):
        mass_matrix(build_model(Lattice(2, 1, 10.0, 1)))
    with pytest.raises(InputError, match="line density"):
        Inertia(-1.0, 0.0)
    with pytest.raises(InputError, match="pivot mass"):
        Inertia(0.001, -0.1)
