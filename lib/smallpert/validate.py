"""Checks of the arguments the library's functions take, shared so that every module
refuses bad input the same way: with a :class:`~smallpert.errors.ModelError` (a
``SmallpertError`` and a ``ValueError``) whose message names the argument, what it got
and what it accepts.

:func:`square_matrix` plays the part of python-control's ``_ssmatrix``: it turns any
array-like into a 2-D float array and checks its shape and that every entry is finite.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .errors import ArgumentTypeError, ModelError

__all__ = ["choice", "square_matrix", "real_number", "real_array", "instance"]


def choice(name: str, value, allowed):
    """``value`` if it is one of ``allowed``, else ModelError naming ``name`` and the
    accepted values. Unhashable values are refused like any other unknown one."""
    allowed = tuple(allowed)
    if not any(type(value) is type(a) and value == a for a in allowed):
        raise ModelError(f"{name} must be one of {', '.join(map(repr, allowed))}; got {value!r}")
    return value


def square_matrix(name: str, A, sizes=None, *, finite: bool = True) -> np.ndarray:
    """``A`` as a 2-D float array, checked to be square (of one of ``sizes`` if given) and,
    with ``finite``, free of NaN and inf. ModelError names ``name`` and the problem."""
    try:
        M = np.array(A, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ModelError(f"{name} is not a numeric matrix: {exc}") from None
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise ModelError(f"{name} must be a square matrix, got shape {M.shape}")
    if sizes is not None and M.shape[0] not in tuple(sizes):
        shapes = " or ".join(f"{n}x{n}" for n in sizes)
        raise ModelError(f"{name} must be {shapes}, got {M.shape[0]}x{M.shape[1]}")
    if finite and not np.all(np.isfinite(M)):
        raise ModelError(f"{name} has non-finite entries")
    return M



def real_number(name: str, value) -> float:
    """``value`` as a float if it is a finite real number (not a bool), else ModelError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ModelError(f"{name} must be a finite number, got {value!r}")
    return float(value)


def real_array(name: str, value, ndim: int | None = None) -> np.ndarray:
    """``value`` as a float array (of ``ndim`` dimensions if given) with finite entries,
    else ModelError naming ``name``."""
    try:
        a = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ModelError(f"{name} is not a numeric array: {exc}") from None
    if ndim is not None and a.ndim != ndim:
        raise ModelError(f"{name} must be a {ndim}-D array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ModelError(f"{name} has non-finite entries")
    return a


def instance(name: str, value, cls, what: str | None = None):
    """``value`` if it is an instance of ``cls``, else ArgumentTypeError naming ``name``."""
    if not isinstance(value, cls):
        raise ArgumentTypeError(f"{name} must be {what or 'a ' + cls.__name__}, got {type(value).__name__}")
    return value

