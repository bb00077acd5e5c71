"""The states to draw: :class:`History` and its builders (reference paths, MuJoCo twins,
recordings), :func:`load_history` picking the frames and montage states of a source.

A *history* (:class:`History`) is a sequence of states of one lattice: every
point's position (mm), the load factor λ, the grip travel u (mm), the
reaction R (N) and the strain energy of every link (N·mm).  It comes from

* a reference path (:class:`panto_mj.solve.reference.PathResult`), re-solved on
  the λ values asked for when they are not on its grid;
* a MuJoCo twin (``model.xml`` from :mod:`panto_mj.twin`), simulated
  quasi-statically by :mod:`panto_mj.twin.quasistatic`; link energies are those
  of the reference model with every element's stiffness read back from the
  twin's spring, at the simulated positions;
* a recording (:mod:`panto_mj.io.recording`): tracked main nodes are posed at
  their recorded positions, every other point (untracked nodes, intermediate
  joints) comes from the reference model at that state with the tracked
  nodes pinned; R is the recorded force.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .gl import _import_mujoco  # first: sets MUJOCO_GL before anything imports mujoco
from ..errors import InputError
from ..model.lattice import Lattice

BEST_FIT = (6.5, 2.0, 2.2)          # a N/mm, b N·mm, s N·mm: the seed paper's best fit (Fig. 13)
DEFAULT_LAMBDAS = (0.25, 0.5, 0.75, 1.0)


@dataclass
class History:
    """States of one lattice to draw (n states).

    Attributes
    ----------
    lattice : Lattice
    X : (n, points, 2) positions of the model points, mm (the first ``lattice.n_nodes`` are drawn).
    lam : (n,) load factor λ (–).
    u_mm : (n,) right-grip travel, mm.
    R_N : (n,) reaction on the right grip along x, N (NaN where unknown).
    link_energy_Nmm : (n, links) strain energy of every lattice link, N·mm.
    source : str
        One line saying where the states come from (drawn under the caption).
    pairs : (links, 2) int, optional
        Points each link joins (default: the lattice's ``links``); a broken pivot's
        −45° fiber is joined to its own layer point, so the two layers can part.
    broken_links : (n, links) bool, optional
        Links broken at each state (drawn in ``Style.broken_rgb``).
    broken_pivots : (n, n_main) int, optional
        At each state, the point of the −45° layer of every broken pivot (−1: intact);
        a broken pivot has no cylinder, each layer point gets a ``Style.broken_rgb`` ring.
    notes : list of str, optional
        One note per state, appended to its caption (e.g. "after event 2").
    """

    lattice: Lattice
    X: np.ndarray
    lam: np.ndarray
    u_mm: np.ndarray
    R_N: np.ndarray
    link_energy_Nmm: np.ndarray
    source: str = ""
    meta: dict = field(default_factory=dict)
    pairs: np.ndarray | None = None
    broken_links: np.ndarray | None = None
    broken_pivots: np.ndarray | None = None
    notes: list | None = None

    def __len__(self) -> int:
        return len(self.lam)

    @property
    def density(self) -> np.ndarray:
        """(n, links) strain energy density, energy / reference link length, N·mm/mm (= N)."""
        return self.link_energy_Nmm / self.lattice.link_length_mm

    def take(self, idx) -> "History":
        """The states ``idx`` (indices) as a new History."""
        idx = np.asarray(idx, int)
        pick = lambda a: None if a is None else a[idx]  # noqa: E731
        return replace(self, X=self.X[idx], lam=self.lam[idx], u_mm=self.u_mm[idx], R_N=self.R_N[idx],
                       link_energy_Nmm=self.link_energy_Nmm[idx], broken_links=pick(self.broken_links),
                       broken_pivots=pick(self.broken_pivots),
                       notes=None if self.notes is None else [self.notes[i] for i in idx])

    def draw_args(self, k: int) -> dict:
        """Keyword arguments of :meth:`LatticeRenderer.render` for the broken elements of state k."""
        if self.broken_links is None and self.broken_pivots is None:
            return {}
        return {"pairs": self.pairs,
                "broken_links": None if self.broken_links is None else self.broken_links[k],
                "broken_pivots": None if self.broken_pivots is None else self.broken_pivots[k]}

    def nearest(self, lam: float) -> int:
        """Index of the first state whose λ is closest to ``lam``."""
        return int(np.argmin(np.abs(self.lam - lam)))


def _fmt_stiffness(a, b, s) -> str:
    return f"a = {a:.4g} N/mm, b = {b:.4g} N·mm, s = {s:.4g} N·mm"


def _lattice_text(lat: Lattice) -> str:
    return f"{lat.nx}x{lat.ny} lattice, p = {lat.pitch_mm:g} mm"


# ---------------------------------------------------------------- reference paths
def history_from_path(path, lams=None) -> History:
    """A history from a reference :class:`~panto_mj.solve.reference.PathResult`.

    ``lams`` (load factors) selects the states; those not on the path's grid
    (within 1e-9) are solved again with the path's model (Riks from λ = 0).
    Without ``lams`` every state of the path is taken.
    """
    from ..solve.reference import solve_path
    model = path.model
    if lams is None:
        sel = np.arange(len(path.lam))
        res = path
    else:
        lams = np.asarray(lams, float)
        on = [np.flatnonzero(np.abs(path.lam - x) <= 1e-9) for x in lams]
        if all(len(o) for o in on):
            res, sel = path, np.array([o[0] for o in on])
        else:
            if model is None:
                raise InputError("the path has no model to solve the λ values that are not on its grid")
            grid = np.unique(np.concatenate([[0.0], lams]))
            res = solve_path(model, lams=grid, method="riks")
            if not res.ok or len(res.lam) < len(grid):
                raise InputError(f"the reference path could not be re-solved on the frames' λ values: {res.message}")
            sel = np.array([int(np.argmin(np.abs(res.lam - x))) for x in lams])
    E = np.array([res.link_energy(int(k)) for k in sel])
    meta = model.meta if model is not None else {}
    src = "reference model"
    if {"a_N_per_mm", "b_Nmm", "s_Nmm"} <= set(meta):
        src += ", " + _fmt_stiffness(meta["a_N_per_mm"], meta["b_Nmm"], meta["s_Nmm"])
    return History(model.lattice, res.X[sel], res.lam[sel], res.u_mm[sel], res.R[sel], E,
                   f"{src} · {_lattice_text(model.lattice)}", {"kind": "reference", **meta})


# ---------------------------------------------------------------- MuJoCo twins
def _twin_model(tw):
    """The reference Model of a twin: its lattice, grip travel and bending law from the metadata,
    every element's stiffness read back from its spring (k₁ of the MJCF polynomial, N/mm or N·mm)."""
    import dataclasses
    from ..model.assembly import build_model
    meta = tw.meta
    st = meta.get("stiffness") or {}
    abs_ = tuple(float(st.get(k, 1.0)) for k in ("a_N_per_mm", "b_Nmm", "s_Nmm"))
    bending = meta.get("bending") if meta.get("bending") in ("cosine", "quadratic") else "cosine"
    from ..model.loading import LoadCase
    model = build_model(tw.lattice, abs_, u_max=float(meta.get("u_max_mm", 12.0)), bending=bending,
                        test=LoadCase.from_json(meta.get("test")))
    fams = list(model.families)
    for f in meta.get("families", []):
        sts = f.get("structure")
        if not (isinstance(sts, str) and sts.startswith("lattice:")):
            continue  # a family that is not on the lattice's elements: not drawn
        i = int(sts.split(":")[1])
        if i < len(fams) and fams[i].kind == f.get("kind") and len(fams[i].k) == f.get("n"):
            try:
                k1 = np.asarray(tw.element_stiffness(f["index"]))[:, 0]
            except Exception:  # noqa: BLE001 - keep the metadata's stiffness
                continue
            fams[i] = dataclasses.replace(fams[i], k=k1)
    return model.replace(families=fams)


def history_from_simulation(sim, name: str = "") -> History:
    """A history from a quasi-static MuJoCo run (:class:`panto_mj.twin.quasistatic.SimResult`).

    Points that did not produce a state (an unstable run) are dropped.
    """
    tw = sim.twin
    ok = np.isfinite(sim.X).all(axis=(1, 2))
    idx = np.flatnonzero(ok)
    if not len(idx):
        raise InputError(f"the MuJoCo simulation produced no state to draw: {sim.message}")
    X = sim.X[idx]
    model = _twin_model(tw)
    lam_u = sim.u_mm[idx] / model.u_max  # the grip travel MuJoCo reached
    E = np.array([model.link_energy(model.displacements(x), l) for x, l in zip(X, lam_u)])
    st = tw.meta.get("stiffness", {})
    src = f"MuJoCo twin{' ' + name if name else ''}, quasi-static"
    if {"a_N_per_mm", "b_Nmm", "s_Nmm"} <= set(st):
        src += ", " + _fmt_stiffness(st["a_N_per_mm"], st["b_Nmm"], st["s_Nmm"])
    return History(tw.lattice, X, np.asarray(sim.lam, float)[idx], sim.u_mm[idx], sim.R[idx], E,
                   f"{src} · {_lattice_text(tw.lattice)}",
                   {"kind": "mujoco", "status": sim.status.value, "message": sim.message})


def history_from_model(xml, lams, progress: bool = False) -> History:
    """Simulate a MuJoCo twin (path or XML text) through the load factors ``lams`` and return the history."""
    _import_mujoco()
    from ..twin.quasistatic import SimOptions, SimStatus, simulate
    # settled to 1e-6 N: far below what a picture shows, and every point settles
    sim = simulate(xml, SimOptions(lams=tuple(float(x) for x in lams), progress=progress, tol_N=1e-6))
    if sim.status is SimStatus.UNSTABLE:
        raise InputError(f"{xml}: the MuJoCo simulation became unstable: {sim.message}")
    if sim.status is not SimStatus.SETTLED:
        print(f"warning: {sim.message}", file=sys.stderr)
    name = Path(str(xml)).name if not str(xml).lstrip().startswith("<") else ""
    return history_from_simulation(sim, name)


# ---------------------------------------------------------------- recordings
def recording_stiffness(rec) -> tuple | None:
    """(a, b, s) stored in a recording's JSON, or None.

    Accepted top-level keys: ``"stiffness": {"a_N_per_mm", "b_Nmm", "s_Nmm"}``
    (the names of the MJCF metadata) or ``{"a", "b", "s"}``, or a fit result
    ``"fit": {"params": {"a", "b", "s"}}`` (N/mm, N·mm, N·mm).
    """
    extra = getattr(rec, "meta_extra", {}) or {}
    cands = [extra.get("stiffness"), (extra.get("fit") or {}).get("params") if isinstance(extra.get("fit"), dict)
             else None]
    for c in cands:
        if not isinstance(c, dict):
            continue
        for keys in (("a_N_per_mm", "b_Nmm", "s_Nmm"), ("a", "b", "s")):
            if all(k in c for k in keys):
                try:
                    v = tuple(float(c[k]) for k in keys)
                except (TypeError, ValueError):
                    continue
                if all(np.isfinite(v)) and min(v) > 0:
                    return v
    return None


def _pinned(model, pts, P):
    """``model`` with points ``pts`` prescribed at positions P (mm); the other unknowns renumbered."""
    X0 = model.X0.copy()
    X0[pts] = P
    dof = model.dof.copy()
    coords = np.stack([2 * pts, 2 * pts + 1], 1).ravel()
    dof[coords] = -1
    free = dof >= 0
    dof[free] = np.arange(int(free.sum()))
    ubar = model.ubar.copy()
    ubar[coords] = 0.0
    return model.replace(X0=X0, dof=dof, ubar=ubar)


def history_from_recording(rec, samples=None, stiffness=None, u_max: float | None = None,
                           stiffness_from: str = "given") -> History:
    """A history from a recording (:class:`panto_mj.io.recording.Recording`).

    Parameters
    ----------
    rec : Recording
    samples : indices of the samples to draw (default: all).
    stiffness : (a, b, s), N/mm, N·mm, N·mm
        For the points the camera did not see and the energies.  Default: the
        recording's JSON (:func:`recording_stiffness`), else the seed paper's
        best fit 6.5, 2.0, 2.2.
    u_max : float
        Grip travel at λ = 1, mm (default: the largest |u| of the recording).
    stiffness_from : str
        Where a given ``stiffness`` came from (said in the caption).

    Tracked main nodes with a finite position in a sample are pinned there;
    every other point is the reference model's equilibrium at that u with
    those nodes pinned (Newton from the free reference solution).  R is the
    recorded force.
    """
    from ..model.assembly import build_model
    from ..solve.reference import solve_path
    from ..solve.solvers import NewtonOptions, Status, newton
    lat = rec.lattice
    n = rec.n_samples
    samples = np.arange(n) if samples is None else np.asarray(samples, int)
    if u_max is None:
        u_max = float(np.max(np.abs(rec.u_mm))) or 1.0
    how = stiffness_from
    if stiffness is None:
        stiffness, how = recording_stiffness(rec), "from the recording's JSON"
    if stiffness is None:
        stiffness, how = BEST_FIT, "the seed paper's best fit"
    from ..model.loading import BIAS
    model = build_model(lat, tuple(stiffness), u_max=u_max, test=getattr(rec, "test", BIAS))
    lat = model.lattice                       # with the test's grips (a point load has no right grip)
    lam = rec.u_mm[samples] / u_max
    # free reference states (start of every pinned solve, and the untracked nodes)
    order = np.unique(np.abs(lam))
    grid = np.unique(np.concatenate([[0.0], order]))
    ref = solve_path(model, lams=grid, method="riks")
    if len(ref.lam) < len(grid):
        raise InputError(f"the reference model (a, b, s = {stiffness}) could not follow the recording "
                         f"up to u = {grid[-1] * u_max:g} mm: {ref.message}")
    npr = lat.n_main
    prescribed = set(lat.prescribed.tolist())
    opts = NewtonOptions()
    X, E, notes = [], [], 0
    for i, s_idx in enumerate(samples):
        L = float(lam[i])
        k = int(np.argmin(np.abs(ref.lam - abs(L))))
        Xr = ref.X[k].copy()
        if L < 0:  # compression: not on the (tension) grid; solve from the undeformed state
            r = newton(model, np.zeros(model.n), L, opts)
            Xr = model.positions(r.u, L)
        qr = model.displacements(Xr)
        if abs(ref.lam[k] - L) > 1e-12 and L >= 0:
            r = newton(model, qr, L, opts)
            if r.status is Status.CONVERGED:
                qr = r.u
                Xr = model.positions(qr, L)
        pts = []
        if rec.xy is not None:
            ok = np.isfinite(rec.xy[s_idx]).all(axis=1)
            pts = [p for p in np.flatnonzero(ok[:npr]) if p not in prescribed]
        if pts:
            pts = np.array(pts, int)
            pm = _pinned(model, pts, rec.xy[s_idx, pts])
            q0 = pm.displacements(Xr)
            r = newton(pm, q0, L, opts)
            mdl = pm
            if r.status is Status.CONVERGED:
                q = r.u
            else:  # keep the recorded nodes; the other points as the free reference has them
                notes += 1
                q = q0
        else:
            q, mdl = qr, model
        X.append(mdl.positions(q, L))
        E.append(mdl.link_energy(q, L))
    name = rec.path.name if getattr(rec, "path", None) else "recording"
    rg = _ranges(rec.tracked_nodes)
    seen = (("no node positions recorded" if not rec.tracked_nodes else
             f"nodes {rg} recorded" if rg.count(",") < 4 else f"{len(rec.tracked_nodes)} main nodes recorded"))
    src = (f"recording {name}: {seen}; other points from the reference model, "
           f"{_fmt_stiffness(*stiffness)} ({how})")
    meta = {"kind": "recording", "stiffness": tuple(stiffness), "stiffness_from": how,
            "unconverged_pinned_solves": notes, "u_max_mm": u_max}
    return History(lat, np.array(X), lam, rec.u_mm[samples].astype(float), rec.R_N[samples].astype(float),
                   np.array(E), src, meta)


def _ranges(nodes) -> str:
    nodes = sorted(nodes)
    out, start = [], None
    for i, k in enumerate(nodes):
        if start is None:
            start = k
        if i + 1 == len(nodes) or nodes[i + 1] != k + 1:
            out.append(f"{start}" if start == k else f"{start}–{k}")
            start = None
    return ", ".join(out)


def _parse_source(source):
    """'recording' | 'model' | 'path' | 'simulation' | 'history' and the loaded object."""
    from ..solve.reference import PathResult
    if isinstance(source, History):
        return "history", source
    if isinstance(source, PathResult):
        return "path", source
    if type(source).__name__ == "SimResult":
        return "simulation", source
    if type(source).__name__ == "Recording":
        return "recording", source
    p = Path(str(source))
    if p.suffix.lower() == ".xml" or str(source).lstrip().startswith("<"):
        return "model", str(source)
    if p.suffix.lower() in (".csv", ".json", "") and (p.with_suffix(".csv").exists() or p.with_suffix(".json").exists()
                                                      or p.exists()):
        from ..io.recording import read_recording
        return "recording", read_recording(p)
    raise InputError(f"{source}: not a model (.xml) nor a recording (NAME.csv + NAME.json)")


def load_history(source, frames: int = 50, lambdas=DEFAULT_LAMBDAS, stiffness=None, u_max=None,
                 progress: bool = False, stiffness_from: str = "given"):
    """The states to draw: (frames History, montage History).

    ``source`` is a PathResult, a SimResult, a Recording, a History, or a
    path: ``model.xml`` (simulated) or ``NAME.csv``/``NAME.json`` (a
    recording).  Frames are ``frames`` states evenly spaced in λ from 0 to 1
    (for a recording: ``frames`` samples evenly spaced in time, all of them if
    it has fewer); the montage has one state per value of ``lambdas`` (for a
    recording: the first sample nearest to it).  ``stiffness`` (a, b, s) and
    ``u_max`` (mm) apply to recordings only.
    """
    if not (isinstance(frames, (int, np.integer)) and frames >= 1):
        raise InputError(f"frames = {frames!r}: need an integer ≥ 1")
    lambdas = np.asarray(list(lambdas), float)
    if lambdas.size and not np.isfinite(lambdas).all():
        raise InputError(f"lambdas {lambdas.tolist()}: need finite load factors")
    kind, obj = _parse_source(source)
    grid = np.linspace(0.0, 1.0, frames) if frames > 1 else np.array([1.0])
    if kind == "history":
        fi = np.unique([obj.nearest(x) for x in grid]) if len(obj) > frames else np.arange(len(obj))
        return obj.take(fi), obj.take([obj.nearest(x) for x in lambdas])
    if kind == "recording":
        n = obj.n_samples
        fi = np.unique(np.linspace(0, n - 1, min(frames, n)).round().astype(int))
        um = u_max if u_max is not None else (float(np.max(np.abs(obj.u_mm))) or 1.0)
        lam_all = np.abs(obj.u_mm) / um          # |u|: a compression's montage follows its travel
        mi = [int(np.argmin(np.abs(lam_all - x))) for x in lambdas]
        allidx = np.unique(np.concatenate([fi, mi]).astype(int))
        h = history_from_recording(obj, allidx, stiffness, um, stiffness_from)
        pos = {int(s): i for i, s in enumerate(allidx)}
        return h.take([pos[int(s)] for s in fi]), h.take([pos[int(s)] for s in mi])
    if kind == "simulation":
        h = history_from_simulation(obj)
        fi = np.unique([h.nearest(x) for x in grid])
        return h.take(fi), h.take([h.nearest(x) for x in lambdas])
    if kind == "path":  # a path that ends before λ = 1 is drawn up to its end
        hi = float(np.max(obj.lam))
        grid = grid * hi if hi < 1.0 else grid
        lambdas = np.minimum(lambdas, hi)
    need = np.unique(np.concatenate([grid, lambdas]))
    if kind == "path":
        h = history_from_path(obj, need)
    else:
        h = history_from_model(obj, need, progress=progress)
    pos = lambda x: int(np.argmin(np.abs(h.lam - x)))  # noqa: E731
    return h.take([pos(x) for x in grid]), h.take([pos(x) for x in lambdas])
