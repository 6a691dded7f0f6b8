"""One trim type: the steady straight flight a nonlinear model is linearized about.

Both nonlinear models return a :class:`Trim`: the 12-state rigid body of
:mod:`smallpert.nonlinear.rigid_body_model` (body axes, ``states`` = its 12 state names) and its
longitudinal view :mod:`smallpert.nonlinear.longitudinal` (wind axes, :data:`WIND_STATES`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ModelError

__all__ = ["Trim", "WIND_STATES", "WIND_INPUTS"]

WIND_STATES = ("V", "alpha", "q", "theta", "h", "x_E")  # the longitudinal view, wind axes
WIND_INPUTS = ("delta_e", "thrust")


@dataclass(frozen=True)
class Trim:
    """A trimmed steady straight flight: state ``x`` and input ``u``, named by ``states`` and
    ``inputs``, and ``residual``, the largest |rate| left at the solution.

    The properties read the wind-axes states (``V``, ``alpha``, ``theta``, ``gamma``,
    ``h``; a 12-state body-axis trim refuses them, its ``V`` being a side velocity) and the
    inputs ``delta_e`` and ``thrust`` by name. A Trim unpacks as
    ``x, u, residual = trim``.

    Examples
    --------
    >>> import numpy as np
    >>> tr = Trim(x=np.array([250.0, 0.05, 0.0, 0.05, 6000.0, 0.0]), u=np.array([-0.01, 1e5]), residual=0.0)
    >>> tr.V, tr.gamma, tr.delta_e
    (250.0, 0.0, -0.01)
    """

    x: np.ndarray
    u: np.ndarray
    residual: float
    states: tuple = WIND_STATES
    inputs: tuple = WIND_INPUTS

    def __iter__(self):
        return iter((self.x, self.u, self.residual))

    def _get(self, names, values, name: str) -> float:
        if name not in names:
            raise ModelError(f"this trim has no {name!r} (its variables: {', '.join(map(str, names))})")
        return float(values[names.index(name)])

    def state(self, name: str) -> float:
        """The trim value of the state ``name``."""
        return self._get(self.states, self.x, name)

    def _wind(self, name: str) -> float:
        if tuple(self.states) != WIND_STATES:
            raise ModelError(f"{name} is a wind-axes state and this trim has no {name!r} of that meaning (its "
                             f"states: {', '.join(map(str, self.states))}); read them with trim.state(...)")
        return self.state(name)

    @property
    def V(self) -> float:
        return self._wind("V")

    @property
    def alpha(self) -> float:
        return self._wind("alpha")

    @property
    def theta(self) -> float:
        return self._wind("theta")

    @property
    def gamma(self) -> float:
        """Flight-path angle theta - alpha (symmetric flight, no wind)."""
        return self.theta - self.alpha

    @property
    def h(self) -> float:
        return self._wind("h")

    @property
    def delta_e(self) -> float:
        return self._get(self.inputs, self.u, "delta_e")

    @property
    def thrust(self) -> float:
        return self._get(self.inputs, self.u, "thrust")

