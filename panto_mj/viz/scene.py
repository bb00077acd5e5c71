"""Drawing one state of a lattice with MuJoCo: :class:`Style` and :class:`LatticeRenderer`.

:class:`LatticeRenderer` draws one state with MuJoCo's OpenGL renderer into
an offscreen buffer: links as capsules on the two fiber layers, pivots as
cylinders, grips as boxes, the reference configuration as a faint ghost,
through an orthographic top camera that frames the whole history.  Links are
coloured by strain energy density, energy / reference link length
(N·mm/mm = N), on one colour scale for the whole history (0 → the largest
density of the history, so the most strained link of the history is drawn in
the top colour).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .gl import RenderError, _backend_help, _candidates, _context_class, _free, _import_mujoco
from ..model.lattice import Lattice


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
    broken_rgb : tuple
        Colour of broken links (drawn thin) and of the rings on a broken pivot's two layer
        points; magenta is in none of the usual colour maps.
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
    broken_rgb: tuple = (1.0, 0.0, 1.0)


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
        Colours and sizes of the drawing.

    Notes
    -----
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
        # fiber layer of every link: +45° fibers on top (as in panto_mj.twin)
        z = []
        X0 = lattice.X0
        for nodes in lattice.fibers:
            dd = X0[nodes[-1]] - X0[nodes[0]]
            z += [(1 if dd[0] * dd[1] > 0 else -1) * style.layer_gap_mm / 2] * (len(nodes) - 1)
        self.link_z = np.array(z)

    # ------------------------------------------------------------ life cycle
    def open(self) -> "LatticeRenderer":
        """Build the visual world and start the GL context (EGL, then OSMesa; see :mod:`panto_mj.viz.gl`)."""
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
        self.scene = mujoco.MjvScene(self.m, maxgeom=2 * nl + 2 * len(self.lattice.pivots) + 16)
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

    def render(self, X, density, view=None, box=None, pairs=None, broken_links=None,
               broken_pivots=None) -> np.ndarray:
        """Draw the lattice at points X (points, 2) mm with links coloured by ``density`` (N·mm/mm).

        ``view`` (w, h) is the image size (default the full buffer); ``box``
        (x0, y0, x1, y1) the pixel box the world bounds are fitted into
        (default the whole view).  Through rupture: ``pairs`` (links, 2) are
        the points each link joins (default the lattice's links), ``broken_links``
        (links,) bool the links drawn thin in ``Style.broken_rgb``, and
        ``broken_pivots`` (n_main,) int the −45° layer point of each broken
        pivot (−1: intact): no cylinder there, a ring on each layer point.
        Returns (h, w, 3) uint8.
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
        X = np.asarray(X, float)
        X = X if pairs is not None else X[: lat.n_nodes]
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
        P = L if pairs is None else np.asarray(pairs, int)
        cut = np.zeros(len(L), bool) if broken_links is None else np.asarray(broken_links, bool)
        for k, (i, j) in enumerate(P):
            if cut[k]:
                self._capsule(X[i], X[j], self.link_z[k], 0.45 * r, st.broken_rgb, specular=0.0, emission=0.6)
            else:
                self._capsule(X[i], X[j], self.link_z[k], r, rgb[k])
        hh = st.layer_gap_mm / 2 + r + 0.05
        split = np.full(lat.n_main, -1) if broken_pivots is None else np.asarray(broken_pivots, int)
        for p in lat.pivots:
            if split[p] < 0:
                self._geom(mj.mjtGeom.mjGEOM_CYLINDER, [st.pivot_mm / 2, hh, 0], [X[p, 0], X[p, 1], 0.0],
                           st.pivot_rgb, specular=0.2)
                continue
            # broken: the +45° layer keeps point p (top), the −45° layer has its own point (bottom)
            for q, z in ((p, st.layer_gap_mm / 2), (split[p], -st.layer_gap_mm / 2)):
                self._geom(mj.mjtGeom.mjGEOM_CYLINDER, [0.75 * st.pivot_mm, 0.05, 0],
                           [X[q, 0], X[q, 1], z + r + 0.1], st.broken_rgb, specular=0.0, emission=0.6)
        for grip in (lat.left_grip, lat.right_grip):
            if len(grip) == 0:      # a point load has no right grip
                continue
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
