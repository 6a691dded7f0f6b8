"""The accessible names and units the explorables' sliders get (smallpert.course.explorables.spoken):
the label's words without its unit, Greek names as letters, the unit from the parentheses."""

import pytest

from smallpert.course.explorables import spoken


@pytest.mark.parametrize("label, name, unit", [
    ("altitude h (m)", "altitude h", "m"),
    ("mass m (kg)", "mass m", "kg"),
    ("static margin SM", "static margin SM", ""),
    ("k_theta (elevator per theta)", "k_θ", "elevator per θ"),
    ("k_r (s), washout tau = 6 s", "k_r", "s"),
    ("Cl_beta", "C_l_β, dihedral effect", "per radian"),
])
def test_spoken(label, name, unit):
    assert spoken(label) == (name, unit)


def test_unit_given_overrides_the_label():
    assert spoken("altitude h (m)", unit="metres") == ("altitude h", "metres")
