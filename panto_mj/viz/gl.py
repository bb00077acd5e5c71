"""Choosing and starting the OpenGL backend of the offscreen renderer (MUJOCO_GL), and
:class:`RenderError`, the error of everything in :mod:`panto_mj.viz` that renders.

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
