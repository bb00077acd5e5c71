"""Parameters of a forward model: the base a, b, s plus those of any effects.

A :class:`ModelSpec` is "the lattice, the base law and a list of effects";
``build(theta)`` turns parameter values into a :class:`~panto_mj.model.Model`.
Fitting and discovery only ever see a ModelSpec, so a new effect (see
:mod:`panto_mj.model.effects`) is usable everywhere once it exists.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from .lattice import Lattice
from .loading import BIAS, LoadCase
from .assembly import Model, Stiffness, build_model

__all__ = ["ParamSpec", "ModelSpec", "BASE_PARAMS"]


@dataclass(frozen=True)
class ParamSpec:
    """One fit parameter.

    Parameters
    ----------
    name : str
        Key in the parameter dict (e.g. ``'a'``).
    unit : str
        Its unit, for reports ('N/mm', 'N·mm', 'N·mm·s', 'rad', …).
    lower, upper : float
        Bounds (in the parameter's unit).
    log : bool
        Fit log(value) (positive parameters spanning decades) or the value.
    doc : str
        One line for reports.
    start : float, optional
        Where a fit starts (default: geometric or arithmetic middle of the bounds).
    grid : tuple of float
        Values (in ``unit``) a multi-start search tries (:mod:`panto_mj.identify.starts`);
        force-unit values are relative to s = 1 N·mm before the common scaling.
    """

    name: str
    unit: str
    lower: float
    upper: float
    log: bool = True
    doc: str = ""
    start: float | None = None
    grid: tuple = ()

    def to_x(self, v):
        return np.log(v) if self.log else float(v)

    def from_x(self, x):
        return float(np.exp(x)) if self.log else float(x)


BASE_PARAMS = (
    ParamSpec("a", "N/mm", 1e-2, 1e4, doc="axial stiffness of a link (Eq. 2)"),
    ParamSpec("b", "N·mm", 1e-4, 1e4, doc="bending stiffness of an elastic joint (Eq. 1)"),
    ParamSpec("s", "N·mm", 1e-4, 1e4, doc="pivot shear stiffness per quadrant (Eq. 3)"),
)


@dataclass
class ModelSpec:
    """How to build a model from parameter values.

    Parameters
    ----------
    lattice : Lattice
        The specimen.
    u_max : float
        Grip travel at λ = 1, mm (use the recording's largest |u|).
    effects : list
        Effects (:mod:`panto_mj.model.effects`) applied in order after the base model.
    bending : str
        Base bending law, 'cosine' (Eq. 1) or 'quadratic'.
    fixed : dict
        Parameters held at given values (not fitted).
    test : LoadCase
        The test the specimen is put through (bias extension by default).
    dynamics : panto_mj.model.dynamic.Dynamics, optional
        Mass and damping (:mod:`panto_mj.model.dynamic`): adds ``alpha`` (1/s) and
        ``beta`` (s) to the parameters and is applied after the effects; None: quasi-static.
    """

    lattice: Lattice
    u_max: float = 12.0
    effects: list = field(default_factory=list)
    bending: str = "cosine"
    fixed: dict = field(default_factory=dict)
    test: LoadCase = BIAS
    dynamics: object = None

    @property
    def params(self) -> tuple:
        """Every parameter of the model (fixed ones included), base first."""
        out = list(BASE_PARAMS)
        for e in self.effects:
            out.extend(e.params)
        if self.dynamics is not None:
            out.extend(self.dynamics.params)
        names = [p.name for p in out]
        if len(set(names)) != len(names):
            raise InputError(f"two effects share a parameter name: {names}")
        return tuple(out)

    @property
    def free_params(self) -> tuple:
        return tuple(p for p in self.params if p.name not in self.fixed)

    @property
    def stateful(self) -> bool:
        """True when an effect makes the response depend on the loading history or rate."""
        return any(getattr(e, "stateful", False) for e in self.effects)

    def build(self, theta: dict) -> Model:
        """The model for parameter values ``theta`` (dict name → value, units as in ``params``)."""
        th = {**self.fixed, **theta}
        missing = [p.name for p in self.params if p.name not in th]
        if missing:
            raise InputError(f"parameter values missing: {missing}")
        model = build_model(self.lattice, Stiffness(th["a"], th["b"], th["s"]), u_max=self.u_max,
                            bending=self.bending, test=self.test)
        for e in self.effects:
            model = e.apply(model, th)
            model.meta["effects"] = model.meta.get("effects", []) + [e.name]
        if self.dynamics is not None:
            model = self.dynamics.apply(model, th)
        return model
