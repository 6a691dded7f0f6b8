"""The Python side of the explorables (lib/smallpert/course/explorables.py): the precomputed grid,
its stated interpolation error, deterministic output and bad input. The page's behaviour is
tested in a browser by tests/book/test_explorables_browser.py."""

from __future__ import annotations

import re

import numpy as np
import pytest

from smallpert.course import explorables
from smallpert.errors import ModelError, SmallpertError


def A_of(p):  # a damped oscillator whose pair meets on the real axis at p = 2 (double root)
    return np.array([[0.0, 1.0], [-1.0, -p]])


def test_grid_roots_are_the_eigenvalues():
    x = np.linspace(0.0, 3.0, 31)
    e = explorables.root_locus("osc", A_of, x, parameter="p")
    for k in (0, 7, 30):
        got = np.sort_complex(e.roots[k])
        assert np.allclose(got, np.sort_complex(np.linalg.eigvals(A_of(x[k]))), atol=1e-9)


def test_stated_error_bounds_linear_interpolation():
    x = np.linspace(0.0, 3.0, 31)
    e = explorables.root_locus("osc", A_of, x, parameter="p")
    worst = 0.0
    for v in np.linspace(0.0, 3.0, 1001):
        k = min(int(np.searchsorted(x, v, side="right")) - 1, len(x) - 2)
        t = (v - x[k]) / (x[k + 1] - x[k])
        interp = (1 - t) * e.roots[k] + t * e.roots[k + 1]
        exact = np.linalg.eigvals(A_of(v))
        worst = max(worst, min(max(abs(interp - exact)), max(abs(interp - exact[::-1]))))
    # near the double root the error is of order sqrt(step); the stated error covers it
    assert 0.01 < worst <= 1.05 * e.error
    assert f"{e.error:.1e}" in e.html


def test_output_is_deterministic_and_has_no_random_ids():
    x = np.linspace(0.0, 3.0, 11)
    one = explorables.root_locus("osc", A_of, x, parameter="p").html
    explorables.matrix_2x2("m", np.eye(2))  # moves Bokeh's process-wide id counter
    two = explorables.root_locus("osc", A_of, x, parameter="p").html
    assert one == two
    assert not re.search(r"[0-9a-f]{8}-[0-9a-f]{4}-", one)
    assert not re.search(r"\bp\d{4,}\b", one)


def test_load_ships_bokehjs_inline():
    html = explorables.load().html
    assert "<script src" not in html and "http" not in html[:200] and len(html) > 1_000_000


@pytest.mark.parametrize("values", [[1.0, 0.0, 2.0], [0.0, 1.0], [[0.0, 1.0, 2.0]]])
def test_bad_grid(values):
    with pytest.raises(ModelError, match="explorable osc: the grid must be increasing"):
        explorables.root_locus("osc", A_of, values, parameter="p")


def test_non_finite_model():
    with pytest.raises(SmallpertError, match="non-finite entries on the grid of p"):
        explorables.root_locus("osc", lambda p: A_of(p) + (np.nan if p > 1.5 else 0.0), [0.0, 1.0, 2.0], parameter="p")


@pytest.mark.parametrize("A0", [np.eye(3), [[0.0, np.nan], [0.0, 0.0]], [[5.0, 0.0], [0.0, 0.0]]])
def test_bad_matrix(A0):
    with pytest.raises(ModelError, match="A0 must be a finite 2x2 matrix"):
        explorables.matrix_2x2("m", A0)


def test_response_is_the_free_response():
    from scipy.linalg import expm

    x = np.linspace(0.0, 3.0, 31)
    r = explorables.FreeResponse(np.linspace(0.0, 5.0, 51), (1.0, 0.0), {"x1": 0, "x2": 1}, stride=10)
    ys = explorables._free_responses(np.stack([A_of(p) for p in x[::10]]), r)
    assert np.allclose(ys[2][:, 37], expm(A_of(x[20]) * r.t[37]) @ [1.0, 0.0], atol=1e-12)
    e = explorables.root_locus("osc", A_of, x, parameter="p", response=r)
    assert 'name":"osc-response"' in e.html.replace('\\"', '"')


def test_bad_response_time_grid():
    r = explorables.FreeResponse(np.array([0.0, 1.0, 3.0]), (1.0, 0.0), {"x1": 0})
    with pytest.raises(ModelError, match="evenly spaced"):
        explorables.root_locus("osc", A_of, [0.0, 1.0, 2.0], parameter="p", response=r)
