"""Recordings in the ``panto-recording/1`` format (``docs/recording-format.md``).

The project's extension of ``shared/recording-format.md`` (every file valid
there stays valid and means the same): ``specimen.fiber_angle_deg`` (default
90) and a top-level ``test`` object (absent: bias extension) saying what
``u_mm``/``R_N`` are the travel and reaction of.

``NAME.json`` holds the metadata, ``NAME.csv`` the samples (``u_mm``, ``R_N``,
optional ``t_s``, ``x<k>_mm``/``y<k>_mm``; other columns kept unused).  Every
problem found raises :class:`RecordingError` naming the file, the line (1-based,
comments included) or JSON key, and what was expected.  Rewriting is lossless
(columns in original order, unknown keys, NaNs, ``#`` comments moved to the top);
numbers are written ``%.10g``, or with all digits where that would round.
"""
from __future__ import annotations

import json
import math
import numbers
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..model.lattice import Lattice
from ..model.loading import BIAS, LoadCase

__all__ = ["Recording", "RecordingError", "read_recording", "write_recording",
           "make_recording", "FORMAT", "SPECIMEN_KEYS", "SIGMA_CHANNELS"]

FORMAT = "panto-recording/1"
SPECIMEN_KEYS = ("nx", "ny", "pitch_mm", "subdivisions")
SPECIMEN_OPTIONAL = ("fiber_angle_deg", "mass")
SIGMA_CHANNELS = ("R_N", "xy_mm")
HOLD_TOL_MM = 1e-6
_META_KEYS = ("format", "specimen", "test", "description", "sigma")
_CORE = ("t_s", "u_mm", "R_N")
_POS = re.compile(r"^([xy])(\d+)_mm$")


class RecordingError(ValueError):
    """A recording (files or in-memory data) breaks the panto-recording/1 format."""


@dataclass(eq=False)
class Recording:
    """One test: metadata and samples (n = number of samples).

    Attributes
    ----------
    path : Path or None -- stem ``NAME`` of the files (no extension); None if built in memory.
    specimen : dict -- the JSON ``specimen`` (nx, ny, pitch_mm in mm, subdivisions).
    lattice : Lattice -- the lattice ``specimen`` names.
    description : str -- free text.
    sigma : dict -- channel -> one standard deviation: ``R_N`` in N, ``xy_mm`` in mm; may be empty.
    meta_extra : dict -- unknown top-level JSON keys, written back unchanged.
    t_s : ndarray (n,) or None -- time since the start, s, strictly increasing; None = quasi-static.
    u_mm : ndarray (n,) -- imposed x-displacement of the right grip, mm; finite (the control).
    R_N : ndarray (n,) -- reaction on the right grip along x, N, positive in tension; NaN allowed.
    xy : ndarray (n, n_main, 2) or None -- main-node positions, mm (``xy[:, k-1]`` is node k);
        NaN where not recorded; None without position columns.
    tracked_nodes : list of int -- sorted 1-based main nodes that have x/y columns.
    extra_columns : dict -- name -> ndarray (n,) of unused columns (e.g. ``Ea_Nmm``, N·mm).
    columns : list of str -- column order for writing (as read); unlisted columns go last.
    comments : list of str -- ``#`` lines of the CSV, written back before the header.
    test : LoadCase -- the test (JSON ``test``; bias extension when absent): ``u_mm`` is the
        machine's travel and ``R_N`` its reaction along the test's direction.
    mass : Inertia or None -- the JSON ``specimen.mass`` (line density g/mm, pivot mass g): a dynamic
        recording, analysed with inertia (``t_s`` required); None: quasi-static.
    substeps : int or None -- not in the files: time steps per sample interval of the dynamic forward
        model, set by an analysis that resolved the time step for this recording
        (:func:`panto_mj.identify.dynamic_forward.resolve_substeps`); None: the forward model's default.
    """

    path: Path | None
    specimen: dict
    lattice: Lattice
    description: str
    sigma: dict
    meta_extra: dict
    t_s: np.ndarray | None
    u_mm: np.ndarray
    R_N: np.ndarray
    xy: np.ndarray | None
    tracked_nodes: list
    extra_columns: dict
    columns: list = field(default_factory=list)
    comments: list = field(default_factory=list)
    test: LoadCase = BIAS
    mass: object = None
    substeps: int | None = None

    @property
    def n_samples(self) -> int:
        """Number of samples (CSV data rows)."""
        return len(self.u_mm)

    @property
    def has_positions(self) -> bool:
        """True if some main node has position columns."""
        return self.xy is not None and len(self.tracked_nodes) > 0

    def phases(self, tol_mm: float = HOLD_TOL_MM) -> np.ndarray:
        """Per-sample label 'loading' (u increasing), 'unloading' or 'hold'.

        Sample i > 0 is labelled from Δu = u[i] − u[i−1] (mm): 'hold' when
        |Δu| ≤ ``tol_mm`` (mm).  The first sample takes the label of the second.
        """
        lab = np.full(self.n_samples, "hold", dtype="<U9")
        if self.n_samples >= 2:
            du = np.diff(self.u_mm)
            lab[1:][du > tol_mm] = "loading"
            lab[1:][du < -tol_mm] = "unloading"
            lab[0] = lab[1]
        return lab

    def positions_mask(self) -> np.ndarray:
        """Bool (n, n_main): True where both coordinates of a node are recorded."""
        if self.xy is None:
            return np.zeros((self.n_samples, self.lattice.n_main), bool)
        return np.isfinite(self.xy).all(axis=2)


# ---------------------------------------------------------------- metadata
def _need(ok, msg: str) -> None:
    if not ok:
        raise RecordingError(msg)


def _real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def _mass_from(spec, where: str):
    """The ``specimen.mass`` object as an Inertia (None when absent: a quasi-static recording)."""
    if not isinstance(spec, dict) or "mass" not in spec:
        return None
    from ..model.inertia import Inertia
    try:
        return Inertia.from_json(spec["mass"])
    except ValueError as e:              # InputError
        raise RecordingError(f"{where}key 'specimen.mass': {e}") from None


def _lattice_from(spec, where: str) -> Lattice:
    allowed = ", ".join(SPECIMEN_KEYS + SPECIMEN_OPTIONAL)
    _need(isinstance(spec, dict), f"{where}key 'specimen' is {spec!r}; expected an object with "
          f"keys {allowed}")
    spec = {k: v for k, v in spec.items() if k != "mass"}      # specimen.mass: see _mass_from
    unknown = ", ".join(repr(k) for k in spec if k not in SPECIMEN_KEYS + SPECIMEN_OPTIONAL)
    _need(not unknown, f"{where}key 'specimen' has unknown key(s) {unknown}; allowed keys are {allowed}")
    missing = ", ".join(repr(k) for k in SPECIMEN_KEYS if k not in spec)
    _need(not missing, f"{where}key 'specimen' lacks key(s) {missing}; expected all of "
          f"{', '.join(SPECIMEN_KEYS)} (and optionally {', '.join(SPECIMEN_OPTIONAL)})")
    for k, v in spec.items():
        _need(_real(v), f"{where}key 'specimen.{k}' is {v!r}; expected a number")
    try:
        return Lattice(**spec)
    except (ValueError, TypeError) as e:  # LatticeError is a ValueError
        raise RecordingError(f"{where}key 'specimen': {e}") from None


def _check_sigma(sigma, where: str) -> dict:
    _need(isinstance(sigma, dict), f"{where}key 'sigma' is {sigma!r}; expected an object mapping "
          f"channels ({', '.join(SIGMA_CHANNELS)}) to standard deviations")
    for ch, v in sigma.items():
        _need(ch in SIGMA_CHANNELS,
              f"{where}key 'sigma.{ch}': unknown channel; allowed channels are R_N (N), xy_mm (mm)")
        _need(_real(v) and math.isfinite(v) and v > 0, f"{where}key 'sigma.{ch}' is {v!r}; expected a "
              f"positive number (one standard deviation, in the channel's unit)")
    return {ch: float(v) for ch, v in sigma.items()}


def _read_meta(jpath: Path):
    where = f"{jpath}: "
    try:
        meta = json.loads(jpath.read_text(encoding="utf-8-sig"))
    except json.JSONDecodeError as e:
        raise RecordingError(f"{where}line {e.lineno}, column {e.colno}: not valid JSON ({e.msg}); "
                             f"expected one JSON object") from None
    _need(isinstance(meta, dict),
          f"{where}expected a JSON object {{...}} at the top level, got {type(meta).__name__}")
    _need("format" in meta, f"{where}key 'format' is missing; expected \"format\": \"{FORMAT}\"")
    _need(meta["format"] == FORMAT, f"{where}key 'format' is {meta['format']!r}; expected {FORMAT!r}")
    _need("specimen" in meta, f"{where}key 'specimen' is missing; expected an object with keys "
          f"{', '.join(SPECIMEN_KEYS)}")
    lattice = _lattice_from(meta["specimen"], where)
    description = meta.get("description", "")
    _need(isinstance(description, str), f"{where}key 'description' is {description!r}; expected a string")
    sigma = _check_sigma(meta.get("sigma", {}), where)
    test = _test_from(meta.get("test"), lattice, where)
    extra = {k: v for k, v in meta.items() if k not in _META_KEYS}
    mass = _mass_from(meta["specimen"], where)
    return meta["specimen"], lattice, description, sigma, extra, test, mass


def _test_from(obj, lattice: Lattice, where: str) -> LoadCase:
    """The JSON ``test`` object (None: bias extension), checked against the specimen."""
    try:
        test = LoadCase.from_json(obj)
        if test.kind == "point_load":
            test.loaded_node(test.lattice(lattice))
    except ValueError as e:  # LoadCaseError
        raise RecordingError(f"{where}key 'test': {e}") from None
    return test


def _check_travel(test: LoadCase, u, lines, where: str) -> None:
    """Compression travels toward −x: u_mm ≤ 0 in every row."""
    if test.kind == "compression" and (bad := np.flatnonzero(u > 0)).size:
        r = int(bad[0])
        raise RecordingError(f"{where}line {lines[r]}: u_mm = {u[r]:.10g} mm > 0, but the test is "
                             f"compression (the grip travels toward −x, u_mm ≤ 0); use kind "
                             f"bias_extension for a recording that goes into tension")


# ----------------------------------------------------------------- samples
def _read_samples(cpath: Path, lattice: Lattice) -> dict:
    where = f"{cpath}: "
    comments, header, hline, rows, lines = [], None, 0, [], []
    with open(cpath, encoding="utf-8-sig") as f:
        for ln, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if line.lstrip().startswith("#"):
                comments.append(line)
            elif line.strip() and header is None:
                header, hline = [c.strip() for c in line.split(",")], ln
            elif line.strip():
                rows.append([c.strip() for c in line.split(",")])
                lines.append(ln)
                _need(len(rows[-1]) == len(header), f"{where}line {ln}: {len(rows[-1])} cells; "
                      f"expected {len(header)}, one per column of the header (line {hline})")
    _need(header is not None, f"{where}no header row; expected a line of column names including "
          f"u_mm and R_N, then one row per sample")
    at = f"{where}line {hline}: "
    seen, pos = {}, {}
    for c, h in enumerate(header):
        _need(h, f"{at}column {c + 1} has an empty name; expected a column name")
        if h in seen:
            raise RecordingError(f"{at}column name '{h}' appears twice (columns {seen[h] + 1} and "
                                 f"{c + 1}); expected unique names")
        seen[h] = c
        if m := _POS.match(h):
            ax, k = m.group(1), int(m.group(2))
            _need(1 <= k <= lattice.n_main, f"{at}column '{h}' names main node {k}, but the "
                  f"{lattice.nx}x{lattice.ny} lattice has main nodes 1..{lattice.n_main}")
            if (k, ax) in pos:
                raise RecordingError(f"{at}columns '{header[pos[k, ax]]}' and '{h}' both give {ax} "
                                     f"of main node {k}; expected one column")
            pos[k, ax] = c
    for (k, ax), c in pos.items():
        other = "y" if ax == "x" else "x"
        _need((k, other) in pos, f"{at}column '{header[c]}' has no matching '{other}{k}_mm'; "
              f"a node position needs both x and y columns")
    for req in ("u_mm", "R_N"):
        _need(req in seen, f"{at}required column '{req}' is missing; the header has {', '.join(header)}")
    _need(rows, f"{where}no data rows after the header (line {hline}); expected at least one sample")
    data = np.empty((len(rows), len(header)))
    for r, (cells, ln) in enumerate(zip(rows, lines)):
        for c, cell in enumerate(cells):
            try:
                data[r, c] = float(cell) if cell else math.nan
            except ValueError:
                raise RecordingError(f"{where}line {ln}: column '{header[c]}': cannot read {cell!r} as "
                                     f"a number; expected a number, 'nan' or an empty cell") from None
    col = {h: data[:, c] for h, c in seen.items()}
    u, t = col["u_mm"], col.get("t_s")
    for name, v, why in (("u_mm", u, "u_mm is the imposed grip displacement (the control) and must be "
                                     "a finite number of mm in every row"),
                         ("t_s", t, "when t_s is present every row needs a finite time in s")):
        if v is not None and not np.isfinite(v).all():
            r = int(np.flatnonzero(~np.isfinite(v))[0])
            raise RecordingError(f"{where}line {lines[r]}: {name} is "
                                 f"{rows[r][seen[name]] or 'empty'!r}; {why}")
    if t is not None and (bad := np.flatnonzero(np.diff(t) <= 0)).size:
        r = int(bad[0]) + 1
        raise RecordingError(f"{where}line {lines[r]}: t_s = {t[r]:.10g} s is not greater than t_s = "
                             f"{t[r - 1]:.10g} s on line {lines[r - 1]}; expected t_s strictly increasing")
    tracked, xy = sorted({k for k, _ in pos}), None
    if tracked:
        xy = np.full((len(rows), lattice.n_main, 2), np.nan)
        for (k, ax), c in pos.items():
            xy[:, k - 1, "xy".index(ax)] = data[:, c]
    canon = [f"{m.group(1)}{int(m.group(2))}_mm" if (m := _POS.match(h)) else h for h in header]
    extra = {h: col[h] for h in header if h not in _CORE and not _POS.match(h)}
    return dict(t_s=t, u_mm=u, R_N=col["R_N"], xy=xy, tracked_nodes=tracked,
                extra_columns=extra, columns=canon, comments=comments), lines


# --------------------------------------------------------------- public API
def _paths(path):
    p = Path(path)
    stem = p.with_suffix("") if p.suffix in (".csv", ".json") else p
    return stem, Path(f"{stem}.json"), Path(f"{stem}.csv")


def read_recording(path) -> Recording:
    """Read ``NAME.json`` and ``NAME.csv``; ``path`` is ``NAME``, ``NAME.csv`` or ``NAME.json``.

    Raises :class:`RecordingError` (a ValueError) on any departure from the format.
    """
    stem, jpath, cpath = _paths(path)
    missing = " and ".join(str(p) for p in (jpath, cpath) if not p.is_file())
    _need(not missing, f"{missing}: file not found; a recording is two files side by side, "
          f"{jpath.name} (metadata) and {cpath.name} (samples)")
    specimen, lattice, description, sigma, extra, test, mass = _read_meta(jpath)
    samples, lines = _read_samples(cpath, lattice)
    _check_travel(test, samples["u_mm"], lines, f"{cpath}: ")
    _need(mass is None or samples["t_s"] is not None,
          f"{cpath}: the recording has specimen.mass in {jpath.name} (a dynamic test, analysed with inertia) "
          f"but no t_s column; add the time of every sample in s (t_s), or remove specimen.mass to analyse "
          f"it quasi-statically")
    return Recording(stem, specimen, lattice, description, sigma, extra, **samples, test=test, mass=mass)


def _fmt(v: float) -> str:
    if math.isnan(v):
        return "nan"
    s = "%.10g" % v
    return s if float(s) == v else repr(float(v))


def write_recording(rec: Recording, path) -> tuple[Path, Path]:
    """Write ``rec`` to ``NAME.json`` and ``NAME.csv`` (``path`` as in :func:`read_recording`).

    Columns keep the order of ``rec.columns``; the others follow.  Returns the
    (json, csv) paths written.
    """
    _check(rec, "write_recording")
    _, jpath, cpath = _paths(path)
    avail = {"t_s": rec.t_s} if rec.t_s is not None else {}
    avail["u_mm"], avail["R_N"] = rec.u_mm, rec.R_N
    for k in rec.tracked_nodes:
        avail[f"x{k}_mm"], avail[f"y{k}_mm"] = rec.xy[:, k - 1, 0], rec.xy[:, k - 1, 1]
    avail.update(rec.extra_columns)
    names = [c for c in dict.fromkeys(rec.columns) if c in avail] + [c for c in avail if c not in rec.columns]
    table = np.column_stack([np.asarray(avail[c], float) for c in names]).tolist()
    out = [c if c.startswith("#") else "#" + c for c in rec.comments] + [",".join(names)]
    out += [",".join(map(_fmt, row)) for row in table]
    meta = {"format": FORMAT, "specimen": rec.specimen}
    if (test := rec.test.to_json()) is not None:
        meta["test"] = test
    meta.update({"description": rec.description, "sigma": rec.sigma, **rec.meta_extra})
    jpath.write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")
    cpath.write_text("\n".join(out) + "\n", encoding="utf-8")
    return jpath, cpath


def _arr(x, name: str, where: str) -> np.ndarray:
    try:
        return np.array(x, dtype=float)
    except (TypeError, ValueError) as e:
        raise RecordingError(f"{where}: {name} is not an array of numbers ({e})") from None


def _check(rec: Recording, where: str) -> None:
    """Consistency of an in-memory recording (shapes, control, names)."""
    lat, spec, n = rec.lattice, rec.specimen, np.size(rec.u_mm)
    _need(isinstance(lat, Lattice), f"{where}: lattice is {lat!r}; expected a Lattice")
    _need(isinstance(spec, dict) and set(SPECIMEN_KEYS) <= set(spec) <= set(SPECIMEN_KEYS + SPECIMEN_OPTIONAL)
          and all(spec.get(k, 90.0 if k == "fiber_angle_deg" else None) == v for k, v in lat.spec().items())
          and (rec.mass is None) == ("mass" not in spec)
          and float(spec.get("fiber_angle_deg", 90.0)) == lat.fiber_angle_deg,
          f"{where}: specimen {spec!r} does not match the lattice {lat.spec()}")
    _need(isinstance(rec.description, str), f"{where}: description is {rec.description!r}; expected a string")
    _check_sigma(rec.sigma, f"{where}: ")
    _need(not set(rec.meta_extra) & set(_META_KEYS), f"{where}: meta_extra repeats a key of {_META_KEYS}")
    u = np.asarray(rec.u_mm, float)
    _need(u.ndim == 1 and n > 0 and np.isfinite(u).all(), f"{where}: u_mm must be a non-empty 1-D "
          f"array of finite mm (the imposed control); got shape {u.shape}, {np.isnan(u).sum()} NaN")
    _need(isinstance(rec.test, LoadCase), f"{where}: test is {rec.test!r}; expected a LoadCase")
    _test_from(rec.test.to_json(), lat, f"{where}: ")
    _check_travel(rec.test, u, [f"{i + 1} (sample)" for i in range(n)], f"{where}: ")
    _need(np.shape(rec.R_N) == (n,), f"{where}: R_N has shape {np.shape(rec.R_N)}; expected ({n},) like u_mm")
    t = rec.t_s
    _need(t is None or (np.shape(t) == (n,) and np.isfinite(t).all() and (np.diff(t) > 0).all()),
          f"{where}: t_s must have shape ({n},), finite s, strictly increasing")
    _need(rec.mass is None or t is not None, f"{where}: a recording with a mass (specimen.mass, dynamic) "
          f"needs t_s, the time of every sample in s")
    nodes, nm = list(rec.tracked_nodes), lat.n_main
    _need(nodes == sorted(set(nodes)) and all(1 <= k <= nm for k in nodes),
          f"{where}: tracked_nodes {nodes} must be sorted unique node numbers in 1..{nm}")
    _need((rec.xy is None) == (not nodes), f"{where}: xy must be None exactly when tracked_nodes is empty")
    if rec.xy is not None:
        _need(np.shape(rec.xy) == (n, nm, 2), f"{where}: xy has shape {np.shape(rec.xy)}; expected "
              f"({n}, {nm}, 2) (samples, main nodes, x/y in mm)")
        untracked = np.setdiff1d(np.arange(1, nm + 1), nodes)
        _need(not np.isfinite(rec.xy[:, untracked - 1]).any(),
              f"{where}: xy has values for nodes outside tracked_nodes {nodes}")
    for name, c in rec.extra_columns.items():
        _need(name and name not in _CORE and not _POS.match(name) and not set(name) & set(",#\n\r"),
              f"{where}: extra column name {name!r} is reserved or cannot be written")
        _need(np.shape(c) == (n,), f"{where}: extra column {name!r} has shape {np.shape(c)}; expected ({n},)")


def make_recording(lattice: Lattice, u_mm, R_N, xy=None, t_s=None, sigma=None,
                   description: str = "", extra_columns=None, test: LoadCase = BIAS, mass=None) -> Recording:
    """Build a recording in memory (e.g. synthetic data); checks shapes.

    Parameters
    ----------
    lattice : Lattice -- the specimen.
    u_mm : array (n,) -- machine travel along the test's direction, mm; finite (bias extension:
        x-displacement of the right grip).
    R_N : array (n,) -- machine reaction along the test's direction, N; NaN allowed (bias
        extension: on the right grip along x, positive in tension).
    xy : array (n, n_main, 2), optional -- main-node positions, mm, NaN where not recorded;
        nodes with no finite value are not tracked (no columns are written for them).
    t_s : array (n,), optional -- time, s, strictly increasing; None for a quasi-static test.
    sigma : dict, optional -- uncertainties, one standard deviation: ``R_N`` in N, ``xy_mm`` in mm.
    description : str -- free text.
    extra_columns : dict, optional -- name -> array (n,) of further columns (``Ea_Nmm``: N·mm).
    test : LoadCase -- the test (bias extension by default).
    mass : Inertia, optional -- μ (g/mm) and m_p (g) of a dynamic test (``specimen.mass``; needs t_s).
    """
    where = "make_recording"
    _need(isinstance(lattice, Lattice), f"{where}: lattice is {lattice!r}; expected a Lattice")
    u, R = _arr(u_mm, "u_mm", where), _arr(R_N, "R_N", where)
    t = None if t_s is None else _arr(t_s, "t_s", where)
    tracked, xyv = [], None
    if xy is not None:
        xyv = _arr(xy, "xy", where)
        _need(xyv.shape == (len(u), lattice.n_main, 2), f"{where}: xy has shape {xyv.shape}; expected "
              f"({len(u)}, {lattice.n_main}, 2) (samples, main nodes, x/y in mm)")
        tracked = [k + 1 for k in range(lattice.n_main) if np.isfinite(xyv[:, k]).any()]
        xyv = xyv if tracked else None
    extra = {str(k): _arr(v, f"extra column {k!r}", where) for k, v in (extra_columns or {}).items()}
    from ..model.inertia import Inertia
    _need(mass is None or isinstance(mass, Inertia), f"{where}: mass is {mass!r}; expected a "
          "panto_mj.model.inertia.Inertia (line density g/mm, pivot mass g)")
    spec = lattice.spec() if mass is None else {**lattice.spec(), "mass": mass.to_json()}
    rec = Recording(None, spec, lattice, description, dict(sigma or {}), {},
                    t, u, R, xyv, tracked, extra, test=test, mass=mass)
    _check(rec, where)
    rec.sigma = _check_sigma(rec.sigma, f"{where}: ")
    return rec
