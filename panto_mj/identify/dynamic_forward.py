"""The dynamic forward model: what the sheet with its mass predicts for a recording with ``specimen.mass``.

A recording with ``specimen.mass`` (:mod:`panto_mj.io.recording`) is a dynamic
test: its recorded travel u(t_s) is the grip motion (the not-a-knot cubic spline
of the table, :class:`~panto_mj.model.motion.Motion`), and the reaction is
predicted by the reference integrator (:func:`panto_mj.solve.dynamics.solve_dynamic`)
on the model of a :class:`~panto_mj.model.params.ModelSpec` whose ``dynamics``
carries the recording's mass and the damping parameters ``alpha`` (1/s) and
``beta`` (s).  Effects act dynamically (their history families are stepped
with the time steps).  Its Jacobian is taken by finite differences of solves
(for a, b, s, α, β of a model without history effects: forward sensitivities of the
Newmark steps, :mod:`panto_mj.solve.dynamic_sensitivity`; otherwise ``jacobian`` raises
SensitivityError and the fit takes finite differences of solves).
"""
from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..model.motion import Motion
from ..model.params import ModelSpec
from ..solve.dynamics import solve_dynamic
from ..solve.prediction import Prediction

__all__ = ["DynamicForward", "is_dynamic", "resolve_substeps"]

DEFAULT_SUBSTEPS = 4     # time steps per sample interval unless resolved for the recording


def is_dynamic(recording) -> bool:
    """True for a recording analysed with inertia (it has ``specimen.mass``)."""
    return getattr(recording, "mass", None) is not None


class DynamicForward:
    """Predicts a dynamic recording from parameter values (a, b, s, effect parameters, alpha, beta).

    Parameters
    ----------
    recording : Recording
        With ``t_s`` (s) and ``mass`` (``specimen.mass``).
    spec : ModelSpec
        Its ``dynamics`` gives the mass; defaults to the base model with the recording's mass.
    substeps : int, optional
        Time steps per sample interval (the recording's sampling sets the output times); default the
        recording's ``substeps`` if an analysis resolved it (:func:`resolve_substeps`), else 4: the
        trapezoidal rule's frequency error (ωh)²/12 stays below 0.1 % up to modes sampled ten times
        per period (a lightly damped sheet whose higher modes ring through a test needs more).
    dt : float, optional
        Largest time step, s (overrides ``substeps`` where the samples are further apart).
    """

    analytic_jacobian = True
    dynamic = True

    def __init__(self, recording, spec: ModelSpec | None = None, substeps: int | None = None,
                 dt: float | None = None):
        from ..model.dynamic import Dynamics
        name = str(recording.path) if getattr(recording, "path", None) else "recording"
        if recording.t_s is None:
            raise InputError(f"{name}: a dynamic recording needs t_s (the time of every sample, s); "
                             "without it, remove specimen.mass and fit it quasi-statically")
        if not is_dynamic(recording) and (spec is None or spec.dynamics is None):
            raise InputError(f"{name}: no specimen.mass; a dynamic analysis needs the line density and the pivot mass")
        u = np.asarray(recording.u_mm, float)
        umax = float(np.max(np.abs(u)))
        if not umax > 0:
            raise InputError(f"{name}: u_mm never leaves 0; nothing to fit")
        self.rec = recording
        self.spec = spec or ModelSpec(recording.lattice, u_max=umax, test=recording.test,
                                      dynamics=Dynamics(recording.mass))
        if self.spec.dynamics is None:
            raise InputError(f"{name}: the model spec has no dynamics (mass and damping) for a dynamic recording")
        self.motion = Motion(recording.t_s, u)
        self.substeps, self.dt = int(substeps or getattr(recording, "substeps", None) or DEFAULT_SUBSTEPS), dt

    def predict(self, theta: dict, warm=None) -> Prediction:
        """R (N) and main-node positions (mm) at the recording's samples for ``theta``."""
        from .forward import ForwardError
        model = self.spec.build(theta)
        r = solve_dynamic(model, self.motion, dt=self.dt, substeps=self.substeps)
        if not r.ok:
            raise ForwardError(f"dynamic run failed: {r.message}")
        extra = {"W_grip_Nmm": r.work, "T_kinetic_Nmm": r.kinetic, "V_stored_Nmm": r.stored,
                 "D_Nmm": r.dissipated, **r.split}
        return Prediction(r.R_N, r.xy, r, extra, theta={**self.spec.fixed, **theta})

    def jacobian(self, theta, names, base=None, rel_step=None):
        """dR/dθ, dxy/dθ at the samples (:func:`panto_mj.solve.dynamic_sensitivity.dynamic_jacobian`)."""
        from ..solve.dynamic_sensitivity import dynamic_jacobian
        th = {**self.spec.fixed, **theta}
        if base is None or not hasattr(base.states, "steps"):
            base = self.predict(theta)
        return dynamic_jacobian(self.spec.build(th), th, names, base.states)


def resolve_substeps(recording, spec, theta, sigma_R, tol=0.2, most=32):
    """Time steps per sample interval at which the integrator's error is below the noise, at ``theta``.

    Step doubling from the recording's current setting (default 4): Newmark's average acceleration is
    second order, so the error of the run with n steps per interval is ≈ (4/3)(R_n − R_2n)
    (Richardson).  Returns ``(n, e)`` for the smallest n (4, 8, … ≤ ``most``) whose estimated error
    adds at most ``tol`` to χ² per sample, e = mean(((4/3)(R_n − R_2n)/σ)²); a forward model with a
    larger error would hand a discovery a misfit that is the time step's (a 4×1 sheet with β = 5e-6 s:
    χ² per sample 54 at 4 steps, 2.2 at 8, 0.14 at 16).

    Parameters
    ----------
    recording : Recording -- dynamic (``t_s``, ``specimen.mass``).
    spec : ModelSpec -- the model (with its ``dynamics``).
    theta : dict -- parameter values (a N/mm, b N·mm, s N·mm, alpha 1/s, beta s, effect parameters).
    sigma_R : float -- force noise, N.
    tol : float -- largest χ² per sample the time step may add.
    most : int -- largest n returned (with its error estimated from the order when still above ``tol``).
    """
    n = int(getattr(recording, "substeps", None) or DEFAULT_SUBSTEPS)
    R_n = DynamicForward(recording, spec, substeps=n).predict(theta).R
    while True:
        R_2n = DynamicForward(recording, spec, substeps=2 * n).predict(theta).R
        d = (4.0 / 3.0) * (R_n - R_2n) / sigma_R
        e = float(np.mean(d[np.isfinite(d)] ** 2))
        if e <= tol:
            return n, e
        if 2 * n >= most:
            return 2 * n, e / 16.0          # the finer run's error, from the order
        n, R_n = 2 * n, R_2n
