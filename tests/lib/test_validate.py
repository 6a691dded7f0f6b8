"""The shared argument checks: every bad choice or matrix is a ModelError (a SmallpertError
and a ValueError) that names the argument, in whichever module it is made."""

import math

import numpy as np
import pytest

from smallpert.linear import approximations, models, modes, sweeps
from smallpert.data import load_aircraft
from smallpert.linear.derivatives import lateral_derivatives, longitudinal_derivatives
from smallpert.errors import ModelError, SmallpertError
from smallpert.validate import choice, square_matrix


def test_choice():
    assert choice("form", "exact", ("exact", "simplified")) == "exact"
    for bad in ("Exact", None, ["exact"], {"exact": 1}, 1):
        with pytest.raises(ModelError, match=r"form must be one of 'exact', 'simplified'") as info:
            choice("form", bad, ("exact", "simplified"))
        assert isinstance(info.value, SmallpertError) and isinstance(info.value, ValueError)


@pytest.mark.parametrize("A,message", [
    (np.zeros((3, 4)), "square"),
    (np.zeros(4), "square"),
    (np.zeros((5, 5)), "4x4 or 6x6"),
    (np.full((4, 4), math.nan), "non-finite"),
    ([["a", "b"], ["c", "d"]], "not a numeric matrix"),
])
def test_square_matrix(A, message):
    with pytest.raises(ModelError, match=message):
        square_matrix("A", A, (4, 6))


def test_square_matrix_returns_a_float_copy():
    A = [[1, 2], [3, 4]]
    M = square_matrix("A", A)
    assert M.dtype == float and M.shape == (2, 2) and np.array_equal(M, A)


def test_the_library_refuses_bad_choices_alike():
    fc = load_aircraft("b747").condition("2")
    dlon, dlat = longitudinal_derivatives(fc), lateral_derivatives(fc)
    calls = [
        lambda: models.longitudinal_matrices(dlon, form="exakt"),
        lambda: models.lateral_matrices(dlat, order="p,r"),
        lambda: models.lateral_transform(fc.U0, "v,p,r,phi", "beta"),
        lambda: approximations.roll(dlat, form="dotted"),
        lambda: approximations.spiral(dlat, form="dotted"),
        lambda: approximations.spiral_sideslip_ratio(dlat, form="dotted"),
        lambda: sweeps.coefficient_stack(fc, "Cl_beta", [0.0, 1.0], axis="vertical"),
        lambda: sweeps.batch_eigvals(np.zeros((3, 2, 2)), method="qr"),
        lambda: modes.longitudinal_modes(np.zeros((5, 5)), fc.U0, fc.cbar),
    ]
    for call in calls:
        with pytest.raises(ModelError):
            call()
