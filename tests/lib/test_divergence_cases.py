"""Figures 16.40-16.41 (Section 16.8): the two cases drawn from the C_l_beta and C_N_beta sweeps
are what the text says they are."""

import numpy as np
import pytest

from smallpert.linear import sweeps
from smallpert.linear.modes import lateral_modes, modes_by_name


@pytest.mark.parametrize("coef, value, mode, rate", [("Cl_beta", -0.041, "spiral", 0.0038),
                                                     ("Cn_beta", -0.3, None, 0.4146)])
def test_divergent_roots(b747, coef, value, mode, rate):
    A = sweeps.lateral_builder(b747.condition("2"), coef)(value)
    w = np.linalg.eigvals(A)
    unstable = w[w.real > 0]
    assert np.all(unstable.imag == 0)  # aperiodic divergences, no oscillation
    assert unstable.real.max() == pytest.approx(rate, abs=5e-4)
    if mode:
        assert modes_by_name(lateral_modes(A))[mode].eigenvalue.real == pytest.approx(rate, abs=5e-4)


def test_nominal_condition_2_is_stable(b747):
    A = sweeps.lateral_builder(b747.condition("2"), "Cn_beta")(b747.condition("2").coefficient("Cn_beta"))
    assert np.all(np.linalg.eigvals(A).real < 0)
