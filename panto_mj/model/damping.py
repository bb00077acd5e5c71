"""Damping forces of a lattice model: mass-proportional α and Kelvin–Voigt β (issue 20).

* **α (1/s)**: the force α·M·ẋ on every point coordinate, ẋ in the ground frame
  (M the consistent mass matrix of :mod:`panto_mj.model.mass`).
* **β (s)**: a dashpot β·k_i in parallel with every spring i, on that spring's own
  coordinate rate ẋ_i = g_i·ẋ, where x_i is the spring's strain coordinate (a
  link's stretch ℓ − ℓ₀ in mm, a bending turning angle or a pivot quadrant angle
  in rad), g_i = ∂x_i/∂x its gradient *at the current configuration* and

      k_i = d²e_i/dx_i² at x_i = 0,

  the law's stiffness at rest: a for a link (Eq. 2), b for a bending angle
  (d²/dβ² of b(1 + cos β) at β = π, Eq. 1), s for a pivot shear angle ψ
  (Eq. 3), a defect's or a nonlinear law's own value there.  The force is
  f = Σ β k_i (g_i·ẋ) g_i, i.e. the damping matrix C_β(x) = β·Σ k_i g_i g_iᵀ;
  at the rest configuration C_β = β·K₀ (K₀ the tangent there, whose geometric
  part vanishes), so at rest the damping is Rayleigh's α·M + β·K₀.  Because g_i
  is taken at the current configuration a rigid motion of the sheet is not
  damped by β (as MuJoCo's joint and tendon damping, which act on the current
  joint and tendon rates).  Tie springs (pivot and grip compliance, kinds 'p'
  and 'g') get β times their constant stiffness matrix.

Which families are springs: kinds ``'a'``, ``'b'``, ``'s'`` (plasticity's
Prandtl pivot spring included) and the ties ``'p'``, ``'g'``; the dissipative
companions (viscosity 'v', friction 'f') are not springs and carry no dashpot.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .terms import Angle, Axial, Tie, angle_terms

__all__ = ["KelvinVoigt", "DAMPED_KINDS"]

DAMPED_KINDS = ("a", "b", "s", "p", "g")


@dataclass(frozen=True)
class _Unit:
    """The law e = x: its gradient and Hessian are the strain coordinate's."""

    def terms(self, x, k):
        return x, np.ones_like(x), np.zeros_like(x)


class KelvinVoigt:
    """The β-dashpots of a model (see the module docstring), evaluated per element.

    ``forces(X, V, beta, tangent)`` returns, per family of the model (in the
    model's order), (f, C, D): element forces f (N; per element coordinate),
    and with ``tangent`` the element damping matrices C = β k g gᵀ (N·s/mm) and
    the derivative of f with respect to the positions at fixed rates,
    D = β k [g (H ẋ)ᵀ + (g·ẋ) H] (N/mm; H the strain coordinate's Hessian).
    Families that are not springs get zeros.
    """

    def __init__(self, model):
        self.model = model
        self.parts = []
        for f in model.families:
            if f.kind not in DAMPED_KINDS:
                self.parts.append(None)
            elif isinstance(f, Tie):
                _, _, H = f.evaluate(model.X0, True)
                self.parts.append(("tie", H))
            elif isinstance(f, Axial):
                k0 = np.asarray(f.law.terms(np.zeros(len(f.k)), np.asarray(f.k, float))[2], float)
                self.parts.append(("strain", Axial(f.pairs, f.rest, np.ones(len(f.k)), _Unit()), k0))
            elif isinstance(f, Angle):
                k0 = np.asarray(f.law.terms(np.zeros(len(f.k)), np.asarray(f.k, float))[2], float)
                self.parts.append(("strain", Angle(f.quads, np.zeros(len(f.k)), np.ones(len(f.k)), _Unit()), k0))
            else:
                self.parts.append(None)

    def forces(self, X, V, beta, tangent=True):
        """Per family (f, C, D) at positions X (points, 2) in mm and velocities V (points, 2) in mm/s."""
        out = [None] * len(self.parts)
        strain = [i for i, p in enumerate(self.parts) if p is not None and p[0] == "strain"]
        angles = [i for i in strain if isinstance(self.parts[i][1], Angle)]
        terms = {}
        if len(angles) > 1:                          # one geometry pass for every angle family
            quads = np.concatenate([self.parts[i][1].quads for i in angles])
            parts = [(self.parts[i][1].rest, self.parts[i][1].k, self.parts[i][1].law) for i in angles]
            terms = dict(zip(angles, angle_terms(X, quads, parts, tangent)))
        Vr = V.ravel()
        for i, (f, part) in enumerate(zip(self.model.families, self.parts)):
            c = f.coords
            m = c.shape[1]
            if part is None or beta == 0:
                z = np.zeros((len(c), m))
                out[i] = (z, np.zeros((len(c), m * m)) if tangent else None,
                          np.zeros((len(c), m * m)) if tangent else None)
                continue
            v = Vr[c]                                               # (n, m) element rates
            if part[0] == "tie":
                H = part[1].reshape(len(c), m, m)
                C = beta * H
                fe = np.einsum("nij,nj->ni", C, v)
                out[i] = (fe, C.reshape(len(c), -1) if tangent else None,
                          np.zeros((len(c), m * m)) if tangent else None)
                continue
            _, fam, k0 = part
            _, g, H = terms[i] if i in terms else fam.evaluate(X, tangent)
            bk = beta * k0
            rate = np.einsum("ni,ni->n", g, v)                       # ẋ_i, mm/s or rad/s
            fe = (bk * rate)[:, None] * g
            if not tangent:
                out[i] = (fe, None, None)
                continue
            H = H.reshape(len(c), m, m)
            C = bk[:, None, None] * g[:, :, None] * g[:, None, :]
            Hv = np.einsum("nij,nj->ni", H, v)
            D = bk[:, None, None] * (g[:, :, None] * Hv[:, None, :] + rate[:, None, None] * H)
            out[i] = (fe, C.reshape(len(c), -1), D.reshape(len(c), -1))
        return out
