"""Writing twins to MJCF files at full precision, the scene that includes them, the improved model of a diagnosis.

Write files with :func:`write_model` / :func:`to_xml`: ``MjSpec.to_xml`` alone keeps only 6 significant digits.
"""
from __future__ import annotations

import os
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

from ..model.lattice import Lattice
from .cache import store
from .read import read_twin
from .registry import named
from .spec import model_to_spec

__all__ = ['to_xml', 'write_model', 'write_scene', 'write_improved_model']


def to_xml(spec: mujoco.MjSpec) -> str:
    """The MJCF of ``spec`` at full double precision (see :func:`_to_xml`)."""
    return _to_xml(spec)[0]


def _to_xml(spec: mujoco.MjSpec) -> tuple[str, mujoco.MjModel]:
    """The MJCF of ``spec`` with every number that matters at full double precision.

    ``MjSpec.to_xml`` prints 6 significant digits, which would move the points
    by ~1e-6 mm and round stiffnesses such as −b/6; the attributes of named
    bodies, joints, sites and tendons are re-written here from the spec's own
    values (``repr`` of each double), and the geoms' compiled placements, so a
    file compiles to the spec's model bit for bit.  Returns the text and that model.

    The spec is compiled once: ``MjSpec.to_xml`` would compile it again (MuJoCo's
    Python binding does, 2.5 s at 60×10, almost all in ``mj_setConst``), so the
    text comes from ``MjSpec.to_file`` of the already compiled spec, which is
    the same text (``tests/test_mjcf_speed.py``).
    """
    m = spec.compile()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "model.xml")
        spec.to_file(out)
        root = ET.parse(out).getroot()

    def num(v) -> str:
        if isinstance(v, np.ndarray):
            v = v.tolist()
        elif not isinstance(v, (list, tuple)):
            v = (v,)
        return " ".join([repr(float(x)) for x in v])

    def put(el, obj, always, nonzero):
        """Write attributes ``always``, and ``nonzero`` where any of their values is not 0."""
        for a in always:
            el.set(a, num(getattr(obj, a)))
        for a in nonzero:
            v = getattr(obj, a)
            if isinstance(v, np.ndarray):
                v = v.tolist()
            if any(x != 0 for x in (v if isinstance(v, (list, tuple)) else (v,))):
                el.set(a, num(v))
    bodies, joints = named(spec, m)
    sites = {x.name: x for x in spec.sites if x.name}
    tendons = {t.name: t for t in spec.tendons if t.name}
    gsize, gpos, gquat = m.geom_size.tolist(), m.geom_pos.tolist(), m.geom_quat.tolist()
    gid = {m.geom(g).name: g for g in range(m.ngeom)}
    for el in root.iter():
        name = el.get("name")
        if name is None:
            continue
        tag = el.tag
        if tag == "body" and name in bodies:
            b = bodies[name]
            el.set("pos", num(b.pos))
            el.set("quat", num(b.quat))
            iel = el.find("inertial")
            if iel is not None and b.explicitinertial:     # a dynamic twin's masses (t), full precision
                iel.set("pos", num(b.ipos))
                iel.set("mass", num(b.mass))
                if iel.get("diaginertia") is not None:
                    iel.set("diaginertia", num(b.inertia))
        elif tag == "joint" and name in joints and el.get("joint") is None:
            put(el, joints[name], ("pos", "axis"), ("stiffness", "springref", "armature", "damping"))
        elif tag == "site" and name in sites:
            el.set("pos", num(sites[name].pos))
        elif tag == "text" and el.text and el.get("data") is None:
            el.set("data", el.text.strip())     # CDATA does not survive ElementTree
            el.text = None
        elif tag == "fixed" and name in tendons:
            put(el, tendons[name], ("stiffness", "springlength"), ("damping", "frictionloss"))
        elif tag == "geom":
            # the compiled placement and size (links are given by fromto): a reload compiles
            # to the same masses and inertias bit for bit, so the spec's model can seed the cache
            g = gid.get(name, -1)
            for a, v in (("size", gsize), ("pos", gpos), ("quat", gquat)):
                if g >= 0 and (cur := el.get(a)) is not None:
                    el.set(a, num(v[g][:len(cur.split())]))
    ET.indent(root, "  ")
    return ET.tostring(root, encoding="unicode") + "\n", m


def write_model(spec: mujoco.MjSpec, path) -> Path:
    """Write the MJCF of ``spec`` to ``path`` at full precision (:func:`to_xml`); returns the path."""
    path = Path(path)
    text, m = _to_xml(spec)
    data = text.encode()
    path.write_bytes(data)
    store(data, m)                # the file compiles to m bit for bit: its first load is a cache hit
    return path


def write_scene(model_path, scene_path=None, lattice: Lattice | None = None) -> Path:
    """A ``scene.xml`` next to the model that includes it and adds a light and a camera."""
    model_path = Path(model_path)
    scene_path = Path(scene_path) if scene_path else model_path.with_name("scene.xml")
    if lattice is None:
        lattice = read_twin(model_path).lattice
    w, h = lattice.nx * lattice.pitch_mm, 2 * lattice.ny * lattice.pitch_mm
    cx, dist = w / 2, 1.1 * max(w, 1.8 * h)
    rel = os.path.relpath(model_path, scene_path.parent)
    scene_path.write_text(f"""<mujoco model="scene">
  <include file="{rel}"/>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <global azimuth="90" elevation="-90"/>
  </visual>
  <worldbody>
    <light name="top" pos="{cx:g} 0 {dist:g}" dir="0 0 -1" directional="true"/>
    <camera name="front" pos="{cx:g} 0 {dist:g}" xyaxes="1 0 0 0 1 0" fovy="45"/>
  </worldbody>
</mujoco>
""")
    return scene_path



def write_improved_model(diag, path):
    """Write the MJCF of the diagnosis' improved model (base model when the verdict is none)."""
    res = diag.improved or diag.base
    model = res.spec.build(res.params)
    return write_model(model_to_spec(model), path)
