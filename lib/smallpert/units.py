"""Units: one pint registry for the whole package, and strict parsing to SI.

Data files write every dimensional value as a string such as ``"32.3e6 slug*ft**2"``:
a number and a unit, nothing that computes. :func:`parse_quantity` reads the number
itself (a strict regular expression), checks that the unit is a plain product of unit
names with small integer exponents, and only then hands the unit to pint: an expression
such as ``"9**9**9 lbf"`` is refused before pint could evaluate it.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

from .errors import UnitParseError, UnknownNameError

__all__ = ["ureg", "parse_quantity", "UnitParseError", "SI_UNITS", "MAX_MAGNITUDE", "MIN_MAGNITUDE",
           "FT", "LBF", "SLUG", "SLUG_FT2"]

# The US customary units the sources print, as exact SI factors (the international foot and
# pound of 1959, standard gravity): for showing a result in the source's units without
# building pint's registry; tests/lib/test_data.py checks them against pint.
FT = 0.3048  # m per ft
LBF = 0.45359237 * 9.80665  # N per lbf (a pound mass under standard gravity)
SLUG = LBF / FT  # kg per slug (1 lbf s^2 / ft)
SLUG_FT2 = SLUG * FT**2  # kg m^2 per slug ft^2


@lru_cache(maxsize=1)
def _registry():
    import pint  # ~0.3 s: only the callers pay

    return pint.UnitRegistry()


class _LazyRegistry:
    """Defer building pint's registry (about 0.3 s) until a unit is really parsed."""

    def __getattr__(self, name):
        return getattr(_registry(), name)

    def __call__(self, *args, **kwargs):
        return _registry()(*args, **kwargs)


ureg = _LazyRegistry()

# The SI unit each physical kind is converted to, and the kinds data files may use.
SI_UNITS = {
    "length": "m",
    "area": "m**2",
    "mass": "kg",
    "force": "N",
    "velocity": "m/s",
    "acceleration": "m/s**2",
    "density": "kg/m**3",
    "inertia": "kg*m**2",
    "time": "s",
    "frequency": "1/s",
    "angle": "rad",
    "per_angle": "1/rad",
    "dimensionless": "dimensionless",
}
_BARE_NUMBER_UNITS = ("dimensionless", "rad", "1/rad")  # a bare number is read in these

# A nonzero SI magnitude outside [MIN_MAGNITUDE, MAX_MAGNITUDE] is no aircraft's: refusing it
# keeps products of data values (qbar S cbar / Iyy, ...) far from overflow and underflow.
MAX_MAGNITUDE = 1e12
MIN_MAGNITUDE = 1e-12

_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d{1,3})?"
_EXPONENT = r"(?:\s*(?:\*\*|\^)\s*[+-]?\d{1,2})?"
_NAME = rf"[A-Za-z_]+{_EXPONENT}"
_GROUP = rf"\(\s*{_NAME}(?:\s*[*/]?\s*{_NAME})*\s*\){_EXPONENT}"
_ATOM = rf"(?:{_NAME}|{_GROUP})"
_UNIT = rf"(?:1\s*/\s*)?{_ATOM}(?:\s*[*/]?\s*{_ATOM})*"
_QUANTITY = re.compile(rf"\s*(?P<number>{_NUMBER})\s*(?P<unit>{_UNIT})?\s*")
_UNIT_ONLY = re.compile(rf"\s*{_UNIT}\s*")
_MAX_TEXT = 80


def _unit(text: str):
    """pint's unit for ``text``, already known to match the strict unit grammar."""
    import pint  # ~0.3 s: only the callers pay

    try:
        return _registry().parse_units(text)
    except (pint.errors.PintError, AttributeError, TypeError, ValueError, SyntaxError) as exc:
        raise UnitParseError(f"unknown unit {text.strip()!r} ({exc})") from None


def _check_magnitude(value, magnitude: float, target: str) -> float:
    if not math.isfinite(magnitude):
        raise UnitParseError(f"{value!r} is not a finite number")
    if magnitude != 0 and not MIN_MAGNITUDE <= abs(magnitude) <= MAX_MAGNITUDE:
        raise UnitParseError(f"{value!r} is {magnitude:.3g} {target}: outside the plausible range "
                             f"{MIN_MAGNITUDE:g} to {MAX_MAGNITUDE:g} in SI units")
    return magnitude


def parse_quantity(value, kind: str) -> float:
    """Return the SI magnitude of ``value``: a number, or a string "number unit".

    ``kind`` is a key of :data:`SI_UNITS` or a unit expression itself (``"(m/s)**2"``).
    A bare number (or a string without unit) is accepted only when the target is
    dimensionless, radians or per radian. The result is finite and, unless zero, of a
    magnitude within [:data:`MIN_MAGNITUDE`, :data:`MAX_MAGNITUDE`].
    Raises :class:`UnitParseError` with a readable reason otherwise.
    """
    target = SI_UNITS.get(kind, kind)
    if kind not in SI_UNITS and not _UNIT_ONLY.fullmatch(kind):
        raise UnknownNameError(f"unknown quantity kind {kind!r}")
    what = kind if kind in SI_UNITS else f"quantity in {target}"
    bare_ok = target in _BARE_NUMBER_UNITS
    if isinstance(value, bool):
        raise UnitParseError(f"expected a {what} value, got a boolean")
    if isinstance(value, (int, float)):
        if not bare_ok:
            raise UnitParseError(f"a bare number ({value}) has no unit; write it as a string with its unit "
                                 f"(a {what}, e.g. \"{value} {target}\")")
        try:
            magnitude = float(value)
        except OverflowError:
            raise UnitParseError(f"{value} is too large") from None
        return _check_magnitude(value, magnitude, target)
    if not isinstance(value, str):
        raise UnitParseError(f"expected a number or a string with a unit, got {type(value).__name__}")
    match = _QUANTITY.fullmatch(value) if len(value) <= _MAX_TEXT else None
    if match is None:
        shown = value if len(value) <= _MAX_TEXT else value[:_MAX_TEXT] + "..."
        raise UnitParseError(f"cannot read {shown!r} as a number followed by a unit "
                             f"(such as \"5500 ft**2\"; no arithmetic)")
    number, unit_text = float(match["number"]), match["unit"]
    if unit_text is None:
        if not bare_ok:
            raise UnitParseError(f"{value!r} has no unit (expected a {what}, e.g. \"{value} {target}\")")
        return _check_magnitude(value, number, target)
    import pint  # ~0.3 s: only the callers pay

    unit = _unit(unit_text)
    try:
        factor = float(_registry().Quantity(1.0, unit).to(target).magnitude)
    except pint.errors.DimensionalityError:
        raise UnitParseError(f"{value!r} has dimension {unit.dimensionality} and cannot be converted to "
                             f"{target} (expected a {what})") from None
    except pint.errors.PintError as exc:
        raise UnitParseError(f"cannot convert {value!r} to {target} ({exc})") from None
    return _check_magnitude(value, number * factor, target)
