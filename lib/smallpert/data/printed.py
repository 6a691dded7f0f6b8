"""The numbers the source prints, kept as printed strings (``data/printed/<name>.toml``).

A test or a chapter compares a computed value with a printed one within the rounding the
printed digits carry (:func:`printed_tolerance`). A printed file is tables of strings and
of arrays (or arrays of arrays) of strings; anything else is refused with the field named.
"""

from __future__ import annotations

import math
import re

from ..errors import DataError
from ..paths import data_dir
from .datafiles import read_toml, resolve
from .provenance import read_provenance

__all__ = ["load_printed", "printed_value", "printed_tolerance"]

_MAX_DEPTH = 6  # tables inside tables; arrays of arrays of strings count two more
_PRINTED_NUMBER = re.compile(r"[+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][+-]?\d{1,3})?")
_SKIPPED = ("provenance",)  # top-level tables another module validates


def _check_leaves(raw: dict, file: str) -> None:
    stack = [("", raw, 0)]
    while stack:
        path, value, depth = stack.pop()
        if isinstance(value, dict):
            if depth >= _MAX_DEPTH:
                raise DataError("tables nested too deeply for printed values", file=file, field=path)
            stack.extend((f"{path}.{k}" if path else k, v, depth + 1) for k, v in value.items()
                         if depth or k not in _SKIPPED)
        elif isinstance(value, list):
            flat = [x for x in value if isinstance(x, str)]
            rows = [x for x in value if isinstance(x, list)]
            if len(flat) != len(value) and not (len(rows) == len(value)
                                                and all(isinstance(x, str) for r in rows for x in r)):
                raise DataError("must be an array of printed strings or an array of arrays of them",
                                file=file, field=path)
        elif not isinstance(value, str):
            raise DataError(f"must be a string as printed (e.g. \"-0.0212\"), got {type(value).__name__}",
                            file=file, field=path)


def load_printed(name: str) -> dict:
    """The values the source prints for aircraft ``name`` (``data/printed/<name>.toml``).

    Numbers are kept as the strings the source prints, so a test can derive the rounding
    tolerance from the printed digits (see :func:`printed_tolerance`).

    Parameters
    ----------
    name : str
        A file name under ``data/printed/`` (``"b747"``, ``"b747_lateral"``, ...).

    Returns
    -------
    dict
        The file's tables, every number a string as printed.

    Examples
    --------
    The short period of the B747 in condition 2 as the source prints it (16.203a-b):

    >>> import smallpert as sp
    >>> sp.load_printed("b747")["short_period"]["zeta"]
    '0.6255'
    """
    path = resolve(name, data_dir() / "printed", what="printed-values")
    raw = read_toml(path, what="printed-values")
    _check_leaves(raw, str(path))
    read_provenance(raw, path)
    return raw


def _mantissa_exponent(text) -> tuple[str, str]:
    s = str(text).replace(" ", "").replace(",", ".")
    if not _PRINTED_NUMBER.fullmatch(s):
        raise DataError(f"{str(text)[:40]!r} is not a printed number")
    mantissa, _, exponent = s.lower().partition("e")
    if exponent and abs(int(exponent)) > 300:
        raise DataError(f"{str(text)[:40]!r} is out of the floating-point range")
    return mantissa, exponent


def printed_value(text: str) -> float:
    """A printed number (``"-0,0212"`` or ``"-0.0212"``) as a float.

    Parameters
    ----------
    text : str
        The number as printed (decimal comma or point, optional exponent).

    Returns
    -------
    float

    Examples
    --------
    X-hat_u of the B747 in condition 2 (Section 16.7.4):

    >>> import smallpert as sp
    >>> sp.printed_value("-0,0212")
    -0.0212
    """
    mantissa, exponent = _mantissa_exponent(text)
    value = float(f"{mantissa}e{exponent}" if exponent else mantissa)
    if not math.isfinite(value):
        raise DataError(f"{text!r} is not a finite printed number")
    return value


def printed_tolerance(text: str) -> float:
    """Half a unit of the last printed digit: the rounding a printed number carries."""
    mantissa, exponent = _mantissa_exponent(text)
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (-decimals) * 10.0 ** (int(exponent) if exponent else 0)
