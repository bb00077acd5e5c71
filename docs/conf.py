"""Sphinx configuration of the panto_mj documentation.

Build: ``python -m sphinx -W --keep-going -b html docs docs/_build/html`` (needs ``pip install ".[docs]"``).
Sphinx was chosen because autodoc + napoleon read the numpydoc docstrings the package already has,
MyST lets the guide stay plain Markdown (pages written on other branches are picked up by glob),
and sphinx-gallery runs every example at build time, so a broken example fails the build.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))                    # document this checkout's panto_mj
sys.path.insert(0, str(HERE))                    # _cli_help
os.environ.setdefault("MUJOCO_GL", "egl")        # offscreen rendering in the gallery
os.environ.setdefault("OMP_NUM_THREADS", "1")
# PyOpenGL (imported by the offscreen renderer) logs at INFO that its optional accelerator is absent
import logging  # noqa: E402
logging.getLogger("OpenGL").setLevel(logging.WARNING)

import panto_mj  # noqa: E402

project = "panto_mj"
author = "the panto_mj developers"
try:
    from importlib.metadata import version as _version
    release = _version("panto_mj")
except Exception:                                # not installed: read pyproject
    import tomllib
    release = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
version = release

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_generated", "recording-format.md", "calibration.md", "Thumbs.db", ".DS_Store", "examples/README.txt", "**/GALLERY_HEADER.rst",
                    "auto_examples/*.ipynb", "auto_examples/*.py", "auto_examples/*.zip",
                    "auto_examples/*.json", "auto_examples/*.md5"]
templates_path = ["_templates"]

# --- MyST: plain Markdown pages (headings, tables, code fences, links) work as written ---
myst_enable_extensions = ["colon_fence", "dollarmath", "deflist"]
myst_heading_anchors = 3                         # [text](page.md#a-heading) links resolve

# --- API reference from the numpydoc docstrings ---
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "show-inheritance": True, "member-order": "bysource",
                           "ignore-module-all": True}     # document a name where it is defined, once
autodoc_typehints = "description"
autodoc_class_signature = "separated"
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_rtype = False
napoleon_attr_annotations = True

# --- broken cross-references are errors: every reference to a panto_mj name must resolve.
# Names of other packages (numpy, mujoco, …) and the free-form types of numpydoc fields are not
# checked: resolving them would need intersphinx inventories from the network.
nitpicky = True
nitpick_ignore_regex = [(r"py:.*", r"^(?!panto_mj\.).*")]

# --- executed examples ---
sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "abort_on_example_error": False,             # every failing example is reported; -W fails the build
    "only_warn_on_example_error": False,
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "reset_modules": ("matplotlib",),
    "show_memory": False,
    "min_reported_time": 1,
}

# --- HTML ---
html_theme = "furo"
html_title = f"panto_mj {release}"
html_static_path = ["_static"]

# --- the command-line page: every command's --help, generated from the parser at build time ---
def _write_cli_help(app):
    import _cli_help
    _cli_help.write(HERE / "_generated" / "cli-help.md")


# --- docstrings write |x| for an absolute value; reST would read it as a substitution reference ---
import re as _re

_LITERAL = _re.compile(r"(``.+?``)")


def _escape_bars(app, what, name, obj, options, lines):
    """Escape every ``|`` outside inline literals (the package's docstrings use no substitutions and
    no grid tables), so ``|ψ|`` and ``|R_mj − R_ref|`` render as written."""
    for i, line in enumerate(lines):
        if "|" not in line:
            continue
        parts = _LITERAL.split(line)
        lines[i] = "".join(p if p.startswith("``") else _re.sub(r"(?<!\\)\|", r"\\|", p) for p in parts)


# --- a reference by a re-exported path (panto_mj.model.Model, as users import it) resolves to the
# page where the name is defined (panto_mj.model.assembly.Model); a name that has no entry of its
# own (an undocumented constant, a private base class) links to its module.  A name that does not
# exist in the package stays a broken reference, and -W fails the build on it.
def _import_path(path):
    import importlib
    parts = path.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for attr in parts[i:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return None, None
        return obj, ".".join(parts[:i])
    return None, None


def _resolve_reexport(app, env, node, contnode):
    if node.get("refdomain") != "py" or not node.get("reftarget", "").startswith("panto_mj."):
        return None
    obj, module = _import_path(node["reftarget"])
    if obj is None:
        return None
    domain = env.get_domain("py")
    where = (node.get("refdoc") or env.docname)
    real_mod = getattr(obj, "__module__", None)
    qual = getattr(obj, "__qualname__", None)
    if real_mod and qual and real_mod.startswith("panto_mj"):
        hit = domain.resolve_xref(env, where, app.builder, "obj", f"{real_mod}.{qual}", node, contnode)
        if hit is not None:
            return hit
    home = real_mod if (real_mod or "").startswith("panto_mj") and not isinstance(obj, type(sys)) else module
    return domain.resolve_xref(env, where, app.builder, "mod", home, node, contnode)


def setup(app):
    app.connect("builder-inited", _write_cli_help)
    app.connect("autodoc-process-docstring", _escape_bars)
    app.connect("missing-reference", _resolve_reexport)
