"""The model specs of a fit of one material: one :class:`~panto_mj.model.params.ModelSpec` per recording."""
from __future__ import annotations

import dataclasses

import numpy as np

from ..errors import InputError
from ..model.params import ModelSpec

__all__ = ["recording_specs"]


def _name(r):
    return getattr(r, "path", None) or "a recording"


def recording_specs(recs, spec: ModelSpec | None = None):
    """(template spec, one ModelSpec per recording) for a fit of one material.

    Recordings of one specimen and one test, none dynamic, share one spec, its u_max the largest |u|.
    Otherwise each recording gets its own lattice, test and u_max, sharing the template's effects,
    bending law and fixed values: one set of parameters for the material.  A recording with
    ``specimen.mass`` gets the sheet's mass (its spec's ``dynamics``); the template then carries
    dynamics too, so ``alpha`` (1/s) and ``beta`` (s) are fitted, while a quasi-static recording's
    spec has none (its prediction does not depend on them).
    """
    from ..model.dynamic import Dynamics
    dynamic = [r for r in recs if getattr(r, "mass", None) is not None]
    lat = recs[0].lattice
    if not dynamic and all(r.lattice.spec() == lat.spec() and r.test == recs[0].test for r in recs):
        umax = max(float(np.max(np.abs(r.u_mm))) for r in recs)
        spec = spec or ModelSpec(lat, u_max=umax, test=recs[0].test)
        if spec.test != recs[0].test:          # a template spec (e.g. diagnosis): the recordings' test
            spec = dataclasses.replace(spec, test=recs[0].test)
        if spec.lattice.spec() != lat.spec():
            raise InputError(f"recordings of specimen {lat.spec()}; the model is {spec.lattice.spec()}")
        if spec.u_max != umax:
            spec.u_max = umax
        return spec, [spec] * len(recs)
    if dynamic:
        tmpl = spec or ModelSpec(dynamic[0].lattice, test=dynamic[0].test)
        if tmpl.dynamics is None:
            tmpl = dataclasses.replace(tmpl, dynamics=Dynamics(dynamic[0].mass))
    else:
        tmpl = spec or ModelSpec(lat)
    ell = {round(r.lattice.link_length_mm, 9) for r in recs}
    if len(ell) > 1:
        raise InputError(f"recordings with link lengths {sorted(ell)} mm: a and b are per link (Eq. 16: "
                         f"a ∝ 1/ℓ, b ∝ 1/ℓ), so one a, b, s fits only specimens of one pitch, fiber angle "
                         f"and number of links per segment")
    specs = []
    for r in recs:
        umax = float(np.max(np.abs(r.u_mm)))
        if not umax > 0:
            raise InputError(f"{_name(r)}: u_mm never leaves 0; nothing to fit")
        dyn = Dynamics(r.mass) if getattr(r, "mass", None) is not None else None
        if dyn is not None and r.t_s is None:
            raise InputError(f"{_name(r)}: specimen.mass without t_s; a dynamic recording needs the time "
                             "of every sample (s)")
        specs.append(ModelSpec(r.lattice, u_max=umax, effects=list(tmpl.effects), bending=tmpl.bending,
                               fixed=dict(tmpl.fixed), test=r.test, dynamics=dyn))
    return tmpl, specs
