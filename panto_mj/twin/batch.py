"""Many parameter sets of one twin settled at once: ``mujoco.rollout`` over a batch of models on all cores.

:func:`simulate_batch` runs the quasi-static test of :mod:`panto_mj.twin.quasistatic`
for every stiffness set (a N/mm, b N·mm, s N·mm) of a list, on copies of one
compiled twin whose spring polynomials are scaled in place (uniform twins of
:func:`panto_mj.twin.spec.generate`: the families of kind a, b, s).  At each
load point every set starts from its own secant predictor; then rounds of

1. ``mujoco.rollout.rollout`` of ``steps_per_round`` steps for all unsettled
   sets at once (MuJoCo's thread pool, one ``MjData`` per thread, no Python
   per step), the servo target held at u + R/kp;
2. one ``mj_forward`` per set (threads) giving its static residual and
   reaction, and the connect-gap correction of the quasi-static driver done
   once per round instead of once per step;

until every set is settled (the same residual test and tolerance as
:func:`~panto_mj.twin.quasistatic.simulate`).  The curves agree with the
sequential runs within the settling tolerance (``tests/test_batch.py``).

With ``SimOptions.exact_forces`` (the default) every set gets the sequential
driver's exact-force corrections (:mod:`panto_mj.twin.exact`: the cosine
bending law beyond its Taylor polynomial, the moment of the moved connect
anchors) as ``qfrc_applied``, passed to the rollout as part of its control
vector (``control_spec`` = ctrl + qfrc_applied) and held over a round, computed
from the state the round starts from (with one step per round, the default,
exactly as the sequential driver does on every step); the residual test
includes them, so a set's settled state is an equilibrium of the paper's
model as the sequential run's is.  The batch keeps the damped stepping (no
Anderson mixing: the rollout runs no Python per step).
"""
from __future__ import annotations

import copy
import dataclasses
import enum
import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import mujoco
import mujoco.rollout
import numpy as np

from .options import MjcfError
from .quasistatic import Simulator
from .read import Twin, read_twin
from .results import SimError, SimOptions

__all__ = ["BatchStatus", "BatchResult", "scaled_twin", "simulate_batch"]

_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
_CTRL = int(mujoco.mjtState.mjSTATE_CTRL)
_QFRC = int(mujoco.mjtState.mjSTATE_QFRC_APPLIED)


class BatchStatus(enum.Enum):
    SETTLED = "settled"            # every point of every set settled
    NOT_SETTLED = "not_settled"    # some point of some set hit max_rounds (kept, flagged per set)


@dataclass
class BatchResult:
    """Curves of a batch: ``R[i, k]`` (N) of set ``i`` at load factor ``lam[k]``; ``u_mm[k]`` = λ·u_max."""

    sets: list
    lam: np.ndarray
    u_mm: np.ndarray
    R: np.ndarray
    settled: np.ndarray            # (nset, npoints) bool
    steps: np.ndarray              # (nset,) MuJoCo steps taken by each set
    status: BatchStatus
    wall_s: float
    threads: int


def scaled_twin(tw: Twin, abs_) -> Twin:
    """A copy of the uniform twin ``tw`` with stiffnesses (a N/mm, b N·mm, s N·mm) ``abs_``.

    Every spring of a family of kind a, b or s is multiplied by new/old (the
    twin's metadata gives the old values), the grip gain kept at 1000 × the
    largest axial stiffness as :func:`~panto_mj.twin.spec.model_to_spec` sets it.
    """
    old = tw.meta.get("stiffness") or {}
    keys = {"a": "a_N_per_mm", "b": "b_Nmm", "s": "s_Nmm"}
    if not all(keys[k] in old for k in "abs"):
        raise MjcfError("scaled_twin needs a uniform twin (metadata 'stiffness' with a, b and s): "
                        "generate it with panto-mj generate")
    new = dict(zip("abs", (float(v) for v in abs_)))
    if not all(np.isfinite(v) and v > 0 for v in new.values()):
        raise MjcfError(f"stiffness set {abs_!r}: a, b, s must be finite and > 0 (N/mm, N·mm, N·mm)")
    m = copy.deepcopy(tw.m)
    kmax = 0.0
    for fi, fam in enumerate(tw.meta["families"]):
        kind = fam.get("kind")
        if kind not in new:
            continue
        f = new[kind] / float(old[keys[kind]])
        for e in range(fam["n"]):
            what, i = tw.elements[(fi, e)]
            if what == "joint":
                m.jnt_stiffness[i] *= f
                m.jnt_stiffnesspoly[i] *= f
            else:
                m.tendon_stiffness[i] *= f
                m.tendon_stiffnesspoly[i] *= f
        if kind == "a":
            kmax = max(kmax, new["a"])
    kp = 1e3 * max(kmax, 1.0)
    m.actuator_gainprm[tw.grip_act, 0] = kp
    m.actuator_biasprm[tw.grip_act, 1] = -kp
    meta = {**tw.meta, "stiffness": {keys[k]: new[k] for k in "abs"}}
    return dataclasses.replace(tw, m=m, meta=meta)


def _start(sim, hist, lam, u, tangent=None):
    """Put ``sim`` at the predictor of load factor ``lam``; returns (servo target, dq/dλ at rest or None).

    The sequential driver's quadratic predictor (:func:`~panto_mj.twin.quasistatic.simulate`): the
    first point from the linear response of the twin's model (its tangent at rest kept), the second
    from the quadratic through rest, that tangent and the first, later ones from the Lagrange
    extrapolation of the last three settled states; the affine stretch when the linear response
    cannot be had."""
    Rg = None
    if len(hist) >= 2:
        Rg = sim.extrapolate(hist, lam, 2, tangent)
    else:
        sim.restore(hist[0][1])
        tangent = sim.first_guess(lam, linear=not np.any(hist[0][1][0]))
    if Rg is not None and np.isfinite(Rg):
        sim.R = float(Rg)
    return u + sim.R / sim.kp, tangent


def simulate_batch(source, sets, options: SimOptions = SimOptions(), *, steps_per_round: int = 1,
                   max_rounds: int = 200, nthread: int | None = None) -> BatchResult:
    """Quasi-static curves of the twin ``source`` for every (a, b, s) in ``sets`` (see the module docstring).

    ``options``: load grid, settling tolerance and the stall fallback of
    :class:`SimOptions` (a set whose residual stalls over ``stall_steps``
    rounds is retried with τ ten times larger, up to ``tau_max_s``, as in the
    sequential driver); ``nthread``: threads (default every CPU).
    """
    tw = source if isinstance(source, Twin) else read_twin(source)
    sets = [tuple(float(v) for v in s) for s in sets]
    if not sets:
        raise SimError("simulate_batch needs at least one stiffness set (a, b, s)")
    if steps_per_round < 1 or max_rounds < 1:
        raise SimError(f"steps_per_round = {steps_per_round}, max_rounds = {max_rounds}: need ≥ 1")
    nthread = max(1, int(nthread or os.cpu_count() or 1))
    sims = [Simulator(scaled_twin(tw, s), options) for s in sets]
    lams = options.grid()
    n, npt = len(sims), len(lams)
    u_max = sims[0].u_max
    R = np.full((n, npt), np.nan)
    ok = np.zeros((n, npt), bool)
    steps = np.zeros(n, int)
    hist = [[(0.0, s.save())] for s in sims]
    tangents = [None] * n                     # dq/dλ at rest of each set (quadratic predictor)
    m0 = sims[0].m
    nstate = mujoco.mj_stateSize(m0, _STATE)
    tdata = [mujoco.MjData(m0) for _ in range(nthread)]
    exact = any(s.exact is not None for s in sims)
    spec = _CTRL | (_QFRC if exact else 0)      # the rollout's control vector: ctrl, then qfrc_applied

    def corrections(sim):
        """(nv,) exact-force corrections at the set's current state (zeros when it has none), N or N·mm."""
        if sim.exact is None:
            return np.zeros(m0.nv)
        sim.exact.apply(sim.d)
        return sim.d.qfrc_applied.copy()
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=nthread) as pool:
        for k, lam in enumerate(lams):
            u = lam * u_max
            ctrl = np.zeros(n)
            for j in range(n):
                ctrl[j], tangents[j] = _start(sims[j], hist[j], lam, u, tangents[j])
            active = list(range(n))
            trace = {j: [] for j in active}
            rounds = np.zeros(n, int)
            for _round in range(max_rounds):
                x0 = np.empty((len(active), nstate))
                for r, j in enumerate(active):
                    mujoco.mj_getState(sims[j].m, sims[j].d, x0[r], _STATE)
                ctl = np.zeros((len(active), steps_per_round, m0.nu + (m0.nv if exact else 0)))
                ctl[:, :, sims[0].tw.grip_act] = ctrl[active][:, None]   # held over the round
                if exact:
                    ctl[:, :, m0.nu:] = np.array([corrections(sims[j]) for j in active])[:, None, :]
                out, _ = mujoco.rollout.rollout([sims[j].m for j in active], tdata[:min(nthread, len(active))],
                                                x0, ctl, nstep=steps_per_round, control_spec=spec)
                steps[active] += steps_per_round
                rounds[active] += 1

                def check(r_j):
                    r, j = r_j
                    sim = sims[j]
                    mujoco.mj_setState(sim.m, sim.d, out[r, -1], _STATE)
                    sim.d.ctrl[sim.tw.grip_act] = ctrl[j]      # (the state holds no controls)
                    if sim.exact is not None:
                        sim.exact.apply(sim.d)                 # the residual includes the corrections
                    mujoco.mj_forward(sim.m, sim.d)
                    if sim.exact is not None:
                        sim.exact.read_forces(sim.d)           # connect forces for the next round's lever
                    return sim.residual(), sim.reaction()

                res = list(pool.map(check, enumerate(active)))
                still = []
                for (r, j), (rj, Rj) in zip(enumerate(active), res):
                    sim = sims[j]
                    grip_ok = abs(sim.d.qpos[sim.grip_q] - sim.m.qpos0[sim.grip_q] - u) <= options.grip_tol_mm
                    if np.isfinite(rj) and rj <= options.tol_N + options.tol_rel * abs(Rj) and grip_ok:
                        sim.R, sim.consistent = Rj, True
                        R[j, k], ok[j, k] = Rj, True
                        if rounds[j] <= options.relax_steps and sim.tau > options.tau_s * (1 + 1e-9):
                            sim.set_tau(max(options.tau_s, sim.tau / 10))   # easy point: lighter damping next
                        continue
                    tr = trace[j]
                    tr.append(rj if np.isfinite(rj) else np.inf)
                    stalled = not np.isfinite(rj) or (len(tr) > options.stall_steps and
                                                      tr[-1] > tr[-1 - options.stall_steps] / options.stall_factor)
                    if stalled and sim.tau * 10 <= options.tau_max_s * (1 + 1e-9):
                        # as the sequential driver: heavier damping, the same point again from its start
                        sim.set_tau(sim.tau * 10)
                        ctrl[j], tangents[j] = _start(sim, hist[j], lam, u, tangents[j])
                        trace[j] = []
                    elif not np.isfinite(rj):
                        continue                         # unstable even at the heaviest damping
                    else:
                        sim.R = Rj
                        sim._correct_anchors()           # once per round, from this forward's forces
                        ctrl[j] = u + Rj / sim.kp
                    still.append(j)
                active = still
                if not active:
                    break
            for j, sim in enumerate(sims):
                if not ok[j, k]:
                    R[j, k] = sim.reaction()
                hist[j].append((float(lam), sim.save()))
    wall = time.perf_counter() - t0
    status = BatchStatus.SETTLED if ok.all() else BatchStatus.NOT_SETTLED
    return BatchResult(sets, lams, lams * u_max, R, ok, steps, status, wall, nthread)
