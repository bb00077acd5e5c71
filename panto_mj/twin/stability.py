"""Stability of the twin's settled states and the diagnosis of points that do not settle (adaptive driver).

The lowest eigenvalue of the tangent stiffness (N/mm) of the twin's model (its metadata) at the
twin's state: a negative one means the displacement-controlled path is unstable there (a snap or
a bifurcation), see :func:`panto_mj.twin.quasistatic.simulate`.
"""
from __future__ import annotations

import numpy as np

from .read import twin_test

def _not_settled_message(sim, k, lam, steps, outcome, res, options) -> str:
    """Why point k did not settle and what would help; says whether the sheet is past a stability limit
    (the lowest eigenvalue of the tangent of the twin's model at the twin's state, from its metadata)."""
    head = (f"point {k + 1} (λ = {lam:g}, u = {lam * sim.u_max:.4g} mm) did not settle: {outcome} after "
            f"{steps} steps, residual {res:.3g} N > tol {options.tol_N:g} N (τ up to {sim.tau:g} s)")
    lam_min = _lowest_eigenvalue(sim, lam)
    if lam_min is not None and lam_min < 0:
        return (head + f"; the tangent stiffness of the sheet has a negative eigenvalue ({lam_min:.3g} N/mm) "
                f"there: the displacement-controlled path is unstable (a snap or a bifurcation), no "
                f"quasi-static state to settle into. Every settled point before it is kept; follow the path "
                f"with the arc-length solver (`panto-mj reference --method riks`), add or enlarge an imperfection "
                f"(e.g. `generate --misalignment`) or stop the travel before it")
    tail = "" if lam_min is None else f" (the sheet is stable there: lowest tangent eigenvalue {lam_min:.3g} N/mm)"
    return (head + tail + "; use more points (smaller increments), a looser --tol, or a larger --max-steps")


def _check_stability(sim, options) -> bool:
    """Whether to check a settled point's stability: ``options.stability`` 'always', 'never', or 'auto' —
    in a compression test or whenever the machine pushes (R < 0, tension positive), where sheets buckle."""
    if options.stability == "auto":
        if getattr(sim, "_compression", None) is None:
            sim._compression = twin_test(sim.tw).kind == "compression"
        return sim.R < 0 or sim._compression
    return options.stability == "always"


def _tangent(sim, lam):
    """Tangent stiffness (N/mm, sparse) of the twin's model (its metadata) at the twin's current state, or None."""
    from ..model.assembly import Stiffness, build_model
    model = getattr(sim, "_diag_model", None)
    try:
        if model is None:
            meta = sim.tw.meta
            st = meta.get("stiffness") or {}
            model = sim._diag_model = build_model(
                sim.tw.lattice, Stiffness(st["a_N_per_mm"], st["b_Nmm"], st["s_Nmm"]), u_max=sim.u_max,
                bending=meta.get("bending") or "cosine", test=twin_test(sim.tw))
        return model.evaluate(model.displacements(sim.tw.positions(sim.d)), float(lam)).K
    except (KeyError, TypeError, ValueError, ArithmeticError, IndexError):
        return None


def _lowest_eigenvalue(sim, lam, negative_only=False):
    """Lowest eigenvalue (N/mm) of the tangent of the twin's model at the twin's current state, or None.

    ``negative_only``: on large tangents first count the negative pivots of a symmetric
    (diagonal-pivot) SuperLU factorisation (Sylvester's inertia) and, when there are none, estimate
    λ_min by eight inverse iterations on it (a Rayleigh quotient: an upper bound)."""
    import scipy.sparse.linalg as spla
    nc = getattr(sim, "_newton", None)
    lu = None
    if (negative_only and nc and nc.get("lu_lam") == float(lam) and nc.get("K") is not None
            and nc.get("lu_res", np.inf) <= sim.opt.tol_N):
        # the model correction factorised the tangent of the twin's model at this point, at a state settled
        # to the driver's tolerance (predict.py; near a bifurcation a state further off can lie a long way
        # along the soft mode): the inertia of the twin's state, no second factorisation
        K, lu = nc["K"], (nc["lu"] if hasattr(nc.get("lu"), "U") else None)
    else:
        K = _tangent(sim, lam)
    if K is None:
        return None
    try:
        if K.shape[0] <= (100 if negative_only else 400):
            # dense eigvalsh: ~1 ms at 86 unknowns (6×1), ~13 ms at 342 (12×2), where the sparse inertia
            # count and inverse iteration below take ~2 ms
            A = K.toarray()
            return float(np.linalg.eigvalsh(A)[0])
        if negative_only:
            if lu is None:
                lu = spla.splu(K.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                               options={"SymmetricMode": True})
            if not np.any(lu.U.diagonal() < 0):
                # positive definite: λ_min by a few inverse iterations on that factorisation
                v = np.random.default_rng(0).normal(size=K.shape[0])
                for _ in range(8):
                    v = lu.solve(v)
                    v /= np.linalg.norm(v)
                return float(v @ (K @ v))
        # the eigenvalues nearest zero (shift-invert): one that crossed zero at a bifurcation is among them
        return float(np.min(spla.eigsh(K.tocsc(), k=min(4, K.shape[0] - 2), sigma=0.0, which="LM",
                                       return_eigenvectors=False)))
    except (RuntimeError, ValueError, ArithmeticError, np.linalg.LinAlgError, spla.ArpackError):
        return None
