"""MJCF of a model with effects (the improved model of a diagnosis)."""
from __future__ import annotations



def write_improved_model(diag, path):
    """Write the MJCF of the diagnosis' improved model (base model when the verdict is none)."""
    from . import mjcf
    res = diag.improved or diag.base
    model = res.spec.build(res.params)
    return mjcf.write_model(mjcf.model_to_spec(model), path)
