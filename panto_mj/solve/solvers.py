"""Path-following solvers for s(u, λ) = 0: Newton (Eq. 7) and Riks arc-length (Eqs. 8–15).

They work on any *problem* object with

* ``n`` — number of unknowns,
* ``linearize(u, lam) -> (s, K, ds_dlam)`` — residual, tangent ∂s/∂u (dense
  or scipy sparse) and ∂s/∂λ; ``ds_dlam`` may be None, then Eq. 12's finite
  difference is used,
* ``residual(u, lam) -> s``.

so they run the lattice under given displacements λū as well as
load-controlled problems with limit points.  Nothing here prints or
asserts: every outcome is a :class:`Status` in the returned :class:`Trace`,
and the last converged point is always kept.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spl

from ..errors import InputError

__all__ = ["Status", "Step", "Trace", "NewtonOptions", "NewtonResult", "newton", "newton_path", "riks_path",
           "factorize", "LinearSolver"]


class Status(enum.Enum):
    """How a solve ended."""

    CONVERGED = "converged"
    MAX_ITERATIONS = "max_iterations"  # the corrector did not converge in the allowed loops
    SINGULAR = "singular"              # the tangent could not be factorised
    NONFINITE = "nonfinite"            # the residual became NaN or inf
    STEP_TOO_SMALL = "step_too_small"  # step cutting reached the minimum step


@dataclass
class NewtonOptions:
    """Convergence settings.

    Parameters
    ----------
    ftol : float
        Converged when max |s| ≤ ftol (units of s: N for the lattice).
    xtol : float
        Also converged when a Newton correction is below xtol (mm): the
        residual is then at round-off (very stiff springs).
    max_iter : int
        Corrector loops allowed per point.
    desired_iter : int
        Loops per step the step control aims at (n_l of Eq. 15).
    min_step : float
        Smallest λ (or arc-length) increment before giving up.
    max_factor : float
        Largest step growth per step (Eq. 15 gives at most 2).
    """

    ftol: float = 1e-10
    xtol: float = 1e-12
    max_iter: int = 25
    desired_iter: int = 3
    min_step: float = 1e-8
    max_factor: float = 2.0


@dataclass
class Step:
    """One converged (or failed) point: λ, corrector loops, final max |s|, step factor m."""

    lam: float
    iterations: int
    residual: float
    m: float = 1.0


@dataclass
class Trace:
    """The points a path solver visited, in order, and how it ended."""

    lam: list = field(default_factory=list)
    u: list = field(default_factory=list)
    log: list = field(default_factory=list)
    status: Status = Status.CONVERGED
    message: str = ""

    def add(self, u, lam, iterations, residual, m=1.0):
        self.u.append(u.copy())
        self.lam.append(float(lam))
        self.log.append(Step(float(lam), int(iterations), float(residual), float(m)))


SPARSE_ABOVE = 200   # unknowns; a sparse K with more is factorised by SuperLU, else by dense LU


def factorize(K):
    """A solve function for K (dense LU for small or dense K, SuperLU otherwise).

    The cross-over :data:`SPARSE_ABOVE`: on the lattice tangents (about 12 nonzeros per row) dense
    getrf and SuperLU cost the same near 200 unknowns; at 342 (12×2) SuperLU is 3–5× faster
    (benchmarks/discovery_speed.py).
    """
    if sp.issparse(K) and K.shape[0] > SPARSE_ABOVE:
        lu = spl.splu(K.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                      options={"SymmetricMode": True})
        return lu.solve
    A = K.toarray() if sp.issparse(K) else np.asarray(K)
    lu = sla.lu_factor(A, check_finite=False)
    if not np.all(np.isfinite(lu[0])) or np.min(np.abs(np.diag(lu[0]))) == 0.0:
        raise np.linalg.LinAlgError("singular tangent")
    return lambda b: sla.lu_solve(lu, b, check_finite=False)


class LinearSolver:
    """K·x = b along a path, cheaply.

    Small systems are factorised every time.  Large sparse ones (≥
    ``lagged_above`` unknowns) are solved by conjugate gradients
    preconditioned with the *last* factorisation — the tangent changes
    little between Newton loops and path points — and refactorised only
    when CG needs more than ``max_cg`` iterations (or K is not positive
    definite).  ``n_factor`` and ``n_cg`` count the work done.
    """

    def __init__(self, lagged_above=4000, max_cg=30, rtol=1e-7):
        self.lagged_above, self.max_cg, self.rtol = lagged_above, max_cg, rtol
        self.prec = None
        self.n_factor = 0
        self.n_cg = 0

    def _factor(self, K):
        self.prec = factorize(K)
        self.n_factor += 1
        return self.prec

    def __call__(self, K):
        if not sp.issparse(K) or K.shape[0] < self.lagged_above:
            self.n_factor += 1
            return factorize(K)
        if self.prec is None:
            return self._factor(K)
        M = spl.LinearOperator(K.shape, matvec=self.prec, dtype=float)

        def solve(b):
            count = [0]
            x, info = spl.cg(K, b, M=M, rtol=self.rtol, atol=0.0, maxiter=self.max_cg,
                             callback=lambda _: count.__setitem__(0, count[0] + 1))
            self.n_cg += count[0]
            if info != 0 or not np.all(np.isfinite(x)):
                return self._factor(K)(b)
            return x
        return solve


def _dsdl(problem, u, lam, dsdl, s, h=1e-7):
    if dsdl is not None:
        return dsdl
    return (problem.residual(u, lam + h) - s) / h  # Eq. 12


def _norm(s):
    return float(np.max(np.abs(s))) if len(s) else 0.0


@dataclass
class NewtonResult:
    """Outcome of :func:`newton` at one λ."""

    u: np.ndarray
    status: Status
    iterations: int
    residual: float
    solve: object = None      # factorisation of the last tangent used
    K: object = None          # tangent at the returned u
    dsdl: np.ndarray | None = None


def newton(problem, u, lam, opts=NewtonOptions(), linsolve=None) -> NewtonResult:
    """Newton's scheme at fixed λ (Eq. 7): u ← u − K⁻¹ s(u, λū) until max |s| ≤ ftol."""
    u = np.array(u, float)
    linsolve = linsolve or factorize
    solve = None
    for it in range(opts.max_iter + 1):
        s, K, d = problem.linearize(u, lam)
        r = _norm(s)
        if not np.isfinite(r):
            return NewtonResult(u, Status.NONFINITE, it, r, solve)
        if r <= opts.ftol:
            return NewtonResult(u, Status.CONVERGED, it, r, solve, K, _dsdl(problem, u, lam, d, s))
        if it == opts.max_iter:
            break
        try:
            solve = linsolve(K)
        except (RuntimeError, np.linalg.LinAlgError):
            return NewtonResult(u, Status.SINGULAR, it, r, solve)
        du = solve(s)
        u = u - du
        if np.max(np.abs(du)) <= opts.xtol * (1.0 + np.max(np.abs(u))):
            s, K, d = problem.linearize(u, lam)
            return NewtonResult(u, Status.CONVERGED, it + 1, _norm(s), solve, K, _dsdl(problem, u, lam, d, s))
    return NewtonResult(u, Status.MAX_ITERATIONS, opts.max_iter, r, solve)


def newton_path(problem, lams, u0=None, opts=NewtonOptions(), tangent_predictor=True, linsolve=None):
    """Displacement- or load-controlled path: Newton at each λ of ``lams`` (Eq. 7).

    Each point starts from the tangent prediction u − K⁻¹(∂s/∂λ)Δλ (K from the
    last corrector loop, so the predictor costs no extra factorisation).  A
    point that fails is retried with the increment halved (down to
    ``min_step``); on final failure the trace keeps every converged point and
    says why.
    """
    u = np.zeros(problem.n) if u0 is None else np.array(u0, float)
    linsolve = linsolve or LinearSolver()
    tr = Trace()
    res = newton(problem, u, float(lams[0]), opts, linsolve)
    if res.status is not Status.CONVERGED:
        tr.status = res.status
        tr.message = f"no equilibrium at the first point λ = {lams[0]:g} ({res.status.value}, |s| = {res.residual:.3g})"
        return tr
    tr.add(res.u, lams[0], res.iterations, res.residual)
    lam = float(lams[0])
    for target in lams[1:]:
        if abs(target - lam) <= 1e-14:          # a repeated value: the same point again (one per λ)
            tr.add(res.u, target, 0, res.residual)
            continue
        while abs(target - lam) > 1e-14:
            dl = target - lam
            while True:
                up = res.u
                if tangent_predictor:
                    try:
                        solve = res.solve or linsolve(res.K)
                        up = res.u - solve(res.dsdl) * dl
                    except (RuntimeError, np.linalg.LinAlgError):
                        up = res.u
                new = newton(problem, up, lam + dl, opts, linsolve)
                if new.status is Status.CONVERGED:
                    res, lam = new, lam + dl
                    tr.add(res.u, lam, res.iterations, res.residual)
                    break
                dl *= 0.5
                if abs(dl) < opts.min_step:
                    tr.status = new.status
                    tr.message = (f"Newton failed beyond λ = {lam:.6g} ({new.status.value}, |s| = "
                                  f"{new.residual:.3g} after {new.iterations} loops) even with "
                                  f"Δλ = {2 * dl:.3g}; last good point kept. A limit point in λ needs riks_path.")
                    return tr
    return tr


def _step_factor(n_needed, opts):
    """Eq. 15: m = 1 − (r_l − n_l)/(r_l + n_l), r_l loops the step took, n_l desired."""
    r, n = max(n_needed, 1), opts.desired_iter
    return min(1.0 - (r - n) / (r + n), opts.max_factor)


def riks_path(problem, dlam0, lam_end=None, max_steps=1000, u0=None, lam0=0.0,
              opts=NewtonOptions(), stop=None, linsolve=None, constraint="tangent"):
    """Riks-type arc-length continuation with the orthogonal corrector (Eqs. 8–15).

    The extrapolation (Δλ, Δu) is Eq. 14 with the step factor m of Eq. 15
    (the first step takes Δλ = ``dlam0`` and Δu from the tangent).  The
    corrections obey Δuᵀ C u̇ + γ Δλ λ̇ = 0 (Eq. 10) with C = K, γ = 0, hence
    λ̇ = −Δuᵀ s / Δuᵀ Δs (Eq. 13) and u̇ = −K⁻¹ s(u, λ + λ̇) (Eq. 9).

    Parameters
    ----------
    dlam0 : float
        First load-factor increment (sets the arc-length).
    lam_end : float, optional
        Stop once λ reaches this value; the last step is shortened to land on it.
    max_steps : int
        Stop after this many steps.
    stop : callable, optional
        ``stop(u, lam) -> bool``: stop the continuation after a point (e.g. a
        displacement limit in load control).
    constraint : {'tangent', 'normal'}
        C of Eq. 10.  'tangent': C = K, the paper's choice (above).  'normal':
        C = I, γ = 0 — the corrections stay on the plane through the
        extrapolated point normal to Δu (Riks' normal plane), solved bordered
        from one factorisation of K: a = K⁻¹s, b = K⁻¹∂s/∂λ,
        λ̇ = −Δuᵀa / Δuᵀb, u̇ = −a − b·λ̇.  With C = K the constraint
        Δuᵀ K u̇ = 0 degenerates at a limit point of λ (Δu tends to K's null
        vector, Δuᵀ K → 0) and the corrector wanders off; the normal plane
        stays regular there, so this is the choice under a given force.  A
        step whose corrector lands farther from the extrapolation than the
        step itself is long (another branch) is cut like a failed one.
    """
    if constraint not in ("tangent", "normal"):
        raise InputError(f"constraint = {constraint!r}: use 'tangent' (C = K, Eq. 10) or 'normal' (C = I)")
    u = np.zeros(problem.n) if u0 is None else np.array(u0, float)
    linsolve = linsolve or LinearSolver()
    tr = Trace()
    res = newton(problem, u, lam0, opts, linsolve)
    if res.status is not Status.CONVERGED:
        tr.status, tr.message = res.status, f"no equilibrium at λ = {lam0:g} ({res.status.value})"
        return tr
    u = res.u
    tr.add(u, lam0, res.iterations, res.residual)
    lam, prev = lam0, None
    m = 1.0
    scale = 1.0
    for _ in range(max_steps):
        if prev is None:
            s, K, d = problem.linearize(u, lam)
            try:
                du_p = -linsolve(K)(_dsdl(problem, u, lam, d, s)) * dlam0 * scale
            except (RuntimeError, np.linalg.LinAlgError):
                tr.status, tr.message = Status.SINGULAR, f"singular tangent at the start λ = {lam:g}"
                return tr
            dl_p = dlam0 * scale
        else:
            dl_p, du_p = m * scale * (lam - prev[1]), m * scale * (u - prev[0])   # Eq. 14
        if lam_end is not None and (lam - lam_end) * (lam + dl_p - lam_end) < 0:
            f = (lam_end - lam) / dl_p
            dl_p, du_p = dl_p * f, du_p * f
        res = (_riks_correct(problem, u, lam, du_p, dl_p, opts, linsolve) if constraint == "tangent"
               else _riks_correct_normal(problem, u, lam, du_p, dl_p, opts, linsolve))
        if res is None:
            scale *= 0.5
            if abs(dl_p) * 0.5 < opts.min_step and np.max(np.abs(du_p)) * 0.5 < opts.min_step:
                tr.status = Status.STEP_TOO_SMALL
                tr.message = (f"arc-length corrector did not converge near λ = {lam:.6g} even with the "
                              "step cut to the minimum; last good point kept")
                return tr
            continue
        un, ln, it, r = res
        if not np.isfinite(r):
            tr.status, tr.message = Status.NONFINITE, f"non-finite residual after λ = {lam:.6g}"
            return tr
        prev = (u, lam)
        u, lam = un, ln
        m = _step_factor(it, opts)                                               # Eq. 15
        scale = 1.0
        tr.add(u, lam, it, r, m)
        if lam_end is not None and ((lam - lam_end) * (lam0 - lam_end) <= 0
                                    or abs(lam - lam_end) <= 1e-9 * max(1.0, abs(lam_end))):
            return tr  # reached (to the corrector's drift) or passed λ_end
        if stop is not None and stop(u, lam):
            return tr
    if lam_end is not None:
        tr.status = Status.MAX_ITERATIONS
        tr.message = f"λ = {lam_end:g} not reached in {max_steps} arc-length steps (at λ = {lam:.6g})"
    return tr


def _riks_correct(problem, u1, lam1, du_p, dl_p, opts, linsolve=factorize):
    """Corrector loops of Eqs. 9 and 13 from the extrapolation (Δu, Δλ)."""
    u, lam = u1 + du_p, lam1 + dl_p
    for it in range(opts.max_iter + 1):
        s, K, d = problem.linearize(u, lam)
        r = _norm(s)
        if not np.isfinite(r):
            return None
        if r <= opts.ftol:
            return u, lam, it, r
        if it == opts.max_iter:
            return None
        ds = _dsdl(problem, u, lam, d, s)
        den = du_p @ ds
        lam_dot = -(du_p @ s) / den if den != 0 else 0.0                          # Eq. 13
        try:
            solve = linsolve(K)
        except (RuntimeError, np.linalg.LinAlgError):
            return None
        u = u - solve(problem.residual(u, lam + lam_dot))                         # Eq. 9
        lam = lam + lam_dot
    return None


def _riks_correct_normal(problem, u1, lam1, du_p, dl_p, opts, linsolve=factorize):
    """Corrector on the normal plane Δuᵀ(u − u1 − Δu) = 0 (Eq. 10 with C = I, γ = 0), bordered solve.

    Returns None (the caller cuts the step) when the loops do not converge, the
    tangent is singular, or the point found lies farther from the
    extrapolation than |Δu| (a jump to another branch, not a correction).
    """
    u, lam = u1 + du_p, lam1 + dl_p
    u_p = u.copy()
    reach = float(np.linalg.norm(du_p))
    for it in range(opts.max_iter + 1):
        s, K, d = problem.linearize(u, lam)
        r = _norm(s)
        if not np.isfinite(r):
            return None
        if r <= opts.ftol:
            if np.linalg.norm(u - u_p) > reach:
                return None
            return u, lam, it, r
        if it == opts.max_iter:
            return None
        ds = _dsdl(problem, u, lam, d, s)
        try:
            solve = linsolve(K)
        except (RuntimeError, np.linalg.LinAlgError):
            return None
        a, b = solve(s), solve(ds)
        den = du_p @ b
        if den == 0 or not np.isfinite(den):
            return None
        lam_dot = -(du_p @ a) / den                                              # Eqs. 9–10, C = I
        u = u - a - b * lam_dot
        lam = lam + lam_dot
    return None
