"""ISA against published table values (ICAO Doc 7488 / US Standard Atmosphere 1976)."""

import pytest

from smallpert.atmosphere import isa


@pytest.mark.parametrize("h,T,p,rho,a", [
    (0.0, 288.15, 101325.0, 1.2250, 340.294),
    (5000.0, 255.65, 54019.9, 0.73612, 320.529),
    (11000.0, 216.65, 22632.1, 0.36392, 295.070),
    (20000.0, 216.65, 5474.89, 0.088035, 295.070),
])
def test_isa_table(h, T, p, rho, a):
    s = isa(h)
    assert s.temperature == pytest.approx(T, abs=0.01)
    assert s.pressure == pytest.approx(p, rel=2e-4)
    assert s.density == pytest.approx(rho, rel=5e-4)
    assert s.speed_of_sound == pytest.approx(a, abs=0.01)


def test_isa_range():
    with pytest.raises(ValueError, match="outside the ISA range"):
        isa(1.0e5)
