"""Mass and damping as a modifier of a Model (issue 20): the sheet made dynamic.

:class:`Dynamics` is to a :class:`~panto_mj.model.params.ModelSpec` what an
effect is: it carries parameters (``alpha`` in 1/s, ``beta`` in s, as
:class:`~panto_mj.model.params.ParamSpec` so that fits can free them) and its
``apply(model, theta)`` returns a new Model — the same families, points and
dofs, with ``model.inertia`` (μ, m_p: :class:`~panto_mj.model.inertia.Inertia`)
and ``model.damping`` (:class:`~panto_mj.model.inertia.Damping`) set.  It is
applied after the effects, so it composes with every effect and with rupture:
the mass follows the links of the model's axial family
(:mod:`panto_mj.model.mass`), the Kelvin–Voigt dashpots follow its springs
(:mod:`panto_mj.model.damping`), the effects' own dissipative families keep
acting through their ``begin_step``/``end_step`` (:mod:`panto_mj.solve.dynamics`).
"""
from __future__ import annotations

from ..errors import InputError
from .inertia import Damping, Inertia
from .params import ParamSpec

__all__ = ["Dynamics", "with_dynamics", "DAMPING_PARAMS"]

DAMPING_PARAMS = (
    ParamSpec("alpha", "1/s", 1e-3, 1e5, doc="mass-proportional damping α: force α·M·ẋ (ground frame)",
              start=10.0, grid=(1.0, 30.0, 300.0)),
    ParamSpec("beta", "s", 1e-10, 1e-2, doc="Kelvin–Voigt damping β: dashpot β·k_i on every spring's rate",
              start=1e-5, grid=(1e-6, 1e-5, 1e-4)),
)


class Dynamics:
    """The sheet's mass (known: from the recording's ``specimen.mass``) and its damping (fitted).

    Parameters
    ----------
    inertia : Inertia
        Line density μ (g/mm) and pivot mass m_p (g).
    """

    name = "dynamics"
    params = DAMPING_PARAMS

    def __init__(self, inertia: Inertia):
        if not isinstance(inertia, Inertia):
            raise InputError(f"inertia = {inertia!r}: expected a panto_mj.model.inertia.Inertia "
                             "(line density in g/mm, pivot mass in g)")
        self.inertia = inertia

    def apply(self, model, theta):
        """``model`` with this mass and the damping ``theta['alpha']`` (1/s), ``theta['beta']`` (s)."""
        return with_dynamics(model, self.inertia, Damping(float(theta["alpha"]), float(theta["beta"])))

    def __repr__(self):
        i = self.inertia
        return f"<dynamics μ = {i.line_density_g_per_mm:g} g/mm, m_p = {i.pivot_mass_g:g} g>"


def with_dynamics(model, inertia: Inertia, damping: Damping | None = None):
    """A copy of ``model`` with mass ``inertia`` and damping ``damping`` (default: none)."""
    if not isinstance(inertia, Inertia):
        raise InputError(f"inertia = {inertia!r}: expected a panto_mj.model.inertia.Inertia")
    damping = damping if damping is not None else Damping()
    if not isinstance(damping, Damping):
        raise InputError(f"damping = {damping!r}: expected a panto_mj.model.inertia.Damping (alpha 1/s, beta s)")
    return model.replace(inertia=inertia, damping=damping)
