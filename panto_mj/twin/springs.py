"""Springs of the twin: each element of Eqs. 1–3 as a joint stiffness or a fixed tendon.

Energy.  Because the motion is planar, the rotation of any body is the
signed sum of the hinge angles on its path from the world, so every angle
spring of the model (bending, Eq. 1; pivot quadrant, Eq. 3) is a hinge
stiffness when its angle is exactly one hinge (coefficient ±1), and
otherwise a fixed tendon with coefficients ±1 over the hinges of the two
paths.  Every axial spring (Eq. 2) is a slide stiffness.  Spring laws map to
MuJoCo's cubic stiffness polynomial f(x) = k₁x + k₂x² + k₃x³ (energy
k₁x²/2 + k₂x³/3 + k₃x⁴/4; checked by experiment): quadratic → (k, 0, 0),
:class:`~panto_mj.model.laws.Polynomial` → (k, k·c3, k·c4) — both exact — and the
cosine law k(1 − cos x) → (k, 0, −k/6), its Taylor expansion to x⁴ (energy
error ≤ k·x⁶/720 per joint; 4e-6 of R on the paper specimen).
``mj_energyPos`` is then the model's energy (:func:`energy_check`).

Effects (:mod:`panto_mj.model.effects`) and what of them MJCF cannot express:
:mod:`panto_mj.twin.effects`.
"""
from __future__ import annotations

import math

import numpy as np

from ..model.assembly import Model, build_model
from ..model.loading import test_of
from ..model.dissipative import PrandtlAngle, ViscousAngle
from ..model.laws import Cosine, Exponential, Jam, Polynomial, Quadratic
from ..model.terms import Angle, Axial, Tie
from .options import _wrap, MjcfError



def _law_poly(law, where):
    if isinstance(law, Quadratic):
        return np.array([1.0, 0.0, 0.0]), {"law": "Quadratic", "law_params": {}}
    if isinstance(law, Polynomial):
        return np.array([1.0, law.c3, law.c4]), {"law": "Polynomial",
                                                 "law_params": {"c3": law.c3, "c4": law.c4}}
    if isinstance(law, Cosine):
        return np.array([1.0, 0.0, -1.0 / 6.0]), {"law": "Cosine", "law_params": {}}
    if isinstance(law, Exponential):
        # k·(exp(cx) − 1 − cx)/c² = k·(x²/2 + c·x³/6 + c²·x⁴/24 + c³·x⁵/120 + …): MuJoCo's energy
        # k1·x²/2 + k2·x³/3 + k3·x⁴/4 matches it to x⁴ with (k, k·c/2, k·c²/6); the truncation
        # error is k·c³·x⁵/120 + O(x⁶) per element (relative (c·x)³/60 of the quadratic energy)
        c = float(law.c)
        return np.array([1.0, c / 2.0, c * c / 6.0]), {"law": "Exponential", "law_params": {"c": c},
                                                       "truncation": "taylor4"}
    if isinstance(law, Jam):
        # −½·k·x_j²·ln(1 − x²/x_j²) = k·(x²/2 + x⁴/(4·x_j²) + x⁶/(6·x_j⁴) + …): to x⁴ it is the quartic
        # law (k, 0, k/x_j²); the truncation error k·x⁶/(6·x_j⁴)·(1 + O(x²/x_j²)) grows without bound
        # near the jam angle, where a cubic stiffness polynomial cannot follow a barrier
        xj = float(law.x_jam)
        return np.array([1.0, 0.0, 1.0 / (xj * xj)]), {"law": "Jam", "law_params": {"x_jam": xj},
                                                      "truncation": "taylor4"}
    raise MjcfError(f"{where}: spring law {law!r} has no MJCF form; MuJoCo's stiffness is a "
                    f"cubic polynomial of the strain (use Quadratic, Polynomial, Cosine, Exponential or Jam)")



def _parallel(model: Model, fi: int) -> bool:
    """True when family fi (a dissipative angle family) acts beside another spring on the same angles."""
    f = model.families[fi]
    return any(j != fi and isinstance(g, Angle) and not isinstance(g, (ViscousAngle, PrandtlAngle))
               and g.quads.shape == f.quads.shape and np.array_equal(g.quads, f.quads)
               for j, g in enumerate(model.families))



def _structure_tag(model: Model, fi: int):
    """'lattice:<i>' if family fi has the same elements as family i of build_model, else arrays."""
    fam = model.families[fi]
    ref = build_model(model.lattice, (1.0, 1.0, 1.0), u_max=model.u_max, test=test_of(model)).families
    if isinstance(fam, (ViscousAngle, PrandtlAngle)):
        for i, r in enumerate(ref):
            if isinstance(r, Angle) and r.quads.shape == fam.quads.shape and np.array_equal(r.quads, fam.quads):
                return f"lattice:{i}"
        return {"points": np.asarray(fam.quads).tolist()}
    for i, r in enumerate(ref):
        if type(r) is type(fam) and r.kind == fam.kind:
            A = r.pairs if isinstance(r, Axial) else r.quads
            B = fam.pairs if isinstance(fam, Axial) else fam.quads
            if A.shape == B.shape and np.array_equal(A, B) and np.allclose(r.rest, fam.rest, atol=1e-14):
                return f"lattice:{i}"
    A = fam.pairs if isinstance(fam, Axial) else fam.quads
    return {"points": np.asarray(A).tolist(), "rest": np.asarray(fam.rest).tolist()}



class SpringCarriers:
    """Mixin of :class:`~panto_mj.twin.plan._Plan`: every spring of the model as a joint stiffness or a fixed tendon."""

    def _vector_carrier(self, a, b, where):
        lk = self.link_of.get((int(a), int(b)))
        if lk is not None:
            return int(self.link_carrier[lk])
        ga, gb = self.grip_of.get(int(a)), self.grip_of.get(int(b))
        if ga is not None and ga == gb:
            return ga
        raise MjcfError(f"{where}: the vector from point {a} to point {b} is neither a link nor "
                        f"fixed in one grip, so its angle is no sum of hinges; the MJCF cannot express it")

    def _springs(self):
        model, X0 = self.model, self.lat.X0
        self.joint_spring: dict[str, tuple] = {}   # joint name -> (elem name, poly, springref)
        self.tendons: list[tuple] = []             # (elem name, {joint: coef}, poly, springlength)
        self.families_meta = []
        self.dampers: list[tuple] = []             # (elem name, {joint: coef}, damping, frictionloss)
        cos_used = False
        for fi, fam in enumerate(model.families):
            where = f"family {fi} ({type(fam).__name__}, kind '{getattr(fam, 'kind', '?')}')"
            if isinstance(fam, Tie):
                self._tie(fi, fam, where)
                continue
            if isinstance(fam, PrandtlAngle) and not _parallel(model, fi):
                raise MjcfError(
                    f"{where}: the pivot spring with a slider (plasticity, Huber law, yield angle "
                    f"{float(np.max(fam.x_yield)):.4g} rad) has no MJCF form: MuJoCo 4.0.1's springyield "
                    f"is a yield angle, but its plastic flow depends on the time step and damping "
                    f"(measured: hinge k = 10, springyield 0.1 rad yields at 0.38 N·mm with damping 1 and "
                    f"h = 1 ms, 0.78 with damping 5, 0.58 with h = 0.5 ms), not the rate-independent "
                    f"Prandtl element k·min(|x|, x_y); MuJoCo 4.1.0 is no closer (a hinge k = 10, springyield "
                    f"0.1 rad, servo-driven to ±0.4 rad in 4 s: spring torque ≤ 0.0175 N·mm for damping "
                    f"0.01–5 and h = 0.5–1 ms, where k·x_y = 1); it would need a rate-independent plastic spring")
            if isinstance(fam, (ViscousAngle, PrandtlAngle)):
                self._dissipative(fi, fam, where)
                continue
            if not isinstance(fam, (Axial, Angle)):
                raise MjcfError(f"{where}: element family {type(fam).__name__} has no MJCF form yet "
                                f"(supported: Axial springs on links, Angle springs between link "
                                f"directions, with Quadratic, Polynomial or Cosine laws)")
            poly, lawmeta = _law_poly(fam.law, where)
            cos_used |= isinstance(fam.law, Cosine)
            k = np.asarray(fam.k, float)
            if isinstance(fam, Axial):
                for e, (i, j) in enumerate(fam.pairs):
                    lk = self.link_of.get((int(i), int(j)))
                    if lk is None:
                        raise MjcfError(f"{where}, element {e}: points {i}-{j} are not a link; "
                                        f"only link springs are supported")
                    ell0 = float(np.hypot(*(X0[j] - X0[i])))
                    off = float(fam.rest[e]) - ell0
                    off = 0.0 if abs(off) < 1e-12 * ell0 else off
                    self._place(f"{fam.kind}{fi}_{e}", {self.link_slide[lk]: 1.0}, k[e] * poly, off)
            elif isinstance(fam, Angle):
                for e, (a, b, c, d) in enumerate(fam.quads):
                    w = f"{where}, element {e}"
                    coef = self._angle_coef(a, b, c, d, w)
                    if not coef:
                        raise MjcfError(f"{w}: both vectors move rigidly together; the spring stores no energy")
                    e1, e2 = X0[b] - X0[a], X0[d] - X0[c]
                    dref = math.atan2(e1[0] * e2[1] - e1[1] * e2[0], float(e1 @ e2))
                    off = _wrap(float(fam.rest[e]) - dref)
                    off = 0.0 if abs(off) < 1e-12 else off
                    self._place(f"{fam.kind}{fi}_{e}", coef, k[e] * poly, off)
            else:
                raise MjcfError(f"{where}: element family {type(fam).__name__} has no MJCF form "
                                f"(supported: Axial on links, Angle between link directions)")
            self.families_meta.append(dict(index=fi, cls=type(fam).__name__, kind=fam.kind,
                                           n=len(k), **lawmeta, structure=_structure_tag(model, fi)))
        self.cosine = "taylor4" if cos_used else None

    def _angle_coef(self, a, b, c, d, w):
        """Hinge coefficients of the angle from vector a→b to vector c→d."""
        B1, B2 = self._vector_carrier(a, b, w), self._vector_carrier(c, d, w)
        coef = {}
        for h in self.hinges[B2]:
            coef[h] = coef.get(h, 0.0) + 1.0
        for h in self.hinges[B1]:
            coef[h] = coef.get(h, 0.0) - 1.0
        return {h: v for h, v in coef.items() if v != 0.0}

    def _place(self, name, coef, poly, off):
        """Spring on x = Σ coef·q − off: a joint stiffness if one joint, else a fixed tendon.

        A joint entered with coefficient −1 carries (k₁, −k₂, k₃) about −off and
        its name ends in 'r' (reversed), so the law can be read back.
        """
        if len(coef) == 1:
            (j, c), = coef.items()
            if abs(c) == 1.0 and j not in self.joint_spring:
                if c > 0:
                    self.joint_spring[j] = (name, poly, off)
                else:
                    self.joint_spring[j] = (name + "r", poly * np.array([1.0, -1.0, 1.0]), -off)
                return
        self.tendons.append((name, coef, poly, off))
