"""Lattice geometry and numbering against shared/recording-format.md."""
import numpy as np
import pytest

from panto_mj.model.lattice import Lattice, LatticeError, paper_specimen


def test_paper_specimen_counts_and_numbering():
    lat = paper_specimen()
    assert (lat.n_main, len(lat.pivots), len(lat.fibers), len(lat.segments), len(lat.links)) == (11, 7, 6, 12, 48)
    expected = [(0, 1), (0, -1), (1, 0), (2, 1), (2, -1), (3, 0), (4, 1), (4, -1), (5, 0), (6, 1), (6, -1)]
    assert [tuple(t) for t in lat.main_ij] == expected
    assert list(lat.pivots + 1) == [3, 4, 5, 6, 7, 8, 9]
    np.testing.assert_allclose(lat.link_length_mm, 13 * np.sqrt(2) / 4)
    np.testing.assert_allclose(1 - lat.link_length_mm / lat.segment_length_mm, 0.75)


def test_internal_pivots_have_four_quadrants_external_one():
    lat = paper_specimen()
    counts = np.bincount(lat.quad_pivot, minlength=lat.n_main)
    assert {k + 1: int(c) for k, c in enumerate(counts) if c} == {3: 4, 4: 1, 5: 1, 6: 4, 7: 1, 8: 1, 9: 4}
    # every quadrant is a right angle in the reference configuration
    X = lat.X0
    c, r1, r2 = lat.pivot_quads.T
    e1, e2 = X[r1] - X[c], X[r2] - X[c]
    np.testing.assert_allclose(np.arctan2(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0], (e1 * e2).sum(1)), np.pi / 2)


@pytest.mark.parametrize("nx,ny,sub", [(2, 1, 1), (4, 2, 3), (20, 3, 4), (8, 5, 2)])
def test_general_lattices_are_consistent(nx, ny, sub):
    lat = Lattice(nx, ny, 7.5, sub)
    L = lat.X0[lat.links[:, 1]] - lat.X0[lat.links[:, 0]]
    np.testing.assert_allclose(np.hypot(*L.T), lat.link_length_mm)        # equal links
    assert len(lat.links) == sub * len(lat.segments)
    main = lat.main_ij
    assert np.all((main.sum(1) - ny) % 2 == 0)
    # each segment joins diagonal neighbours
    d = np.abs(main[lat.segments[:, 1]] - main[lat.segments[:, 0]])
    assert np.all(d == 1)
    # grip points are exactly the i = 0 / i = nx main nodes plus one clamp point per held fiber end
    held = sum(int(main[f[0], 0] in (0, nx)) + int(main[f[-1], 0] in (0, nx)) for f in lat.fibers)
    assert len(lat.prescribed) == np.count_nonzero((main[:, 0] == 0) | (main[:, 0] == nx)) + held


def test_60x10_has_the_stated_size():
    assert 2 * len(Lattice(60, 10, 13.0, 4).free) == 8438


@pytest.mark.parametrize("args,word", [((5, 1, 13.0, 4), "nx"), ((6, 0, 13.0, 4), "ny"),
                                       ((6, 1, -1.0, 4), "pitch_mm"), ((6, 1, 13.0, 0), "subdivisions"),
                                       ((6.0, 1, 13.0, 4), "nx"), ((6, 1, float("nan"), 4), "pitch_mm")])
def test_impossible_lattices_are_refused_with_what_is_allowed(args, word):
    with pytest.raises(LatticeError, match=word):
        Lattice(*args)
