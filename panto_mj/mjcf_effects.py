"""MJCF of a model with effects (the improved model of a diagnosis)."""
from __future__ import annotations

from .errors import InputError


def write_improved_model(diag, path):
    """Write the MJCF of the diagnosis' improved model (base model when the verdict is none)."""
    from . import mjcf
    res = diag.improved or diag.base
    model = res.spec.build(res.params)
    if not hasattr(mjcf, "model_to_spec"):
        raise InputError("this build of panto_mj cannot export MJCF yet (panto_mj.mjcf.model_to_spec missing)")
    spec = mjcf.model_to_spec(model)
    xml = spec.to_xml()
    with open(path, "w") as fh:
        fh.write(xml)
    return path
