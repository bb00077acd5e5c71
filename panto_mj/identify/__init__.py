"""Layer 5, identification: forward models of a recording (reference and MuJoCo), fits of a, b, s and
effect parameters, multi-start search, the abacus sweep and synthetic recordings.  May import
model, solve, io and twin.

What the data can and cannot tell, and which test to run next (issue 23):

* :func:`profile_intervals` (:mod:`.profile`): profile-likelihood 68 % / 95 % intervals of every fitted
  parameter, open sides said as one-sided bounds;
* :func:`advise` (:mod:`.advice`): what a flagged parameter needs that the recordings lack;
* :func:`plan`, :func:`candidates`, :func:`validate` (:mod:`.design`): candidate next experiments ranked by
  predicted standard errors (D- or A-optimal), and the check of the prediction on synthetic recordings.

These names are loaded on first use (``from panto_mj.identify import profile_intervals``).
"""

_LAZY = {"profile_intervals": ".profile", "ProfileResult": ".profile",
         "Profile": ".profile", "attach_intervals": ".profile", "advise": ".advice", "plan": ".design",
         "candidates": ".design", "validate": ".design", "Candidate": ".design", "PlanResult": ".design"}

__all__ = sorted(_LAZY)


def __getattr__(name):
    if name in _LAZY:
        import importlib
        return getattr(importlib.import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
