"""Identification of a, b, s (and effect parameters) from recordings — seed paper §3.

The paper's path, as a procedure:

1. Eq. 16 estimate at Y = 1700 MPa, ν = 0.4;
2. scale Y (all three stiffnesses by one factor) so that R matches at the
   largest |u| — exact in one solve, since the energy is linear in a, b, s
   and the equilibrium configuration does not change under a common scale;
3. weighted least squares (Eq. 17 generalised to every channel present:
   force, and node positions when recorded) on log-parameters with bounds.

Optimiser: SciPy's ``least_squares`` (trust-region reflective).  We looked
at ``mujoco.minimize.least_squares`` (Levenberg–Marquardt with box bounds,
batched finite differences) and the ``mujoco.sysid`` toolbox; sysid targets
trajectories of a MuJoCo model's own dynamics and parameters of its MJCF,
which suits the MuJoCo forward model but not the reference solver, and
``mujoco.minimize`` adds nothing SciPy lacks for a 3–6 parameter problem
while SciPy returns the Jacobian we need for standard errors and lets us
supply our own Jacobian.  With the reference solver that Jacobian is the
forward sensitivity of the converged solution (:meth:`Forward.jacobian`:
one factorisation of the tangent per point, no solve per parameter);
forward models without it (the MuJoCo twin) get a warm-started
finite-difference Jacobian (1–2 Newton loops per point instead of a full
path).

The elastic model is path-independent: loading, unloading and holds in u(t)
are predicted identically at equal u.  Rate and history effects enter
through :mod:`panto_mj.model.effects` and the same fitting code.
"""
from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from ..errors import InputError, NumericalWarnings
from ..model.estimates import eq16
from .forward import Forward, ForwardError
from .identifiability import identifiability_flags
from .precision import single_precision as _single_precision
from .advice import advise
from .specs import recording_specs
from ..solve.sensitivity import SensitivityError
from ..model.params import ModelSpec

__all__ = ["FitStatus", "FitResult", "fit", "Channel"]

CHANNELS = ("force", "positions")
BROYDEN_EVERY = 4    # a dynamic fit without sensitivities: a full finite-difference Jacobian every 4th call


def _solve_errors():
    from ..solve.history import HistoryError
    return (ForwardError, HistoryError)


SOLVE_ERRORS = _solve_errors()


class FitStatus(enum.Enum):
    CONVERGED = "converged"
    MAX_EVALUATIONS = "max_evaluations"
    FORWARD_FAILED = "forward_failed"


@dataclass
class Channel:
    """The data of one channel of one recording, flattened, with its σ."""

    name: str          # 'R_N' or 'xy_mm'
    rec: int           # index of the recording
    data: np.ndarray   # finite samples, N or mm
    where: tuple       # indices into the prediction array
    sigma: float       # one standard deviation, N or mm
    estimated: bool    # σ estimated from the fit's residuals (not given)


@dataclass
class FitResult:
    """Outcome of :func:`fit`.

    ``params`` and ``stderr`` are dicts name → value in the units of
    ``units``; ``corr`` the correlation matrix of the fitted parameters
    (order ``names``); ``rms`` the residual RMS per channel (N, mm);
    ``chi2_dof`` is None when a σ had to be estimated; ``n_solves`` counts
    forward solves (one per recording per call), ``n_sensitivities`` forward
    sensitivity passes (:meth:`panto_mj.identify.forward.Forward.jacobian`, no solve).
    """

    params: dict
    stderr: dict
    units: dict
    names: list
    corr: np.ndarray
    rms: dict
    chi2: float
    dof: int
    chi2_dof: float | None
    sigma: dict
    sigma_estimated: bool
    n_solves: int
    seconds: float
    status: FitStatus
    message: str
    stages: dict = field(default_factory=dict)
    log: list = field(default_factory=list)
    predictions: list = field(default_factory=list, repr=False)
    channels: list = field(default_factory=list, repr=False)
    spec: ModelSpec = field(default=None, repr=False)
    residuals: np.ndarray = field(default=None, repr=False)
    n_sensitivities: int = 0
    specs: list = field(default_factory=list, repr=False)   # one ModelSpec per recording
    single: list = field(default_factory=list, repr=False)  # per recording: its own SE and correlations
    jacobian: np.ndarray = field(default=None, repr=False)   # whitened ∂r/∂x at the solution (x: log-params)
    identifiability: dict = field(default_factory=dict)       # flagged parameters (identifiability.py)
    numerical_warnings: dict = field(default_factory=dict)    # floating-point warnings counted, by kind
    channel_sigma: list = field(default_factory=list, repr=False)  # σ used per entry of ``channels`` (N or mm)
    intervals: dict = field(default_factory=dict)             # profile-likelihood intervals (identify.profile)

    def per_recording(self) -> list:
        """Per recording: test label, residual RMS per channel (N, mm) and number of samples used."""
        out = []
        for i, sp in enumerate(self.specs):
            row = {"test": sp.test.label(), "specimen": sp.lattice.spec(), "rms": {}, "n": {}}
            for c in self.channels:
                if c.rec == i:
                    r = _pred_values(c, self.predictions[i]) - c.data
                    row["rms"][c.name] = float(np.sqrt(np.mean(r * r)))
                    row["n"][c.name] = int(len(c.data))
            out.append(row)
        return out

    def information_json(self) -> dict | None:
        """Fisher information of the free parameters (:func:`panto_mj.identify.information.information_of`)."""
        from .information import information_of
        return information_of(self)

    def to_json(self) -> dict:
        return {
            "format": "panto-fit/1",
            "status": self.status.value, "message": self.message,
            "params": self.params, "stderr": self.stderr, "units": self.units,
            "correlation": {"names": self.names, "matrix": np.round(self.corr, 6).tolist()},
            "rms": self.rms, "chi2": self.chi2, "dof": self.dof, "chi2_dof": self.chi2_dof,
            "sigma": self.sigma, "sigma_estimated": self.sigma_estimated,
            "n_forward_solves": self.n_solves, "n_sensitivity_passes": self.n_sensitivities,
            "seconds": round(self.seconds, 3),
            "identifiability": self.identifiability,
            "numerical_warnings": self.numerical_warnings,
            "not_identified": sorted(self.identifiability),
            **({"intervals": self.intervals} if self.intervals else {}),
            "information": self.information_json(),
            "stages": self.stages, "effects": [e.name for e in self.spec.effects],
            "note": ("dynamic model: mass (specimen.mass) and damping alpha, beta, integrated along u(t)"
                     if getattr(self.spec, "dynamics", None) is not None else
                     "elastic model: path-independent, loading/unloading/holds are predicted alike"
                     if not self.spec.stateful else "history/rate-dependent model solved along u(t)"),
            "iterations": self.log,
            "per_recording": [
                {**row, **({} if sg is None else {"stderr_alone": sg["stderr"],
                                                   "correlation_alone": np.round(sg["corr"], 6).tolist()})}
                for row, sg in zip(self.per_recording(), self.single or [None] * len(self.specs))],
        }


def _channels(recs, use):
    out = []
    for i, rec in enumerate(recs):
        if "force" in use:
            m = np.isfinite(rec.R_N)
            if m.any():
                out.append(Channel("R_N", i, rec.R_N[m], (np.flatnonzero(m),), rec.sigma.get("R_N", np.nan),
                                   "R_N" not in rec.sigma))
        if "positions" in use and rec.xy is not None:
            nodes = np.array(rec.tracked_nodes, int) - 1
            sub = rec.xy[:, nodes, :]
            m = np.isfinite(sub)
            if m.any():
                s, k, c = np.nonzero(m)
                out.append(Channel("xy_mm", i, sub[m], (s, nodes[k], c), rec.sigma.get("xy_mm", np.nan),
                                   "xy_mm" not in rec.sigma))
    return out


def _pred_values(ch, pred):
    arr = pred.R if ch.name == "R_N" else pred.xy
    return arr[ch.where]


def _sens_values(ch, sens):
    """Rows (len(ch.data), k) of a Sensitivity for a channel's samples (N or mm per unit of θ)."""
    arr = sens.R if ch.name == "R_N" else sens.xy
    return arr[ch.where]


def fit(recordings, spec: ModelSpec | None = None, *, channels=CHANNELS, start: dict | None = None,
        young_MPa: float = 1700.0, poisson: float = 0.4, max_nfev: int = 60, progress=None,
        forward=Forward, exact_final_jacobian: bool = True) -> FitResult:
    """Fit the parameters of ``spec`` to one or more recordings of one specimen.

    Parameters
    ----------
    recordings : list of Recording
        Same specimen; each channel present is used (see ``channels``).
    spec : ModelSpec, optional
        Model to fit (base a, b, s by default; effects add parameters).
    channels : iterable of {'force', 'positions'}
        Channels to use.
    start : dict, optional
        Starting values (skips the Eq. 16 / Y-scaling stages for given keys).
    young_MPa, poisson : float
        Material for the Eq. 16 start (MPa, –).
    max_nfev : int
        Largest number of least-squares iterations.
    progress : callable, optional
        ``progress(text)`` called once per function evaluation.
    forward : class
        Forward model, ``forward(recording, spec)`` with ``predict(theta, warm)``:
        :class:`panto_mj.identify.forward.Forward` (the reference solver, default) or
        the MuJoCo twin's (:mod:`panto_mj.identify.mujoco_forward`).  When its
        instances have ``analytic_jacobian`` true, the Jacobian comes from
        ``jacobian(theta, names, base)`` (sensitivities, no solve per
        parameter); otherwise, or when that raises SensitivityError, from
        finite differences of warm-started solves.
    exact_final_jacobian : bool
        A dynamic fit without sensitivities updates its Jacobian by Broyden's rule between full
        finite-difference ones; the Jacobian at the solution (standard errors) is a full one unless
        this is False (a screening fit that only ranks candidates by χ²).

    Notes
    -----
    Floating-point warnings of the forward solves (a trial step at an extreme
    parameter may overflow before the solver reports the failure) are counted,
    not printed: ``FitResult.numerical_warnings`` (kind → count).
    """
    with NumericalWarnings() as nw:
        res = _fit(recordings, spec, channels=channels, start=start, young_MPa=young_MPa, poisson=poisson,
                   max_nfev=max_nfev, progress=progress, forward=forward, exact_final_jacobian=exact_final_jacobian)
    res.numerical_warnings = dict(nw.counts)
    return res


def _fit(recordings, spec: ModelSpec | None = None, *, channels=CHANNELS, start: dict | None = None,
        young_MPa: float = 1700.0, poisson: float = 0.4, max_nfev: int = 60, progress=None,
        forward=Forward, exact_final_jacobian: bool = True) -> FitResult:
    """:func:`fit` without the warning count (same parameters)."""
    t0 = time.perf_counter()
    recs = list(recordings)
    if not recs:
        raise InputError("no recording to fit")
    lat = recs[0].lattice
    bad = set(channels) - set(CHANNELS)
    if bad:
        raise InputError(f"unknown channel(s) {sorted(bad)}: use {', '.join(CHANNELS)}")
    spec, specs = recording_specs(recs, spec)
    chans = _channels(recs, set(channels))
    if not chans:
        raise InputError("the recordings hold no finite samples in the channels asked for "
                         f"({', '.join(channels)})")
    fwds = [forward_for(forward, r, sp) for r, sp in zip(recs, specs)]
    use_sens = all(getattr(f, "analytic_jacobian", False) for f in fwds)
    counter = {"solves": 0, "sensitivities": 0}
    stages = {}

    def predict_all(theta, warm=None):
        counter["solves"] += len(fwds)
        return [f.predict(theta, None if warm is None else w) for f, w in zip(fwds, warm or [None] * len(fwds))]

    # --- stages 1-2: Eq. 16, then one common scale so R matches at the largest |u|
    theta = {p.name: _default(p) for p in spec.free_params}
    k16 = eq16(young_MPa, poisson, lat)
    theta.update({"a": k16.a, "b": k16.b, "s": k16.s})
    stages["eq16"] = {"young_MPa": young_MPa, "a": k16.a, "b": k16.b, "s": k16.s}
    theta.update({k: v for k, v in (start or {}).items()})
    theta = {k: v for k, v in theta.items() if k not in spec.fixed}
    if {"a", "b", "s"} <= set(theta) and not (start and {"a", "b", "s"} <= set(start)):
        scale = _y_scale(recs, predict_all(theta))
        if scale is not None:
            for k in ("a", "b", "s"):
                theta[k] *= scale
            stages["y_scaled"] = {"young_MPa": young_MPa * scale, "a": theta["a"], "b": theta["b"],
                                  "s": theta["s"]}

    free = spec.free_params
    for p in free:
        theta[p.name] = float(np.clip(theta[p.name], p.lower * 1.0001, p.upper * 0.9999))
    x0 = np.array([p.to_x(theta[p.name]) for p in free])
    lo = np.array([p.to_x(p.lower) for p in free])
    hi = np.array([p.to_x(p.upper) for p in free])
    sig = {id(c): (c.sigma if np.isfinite(c.sigma) else _sigma_guess(c)) for c in chans}
    cache = {}
    log = []

    def th_of(x):
        return {p.name: p.from_x(v) for p, v in zip(free, x)}

    def resid(x, preds):
        return np.concatenate([(_pred_values(c, preds[c.rec]) - c.data) / sig[id(c)] for c in chans])

    n_res = sum(len(c.data) for c in chans)

    def fun(x):
        key = x.tobytes()
        if key not in cache:
            try:
                preds = predict_all(th_of(x), cache.get("last"))
            except SOLVE_ERRORS:
                # no equilibrium there (e.g. a kink law at an extreme stiffness ratio): a large cost
                # makes the trust region step back; the point is logged
                log.append({"params": th_of(x), "cost": None, "note": "forward solve failed"})
                return np.full(n_res, 1e4)
            cache.clear()
            cache[key] = preds
            cache["last"] = preds
        r = resid(x, cache[key])
        log.append({"params": th_of(x), "cost": float(0.5 * r @ r)})
        if progress:
            progress(f"eval {len(log)}: cost {0.5 * r @ r:.6g}  " +
                     ", ".join(f"{k}={v:.5g}" for k, v in th_of(x).items()))
        return r

    names = [p.name for p in free]

    def jac_sens(x, base):
        """∂r/∂x from the forward sensitivities: dr/dθ (per channel, /σ) times dθ/dx (θ for log-parameters)."""
        th = th_of(x)
        sens = [_jacobian_of(f, th, names, b) for f, b in zip(fwds, base)]
        counter["sensitivities"] += len(fwds)
        dth_dx = np.array([th[p.name] if p.log else 1.0 for p in free])
        J = np.concatenate([_sens_values(c, sens[c.rec]) / sig[id(c)] for c in chans]) * dth_dx
        if not np.all(np.isfinite(J)):
            raise SensitivityError("non-finite sensitivities")
        return J

    # a dynamic forward model without sensitivities for these parameters (history effects, effect
    # parameters) costs a whole time integration per finite-difference column: between full
    # finite-difference Jacobians (every BROYDEN_EVERY-th call) the Jacobian is updated from the
    # residuals the optimiser has already computed (Broyden's rank-one update: no solve); the
    # Jacobian at the solution (standard errors) is always a full one
    dynamic = any(getattr(f, "dynamic", False) for f in fwds)
    broyden = {"J": None, "x": None, "r": None, "calls": 0, "final": False}

    def jac(x, final=False):
        key = x.tobytes()
        base = cache.get(key) or predict_all(th_of(x))
        if use_sens:
            try:
                return jac_sens(x, base)
            except SensitivityError as exc:
                log.append({"params": th_of(x), "cost": None,
                            "note": f"sensitivities failed ({exc}); finite-difference Jacobian"})
        r0 = resid(x, base)
        b = broyden
        if dynamic and not final and b["J"] is not None and b["calls"] % BROYDEN_EVERY:
            b["calls"] += 1
            dx = x - b["x"]
            if dx @ dx > 0:
                b["J"] = b["J"] + np.outer((r0 - b["r"]) - b["J"] @ dx, dx) / float(dx @ dx)
            b["x"], b["r"] = x.copy(), r0
            return b["J"].copy()
        J = np.empty((len(r0), len(x)))
        warm = base
        for j in range(len(x)):
            h = 1e-4 * max(1.0, abs(x[j]))     # well above the solver tolerance's noise
            for sgn in (1.0, -1.0):            # backward difference where the forward one fails
                xp = x.copy()
                xp[j] += sgn * h
                try:
                    J[:, j] = sgn * (resid(xp, predict_all(th_of(xp), warm)) - r0) / h
                    break
                except SOLVE_ERRORS:
                    J[:, j] = 0.0
        if dynamic:
            b.update(J=J.copy(), x=x.copy(), r=r0, calls=b["calls"] + 1)
        return J

    status, message = FitStatus.CONVERGED, ""
    try:
        for rnd in range(2):                      # second round only when a σ had to be estimated
            sol = least_squares(fun, x0, jac=jac, bounds=(lo, hi), method="trf", x_scale=1.0,
                                ftol=1e-8, xtol=1e-8, gtol=1e-10, max_nfev=max_nfev)
            x0 = sol.x
            est = [c for c in chans if c.estimated]
            if not est or rnd == 1:
                break
            preds = cache.get(sol.x.tobytes()) or predict_all(th_of(sol.x))
            for c in est:
                r = _pred_values(c, preds[c.rec]) - c.data
                sig[id(c)] = max(float(np.sqrt(np.mean(r * r))), 1e-12)
            if len(chans) == 1:
                break                             # one channel: its σ only scales the objective, same minimiser
        if sol.status == 0:
            status, message = FitStatus.MAX_EVALUATIONS, f"stopped after {sol.nfev} evaluations"
        else:
            message = sol.message
    except SOLVE_ERRORS as exc:
        raise ForwardError(f"fit failed: {exc}") from exc

    x = sol.x
    preds = cache.get(x.tobytes()) or predict_all(th_of(x))
    r = resid(x, preds)
    J = jac(x, final=exact_final_jacobian)
    if dynamic and not exact_final_jacobian and broyden["J"] is not None:
        stages["final_jacobian"] = "Broyden update (standard errors approximate)"
    n, p = len(r), len(x)
    dof = max(n - p, 1)
    chi2 = float(r @ r)
    estimated = any(c.estimated for c in chans)
    cov = np.linalg.pinv(J.T @ J)
    if estimated:
        cov *= chi2 / dof
    sd = np.sqrt(np.clip(np.diag(cov), 0, None))
    corr = cov / np.outer(sd, sd) if np.all(sd > 0) else np.full_like(cov, np.nan)
    th = th_of(x)
    stderr = {q.name: (th[q.name] * s if q.log else s) for q, s in zip(free, sd)}
    single = _single_precision(J, r, chans, len(recs), free, th, estimated)
    rms = {}
    for name in ("R_N", "xy_mm"):
        res_c = [(_pred_values(c, preds[c.rec]) - c.data) for c in chans if c.name == name]
        if res_c:
            allr = np.concatenate(res_c)
            rms[name] = float(np.sqrt(np.mean(allr * allr)))
    flags = identifiability_flags(free, x, lo, hi, th, stderr, [q.name for q in free], corr)
    flags = advise(flags, recs, chans, free, J, th, [sig[id(c)] for c in chans], chi2 / dof if estimated else 1.0)
    sigma_used = {}
    for c in chans:
        sigma_used.setdefault(c.name, sig[id(c)])
    return FitResult(
        params={**th, **spec.fixed}, stderr=stderr, units={q.name: q.unit for q in spec.params},
        names=[q.name for q in free], corr=corr, rms=rms, chi2=chi2, dof=dof,
        chi2_dof=None if estimated else chi2 / dof, sigma=sigma_used, sigma_estimated=estimated,
        n_solves=counter["solves"], seconds=time.perf_counter() - t0, status=status, message=message,
        stages=stages, log=log, predictions=preds, channels=chans, spec=spec, residuals=r,
        n_sensitivities=counter["sensitivities"], specs=specs, single=single, jacobian=J,
        identifiability=flags, channel_sigma=[sig[id(c)] for c in chans])


def _jacobian_of(fwd, theta, names, base):
    """``fwd.jacobian`` for the names its spec has; zero columns for the others (e.g. alpha, beta of a
    joint fit for a quasi-static recording, whose prediction does not depend on them)."""
    known = {p.name for p in fwd.spec.params}
    own = [nm for nm in names if nm in known]
    if len(own) == len(names):
        return fwd.jacobian(theta, names, base)
    sub = fwd.jacobian({k: v for k, v in theta.items() if k in known}, own, base)
    R = np.zeros(sub.R.shape[:-1] + (len(names),))
    xy = np.zeros(sub.xy.shape[:-1] + (len(names),))
    for j, nm in enumerate(own):
        R[..., names.index(nm)] = sub.R[..., j]
        xy[..., names.index(nm)] = sub.xy[..., j]
    return type(sub)(list(names), R, xy, None)


def forward_for(forward, rec, spec):
    """The forward model of one recording.

    For a spec with mass (a dynamic recording) a quasi-static reference forward model (``Forward`` or a
    subclass that keeps its ``predict``, e.g. discovery's coarse-grid one) is replaced by the dynamic reference one; another forward
    model must say it predicts dynamics (class attribute ``dynamic = True``), else it is refused.
    """
    if getattr(spec, "dynamics", None) is None or getattr(forward, "dynamic", False):
        return forward(rec, spec)
    if isinstance(forward, type) and issubclass(forward, Forward) and forward.predict is Forward.predict:
        from .dynamic_forward import DynamicForward
        return DynamicForward(rec, spec)
    raise InputError(f"{getattr(rec, 'path', None) or 'a recording'} is dynamic (specimen.mass) but the forward "
                     f"model {getattr(forward, '__name__', forward)!r} predicts quasi-static tests; use the "
                     "reference model (panto-mj fit --model reference)")


def _default(p):
    if p.start is not None:
        return float(p.start)
    return float(np.sqrt(p.lower * p.upper)) if p.log else 0.5 * (p.lower + p.upper)


def _sigma_guess(c):
    scale = float(np.max(np.abs(c.data))) if len(c.data) else 1.0
    return max(0.01 * scale, 1e-9) if c.name == "R_N" else 0.05


def _y_scale(recs, preds):
    """Least-squares common factor on R over the samples within 5 % of the largest |u|."""
    num = den = 0.0
    for rec, pr in zip(recs, preds):
        u = np.abs(rec.u_mm)
        m = (u >= 0.95 * u.max()) & np.isfinite(rec.R_N)
        num += float(np.sum(rec.R_N[m] * pr.R[m]))
        den += float(np.sum(pr.R[m] ** 2))
    if den <= 0 or num <= 0:
        return None
    return num / den
