"""Rupture as a model modifier: thresholds, criteria, breaks, loose fragments (panto_mj.model.rupture)."""
from __future__ import annotations

import numpy as np
import pytest

from panto_mj.model import build_model
from panto_mj.model.effects import PivotCompliance
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.rupture import (FiberRupture, PivotRupture, RuptureError, Thresholds, anchor_free_fragments,
                                    break_elements, extend_positions, free_fragments, with_rupture)
from panto_mj.solve.solvers import Status, newton


def _stretched(model, lam=0.6):
    r = newton(model, np.zeros(model.n), lam)
    assert r.status is Status.CONVERGED
    return r.u


def test_weibull_thresholds_follow_the_law_and_the_seed():
    t = Thresholds("weibull", scale=2.0, modulus=8.0, seed=3)
    v = t.draw(40_000)
    assert np.array_equal(v, Thresholds("weibull", scale=2.0, modulus=8.0, seed=3).draw(40_000))
    assert not np.array_equal(v, Thresholds("weibull", scale=2.0, modulus=8.0, seed=4).draw(40_000))
    # median scale·(ln 2)^(1/m); P(t ≤ scale) = 1 − 1/e
    assert np.median(v) == pytest.approx(2.0 * np.log(2) ** (1 / 8), rel=0.01)
    assert np.mean(v <= 2.0) == pytest.approx(1 - np.exp(-1), abs=0.01)
    assert np.all(Thresholds("uniform", scale=0.4).draw(7) == 0.4)


@pytest.mark.parametrize("make, words", [
    (lambda: Thresholds("gamma", scale=1.0), "uniform, per_element, weibull"),
    (lambda: Thresholds("uniform", scale=-1.0), "scale > 0"),
    (lambda: Thresholds("weibull", scale=1.0, modulus=0.0), "modulus"),
    (lambda: Thresholds("per_element"), "values="),
    (lambda: Thresholds("per_element", values=[1.0, -2.0]), "> 0"),
    (lambda: PivotRupture("stress", threshold=1.0), "angle, torque"),
    (lambda: FiberRupture("angle", threshold=1.0), "strain, force"),
    (lambda: FiberRupture("strain", threshold=0.1, values=[1.0]), "per_element"),
    (lambda: with_rupture(build_model(paper_specimen()), PivotRupture("angle")), "no threshold"),
    (lambda: with_rupture(build_model(paper_specimen()), PivotRupture("angle", distribution="per_element",
                                                                      values=[0.1, 0.2])), "7 pivots"),
    (lambda: break_elements(build_model(paper_specimen()), pivots=[0]), "not a pivot"),
])
def test_bad_rupture_options_say_what_is_allowed(make, words):
    with pytest.raises(RuptureError, match=words.replace("(", r"\(")) as exc:
        make()
    assert isinstance(exc.value, ValueError)


def test_criteria_measure_shear_angle_torque_strain_force():
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    q = _stretched(m)
    X = m.positions(q, 0.6)
    lat = m.lattice
    ang = with_rupture(m, PivotRupture("angle", threshold=1.0)).meta["rupture"][0]
    tor = with_rupture(m, PivotRupture("torque", threshold=1.0)).meta["rupture"][0]
    psi = ang.measure(m, X)
    assert np.allclose(tor.measure(m, X), 2.2 * psi)           # quadratic Eq. 3: torque = s·|ψ|
    c = 3                                                      # central pivot, main node 6
    assert lat.pivots[c] + 1 == 6
    sh = m.families[2]
    mine = np.abs(sh.strain(X)[lat.quad_pivot == lat.pivots[c]]).max()
    assert psi[c] == pytest.approx(mine)
    st = with_rupture(m, FiberRupture("strain", threshold=1.0)).meta["rupture"][0].measure(m, X)
    fo = with_rupture(m, FiberRupture("force", threshold=1.0)).meta["rupture"][0].measure(m, X)
    d = X[lat.links[:, 1]] - X[lat.links[:, 0]]
    eps = np.hypot(d[:, 0], d[:, 1]) / lat.link_length_mm - 1
    assert np.allclose(st, eps) and np.allclose(fo, 6.5 * lat.link_length_mm * eps)


def test_pivot_break_splits_the_node_and_removes_only_its_shear():
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    q = _stretched(m)
    X = m.positions(q, 0.6)
    c = 5
    b = break_elements(m, pivots=[c])
    assert len(b.X0) == len(m.X0) + 1 and b.n == m.n + 2
    Xb = extend_positions(X, m, b)
    qb = b.displacements(Xb)
    eb, e = b.evaluate(qb, 0.6, hessian=False), m.evaluate(q, 0.6, hessian=False)
    lost = m.families[2].evaluate(X)[0][m.lattice.quad_pivot == c].sum()
    assert eb.split["s"] == pytest.approx(e.split["s"] - lost, rel=1e-12)
    assert eb.split["a"] == pytest.approx(e.split["a"]) and eb.split["b"] == pytest.approx(e.split["b"])
    assert np.allclose(b.main_positions(Xb), m.main_positions(X))   # camera: midway between the layers
    # the two layers now move apart freely: gradient check of the split model (finite differences)
    rng = np.random.default_rng(0)
    qp = qb + 0.05 * rng.standard_normal(b.n)
    g = b.evaluate(qp, 0.6, hessian=False).s
    h = 1e-6
    for i in rng.choice(b.n, 12, replace=False).tolist() + [b.n - 2, b.n - 1]:
        dq = np.zeros(b.n)
        dq[i] = h
        fd = (b.evaluate(qp + dq, 0.6, hessian=False).E - b.evaluate(qp - dq, 0.6, hessian=False).E) / (2 * h)
        assert fd == pytest.approx(g[i], rel=1e-5, abs=1e-8)


def test_pivot_break_composes_with_pivot_compliance():
    m = PivotCompliance().apply(build_model(paper_specimen()), {"k_pivot": 30.0})
    b = break_elements(m, pivots=[5])
    assert len(b.X0) == len(m.X0)                               # layers already apart: no new point
    tie = b.families[-1]
    cut = tie.pairs[:, 0] == 5
    assert tie.k[cut] == 0 and np.all(tie.k[~cut] == 30.0)


def test_link_break_removes_the_springs_that_need_it():
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    lat = m.lattice
    l = 9
    b = break_elements(m, links=[l])
    assert b.families[0].k[l] == 0 and np.count_nonzero(b.families[0].k == 0) == 1
    need = (lat.bend_links == l).any(1)
    assert np.all(b.families[1].k[need] == 0) and np.all(b.families[1].k[~need] == 2.0)
    assert 1 <= need.sum() <= 2


def test_a_free_fragment_is_anchored_and_does_not_change_R():
    m = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    lat = m.lattice
    seg = 4
    links = np.flatnonzero(lat.link_segment == seg)            # 4 links: cut the first and the last
    b = break_elements(m, links=[links[0], links[-1]])
    frags = free_fragments(b)
    assert len(frags) == 1 and len(frags[0]) == 3              # the three inner joints float
    q0 = _stretched(m)
    X = extend_positions(m.positions(q0, 0.6), m, b)
    ev = np.linalg.eigvalsh(b.evaluate(b.displacements(X), 0.6).K.toarray())
    assert np.sum(np.abs(ev) < 1e-9 * ev.max()) >= 2            # without anchors: translations free, singular
    ba, n_anchored = anchor_free_fragments(b, X)
    assert n_anchored == 3
    assert np.linalg.eigvalsh(ba.evaluate(ba.displacements(X), 0.6).K.toarray()).min() > 0
    r = newton(ba, ba.displacements(X), 0.6)
    assert r.status is Status.CONVERGED
    # the same sheet with the floating piece removed entirely gives the same reaction
    c = break_elements(m, links=links.tolist())
    cc, _ = anchor_free_fragments(c, X)
    rc = newton(cc, cc.displacements(X), 0.6)
    assert rc.status is Status.CONVERGED
    R1, R2 = ba.evaluate(r.u, 0.6, hessian=False).R, cc.evaluate(rc.u, 0.6, hessian=False).R
    assert R1 == pytest.approx(R2, rel=1e-9, abs=1e-12)
    ev = ba.evaluate(r.u, 0.6, hessian=False)
    assert 0 < ev.split["r"] < 1e-9 * ev.E                      # the anchors store next to nothing
