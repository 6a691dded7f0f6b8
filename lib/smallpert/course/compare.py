"""Printed against computed: one row per number, with the verdict the rounding allows.

A printed number carries half a unit of its last digit of rounding; a computed value
within that (plus a relative slack for numbers printed to few significant figures, by
default none) agrees with it. Anything else is a disagreement the chapter must explain.
"""

from __future__ import annotations

from ..data.printed import printed_tolerance, printed_value

__all__ = ["agrees", "comparison_row", "COMPARISON_HEADERS"]

COMPARISON_HEADERS = ("quantity", "printed", "computed", "difference", "verdict")


def agrees(printed: str, computed: float, *, slack: float = 0.0, tol: float | None = None) -> bool:
    """True when ``computed`` rounds to ``printed`` (within half a unit of its last digit,
    widened by ``slack`` times that unit, e.g. slack=1 for a value printed after an
    intermediate rounding).

    ``tol`` overrides the tolerance: a "0" or "1" inside a matrix printed to four decimals
    means 0.0000 or 1.0000, not "anything that rounds to the integer"."""
    if tol is None:
        tol = printed_tolerance(printed) * (1.0 + 2.0 * slack)
    return abs(float(computed) - printed_value(printed)) <= tol * (1 + 1e-9) + 1e-15


def comparison_row(quantity: str, printed: str, computed: float, *, digits: int = 4, slack: float = 0.0,
                   tol: float | None = None):
    """``[quantity, printed, computed, difference, verdict]`` for :class:`smallpert.course.book.Table`."""
    p = printed_value(printed)
    verdict = "agrees" if agrees(printed, computed, slack=slack, tol=tol) else "DIFFERS"
    diff = float(computed) - p
    # differences at the level of floating-point noise would change from machine to machine
    diff_text = "0" if abs(diff) <= 1e-12 * max(1.0, abs(p)) else f"{diff:+.2g}"
    value = float(computed) + 0.0
    if abs(value) <= 1e-14 * max(1.0, abs(p)):
        value = 0.0
    return [quantity, str(printed), f"{value:.{digits}g}", diff_text, verdict]
