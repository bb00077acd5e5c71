"""MJCF form of the effects library (:mod:`panto_mj.model.effects`).

Effects (:mod:`panto_mj.model.effects`).  :class:`~panto_mj.model.laws.Exponential`
k(e^{cx} − 1 − cx)/c² → (k, k·c/2, k·c²/6), its Taylor series to x⁴ (energy
error k·c³x⁵/120 + O(x⁶) per element).  Grip compliance (a
:class:`~panto_mj.model.terms.Tie` from the machine's point to the right grip):
the actuated slide ``grip_x`` moves a body ``grip_machine`` and the grip
body rides on it through a second x-slide named after the tie (``g<f>_0``,
stiffness k_g).  Pivot viscosity (:class:`~panto_mj.model.dissipative.ViscousAngle`)
and pivot friction (:class:`~panto_mj.model.dissipative.PrandtlAngle` in parallel,
kind 'f') become fixed tendons ``v<f>_<e>`` / ``f<f>_<e>`` over the same
hinges as the pivot spring, with ``damping`` c or ``frictionloss`` τ_f = k·x_y
and no stiffness (MuJoCo's frictionloss is a regularised dry friction,
without the reference's stick spring; its damping acts on the velocity where
the reference takes backward-Euler increments).  Not expressible, raising
:class:`MjcfError` with what would be needed: plasticity (PrandtlAngle as the
pivot spring: MuJoCo 4.0.1's ``springyield`` flows at a yield that depends on
the time step and damping, measured), pivot compliance (layer points on
their own bodies), any other law or family.
"""
from __future__ import annotations


import numpy as np

from ..model.assembly import Model, build_model
from ..model.loading import test_of
from ..model.dissipative import ViscousAngle
from ..model.effects.grip_compliance import GripCompliance
from ..model.terms import Tie
from .options import MjcfError
from .springs import _structure_tag


def grip_tie(model: Model):
    """(family index, machine point) when ``model`` has the grip-compliance layout, else None."""
    if len(model.X0) != model.lattice.n_nodes + 1:
        return None
    ref = GripCompliance().apply(build_model(model.lattice, (1.0, 1.0, 1.0), u_max=model.u_max,
                                             test=test_of(model)),
                                 {"k_grip": 1.0})
    if not (np.allclose(model.X0, ref.X0, atol=1e-12) and np.array_equal(model.dof, ref.dof)
            and np.allclose(model.ubar, ref.ubar)):
        return None
    ties = [i for i, f in enumerate(model.families) if isinstance(f, Tie)]
    t = ref.families[-1]
    if len(ties) != 1 or not np.array_equal(model.families[ties[0]].pairs, t.pairs) \
            or np.any(model.families[ties[0]].offset != 0):
        return None
    return ties[0], int(t.pairs[0, 0])



class EffectCarriers:
    """Mixin of :class:`~panto_mj.twin.plan._Plan`: the MJCF form of effects (grip tie, dampers)."""

    def _tie(self, fi, fam, where):
        """Grip compliance: the tie is the stiffness of the grip body's slide on the machine's."""
        if self.grip_tie is None or self.grip_tie[0] != fi:
            raise MjcfError(
                f"{where}: a Tie between points {fam.pairs.tolist()[:3]}… has no MJCF form here; only "
                f"grip compliance (one tie from the machine's point to the right grip) is expressed. "
                f"Pivot compliance would need each pivot's −45° layer point as its own body on two slide "
                f"joints (stiffness k_p) under the pivot's tree root, with the −45° links hung from it")
        name = f"{fam.kind}{fi}_0"
        self.joint_spring["grip_tie"] = (name, float(fam.k[0]) * np.array([1.0, 0.0, 0.0]), 0.0)
        self.families_meta.append(dict(index=fi, cls="Tie", kind=fam.kind, n=1, law="Quadratic",
                                       law_params={}, structure="grip_tie",
                                       machine_point=int(self.grip_tie[1])))

    def _dissipative(self, fi, fam, where):
        """Pivot viscosity (tendon damping) and pivot friction (tendon frictionloss).

        Each element becomes a fixed tendon over the same hinges, with the same
        coefficients, as the spring on its angle (a tendon even where the
        spring is a single hinge's stiffness: the quasi-static driver rewrites
        joint damping from the dofs' stiffness, :func:`apply_dynamics`, tendon
        damping it leaves alone).  The tendon's stiffness is 0.

        * :class:`~panto_mj.model.dissipative.ViscousAngle`: damping c (N·mm·s/rad),
          the torque c·dΔ/dt.  The reference solves it by backward Euler
          (incremental potential ½(c/Δt)(Δ − Δₙ₋₁)²); MuJoCo's damping acts on
          the velocity within its own (implicit) integrator, so the two agree
          as Δt → 0 and for the same time history, not step by step.
        * :class:`~panto_mj.model.dissipative.PrandtlAngle` in parallel with the pivot
          spring (dry friction, kind 'f'): frictionloss τ_f = k·x_y (N·mm).
          MuJoCo's frictionloss is a *regularised* dry friction (a soft
          constraint on the velocity) without the stick spring k of the
          reference's Prandtl element: a stuck pivot holds its angle through the
          constraint, not through an elastic range x_y.
        """
        visc = isinstance(fam, ViscousAngle)
        for e, (a, b, c, d) in enumerate(fam.quads):
            w = f"{where}, element {e}"
            coef = self._angle_coef(a, b, c, d, w)
            if not coef:
                raise MjcfError(f"{w}: both vectors move rigidly together; the element does nothing")
            if visc:
                self.dampers.append((f"{fam.kind}{fi}_{e}", coef, float(fam.c[e]), 0.0))
            else:
                xy = float(np.broadcast_to(np.asarray(fam.x_yield, float), (len(fam.k),))[e])
                self.dampers.append((f"{fam.kind}{fi}_{e}", coef, 0.0, float(fam.k[e]) * xy))
        meta = {"c": np.asarray(fam.c, float).tolist()} if visc else \
            {"tau_f": (np.asarray(fam.k, float) * np.asarray(fam.x_yield, float)).tolist()}
        self.families_meta.append(dict(index=fi, cls=type(fam).__name__, kind=fam.kind, n=len(fam.quads),
                                       law="damping" if visc else "frictionloss", law_params=meta,
                                       structure=_structure_tag(model=self.model, fi=fi)))
