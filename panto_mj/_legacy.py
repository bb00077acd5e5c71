"""Module paths from before the layered re-layout (0.1), kept importable for user scripts.

``import panto_mj.mjcf`` (or ``from panto_mj import fit``) gives the module at its
new home; the table is in CHANGELOG.md.  New code imports the new paths.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys

OLD_TO_NEW = {
    "lattice": "model.lattice", "laws": "model.laws", "terms": "model.terms",
    "estimates": "model.estimates", "params": "model.params", "dissipative": "model.dissipative",
    "effects": "model.effects",
    "solvers": "solve.solvers", "reference": "solve.reference", "sensitivity": "solve.sensitivity",
    "history": "solve.history",
    "recording": "io.recording", "datafiles": "io.datafiles",
    "mjcf": "twin", "mjcf_effects": "twin.files", "quasistatic": "twin.quasistatic",
    "calibrate": "twin.calibrate",
    "forward": "identify.forward", "mujoco_forward": "identify.mujoco_forward", "fit": "identify.fit",
    "starts": "identify.starts", "abacus": "identify.abacus", "synthetic": "identify.synthetic",
    "diagnose": "discover.diagnose", "plots": "viz.plots", "render": "viz.render",
    "commands": "cli",
}


def new_path(name: str) -> str | None:
    """The new module path of an old ``panto_mj.<old>[.<sub>]`` name, or None."""
    pkg, _, rest = name.partition(".")
    if pkg != "panto_mj" or not rest:
        return None
    head, _, tail = rest.partition(".")
    if head not in OLD_TO_NEW:
        return None
    return "panto_mj." + OLD_TO_NEW[head] + ("." + tail if tail else "")


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, name, path=None, target=None):
        if new_path(name) is None:
            return None
        return importlib.util.spec_from_loader(name, self)

    def create_module(self, spec):
        return importlib.import_module(new_path(spec.name))

    def exec_module(self, module):
        pass


def install() -> None:
    if not any(isinstance(f, _Alias) for f in sys.meta_path):
        sys.meta_path.insert(0, _Alias())
