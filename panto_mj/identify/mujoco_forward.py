"""The MuJoCo twin as a forward model for :func:`panto_mj.identify.fit.fit` (``panto-mj fit --model mujoco``).

:class:`MujocoForward` has the interface of :class:`panto_mj.identify.forward.Forward`
(``MujocoForward(recording, spec).predict(theta, warm) -> Prediction``) and
the same load grid: the distinct values of λ = u/u_max on each side of 0,
or ``max_points`` evenly spaced ones per side when there are more, with
cubic interpolation to the samples.  At every grid point the twin of
``spec.build(theta)`` (:func:`panto_mj.twin.spec.model_to_spec`) is settled
quasi-statically by :class:`panto_mj.twin.quasistatic.Simulator`; each side is a
continuation from the reference state.

Speed:

* the MJCF is generated and compiled once per parameter *structure* (the
  families' element lists, rest values and laws, the points and dofs): a
  parameter change that only scales stiffnesses — a, b, s, and effect
  parameters that act through a family's ``k`` (``k_grip``, ``k_pivot``,
  ``defect_factor``) — is written into the compiled MjModel in place: the
  spring polynomial k·(1, c₂, c₃) of every joint and tendon named
  ``<kind><family>_<element>`` (reversed joints, suffix ``r``, carry
  (k₁, −k₂, k₃)), the grip servo gain, and the per-dof armature and damping
  derived from the stiffnesses (:func:`panto_mj.twin.options.apply_dynamics`);
* each grid point starts from the settled state of the same point in
  ``warm`` (the previous parameter set's prediction, as the fit's
  finite-difference Jacobian passes it), else from the secant extrapolation
  of the last two points; a warm start that does not settle quickly falls
  back to the continuation.

Only elastic (path-independent) models: a spec with history or rate
effects (``ModelSpec.stateful``) raises :class:`~panto_mj.errors.InputError`.
Units: mm, N, N·mm, as everywhere.
"""
from __future__ import annotations

import hashlib
import re

import mujoco
import numpy as np

from ..errors import InputError
from .forward import Forward, ForwardError, Prediction
from ..twin.options import dof_stiffness, MjcfError
from ..twin.read import read_twin, twin_test
from ..twin.spec import model_to_spec
from ..twin.springs import _law_poly
from ..model.params import ModelSpec
from ..twin.quasistatic import SimOptions, Simulator, _affine_guess, qpos_from_positions

__all__ = ["MujocoForward"]

# spring carriers: <kind><family>_<element>, optional suffix (r reversed joint; x/y the two slides of a tie)
_CARRIER = re.compile(r"^([a-z])(\d+)_(\d+)(r|x|y)?$")


def _signature(model) -> str:
    """Hash of everything in a model but its families' stiffness values ``k``."""
    h = hashlib.sha1()
    for arr in (model.X0, model.dof, model.ubar, model.observe if model.observe is not None else np.zeros(0)):
        a = np.ascontiguousarray(arr)
        h.update(str(a.dtype).encode() + str(a.shape).encode() + a.tobytes())
    h.update(repr(float(model.u_max)).encode())
    h.update(repr(model.lattice.spec()).encode())
    for f in model.families:
        h.update(type(f).__name__.encode() + f.kind.encode() + repr(getattr(f, "law", None)).encode())
        for name in ("pairs", "quads", "rest", "offset"):
            v = getattr(f, name, None)
            if v is not None:
                a = np.ascontiguousarray(np.asarray(v))
                h.update(name.encode() + str(a.shape).encode() + a.tobytes())
    return h.hexdigest()


class _Compiled:
    """A twin compiled for one model structure, with its Simulator and spring map."""

    def __init__(self, model, options: SimOptions):
        try:
            spec = model_to_spec(model)
        except MjcfError as exc:
            raise InputError(f"the MuJoCo forward model cannot express this model: {exc}") from None
        self.twin = read_twin(spec.compile())
        self.sim = Simulator(self.twin, options)
        m = self.sim.m
        self.m = m
        # (family, element, sign, id) for joints and tendons
        self.map = {}
        for objtype, kind, count in ((mujoco.mjtObj.mjOBJ_JOINT, "joint", m.njnt),
                                     (mujoco.mjtObj.mjOBJ_TENDON, "tendon", m.ntendon)):
            rows = []
            for i in range(count):
                mt = _CARRIER.match(mujoco.mj_id2name(m, objtype, i) or "")
                if mt:
                    rows.append((int(mt.group(2)), int(mt.group(3)), -1.0 if mt.group(4) == "r" else 1.0, i))
            self.map[kind] = np.array(rows, float).reshape(-1, 4)
        self.polys = [None if not hasattr(f, "law") else _law_poly(f.law, f"family {i}")[0]
                      for i, f in enumerate(model.families)]
        self.axial = [i for i, f in enumerate(model.families) if type(f).__name__ == "Axial"]
        self.X0 = model.X0.copy()
        self.n_points = len(model.X0)
        self.ref_state = self.sim.save()
        self.stiff_key = None

    def set_stiffness(self, model):
        """Write the families' k into the compiled model (springs, servo gain, armature, damping)."""
        key = hashlib.sha1(b"".join(np.ascontiguousarray(f.k, float).tobytes() for f in model.families)).digest()
        if key == self.stiff_key:
            return
        m, sim = self.m, self.sim
        for kind, rows in self.map.items():
            if not len(rows):
                continue
            fi, e, sg, ids = rows[:, 0].astype(int), rows[:, 1].astype(int), rows[:, 2], rows[:, 3].astype(int)
            poly = np.empty((len(rows), 3))
            for f in np.unique(fi):
                sel = fi == f
                k = np.asarray(model.families[f].k, float)[e[sel]]
                p = self.polys[f] if self.polys[f] is not None else np.array([1.0, 0.0, 0.0])
                poly[sel] = k[:, None] * p[None, :]
            poly[:, 1] *= sg
            if kind == "joint":
                m.jnt_stiffness[ids] = poly[:, 0]
                m.jnt_stiffnesspoly[ids] = poly[:, 1:]
            else:
                m.tendon_stiffness[ids] = poly[:, 0]
                m.tendon_stiffnesspoly[ids] = poly[:, 1:]
        kp = 1e3 * max([float(np.max(model.families[i].k)) for i in self.axial] + [1.0])
        a = self.twin.grip_act
        m.actuator_gainprm[a, 0] = kp
        m.actuator_biasprm[a, 1] = -kp
        sim.kp = kp
        sim._stiff = dof_stiffness(m, parts=True)
        sim.set_tau(sim.opt.tau_s)
        self.stiff_key = key


class MujocoForward(Forward):
    """Predicts one recording with the MuJoCo twin; see the module docstring.

    Parameters
    ----------
    recording : Recording
        u (mm) and the lattice.
    spec : ModelSpec, optional
        Defaults to the base model with u_max = the recording's largest |u|.
    max_points : int
        Grid points per side (distinct |u| values up to this number are solved exactly).
    options : SimOptions, optional
        Settling settings (default: residual ≤ 1e-9 N, so finite differences
        of the fit's Jacobian are far above the settling noise).
    warm_steps : int
        Largest number of MuJoCo steps a warm-started point may take before it
        falls back to the continuation.
    """

    def __init__(self, recording, spec: ModelSpec | None = None, max_points: int = 40,
                 options: SimOptions | None = None, warm_steps: int = 60):
        super().__init__(recording, spec, max_points)
        if self.spec.stateful:
            names = [e.name for e in self.spec.effects if getattr(e, "stateful", False)]
            raise InputError(f"the MuJoCo forward model is quasi-static and elastic: effects {names} make the "
                             f"response depend on the loading history or rate; fit them with --model reference")
        self.options = options or SimOptions(tol_N=1e-9, tol_rel=1e-10)
        self.warm_steps = int(warm_steps)
        self._cache = {}
        self.steps = 0              # MuJoCo steps taken, all calls

    def compiled(self, model) -> _Compiled:
        key = _signature(model)
        c = self._cache.get(key)
        if c is None:
            if len(self._cache) >= 4:
                self._cache.pop(next(iter(self._cache)))
            c = self._cache[key] = _Compiled(model, self.options)
        c.set_stiffness(model)
        return c

    def predict(self, theta: dict, warm: Prediction | None = None) -> Prediction:
        """Channels at the recording's samples for parameters ``theta`` (dict, units of ModelSpec)."""
        model = self.spec.build(theta)
        c = self.compiled(model)
        if c.sim.tau != self.options.tau_s:
            c.sim.set_tau(self.options.tau_s)
        n = len(self.lam)
        R = np.zeros(n)
        xy = np.zeros((n, model.lattice.n_main, 2))
        extra, states = {}, {"signature": _signature(model)}
        wst = warm.states if (warm is not None and isinstance(warm.states, dict)
                              and warm.states.get("signature") == states["signature"]) else {}
        for side, lams in self._grid.items():
            Rg, Xg, Eg, st = self._run(c, model, lams[1:], wst.get(side))
            states[side] = st
            Rg = np.concatenate([[0.0], Rg])
            X0 = model.main_positions(model.positions(np.zeros(model.n), 0.0))
            Xg = np.concatenate([X0[None], Xg])
            Eg = {k: np.concatenate([[0.0], v]) for k, v in Eg.items()}
            self._to_samples(side, lams, Rg, Xg, Eg, R, xy, extra)
        zero = self.lam == 0
        if zero.any():
            xy[zero] = model.main_positions(model.positions(np.zeros(model.n), 0.0))
        return Prediction(R, xy, states, extra)

    # ------------------------------------------------------------------ driver
    def _run(self, c: _Compiled, model, lams, warm_states):
        """Settle the twin at every λ of ``lams`` (one side, |λ| increasing); R, main xy, energies, states."""
        sim = c.sim
        lat = model.lattice
        k_n = len(lams)
        R = np.empty(k_n)
        X = np.empty((k_n, lat.n_main, 2))
        E = {}
        states = []
        hist = [(0.0, c.ref_state)]
        if warm_states is not None and len(warm_states) != k_n:
            warm_states = None
        for k, lam in enumerate(lams):
            u = lam * sim.u_max
            outcome = None
            if warm_states is not None:
                sim.restore(warm_states[k])
                sim.d.qvel[:] = 0.0
                steps, res, outcome = sim.settle(u, None, self.warm_steps)
                self.steps += steps
            if outcome != "settled":
                outcome = self._continue(sim, hist, lam, lat)
            if outcome != "settled":
                raise ForwardError(f"MuJoCo twin did not settle at λ = {lam:g} (u = {u:.4g} mm): {outcome}; "
                                   f"parameters {model.meta.get('a_N_per_mm')}, {model.meta.get('b_Nmm')}, "
                                   f"{model.meta.get('s_Nmm')}, effects {model.meta.get('effects', [])}")
            Rk, _, Xk, split, _, _ = sim.measure()
            R[k] = Rk
            X[k] = self._main_xy(model, Xk)
            for name, v in split.items():
                E.setdefault(name, np.zeros(k_n))[k] = v
            st = sim.save()
            states.append(st)
            hist.append((float(lam), st))
        return R, X, E, states

    def _continue(self, sim, hist, lam, lat):
        """One point by continuation: secant (or affine) predictor, heavier damping when it stalls."""
        o = self.options
        spent = 0
        while True:
            R_guess = None
            if len(hist) >= 2:
                R_guess = sim.secant(hist, lam)
            else:
                sim.restore(hist[0][1])
                try:
                    sim.d.qpos[:] = qpos_from_positions(sim.tw, _affine_guess(lat, lam * sim.u_max, twin_test(sim.tw)))
                except (MjcfError, IndexError, KeyError, ValueError):
                    pass          # twins with extra points: start from the reference pose
            at_max = sim.tau * 10 > o.tau_max_s * (1 + 1e-9)
            steps, res, outcome = sim.settle(lam * sim.u_max, R_guess, max(1, o.max_steps - spent),
                                             stall=not at_max)
            spent += steps
            self.steps += steps
            if outcome in ("settled", "max_steps") or spent >= o.max_steps or at_max:
                break
            sim.set_tau(sim.tau * 10)
        if outcome == "settled" and spent <= o.relax_steps and sim.tau > o.tau_s * (1 + 1e-9):
            sim.set_tau(max(o.tau_s, sim.tau / 10))
        return outcome

    @staticmethod
    def _main_xy(model, Xtwin):
        """Main-node positions from the twin's points (all model points when the twin has them)."""
        if len(Xtwin) == len(model.X0):
            return model.main_positions(Xtwin)
        return Xtwin[: model.lattice.n_main]
