"""The figures' colours against white (WCAG 2.1, 1.4.11 Non-text Contrast: 3:1 for the parts
of a graphic a reader needs), and a second cue besides colour.

The contrast ratio is WCAG's formula, written out here from its definition (relative
luminance of linearised sRGB), not taken from the code under test.
"""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib as mpl
import pytest
from matplotlib.colors import to_rgb

ROOT = Path(__file__).resolve().parents[2]


def luminance(colour) -> float:
    def lin(c: float) -> float:
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (lin(c) for c in to_rgb(colour))
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast_on_white(colour) -> float:
    return 1.05 / (luminance(colour) + 0.05)


def test_wcag_formula():
    assert contrast_on_white("black") == pytest.approx(21.0)
    assert contrast_on_white("white") == pytest.approx(1.0)
    assert contrast_on_white("#767676") == pytest.approx(4.54, abs=0.01)  # the usual AA grey


@pytest.fixture(scope="module")
def cycle():
    rc = mpl.rc_params_from_file(str(ROOT / "matplotlibrc"), use_default_template=True)
    return rc["axes.prop_cycle"].by_key()


def test_line_colours_contrast_with_white(cycle):
    low = {c: round(contrast_on_white(c), 2) for c in cycle["color"] if contrast_on_white(c) < 3.0}
    assert low == {}, f"colours of matplotlibrc's cycle below 3:1 on white: {low}"


def test_colour_is_not_the_only_cue(cycle):
    """Consecutive lines of one axes differ in line style as well as in colour."""
    styles = cycle.get("linestyle")
    assert styles and len(styles) == len(cycle["color"])
    assert all(a != b for a, b in zip(styles, styles[1:], strict=False))


@pytest.mark.parametrize("path", ["lib/smallpert/course/plotting.py", "lib/smallpert/course/explorables.py"])
def test_named_line_colours_contrast_with_white(path):
    """Colours the library names for lines, markers and text (not the fills of regions);
    "C1" and the like are read from the book's cycle."""
    mpl.rcParams["axes.prop_cycle"] = mpl.rc_params_from_file(
        str(ROOT / "matplotlibrc"), use_default_template=True)["axes.prop_cycle"]
    text = (ROOT / path).read_text(encoding="utf-8")
    named = set(re.findall(r"\b(?:color|line_color|text_color|mfc)=\"([^\"]+)\"", text))
    named -= {"none"}
    assert named
    low = {c: round(contrast_on_white(c), 2) for c in named if contrast_on_white(c) < 3.0}
    # light greys kept on purpose: guide lines (constant damping rays, the fuselage band)
    low.pop("0.75", None)
    low.pop("0.85", None)
    assert low == {}, f"{path}: line or text colours below 3:1 on white: {low}"
