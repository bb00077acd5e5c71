"""Following a sheet between grip travels (solve.rupture.follow) and warm-started prescribed-break paths."""
import numpy as np

from panto_mj.identify.rupture.prescribed import PrescribedBreaks
from panto_mj.identify.rupture.forward import OPTS
from panto_mj.io.recording import make_recording
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.model.rupture import anchor_free_fragments, break_elements, extend_positions
from panto_mj.solve.relax import descend, equilibrium
from panto_mj.solve.rupture.follow import advance, predicted

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def _broken_specimen():
    """The paper specimen pulled to 8 mm with pivot 7 broken (a sheet with a split node), settled."""
    lat = paper_specimen()
    M = ModelSpec(lat, u_max=12.0).build(BASE)
    lam = 8.0 / 12.0
    q = equilibrium(M, np.zeros(M.n), lam, OPTS).u
    Mb = break_elements(M, pivots=[int(lat.pivots[4])])
    X = extend_positions(M.positions(q, lam), M, Mb)
    Mb, _ = anchor_free_fragments(Mb, X)
    return Mb, descend(Mb, Mb.displacements(X), lam, OPTS)


def test_advance_reaches_the_same_equilibria_as_newton_from_the_last_state_with_fewer_iterations():
    M, r = _broken_specimen()
    lams = 8.0 / 12.0 + np.linspace(0.0, 0.1, 11)[1:]
    q_old, q_new, last = r.u, r.u, r
    its_old = its_new = 0
    lam_prev = 8.0 / 12.0
    for lam in lams:
        a = equilibrium(M, q_old, lam, OPTS)
        b = advance(M, q_new, lam_prev, lam, OPTS, last=last)
        assert a.status.value == b.status.value == "converged"
        assert np.max(np.abs(a.u - b.u)) < 1e-6                   # mm (rad): the same state to solver tolerance
        assert np.max(np.abs(M.evaluate(b.u, lam, hessian=False).s)) <= OPTS.ftol * 1.0001
        its_old, its_new = its_old + a.iterations, its_new + b.iterations
        q_old, q_new, last, lam_prev = a.u, b.u, b, lam
    assert its_new < 0.8 * its_old                                # the predictor saves corrector iterations


def test_predicted_needs_a_factorisation():
    M, r = _broken_specimen()                      # from energy descent: no factorisation kept
    assert predicted(r, 0.6, 0.7) is None
    a = equilibrium(M, r.u, 0.7, OPTS)
    if a.solve is not None:
        up = predicted(a, 0.7, 0.71)
        assert up is not None and np.all(np.isfinite(up))


def test_prescribed_breaks_warm_start_predicts_what_a_cold_solve_does():
    lat = paper_specimen()
    u = np.linspace(0.0, 12.0, 61)
    rec = make_recording(lat, u, np.zeros_like(u))
    events = [(8.1, [int(lat.pivots[4])], []), (10.05, [int(lat.pivots[5])], [])]
    f = PrescribedBreaks(rec, ModelSpec(lat, u_max=12.0), events=events, max_points=40)
    base = f.predict(BASE)
    for h in (1e-4, 0.05):                         # a finite-difference column and a trust-region step
        th = {**BASE, "a": 6.5 * (1 + h), "s": 2.2 * (1 - h)}
        cold, warm = f.predict(th), f.predict(th, warm=base)
        assert np.max(np.abs(cold.R - warm.R)) < 1e-6                # N (the fits' noise is 2e-3 N)
        assert np.max(np.abs(cold.xy - warm.xy)) < 1e-5              # mm
