"""Experiment design: which test to run next, ranked by the standard errors it is predicted to give.

For a fit (one or several recordings) and a list of candidate experiments,
each candidate's Fisher information at the fitted parameters,

    I_c = J_cᵀ J_c,   J_c = ∂(prediction / σ)/∂x   (x: the fit's coordinates, log θ where the ParamSpec says log),

comes from the sensitivities of the candidate's own forward model
(:meth:`panto_mj.identify.forward.Forward.jacobian`: one solve and one
sensitivity pass per candidate specimen and test), and is *added* to the
information the fit already has (fit.json ``information``).  The predicted
covariance is (I_fit + I_c)⁻¹; candidates are ranked by

* **D-optimality** (default): the smallest det of the predicted covariance,
  reported as the gain (det C_now / det C_after)^(1/2p) — the factor by which
  the geometric mean standard error shrinks;
* **A-optimality**: the smallest sum of squared relative standard errors
  (trace of the covariance in log coordinates), gain √(tr C_now / tr C_after).

A new specimen of the same material has other stiffnesses per link when its
link length ℓ differs: Eq. 16 (seed paper) gives a ∝ 1/ℓ and b ∝ 1/ℓ at the
same section (1 − ℓ/L depends only on the links per segment), s unchanged.
The candidate is solved at a' = a·ℓ/ℓ', b' = b·ℓ/ℓ'; in log coordinates
∂/∂log a' = ∂/∂log a, so its information adds to the fit's as it is.

Samples: a candidate test is sampled every ``du_mm`` of travel (a machine at
constant speed and sampling rate), so a shorter test of a specimen is a
subset of the longer one's samples: one solve per (specimen, test) serves
every u range.  Positions: the candidate's pivots, each coordinate at σ_xy.

:func:`validate` closes the loop: synthetic recordings of the recommended
experiments (at the fitted parameters, with the candidate's σ), fitted
jointly with the recordings already made, give the obtained standard errors
to compare with the predicted ones.
"""
from __future__ import annotations

import dataclasses
import itertools
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..model.lattice import Lattice
from ..model.loading import LoadCase
from ..model.params import ModelSpec

__all__ = ["Candidate", "PlanResult", "candidates", "plan", "validate", "fit_state", "CRITERIA"]

CRITERIA = ("D", "A")
Z = {"68": 1.0, "95": 1.959963984540054}


@dataclass(frozen=True)
class Candidate:
    """One possible next experiment.

    ``specimen``: the recording format's specimen dict; ``test``: a LoadCase; ``u_max_mm``: largest
    |travel| (mm; compression travels to −u_max); ``positions``: pivots tracked at ``sigma_xy`` (mm);
    ``sigma_R``: force σ (N); ``du_mm``: travel between samples (mm), the samples 1 s apart (rate
    effects see du_mm mm/s); ``cycle``: load then unload to 0.
    """

    specimen: tuple
    test: LoadCase
    u_max_mm: float
    positions: bool
    sigma_R: float
    sigma_xy: float
    du_mm: float = 0.3
    cycle: bool = False

    @property
    def lattice(self) -> Lattice:
        return Lattice(**dict(self.specimen))

    def u_mm(self) -> np.ndarray:
        n = max(int(round(self.u_max_mm / self.du_mm)), 2)
        up = np.linspace(0.0, self.u_max_mm, n + 1)
        u = np.concatenate([up, up[::-1][1:]]) if self.cycle else up
        return -u if self.test.kind == "compression" else u

    def description(self) -> str:
        lat = self.lattice
        ang = "" if lat.fiber_angle_deg == 90 else f" at {lat.fiber_angle_deg:g}°"
        ch = f"force (σ {self.sigma_R:g} N) + pivot positions (σ {self.sigma_xy:g} mm)" if self.positions \
            else f"force only (σ {self.sigma_R:g} N)"
        cyc = ", load-unload cycle" if self.cycle else ""
        sign = "−" if self.test.kind == "compression" else ""
        return (f"{self.test.label()} of a {lat.nx}x{lat.ny}{ang} specimen (pitch {lat.pitch_mm:g} mm), "
                f"u to {sign}{self.u_max_mm:g} mm{cyc}, {ch}")

    def test_json(self) -> dict:
        """The recording's ``test`` object (explicit kind also for bias extension)."""
        return self.test.to_json() or {"kind": "bias_extension"}

    def group(self):
        return (self.specimen, self.test, self.cycle)


@dataclass
class PlanResult:
    """Candidates ranked best first (``ranked``: dicts, see :meth:`to_json`)."""

    criterion: str
    names: list
    units: dict
    params: dict
    current_stderr: dict
    ranked: list
    skipped: list
    seconds: float
    n_solves: int
    executor: str
    info_now: np.ndarray = field(repr=False, default=None)

    def to_json(self) -> dict:
        return {"format": "panto-plan/1", "criterion": self.criterion,
                "criterion_text": _CRIT_TEXT[self.criterion], "params": self.params, "units": self.units,
                "current_stderr": self.current_stderr,
                "candidates": [{k: v for k, v in c.items() if not k.startswith("_")} for c in self.ranked],
                "skipped": self.skipped, "seconds": round(self.seconds, 3), "n_solves": self.n_solves,
                "executor": self.executor,
                "note": ("predicted SE: linearised (Fisher information at the fitted parameters, the fit's "
                         "information plus the candidate's); intervals: x̂ ± z·SE in the fit's coordinates "
                         "(log where the parameter is fitted in log)")}


_CRIT_TEXT = {"D": "D-optimal: smallest determinant of the predicted covariance (gain = factor on the "
                   "geometric-mean standard error)",
              "A": "A-optimal: smallest sum of squared relative standard errors (gain = factor on their "
                   "root sum of squares)"}


# ------------------------------------------------------------------------------------------ fit state
def fit_state(fit_json: dict):
    """(ModelSpec template, θ̂, names, log flags, information matrix, σ) from a fit.json dictionary."""
    from ..model.effects import EFFECTS
    info = fit_json.get("information")
    if not info:
        raise InputError("fit.json has no 'information' (written by panto-mj fit since profile intervals): "
                         "rerun panto-mj fit on the recordings")
    specimen = fit_json["per_recording"][0]["specimen"]
    effects = []
    for e in fit_json.get("effects", []):
        if e not in EFFECTS:
            raise InputError(f"fit.json names effect {e!r}, unknown here; known: {sorted(EFFECTS)}")
        try:
            effects.append(EFFECTS[e]())
        except TypeError as exc:
            raise InputError(f"effect {e!r} needs options to be rebuilt from fit.json ({exc}); plan from "
                             f"Python with identify.design.plan(result=...) instead") from None
    spec = ModelSpec(Lattice(**specimen), effects=effects)
    names = list(info["names"])
    fixed = {k: v for k, v in fit_json["params"].items() if k not in names}
    spec.fixed = fixed
    return spec, dict(fit_json["params"]), names, list(info["log"]), np.array(info["matrix"], float), \
        dict(fit_json.get("sigma", {}))


# ------------------------------------------------------------------------------------------ candidates
def candidates(lattice: Lattice, *, tests=("bias_extension", "shear", "point_load", "compression"),
               sizes=None, angles=(90.0, 60.0), u_max=(6.0, 12.0, 18.0), positions=(False, True),
               sigma_R=0.002, sigma_xy=0.05, point_nodes=None, directions=(0.0, 90.0), compression_u=3.0,
               misalignment_deg=1.0, cycle=False, du_mm=0.3) -> list[Candidate]:
    """The default candidate set around the fitted specimen (every combination of the options).

    ``sizes``: (nx, ny) pairs (default: the fitted one, (nx, 2·ny) and (2·nx, 2·ny)); ``angles``: fiber
    angles, degrees, at the fitted pitch (a, b scaled by Eq. 16); ``u_max``: largest travel, mm (compression
    is limited to ``compression_u`` mm, misaligned by ``misalignment_deg`` so that it has a limit point);
    ``point_nodes``: 1-based main nodes for point loads (default: the right-edge node with the smallest
    |y|, and the last main node); ``directions``: point-load directions, degrees from +x.
    """
    if sizes is None:
        sizes = [(lattice.nx, lattice.ny), (lattice.nx, 2 * lattice.ny), (2 * lattice.nx, 2 * lattice.ny)]
    sizes = list(dict.fromkeys(tuple(s) for s in sizes))
    out = []
    for (nx, ny), ang in itertools.product(sizes, angles):
        try:
            lat = Lattice(nx, ny, lattice.pitch_mm, lattice.subdivisions, fiber_angle_deg=float(ang))
        except ValueError as exc:
            raise InputError(f"candidate specimen {nx}x{ny} at {ang}°: {exc}") from None
        spec = tuple(sorted(lat.spec().items()))
        kinds = []
        for t in tests:
            if t == "point_load":
                nodes = point_nodes or _default_nodes(lat)
                for nd, d in itertools.product(nodes, directions):
                    if not 1 <= nd <= lat.n_main:
                        continue
                    kinds.append(LoadCase("point_load", node=int(nd), direction_deg=float(d)))
            elif t == "compression":
                kinds.append(LoadCase("compression", misalignment_deg=float(misalignment_deg)))
            else:
                kinds.append(LoadCase(t))
        for tc in kinds:
            us = [compression_u] if tc.kind == "compression" else u_max
            for um, pos in itertools.product(us, positions):
                out.append(Candidate(spec, tc, float(um), bool(pos), float(sigma_R), float(sigma_xy),
                                     du_mm, bool(cycle)))
    return out


def _default_nodes(lat):
    tc = LoadCase("point_load")
    first = tc.loaded_node(tc.lattice(lat)) + 1
    return list(dict.fromkeys([first, lat.n_main]))


# ------------------------------------------------------------------------------------------ information
def _group_task(task):
    """Sensitivities of one (specimen, test, cycle) at the fitted parameters: a pure function of ``task``."""
    from .forward import Forward
    from .fit import SOLVE_ERRORS
    from ..errors import NumericalWarnings
    from ..io.recording import make_recording
    from ..solve.sensitivity import SensitivityError
    t0 = time.perf_counter()
    cand = task["candidate"]
    lat = cand.lattice
    u = cand.u_mm()
    tmpl = task["spec"]
    spec = ModelSpec(lat, u_max=float(np.max(np.abs(u))), effects=list(tmpl.effects), bending=tmpl.bending,
                     fixed=dict(task["fixed"]), test=cand.test)
    th = dict(task["theta"])
    with NumericalWarnings():
        try:
            probe = make_recording(lat, u, np.zeros_like(u), t_s=np.arange(len(u)) * 1.0, test=cand.test)
            fw = Forward(probe, spec)
            base = fw.predict(th)
            sens = fw.jacobian(th, task["names"], base)
        except (*SOLVE_ERRORS, SensitivityError, ValueError) as exc:
            return {"ok": False, "why": f"{type(exc).__name__}: {exc}", "seconds": time.perf_counter() - t0}
    d = np.array([th[n] if lg else 1.0 for n, lg in zip(task["names"], task["log"])])
    piv = np.asarray(lat.pivots, int)
    return {"ok": True, "u": u, "dR": sens.R * d, "dxy": sens.xy[:, piv, :, :] * d,
            "seconds": time.perf_counter() - t0}


def _cov_stats(info, x, log):
    cov = np.linalg.pinv(info)
    sd = np.sqrt(np.clip(np.diag(cov), 0, None))
    rel = np.array([s if lg else s / max(abs(v), 1e-300) for s, v, lg in zip(sd, x, log)])
    sign, logdet = np.linalg.slogdet(cov)
    return cov, sd, rel, (logdet if sign > 0 else np.inf)


def plan(candidate_list, *, fit_json: dict | None = None, result=None, criterion: str = "D",
         executor=None, jobs=None, progress=None) -> PlanResult:
    """Rank ``candidate_list`` by the standard errors each, added to the fit, is predicted to give.

    Parameters
    ----------
    candidate_list : list of Candidate
    fit_json : dict, optional
        A fit.json (``panto-mj fit``); or ``result``, a FitResult.
    criterion : 'D' or 'A'
        D- or A-optimality (module docstring).
    executor, jobs
        Where the per-(specimen, test) sensitivity tasks run (:func:`panto_mj.parallel.get_executor`).
    """
    from ..parallel import map_tasks
    t0 = time.perf_counter()
    if criterion not in CRITERIA:
        raise InputError(f"criterion {criterion!r}: use 'D' (determinant) or 'A' (sum of relative variances)")
    if result is not None:
        fit_json = result.to_json()
    if fit_json is None:
        raise InputError("plan needs the fit: fit_json (a fit.json) or result (a FitResult)")
    spec, params, names, log, info_now, _sig = fit_state(fit_json)
    if result is not None:
        spec = result.spec
    if not candidate_list:
        raise InputError("no candidate experiments to rank")
    lat0 = Lattice(**fit_json["per_recording"][0]["specimen"])
    ell0 = lat0.link_length_mm
    groups = {}
    for c in candidate_list:
        key = c.group()
        if key not in groups or abs(groups[key].u_max_mm) < abs(c.u_max_mm):
            groups[key] = c
    tasks = []
    for key, c in groups.items():
        ratio = ell0 / c.lattice.link_length_mm                      # Eq. 16: a, b ∝ 1/ℓ
        th = {k: (v * ratio if k in ("a", "b") else v) for k, v in params.items() if k in names}
        tasks.append({"candidate": c, "spec": spec, "fixed": {k: (v * ratio if k in ("a", "b") else v)
                                                              for k, v in spec.fixed.items()},
                      "theta": th, "names": names, "log": log})
    outs, where = map_tasks(_group_task, tasks, executor, jobs, progress)
    sens = dict(zip(groups, outs))
    x = np.array([np.log(params[n]) if lg else params[n] for n, lg in zip(names, log)])
    cov0, sd0, rel0, ld0 = _cov_stats(info_now, [params[n] for n in names], log)
    cur = {n: _to_units(s, params[n], lg) for n, s, lg in zip(names, sd0, log)}
    ranked, skipped = [], []
    for c in candidate_list:
        s = sens[c.group()]
        if not s["ok"]:
            skipped.append({"description": c.description(), "why": s["why"]})
            continue
        m = np.abs(s["u"]) <= abs(c.u_max_mm) + 1e-9
        m &= np.abs(s["u"]) > 0
        if not c.cycle:
            m &= np.arange(len(s["u"])) <= np.argmax(np.abs(s["u"]))
        J = [s["dR"][m] / c.sigma_R]
        if c.positions:
            J.append(s["dxy"][m].reshape(-1, len(names)) / c.sigma_xy)
        J = np.concatenate(J)
        Ic = J.T @ J
        cov, sd, rel, ld = _cov_stats(info_now + Ic, [params[n] for n in names], log)
        if criterion == "D":
            score = ld
            gain = float(np.exp((ld0 - ld) / (2 * len(names)))) if np.isfinite(ld0) else float("inf")
        else:
            score = float(np.sum(rel ** 2))
            gain = float(np.sqrt(np.sum(rel0 ** 2) / score))
        se = {n: _to_units(v, params[n], lg) for n, v, lg in zip(names, sd, log)}
        iv = {n: {lv: _interval(xx, v, lg, z) for lv, z in Z.items()} for n, xx, v, lg in zip(names, x, sd, log)}
        ranked.append({"description": c.description(), "test": c.test_json(), "specimen": dict(c.specimen),
                       "u_max_mm": c.u_max_mm * (-1 if c.test.kind == "compression" else 1),
                       "channels": ["force", "positions"] if c.positions else ["force"],
                       "sigma": {"R_N": c.sigma_R, **({"xy_mm": c.sigma_xy} if c.positions else {})},
                       "cycle": c.cycle, "n_samples": int(m.sum()),
                       "params_scaled": {k: v for k, v in tasks[list(groups).index(c.group())]["theta"].items()},
                       "predicted_stderr": se, "predicted_relative_stderr": dict(zip(names, rel.tolist())),
                       "predicted_intervals": iv, "gain": gain, "score": float(score),
                       "_candidate": c, "_info": Ic, "_rel": rel})
    ranked.sort(key=lambda r: r["score"])
    for i, r in enumerate(ranked, 1):
        r["rank"] = i
    units = {n: fit_json.get("units", {}).get(n, "") for n in names}
    return PlanResult(criterion, names, units, {n: params[n] for n in names}, cur, ranked, skipped,
                      time.perf_counter() - t0, len(tasks), where, info_now)


def _to_units(sd, v, lg):
    return float(v * sd) if lg else float(sd)


def _interval(x, sd, lg, z):
    lo, hi = x - z * sd, x + z * sd
    return [float(np.exp(lo)), float(np.exp(hi))] if lg else [float(lo), float(hi)]


# ------------------------------------------------------------------------------------------ validation
def validate(recordings, result, plan_result: PlanResult, *, top: int = 3, seed: int = 0, forward=None):
    """Obtained against predicted standard errors for the ``top`` best candidates that can be fitted jointly.

    Each candidate becomes a synthetic recording at the fitted parameters (a, b scaled by Eq. 16 for its
    link length) with Gaussian noise of its σ; the fit of the recordings plus that one gives the obtained
    SE.  Candidates of another link length are skipped (:func:`panto_mj.identify.fit.fit` fits one a, b per
    link length).  Returns one row per candidate: description, predicted and obtained SE, their ratio.
    """
    from .fit import fit
    from .synthetic import synthetic_recording
    rows = []
    ell0 = recordings[0].lattice.link_length_mm
    for r in plan_result.ranked:
        if len(rows) >= top:
            break
        c = r["_candidate"]
        if abs(c.lattice.link_length_mm - ell0) > 1e-9 * ell0:
            continue
        spec = ModelSpec(c.lattice, effects=list(result.spec.effects), bending=result.spec.bending,
                         fixed=dict(result.spec.fixed), test=c.test)
        th = {k: result.params[k] for k in plan_result.names}
        rec = synthetic_recording(spec, {**result.spec.fixed, **th}, c.u_mm(), sigma_R=c.sigma_R,
                                  sigma_xy=c.sigma_xy, nodes="pivots" if c.positions else "none",
                                  seed=seed + len(rows), t_s=np.arange(len(c.u_mm())) * 1.0,
                                  description=f"synthetic validation: {c.description()}")
        t0 = time.perf_counter()
        kw = {} if forward is None else {"forward": forward}
        joint = fit(list(recordings) + [rec], dataclasses.replace(result.spec), start=th, **kw)
        obt = {k: float(joint.stderr[k]) for k in plan_result.names}
        pred = r["predicted_stderr"]
        rows.append({"rank": r["rank"], "description": r["description"], "predicted_stderr": pred,
                     "obtained_stderr": obt, "ratio": {k: obt[k] / pred[k] for k in pred},
                     "params": {k: float(joint.params[k]) for k in plan_result.names},
                     "seconds": time.perf_counter() - t0})
    return rows
