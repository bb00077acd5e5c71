"""The MuJoCo twin breaks too: a quasi-static run through rupture events.

The twin is generated from the intact model with the ``layers`` layout (the
``star`` layout with one tree per fiber layer at each pivot, pinned together
by a ``connect`` equality; 8× cheaper per step than the ``fiber`` layout on
20×3, measured; ``fiber`` — one tree per fiber — when a segment has a single
link), so a broken pivot is its connect switched off at run time (``MjData.eq_active``)
and its shear springs' stiffnesses set to zero; a broken link has its slide
stiffness and the hinge/tendon stiffnesses of the springs that need it set
to zero.  Which springs go is decided by the model-side rupture modifier
(:func:`~panto_mj.model.rupture.break_elements`: the elements whose
stiffness it zeroes), so both solvers break the same elements.

The criteria are evaluated on the twin's own geometry: every link's two end
points are read from the bodies (or grip sites) of *its* tree, which after
a pivot break are the fiber layer's own point, and fed to the same
:class:`~panto_mj.model.rupture.BoundCriterion` as the reference.  Events
are located like the reference's (:mod:`panto_mj.solve.rupture.locate`:
the bracket in u shrunk to ``tol_mm``, then a secant step), the sheet is settled at the same u after each break (the
drop: heavily damped stepping, as every point), and cascades break the most
exceeded element first.  Settling after a drop may need many steps:
``drop_steps`` allows them.
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

import mujoco
import numpy as np

from ..model.rupture import RuptureError, bound_criteria, break_elements, carries_load, extend_positions
from ..model.rupture.criteria import axial_family
from ..solve.reference import write_curve_csv
from ..solve.rupture.cascade import cascade
from ..solve.rupture.events import RuptureEvent, describe
from ..solve.rupture.locate import Probe, secant_point, shrink, worst
from .options import dof_stiffness
from .quasistatic import Simulator
from .read import _body_points
from .results import SimOptions, SimStatus
from .spec import model_to_spec

__all__ = ["RuptureSimResult", "simulate_rupture"]

_EQ = mujoco.mjtConstraint.mjCNSTR_EQUALITY


class _BreakingSimulator(Simulator):
    """A Simulator whose connects can be switched off: anchor correction and gaps of the active ones only."""

    def _correct_anchors(self):
        d, m = self.d, self.m
        if not len(self.C):
            return
        rows = np.flatnonzero(d.efc_type[:d.nefc] == _EQ)
        act = d.eq_active[self.C].astype(bool)
        if len(rows) != 3 * int(act.sum()) or not len(rows):
            return
        ids = d.efc_id[rows[::3]]
        c = (1.0 + m.eq_solref[self.C[0], 0] / m.opt.timestep) ** 2
        w = (c * d.efc_R[rows] * d.efc_force[rows]).reshape(-1, 3)
        w[:, 2] = 0.0
        shift = np.zeros((len(self.C), 3))
        shift[np.searchsorted(self.C, ids)] = w
        R2 = d.xmat[self.b2].reshape(-1, 3, 3)
        m.eq_data[self.C, 3:6] = self.a0 + np.einsum("nji,nj->ni", R2, shift)

    def gaps(self):
        g = super().gaps()
        if len(g):
            g[~self.d.eq_active[self.C].astype(bool)] = 0.0
        return g

    geo = None   # (nv,) extra armature of the tensed links' geometric stiffness, t·mm² (see _Run.update_geometric)

    def set_tau(self, tau_s: float, setconst: bool = True):
        """As Simulator.set_tau, plus the geometric armature ``geo`` (when set) on top."""
        super().set_tau(tau_s, setconst=False)
        if self.geo is not None:
            self.m.dof_armature += self.geo
        if setconst:
            if getattr(self, "_scratch", None) is None:
                self._scratch = mujoco.MjData(self.m)
            mujoco.mj_setConst(self.m, self._scratch)


@dataclass
class RuptureSimResult:
    """A MuJoCo run through rupture: rows u_mm, R (N), energies (N·mm) and tags ('step', 'before',
    'after'), the events (:class:`~panto_mj.solve.rupture.events.RuptureEvent`), status, steps, wall time."""

    u_mm: np.ndarray
    R: np.ndarray
    Ea: np.ndarray
    Eb: np.ndarray
    Es: np.ndarray
    tags: list
    events: list
    status: SimStatus
    message: str
    steps: int
    wall_s: float
    lam: np.ndarray = field(default=None)
    xy: np.ndarray = field(default=None, repr=False)   # (n, n_main, 2) main nodes as a camera sees them, mm
    lattice: object = field(default=None, repr=False)
    X: np.ndarray = field(default=None, repr=False)    # (n, points, 2) every point of ``model``, mm (layers apart)
    model: object = field(default=None, repr=False)    # the model as broken at the end
    row_link_energy: np.ndarray = field(default=None, repr=False)   # (n, links) N·mm, springs as at each row

    def link_energy(self, k: int) -> np.ndarray:
        """Strain energy per link at row k, N·mm, with the springs intact at that row (as RupturePath's)."""
        return self.row_link_energy[k]

    def to_recording(self, description: str = ""):
        """A recording (shared/recording-format.md) of the sawtooth: each event's u appears twice
        (before and after the drop, a hold), with energy columns Ea_Nmm, Eb_Nmm, Es_Nmm."""
        from ..io.recording import make_recording
        return make_recording(self.lattice, self.u_mm, self.R, xy=self.xy,
                              description=description or "MuJoCo quasi-static simulation through rupture",
                              extra_columns={"Ea_Nmm": self.Ea, "Eb_Nmm": self.Eb, "Es_Nmm": self.Es})

    @property
    def ok(self) -> bool:
        return self.status is SimStatus.SETTLED

    def write_csv(self, path) -> None:
        """Columns lam, u_mm, R_N, Ea_Nmm, Eb_Nmm, Es_Nmm, as the reference path's CSV."""
        write_curve_csv(path, self)


class _Stop(Exception):
    def __init__(self, status, message):
        super().__init__(message)
        self.status, self.message = status, message


class _Run:
    def __init__(self, model, options, tol_mm, drop_steps, progress):
        self.crit = bound_criteria(model)
        if not self.crit:
            raise RuptureError("the model has no rupture criteria: bind them with "
                               "panto_mj.model.rupture.with_rupture(model, ...) first")
        if model.meta.get("broken"):
            raise RuptureError("the MuJoCo rupture run starts from an intact model (this one has broken "
                               "elements already)")
        self.intact, self.M = model, model
        self.layout = "layers" if model.lattice.subdivisions >= 2 else "fiber"
        self.sim = _BreakingSimulator(model_to_spec(model, layout=self.layout), options)
        self.tw, self.o = self.sim.tw, options
        self.tol_mm, self.drop_steps, self.progress = tol_mm, drop_steps, progress
        self.broken = {"pivot": [], "link": []}
        self._map_links()
        bp = _body_points(self.tw)
        m = self.tw.m
        self.pivot_eq = {}
        for e in self.tw.connects:
            for b in (int(m.eq_obj1id[e]), int(m.eq_obj2id[e])):
                if b in bp and bp[b] in set(model.lattice.pivots.tolist()):
                    self.pivot_eq.setdefault(bp[b], set()).add(int(e))
        self.rows, self.events, self.steps = [], [], 0
        self._link_hinges()

    def _link_hinges(self):
        """The hinge dof that turns each link's own body (−1: none)."""
        m, lat = self.tw.m, self.intact.lattice
        hd = np.full(len(lat.links), -1)
        for l in range(len(lat.links)):
            B = int(m.geom_bodyid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"link{l}")])
            for j in range(m.body_jntadr[B], m.body_jntadr[B] + m.body_jntnum[B]):
                if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
                    hd[l] = m.jnt_dofadr[j]
        self.link_hinge = hd

    def update_geometric(self):
        """Armature h²·T·ℓ on the hinge of every link in tension T (N; ℓ its length, mm), from the current state.

        MuJoCo's discrete step solves with the metric M + hD + h²K, K the joint
        and tendon stiffness only: the geometric stiffness of a tensed link
        turning about its hinge, T·ℓ (N·mm/rad), is missing.  On 20×3 near
        u = 44–48 mm it is of the order of the bending stiffness, so light
        damping overshoots (residual 0.45 N at u = 48 mm with τ ≤ 0.03 s) and
        the τ escalation that tames it (τ = 3 s: armature 9·h²k on *every* dof)
        creeps (residual 1e-5 N after 10000 steps).  Adding the missing
        diagonal as armature restores near-Newton steps where they were lost;
        the equilibrium is unchanged (armature is inertia only).
        """
        A = self.M.families[axial_family(self.M)]
        mujoco.mj_kinematics(self.sim.m, self.sim.d)       # positions of the state about to be stepped
        X = self.model_positions()
        L = np.linalg.norm(X[A.pairs[:, 1]] - X[A.pairs[:, 0]], axis=1)
        T = np.maximum(np.asarray(A.k, float) * (L - np.asarray(A.rest, float)), 0.0)
        geo = np.zeros(self.sim.m.nv)
        ok = self.link_hinge >= 0
        np.add.at(geo, self.link_hinge[ok], self.o.timestep_s ** 2 * (T * L)[ok])
        self.sim.geo = geo
        self.sim.set_tau(self.sim.tau)

    def _map_links(self):
        """Per link, the (body or site) of each of its two lattice end points in the link's own tree."""
        tw, m, lat = self.tw, self.tw.m, self.intact.lattice
        bp = _body_points(tw)
        child = {}
        for b in range(1, m.nbody):
            child.setdefault(int(m.body_parentid[b]), []).append(b)
        ends = np.zeros((len(lat.links), 2, 2), int)          # (link, end) → (0 body | 1 site, id)
        for l, (i, j) in enumerate(lat.links):
            g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"link{l}")
            B = int(m.geom_bodyid[g])
            pB = bp[B]
            other = int(j) if pB == int(i) else int(i)
            cand = [c for c in child.get(B, []) if bp.get(c) == other and m.body_jntnum[c] == 1]
            par = int(m.body_parentid[B])
            if cand:
                h_other = (0, cand[0])
            elif bp.get(par) == other:
                h_other = (0, par)
            elif tw.point_site[other] >= 0:
                h_other = (1, int(tw.point_site[other]))
            else:  # pragma: no cover - not a twin of the fiber or layers layout
                raise RuptureError(f"link {l}: cannot find the body of its end point {other} in its tree")
            for k, p in enumerate((int(i), int(j))):
                ends[l, k] = (0, B) if p == pB else h_other
        self.ends = ends

    # ------------------------------------------------------------ geometry and criteria
    def model_positions(self):
        d = self.sim.d
        X = extend_positions(self.tw.positions(d), self.intact, self.M)
        A = self.M.families[axial_family(self.M)]
        kind, ids = self.ends[..., 0], self.ends[..., 1]
        pos = np.empty(kind.shape + (2,))
        pos[kind == 0] = d.xpos[ids[kind == 0], :2]
        pos[kind == 1] = d.site_xpos[ids[kind == 1], :2]
        X[A.pairs[:, 0]] = pos[:, 0]
        X[A.pairs[:, 1]] = pos[:, 1]
        return X

    def ratios(self):
        X = self.model_positions()
        out = []
        for c in self.crit:
            r = c.ratio(self.M, X)
            r[self.broken[c.target]] = -np.inf
            out.append(r)
        return out

    worst = staticmethod(worst)

    # ------------------------------------------------------------ settling
    CHUNK = 50        # steps between progress checks
    PROGRESS = 0.9    # a chunk must cut the residual by a tenth, or τ grows tenfold

    def settle(self, u, R_guess=None, max_steps=None, start=None):
        """Settle at u (mm) from the current state, in chunks of ``CHUNK`` steps.

        A chunk that does not cut the residual by a tenth (or blows up) restarts from the start state
        with τ ten times larger, up to ``tau_max_s`` (where stepping goes on to ``max_steps``);
        after a point that settles in ≤ relax_steps steps τ is divided by ten, and after each
        event it is reset to ``tau_s``: soft modes left by a break settle slowly, and more
        slowly the heavier the damping.
        """
        sim, o = self.sim, self.o
        start = start or sim.save()
        self.update_geometric()
        max_steps = max_steps or o.max_steps
        used, outcome, res, prev = 0, None, np.inf, np.inf
        while used < max_steps:
            n, res, outcome = sim.settle(u, R_guess, min(self.CHUNK, max_steps - used), stall=False)
            used += n
            R_guess = None
            if outcome == "settled":
                break
            stuck = outcome == "unstable" or res > self.PROGRESS * prev
            prev = res
            if stuck and sim.tau * 10 <= o.tau_max_s * (1 + 1e-9):
                sim.set_tau(sim.tau * 10)
                sim.restore(start)
                prev = np.inf
            elif outcome == "unstable":
                break
        self.steps += used
        if outcome == "settled" and used <= o.relax_steps and sim.tau > o.tau_s * (1 + 1e-9):
            sim.set_tau(max(o.tau_s, sim.tau / 10))
        if outcome != "settled":
            raise _Stop(SimStatus.UNSTABLE if outcome == "unstable" else SimStatus.NOT_SETTLED,
                        f"u = {u:.6g} mm did not settle in {used} steps ({outcome}, residual {res:.3g} N)")
        sim.measure()
        return sim.save()

    def at(self, state):
        """Restore a settled state and bring positions up to date."""
        self.sim.restore(state)
        self.sim.consistent = False
        self.sim.measure()

    def solve_from(self, lo, u_lo, u, hi=None, u_hi=None):
        """Settle at u starting from the settled state lo (at u_lo), by the secant through hi if given."""
        sim = self.sim
        if hi is not None:
            R = sim.secant([(u_lo, lo), (u_hi, hi)], u)
        else:
            sim.restore(lo)
            R = None
        return self.settle(u, R)

    def record(self, u, tag):
        from .results import element_energies
        sim = self.sim
        split = element_energies(self.tw, sim.d)
        xy = self.tw.positions(sim.d)[: self.intact.lattice.n_main]   # a broken pivot: midway between layers
        mujoco.mj_kinematics(sim.m, sim.d)                             # xpos of this state (row 0: not stepped yet)
        X = self.model_positions()                                     # every point of the model as broken now
        E = self.M.link_energy(self.M.displacements(X), u / sim.u_max)
        self.rows.append((u, sim.reaction(), split.get("a", 0.0), split.get("b", 0.0), split.get("s", 0.0), tag, xy,
                          self.M, X, E))

    def energy(self):
        from .results import element_energies
        return float(sum(element_energies(self.tw, self.sim.d).values()))

    # ------------------------------------------------------------ breaking
    def apply_break(self, target, e):
        lat, m, d = self.intact.lattice, self.tw.m, self.sim.d
        before = self.M
        self.broken[target].append(e)
        self.M = break_elements(self.intact, pivots=[int(lat.pivots[p]) for p in self.broken["pivot"]],
                                links=self.broken["link"])
        for fi, (f0, f1) in enumerate(zip(before.families, self.M.families)):
            k0, k1 = np.asarray(getattr(f0, "k", [])), np.asarray(getattr(f1, "k", []))
            for el in np.flatnonzero((k0 != 0) & (k1 == 0)) if k0.shape == k1.shape else []:
                kind, i = self.tw.elements.get((fi, int(el)), (None, None))
                if kind == "joint":
                    m.jnt_stiffness[i] = 0.0
                    m.jnt_stiffnesspoly[i] = 0.0
                elif kind == "tendon":
                    m.tendon_stiffness[i] = 0.0
                    m.tendon_stiffnesspoly[i] = 0.0
        if target == "pivot":
            for eq in self.pivot_eq.get(int(lat.pivots[e]), ()):
                d.eq_active[eq] = 0
        # every dof's armature and damping follow the stiffness it now sees (see quasistatic)
        self.sim._stiff = dof_stiffness(m, parts=True)
        self.sim.set_tau(self.sim.tau)

    def probe(self, lo, hi, u):
        """Settle at u (mm) from the interpolation of the probes lo and hi, light damping first."""
        if self.sim.tau > self.o.tau_s * (1 + 1e-9):
            self.sim.set_tau(self.o.tau_s)
        st = self.solve_from(lo.state, lo.u, u, hi.state, hi.u)
        return Probe(u, st, self.ratios())

    def event(self, lo, u_lo, hi, u_hi):
        self.at(lo)
        plo = Probe(u_lo, lo, self.ratios())
        self.at(hi)
        phi = Probe(u_hi, hi, self.ratios())
        plo, phi, _ = shrink(plo, phi, self.probe, self.tol_mm)
        width = phi.u - plo.u
        _, ci, e = worst(phi.ratios)
        u = secant_point(plo, phi)
        self.solve_from(plo.state, plo.u, u, phi.state, phi.u)
        R0, E0 = self.sim.reaction(), self.energy()
        self.record(u, "before")

        def break_and_settle(target, e, info):
            self.apply_break(target, e)
            self.sim.d.qvel[:] = 0.0
            self.settle(u, self.sim.R, max_steps=self.drop_steps)

        elements = cascade(self.crit, self.intact.lattice, (ci, e), self.ratios, self.model_positions,
                           lambda: self.M, break_and_settle)
        if self.sim.tau > self.o.tau_s:          # the drop needed heavy damping; the next points may not
            self.sim.set_tau(self.o.tau_s)
        R1, E1 = self.sim.reaction(), self.energy()
        self.record(u, "after")
        self.events.append(RuptureEvent(len(self.events) + 1, u / self.sim.u_max, u, R0, R1, elements, E0, E1,
                                        E0 - E1, width, len(self.rows) - 2, len(self.rows) - 1))
        if self.progress:
            self.progress(describe(self.events[-1]))
        return self.sim.save(), u


def simulate_rupture(model, options: SimOptions = SimOptions(), tol_mm: float = 1e-3, drop_steps: int = 20_000,
                     progress=None, stop_when_separated: bool = True) -> RuptureSimResult:
    """Quasi-static MuJoCo run of ``model`` (rupture criteria bound) through every break.

    Parameters
    ----------
    model : Model
        The intact model with criteria (:func:`panto_mj.model.rupture.with_rupture`); its twin is
        generated here (``layers`` layout, see the module docstring).  ``options.u_max_mm`` defaults to ``model.u_max``.
    options : SimOptions
        Load grid and settling settings of :func:`panto_mj.twin.quasistatic.simulate`.
    tol_mm : float
        Bisection bracket in u, mm (> 0), as the reference's ``RuptureOptions.tol_mm``.
    drop_steps : int
        MuJoCo steps allowed to settle after each break.
    progress : callable, optional
        Called with one line per event.
    stop_when_separated : bool
        End the run once no chain of elements joins the grips (R is then zero), as the reference.
    """
    if not (np.isfinite(tol_mm) and tol_mm > 0):
        raise RuptureError(f"tol_mm = {tol_mm!r}: the event location tolerance must be a finite length > 0 mm")
    if options.u_max_mm is None:
        options = dataclasses.replace(options, u_max_mm=float(model.u_max))
    run = _Run(model, options, tol_mm, drop_steps, progress)
    sim = run.sim
    t0 = time.perf_counter()
    status, message = SimStatus.SETTLED, ""
    state, u_prev = sim.save(), 0.0
    prev = None                                  # the settled state before ``state`` (for the secant)
    run.record(0.0, "step")
    try:
        for lam in options.grid():
            u = float(lam * sim.u_max)
            while u_prev < u - 1e-12:
                new = run.solve_from(state, u_prev, u, *(prev if prev else (None, None)))
                if run.worst(run.ratios())[0] < 1.0:
                    prev, state, u_prev = (state, u_prev), new, u
                    run.record(u, "step")
                    continue
                state, u_prev = run.event(state, u_prev, new, u)
                prev = None
                if stop_when_separated and not carries_load(run.M):
                    raise _Stop(SimStatus.SETTLED, f"the sheet is separated after event {len(run.events)} "
                                                   f"(u = {u_prev:.6g} mm): no load path remains")
    except _Stop as stop:
        status, message = stop.status, stop.message
    rows = run.rows
    message = message or f"all points settled, {len(run.events)} events"
    arr = lambda k: np.array([r[k] for r in rows])
    X = np.array([extend_positions(r[8], r[7], run.M) for r in rows])
    return RuptureSimResult(arr(0), arr(1), arr(2), arr(3), arr(4), [r[5] for r in rows], run.events, status,
                            message, run.steps, time.perf_counter() - t0, lam=arr(0) / sim.u_max,
                            xy=arr(6), lattice=model.lattice, X=X, model=run.M, row_link_energy=arr(9))
