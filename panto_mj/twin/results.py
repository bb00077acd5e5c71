"""Results of a quasi-static MuJoCo run: status, options, per-point log, the path, energies per channel."""
from __future__ import annotations

import enum
from dataclasses import dataclass, field

import mujoco
import numpy as np

from ..io.recording import make_recording
from .read import Twin

__all__ = ["SimOptions", "SimError", "SimStatus", "PointLog", "SimResult", "element_energies"]


class SimError(ValueError):
    """Impossible simulation settings; the message says which and what is allowed."""


class SimStatus(enum.Enum):
    """How a quasi-static run ended."""

    SETTLED = "settled"            # every point met the settling criterion
    NOT_SETTLED = "not_settled"    # some point hit max_steps before settling (kept, flagged)
    UNSTABLE = "unstable"          # NaN/inf or runaway motion; the run stopped there


@dataclass(frozen=True)
class SimOptions:
    """Settings of a quasi-static run.

    Parameters
    ----------
    points : int
        Number of load increments; output at λ = k·lam_end/points, k = 1…points.
    lams : sequence of float, optional
        Explicit load factors instead of ``points`` (any order: cycles allowed).
    u_max_mm : float, optional
        Grip travel at λ = 1, mm (default: the twin's metadata, 12 mm for the paper).
    lam_end : float
        Last load factor with ``points``.
    timestep_s : float
        Time step, s.
    tau_s : float
        Per-dof time scale τ, s: armature k·τ², damping 2ζk·τ.
    zeta : float
        Damping ratio of every dof.
    tol_N, tol_rel : float
        Settled when max |static residual| ≤ tol_N + tol_rel·|R| (N; hinge rows
        divided by the link length; R the grip reaction).
    settle_steps : int
        Consecutive steps below tolerance required.
    min_steps, max_steps : int
        Steps per point (retries with heavier damping included): at least / at most.
    anchor_correction : bool
        Move the connect anchors by (1 + t_c/h)²·R·f after every step (removes
        the soft-constraint gap; see the module docstring).
    connect_compliance : float
        Factor (dimensionless, 0 < f ≤ 1) on MuJoCo's inverse-mass estimate
        ``body_invweight0``, hence on the connects' regulariser and on their
        settled gap (1 + t_c/h)²·R·f that the anchor correction absorbs; the
        moved anchor puts the connect's force on a lever off by that gap, an
        error moment the model does not have (1: MuJoCo's own value, 2–5e-4
        of max R on the specimen under a point load along a fiber or at
        α = 60°; 1e-2: ≤ 2e-5; the exact forces remove the rest).  Default
        1e-4 (was 1e-2): a predicted state carries extrapolated anchors, and
        their error, ∝ the gap, is what MuJoCo's residual sees first — with
        the model correction, 20×3 bias extension at α = 30°: starts at
        ~2e-5 N and 157 steps with 1e-2, ~2e-7 N and 32 steps with 1e-4.
    predictor : {'quadratic', 'secant', 'none'}
        Start each point from the quadratic extrapolation in λ of the last
        three settled states (default) or the secant of the last two
        (positions, anchors, R; velocities zeroed), or from the last settled
        state with only the grip target moved.
    constraint_timeconst_s : float
        ``solref`` time constant t_c of the connects, s.
    grip_tol_mm : float
        Settled also needs the grip within grip_tol_mm (mm) of its target.
    tau_max_s : float
        Fallback: a point that stalls (its residual not shrinking
        ``stall_factor``× over ``stall_steps`` steps) or blows up is retried
        from the last settled state with τ ten times larger, up to tau_max_s
        (stiff, tension-dominated lattices need τ ~ h: the steps then lack the
        geometric stiffness of the tensed links); the larger τ is kept, and
        divided by ten again after a point that settles in ≤ relax_steps steps.
    stall_steps, stall_factor, relax_steps :
        See ``tau_max_s``.
    root_armature : float
        Extra armature root_armature·h²·k on dofs whose stiffness k is all in
        tendons (free-root rotations): helps MuJoCo's iterative solve of the
        effective metric, slows the global modes.
    grip_armature : float
        Extra armature grip_armature·h²·kp on the grip slide (kp: servo gain).
    solver_tolerance, solver_iterations :
        MuJoCo's ``opt.tolerance`` (also ends the iterative solve of the
        effective metric M + hD + h²K) and ``opt.iterations``.
    keep_last : bool
        Keep the state after the last step instead of the settled state it
        started from (then one extra forward pass measures it).
    progress : bool
        Print a progress bar on stderr.
    driver : {'adaptive', 'damped'}
        'adaptive' (default): :meth:`~panto_mj.twin.quasistatic.Simulator.relax`,
        damped steps accelerated by Anderson mixing (a quasi-Newton polish on
        the twin's own residual), restarts with heavier damping on stagnation,
        a diagnosis when a point cannot settle.  'damped': the plain damped
        stepping with τ escalation (:meth:`~panto_mj.twin.quasistatic.Simulator.settle`).
    anderson : int
        Steps mixed by the adaptive driver (0: plain damped steps).  On 20×3
        pulled along a 30° fiber (R ≈ 12 N) 8 stagnate near 1e-5 N at
        u = 38 mm; the whole run takes 266 steps with 16, 240 with 24, 242
        with 32 (bias extension at 30°: 6×1 140/127/126, 20×3 209/194/178).
    stability : {'auto', 'always', 'never'}
        Check each settled point's stability with the lowest eigenvalue of
        the tangent of the twin's model at the twin's state (adaptive driver;
        'auto': when the machine pushes, R·u < 0).  The Anderson mixing finds
        equilibria whether stable or not; a negative eigenvalue ends the run
        (UNSTABLE) with the points before it kept.
    anderson_warm : bool
        Start each point's mixing with the secant pairs of the point before
        (the step map's Jacobian changes little between points).
    max_restarts : int
        Restarts (stagnation or divergence) the adaptive driver allows a point.
    exact_forces : bool
        Put right on every step the two forces the compiled twin gets slightly
        wrong (:mod:`panto_mj.twin.exact`): the cosine bending law MuJoCo holds
        as its x⁴ Taylor polynomial, and the moment of the connect force on
        the anchor the anchor correction moved.  Then the settled state is an
        equilibrium of the paper's model (default True).
    geometric_armature : bool
        Adaptive driver: before a point that follows a hard one (more than 4
        steps), add the geometric stiffness of every tensed link turning about
        its hinge, h²·T·ℓ (T its tension N, ℓ its length mm, h the step s), to
        that hinge's armature — the part of the Newton metric a MuJoCo step
        lacks.  Inertia only: the equilibrium is unchanged (20×3 bias
        extension at α = 30°: 194 → 164 steps; default False: the connects'
        physical gaps then settle to ~2e-6 mm instead of < 1e-6 mm).
    model_correction : bool
        Adaptive driver: move the predicted state (not with predictor ``'none'``) onto the
        equilibrium of the model the twin describes (:func:`panto_mj.twin.describe.twin_to_model`:
        its lattice, per-element stiffnesses and laws, the cosine law exact, as the exact forces make
        the twin's) by a few iterations with a factorisation of that model's tangent kept from point
        to point, Anderson-mixed, renewed when they stall
        (:meth:`~panto_mj.twin.predict.Predicting.correct`).  Only the start moves: every point is
        still settled on MuJoCo's own residual, and a settled state must also have its connects
        closed (max gap × the stiffest axial spring ≤ the tolerance).  Used where it pays: the first
        and third points are started without it, and every point started without it decides for
        the next (more than 3 MuJoCo steps, 5 where the stability is checked: correct the next;
        ``quasistatic.CORRECTION_WORTH_STEPS``); skipped at a point whose predicted state is already
        closer to the model's equilibrium than MuJoCo's residual at the last corrected start was
        (the extrapolated anchors of the soft connects leave a floor there).  Default True: on 20×3
        bias extension at α = 30° 194 → 34 MuJoCo steps; ``PointLog.corrected`` says where it was used.
    twin_dynamics : bool
        Use the τ and ζ the twin was generated with (its metadata; e.g. chosen
        from its spectrum by ``Dynamics(rule='spectrum')``) instead of
        ``tau_s`` and ``zeta``: the compiled constants are then current and no
        ``mj_setConst`` is needed (seconds on large twins).
    """

    points: int = 20
    lams: tuple | None = None
    u_max_mm: float | None = None
    lam_end: float = 1.0
    timestep_s: float = 1.0
    tau_s: float = 3e-5
    zeta: float = 1.0
    tol_N: float = 1e-6
    tol_rel: float = 1e-7
    settle_steps: int = 1
    min_steps: int = 1
    max_steps: int = 500
    anchor_correction: bool = True
    connect_compliance: float = 1e-4
    predictor: str = "quadratic"
    constraint_timeconst_s: float = 1e-6
    solver_tolerance: float = 1e-10
    solver_iterations: int = 200
    tau_max_s: float = 10.0
    relax_steps: int = 6
    stall_steps: int = 25
    stall_factor: float = 10.0
    root_armature: float = 0.1
    grip_armature: float = 0.0
    grip_tol_mm: float = 1e-6
    keep_last: bool = False
    progress: bool = False
    twin_dynamics: bool = False
    exact_forces: bool = True
    driver: str = "adaptive"
    anderson: int = 24
    max_restarts: int = 8
    anderson_warm: bool = True
    stability: str = "auto"
    geometric_armature: bool = False
    model_correction: bool = True

    def __post_init__(self):
        if not (np.isfinite(self.connect_compliance) and 0 < self.connect_compliance <= 1):
            raise SimError(f"connect_compliance = {self.connect_compliance!r}: expected a factor 0 < f ≤ 1 "
                           f"on MuJoCo's inverse-mass estimate (default 1e-2; 1 keeps MuJoCo's own)")
        if self.stability not in ("auto", "always", "never"):
            raise SimError(f"stability = {self.stability!r}: use 'auto', 'always' or 'never'")
        if self.driver not in ("adaptive", "damped"):
            raise SimError(f"driver = {self.driver!r}: use 'adaptive' or 'damped'")
        if not (isinstance(self.anderson, (int, np.integer)) and self.anderson >= 0):
            raise SimError(f"anderson = {self.anderson!r}: the number of mixed steps must be an integer ≥ 0")
        if self.predictor not in ("quadratic", "secant", "none"):
            raise SimError(f"predictor = {self.predictor!r}: use 'quadratic', 'secant' or 'none'")
        for k in ("timestep_s", "tau_s", "tol_N", "tau_max_s", "grip_tol_mm"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v > 0):
                raise SimError(f"{k} = {v!r}: must be a finite number > 0")
        if self.lams is None and not (isinstance(self.points, (int, np.integer)) and self.points >= 1):
            raise SimError(f"points = {self.points!r}: need an integer ≥ 1")
        if self.lams is not None and (len(self.lams) == 0 or not np.all(np.isfinite(self.lams))):
            raise SimError("lams: need at least one finite load factor")
        if self.max_steps < max(1, self.min_steps):
            raise SimError(f"max_steps = {self.max_steps} must be ≥ min_steps = {self.min_steps} ≥ 1")
        if self.u_max_mm is not None and not (np.isfinite(self.u_max_mm) and self.u_max_mm != 0):
            raise SimError(f"u_max_mm = {self.u_max_mm!r}: the grip travel must be finite and non-zero (mm)")

    def grid(self) -> np.ndarray:
        """The load factors of the output points."""
        if self.lams is not None:
            return np.asarray(self.lams, float)
        return np.linspace(0.0, self.lam_end, self.points + 1)[1:]


@dataclass
class PointLog:
    """One output point.

    Attributes: ``lam`` load factor; ``u_mm`` measured grip travel, mm;
    ``steps`` MuJoCo steps spent (retries included); ``residual_N`` the
    settling criterion at the end (max static force residual, N); ``gap_mm``
    largest distance between copies of a shared point, mm; ``settled``;
    ``tau_s`` the per-dof time scale used, s (at the end of the point).
    With the adaptive driver also: ``outcome`` ('settled', 'stalled',
    'max_steps', 'unstable'), ``first_residual_N`` the residual of the
    predicted state, N; ``restarts`` (stagnation or divergence: Anderson
    history reset from the best state, τ × 10), ``mixed`` steps taken from an
    Anderson-mixed state, ``tau_start_s`` τ at the start of the point, s;
    ``corrected`` whether the start was moved onto the equilibrium of the twin's model
    (``SimOptions.model_correction``).
    """

    lam: float
    u_mm: float
    steps: int
    residual_N: float
    gap_mm: float
    settled: bool
    tau_s: float = float("nan")
    outcome: str = ""
    first_residual_N: float = float("nan")
    restarts: int = 0
    mixed: int = 0
    tau_start_s: float = float("nan")
    corrected: bool = False


@dataclass
class SimResult:
    """A quasi-static MuJoCo run, one entry per output point.

    Attributes
    ----------
    lam : (n,) load factors.
    u_mm : (n,) measured grip travel, mm.
    R : (n,) reaction on the right grip along x, N (positive in tension).
    Ea, Eb, Es : (n,) axial, bending and shear energy, N·mm.
    X : (n, n_points, 2) positions of every model point, mm (main nodes first).
    gap_mm : (n,) largest distance between copies of a shared point, mm.
    log : list of :class:`PointLog`.
    status : :class:`SimStatus`; ``message`` says why.
    steps : total MuJoCo steps; ``wall_s`` wall time of the stepping, s.
    """

    lam: np.ndarray
    u_mm: np.ndarray
    R: np.ndarray
    Ea: np.ndarray
    Eb: np.ndarray
    Es: np.ndarray
    X: np.ndarray
    gap_mm: np.ndarray
    log: list
    status: SimStatus
    message: str
    steps: int
    wall_s: float
    twin: Twin = field(repr=False, default=None)
    options: SimOptions = field(repr=False, default=None)

    @property
    def ok(self) -> bool:
        return self.status is SimStatus.SETTLED

    @property
    def main_xy(self) -> np.ndarray:
        """(n, n_main, 2) main-node positions, mm, in the shared numbering."""
        return self.X[:, : self.twin.lattice.n_main]

    def to_recording(self, description: str = ""):
        """A :class:`panto_mj.io.recording.Recording` with energy columns Ea_Nmm, Eb_Nmm, Es_Nmm."""
        from .read import twin_test
        test = twin_test(self.twin)
        k = np.isfinite(self.u_mm)    # a run stopped at an instability: the points measured before it
        return make_recording(test.lattice(self.twin.lattice).with_grips("both"), self.u_mm[k], self.R[k],
                              xy=self.main_xy[k], test=test,
                              description=description or "MuJoCo quasi-static simulation (panto_mj)",
                              extra_columns={"Ea_Nmm": self.Ea[k], "Eb_Nmm": self.Eb[k], "Es_Nmm": self.Es[k]})


def element_energies(tw: Twin, d: mujoco.MjData) -> dict:
    """Energy per channel ('a', 'b', 's', …) from the twin's springs at the state in ``d``, N·mm.

    Needs ``d`` after position stages (``mj_fwdPosition``) so tendon lengths are current.
    """
    m = tw.m
    out = {}
    for kind, (jid, tid) in _spring_index(tw).items():
        e = 0.0
        if len(jid):
            x = d.qpos[m.jnt_qposadr[jid]] - m.qpos_spring[m.jnt_qposadr[jid]]
            k1, k2, k3 = m.jnt_stiffness[jid], m.jnt_stiffnesspoly[jid, 0], m.jnt_stiffnesspoly[jid, 1]
            e += float(np.sum(x * x * (k1 / 2 + x * (k2 / 3 + x * k3 / 4))))
        if len(tid):
            x = d.ten_length[tid] - m.tendon_lengthspring[tid, 0]
            k1, k2, k3 = m.tendon_stiffness[tid], m.tendon_stiffnesspoly[tid, 0], m.tendon_stiffnesspoly[tid, 1]
            e += float(np.sum(x * x * (k1 / 2 + x * (k2 / 3 + x * k3 / 4))))
        out[kind] = e
    return out


def _spring_index(tw: Twin) -> dict:
    if getattr(tw, "_springs", None) is None:
        kinds = {}
        for f in tw.meta["families"]:
            j, t = kinds.setdefault(f["kind"], ([], []))
            for e in range(f["n"]):
                typ, i = tw.elements[(f["index"], e)]
                (j if typ == "joint" else t).append(i)
        tw._springs = {k: (np.array(j, int), np.array(t, int)) for k, (j, t) in kinds.items()}
    return tw._springs


