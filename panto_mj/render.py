"""Offscreen pictures of deformation histories: the seed paper's Figs. 8 and 15.

A *history* (:class:`History`) is a sequence of states of one lattice: every
point's position (mm), the load factor λ, the grip travel u (mm), the
reaction R (N) and the strain energy of every link (N·mm).  It comes from

* a reference path (:class:`panto_mj.reference.PathResult`), re-solved on
  the λ values asked for when they are not on its grid;
* a MuJoCo twin (``model.xml`` from :mod:`panto_mj.mjcf`), simulated
  quasi-statically by :mod:`panto_mj.quasistatic`; link energies are those
  of the reference model with every element's stiffness read back from the
  twin's spring, at the simulated positions;
* a recording (:mod:`panto_mj.recording`): tracked main nodes are posed at
  their recorded positions, every other point (untracked nodes, intermediate
  joints) comes from the reference model at that state with the tracked
  nodes pinned; R is the recorded force.

:class:`LatticeRenderer` draws one state with MuJoCo's OpenGL renderer into
an offscreen buffer: links as capsules on the two fiber layers, pivots as
cylinders, grips as boxes, the reference configuration as a faint ghost,
through an orthographic top camera that frames the whole history.  Links are
coloured by strain energy density, energy / reference link length
(N·mm/mm = N), on one colour scale for the whole history (0 → the largest
density of the history, so the most strained link of the history is drawn in
the top colour).  Captions and the colour bar are composited with Pillow.

:func:`render_history` writes one PNG per frame, a montage of chosen λ values
(the Fig. 15 analogue) and an animation (GIF with Pillow; MP4 with the
optional ``imageio`` + ``imageio-ffmpeg``).

Backend.  ``MUJOCO_GL`` picks the OpenGL platform.  Unset, importing this
module sets it to ``egl`` when libEGL is installed (``osmesa`` when only
libOSMesa is), before anything here imports MuJoCo, and rendering tries EGL,
then OSMesa; set, only that backend is tried.  The GL context is made here
(``mujoco.egl`` / ``mujoco.osmesa`` ``GLContext`` + ``MjrContext``, what
``mujoco.Renderer`` does inside), so it does not matter which backend an
earlier ``import mujoco`` bound.  When none starts, :class:`RenderError` says
which were tried, why they failed and what to install; the GL context is
freed on every path.
"""
from __future__ import annotations

import importlib
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

_USER_GL = os.environ.get("MUJOCO_GL", "").strip()
_USER_PYOPENGL = os.environ.get("PYOPENGL_PLATFORM", "").strip()


def _default_gl() -> str | None:
    """'egl' if libEGL is installed, else 'osmesa' if libOSMesa is, else None (leave MUJOCO_GL unset)."""
    import ctypes.util
    for name, lib in (("egl", "EGL"), ("osmesa", "OSMesa")):
        try:
            if ctypes.util.find_library(lib):
                return name
        except Exception:  # noqa: BLE001 - no ldconfig/gcc: cannot tell
            pass
    return None


if not _USER_GL and not _USER_PYOPENGL:
    # must happen before mujoco is imported anywhere: mujoco binds its GL platform at import.
    # Only a backend whose library exists, so that ``import mujoco`` itself cannot fail on it.
    _DEFAULT_GL = _default_gl()
    if _DEFAULT_GL:
        os.environ["MUJOCO_GL"] = _DEFAULT_GL

from .errors import InputError  # noqa: E402
from .lattice import Lattice  # noqa: E402

__all__ = ["RenderError", "Style", "History", "LatticeRenderer", "history_from_path",
           "history_from_simulation", "history_from_model", "history_from_recording",
           "load_history", "render_frames", "render_montage", "render_history", "write_animation",
           "recording_stiffness", "paper_stage", "BEST_FIT", "FORMATS"]

BEST_FIT = (6.5, 2.0, 2.2)          # a N/mm, b N·mm, s N·mm: the seed paper's best fit (Fig. 13)
FORMATS = ("gif", "mp4", "png")
DEFAULT_LAMBDAS = (0.25, 0.5, 0.75, 1.0)
DENSITY_UNIT = "N·mm/mm"

_GL_MODULE = {"egl": "mujoco.egl", "osmesa": "mujoco.osmesa", "glfw": "mujoco.glfw",
              "glx": "mujoco.glfw", "enable": "mujoco.glfw", "enabled": "mujoco.glfw",
              "on": "mujoco.glfw", "true": "mujoco.glfw", "1": "mujoco.glfw"}
_GL_OFF = ("disable", "disabled", "off", "false", "0")
_INSTALL = {
    "egl": "EGL with Mesa: apt-get install libegl1 libgl1-mesa-dri (GPU drivers also work)",
    "osmesa": "OSMesa (software): apt-get install libosmesa6",
    "glfw": "a display (X server or xvfb-run) and pip install glfw",
}


class RenderError(ValueError):
    """Rendering cannot be done as asked: no OpenGL backend, a missing encoder, bad options.

    A ValueError of panto_mj, so the command line prints its message (which
    says what to set or install) instead of a traceback.
    """


# =============================================================================== backend
def _gl_name() -> str:
    return os.environ.get("MUJOCO_GL", "").strip().lower()


def _candidates() -> list[str]:
    """Backends to try, in order: the user's MUJOCO_GL, or EGL then OSMesa."""
    gl = _gl_name()
    if not _USER_GL and gl in ("", "egl", "osmesa"):
        return ["egl", "osmesa"] if gl != "osmesa" else ["osmesa"]
    return [gl]


def _backend_help(tried: list[str], errors: list[str]) -> str:
    lines = [f"cannot start an offscreen OpenGL renderer (tried {', '.join('MUJOCO_GL=' + t for t in tried)}):"]
    lines += [f"  {e}" for e in errors]
    lines.append("Set the environment variable MUJOCO_GL to a backend this machine has, and install it:")
    lines.append(f"  MUJOCO_GL=egl     {_INSTALL['egl']}")
    lines.append(f"  MUJOCO_GL=osmesa  {_INSTALL['osmesa']}")
    lines.append("  (both also need PyOpenGL: pip install PyOpenGL)")
    return "\n".join(lines)


def _import_mujoco():
    """``import mujoco``, turning a bad MUJOCO_GL (which makes the import itself fail) into RenderError."""
    gl = _gl_name()
    if gl in _GL_OFF:
        raise RenderError(f"rendering is disabled by MUJOCO_GL={gl!r}; unset it or set MUJOCO_GL=egl "
                          f"({_INSTALL['egl']}) or MUJOCO_GL=osmesa ({_INSTALL['osmesa']})")
    if gl and gl not in _GL_MODULE:
        raise RenderError(f"MUJOCO_GL={gl!r} is not an OpenGL backend MuJoCo knows; set MUJOCO_GL=egl "
                          f"({_INSTALL['egl']}) or MUJOCO_GL=osmesa ({_INSTALL['osmesa']}), or unset it")
    try:
        import mujoco
    except Exception as exc:  # noqa: BLE001 - mujoco loads the MUJOCO_GL backend at import (OSMesa missing…)
        raise RenderError(_backend_help([gl or "glfw"], [f"MUJOCO_GL={gl}: import mujoco failed: "
                                                        f"{type(exc).__name__}: {exc}"])) from None
    return mujoco


def _prepare_pyopengl(name: str) -> None:
    """PyOpenGL binds one platform per process; after a failed EGL try, rebind for OSMesa."""
    want = {"egl": "egl", "osmesa": "osmesa"}.get(name)
    cur = os.environ.get("PYOPENGL_PLATFORM", "")
    if want is None or cur.lower() == want or _USER_PYOPENGL:
        return
    if cur:  # set by mujoco.egl / mujoco.osmesa during an earlier, failed try
        for mod in [m for m in sys.modules if m == "OpenGL" or m.startswith("OpenGL.")
                    or m in ("mujoco.egl", "mujoco.egl.egl_ext", "mujoco.osmesa")]:
            del sys.modules[mod]
        os.environ["PYOPENGL_PLATFORM"] = want


def _context_class(name: str):
    """The GLContext class of a backend (raises what its import raises)."""
    _prepare_pyopengl(name)
    return importlib.import_module(_GL_MODULE[name]).GLContext


# =============================================================================== data
@dataclass(frozen=True)
class Style:
    """How a lattice is drawn; lengths in mm (model units), colours RGB in 0…1.

    Parameters
    ----------
    cmap : str
        Matplotlib colour map of the energy density.
    beam_mm : float
        Diameter of the link capsules (paper: 1 mm square beams).
    layer_gap_mm : float
        Distance between the two fiber layers (+45° fibers on top).
    pivot_mm : float
        Diameter of the pivot cylinders as drawn (a little wider than the beams so they show).
    ghost : bool
        Draw the reference configuration as faint thin lines.
    flat : bool
        Unlit colours (rendered pixel = colour-map colour); for checking colours.
    background, pivot_rgb, grip_rgb, ghost_rgb : tuple
        Colours of the background, pivots, grips and ghost.
    """

    cmap: str = "turbo"
    beam_mm: float = 1.0
    layer_gap_mm: float = 2.0
    pivot_mm: float = 1.2
    ghost: bool = True
    flat: bool = False
    background: tuple = (1.0, 1.0, 1.0)
    pivot_rgb: tuple = (0.18, 0.18, 0.2)
    grip_rgb: tuple = (0.52, 0.55, 0.6)
    ghost_rgb: tuple = (0.86, 0.87, 0.89)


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
    """

    lattice: Lattice
    X: np.ndarray
    lam: np.ndarray
    u_mm: np.ndarray
    R_N: np.ndarray
    link_energy_Nmm: np.ndarray
    source: str = ""
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.lam)

    @property
    def density(self) -> np.ndarray:
        """(n, links) strain energy density, energy / reference link length, N·mm/mm (= N)."""
        return self.link_energy_Nmm / self.lattice.link_length_mm

    def take(self, idx) -> "History":
        """The states ``idx`` (indices) as a new History."""
        idx = np.asarray(idx, int)
        return replace(self, X=self.X[idx], lam=self.lam[idx], u_mm=self.u_mm[idx], R_N=self.R_N[idx],
                       link_energy_Nmm=self.link_energy_Nmm[idx])

    def nearest(self, lam: float) -> int:
        """Index of the first state whose λ is closest to ``lam``."""
        return int(np.argmin(np.abs(self.lam - lam)))


def _fmt_stiffness(a, b, s) -> str:
    return f"a = {a:.4g} N/mm, b = {b:.4g} N·mm, s = {s:.4g} N·mm"


def _lattice_text(lat: Lattice) -> str:
    return f"{lat.nx}x{lat.ny} lattice, p = {lat.pitch_mm:g} mm"


# ---------------------------------------------------------------- reference paths
def history_from_path(path, lams=None) -> History:
    """A history from a reference :class:`~panto_mj.reference.PathResult`.

    ``lams`` (load factors) selects the states; those not on the path's grid
    (within 1e-9) are solved again with the path's model (Riks from λ = 0).
    Without ``lams`` every state of the path is taken.
    """
    from .reference import solve_path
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
    from .model import build_model
    meta = tw.meta
    st = meta.get("stiffness") or {}
    abs_ = tuple(float(st.get(k, 1.0)) for k in ("a_N_per_mm", "b_Nmm", "s_Nmm"))
    bending = meta.get("bending") if meta.get("bending") in ("cosine", "quadratic") else "cosine"
    model = build_model(tw.lattice, abs_, u_max=float(meta.get("u_max_mm", 12.0)), bending=bending)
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
    """A history from a quasi-static MuJoCo run (:class:`panto_mj.quasistatic.SimResult`).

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
    from .quasistatic import SimOptions, SimStatus, simulate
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
    """A history from a recording (:class:`panto_mj.recording.Recording`).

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
    from .model import build_model
    from .reference import solve_path
    from .solvers import NewtonOptions, Status, newton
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
    model = build_model(lat, tuple(stiffness), u_max=u_max)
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


# =============================================================================== renderer
def _bounds(lattice: Lattice, X, style: Style) -> tuple:
    """(x0, x1, y0, y1) mm enclosing every state of X (n, points, 2), the grips and the ghost."""
    P = np.asarray(X)[:, : lattice.n_nodes].reshape(-1, 2)
    if style.ghost:
        P = np.vstack([P, lattice.X0])
    P = P[np.isfinite(P).all(axis=1)]
    pad = style.beam_mm / 2 + 2.6  # grip jaws reach 2 mm (y) and 1.5 mm (x) beyond their points
    return (float(P[:, 0].min() - pad), float(P[:, 0].max() + pad),
            float(P[:, 1].min() - pad), float(P[:, 1].max() + pad))


class LatticeRenderer:
    """Offscreen MuJoCo renderer of one lattice; use as a context manager.

    Parameters
    ----------
    lattice : Lattice
    bounds : (x0, x1, y0, y1)
        World box the camera must show, mm (:func:`_bounds` of the history).
    size : (width, height)
        Largest image that will be rendered, pixels (the offscreen buffer).
    vmax : float
        Energy density at the top of the colour scale, N·mm/mm (0 at the bottom).
    style : Style

    ``render(X, density)`` returns an (height, width, 3) uint8 image.  The GL
    context is made on entering (or :meth:`open`) and freed on exit (or
    :meth:`close`), also when an error is raised.
    """

    def __init__(self, lattice: Lattice, bounds, size=(1280, 720), vmax: float = 1.0, style: Style = Style()):
        import matplotlib
        self.lattice, self.bounds, self.style = lattice, tuple(float(b) for b in bounds), style
        self.width, self.height = (int(size[0]), int(size[1]))
        if self.width < 16 or self.height < 16:
            raise RenderError(f"image size {self.width}x{self.height}: need at least 16x16 pixels")
        self.vmax = float(vmax) if np.isfinite(vmax) and vmax > 0 else 1.0
        self.lut = (matplotlib.colormaps[style.cmap](np.linspace(0, 1, 256))[:, :3]).astype(np.float32)
        self.backend = None
        self._ctx = self._con = None
        # fiber layer of every link: +45° fibers on top (as in panto_mj.mjcf)
        z = []
        X0 = lattice.X0
        for nodes in lattice.fibers:
            dd = X0[nodes[-1]] - X0[nodes[0]]
            z += [(1 if dd[0] * dd[1] > 0 else -1) * style.layer_gap_mm / 2] * (len(nodes) - 1)
        self.link_z = np.array(z)

    # ------------------------------------------------------------ life cycle
    def open(self) -> "LatticeRenderer":
        """Build the visual world and start the GL context (EGL, then OSMesa; see module docstring)."""
        if self._con is not None:
            return self
        mujoco = self._mj = _import_mujoco()
        st = self.style
        spec = mujoco.MjSpec()
        spec.modelname = "panto_render"
        vis = spec.visual
        vis.global_.offwidth, vis.global_.offheight = self.width, self.height
        vis.quality.offsamples = 4
        # coarse tessellation: seen from the top, 12 slices look like 28 and cost 2.5x less on a CPU renderer
        vis.quality.numslices = 12 if max(self.width, self.height) <= 2000 else 24
        vis.quality.numstacks = 6 if max(self.width, self.height) <= 2000 else 12
        x0, x1, y0, y1 = self.bounds
        spec.stat.extent = float(max(x1 - x0, y1 - y0, 1.0))
        spec.stat.center = [(x0 + x1) / 2, (y0 + y1) / 2, 0.0]
        hl = vis.headlight
        if st.flat:
            hl.ambient, hl.diffuse, hl.specular = [0.0] * 3, [0.0] * 3, [0.0] * 3
        else:
            hl.ambient, hl.diffuse, hl.specular = [0.42] * 3, [0.38] * 3, [0.08] * 3
            spec.worldbody.add_light(name="key", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
                                     pos=[0.0, 0.0, 100.0], dir=[-0.35, 0.45, -1.0],
                                     diffuse=[0.32] * 3, specular=[0.12] * 3, castshadow=False)
        spec.worldbody.add_camera(name="top", pos=[spec.stat.center[0], spec.stat.center[1], 100.0],
                                  proj=mujoco.mjtProjection.mjPROJ_ORTHOGRAPHIC, fovy=float(y1 - y0))
        self.m = spec.compile()
        self.m.vis.map.znear = 0.001
        self.d = mujoco.MjData(self.m)
        self.opt = mujoco.MjvOption()
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self.cam.fixedcamid = 0
        nl = len(self.lattice.links)
        self.scene = mujoco.MjvScene(self.m, maxgeom=2 * nl + len(self.lattice.pivots) + 16)
        tried, errors = [], []
        for name in _candidates():
            tried.append(name)
            ctx = con = None
            try:
                ctx = _context_class(name)(self.width, self.height)
                ctx.make_current()
                con = mujoco.MjrContext(self.m, mujoco.mjtFontScale.mjFONTSCALE_100.value)
                mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, con)
                if con.offWidth < self.width or con.offHeight < self.height:
                    raise RuntimeError(f"offscreen buffer {con.offWidth}x{con.offHeight} is smaller than "
                                       f"{self.width}x{self.height}")
            except Exception as exc:  # noqa: BLE001 - any failure of a backend: try the next, then report
                first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
                hint = {"egl": " (is libEGL installed?)", "osmesa": " (is libOSMesa installed?)"}.get(name, "")
                errors.append(f"MUJOCO_GL={name}: {type(exc).__name__}: {first}"
                              + (hint if isinstance(exc, (ImportError, OSError, AttributeError)) else ""))
                _free(ctx, con)
                continue
            self._ctx, self._con, self.backend = ctx, con, name
            return self
        raise RenderError(_backend_help(tried, errors))

    def close(self) -> None:
        """Free the GL context (safe to call twice)."""
        ctx, con = self._ctx, self._con
        self._ctx = self._con = None
        _free(ctx, con)

    def __enter__(self):
        return self.open()

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):  # pragma: no cover - last resort
        try:
            self.close()
        except Exception:  # noqa: BLE001
            pass

    # ------------------------------------------------------------ geometry
    def frame_camera(self, view, box=None):
        """Pixel scale and world centre that fit ``bounds`` into ``box`` (x0, y0, x1, y1 px) of a view (w, h).

        Returns (s px/mm, cx mm, cy mm): world (x, y) lands at pixel
        (w/2 + s(x − cx), h/2 − s(y − cy)).
        """
        w, h = view
        bx0, by0, bx1, by1 = box if box is not None else (0, 0, w, h)
        x0, x1, y0, y1 = self.bounds
        s = min((bx1 - bx0) / (x1 - x0), (by1 - by0) / (y1 - y0))
        wx, wy = (x0 + x1) / 2, (y0 + y1) / 2
        pcx, pcy = (bx0 + bx1) / 2, (by0 + by1) / 2
        return s, wx + (w / 2 - pcx) / s, wy + (pcy - h / 2) / s

    def fit(self, box_size) -> tuple:
        """(w, h) pixels of the world box scaled to fit a box of size ``box_size`` (w, h)."""
        x0, x1, y0, y1 = self.bounds
        s = min(box_size[0] / (x1 - x0), box_size[1] / (y1 - y0))
        return (max(1, min(box_size[0], int(np.ceil((x1 - x0) * s)))),
                max(1, min(box_size[1], int(np.ceil((y1 - y0) * s)))))

    def to_pixel(self, xy, view, box=None) -> np.ndarray:
        """Pixel coordinates (column, row) of world points xy (…, 2) mm in a view rendered with ``box``."""
        s, cx, cy = self.frame_camera(view, box)
        xy = np.asarray(xy, float)
        return np.stack([view[0] / 2 + s * (xy[..., 0] - cx), view[1] / 2 - s * (xy[..., 1] - cy)], -1)

    def colors(self, density) -> np.ndarray:
        """(links, 3) colour-map colours of energy densities (N·mm/mm) on the renderer's scale."""
        t = np.clip(np.nan_to_num(np.asarray(density, float) / self.vmax), 0.0, 1.0)
        return self.lut[np.rint(t * 255).astype(int)]

    def _geom(self, typ, size, pos, rgb, mat=None, emission=0.0, specular=0.3, alpha=1.0):
        mj = self._mj
        sc = self.scene
        if sc.ngeom >= sc.maxgeom:
            raise RenderError("internal: the scene is full")
        g = sc.geoms[sc.ngeom]
        mj.mjv_initGeom(g, typ, np.asarray(size, float), np.asarray(pos, float),
                        np.eye(3).ravel() if mat is None else mat,
                        np.array([*rgb, alpha], np.float32))
        g.emission = 1.0 if self.style.flat else emission
        g.specular = 0.0 if self.style.flat else specular
        g.shininess = 0.5
        g.category = mj.mjtCatBit.mjCAT_DECOR
        sc.ngeom += 1
        return g

    def _capsule(self, a, b, z, radius, rgb, specular=0.3, emission=0.0):
        mj = self._mj
        g = self._geom(mj.mjtGeom.mjGEOM_CAPSULE, [radius, 0, 0], [0, 0, 0], rgb, specular=specular,
                       emission=emission)
        mj.mjv_connector(g, mj.mjtGeom.mjGEOM_CAPSULE, radius, np.array([a[0], a[1], z]),
                         np.array([b[0], b[1], z]))

    def render(self, X, density, view=None, box=None) -> np.ndarray:
        """Draw the lattice at points X (points, 2) mm with links coloured by ``density`` (N·mm/mm).

        ``view`` (w, h) is the image size (default the full buffer); ``box``
        (x0, y0, x1, y1) the pixel box the world bounds are fitted into
        (default the whole view).  Returns (h, w, 3) uint8.
        """
        if self._con is None:
            self.open()
        mj, st, lat = self._mj, self.style, self.lattice
        w, h = view if view is not None else (self.width, self.height)
        if w > self.width or h > self.height:
            raise RenderError(f"view {w}x{h} is larger than the renderer's buffer {self.width}x{self.height}")
        s, cx, cy = self.frame_camera((w, h), box)
        self.m.cam_pos[0] = [cx, cy, 100.0]
        self.m.cam_fovy[0] = h / s
        mj.mj_kinematics(self.m, self.d)
        mj.mj_camlight(self.m, self.d)
        mj.mjv_updateScene(self.m, self.d, self.opt, None, self.cam, mj.mjtCatBit.mjCAT_ALL.value, self.scene)
        self.scene.ngeom = 0
        X = np.asarray(X, float)[: lat.n_nodes]
        x0, x1, y0, y1 = self.bounds
        big = 10 * max(x1 - x0, y1 - y0)
        self._geom(mj.mjtGeom.mjGEOM_BOX, [big, big, 0.05], [cx, cy, -st.layer_gap_mm - 3 * st.beam_mm],
                   st.background, emission=1.0, specular=0.0)
        r = st.beam_mm / 2
        L = lat.links
        if st.ghost:  # nearly unlit: emission dominates the shading of the thin capsules
            ghost = tuple(c / (1.0 if st.flat else 4.0) for c in st.ghost_rgb)
            for (i, j) in L:
                self._capsule(lat.X0[i], lat.X0[j], -st.layer_gap_mm - 2 * st.beam_mm, 0.3 * r, ghost,
                              specular=0.0, emission=1.0 if st.flat else 3.0)
        rgb = self.colors(density)
        for k, (i, j) in enumerate(L):
            self._capsule(X[i], X[j], self.link_z[k], r, rgb[k])
        hh = st.layer_gap_mm / 2 + r + 0.05
        for p in lat.pivots:
            self._geom(mj.mjtGeom.mjGEOM_CYLINDER, [st.pivot_mm / 2, hh, 0], [X[p, 0], X[p, 1], 0.0],
                       st.pivot_rgb, specular=0.2)
        for grip in (lat.left_grip, lat.right_grip):
            G = X[grip]
            inner_left = grip is lat.right_grip  # the right grip's lattice side is its left
            gx0, gx1 = G[:, 0].min(), G[:, 0].max()
            gx0 -= r + (0.4 if inner_left else 1.5)
            gx1 += r + (1.5 if inner_left else 0.4)
            gy0, gy1 = G[:, 1].min() - 2.0, G[:, 1].max() + 2.0
            self._geom(mj.mjtGeom.mjGEOM_BOX, [(gx1 - gx0) / 2, (gy1 - gy0) / 2, hh + 0.3],
                       [(gx0 + gx1) / 2, (gy0 + gy1) / 2, 0.0], st.grip_rgb, specular=0.25)
        buf = np.empty((h, w, 3), np.uint8)
        rect = mj.MjrRect(0, 0, w, h)
        self._ctx.make_current()
        mj.mjr_render(rect, self.scene, self._con)
        mj.mjr_readPixels(buf, None, rect, self._con)
        return np.ascontiguousarray(buf[::-1])


def _free(ctx, con):
    try:
        if con is not None:
            if ctx is not None and hasattr(ctx, "as_current"):
                with ctx.as_current():
                    con.free()
            else:
                con.free()
    finally:
        if ctx is not None:
            ctx.free()


# =============================================================================== compositing
_FONTS = {}


def _font(size: int, bold: bool = False):
    from PIL import ImageFont
    key = (size, bold)
    if key not in _FONTS:
        try:
            from matplotlib import font_manager
            path = font_manager.findfont(font_manager.FontProperties(family="DejaVu Sans",
                                                                     weight="bold" if bold else "normal"))
            _FONTS[key] = ImageFont.truetype(path, size)
        except Exception:  # noqa: BLE001 - any font is better than none
            _FONTS[key] = ImageFont.load_default(size)
    return _FONTS[key]


def _fit(text: str, font, max_w: float) -> str:
    """``text`` shortened with an ellipsis so that it is at most ``max_w`` pixels wide in ``font``."""
    if font.getlength(text) <= max_w:
        return text
    lo, hi = 0, len(text)
    while lo < hi:  # longest prefix that fits with the ellipsis
        mid = (lo + hi + 1) // 2
        if font.getlength(text[:mid].rstrip() + " …") <= max_w:
            lo = mid
        else:
            hi = mid - 1
    return text[:lo].rstrip(" ,;") + " …"


def _nice_ticks(vmax: float, n: int = 5) -> np.ndarray:
    from matplotlib.ticker import MaxNLocator
    t = MaxNLocator(n).tick_values(0.0, vmax)
    return t[(t >= -1e-12 * vmax) & (t <= vmax * (1 + 1e-9))]


def _tick_label(v: float, ticks) -> str:
    step = float(np.min(np.diff(ticks))) if len(ticks) > 1 else abs(v) or 1.0
    dec = max(0, int(-np.floor(np.log10(step) + 1e-9)))
    return f"{v:.{dec}f}"


def _draw_colorbar(img, box, vmax, lut, scale: float):
    """Vertical colour bar in ``box`` (x0, y0, x1, y1) px: title with units, gradient, ticks, the maximum."""
    from PIL import Image, ImageDraw
    x0, y0, x1, y1 = [int(round(v)) for v in box]
    dr = ImageDraw.Draw(img)
    f_lab, f_tick = _font(max(10, int(16 * scale))), _font(max(9, int(15 * scale)))
    ty = y0
    for t in ("strain energy", "density", f"({DENSITY_UNIT})"):
        dr.text((x0, ty), t, fill=(40, 40, 40), font=f_lab)
        ty += int(round(f_lab.size * 1.25))
    bx0, bx1 = x0, x0 + max(10, int(24 * scale))
    by0, by1 = ty + int(round(18 * scale)), y1
    hgt = max(2, by1 - by0)
    grad = lut[np.linspace(255, 0, hgt).round().astype(int)]
    bar = (np.repeat(grad[:, None, :], bx1 - bx0, axis=1) * 255).round().astype(np.uint8)
    img.paste(Image.fromarray(bar), (bx0, by0))
    dr.rectangle([bx0 - 1, by0 - 1, bx1, by0 + hgt], outline=(60, 60, 60), width=1)
    ticks = _nice_ticks(vmax)
    tx = bx1 + int(round(10 * scale))
    for v in ticks:
        yy = by0 + hgt - (v / vmax) * hgt
        dr.line([bx1, yy, bx1 + int(round(6 * scale)), yy], fill=(60, 60, 60), width=max(1, int(scale)))
        dr.text((tx, yy), _tick_label(v, ticks), fill=(40, 40, 40), font=f_tick, anchor="lm")
    top_tick = by0 + hgt - (ticks.max() / vmax) * hgt if len(ticks) else by0 + hgt
    if top_tick - by0 > 1.6 * f_tick.size:
        dr.line([bx1, by0, bx1 + int(round(6 * scale)), by0], fill=(60, 60, 60), width=max(1, int(scale)))
        dr.text((tx, by0), f"{vmax:.3g} max", fill=(40, 40, 40), font=f_tick, anchor="lm")


def _caption(h: History, k: int) -> str:
    """'λ = …  u = … mm  R = … N' of state k (no '-0.000')."""
    z = lambda v, d: round(float(v), d) + 0.0  # noqa: E731
    R = h.R_N[k]
    rtxt = f"R = {z(R, 4):.4f} N" if np.isfinite(R) else "R = n/a"
    return f"λ = {z(h.lam[k], 3):.3f}     u = {z(h.u_mm[k], 2):.2f} mm     {rtxt}"


def _layout(w: int, h: int):
    """Pixel regions of a frame (w × h): font scale, caption height, plot box, colour-bar box."""
    scale = min(w / 1280, h / 720)
    cap_h = int(round(max(40, 92 * scale)))
    bar_w = int(round(max(104, 170 * scale)))
    m = int(round(max(8, 22 * scale)))
    plot = (m, cap_h + m // 2, w - bar_w - m, h - m)
    bar = (w - bar_w + int(6 * scale), cap_h + m, w - m, h - 2 * m)
    return scale, cap_h, plot, bar


def _plot_size(w: int, h: int) -> tuple:
    _, _, (x0, y0, x1, y1), _ = _layout(w, h)
    return x1 - x0, y1 - y0


def _compose_frame(renderer: LatticeRenderer, h: History, k: int, size) -> np.ndarray:
    """Frame k of ``h`` at ``size`` (w, h): the rendered lattice in the plot box, caption, colour bar."""
    from PIL import Image, ImageDraw
    w, hh = size
    scale, cap_h, plot, bar = _layout(w, hh)
    vw, vh = renderer.fit((plot[2] - plot[0], plot[3] - plot[1]))
    pane = renderer.render(h.X[k], h.density[k], (vw, vh))  # only the world box: fewer pixels to shade
    img = Image.new("RGB", (w, hh), tuple(int(round(255 * c)) for c in renderer.style.background))
    img.paste(Image.fromarray(pane), ((plot[0] + plot[2] - vw) // 2, (plot[1] + plot[3] - vh) // 2))
    dr = ImageDraw.Draw(img)
    m = plot[0]
    dr.text((m, int(14 * scale)), _caption(h, k), fill=(20, 20, 20), font=_font(max(12, int(32 * scale)), True))
    if h.source:
        f = _font(max(9, int(16 * scale)))
        dr.text((m, int(58 * scale)), _fit(h.source, f, w - 2 * m), fill=(95, 95, 95), font=f)
    _draw_colorbar(img, bar, renderer.vmax, renderer.lut, scale)
    return np.asarray(img)


# =============================================================================== public drawing
def _vmax(h: History) -> float:
    d = h.density
    v = float(np.nanmax(d)) if d.size and np.isfinite(d).any() else 0.0
    return v if v > 0 else 1.0


def render_frames(history: History, size=(1280, 720), style: Style = Style(), vmax: float | None = None,
                  renderer: LatticeRenderer | None = None, progress=None) -> list:
    """One (height, width, 3) uint8 image per state of ``history``: lattice, caption, colour bar.

    The colour scale runs from 0 to ``vmax`` (default the largest link energy
    density of the history, N·mm/mm); the camera frames every state.
    """
    own = renderer is None
    size = (int(size[0]), int(size[1]))
    r = renderer or LatticeRenderer(history.lattice, _bounds(history.lattice, history.X, style),
                                    _plot_size(*size), _vmax(history) if vmax is None else vmax, style)
    try:
        r.open()
        out = []
        for k in range(len(history)):
            out.append(_compose_frame(r, history, k, size))
            if progress:
                progress(k + 1, len(history))
        return out
    finally:
        if own:
            r.close()


def _montage_panel(width: int, bounds) -> tuple:
    """(w, h) pixels of one montage panel: the plot width of a frame, the height of the world box."""
    scale = width / 1280
    pw = width - int(round(170 * scale)) - 2 * int(round(22 * scale))
    bw, bh = bounds[1] - bounds[0], bounds[3] - bounds[2]
    return pw, int(round(min(pw * bh / bw, 0.9 * pw)))


def render_montage(history: History, width: int = 1280, style: Style = Style(), vmax: float | None = None,
                   title: str | None = None, renderer: LatticeRenderer | None = None, bounds=None) -> np.ndarray:
    """The states of ``history`` stacked in one column with a shared colour bar (the paper's Fig. 15).

    Each panel is labelled (a), (b), … with λ, u and R.  ``bounds`` (mm) is the
    world box every panel shows (default: that of the states drawn).
    Returns an (H, width, 3) uint8 image.
    """
    from PIL import Image, ImageDraw
    lat = history.lattice
    bounds = bounds or _bounds(lat, history.X, style)
    scale = width / 1280
    m = int(round(22 * scale))
    bar_w = int(round(170 * scale))
    pw, ph = _montage_panel(width, bounds)
    if renderer is not None:
        pw, ph = min(pw, renderer.width), min(ph, renderer.height)
    lab_h = int(round(40 * scale))
    title_h = int(round(88 * scale))
    n = len(history)
    H = title_h + n * (lab_h + ph) + (n - 1) * int(10 * scale) + m
    vmax = _vmax(history) if vmax is None else vmax
    own = renderer is None
    r = renderer or LatticeRenderer(lat, bounds, (pw, ph), vmax, style)
    try:
        r.open()
        img = Image.new("RGB", (width, H), tuple(int(round(255 * c)) for c in style.background))
        dr = ImageDraw.Draw(img)
        dr.text((m, int(12 * scale)), title or "History of deformation (colour: strain energy density)",
                fill=(20, 20, 20), font=_font(max(12, int(28 * scale)), True))
        if history.source:
            f = _font(max(9, int(16 * scale)))
            dr.text((m, int(52 * scale)), _fit(history.source, f, width - 2 * m), fill=(95, 95, 95), font=f)
        y = title_h
        for k in range(n):
            lab = f"({chr(ord('a') + k % 26)})  " + _caption(history, k)
            dr.text((m, y + lab_h // 2), lab, fill=(25, 25, 25), font=_font(max(10, int(24 * scale))), anchor="lm")
            y += lab_h
            pane = r.render(history.X[k], history.density[k], (pw, ph))
            img.paste(Image.fromarray(pane), (m, y))
            y += ph + int(10 * scale)
        _draw_colorbar(img, (width - bar_w + int(6 * scale), title_h + lab_h, width - m, y - int(10 * scale)),
                       vmax, r.lut, 1.15 * scale)
        return np.asarray(img)
    finally:
        if own:
            r.close()


def _check_mp4():
    try:
        import imageio  # noqa: F401
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        raise RenderError("MP4 needs an ffmpeg encoder: pip install imageio imageio-ffmpeg "
                          "(or use --format gif)") from None


def _save_png(img, path, level):
    from PIL import Image
    Image.fromarray(img).save(path, compress_level=level)
    return path


def _gif_palette(frames):
    """One 256-colour palette for every frame (no flicker): white, a grey ramp, and the frames' own colours."""
    from PIL import Image
    picks = sorted({len(frames) // 3, (2 * len(frames)) // 3, len(frames) - 1})
    px = np.concatenate([frames[i].reshape(-1, 3) for i in picks])
    px = px[np.ptp(px.astype(int), axis=1) > 12]  # coloured pixels only (greys come from the ramp)
    fixed = [(255, 255, 255)] + [(g, g, g) for g in np.linspace(0, 232, 30).round().astype(int)]
    pal = list(fixed)
    if len(px):
        px = px[:: max(1, len(px) // 200000)]
        q = Image.fromarray(px[None, :, :]).quantize(colors=256 - len(fixed), method=Image.Quantize.MEDIANCUT,
                                                     dither=Image.Dither.NONE)
        cols = np.array(q.getpalette()[: 3 * (256 - len(fixed))]).reshape(-1, 3)
        pal += [tuple(c) for c in cols]
    pal += [(0, 0, 0)] * (256 - len(pal))
    img = Image.new("P", (1, 1))
    img.putpalette([int(v) for c in pal[:256] for v in c])
    return img


def write_animation(frames, path, fps: float = 12.0, hold_last_s: float = 1.0, pool=None) -> Path:
    """Write frames (list of (h, w, 3) uint8) as a GIF (Pillow) or MP4 (imageio-ffmpeg), by suffix.

    ``fps`` frames per second; the last frame is held ``hold_last_s`` s.
    ``pool`` (an executor) quantises GIF frames in parallel.
    """
    from PIL import Image
    path = Path(path)
    if path.suffix.lower() == ".mp4":
        _check_mp4()
        try:
            import imageio.v2 as imageio
        except ImportError:  # imageio < 2.16
            import imageio
        with imageio.get_writer(str(path), fps=fps, codec="libx264", quality=8, macro_block_size=1,
                                pixelformat="yuv420p") as wr:
            for f in frames:
                hh, ww = f.shape[:2]
                wr.append_data(np.ascontiguousarray(f[: hh - hh % 2, : ww - ww % 2]))
            for _ in range(int(round(hold_last_s * fps))):
                wr.append_data(np.ascontiguousarray(frames[-1][: hh - hh % 2, : ww - ww % 2]))
        return path
    if path.suffix.lower() != ".gif":
        raise RenderError(f"{path}: animations are .gif or .mp4")
    ims = [Image.fromarray(f) for f in frames]
    pal = _gif_palette(frames)
    quant = lambda im: im.quantize(palette=pal, dither=Image.Dither.NONE)  # noqa: E731
    q = list(pool.map(quant, ims)) if pool is not None else [quant(im) for im in ims]
    dur = [int(round(1000 / fps))] * len(q)
    dur[-1] += int(round(1000 * hold_last_s))
    q[0].save(path, save_all=True, append_images=q[1:], duration=dur, loop=0, optimize=False, disposal=1)
    return path


# =============================================================================== the job
def _parse_source(source):
    """'recording' | 'model' | 'path' | 'simulation' | 'history' and the loaded object."""
    from .reference import PathResult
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
        from .recording import read_recording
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
        lam_all = obj.u_mm / um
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


def render_history(source, outdir, frames: int = 50, lambdas=DEFAULT_LAMBDAS, size=(1280, 720),
                   fmt: str = "gif", style: Style = Style(), stiffness=None, u_max=None, fps: float | None = None,
                   progress: bool = False, prefix: str = "", stiffness_from: str = "given") -> dict:
    """Render a deformation history into ``outdir``; returns the files written.

    Parameters
    ----------
    source : PathResult | SimResult | Recording | History | path
        See :func:`load_history` (a path is ``model.xml`` or a recording).
    outdir : path
        Folder (created).
    frames : int
        Number of frames (λ from 0 to 1).
    lambdas : sequence of float
        Load factors of the montage (the paper's Fig. 15: 0.25, 0.5, 0.75, 1).
    size : (width, height)
        Frame size, pixels.
    fmt : {'gif', 'mp4', 'png'}
        Animation format; 'png' writes the frames and the montage only.
    style : Style
    stiffness, u_max, stiffness_from : for recordings, see :func:`history_from_recording`.
    fps : float
        Animation frame rate (default: the history plays in about 5 s).
    progress : bool
        Progress lines on stderr.
    prefix : str
        Prefix of every file name (e.g. ``"history_"``).

    Returns
    -------
    dict
        ``frames`` (list of PNG paths), ``montage`` (PNG path), ``animation``
        (path or None), ``seconds`` (dict: ``states`` for loading/simulating,
        ``render`` for drawing and writing), ``backend`` (the MUJOCO_GL used),
        ``vmax`` (top of the colour scale, N·mm/mm), ``source`` (where the states came from).

    Raises
    ------
    RenderError
        No OpenGL backend (the message names MUJOCO_GL and what to install),
        MP4 without imageio-ffmpeg, a bad size or format.
    """
    from PIL import Image
    fmt = str(fmt).lower()
    if fmt not in FORMATS:
        raise RenderError(f"format {fmt!r}: use one of {', '.join(FORMATS)}")
    w, hgt = (int(size[0]), int(size[1]))
    if w < 64 or hgt < 64 or w > 8192 or hgt > 8192:
        raise RenderError(f"size {w}x{hgt}: width and height must be between 64 and 8192 pixels")
    if fmt == "mp4":
        _check_mp4()
    t0 = time.perf_counter()
    hist, mont = load_history(source, frames, lambdas, stiffness, u_max, progress, stiffness_from)
    t1 = time.perf_counter()
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    vmax = max(_vmax(hist), _vmax(mont)) if len(mont) else _vmax(hist)
    bounds = _bounds(hist.lattice, np.concatenate([hist.X, mont.X]) if len(mont) else hist.X, style)
    say = (lambda s: print(s, file=sys.stderr, flush=True)) if progress else (lambda s: None)
    wrote = {"frames": [], "montage": None, "animation": None}
    pw, ph = _plot_size(w, hgt)
    r = LatticeRenderer(hist.lattice, bounds, (pw, max(ph, _montage_panel(w, bounds)[1])), vmax, style)
    imgs = []
    nd = max(3, len(str(len(hist) - 1)))
    # PNG encoding (zlib, GIL released) overlaps with rendering the next frame
    with ThreadPoolExecutor(max_workers=2) as pool:
        jobs = []
        try:
            r.open()
            say(f"rendering {len(hist)} frames {w}x{hgt} (MUJOCO_GL={r.backend}) into {out}")
            for k in range(len(hist)):
                img = _compose_frame(r, hist, k, (w, hgt))
                imgs.append(img)
                p = out / f"{prefix}frame_{k:0{nd}d}.png"
                jobs.append(pool.submit(_save_png, img, p, 1))
                wrote["frames"].append(p)
                if progress and ((k + 1) % 10 == 0 or k + 1 == len(hist)):
                    say(f"  frame {k + 1}/{len(hist)}")
            if len(mont):
                mimg = render_montage(mont, w, style, vmax, renderer=r, bounds=bounds)
                p = out / f"{prefix}montage.png"
                jobs.append(pool.submit(_save_png, mimg, p, 3))
                wrote["montage"] = p
        finally:
            r.close()
            for j in jobs:
                j.result()
        if fmt in ("gif", "mp4"):
            fps = fps or float(np.clip(len(imgs) / 5.0, 4.0, 25.0))
            wrote["animation"] = write_animation(imgs, out / f"{prefix}history.{fmt}", fps, pool=pool)
    t2 = time.perf_counter()
    wrote["seconds"] = {"states": t1 - t0, "render": t2 - t1}
    wrote["backend"] = r.backend
    wrote["vmax"] = vmax
    wrote["source"] = hist.source
    return wrote


def paper_stage(out, ctx: dict) -> list:
    """A stage for ``panto-mj paper``: the rendered history of the specimen (the paper's Fig. 15).

    Draws the best-fit reference path (``ctx['results']['best_fit']`` when the
    reference stage ran, else solved here: a = 6.5 N/mm, b = 2.0 N·mm,
    s = 2.2 N·mm) into ``out/history/``: 50 frames 1280×720, ``montage.png``
    (λ = 0.25, 0.5, 0.75, 1) and ``history.gif``.  Without an OpenGL backend
    the stage is skipped: the reason goes to ``ctx['summary']['render']`` and
    is printed; nothing is raised.  Returns the paths written.
    """
    from .lattice import paper_specimen
    from .model import build_model
    from .reference import solve_path
    res = (ctx.get("results") or {}).get("best_fit")
    if res is None:
        res = solve_path(build_model(paper_specimen(), BEST_FIT), 50, "riks", raise_on_failure=True)
    try:
        w = render_history(res, Path(out) / "history", frames=50, lambdas=DEFAULT_LAMBDAS, size=(1280, 720),
                           fmt="gif")
    except RenderError as exc:
        print(f"skipped: {exc}")
        ctx.setdefault("summary", {})["render"] = {"skipped": str(exc)}
        return []
    ctx.setdefault("summary", {})["render"] = {
        "frames": len(w["frames"]), "size": [1280, 720], "backend": w["backend"],
        "vmax_energy_density_N": w["vmax"], "seconds": w["seconds"], "source": w["source"]}
    print(f"rendered {len(w['frames'])} frames with MUJOCO_GL={w['backend']} in {sum(w['seconds'].values()):.1f} s; "
          f"colour scale 0 to {w['vmax']:.4g} N·mm/mm")
    fr = w["frames"]
    return [f"{fr[0].parent}/frame_*.png ({len(fr)} frames)", str(w["montage"]), str(w["animation"])]
