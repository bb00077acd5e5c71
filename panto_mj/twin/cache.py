"""Loading large MJCF twins through a cache of compiled binary models (``.mjb``).

MuJoCo parses and compiles a twin in time that grows about as the square of
its size (``mj_setConst`` solves with the mass matrix over all dofs six times
per body; MuJoCo 4.0.1 also re-hashed the whole spec for every element
added): 2.5 s of CPU for the 60×10 twin with MuJoCo 4.1, 8 s with 4.0.1.  A compiled model saved with ``mj_saveModel`` loads in a fraction
of a second, so :func:`load_model` keeps one per file content: the key is the
SHA-256 of the file's bytes and of the MuJoCo version, so an edited file or a
new MuJoCo is compiled afresh, and the cached model is the very model the XML
compiles to (it is that model, saved).  Files that include others, and small
twins (compiling them is cheap), are always compiled.

Cache folder: ``$PANTO_MJ_CACHE`` if set (``off`` disables the cache), else
``$XDG_CACHE_HOME/panto_mj/mjb`` or ``~/.cache/panto_mj/mjb``.
"""
from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import mujoco

__all__ = ["load_model", "store", "cache_dir", "MIN_BODIES"]

MIN_BODIES = 1000          # twins with fewer bodies compile in well under a second: not cached
_TAG = b"panto-mjb/1"


def cache_dir() -> Path | None:
    """The cache folder, or None when ``PANTO_MJ_CACHE=off``."""
    env = os.environ.get("PANTO_MJ_CACHE")
    if env is not None:
        return None if env.strip().lower() in ("off", "0", "no", "") else Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "panto_mj" / "mjb"


def _key(data: bytes) -> str:
    h = hashlib.sha256(_TAG)
    h.update(mujoco.__version__.encode())
    h.update(b"\0")
    h.update(data)
    return h.hexdigest()


def load_model(path, min_bodies: int | None = None) -> mujoco.MjModel:
    """``MjModel`` of the MJCF file ``path``, from the cache when this exact file was compiled before.

    ``min_bodies``: smallest twin (number of bodies) that is cached (default
    :data:`MIN_BODIES`).  A cache folder that cannot be written is ignored.
    """
    path = Path(path)
    folder = cache_dir()
    data = path.read_bytes() if folder is not None else b""
    if folder is None or b"<include" in data:
        return mujoco.MjModel.from_xml_path(str(path))
    target = folder / f"{_key(data)}.mjb"
    if target.is_file():
        try:
            return mujoco.MjModel.from_binary_path(str(target))
        except ValueError:
            pass                                  # a truncated or foreign file: compile again
    m = mujoco.MjModel.from_xml_path(str(path))
    store(data, m, min_bodies)
    return m


def store(data: bytes, m: mujoco.MjModel, min_bodies: int | None = None) -> Path | None:
    """Save ``m`` as the compiled model of the MJCF text ``data`` (bytes of the file); returns the path.

    Only call it with the model that ``data`` compiles to (:func:`~panto_mj.twin.files.write_model`
    does, with the spec's model: ``tests/test_mjcf_speed.py`` checks it equals the file's, bit for bit).
    """
    folder = cache_dir()
    if folder is None or b"<include" in data or m.nbody < (MIN_BODIES if min_bodies is None else min_bodies):
        return None
    target = folder / f"{_key(data)}.mjb"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".part")
        os.close(fd)
        mujoco.mj_saveModel(m, tmp, None)
        os.replace(tmp, target)                   # atomic: concurrent loaders see all or nothing
    except OSError:
        return None
    return target
