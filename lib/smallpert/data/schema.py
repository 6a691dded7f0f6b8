"""The fields a data table may hold, and the one function that checks a table against them.

A schema maps each field name to a :class:`Field`: its kind (a unit dimension of
:data:`smallpert.units.SI_UNITS`, a unit expression, or one of the structural kinds below),
whether it is required, and its sign and bounds. :func:`read_table` refuses a value that is
not a table, unknown and missing fields, values of the wrong kind and out-of-bounds values,
with an error that names the file, the condition and the field; it returns every field of the
schema (None when absent), quantities converted to SI.

Structural kinds: ``"text"`` (a non-empty string), ``"number"`` (a bare finite number, no
unit), ``"choice"`` (one of ``choices``), ``"choices"`` (a non-empty list of
``choices``), ``"table"`` (a TOML table, checked by its owner), ``"tables"`` (a non-empty
array of tables), ``"texts"`` (a table of strings) and ``"strings"`` (a non-empty list of
non-empty strings).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from ..errors import DataError, UnitParseError
from ..units import parse_quantity

__all__ = ["Field", "Where", "read_table"]


@dataclass(frozen=True)
class Field:
    """One field of a table. ``below`` is an exclusive upper bound (Mach < 1), ``why`` the
    reason for a bound (added to its message); ``label`` names one of the ``choices``
    ("airplane class") in messages."""

    kind: str
    required: bool = False
    positive: bool = False
    nonnegative: bool = False
    below: float | None = None
    why: str = ""
    choices: tuple = ()
    label: str = "value"


@dataclass(frozen=True)
class Where:
    """Where a table sits: its file, its condition (if any) and the dotted path of the table;
    ``error`` is the exception class raised (:class:`DataError` or a subclass)."""

    file: str
    condition: str | None = None
    path: str = ""
    error: type = DataError

    def field(self, key) -> str:
        return f"{self.path}.{key}" if self.path else str(key)

    def inside(self, key) -> "Where":
        return Where(self.file, self.condition, self.field(key), self.error)

    def fail(self, message: str, key=None) -> Exception:
        name = self.field(key) if key is not None else (self.path or None)
        return self.error(message, file=self.file, condition=self.condition, field=name)


def _choice_text(choices) -> str:
    return ", ".join(repr(c) for c in choices)


def _short(text, n: int = 40) -> str:
    text = str(text)
    return text if len(text) <= n else text[:n] + "..."


def _choice(key, value, spec: Field, where: Where):
    if not any(type(value) is type(c) and value == c for c in spec.choices):  # unhashable values too
        if isinstance(value, (str, int, float)):
            raise where.fail(f"unknown {spec.label} {_short(repr(value))}; known: {_choice_text(spec.choices)}", key)
        raise where.fail(f"must be a {spec.label} ({_choice_text(spec.choices)}), got a {type(value).__name__}",
                         key)
    return value


# structural kind -> (test of the value, what the value must be)
_SHAPES = {
    "text": (lambda v: isinstance(v, str) and bool(v.strip()), "a non-empty string"),
    "texts": (lambda v: isinstance(v, dict) and all(isinstance(x, str) for x in v.values()),
              "a table of strings (free text)"),
    "strings": (lambda v: isinstance(v, list) and bool(v) and all(isinstance(x, str) and x.strip() for x in v),
                "a non-empty list of non-empty strings"),
    "table": (lambda v: isinstance(v, dict), "a table"),
    "tables": (lambda v: isinstance(v, list) and bool(v) and all(isinstance(r, dict) for r in v),
               "a non-empty array of tables ([[...]])"),
}


def _described(value) -> str:
    return f"the string {_short(repr(value))}" if isinstance(value, str) else f"a {type(value).__name__}"


def _value(key, value, spec: Field, where: Where):
    """The checked (and, for quantities, SI-converted) value of one present field."""
    if spec.kind in _SHAPES:
        test, shape = _SHAPES[spec.kind]
        if not test(value):
            raise where.fail(f"must be {shape}, got {_described(value)}", key)
        return value
    if spec.kind == "choice":
        return _choice(key, value, spec, where)
    if spec.kind == "choices":
        if not isinstance(value, list) or not value:
            raise where.fail(f"must be a non-empty list, each a {spec.label} among {_choice_text(spec.choices)}",
                             key)
        return tuple(dict.fromkeys(_choice(key, v, spec, where) for v in value))
    if spec.kind == "number" and (isinstance(value, bool) or not isinstance(value, (int, float))):
        raise where.fail(f"expected a bare number (dimensionless), got {_described(value)}", key)
    try:
        return parse_quantity(value, "dimensionless" if spec.kind == "number" else spec.kind)
    except UnitParseError as exc:
        raise where.fail(str(exc), key) from None


def _check_bounds(key, value, spec: Field, where: Where) -> None:
    if not isinstance(value, float):
        return
    why = f" ({spec.why})" if spec.why else ""
    if spec.positive and not value > 0:
        raise where.fail(f"must be positive, got {value:.6g}{why}", key)
    if spec.nonnegative and not value >= 0:
        raise where.fail(f"must not be negative, got {value:.6g}{why}", key)
    if spec.below is not None and not value < spec.below:
        raise where.fail(f"must be below {spec.below:g}, got {value:.6g}{why}", key)


def read_table(raw, schema: Mapping[str, Field], where: Where, *, what: str = "field") -> dict:
    """Check ``raw`` against ``schema`` (see the module docstring) and return
    ``{name: value or None}`` for every field of the schema."""
    if not isinstance(raw, dict):
        raise where.fail(f"must be a table, got {type(raw).__name__}")
    unknown = sorted(_short(k) for k in raw if k not in schema)
    if unknown:
        known = ", ".join(schema)
        raise where.fail(f"unknown {what}(s) {unknown[:3]}; known: {known}", unknown[0])
    out = {}
    for key, spec in schema.items():
        if key not in raw:
            if spec.required:
                raise where.fail(f"missing {what}", key)
            out[key] = None
            continue
        value = _value(key, raw[key], spec, where)
        _check_bounds(key, value, spec, where)
        out[key] = value
    return out

