"""Drop-by-drop estimation of a rupture: candidates, breaks that pay for themselves, cascades, bounds.

The greedy reading of the drops of :mod:`panto_mj.discover.rupture.estimate`
(steps 3 and 4 of its docstring): at each drop the candidates are broken in
turn on the model as broken so far and ranked by the χ² of the samples that
follow (force and positions); the best is broken if its evidence D beats the
calibrated threshold; a cascade is followed at the same sample; brackets,
upper bounds of the later elements of a cascade and the model values that
reproduce it are computed.
"""
from __future__ import annotations

import copy

import numpy as np

from ...identify.forward import ForwardError
from ...identify.rupture.forward import OPTS, broken_at, state_at
from ...model.params import ModelSpec
from ...model.rupture import anchor_free_fragments, break_elements, extend_positions
from ...model.rupture.criteria import BoundCriterion
from ...solve.relax import descend, equilibrium
from ...solve.rupture.follow import advance
from ...solve.rupture.path import RuptureOptions, solve_rupture_path
from ...solve.solvers import Status
from ..selection import D_CRIT
from .effect import NEVER, FoundRupture, fixed_thresholds

__all__ = ["Greedy", "beam", "counts", "CAND_WITHIN", "CAND_WITHIN_XY", "SCREEN", "SCREEN_SAMPLES", "AMBIGUOUS_DCHI2",
           "WINDOW", "MAX_CANDIDATES", "MAX_CASCADE", "LOOKAHEAD"]

CAND_WITHIN = 0.15      # candidates: criterion within this fraction of the largest at the drop (force only)
CAND_WITHIN_XY = 0.5    # the same with positions (they can tell a weak element from the most loaded one)
SCREEN = 6              # more candidates than this: ranked first on the SCREEN_SAMPLES samples after the drop
SCREEN_SAMPLES = 3
AMBIGUOUS_DCHI2 = 6.0   # candidates within this χ² of the best are equally plausible (likelihood ratio 20)
WINDOW = 30             # samples after a drop that rank the candidates
MAX_CANDIDATES = 16
MAX_CASCADE = 8         # most elements named in one drop
LOOKAHEAD = 0           # next-ranked first elements whose cascades are followed too (see _Greedy._look_ahead)
_FWD_TOL_MM = 1e-2      # event location tolerance of the forward model, mm (samples are ≥ 0.05 mm apart)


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
    q, lam_q = r.u, lam0
    for i in idx:
        lam = float(rec.u_mm[i]) / u_max
        r = advance(M, q, lam_q, lam, opts, last=r)      # tangent predictor (solve.rupture.follow)
        if r.status is not Status.CONVERGED:
            return np.inf
        q, lam_q = r.u, lam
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

    def context(self, k, d):
        """The state of drop k on the model as broken so far: the path to the sample before the drop (one
        solve shared by every candidate element), criteria before/after, the window, the reference."""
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
        prev = self.fixed[k] if self.fixed is not None else None
        return dict(k=k, model=model, M=M, qb=qb, qa=qa, piv=piv, links=links, cb=cb, ob=ob, hist=hist, idx=idx,
                    ref=ref, penalty=penalty, lam_b=lam_b, lam_a=lam_a, prev=prev)

    def step(self, k, d):
        ctx = self.context(k, d)
        els, first, rejected, total = self._follow(ctx)
        if ctx["prev"] is None and first is not None and LOOKAHEAD > 0:
            els, first, rejected = self._look_ahead(ctx, els, first, rejected, total)
        self.commit(ctx, d, els, first, rejected)

    def options(self, ctx, n_alt):
        """[(elements, first-level ranking, rejected, score)] of drop ctx: the greedy cascade and those
        started from the ``n_alt`` next-ranked first elements that pay for themselves (exact ties of an
        earlier one, mirror images with the same future, excepted); score = window χ² + ln n per element
        (the window χ² without a further break when none pays)."""
        els, first, rejected, total = self._follow(ctx)
        if total is None:
            total = ctx.get("chi0")
            if total is None:
                total = _window_chi2(ctx["M"], ctx["qa"], ctx["lam_a"], self.rec, ctx["idx"], self.u_max, ctx["ref"])
        out = [(els, first, rejected, float(total))]
        if first is None or n_alt <= 0:
            return out
        chi, _, _ = ctx["chi1"]
        best = els[0]["index"]
        c0, pen = ctx["chi0"], ctx["penalty"]
        tie = lambda e, f: abs(chi[e] - chi[f]) <= 1e-6 * max(1.0, abs(chi[f]))
        alts = []
        for e in sorted(chi, key=chi.get):
            if len(alts) < n_alt and chi[e] - c0 + pen < -D_CRIT and not any(tie(e, f) for f in [best] + alts):
                alts.append(e)
        for e in alts:
            o = self._follow(ctx, forced=e)
            if o[0]:
                out.append((o[0], o[1], o[2], float(o[3])))
        return out

    def clone(self):
        """A copy that can take other elements at the next drops (a hypothesis of a beam search)."""
        c = copy.copy(self)
        c.elements, c.values, c.se, c.per_drop = list(self.elements), list(self.values), list(self.se), \
            list(self.per_drop)
        return c

    def commit(self, ctx, d, els, first, rejected):
        """Break the drop's elements ``els`` (thresholds placed, report row appended)."""
        k, prev, idx = ctx["k"], ctx["prev"], ctx["idx"]
        lam_b, lam_a = ctx["lam_b"], ctx["lam_a"]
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
            if "look_ahead" in first:
                row["look_ahead"] = first["look_ahead"]
        else:
            row.update(element=None, cascade=False, equally_plausible=[], delta_chi2={}, explained_by_break=False)
        self.per_drop.append(row)

    def _look_ahead(self, ctx, els, first, rejected, total):
        """The drop's elements after comparing cascades started from other first elements.

        The best single break need not start the best cascade (a weak element that breaks first and
        overloads a neighbour explains the drop only with it).  The ``LOOKAHEAD`` next-ranked first
        elements that pay for themselves (exact ties of the best, mirror images with the same future,
        excepted) are followed to the end of their cascades; the one with the smallest window χ² plus
        ln n per element is kept (the same evidence per element as a single break)."""
        chi, _, _ = ctx["chi1"]
        best = els[0]["index"]
        c0, pen = ctx["chi0"], ctx["penalty"]
        tie = lambda e, f: abs(chi[e] - chi[f]) <= 1e-6 * max(1.0, abs(chi[f]))
        alts = []
        for e in sorted(chi, key=chi.get):
            if len(alts) < LOOKAHEAD and chi[e] - c0 + pen < -D_CRIT and not any(tie(e, f) for f in [best] + alts):
                alts.append(e)
        scores = {best: total}
        for e in alts:
            scores[e] = self._follow(ctx, forced=e, dry=True)[3]
        win = min(scores, key=scores.get)
        first = dict(first, look_ahead={str(self._where(e)): float(v - scores[best]) for e, v in scores.items()})
        if win == best:
            return els, first, rejected
        els2, first2, rejected2, _ = self._follow(ctx, forced=win)
        plaus = list(first2["plaus"]) + [e for e, v in scores.items() if e not in first2["plaus"]
                                         and v - scores[win] <= AMBIGUOUS_DCHI2]
        first2 = dict(first2, plaus=plaus, look_ahead=first["look_ahead"])
        return els2, first2, rejected2

    def _follow(self, ctx, forced=None, dry=False):
        """The elements of one drop from the state ``ctx`` (see :meth:`step`), each paying for itself:
        (elements, first-level ranking, the rejected next break, the final window χ² + penalty·elements).

        ``forced``: the first element (a look-ahead alternative), else the best-ranked; ``dry``: no
        propagated standard error (only the score is wanted)."""
        k, model, M, qb, qa = ctx["k"], ctx["model"], ctx["M"], ctx["qb"], ctx["qa"]
        piv, links, cb, ob, hist, idx, ref = (ctx[x] for x in ("piv", "links", "cb", "ob", "hist", "idx", "ref"))
        penalty, lam_b, lam_a, prev = ctx["penalty"], ctx["lam_b"], ctx["lam_a"], ctx["prev"]
        rec, u_max = self.rec, self.u_max
        total = None
        els, first, rejected = [], None, None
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
                if not els and "chi1" in ctx:          # the first level is the same for every alternative
                    chi, states, ncand = ctx["chi1"]
                else:
                    chi, states, ncand = self._rank(model, M, qa, lam_a, ca,
                                                    self.elements + [x["index"] for x in els],
                                                    piv, links, idx, ref, hist)
                if not chi:
                    rejected = {"element": None, "evidence_D": None,
                                "why": "no intact element is loaded beyond the largest criterion it carried before"}
                    break
                best = min(chi, key=chi.get)
                if forced is not None and not els:
                    if forced not in chi:
                        return [], None, None, np.inf
                    best = forced
                chi0 = ctx["chi0"] if not els and "chi0" in ctx else _window_chi2(M, qa, lam_a, rec, idx, u_max, ref)       # no further break
                if not els:
                    ctx["chi0"], ctx["chi1"] = chi0, (chi, states, ncand)
                D = float(chi[best] - chi0 + penalty) if np.isfinite(chi0) else -np.inf
            if not D < -D_CRIT:
                rejected = {"element": self.crit.describe_element(self.lat, best), "evidence_D": D}
                break
            if first is None:
                plaus = [e for e in chi if abs(chi[e] - chi[best]) <= AMBIGUOUS_DCHI2]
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
                if dry:
                    se_p = 0.0
                elif k == 0 or self.se_rel == 0.0:
                    se_p = self.propagated(best, lam_b, lam_a, None if self.elements else (M, qb))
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
            total = float(chi[best]) + penalty * len(els)
            M, q0 = states[best]
            if self.target == "pivot":
                piv = piv + [int(self.lat.pivots[best])]
            else:
                links = links + [best]
            qa = descend(M, q0, lam_a, OPTS).u    # settled as the rupture path settles a break
        return els, first, rejected, total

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

    def propagated(self, e, lam_b, lam_a, intact=None):
        """First-order standard error of the criterion of element e at the drop from cov(a, b, s).

        ``intact`` = (M, q at λ_b) when nothing is broken yet: the elastic sheet's state at the perturbed
        parameters is then Newton's from that state (the same branch; no path from λ = 0 per column)."""
        if self.cov is None:
            return 0.0
        lam_m = 0.5 * (lam_b + lam_a)
        g = np.zeros(3)
        for j, nm in enumerate(("a", "b", "s")):
            h = 1e-3 * self.theta[nm]
            vals = []
            for sgn in (1, -1):
                th = {**self.theta, nm: self.theta[nm] + sgn * h}
                if intact is not None:
                    M0, q0 = intact
                    M, _ = anchor_free_fragments(self.model(th), M0.positions(q0, lam_b))
                    r = equilibrium(M, q0, lam_b, OPTS) if M.n == M0.n else None
                    if r is not None and r.status is Status.CONVERGED:
                        r = advance(M, r.u, lam_b, lam_m, OPTS, last=r)
                        vals.append(self.values_at(M, r.u, lam_m, self.crit)[e])
                        continue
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



def beam(rec, drops, theta, cov, target, criterion, other, width, n_alt, others=()):
    """Drop-by-drop estimation keeping the ``width`` best hypotheses (a beam search over the elements).

    At each drop every hypothesis is continued by its greedy cascade and by those started from its
    ``n_alt`` next-ranked first elements (:meth:`_Greedy.options`); a hypothesis is scored by the sum over
    the drops of its window χ² plus ln n per broken element, and the ``width`` best are kept (hypotheses
    with the same score to 1e-6, mirror images, count once).  Returns the hypotheses (``_Greedy``
    objects, ``.score`` set), best first.  ``width`` = 1, ``n_alt`` = 0 is the greedy reading."""
    h0 = _Greedy(rec, drops, theta, cov, target, criterion, other, others=others)
    h0.score = 0.0
    hyps = [h0]
    for k, d in enumerate(drops):
        children = []
        for h in hyps:
            ctx = h.context(k, d)
            for els, first, rejected, sc in h.options(ctx, n_alt):
                c = h.clone()
                c.commit(ctx, d, els, first, rejected)
                c.score = h.score + sc
                children.append(c)
        children.sort(key=lambda c: c.score)
        hyps = []
        for c in children:
            if len(hyps) < width and not any(abs(c.score - h.score) <= 1e-6 * max(1.0, abs(h.score)) for h in hyps):
                hyps.append(c)
    return hyps


Greedy = _Greedy
