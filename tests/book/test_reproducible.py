"""The committed outputs do not depend on the CPU's numerical kernels (README, "Reproducible
on any machine"): rounding noise of the size that OpenBLAS's and numpy's per-CPU kernels
produce must not reach the bytes of a figure or of an explorable's data."""

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from smallpert.course.book import reproducible_svg  # noqa: E402
from smallpert.course.explorables import _stable  # noqa: E402


def _svg(y, shift=0.0) -> str:
    import io

    fig, ax = plt.subplots(figsize=(4, 3))
    fig.subplots_adjust(left=0.125 + shift)  # where the axes sit: their clip path's hashed id
    t = np.linspace(0, 10, 400)
    ax.plot(t, y, marker="o", markevery=40)
    ax.set_ylim(-1.2, 1.2)
    buf = io.StringIO()
    with matplotlib.rc_context({"svg.hashsalt": "smallpert", "svg.fonttype": "path"}):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    return buf.getvalue()


@pytest.fixture(scope="module")
def pair():
    """One curve drawn twice: exactly, and with relative noise of 1e-13 (a few hundred ulps,
    more than two kernels' eigenvalues or responses differ by) in the data and in the axes'
    position (a layout computed with other kernels puts them a few ulps elsewhere)."""
    y = np.sin(np.linspace(0, 10, 400)) * np.exp(-0.1 * np.linspace(0, 10, 400))
    return _svg(y), _svg(y * (1 + 1e-13), shift=1e-14)


def test_noise_changes_matplotlib_svg(pair):
    """The check below is not vacuous: the raw SVGs differ (the hashed clip-path id at least)."""
    a, b = pair
    assert a != b


def test_noise_does_not_reach_the_reproducible_svg(pair):
    a, b = (reproducible_svg(s, "fig-x") for s in pair)
    assert a == b


def test_ids_numbered_under_the_figure_name_and_references_kept(pair):
    svg = reproducible_svg(pair[0], "16-7-fig-a")
    ids = re.findall(r'id="(16-7-fig-a-[pmh]\d+)"', svg)
    assert ids and len(ids) == len(set(ids))
    assert not re.search(r'"[pmh][0-9a-f]{10}"|#[pmh][0-9a-f]{10}\b', svg)  # no hashed id left
    for ref in re.findall(r"#(16-7-fig-a-[pmh]\d+)", svg):  # every reference has its definition
        assert ref in ids


def test_coordinates_rounded_glyph_scales_kept(pair):
    svg = reproducible_svg(pair[0], "f")
    body = re.sub(r"scale\([^)]*\)", "", svg)
    assert not re.search(r"\d\.\d{3,}", body)
    assert re.findall(r"scale\([^)]*\)", svg) == re.findall(r"scale\([^)]*\)", pair[0])
    assert svg.startswith('<?xml version="1.0"')
    assert " -0 " not in svg and '"-0"' not in svg


def test_round_half_of_a_hundredth_is_the_same_everywhere():
    """Values a whisker apart round alike; -0.001 is written 0, not -0."""
    svg = '<path d="M 17.206553 -0.001 L 17.206552 0.0004"/>'
    assert reproducible_svg(svg, "f") == '<path d="M 17.21 0 L 17.21 0"/>'


def test_explorable_arrays_rounded_alike():
    rng = np.random.default_rng(0)
    roots = rng.normal(size=1000) * 3
    noisy = roots * (1 + rng.uniform(-1e-14, 1e-14, size=roots.size))
    assert not np.array_equal(roots, noisy)
    assert np.array_equal(_stable(roots), _stable(noisy))
    assert np.max(np.abs(_stable(roots) - roots)) <= 5e-10
    assert not np.signbit(_stable(np.array([-1e-12]))).any()
