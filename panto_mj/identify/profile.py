"""Profile-likelihood intervals of fitted parameters (Raue et al. 2009, Bioinformatics 25:1923).

For each free parameter θ_i of a fit, the profile is

    PL(θ_i) = min over the other parameters of χ²(θ),

computed in the fit's own coordinates (log θ where the :class:`ParamSpec` says
log, θ otherwise), stepping away from the estimate on each side and
warm-starting every minimisation from the previous point of the profile (its
equilibria and, through :meth:`Forward.jacobian`, their first-order
extrapolation).  The interval at level q is the set where the statistic

* σ known (every channel's σ given in the recordings):
  Δ = PL − χ²_min ≤ χ²₁(q) (1.000 at 68.27 %, i.e. ±1 SE for a linear model; 3.841 at 95 %);
* σ estimated (some channel's σ taken from the fit's residuals): the
  likelihood-ratio test with σ profiled out, calibrated exactly for a
  Gaussian linear model: Δ = (PL − χ²_min) / (χ²_min / (n − p)) ≤ F(1, n − p; q)
  — the scaled profile against the F quantile (= t²_{n−p}); the σ ratios
  between several estimated channels are held at the fit's.

A side where the profile does not reach the threshold before the
parameter's bound is *open*: the interval is a one-sided bound, said as
"a ≥ 4.1 N/mm", never as a value at the bound.  For a linear model the
profile is exactly quadratic and the intervals are the linearised
x̂ ± z·SE (tests/test_profile.py checks it).

Each (parameter, side) is one task for :mod:`panto_mj.parallel` (the
executor of the caller), so the sides of all parameters run in parallel.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy import stats
from scipy.optimize import least_squares

from ..errors import InputError, NumericalWarnings
from .forward import Forward

__all__ = ["Profile", "ProfileResult", "profile_intervals", "thresholds", "LEVELS", "attach_intervals"]

LEVELS = (("68", 0.6826894921370859), ("95", 0.95))
H0_SE = 2.05             # first step, in linearised SE: just past the 95 % crossing of a quadratic profile
REFINE_TOL = 0.01        # relative change of the slope of √Δ below which a crossing is not refined
MAX_STEPS = 40            # profile points per side at most (steps grow where the profile is flat)


def thresholds(sigma_estimated: bool, n: int, p: int) -> dict:
    """Level → threshold on the profile statistic (see the module docstring), and the statistic's name."""
    if sigma_estimated:
        dof = max(n - p, 1)
        return {lv: float(stats.f.ppf(q, 1, dof)) for lv, q in LEVELS}
    return {lv: float(stats.chi2.ppf(q, 1)) for lv, q in LEVELS}


@dataclass
class Profile:
    """The profile of one parameter.

    ``values`` (θ, the parameter's unit) in increasing order, ``delta`` the
    statistic there (–), ``others`` the other parameters' optimal values
    along the profile (dicts, their units); ``interval[level] = [lo, hi]``
    with None for an open side; ``side_status`` per side ('closed', 'open'
    — the bound was reached below the 95 % threshold — or 'failed: …').
    """

    name: str
    unit: str
    log: bool
    estimate: float
    bounds: tuple
    values: np.ndarray
    delta: np.ndarray
    others: list
    interval: dict
    side_status: dict
    n_minimisations: int
    seconds: float

    @property
    def identified(self) -> bool:
        """True when the 95 % interval closes on both sides."""
        lo, hi = self.interval["95"]
        return lo is not None and hi is not None

    def flat_region(self, level: str = "68") -> list:
        """[lo, hi] (None: open) of the values within the ``level`` threshold: what the data allow."""
        return list(self.interval[level])

    def text(self, level: str = "95", digits: int = 3) -> str:
        """'a ≥ 4.1 N/mm', 'a ≤ …', '3.9 ≤ a ≤ 4.4 N/mm' or 'a not bounded by the data' (within its range)."""
        lo, hi = self.interval[level]
        f = f"{{:.{digits}g}}"
        if lo is not None and hi is not None:
            return f"{f.format(lo)} ≤ {self.name} ≤ {f.format(hi)} {self.unit}"
        if lo is not None:
            return f"{self.name} ≥ {f.format(lo)} {self.unit}"
        if hi is not None:
            return f"{self.name} ≤ {f.format(hi)} {self.unit}"
        return (f"{self.name} not bounded by the data within its range "
                f"[{self.bounds[0]:g}, {self.bounds[1]:g}] {self.unit}")

    def note(self) -> str:
        """'' or why a side is open for another reason than reaching the bound (a forward solve failed)."""
        bad = [f"{side} side: {st}" for side, st in self.side_status.items() if st.startswith("failed")]
        return ("profile stopped before the bound (" + "; ".join(bad) + "): that side is unknown, not open") \
            if bad else ""

    def summary(self) -> dict:
        """What to report for this parameter: the estimate only when the 95 % interval closes.

        Otherwise ``estimate`` is None and ``flat_region`` (the 68 % set) is
        reported instead: a fit of a non-identified parameter stops wherever
        the optimiser ran out of slope (often at a bound), and any value in the
        flat region fits as well, so that number is not a measurement.
        """
        out = {"identified": self.identified, "text": self.text("95"), "text_68": self.text("68"),
               "estimate": self.estimate if self.identified else None,
               "flat_region": self.flat_region("68"), "side_status": dict(self.side_status)}
        if self.note():
            out["note"] = self.note()
        if not self.identified:
            out["why"] = ("the 95 % profile interval is open: the data bound " + self.name +
                          " only on one side (or not at all), so the fitted value is where the optimiser "
                          "stopped, not a measurement; the flat region is what the data allow")
        return out

    def to_json(self) -> dict:
        return {"values": self.values.tolist(), "delta": self.delta.tolist(), "estimate": self.estimate,
                "log": self.log, "bounds": list(self.bounds), "interval": self.interval,
                "side_status": self.side_status, "n_minimisations": self.n_minimisations,
                "seconds": round(self.seconds, 3), "others": self.others}


@dataclass
class ProfileResult:
    """Profiles of every free parameter of one fit."""

    profiles: dict
    thresholds: dict
    statistic: str
    sigma_estimated: bool
    chi2_min: float
    n: int
    seconds: float
    executor: str
    lower_minimum: float | None = None      # a χ² below the fit's found along a profile (the fit stopped short)
    numerical_warnings: dict = field(default_factory=dict)

    def intervals(self) -> dict:
        """``{param: {"68": [lo, hi], "95": [lo, hi]}}``, None for an open side (fit.json ``intervals``)."""
        return {k: {lv: list(p.interval[lv]) for lv, _ in LEVELS} for k, p in self.profiles.items()}

    def to_json(self) -> dict:
        return {"statistic": self.statistic, "thresholds": self.thresholds,
                "sigma_estimated": self.sigma_estimated, "chi2_min": self.chi2_min, "n": self.n,
                "seconds": round(self.seconds, 3), "executor": self.executor,
                "lower_minimum": self.lower_minimum,
                "summary": {k: p.summary() for k, p in self.profiles.items()},
                "profiles": {k: p.to_json() for k, p in self.profiles.items()}}


# --------------------------------------------------------------------------------------------- problem
class _Problem:
    """χ² of a fit's recordings as a function of the fit coordinates x, with some coordinates held."""

    def __init__(self, recs, specs, forward, use, sigmas):
        from .fit import _channels
        self.recs, self.specs = recs, specs
        self.free = specs[0].free_params
        self.names = [p.name for p in self.free]
        self.chans = _channels(recs, use)
        if len(self.chans) != len(sigmas):
            raise InputError("the fit's channels do not match the recordings given to the profile "
                             f"({len(self.chans)} channels, {len(sigmas)} σ): pass the recordings that were fitted")
        self.sig = list(sigmas)
        self.fwds = [forward(r, sp) for r, sp in zip(recs, specs)]
        self.analytic = all(getattr(f, "analytic_jacobian", False) for f in self.fwds)
        self.lo = np.array([p.to_x(p.lower) for p in self.free])
        self.hi = np.array([p.to_x(p.upper) for p in self.free])
        self.n = sum(len(c.data) for c in self.chans)
        self.n_solves = 0
        self.ftol = 1e-9        # relative decrease of ½χ² at which a minimisation stops (set from χ²_min)

    def theta(self, x):
        return {p.name: p.from_x(v) for p, v in zip(self.free, x)}

    def predict(self, x, warm=None):
        self.n_solves += len(self.fwds)
        th = self.theta(x)
        return [f.predict(th, None if warm is None else w) for f, w in zip(self.fwds, warm or [None] * len(self.fwds))]

    def resid(self, preds):
        from .fit import _pred_values
        return np.concatenate([(_pred_values(c, preds[c.rec]) - c.data) / s for c, s in zip(self.chans, self.sig)])

    def jac(self, x, preds, cols):
        """∂r/∂x[cols] at x (sensitivities when the forward model has them, else finite differences)."""
        from .fit import SOLVE_ERRORS, _sens_values
        from ..solve.sensitivity import SensitivityError
        th = self.theta(x)
        names = [self.names[j] for j in cols]
        if self.analytic:
            try:
                sens = [f.jacobian(th, names, b) for f, b in zip(self.fwds, preds)]
                d = np.array([th[self.names[j]] if self.free[j].log else 1.0 for j in cols])
                J = np.concatenate([_sens_values(c, sens[c.rec]) / s for c, s in zip(self.chans, self.sig)]) * d
                if np.all(np.isfinite(J)):
                    return J
            except SensitivityError:
                pass
        r0 = self.resid(preds)
        J = np.zeros((len(r0), len(cols)))
        for k, j in enumerate(cols):
            h = 1e-4 * max(1.0, abs(x[j]))
            for sgn in (1.0, -1.0):
                xp = x.copy()
                xp[j] += sgn * h
                try:
                    J[:, k] = sgn * (self.resid(self.predict(xp, preds)) - r0) / h
                    break
                except SOLVE_ERRORS:
                    J[:, k] = 0.0
        return J

    def minimise(self, i, xi, x0, warm):
        """min χ² over the coordinates other than i at x[i] = xi, from x0: (χ², x, predictions)."""
        from .fit import SOLVE_ERRORS
        others = [j for j in range(len(x0)) if j != i]
        x = np.array(x0, float)
        x[i] = xi
        for j in others:
            x[j] = float(np.clip(x[j], self.lo[j] + 1e-9 * abs(self.lo[j]) + 1e-12,
                                 self.hi[j] - 1e-9 * abs(self.hi[j]) - 1e-12))
        state = {"key": None, "preds": warm}

        def full(z):
            xx = x.copy()
            xx[others] = z
            return xx

        def preds_at(z):
            key = z.tobytes()
            if state["key"] != key:
                state["preds"] = self.predict(full(z), state["preds"])
                state["key"] = key
            return state["preds"]

        if not others:
            preds = self.predict(x, warm)
            r = self.resid(preds)
            return float(r @ r), x, preds

        def fun(z):
            try:
                return self.resid(preds_at(z))
            except SOLVE_ERRORS:
                return np.full(self.n, 1e4)

        def jac(z):
            return self.jac(full(z), preds_at(z), others)

        sol = least_squares(fun, x[others], jac=jac, bounds=(self.lo[others], self.hi[others]), method="trf",
                            ftol=self.ftol, xtol=1e-7, gtol=1e-12, max_nfev=40)
        preds = preds_at(sol.x)
        r = self.resid(preds)
        return float(r @ r), full(sol.x), preds


# --------------------------------------------------------------------------------------------- one side
def _side(task):
    """Walk one side of one parameter's profile (a task for the executor: a pure function of ``task``)."""
    from .fit import SOLVE_ERRORS
    t0 = time.perf_counter()
    with NumericalWarnings() as nw:
        pb = _Problem(task["recs"], task["specs"], task["forward"], task["use"], task["sigmas"])
        # stop when ½χ² falls by less than ~2e-4 in absolute terms: far below the thresholds (1 and 3.84)
        pb.ftol = float(np.clip(2e-4 / max(task["chi2_min"], 1e-12), 1e-12, 1e-6))
        i, side = task["i"], task["side"]
        x_hat, chi2_min, scale = np.array(task["x"], float), task["chi2_min"], task["scale"]
        t95 = task["thresholds"]["95"]
        lo, hi = pb.lo[i], pb.hi[i]
        end = hi if side > 0 else lo
        span = hi - lo
        h = float(np.clip(H0_SE * task["se_x"], 1e-4 * span, span / 8))
        slope = np.array(task["slope"], float)            # dx_others/dx_i of the linearised profile
        pts, status, n_min = [], "open", 0
        x_prev, warm, xi = x_hat.copy(), task.get("warm"), x_hat[i]
        d_prev = 0.0
        x_prev2 = None
        for _ in range(MAX_STEPS):
            if abs(end - xi) <= 1e-9 * max(1.0, abs(end)):
                break                                      # at the bound: open
            step = min(h, abs(end - xi))
            xi_new = xi + side * step
            x0 = x_prev.copy()
            if x_prev2 is not None and abs(x_prev[i] - x_prev2[i]) > 0:
                x0 = x_prev + (x_prev - x_prev2) * (xi_new - x_prev[i]) / (x_prev[i] - x_prev2[i])
            else:
                x0 = x_prev + slope * (xi_new - x_prev[i])
            try:
                c2, x_new, preds = pb.minimise(i, xi_new, x0, warm)
                n_min += 1
                if (not np.isfinite(c2)) and x_prev2 is None:
                    raise FloatingPointError
            except (*SOLVE_ERRORS, FloatingPointError, np.linalg.LinAlgError) as exc:
                status = f"failed: no equilibrium at {pb.names[i]} = {pb.free[i].from_x(xi_new):.4g} ({exc})"
                break
            d = (c2 - chi2_min) / scale
            pts.append((xi_new, d, x_new.copy()))
            x_prev2, x_prev, warm, xi = x_prev, x_new, preds, xi_new
            if d > t95:
                status = "closed"
                break
            inc = d - d_prev
            d_prev = d
            if inc < 0.25:
                h = min(2.0 * h, span / 4)                 # flat: stride towards the bound
            elif inc > 1.5:
                h = max(0.5 * h, 1e-4 * span)
        # refine each threshold crossing once (one minimisation at the √Δ-interpolated point) unless √Δ is
        # straight there: its slope over the bracket equals the slope over the segment before (or, on the
        # first segment, the linearised 1/SE) within REFINE_TOL — then the interpolation is already exact
        # to that order (a quadratic profile has √Δ exactly linear)
        for lv in ("68", "95"):
            thr = task["thresholds"][lv]
            seq = [(x_hat[i], 0.0, x_hat)] + pts
            for g, ((xa, da, za), (xb, db, zb)) in enumerate(zip(seq, seq[1:])):
                if da <= thr < db:
                    sl = (np.sqrt(db) - np.sqrt(max(da, 0.0))) / abs(xb - xa)
                    if g == 0:
                        ref = 1.0 / task["se_x"]          # the linearised √Δ = |x − x̂| / SE_x (both statistics)
                    else:
                        xp, dp, _ = seq[g - 1]
                        ref = (np.sqrt(max(da, 0.0)) - np.sqrt(max(dp, 0.0))) / max(abs(xa - xp), 1e-300)
                    if ref > 0 and abs(sl / ref - 1.0) < REFINE_TOL:
                        break
                    ra, rb = np.sqrt(max(da, 0.0)), np.sqrt(db)
                    xc = xa + (np.sqrt(thr) - ra) / (rb - ra) * (xb - xa)
                    x0 = za + (zb - za) * (xc - xa) / (xb - xa)
                    try:
                        c2, x_new, _ = pb.minimise(i, xc, x0, warm)
                        n_min += 1
                        pts.append((xc, (c2 - chi2_min) / scale, x_new.copy()))
                    except SOLVE_ERRORS:
                        pass
                    break
    return {"i": i, "side": side, "points": [(float(a), float(d), z.tolist()) for a, d, z in pts],
            "status": status, "n_min": n_min, "n_solves": pb.n_solves, "seconds": time.perf_counter() - t0,
            "warnings": dict(nw.counts)}


def _crossing(seq, thr):
    """First crossing of ``thr`` along ``seq`` [(x, Δ), …] ordered away from the estimate (√Δ linear), or None."""
    for (xa, da), (xb, db) in zip(seq, seq[1:]):
        if da <= thr < db:
            ra, rb = np.sqrt(max(da, 0.0)), np.sqrt(db)
            return xa + (np.sqrt(thr) - ra) / (rb - ra) * (xb - xa)
    return None


# --------------------------------------------------------------------------------------------- driver
def profile_intervals(recordings, result, *, forward=Forward, names=None, executor=None, jobs=None,
                      progress=None) -> ProfileResult:
    """Profile-likelihood 68 % and 95 % intervals of the free parameters of a fit.

    Parameters
    ----------
    recordings : list of Recording
        The recordings ``result`` was fitted to (same order).
    result : FitResult
        A fit (:func:`panto_mj.identify.fit.fit`); its channels, σ and model are used.
    forward : class
        The forward model the fit used (reference solver by default, or the MuJoCo twin's).
    names : list of str, optional
        Parameters to profile (default: every free parameter).
    executor : Executor, optional
        Where the (parameter, side) tasks run (:func:`panto_mj.parallel.get_executor`); default
        ``jobs`` local processes (None: one per task up to the CPUs).
    progress : callable, optional
        ``progress(done, total, index)`` as tasks finish.

    Returns
    -------
    ProfileResult; its ``intervals()`` is the ``fit.json`` ``intervals`` object.
    """
    from ..parallel import map_tasks
    t0 = time.perf_counter()
    recs = list(recordings)
    if result.jacobian is None or not result.channel_sigma:
        raise InputError("profile_intervals needs a FitResult made by identify.fit.fit (with its Jacobian "
                         "and channel σ)")
    free = list(result.spec.free_params)
    fnames = [p.name for p in free]
    names = list(names or fnames)
    bad = [n for n in names if n not in fnames]
    if bad:
        raise InputError(f"cannot profile {bad}: the fit's free parameters are {fnames}")
    x = np.array([p.to_x(result.params[p.name]) for p in free])
    J = result.jacobian
    n, p = J.shape
    scale = result.chi2 / max(n - p, 1) if result.sigma_estimated else 1.0
    cov = np.linalg.pinv(J.T @ J) * scale
    thr = thresholds(result.sigma_estimated, n, p)
    use = sorted({"force" if c.name == "R_N" else "positions" for c in result.channels})
    tasks = []
    for nm in names:
        i = fnames.index(nm)
        se_x = float(np.sqrt(max(cov[i, i], 0.0)))
        if not np.isfinite(se_x) or se_x <= 0:
            se_x = 0.1
        slope = cov[:, i] / cov[i, i] if cov[i, i] > 0 else np.zeros(p)
        slope[i] = 0.0
        for side in (-1, 1):
            tasks.append({"recs": recs, "specs": result.specs, "forward": forward, "use": use,
                          "sigmas": list(result.channel_sigma), "i": i, "side": side, "x": x.tolist(),
                          "chi2_min": float(result.chi2), "scale": float(scale), "thresholds": thr,
                          "se_x": se_x, "slope": slope.tolist()})
    outs, where = map_tasks(_side, tasks, executor, jobs, progress)
    # the lowest χ² seen (a profile may find the fit stopped short of the minimum)
    lowest = min([0.0] + [d for o in outs for _, d, _ in o["points"]])
    shift = -lowest if lowest < -1e-6 * max(1.0, result.chi2 / scale) else 0.0
    nw = NumericalWarnings()
    profiles = {}
    for nm in names:
        i = fnames.index(nm)
        pspec = free[i]
        pts = [(x[i], 0.0, x.tolist())]
        status, n_min, secs = {}, 0, 0.0
        interval = {lv: [None, None] for lv, _ in LEVELS}
        for o in outs:
            if o["i"] != i:
                continue
            nw.merge(o["warnings"])
            n_min += o["n_min"]
            secs += o["seconds"]
            side = o["side"]
            key = "lower" if side < 0 else "upper"
            status[key] = o["status"]
            seq = sorted([(x[i], 0.0)] + [(a, d + shift) for a, d, _ in o["points"]], key=lambda t: side * t[0])
            for lv, _ in LEVELS:
                c = _crossing(seq, thr[lv])
                interval[lv][0 if side < 0 else 1] = None if c is None else pspec.from_x(c)
            pts += o["points"]
        pts.sort(key=lambda t: t[0])
        values = np.array([pspec.from_x(a) for a, _, _ in pts])
        delta = np.array([d + shift for _, d, _ in pts])
        others = [{q.name: q.from_x(v) for j, (q, v) in enumerate(zip(free, z)) if j != i} for _, _, z in pts]
        profiles[nm] = Profile(nm, pspec.unit, pspec.log, float(result.params[nm]), (pspec.lower, pspec.upper),
                               values, delta, others, interval, status, n_min, secs)
    return ProfileResult(profiles, thr, "F" if result.sigma_estimated else "chi2", bool(result.sigma_estimated),
                         float(result.chi2), int(n), time.perf_counter() - t0, where,
                         lower_minimum=(result.chi2 + lowest * scale) if shift else None,
                         numerical_warnings=dict(nw.counts))


def attach_intervals(result, prof: ProfileResult) -> None:
    """Put a profile's intervals on a FitResult (``result.intervals``, written to fit.json)."""
    result.intervals = prof.intervals()
