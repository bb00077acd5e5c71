"""The Fisher information a fit holds, in the fit's coordinates: what ``panto-mj plan`` adds candidates to."""
from __future__ import annotations

__all__ = ["information_of"]


def information_of(result) -> dict | None:
    """Fisher information JᵀJ of a FitResult's free parameters in the fit's coordinates (log θ where the
    ParamSpec says log), divided by χ²/dof when a σ was estimated (what its covariance inverts): fit.json
    ``information``."""
    if result.jacobian is None:
        return None
    info = result.jacobian.T @ result.jacobian
    if result.sigma_estimated:
        info = info / (result.chi2 / result.dof)
    free = {p.name: p for p in result.spec.free_params}
    return {"names": list(result.names), "log": [bool(free[n].log) for n in result.names], "matrix": info.tolist()}
