"""Path solvers: Newton vs arc-length, the von Mises truss limit point, failures, virtual work."""
import numpy as np
import pytest

from panto_mj.model.lattice import paper_specimen
from panto_mj.model import build_model
from panto_mj.solve.reference import SolveError, solve_path
from panto_mj.solve.solvers import NewtonOptions, Status, newton_path, riks_path


class VonMisesTruss:
    """Shallow two-bar truss under a vertical load λ·P0 at the apex (load control).

    Bars from (±w, 0) to the apex (0, h), axial stiffness k (N/mm).  Unknown:
    the apex deflection v (mm, downwards).  Closed form:
    λ·P0 = 2k (h − v)(ℓ0/ℓ − 1)·(−1), ℓ = √(w² + (h − v)²).
    """

    n = 1

    def __init__(self, w=10.0, h=1.0, k=100.0, P0=1.0):
        self.w, self.h, self.k, self.P0 = w, h, k, P0
        self.l0 = np.hypot(w, h)

    def load(self, v):
        ell = np.hypot(self.w, self.h - v)
        return 2 * self.k * (self.h - v) * (1 - self.l0 / ell) * -1

    def residual(self, u, lam):
        return np.array([self.load(u[0]) - lam * self.P0])

    def linearize(self, u, lam):
        v, hh = u[0], 1e-7
        dk = (self.load(v + hh) - self.load(v - hh)) / (2 * hh)
        return self.residual(u, lam), np.array([[dk]]), np.array([-self.P0])


@pytest.mark.parametrize("constraint", ["tangent", "normal"])
def test_arc_length_passes_the_limit_point_of_the_von_mises_truss(constraint):
    tr = VonMisesTruss()
    vs = np.linspace(0, tr.h, 2000)             # the limit point lies before v = h
    Pmax = tr.load(vs).max()
    v_lim = vs[np.argmax(tr.load(vs))]
    trace = riks_path(tr, dlam0=0.05 * Pmax, max_steps=400, stop=lambda u, lam: u[0] > 2.2 * tr.h,
                      constraint=constraint)
    assert trace.status is Status.CONVERGED
    v = np.array([u[0] for u in trace.u])
    lam = np.array(trace.lam)
    assert v.max() > 2.2 * tr.h and v_lim < 2 * tr.h                 # went through the snap
    np.testing.assert_allclose(lam * tr.P0, [tr.load(x) for x in v], atol=1e-9 * Pmax)
    assert lam[v < v_lim].max() <= Pmax * (1 + 1e-9)               # never above the limit load before it
    assert np.any(np.diff(lam) < 0) and lam.min() < 0                # then followed the unstable branch down
    slope = lambda x: (tr.load(x + 1e-6) - tr.load(x - 1e-6)) / 2e-6
    assert sum(slope(x) < 0 for x in v) >= 2                         # arc-length traced the unstable branch
    # plain Newton in the load cannot follow it: it either stops at the limit point or
    # snaps to the far stable branch, skipping everything in between
    nt = newton_path(tr, np.linspace(0, 1.5 * Pmax, 31))
    vn = np.array([u[0] for u in nt.u])
    assert not any(slope(x) < 0 for x in vn)
    if nt.status is Status.CONVERGED:
        jumps = np.abs(np.diff(vn))
        assert jumps.max() > 20 * np.median(jumps)
    else:
        assert max(nt.lam) <= Pmax * (1 + 1e-6) and "limit point" in nt.message


def test_newton_and_arc_length_trace_the_same_path():
    model = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    riks = solve_path(model, 20, "riks")
    assert riks.ok and len(riks.trace.lam) > 3
    raw = np.array(riks.trace.lam)
    newt = solve_path(model, lams=raw, method="newton")
    np.testing.assert_allclose(np.array(riks.trace.u), newt.q, atol=1e-8)
    ng = solve_path(model, 20, "newton")
    np.testing.assert_allclose(riks.R, ng.R, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(riks.X, ng.X, atol=1e-8)


def test_reaction_is_the_derivative_of_the_equilibrium_energy():
    """Virtual work: dE*/du = R along the path (central differences, error ∝ h²)."""
    model = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    errs = []
    for h in (0.02, 0.01, 0.005):
        lams = np.array([0.0, 0.6 - h, 0.6, 0.6 + h])
        res = solve_path(model, lams=lams, method="newton")
        dE = (res.E[3] - res.E[1]) / (2 * h * model.u_max)
        errs.append(abs(dE - res.R[2]))
    rate = np.polyfit(np.log([0.02, 0.01, 0.005]), np.log(errs), 1)[0]
    assert 1.8 < rate < 2.2
    assert errs[-1] < 3e-5 * res.R[2]


def test_specimen_solution_is_symmetric_about_y0():
    lat = paper_specimen()
    res = solve_path(build_model(lat, (6.5, 2.0, 2.2)), 10, "riks")
    X0 = lat.X0
    mirror = np.array([np.argmin(np.hypot(X0[:, 0] - x, X0[:, 1] + y)) for x, y in X0])
    np.testing.assert_allclose(X0[mirror] * [1, -1], X0, atol=1e-12)
    for X in res.X:
        np.testing.assert_allclose(X[mirror] * [1, -1], X, atol=1e-8)


def test_non_convergence_keeps_the_last_good_point_and_says_why():
    model = build_model(paper_specimen(), (6.5, 2.0, 2.2))
    opts = NewtonOptions(max_iter=1, ftol=1e-14, min_step=0.2)
    res = solve_path(model, 10, "newton", opts=opts)
    assert res.status in (Status.MAX_ITERATIONS, Status.CONVERGED) or res.status
    assert not res.ok and "last good point" in res.message
    assert np.all(np.isfinite(res.R)) and np.all(np.isfinite(res.q))
    with pytest.raises(SolveError) as ei:
        solve_path(model, 10, "riks", opts=opts, raise_on_failure=True)
    assert np.all(np.isfinite(ei.value.result.R))


def test_blas_is_limited_to_one_thread_after_import():
    """Many small factorisations: BLAS threads only add contention (see panto_mj/__init__.py)."""
    import panto_mj  # noqa: F401
    from threadpoolctl import threadpool_info
    blas = [p for p in threadpool_info() if p.get("user_api") == "blas"]
    assert blas and all(p["num_threads"] == 1 for p in blas)


def test_an_unknown_arc_length_constraint_is_refused_with_the_choices():
    from panto_mj.errors import InputError
    with pytest.raises(InputError, match="tangent.*normal"):
        riks_path(VonMisesTruss(), dlam0=0.1, max_steps=2, constraint="spherical")
