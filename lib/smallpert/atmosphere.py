"""The International Standard Atmosphere.

We do not write our own: the ``ambiance`` package implements the ICAO Standard
Atmosphere 1993 (identical to ISA below 32 km) and is tested by its authors; our own
tests check it against published ISA table values.

The nonlinear model (:mod:`smallpert.nonlinear.rigid_body_model`) needs the density as a formula of
the height, inside its symbolic equations: :func:`isa_layer` gives the constants of the ISA
layer at an altitude (the troposphere, constant lapse rate, or the isothermal layer above
it, 0-20 km), from which the model writes the closed form of that layer; the tests check the
model's density against ``ambiance``.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass

from .errors import ModelError

__all__ = ["Atmosphere", "isa", "IsaLayer", "isa_layer", "G0", "R_AIR", "GAMMA_AIR"]

# ISA constants (ICAO Doc 7488), geopotential altitude
G0, R_AIR, GAMMA_AIR = 9.80665, 287.05287, 1.4
_T0, _P0, _LAPSE, _H11 = 288.15, 101325.0, -0.0065, 11000.0
_T11 = _T0 + _LAPSE * _H11
_P11 = _P0 * (_T11 / _T0) ** (-G0 / (R_AIR * _LAPSE))


@dataclass(frozen=True)
class Atmosphere:
    """Ambient state at a geometric altitude (SI units)."""

    altitude: float  # m
    temperature: float  # K
    pressure: float  # Pa
    density: float  # kg/m^3
    speed_of_sound: float  # m/s


def isa(altitude_m: float, *, geometric: bool = False) -> Atmosphere:
    """ISA state at ``altitude_m`` metres (valid from -5 km to 80 km).

    Altitudes in flight-test and handling-qualities reports are pressure altitudes, that is
    geopotential heights in the ISA, and the ISA tables are given in geopotential height:
    that is the default. ``geometric=True`` takes a geometric height instead (what
    ``ambiance`` expects; the two differ by 0.1 % at 20 km).

    Parameters
    ----------
    altitude_m : float
        Altitude in metres, from -5000 to 80000.
    geometric : bool
        Whether ``altitude_m`` is a geometric height rather than a geopotential one.

    Returns
    -------
    Atmosphere
        Temperature (K), pressure (Pa), density (kg/m^3) and speed of sound (m/s).

    Examples
    --------
    Sea level: the ISA's rho_0 = 1.225 kg/m^3 and a_0 = 340.29 m/s (the values the source
    uses for the B747's condition 2, Section 16.7.4):

    >>> import smallpert as sp
    >>> atm = sp.isa(0.0)
    >>> round(atm.density, 3), round(atm.speed_of_sound, 2)
    (1.225, 340.29)
    """
    import ambiance  # ~0.2 s: only the callers pay

    if isinstance(altitude_m, bool) or not isinstance(altitude_m, numbers.Real):
        raise ModelError(f"altitude_m must be a number (metres), got {altitude_m!r}")
    if not (-5000.0 <= altitude_m <= 80000.0):
        raise ModelError(f"altitude {altitude_m} m is outside the ISA range -5000..80000 m")
    h = altitude_m if geometric else float(ambiance.Atmosphere.geop2geom_height(altitude_m)[0])
    state = ambiance.Atmosphere(h)
    return Atmosphere(
        altitude=float(altitude_m),
        temperature=float(state.temperature[0]),
        pressure=float(state.pressure[0]),
        density=float(state.density[0]),
        speed_of_sound=float(state.speed_of_sound[0]),
    )


@dataclass(frozen=True)
class IsaLayer:
    """One ISA layer: base altitude (m), base temperature (K), base pressure (Pa), lapse
    rate dT/dh (K/m; 0 for the isothermal layer), and the altitudes (m) between which its
    closed form is the ISA (``bottom``, ``top``)."""

    base: float
    T_base: float
    p_base: float
    lapse: float
    bottom: float
    top: float

    @property
    def exponent(self) -> float:
        """n in rho ~ (T/T_base)^n for a layer with a lapse rate: -g0/(R lapse) - 1."""
        return -G0 / (R_AIR * self.lapse) - 1.0 if self.lapse else 0.0


def isa_layer(altitude_m: float) -> IsaLayer:
    """The ISA layer of a geopotential altitude from -5 km to 20 km: the troposphere
    (lapse -6.5 K/km) up to 11 km, the isothermal layer from 11 to 20 km."""
    if not (-5000.0 <= altitude_m <= 20000.0):
        raise ModelError(f"altitude {altitude_m} m is outside the closed-form ISA range -5000..20000 m")
    if altitude_m <= _H11:
        return IsaLayer(0.0, _T0, _P0, _LAPSE, -5000.0, _H11)
    return IsaLayer(_H11, _T11, _P11, 0.0, _H11, 20000.0)
