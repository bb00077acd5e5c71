"""Reference dynamics: the sheet with its mass, driven by a prescribed grip motion u(t) (issue 20).

Equation of motion on the free dofs q (mm), the grip prescribed as u(t) (mm)
through the model's pattern ū (point coordinates x = X0 + u·ū + T·q):

    M_qq q̈ + m_qu ü + α (M_qq q̇ + m_qu u̇) + Tᵀ f_β(x, ẋ) + s(q, u) = 0,

M the consistent mass (:mod:`panto_mj.model.mass`), α M ẋ the mass-proportional
damping in the ground frame, f_β the Kelvin–Voigt dashpots
(:mod:`panto_mj.model.damping`), s = ∂E/∂q the elastic (and effect) forces of
the seed paper's model (Eqs. 1–4).  The reaction is the force the moving grip
applies to the sheet along its travel, the sum over its held points of
(f_int + C ẋ + M ẍ) projected on ū, the consistent-mass coupling included:

    R = ū·∂E/∂x + ū·f_β + α (m_quᵀ q̇ + m_uu u̇) + m_quᵀ q̈ + m_uu ü.

**Integrator: Newmark's average-acceleration rule** (trapezoidal rule, γ = ½,
β_N = ¼).  Chosen over generalized-α because it is second-order accurate,
unconditionally stable for linear systems and has *no* algorithmic damping: all
the dissipation a run shows is the model's (α, β, the effects), which is what
an identification of α and β needs; and the energy identity of the scheme
(ΔT + ½(F_n + F_{n+1})·Δq = 0 for all forces F) makes the reported energy balance
close up to the O(h²) difference between the trapezoidal work of the nonlinear
forces and the change of their energy.  The high, unresolved axial modes of a
stiff sheet are then not damped numerically either; they are not excited by the
smooth (C²) spline motions of :mod:`panto_mj.model.motion`.  Generalized-α
would be the choice for rough motions.

Each step is a Newton solve in q_{n+1} with the exact tangent

    J = (4/h²) M_qq + (2/h)(α M_qq + C_β) + ∂f_β/∂x|_ẋ + K,

(K = ∂s/∂q, Eq. 6; C_β = β Σ k_i g_i g_iᵀ; ∂f_β/∂x the change of the dashpot
directions with the configuration).  The step is fixed: each interval of the
motion table is cut into equal steps no longer than ``dt`` (results are
reported at the table's times); a step whose Newton solve fails is bisected.

Effects with history or rate (pivot viscosity, friction, plasticity: families
with ``begin_step``/``end_step``, :mod:`panto_mj.model.dissipative`) are stepped
as in :mod:`panto_mj.solve.history`: frozen at the start of each time step, the
step solved, their state updated — so they keep acting in dynamics.

Initial state: at rest relative to the grip's quasi-static motion — q₀ the
equilibrium at u(t₀), q̇₀ = −K⁻¹ (∂s/∂u) u̇(t₀) (zero when the grip starts at rest),
q̈₀ from the equation of motion.

Energy balance (N·mm), accumulated per step with the trapezoidal rule of the
scheme: work of the grip W = Σ ½(R_n + R_{n+1})(u_{n+1} − u_n); kinetic
T = ½ ẋᵀ M ẋ (every point, grip-held ones included); stored V (elastic energy
of the springs and the elastic part of friction/plasticity elements); dissipated
D = D_αβ + D_effects (the trapezoidal work of the damping forces and of the
dissipative families, minus the change of the latter's stored part).
``balance`` = W − ΔT − ΔV − D (changes since the first row), zero up to the integration error.
"""
from __future__ import annotations

import copy
import enum
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..model.motion import Motion
from .dynamic_system import _Ev, _System, _factor
from .solvers import NewtonOptions, Status, newton

__all__ = ["DynStatus", "DynamicStep", "DynamicResult", "solve_dynamic", "DynamicError", "energy_balance",
           "write_columns"]


class DynamicError(RuntimeError):
    """A time step could not be solved even after cutting it."""


class DynStatus(enum.Enum):
    """How a dynamic run ended."""

    COMPLETED = "completed"
    NEWTON_FAILED = "newton_failed"     # a step failed even after bisection; results up to it are kept


@dataclass
class DynamicStep:
    """One converged time step: end time (s), step (s), Newton loops, final max |r| (N)."""

    t: float
    h: float
    iterations: int
    residual: float


@dataclass
class DynamicResult:
    """A dynamic run at the motion table's times (n rows).

    ``t_s`` (s), ``u_mm`` (mm), ``R_N`` (N), energies in N·mm: ``work`` of the grip,
    ``kinetic``, ``stored``, ``dissipated`` (``dissipated_damping`` α and β,
    ``dissipated_effects``), ``balance`` = work − ΔT − ΔV − dissipated (changes since the first row);
    ``xy`` (n, n_main, 2) main-node positions (mm); ``q``, ``v`` (n, n_dofs) free
    displacements (mm) and velocities (mm/s); ``split`` energies by channel (N·mm);
    ``log`` every step; ``status`` and ``message``; ``seconds`` wall time.
    """

    t_s: np.ndarray
    u_mm: np.ndarray
    R_N: np.ndarray
    work: np.ndarray
    kinetic: np.ndarray
    stored: np.ndarray
    dissipated_damping: np.ndarray
    dissipated_effects: np.ndarray
    xy: np.ndarray
    q: np.ndarray
    v: np.ndarray
    split: dict
    status: DynStatus
    message: str = ""
    log: list = field(default_factory=list)
    seconds: float = 0.0
    n_rows: int = 0
    steps: list = field(default_factory=list, repr=False)     # per step (t, h, λ, u̇, ü, q, q̇, q̈)
    row_end: list = field(default_factory=list, repr=False)   # step index that ends each row (−1: the start)
    start: tuple = None                                        # (t₀, u₀, u̇₀, ü₀, quasi-static start?)

    @property
    def dissipated(self) -> np.ndarray:
        return self.dissipated_damping + self.dissipated_effects

    @property
    def balance(self) -> np.ndarray:
        """W − ΔT − ΔV − D (N·mm), changes from the first row: zero up to the integration error."""
        return energy_balance(self.work, self.kinetic, self.stored, self.dissipated)

    @property
    def ok(self) -> bool:
        return self.status is DynStatus.COMPLETED

    @property
    def newton_loops(self) -> int:
        return int(sum(s.iterations for s in self.log))

    def columns(self) -> dict:
        """The CSV columns: t_s, u_mm, R_N first, then the energies (N·mm)."""
        n = self.n_rows
        return {"t_s": self.t_s[:n], "u_mm": self.u_mm[:n], "R_N": self.R_N[:n],
                "W_grip_Nmm": self.work[:n], "T_kinetic_Nmm": self.kinetic[:n], "V_stored_Nmm": self.stored[:n],
                "D_damping_Nmm": self.dissipated_damping[:n], "D_effects_Nmm": self.dissipated_effects[:n],
                "balance_Nmm": self.balance[:n]}

    def write_csv(self, path) -> None:
        write_columns(path, self.columns())


def energy_balance(work, kinetic, stored, dissipated) -> np.ndarray:
    """W − (T − T₀) − (V − V₀) − D, N·mm (T₀, V₀ the first row's): zero up to the integration error."""
    kinetic, stored = np.asarray(kinetic), np.asarray(stored)
    return np.asarray(work) - (kinetic - kinetic[0]) - (stored - stored[0]) - np.asarray(dissipated)


def write_columns(path, cols: dict) -> None:
    """Write equal-length columns (name → array) as a CSV with a header row, 10 significant digits."""
    with open(path, "w") as fh:
        fh.write(",".join(cols) + "\n")
        for row in zip(*cols.values()):
            fh.write(",".join(f"{v:.10g}" for v in row) + "\n")


def solve_dynamic(model, motion: Motion, dt: float | None = None, substeps: int = 1,
                  opts: NewtonOptions | None = None, q0=None, v0=None) -> DynamicResult:
    """Integrate the model's motion under the grip motion ``motion`` (see the module docstring).

    Parameters
    ----------
    model : Model
        With mass (``model.inertia``; :func:`panto_mj.model.dynamic.with_dynamics`) and optionally
        damping (``model.damping``, α in 1/s, β in s).  Its families are copied, the model is not changed.
    motion : Motion
        Grip travel u(t): times in s, travel in mm (the machine's travel along the test's direction).
    dt : float, optional
        Largest time step, s: each table interval is cut into ceil(interval/dt) equal steps.
    substeps : int
        Steps per table interval when ``dt`` is not given (default 1).
    opts : NewtonOptions, optional
        ``ftol`` (N) on the step residual, ``xtol`` (mm) on the correction, ``max_iter``.
    q0, v0 : array (n_dofs,), optional
        Initial free displacements (mm) and velocities (mm/s) instead of the quasi-static start
        (e.g. a free vibration from a deflected state).

    Returns
    -------
    DynamicResult, rows at ``motion.t_s``; a failed step ends the run with status
    NEWTON_FAILED and the rows before it kept (``n_rows``).
    """
    t0 = time.perf_counter()
    if not isinstance(motion, Motion):
        raise InputError(f"motion = {motion!r}: expected a panto_mj.model.motion.Motion (table of t_s, u_mm)")
    if getattr(model, "inertia", None) is None:
        raise InputError("the model has no mass: a dynamic run needs the line density μ (g/mm) and pivot mass "
                         "m_p (g); apply panto_mj.model.dynamic.with_dynamics(model, Inertia(μ, m_p))")
    if dt is not None and not (np.isfinite(dt) and dt > 0):
        raise InputError(f"dt = {dt!r} s must be finite and > 0")
    if not (isinstance(substeps, (int, np.integer)) and substeps >= 1):
        raise InputError(f"substeps = {substeps!r} must be an integer ≥ 1")
    opts = opts or NewtonOptions(ftol=1e-9, xtol=1e-13, max_iter=25)
    m = model.replace(families=copy.deepcopy(model.families))
    S = _System(m)
    M, alpha = S.M, S.alpha
    Mqq, mqu, muu = M.qq, M.qu, M.uu
    Mdata = S.pattern_data(Mqq)
    Mop = Mqq.toarray() if m.n <= 400 else Mqq          # a dense product is faster for small sheets
    tt = motion.t_s
    nrow = len(tt)
    umax = m.u_max
    has_xy = m.observe is not None or len(m.X0) >= m.lattice.n_main   # a hand-built model may have no lattice points
    nmain = m.lattice.n_main if has_xy else 0
    out = dict(R=np.zeros(nrow), W=np.zeros(nrow), T=np.zeros(nrow), V=np.zeros(nrow), Dd=np.zeros(nrow),
               De=np.zeros(nrow), xy=np.zeros((nrow, nmain, 2)), q=np.zeros((nrow, m.n)), v=np.zeros((nrow, m.n)))
    split = {}

    # ---- initial state
    u0, ud0, udd0 = float(motion.u(tt[0])), float(motion.v(tt[0])), float(motion.acc(tt[0]))
    q = np.zeros(m.n)
    if q0 is not None:
        q = np.array(q0, float)
        if q.shape != (m.n,) or not np.all(np.isfinite(q)):
            raise InputError(f"q0 must be {m.n} finite displacements (mm); got shape {q.shape}")
    elif u0 != 0.0:
        r = newton(m, q, u0 / umax, opts)
        if r.status is not Status.CONVERGED:
            raise DynamicError(f"no equilibrium at the motion's start u = {u0:g} mm: {r.status.value}")
        q = r.u
    ev = m.evaluate(q, u0 / umax)
    from .solvers import factorize
    if v0 is not None:
        v = np.array(v0, float)
        if v.shape != (m.n,) or not np.all(np.isfinite(v)):
            raise InputError(f"v0 must be {m.n} finite velocities (mm/s); got shape {v.shape}")
    else:
        v = -factorize(ev.K)(ev.dsdl) * (ud0 / umax) if ud0 != 0.0 else np.zeros(m.n)
    X = m.positions(q, u0 / umax)
    xd = S.full_velocity(v, ud0)
    fb, _, _ = S.damping_forces(X, xd, False)
    rhs = mqu * udd0 + alpha * (Mqq @ v + mqu * ud0) + S.to_free(fb) + ev.s
    a = -factorize(Mqq.tocsr())(rhs)

    def reaction(ev, fb, v, a, ud, udd):
        return (ev.R + float(S.ub @ fb) + alpha * (float(mqu @ v) + muu * ud) + float(mqu @ a) + muu * udd)

    def damp_full(xd, fb):
        return alpha * (M.full @ xd) + fb

    state = dict(q=q, v=v, a=a, t=float(tt[0]), u=u0, R=reaction(ev, fb, v, a, ud0, udd0), X=X,
                 Fd=damp_full(xd, fb), Fe=S.family_force(X), W=0.0, Dd=0.0, De=0.0,
                 Ve=_elastic_diss_energy(S, X))

    def record(i, ev, X, xd):
        out["R"][i] = state["R"]
        out["W"][i], out["Dd"][i], out["De"][i] = state["W"], state["Dd"], state["De"]
        out["T"][i] = M.kinetic(xd)
        out["V"][i] = S.stored(ev.split, X)
        if has_xy:
            out["xy"][i] = m.main_positions(X)
        out["q"][i], out["v"][i] = state["q"], state["v"]
        for k, val in ev.split.items():
            split.setdefault(k, np.zeros(nrow))[i] = val

    record(0, ev, X, xd)
    log = []
    states = []                                  # per step (t, h, λ, u̇, ü, q, q̇, q̈), for sensitivities
    row_end = [-1]                               # index in ``states`` of the step that ends each row
    status, message, done = DynStatus.COMPLETED, "", 1

    def one_step(h, depth=0, last=True):
        """Advance ``state`` by h (bisecting on failure); returns the last evaluation and ẋ (with a model
        of history families the evaluation after their update only when ``last``: a row is recorded)."""
        t1 = state["t"] + h
        u1, ud1, udd1 = float(motion.u(t1)), float(motion.v(t1)), float(motion.acc(t1))
        lam1 = u1 / umax
        qn, vn, an = state["q"], state["v"], state["a"]
        for i in S.diss:
            m.families[i].begin_step(state["X"], h)
        c0, c1 = 4.0 / h ** 2, 2.0 / h
        qk = qn + h * vn + 0.5 * h * h * an

        def residual(qk, tangent):
            ak = c0 * (qk - qn - h * vn) - an
            vk = c1 * (qk - qn) - vn
            xd = S.full_velocity(vk, ud1)
            o = S.evaluate(qk, lam1, xd, tangent)
            ev = _Ev(o["R_int"], o["split"], o["s"], o.get("Kdata"))
            fb = o["fb"]
            r = (Mop @ (ak + alpha * vk) + mqu * (udd1 + alpha * ud1) + S.to_free(fb) + ev.s)
            return [ak, vk, o["X"], xd, ev, fb, o.get("Cdata"), o.get("Ddata"), r]

        # Newton with the exact tangent; after a correction the residual is evaluated first (cheap) and
        # the tangent only when another correction is needed
        ok, it, res = False, 0, np.inf
        cur = residual(qk, True)
        for it in range(opts.max_iter + 1):
            ak, vk, X, xd, ev, fb, Cb, Db, r = cur
            res = float(np.max(np.abs(r)))
            if not np.isfinite(res):
                break
            if res <= opts.ftol:
                ok = True
                break
            if it == opts.max_iter:
                break
            if ev.K is None:
                cur = residual(qk, True)
                ak, vk, X, xd, ev, fb, Cb, Db, r = cur
            Jd = (c0 + c1 * alpha) * Mdata + ev.K
            if S.beta:
                Jd = Jd + c1 * Cb + Db
            try:
                dq = _factor(S.matrix(Jd))(r)
            except (RuntimeError, np.linalg.LinAlgError, ValueError):
                break
            qk = qk - dq
            cur = residual(qk, False)
            if np.max(np.abs(dq)) <= opts.xtol * (1.0 + np.max(np.abs(qk))):
                ak, vk, X, xd, ev, fb, Cb, Db, r = cur
                res = float(np.max(np.abs(r)))
                ok = np.isfinite(res)
                it += 1
                break
        if not ok:
            if depth >= 8:
                raise DynamicError(f"time step to t = {t1:.6g} s failed even after cutting it {depth} times "
                                   f"(last max |r| = {res:.3g} N)")
            one_step(h / 2, depth + 1, False)      # begin_step only froze the previous state: redo it halved
            return one_step(h / 2, depth + 1, last)
        Fd = damp_full(xd, fb)
        Fe = S.family_force(X)
        dx = (X - state["X"]).ravel()
        R1 = reaction(ev, fb, vk, ak, ud1, udd1)
        state["W"] += 0.5 * (state["R"] + R1) * (u1 - state["u"])
        state["Dd"] += 0.5 * float((state["Fd"] + Fd) @ dx)
        De_work = 0.5 * float((state["Fe"] + Fe) @ dx)
        for i in S.diss:
            m.families[i].end_step(X)
        Ve = _elastic_diss_energy(S, X)
        state["De"] += De_work - (Ve - state["Ve"])
        state.update(q=qk, v=vk, a=ak, t=t1, u=u1, R=R1, X=X, Fd=Fd, Fe=S.family_force(X) if S.diss else Fe,
                     Ve=Ve)
        log.append(DynamicStep(t1, h, it, res))
        states.append((t1, h, lam1, ud1, udd1, qk, vk, ak))
        if S.diss and last:                        # the energies of the updated state, for the row
            o = S.evaluate(qk, lam1, xd, False)
            ev = _Ev(o["R_int"], o["split"], o["s"], None)
        return ev, X, xd

    try:
        for i in range(1, nrow):
            span = float(tt[i] - tt[i - 1])
            k = substeps if dt is None else max(1, int(np.ceil(span / dt - 1e-9)))
            h = span / k
            for j in range(k):
                ev, X, xd = one_step(h, last=j == k - 1)
            state["t"] = float(tt[i])                     # no drift of the table's times
            record(i, ev, X, xd)
            row_end.append(len(states) - 1)
            done = i + 1
    except DynamicError as exc:
        status, message = DynStatus.NEWTON_FAILED, str(exc)
    return DynamicResult(t_s=tt.copy(), u_mm=motion.u_mm.copy(), R_N=out["R"], work=out["W"], kinetic=out["T"],
                         stored=out["V"], dissipated_damping=out["Dd"], dissipated_effects=out["De"], xy=out["xy"],
                         q=out["q"], v=out["v"], split=split, status=status, message=message, log=log,
                         seconds=time.perf_counter() - t0, n_rows=done, steps=states, row_end=row_end,
                         start=(tt[0], u0, ud0, udd0, q0 is None and v0 is None))


def _elastic_diss_energy(S, X):
    """Stored (elastic) energy of the Prandtl elements among the dissipative families, N·mm."""
    if not S.elastic_diss:
        return 0.0
    terms = S.model.family_terms(X, False, S.elastic_diss)
    return float(sum(t[0].sum() for t in terms))
