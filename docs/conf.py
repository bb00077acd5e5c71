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
exclude_patterns = ["_build", "_generated", "recording-format.md", "Thumbs.db", ".DS_Store", "examples/README.txt", "**/GALLERY_HEADER.rst",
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


def setup(app):
    app.connect("builder-inited", _write_cli_help)
    app.connect("autodoc-process-docstring", _escape_bars)
