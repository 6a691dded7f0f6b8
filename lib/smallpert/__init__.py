"""smallpert: small perturbations of aircraft motion (linearized flight dynamics).

The front door: the names below are all a student or a chapter needs to start, from an
aircraft file to its modes, responses and flying qualities::

    import smallpert as sp
    fc = sp.load_aircraft("b747").condition("2")
    an = sp.longitudinal_analysis(fc)          # derivatives, A, B, modes by name
    an.modes.short_period.zeta
    t, x = sp.forced_response(an.system(), t, u)   # x: (state, time), as python-control

They are imported lazily (PEP 562, as python-control and QuantEcon.py do): ``import
smallpert`` stays cheap, and ``smallpert.X`` imports X's module on first use. Everything else
lives in its module (``smallpert.modes``, ``smallpert.approximations``, ...), listed in the
README's "What is where".
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

# name -> module that defines it (one table: __all__, __getattr__ and __dir__ read it)
_FRONT_DOOR = {
    # data: aircraft files, conditions, the atmosphere, the printed values
    "load_aircraft": "aircraft", "aircraft_names": "aircraft", "Aircraft": "aircraft",
    "FlightCondition": "aircraft", "isa": "atmosphere", "load_printed": "printed",
    "printed_value": "printed",
    # analyses: one call per axis, modes by name
    "longitudinal_analysis": "analysis", "lateral_analysis": "analysis", "modes_of": "analysis",
    "Analysis": "analysis", "Mode": "modes", "ModeSet": "modes", "longitudinal_modes": "modes",
    "lateral_modes": "modes", "characteristics": "modes",
    # the pieces of an analysis
    "longitudinal_derivatives": "derivatives", "lateral_derivatives": "derivatives",
    "longitudinal_system": "models", "lateral_system": "models",
    # responses: arrays (state, time), as python-control
    "free_response": "responses", "forced_response": "responses", "step": "responses",
    "pulse": "responses", "piecewise_linear": "responses",
    # the nonlinear longitudinal model (Exercise 16.5): one trim type
    "LongitudinalModel": "nonlinear", "Trim": "nonlinear",
    # flying qualities (16.9, MIL-F-8785C)
    "load_spec": "flying_qualities", "assess_modes": "flying_qualities", "Assessment": "flying_qualities",
    # the error family
    "SmallpertError": "errors", "DataError": "errors", "ModelError": "errors",
    "ModeIdentificationError": "errors",
}

__all__ = sorted(_FRONT_DOOR)


def __getattr__(name: str):
    module = _FRONT_DOOR.get(name)
    if module is None:
        raise AttributeError(f"module 'smallpert' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__():
    return sorted({*globals(), *__all__})
