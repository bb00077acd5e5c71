"""Rupture as a candidate of a diagnosis: which elements broke, at which threshold, with what uncertainty.

A threshold makes χ² discontinuous (a sample jumps across a drop when the
threshold moves past it), so it is never handed to a finite-difference
least-squares Jacobian.  Instead, for each target (pivots on |ψ|, rad;
links on axial strain, –):

1. **Drops.**  :func:`panto_mj.discover.rupture.drops.detect_drops` (no drop: both
   candidates are skipped with that reason; nothing else changes).
2. **Intact fit** of a, b, s on the samples before the first drop.
3. **Drop by drop** (greedy, in order): the model as broken so far is
   followed to the sample before the drop; every intact element's criterion
   is evaluated there (c_b) and at the sample after (c_a, same broken set).
   The candidates are the elements within ``CAND_WITHIN_XY`` (50 %) of the
   largest c_a when positions are recorded (the element that broke may be a
   weak one well below the most loaded: a Weibull modulus of 10 puts the
   weakest of 30 elements near 0.7 of the median, and the tracked nodes can
   tell it), within ``CAND_WITHIN`` (15 %) on force alone (on a force-only
   12×2 sawtooth 50 % let near-equivalent elements in and broke 8 elements
   for 6; force cannot tell a weak element from a more loaded one).  Each
   candidate is broken in turn at the sample after the drop and the sheet
   followed over the samples up to the next drop (≤ ``WINDOW`` samples);
   its χ² there — the drop itself and every later sample of the window,
   force and positions (the split nodes move apart), the first drop
   included — ranks it (more than ``SCREEN`` candidates: first ranked on the
   ``SCREEN_SAMPLES`` samples after the drop).  The best is taken; every
   candidate within ``AMBIGUOUS_DCHI2`` (6, a likelihood ratio of 20) of it
   is **equally plausible**, and the report says so (without positions,
   mirror-image elements give the same drop).
   A candidate must be admissible: loaded now beyond the largest criterion
   it carried at any earlier state of the model as broken so far (else it
   would have broken then); that largest value is also the lower end of its
   bracket.
   **Each break pays for itself**: the best candidate is broken only if its
   evidence against breaking nothing more, D = χ²_window(break) −
   χ²_window(no further break) + ln n (n the recording's residuals: the BIC
   penalty of its one threshold, σ known), is below −``D_CRIT`` (the
   calibrated threshold of every other effect).  A drop whose best break
   is not decisive stays unexplained (reported); after a break the next
   element is tried the same way in the state left by the earlier ones,
   at the same sample: a **cascade** is one event, several elements at one
   u, as many as pay for themselves (≤ ``MAX_CASCADE``).  Within a cascade
   the data fix the set of elements, not their order (the state after the
   event is the same): every element of the set is equally plausible as
   the first.  For links, every link of the best one's segment is listed
   too: which link along a segment broke changes only the bending and pivot
   torques at the segment's ends, which the fitted b, s pin too loosely to
   claim it (the report names the segment).
4. **Threshold.**  The first element of an event broke between the two
   samples, so its threshold lies in [c_b, c_a]: the estimate is the middle,
   its standard error the bracket's width/√12 (uniform within the bracket)
   combined with the propagated uncertainty of a, b, s (first-order, from
   the intact fit's covariance — not the whole-curve fit's, which holds the
   thresholds and so ties a, b, s to the event timing — and finite
   differences of the criterion, at the first drop; the same relative error
   at later drops).  A **later element of a cascade** broke at the same u as
   the previous one, with no sample between: its threshold is only bounded
   above, by its criterion just after the previous break at the sample after
   the drop (``bound: 'upper'``, ``upper_bound``; its criterion before the
   drop is reported as ``lower_bound``).  The model needs a value: the middle
   of the interval (criterion just before, just after the previous break) at
   the model's own event, found on the model's path, so the improved model
   breaks it in the same event (any value there does; the middle is the
   one farthest from both ends when a, b, s are refitted).
   Strain and angle thresholds inherit the weak identification of a (the
   fibers barely stretch before breaking); the equivalent force or torque
   threshold, fixed by equilibrium, is much better determined.
   The same state gives the equivalent threshold in the other criterion of
   the target (torque for pivots, N·mm; force for links, N): with the
   linear laws of Eqs. 2–3 the two criteria predict the same breaks, so the
   data cannot tell them apart, and the report says so.
5. **Whole curve.**  a, b, s are refitted on every sample with the
   thresholds held, through the rupture path
   (:class:`panto_mj.identify.rupture.forward.RuptureForward`), so the fit
   follows the sawtooth; its evidence D against the base fit is that of
   every other candidate, with one parameter per broken element.  The
   numbers of drops, events and broken elements are reported.  Steps 3–5
   run twice (``PASSES``): the second time from the whole-curve a, b, s, which
   the drop sizes pin better than the samples before the first drop.
"""
from __future__ import annotations

import dataclasses
import warnings

import numpy as np
from scipy.linalg import LinAlgWarning

from ...identify.fit import SOLVE_ERRORS, fit
from ...identify.forward import Forward, ForwardError
from ...identify.starts import grid_starts, search as grid_search
from ...identify.rupture.forward import OPTS, RuptureForward, broken_at, state_at
from ...identify.rupture.prescribed import PrescribedBreaks
from ...model.params import ModelSpec
from ...model.rupture import anchor_free_fragments, break_elements, extend_positions
from ...model.rupture.criteria import BoundCriterion
from ...solve.relax import descend, equilibrium
from ...solve.rupture.path import RuptureOptions, solve_rupture_path
from ...solve.solvers import Status
from .drops import K_DROP, detect_drops
from ..selection import D_CRIT, evidence
from .effect import NEVER, RUPTURE_NAMES, FoundRupture, fixed_thresholds, is_rupture

__all__ = ["rupture_candidates", "estimate_rupture", "rupture_task_fit", "CAND_WITHIN", "AMBIGUOUS_DCHI2",
           "WINDOW", "TARGETS", "RUPTURE_NFEV"]

CAND_WITHIN = 0.15      # candidates: criterion within this fraction of the largest at the drop (force only)
CAND_WITHIN_XY = 0.5    # the same with positions (they can tell a weak element from the most loaded one)
SCREEN = 6              # more candidates than this: ranked first on the SCREEN_SAMPLES samples after the drop
SCREEN_SAMPLES = 3
AMBIGUOUS_DCHI2 = 6.0   # candidates within this χ² of the best are equally plausible (likelihood ratio 20)
WINDOW = 30             # samples after a drop that rank the candidates
MAX_CANDIDATES = 16
MAX_CASCADE = 8         # most elements named in one drop
RUPTURE_NFEV = 2        # least-squares iterations of the final fit through the rupture path (finite differences)
PRESCRIBED_NFEV = 12    # least-squares iterations of the whole-curve fit with the breaks prescribed at the drops
PASSES = 2              # drop-by-drop estimation from the intact fit, then again from the whole-curve fit
JOINT_RUPTURE_NFEV = 2  # the same in a joint refit with another effect (after its prescribed-break fit)
TARGETS = (("pivot", "angle", "torque"), ("link", "strain", "force"))
_FWD_TOL_MM = 1e-2      # event location tolerance of the forward model, mm (samples are ≥ 0.05 mm apart)


def _truncate(rec, n):
    """The first n samples of a recording."""
    cut = lambda a: None if a is None else np.asarray(a)[:n]
    return dataclasses.replace(rec, u_mm=cut(rec.u_mm), R_N=cut(rec.R_N), t_s=cut(rec.t_s), xy=cut(rec.xy),
                               extra_columns={k: cut(v) for k, v in rec.extra_columns.items()})


class _Coarse(Forward):
    """The intact sheet's forward model of a diagnosis (16-point grid, as ``search.CoarseForward``)."""

    def __init__(self, recording, spec=None):
        super().__init__(recording, spec, max_points=16)


class _Forward(RuptureForward):
    def __init__(self, recording, spec=None):
        super().__init__(recording, spec, max_points=40, tol_mm=_FWD_TOL_MM)


def _criterion(target, criterion, lattice):
    n = len(lattice.pivots) if target == "pivot" else len(lattice.links)
    return BoundCriterion(target, criterion, "", np.ones(n), criterion)


def _observed(M, q, lam, nodes):
    return M.evaluate(q, lam, hessian=False).R, M.main_positions(M.positions(q, lam))[nodes]


def _window_chi2(M, q, lam0, rec, idx, u_max, ref):
    """χ² of the changes from the sample before the drop over the samples idx, the sheet followed on
    the broken model M from (q, λ0): (data_i − data_b) − (model_i − model_b), force and positions.
    ``ref`` = (sample b, model R at b, model positions at b).  Changes, not levels: a bias of the fitted
    a, b, s common to every candidate cancels."""
    sR = rec.sigma["R_N"]
    sx = rec.sigma.get("xy_mm")
    nodes = np.array(rec.tracked_nodes, int) - 1 if rec.xy is not None else np.array([], int)
    b, Rb, Xb = ref
    chi, opts = 0.0, OPTS
    r = descend(M, q, lam0, opts)          # just broken: settled by energy descent, as the rupture path does
    q = r.u
    for i in idx:
        lam = float(rec.u_mm[i]) / u_max
        r = equilibrium(M, q, lam, opts)
        if r.status is not Status.CONVERGED:
            return np.inf
        q = r.u
        R, X = _observed(M, q, lam, nodes)
        if np.isfinite(rec.R_N[i]) and np.isfinite(rec.R_N[b]):
            chi += (((rec.R_N[i] - rec.R_N[b]) - (R - Rb)) / sR) ** 2
        if sx and len(nodes):
            d = (rec.xy[i, nodes] - rec.xy[b, nodes]) - (X - Xb)
            d = d[np.isfinite(d)]
            chi += float(d @ d) / sx ** 2
    return chi


class _Greedy:
    """The drop-by-drop estimation of one target (see the module docstring)."""

    def __init__(self, rec, drops, theta, cov, target, criterion, other, others=(), fixed=None):
        """``fixed``: the per-drop rows of an earlier estimation whose elements are kept (only the
        brackets, bounds and model values are computed again, at ``theta``)."""
        self.rec, self.drops, self.theta, self.cov = rec, drops, dict(theta), cov
        self.fixed = fixed
        self.others = list(others)
        self.target, self.criterion, self.other = target, criterion, other
        self.lat = rec.lattice
        self.u_max = float(np.max(rec.u_mm))
        self.crit = _criterion(target, criterion, self.lat)
        self.crit_other = _criterion(target, other, self.lat)
        self.elements, self.values, self.se, self.per_drop = [], [], [], []
        self.se_rel = 0.0
        self.positions = rec.xy is not None and bool(rec.tracked_nodes)
        self.n_res = _n_residuals(rec)

    def model(self, theta=None, elements=None, values=None):
        from ...model.effects.compose import compose
        eff = FoundRupture(self.target, self.criterion, self.elements if elements is None else elements,
                           self.values if values is None else values)
        comp = compose(self.others + [eff])
        spec = ModelSpec(self.lat, u_max=self.u_max, effects=comp)
        return spec.build({**(theta or self.theta), **fixed_thresholds(comp)})

    def path_to(self, model, lam):
        grid = np.unique(np.concatenate([np.linspace(0.0, lam, 25), [lam]]))
        path = solve_rupture_path(model, lams=grid, options=RuptureOptions(tol_mm=_FWD_TOL_MM), opts=OPTS)
        if path.status is not Status.CONVERGED or path.lam[-1] < lam - 1e-12:
            raise ForwardError(f"the sheet separated before u = {lam * self.u_max:.4g} mm ({path.message})")
        return path

    def states(self, model, lam_b, lam_a):
        """(M, q at λ_b, q at λ_a, path): the model as broken so far, before and after the drop's samples."""
        path = self.path_to(model, lam_b)
        M, qb = state_at(model, path, lam_b)
        r = equilibrium(M, qb, lam_a, OPTS)
        return M, qb, r.u, path

    def values_at(self, M, q, lam, crit):
        return crit.measure(M, M.positions(q, lam))

    def _broken(self, model, M, q, lam_a, piv, links, e):
        """(model with element e broken too, its q at λ_a from the state (M, q))."""
        p2, l2 = (piv + [int(self.lat.pivots[e])], links) if self.target == "pivot" else (piv, links + [e])
        Me = break_elements(model, pivots=p2, links=l2)
        X = extend_positions(M.positions(q, lam_a), M, Me)
        Me, _ = anchor_free_fragments(Me, X)
        return Me, Me.displacements(X)

    def history_max(self, path):
        """Largest criterion of every element along ``path`` (the model as broken so far, up to the sample
        before the drop): an element that breaks now has its threshold above it (it did not break then)."""
        out = np.full(len(self.crit.thresholds), -np.inf)
        for X in path.X:
            out = np.maximum(out, self.crit.measure(path.model, X))
        return out

    def _rank(self, model, M, q, lam_a, c_now, exclude, piv, links, idx, ref, hist=None):
        """Candidates broken in turn: ({element: window χ²}, {element: state}, number of candidates).

        Candidates: the admissible elements whose criterion is within ``CAND_WITHIN`` (force only) or
        ``CAND_WITHIN_XY`` (positions recorded: the element that broke need not be the most loaded one, and
        the positions can tell) of the largest now, at most ``MAX_CANDIDATES``; more than ``SCREEN``
        are first ranked on the ``SCREEN_SAMPLES`` samples after the drop, the best ``SCREEN`` (and their
        exact ties: mirror images) ranked on the whole window."""
        c = c_now.copy()
        c[list(exclude)] = -np.inf
        if hist is not None:                           # admissible: loaded now beyond all it carried before
            c[c <= hist] = -np.inf
        if not np.isfinite(c).any():
            return {}, {}, 0
        top = float(np.max(c))
        order = np.argsort(-c)
        within = CAND_WITHIN_XY if self.positions else CAND_WITHIN
        cand = [int(e) for e in order if np.isfinite(c[e]) and c[e] >= (1 - within) * top][:MAX_CANDIDATES]
        ties = [int(e) for e in order if c[e] >= top * (1 - 1e-6)]
        cand = list(dict.fromkeys(ties + cand))
        states = {e: self._broken(model, M, q, lam_a, piv, links, e) for e in cand}
        if len(cand) > SCREEN:
            short = {e: _window_chi2(*states[e], lam_a, self.rec, idx[:SCREEN_SAMPLES], self.u_max, ref)
                     for e in cand}
            ranked = sorted(short, key=short.get)
            lim = short[ranked[SCREEN - 1]]
            cand = [e for e in ranked if short[e] <= lim * (1 + 1e-9) + 1e-9]
        chi = {e: _window_chi2(*states[e], lam_a, self.rec, idx, self.u_max, ref) for e in cand}
        return chi, states, len(states)

    def step(self, k, d):
        rec, u_max = self.rec, self.u_max
        lam_b, lam_a = d.u_before_mm / u_max, d.u_after_mm / u_max
        model = self.model()
        M, qb, qa, path = self.states(model, lam_b, lam_a)
        hist = self.history_max(path)
        cb = np.maximum(self.values_at(M, qb, lam_b, self.crit), hist)
        ob = self.values_at(M, qb, lam_b, self.crit_other)
        nxt = self.drops[k + 1].before if k + 1 < len(self.drops) else len(rec.u_mm) - 1
        idx = np.arange(d.after, min(nxt, d.after + WINDOW - 1) + 1)
        piv, links = broken_at(path, lam_b, self.lat)
        nodes = np.array(rec.tracked_nodes, int) - 1 if self.positions else np.array([], int)
        ref = (d.before, *_observed(M, qb, lam_b, nodes))
        penalty = float(np.log(max(self.n_res, 2)))
        els, first, rejected = [], None, None
        prev = self.fixed[k] if self.fixed is not None else None
        while len(els) < MAX_CASCADE:                  # the drop's elements: each must pay for itself
            ca = self.values_at(M, qa, lam_a, self.crit)
            oa = self.values_at(M, qa, lam_a, self.crit_other)
            if prev is not None:                       # elements kept from the earlier estimation
                if len(els) == len(prev["elements"]):
                    rejected = prev["rejected_next"]
                    break
                px = prev["elements"][len(els)]
                best = px["index"]
                states = {best: self._broken(model, M, qa, lam_a, piv, links, best)}
                chi, chi0, D = {best: px["delta_chi2_window"]}, 0.0, px["evidence_D"]
                if first is None:
                    first = {"plaus": [e["index"] for e in prev["equally_plausible"]], "ncand": prev["candidates"],
                             "dchi": prev["delta_chi2"]}
            else:
                chi, states, ncand = self._rank(model, M, qa, lam_a, ca, self.elements + [x["index"] for x in els],
                                                piv, links, idx, ref, hist)
                if not chi:
                    rejected = {"element": None, "evidence_D": None,
                                "why": "no intact element is loaded beyond the largest criterion it carried before"}
                    break
                best = min(chi, key=chi.get)
                chi0 = _window_chi2(M, qa, lam_a, rec, idx, u_max, ref)       # no further break
                D = float(chi[best] - chi0 + penalty) if np.isfinite(chi0) else -np.inf
            if not D < -D_CRIT:
                rejected = {"element": self.crit.describe_element(self.lat, best), "evidence_D": D}
                break
            if first is None:
                plaus = [e for e in chi if chi[e] - chi[best] <= AMBIGUOUS_DCHI2]
                if self.target == "link":              # the place along a segment is not claimed (see above)
                    seg = self.lat.link_segment
                    plaus += [e for e in chi if seg[e] == seg[best] and e not in plaus]
                first = {"plaus": sorted(plaus, key=lambda e: chi[e]), "ncand": ncand,
                         "dchi": {str(self._where(e)): float(chi[e] - chi[best])
                                  for e in sorted(chi, key=chi.get)[:6]}}
            lo, hi = float(cb[best]), float(ca[best])
            x = {"index": int(best), "element": self.crit.describe_element(self.lat, best), "bracket": [lo, hi],
                 "evidence_D": D, "delta_chi2_window": float(chi[best] - chi0)}
            if prev is not None:
                x["delta_chi2_window"] = prev["elements"][len(els)]["delta_chi2_window"]
            if not els:                                # broke between the two samples: [c_b, c_a]
                thr = 0.5 * (lo + hi)
                se_b = abs(hi - lo) / np.sqrt(12.0)
                if k == 0 or self.se_rel == 0.0:
                    se_p = self.propagated(best, lam_b, lam_a)
                    self.se_rel = se_p / thr if thr else 0.0
                else:
                    se_p = self.se_rel * thr
                x.update(threshold=thr, bound="bracket", stderr=float(np.hypot(se_b, se_p)), se_bracket=se_b,
                         se_params=se_p, value=thr,
                         equivalent={"criterion": self.other, "threshold": 0.5 * (ob[best] + oa[best]),
                                     "bracket": [float(ob[best]), float(oa[best])]})
            else:                                      # a cascade: only bounded above (see the docstring)
                se_p = self.se_rel * hi
                x.update(threshold=hi, bound="upper", upper_bound=hi, lower_bound=lo, stderr=float(se_p),
                         se_bracket=None, se_params=se_p, value=hi,
                         equivalent={"criterion": self.other, "threshold": float(oa[best]), "bound": "upper",
                                     "bracket": [float(ob[best]), float(oa[best])]})
            els.append(x)
            M, q0 = states[best]
            if self.target == "pivot":
                piv = piv + [int(self.lat.pivots[best])]
            else:
                links = links + [best]
            qa = descend(M, q0, lam_a, OPTS).u    # settled as the rupture path settles a break
        if els:
            self._place_cascade(els, lam_b, lam_a)
        for x in els:
            x["delta_chi2_window"] = x.get("delta_chi2_window", 0.0)
            self.elements.append(x["index"])
            self.values.append(x["value"])
            self.se.append(x["stderr"] if x["bound"] == "bracket" else
                           float(np.hypot((x["upper_bound"] - x["value"]) / np.sqrt(3.0), x["se_params"])))
        row = {"drop": k + 1, "u_before_mm": d.u_before_mm, "u_after_mm": d.u_after_mm, "R_before_N": d.R_before_N,
               "R_after_N": d.R_after_N, "size_N": d.size_N, "z": d.z, "elements": els,
               "window_samples": int(len(idx)), "rejected_next": rejected}
        if els:
            e0 = els[0]
            row.update({key: e0[key] for key in ("element", "threshold", "stderr", "bracket", "se_bracket",
                                                 "se_params", "equivalent", "evidence_D")})
            plaus = list(first["plaus"])
            if len(els) > 1 and prev is None:                           # one event: the data fix the set, not the order in it
                plaus += [x["index"] for x in els[1:] if x["index"] not in plaus]
            row.update(candidates=first["ncand"], cascade=len(els) > 1,
                       equally_plausible=[self.crit.describe_element(self.lat, e) for e in plaus],
                       delta_chi2=first["dchi"])
        else:
            row.update(element=None, cascade=False, equally_plausible=[], delta_chi2={}, explained_by_break=False)
        self.per_drop.append(row)

    def _place_cascade(self, els, lam_b, lam_a):
        """Model thresholds of the later elements of a cascade: inside (criterion just before, just after
        the previous break) at the model's own event, so the improved model breaks them in that event.

        The data bound each later threshold only above (by its criterion after the previous break at the
        sample after the drop, ``upper_bound``); where inside the bound it lies the data cannot say, and
        any value there reproduces the cascade: the middle of the interval at the model's event is the
        one farthest from both ends (robust to the small shift of the event when a, b, s are refitted)."""
        for j in range(1, len(els)):
            done = [x["index"] for x in els[:j]]
            elements = self.elements + done + [els[j]["index"]]
            values = self.values + [x["value"] for x in els[:j]] + [NEVER]
            try:
                path = self.path_to(self.model(elements=elements, values=values), lam_a)
            except ForwardError:
                path = None
            ev = None if path is None else next(
                (e for e in path.events if any(el["index"] == done[-1] for el in e.elements)), None)
            if ev is None:
                continue                                # no event in the model: keep the bound
            Xa = path.X[ev.row_after]
            e = els[j]["index"]
            lo = max(float(self.crit.measure(path.model, X)[e]) for X in path.X[: ev.row_before + 1])
            hi = float(self.crit.measure(path.model, Xa)[e])
            els[j]["model_interval"] = [lo, hi]
            els[j]["value"] = 0.5 * (lo + hi) if hi > lo else min(hi, els[j]["upper_bound"])

    def _where(self, e):
        d = self.crit.describe_element(self.lat, e)
        return d["node"] if d["kind"] == "pivot" else f"{d['segment'][0]}-{d['segment'][1]}#{d['link_in_segment']}"

    def propagated(self, e, lam_b, lam_a):
        """First-order standard error of the criterion of element e at the drop from cov(a, b, s)."""
        if self.cov is None:
            return 0.0
        lam_m = 0.5 * (lam_b + lam_a)
        g = np.zeros(3)
        for j, nm in enumerate(("a", "b", "s")):
            h = 1e-3 * self.theta[nm]
            vals = []
            for sgn in (1, -1):
                th = {**self.theta, nm: self.theta[nm] + sgn * h}
                M, qb, qa, _ = self.states(self.model(th), lam_b, lam_a)
                r = equilibrium(M, qb, lam_m, OPTS)
                vals.append(self.values_at(M, r.u, lam_m, self.crit)[e])
            g[j] = (vals[0] - vals[1]) / (2 * h)
        return float(np.sqrt(max(g @ self.cov @ g, 0.0)))


def counts(per_drop) -> dict:
    """Numbers of drops, events (drops a break explains) and broken elements of an estimation."""
    return {"n_drops": len(per_drop), "n_events": sum(1 for d in per_drop if d["elements"]),
            "n_elements": sum(len(d["elements"]) for d in per_drop),
            "n_cascades": sum(1 for d in per_drop if len(d["elements"]) > 1)}


def _n_residuals(rec):
    """Finite residuals of a recording (force samples and tracked coordinates): the n of the BIC penalty."""
    n = int(np.isfinite(np.asarray(rec.R_N, float)).sum())
    if rec.xy is not None:
        n += int(np.isfinite(np.asarray(rec.xy, float)).sum())
    return n


def _cov(res):
    names = ("a", "b", "s")
    if not all(n in res.names for n in names):
        return None
    ix = [res.names.index(n) for n in names]
    sd = np.array([res.stderr[n] or 0.0 for n in names])
    C = np.asarray(res.corr)[np.ix_(ix, ix)]
    if not np.all(np.isfinite(C)):
        return None
    return C * np.outer(sd, sd)


def estimate_rupture(rec, target="pivot", criterion=None, progress=None) -> dict:
    """Estimate the rupture of one recording (σ in ``rec.sigma``) for one target (see the module docstring).

    Returns {'effect': FoundRupture, 'res': FitResult (whole curve, thresholds held), 'intact': FitResult
    (pre-drop samples), 'drops': [Drop]}; raises ValueError when the recording has no drop.
    """
    say = progress or (lambda s: None)
    crit, other = {"pivot": ("angle", "torque"), "link": ("strain", "force")}[target]
    criterion = criterion or crit
    if criterion != crit:
        crit, other = criterion, crit
    drops = detect_drops(rec, rec.sigma["R_N"])
    if not drops:
        raise ValueError("the recording shows no force drop (see panto_mj.discover.rupture.drops): nothing broke")
    pre = _truncate(rec, drops[0].before + 1)
    if np.isfinite(pre.R_N).sum() < 10:
        raise ValueError(f"only {np.isfinite(pre.R_N).sum()} force samples before the first drop "
                         f"(u = {drops[0].u_after_mm:.4g} mm): too few to fit the intact sheet")
    say(f"{target} rupture: intact fit on the {drops[0].before + 1} samples before the first drop")
    intact = _intact_fit(pre)
    theta = {k: intact.params[k] for k in ("a", "b", "s")}
    cov = _cov(intact)
    best = None
    for rnd in range(PASSES):
        g = _Greedy(rec, drops, theta, cov, target, crit, other)
        for k, d in enumerate(drops):
            g.step(k, d)
            row = g.per_drop[-1]
            say(f"{target} rupture (pass {rnd + 1}): drop {k + 1} at u = {d.u_after_mm:.4g} mm → "
                + (", ".join(str(g._where(x["index"])) for x in row["elements"])
                   + f" ({len(row['equally_plausible'])} equally plausible)" if row["elements"]
                   else "no break pays for it"))
        if not g.elements:
            raise ValueError(f"no {target} break pays for itself at any of the {len(drops)} drops "
                             f"(evidence D ≥ −{D_CRIT:g} for each)")
        say(f"{target} rupture (pass {rnd + 1}): whole-curve fit with the breaks at the drops")
        whole = _prescribed_fit([rec], [], g, theta, {}, PRESCRIBED_NFEV)
        if best is None or whole.chi2 < best[1].chi2:
            best = (g, whole, rnd + 1)
        theta = {k: whole.params[k] for k in ("a", "b", "s")}
    g0, whole, rnd = best
    theta = {k: whole.params[k] for k in ("a", "b", "s")}
    # the thresholds at the fitted a, b, s: brackets, bounds and model values of the same elements
    g = _Greedy(rec, drops, theta, cov, target, crit, other, fixed=g0.per_drop)
    for k, d in enumerate(drops):
        g.step(k, d)
    info = {"drops": g.per_drop, "stderr_per_element": g.se, "criterion": crit, "k_drop": K_DROP,
            "positions": g.positions, "intact_fit": {k: intact.params[k] for k in ("a", "b", "s")}, "passes": rnd,
            "parameters_used": dict(theta), "intact_samples": int(drops[0].before + 1), **counts(g.per_drop)}
    eff = FoundRupture(target, crit, g.elements, g.values, info)
    say(f"{target} rupture: whole-curve fit through the rupture path, thresholds held")
    res = _fit_through([rec], [eff], theta, RUPTURE_NFEV)
    return {"effect": eff, "res": res, "intact": intact, "drops": drops}


def _intact_fit(pre, keep=4):
    """Base fit of the samples before the first drop: from the paper's path and from the ``keep`` best
    points of a grid of a : b : s ratios (one start can land in a wrong minimum), the smallest χ²."""
    best = fit([pre], forward=_Coarse)
    pts = grid_search([pre], best.spec, grid_starts(best.spec), best.sigma, forward=_Coarse, keep=keep)
    for _, st in pts:
        try:
            other = fit([pre], best.spec, start=st, forward=_Coarse)
        except SOLVE_ERRORS:
            continue
        if other.chi2 < best.chi2:
            best = other
    return best


def _intact_with(pre, others, start, fixed, max_nfev):
    """(effects, FitResult) of the other effects fitted on the samples before the first drop.

    A local defect is placed there too: every place of its kind (pivot or segment) is fitted briefly
    and the best kept, since the screening that proposed it saw the drops, not the intact sheet."""
    from ...model.effects import LocalDefect, all_locations
    from ...model.effects.compose import compose
    lat = pre.lattice
    umax = float(np.max(np.abs(pre.u_mm)))

    def one(effs, nfev):
        spec = ModelSpec(lat, u_max=umax, effects=compose(effs), fixed=dict(fixed))
        names = {p.name for p in spec.free_params}
        st = {k: v for k, v in start.items() if k in names}
        return fit([pre], spec, start=st, max_nfev=nfev, forward=_Coarse)

    defects = [e for e in others if isinstance(e, LocalDefect)]
    if len(defects) == 1:
        d0 = defects[0]
        rest = [e for e in others if e is not d0]
        places = [d for d in all_locations(lat) if (d.pivot is None) == (d0.pivot is None)]
        best = None
        for d in places:
            try:
                r = one(rest + [d], 8)
            except SOLVE_ERRORS:
                continue
            if best is None or r.chi2 < best[1].chi2:
                best = (d, r)
        if best is not None:
            others = rest + [best[0]]
    return others, one(others, max_nfev)


def _prescribed_fit(recs, others, g, start, fixed, max_nfev):
    """Fit of a, b, s (and the other effects' parameters) on the whole curve with the elements of ``g``
    broken at the middle of their drops (:class:`panto_mj.identify.rupture.prescribed.PrescribedBreaks`:
    χ² smooth in the parameters, since no event crosses a sample)."""
    from functools import partial

    from ...model.effects.compose import compose
    lat = recs[0].lattice
    events = []
    for d in g.per_drop:
        if d["elements"]:
            ix = [x["index"] for x in d["elements"]]
            piv = [int(lat.pivots[i]) for i in ix] if g.target == "pivot" else []
            events.append((0.5 * (d["u_before_mm"] + d["u_after_mm"]), piv, [] if g.target == "pivot" else ix))
    umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
    spec = ModelSpec(lat, u_max=umax, effects=compose(others), fixed=dict(fixed or {}))
    names = {p.name for p in spec.free_params}
    return fit(recs, spec, start={k: v for k, v in start.items() if k in names}, max_nfev=max_nfev,
               forward=partial(PrescribedBreaks, events=events, max_points=40))


def _fit_through(recs, effects, start, max_nfev, fixed=None):
    """Fit of every free parameter but the thresholds through the rupture path; thresholds added to
    ``names`` (they count in the evidence penalty) with their standard errors from the estimation."""
    from ...model.effects.compose import compose
    comp = compose(effects)
    thr = fixed_thresholds(comp)
    umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
    spec = ModelSpec(recs[0].lattice, u_max=umax, effects=comp, fixed={**(fixed or {}), **thr})
    res = fit(recs, spec, start={k: v for k, v in start.items() if k not in spec.fixed}, max_nfev=max_nfev,
              forward=_Forward)
    se = {}
    for e in comp:
        inner = getattr(e, "inner", e)
        if isinstance(inner, FoundRupture):
            for p, q, v in zip(inner.params, e.params, inner.info.get("stderr_per_element", [])):
                se[q.name] = v
    res.names = list(res.names) + list(thr)
    res.stderr = {**res.stderr, **se}
    res.units = {**res.units, **{p.name: p.unit for p in spec.params}}
    return res


def rupture_candidates(recs, progress=None):
    """(pool entries, skipped rows) of the rupture candidates of a diagnosis (σ already set on ``recs``)."""
    if len(recs) != 1:
        why = "rupture is estimated on one recording (each specimen breaks its own way)"
        return [], [{"name": n, "skipped": why} for n in RUPTURE_NAMES]
    rec = recs[0]
    if np.any(np.asarray(rec.u_mm) < 0):
        return [], [{"name": n, "skipped": "rupture is followed in tension only (the recording has u < 0)"}
                    for n in RUPTURE_NAMES]
    drops = detect_drops(rec, rec.sigma["R_N"])
    if not drops:
        why = (f"no force drop (no loading step with a force fall beyond {K_DROP:g}·√2·σ_R): nothing broke")
        return [], [{"name": n, "skipped": why} for n in RUPTURE_NAMES]
    pool = []
    for target, crit, _ in TARGETS:
        name = "pivot_rupture" if target == "pivot" else "fiber_rupture"
        try:
            with np.errstate(over="ignore", invalid="ignore", divide="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore", LinAlgWarning)   # mechanisms of a broken sheet: descent handles them
                out = estimate_rupture(rec, target, crit, progress)
            pool.append({"label": name, "names": [name], "effects": [out["effect"]], "res": out["res"]})
        except (ValueError, RuntimeError, *SOLVE_ERRORS) as exc:
            pool.append({"label": name, "names": [name], "effects": [], "error": f"{type(exc).__name__}: {exc}"})
    return pool, []


def rupture_task_fit(task) -> dict:
    """A :class:`panto_mj.discover.search.Task` whose effects include a found rupture (a joint refit).

    The other effects' parameters and a, b, s are fitted on the samples before the first drop (the
    intact sheet, fast sensitivities; a local defect is placed there, :func:`_intact_with`); unless that
    is decisive there against the plain intact fit (ΔBIC < −D_CRIT, the selection's own threshold), the
    trial stops with that reason (the whole-curve refit costs minutes on 12×2); otherwise the drops
    are estimated again on that model (elements and thresholds: the other effect changes which break
    explains a drop and the criterion at it); the whole curve is then fitted through the rupture path
    with ``JOINT_RUPTURE_NFEV`` least-squares iterations, the thresholds held.
    """
    out = {"label": task.label, "names": [e.name for e in task.effects], "effects": task.effects}
    try:
        rup = [getattr(e, "inner", e) for e in task.effects if is_rupture(e)]
        others = [getattr(e, "inner", e) for e in task.effects if not is_rupture(e)]
        if len(rup) != 1 or len(task.recs) != 1:
            raise ValueError("a rupture fit takes one found rupture and one recording")
        r, rec = rup[0], task.recs[0]
        start = task.start if isinstance(task.start, dict) else (list(task.start) or [{}])[0]
        if not isinstance(start, dict):
            raise ValueError("a rupture fit needs starting values (the thresholds come from the drops)")
        drops = detect_drops(rec, rec.sigma["R_N"])
        if len(drops) != len(r.info.get("drops", [])):
            raise ValueError(f"{len(drops)} drops but {len(r.info.get('drops', []))} estimated")
        pre = _truncate(rec, drops[0].before + 1)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", LinAlgWarning)
            others, intact = _intact_with(pre, others, start, task.fixed, task.max_nfev)
            plain = fit([pre], ModelSpec(rec.lattice, u_max=float(np.max(np.abs(pre.u_mm))), fixed=dict(task.fixed)),
                        start={k: v for k, v in r.info.get("intact_fit", start).items() if k not in task.fixed},
                        max_nfev=8, forward=_Coarse)
            d_pre = evidence(plain, intact)["D"]
            if d_pre >= -D_CRIT:                       # nothing to add on the intact sheet: no costly refit
                raise ValueError(f"{', '.join(e.label() for e in others)} is not decisive on the "
                                 f"{len(pre.u_mm)} samples before the first drop (ΔBIC {d_pre:.1f})")
            theta = {k: v for k, v in intact.params.items()}
            other = {"angle": "torque", "torque": "angle", "strain": "force", "force": "strain"}[r.criterion]
            # the elements are chosen again: the other effect changes which break explains each drop best
            g = _Greedy(rec, drops, theta, _cov(intact), r.target, r.criterion, other, others=others)
            for k, d in enumerate(drops):
                g.step(k, d)
            if not g.elements:
                raise ValueError("with the other effect no break pays for itself at any drop")
            info = {**r.info, "drops": g.per_drop, "intact_fit": dict(theta), "stderr_per_element": g.se,
                    **counts(g.per_drop)}
            whole = _prescribed_fit(task.recs, others, g, {**start, **theta}, task.fixed, PRESCRIBED_NFEV)
            theta = dict(whole.params)
            g = _Greedy(rec, drops, theta, _cov(intact), r.target, r.criterion, other, others=others,
                        fixed=g.per_drop)
            for k, d in enumerate(drops):
                g.step(k, d)
            info = {**info, "drops": g.per_drop, "stderr_per_element": g.se, "parameters_used": dict(theta)}
            eff = FoundRupture(r.target, r.criterion, g.elements, g.values, info)
            res = _fit_through(task.recs, others + [eff], theta, JOINT_RUPTURE_NFEV, task.fixed)
        res.log = []
        out["res"], out["alt_params"] = res, None
    except Exception as exc:  # a candidate that cannot be fitted is reported, not fatal
        out["error"] = f"{type(exc).__name__}: {exc}"
    return out


def has_rupture(effects) -> bool:
    return any(is_rupture(e) for e in effects)


__all__ += ["has_rupture"]
