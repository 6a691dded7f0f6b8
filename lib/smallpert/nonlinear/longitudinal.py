"""The nonlinear longitudinal (3-DoF) view of the aircraft model: trim, Jacobian, time histories.

The package has one set of nonlinear equations of motion and one trim: the 12-state rigid
body of :mod:`smallpert.nonlinear.rigid_body_model` (:class:`~smallpert.nonlinear.rigid_body_model.RigidBodyModel`,
:meth:`~smallpert.nonlinear.rigid_body_model.RigidBodyModel.trim`). :class:`LongitudinalModel` is a
thin view of it restricted to the symmetric motion (no sideslip, roll or yaw: the lateral
states zero, where they stay), written in wind axes, with the state

    x = (V, alpha, q, theta, h, x_E)

- V the airspeed, alpha the angle of attack measured from the x axis of the reference
  condition's stability axes (body-fixed), q the pitch rate, theta the pitch attitude,
  h = -z_E the altitude and x_E the range - and the input u = (delta_e, T): the elevator
  deflection (rad, measured from the reference setting) and the thrust (N, along the body
  x axis). With the flight-path angle gamma = theta - alpha the equations are

    m V'         = T cos(alpha) - D - m g sin(gamma)
    m V alpha'   = -T sin(alpha) - L + m V q + m g cos(gamma)
    Iyy q'       = qbar S cbar C_M
    theta'       = q,   h' = V sin(gamma),   x_E' = V cos(gamma),

with L = qbar S C_L, D = qbar S C_D, qbar = rho(h) V^2 / 2. The aerodynamic coefficients
are the first-order expansions 16.66-16.71 about the reference condition of a data file
(Table 16.3), with the non-dimensional rates built from the *instantaneous* speed:

    C_L = C_L0 + C_L_alpha alpha + C_L_q q cbar/(2V) + C_L_alphadot alpha' cbar/(2V)
          + C_L_M (M - M0) + C_L_de delta_e
    C_D = C_D0 + C_D_alpha alpha + C_D_q q cbar/(2V) + C_D_alphadot alpha' cbar/(2V)
          + C_D_M (M - M0) + C_D_de delta_e
    C_M =        C_M_alpha alpha + C_M_q q cbar/(2V) + C_M_alphadot alpha' cbar/(2V)
          + C_M_M (M - M0) + C_M_de delta_e,

M = V / a(h). C_L0 and C_D0 are the condition's C_L and C_D (``cl0="data"``) and C_M0 = 0:
the reference condition is a trim at alpha = 0, delta_e = 0. (``cl0="weight"`` takes
C_L0 = m g cos(Gamma0) / (qbar0 S) instead, so that the weight is balanced exactly at
alpha = 0.) Coefficients a file omits (C_D_q, C_D_alphadot, C_D_de) are zero.

Because C_L, C_D and C_M contain alpha', the equations are implicit; the full model
solves its mass matrix (16.88-16.91; in wind axes m V + qbar S C_L_alphadot cbar/(2V)
multiplies alpha', the counterpart of m - Z_wdot) for the rates.

The thrust follows the aircraft's thrust law 16.79 at constant density:
T_eff = T (V / U0)^(2 + eta); eta = -2 (constant thrust) makes it independent of speed.
The density and the speed of sound follow the ISA with the altitude (``density="isa"``;
the closed form of the ISA layer of the reference altitude, :func:`smallpert.atmosphere.isa_layer`)
or stay at the reference values (``density="constant"``, what the linear model 16.147
assumes, 16.71 dropping z_E).

How the view maps onto the 12-state model: U = V cos(alpha), W = V sin(alpha), Q = q,
Theta = theta, X_E = x_E, Z_E = h0 - h; V' = (U U' + W W')/V, alpha' = (U W' - W U')/V^2.
The options of the full model it uses: ``cl0`` as here, ``thrust_density="reference"``
with ``Tmax`` = 1 N (the throttle is the thrust in newtons, 16.79 at constant density),
and with ``density="isa"`` also ``speed_of_sound="isa"`` (a(h) of the ISA layer; the
full model's density and speed of sound follow the ISA layer of the reference altitude,
which is the ISA itself as long as the flight stays in that layer). :func:`central_differences`
and :func:`integrate` here are the ones the full model uses too.

The linearization of these equations at a trim is the longitudinal model 16.147b-c in
the state (V, alpha, q, theta) instead of (u, w, q, theta): at a trim in the stability axes
u = dV and w = V0 d(alpha) to first order (:func:`perturbation_map`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..data.aircraft import THRUST_LAWS, FlightCondition, condition_argument
from ..validate import choice
from .numerics import central_differences, integrate
from .rigid_body_model import model_for
from .trim import WIND_INPUTS, WIND_STATES, Trim

__all__ = ["WIND_STATES", "WIND_INPUTS", "LongitudinalModel", "Trim", "Response", "perturbation_map",
           "to_linear_states", "from_linear_states"]


@dataclass(frozen=True)
class Response:
    """A nonlinear time history: ``t`` (n,), ``x`` (6, n), ``u`` (2, n)."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    nfev: int = 0

    def perturbations(self, trim: Trim) -> np.ndarray:
        """(dV, d alpha, q, d theta) about ``trim``, shape (4, n): the states of Exercise 16.5."""
        return self.x[:4] - trim.x[:4, None]

    def at(self, t: float) -> np.ndarray:
        """The state at time ``t`` (linear interpolation between output points)."""
        return np.array([np.interp(t, self.t, row) for row in self.x])


@dataclass(frozen=True)
class LongitudinalModel:
    """The nonlinear longitudinal model of one flight condition: a view of the 12-state
    rigid body :class:`smallpert.nonlinear.rigid_body_model.RigidBodyModel` in symmetric flight, in
    wind axes (see the module docstring).

    Its Jacobian at the trim agrees with the A_LON the source prints for the B747 in
    condition 2 (16.196; the first two rows here) within 2e-4:

    >>> import numpy as np
    >>> from smallpert.data.aircraft import load_aircraft
    >>> model = LongitudinalModel.from_condition(load_aircraft("b747").condition("2"))
    >>> trim = model.trim()
    >>> A, b = model.jacobian_lon(trim)
    >>> printed = [[-0.0212, 0.0466, 0.0, -9.81], [-0.2231, -0.5841, 80.0055, 0.0]]
    >>> bool(np.allclose(A[:2], printed, atol=2e-4))
    True
    """

    fc: FlightCondition
    full: object = field(repr=False)  # the RigidBodyModel, thrust in newtons (Tmax = 1 N)
    eta: int
    density: str
    cl0: str

    @classmethod
    def from_condition(cls, fc: FlightCondition, *, density: str = "isa", cl0: str = "data",
                       thrust_law: str | None = None) -> "LongitudinalModel":
        fc = condition_argument(fc)
        choice("density", density, ("isa", "constant"))
        choice("cl0", cl0, ("data", "weight"))
        law = choice("thrust_law", thrust_law or fc.thrust_law, sorted(THRUST_LAWS))
        full = model_for(fc, Tmax=1.0, thrust_law=law, density=density, cl0=cl0,
                         thrust_density="reference",
                         speed_of_sound="isa" if density == "isa" else "constant")
        return cls(fc=fc, full=full, eta=THRUST_LAWS[law], density=density, cl0=cl0)

    @property
    def coefficients(self) -> dict:
        """The parameters of the full model (coefficients C_L0, C_D0, C_L_alpha ...)."""
        return self.full.values

    # --- the equations ------------------------------------------------------------------
    def rates(self, x, u) -> np.ndarray:
        """x-dot = f(x, u) for x = (V, alpha, q, theta, h, x_E), u = (delta_e, T): the
        symmetric rates of the full model (:meth:`RigidBodyModel.symmetric_rates`) at
        U = V cos(alpha), W = V sin(alpha), Z_E = h0 - h, transformed to wind axes."""
        V, alpha, q, theta, h, xE = (float(v) for v in x)
        self.full.check_altitude(h)
        U, W = V * math.cos(alpha), V * math.sin(alpha)
        Ud, Wd, qd, xEd, zEd, thd = self.full.symmetric_rates(
            (U, W, q, xE, self.fc.altitude - h, theta), (float(u[1]), float(u[0])))
        return np.array([(U * Ud + W * Wd) / V, (U * Wd - W * Ud) / (V * V), qd, thd, -zEd, xEd])

    # --- trim ---------------------------------------------------------------------------
    def trim(self, V: float | None = None, h: float | None = None, gamma: float | None = None,
             tol: float = 1e-12) -> Trim:
        """Steady straight flight at airspeed ``V``, altitude ``h`` and flight-path angle
        ``gamma`` (defaults: the reference condition's U0, altitude and Gamma0): the trim of
        the full model (:meth:`RigidBodyModel.trim`: V' = alpha' = q' = 0 with q = 0 and
        theta = gamma + alpha solved for alpha, delta_e and the thrust T), in wind axes.
        Raises :class:`ModelError` if it fails. The reference condition's own trim is the one
        the full model found when it was made."""
        if (V, h, gamma, tol) == (None, None, None, 1e-12):  # what model_for solved already
            x12, u4, res = self.full.x0, self.full.u0, self.full.trim_residual
        else:
            x12, u4, res = self.full.trim(V, h, gamma, tol)
        x = _symmetric_to_wind(x12, self.fc.altitude)
        return Trim(x=x, u=np.array([u4[1], u4[0]]), residual=res, states=WIND_STATES, inputs=WIND_INPUTS)

    # --- linearization ------------------------------------------------------------------
    def jacobian(self, trim: Trim, rel_step: float = 1e-6):
        """Central-difference Jacobians A = df/dx (6x6) and B = df/du (6x2) at ``trim``.

        Steps are relative to a scale of each variable (V0 for V, 1 rad for angles, 1 rad/s
        for q, 1 km for h and x_E, the weight for T)."""
        xs = np.array([trim.V, 1.0, 1.0, 1.0, 1000.0, 1000.0]) * rel_step
        us = np.array([1.0, self.fc.m * self.fc.g]) * rel_step
        return central_differences(self.rates, trim.x, trim.u, xs, us)

    def jacobian_lon(self, trim: Trim, rel_step: float = 1e-6):
        """The Jacobian in the variables of 16.147: A (4x4) in (u, w, q, theta) and the
        elevator column B (4,), obtained from :meth:`jacobian` with the first-order change
        of variables u = dV, w = V0 d(alpha) (:func:`perturbation_map`); the h and x_E
        columns, absent from 16.147b, are dropped."""
        A6, B6 = self.jacobian(trim, rel_step)
        P = perturbation_map(trim.V)
        A = P @ A6[:4, :4] @ np.linalg.inv(P)
        return A, P @ B6[:4, 0]

    # --- time histories -----------------------------------------------------------------
    def simulate(self, trim: Trim, t_eval, elevator=None, thrust=None, x0=None, breakpoints=(),
                 rtol: float = 1e-8, atol: float = 1e-10, method: str = "RK45") -> Response:
        """Integrate from ``x0`` (default: the trim state) with :func:`integrate`
        (``scipy.integrate.solve_ivp``).

        ``elevator(t)`` and ``thrust(t)`` give the *changes* of delta_e (rad) and T (N) from
        their trim values (None: held at trim). Integration restarts at each of the
        ``breakpoints`` (times where a command jumps or has a corner). ``atol`` applies to
        every state in its scaled form (V/V0, angles, q, h/V0, x_E/V0)."""
        t_eval = np.asarray(t_eval, dtype=float)
        de = elevator or (lambda t: 0.0)
        dT = thrust or (lambda t: 0.0)

        def u_of(t):
            return np.array([trim.delta_e + de(t), trim.thrust + dT(t)])

        scale = np.array([trim.V, 1.0, 1.0, 1.0, trim.V, trim.V])
        x, nfev = integrate(self.rates, t_eval, trim.x if x0 is None else x0, u_of,
                            breakpoints=breakpoints, scale=scale, rtol=rtol, atol=atol, method=method)
        u = np.array([[trim.delta_e + de(t) for t in t_eval], [trim.thrust + dT(t) for t in t_eval]])
        return Response(t=t_eval, x=x, u=u, nfev=nfev)


def _symmetric_to_wind(x12, h0: float) -> np.ndarray:
    """(V, alpha, q, theta, h, x_E) of a 12-state vector (order 16.84) in symmetric flight."""
    U, W, Q, XE, ZE, TH = (float(v) for v in x12[:6])
    return np.array([math.hypot(U, W), math.atan2(W, U), Q, TH, h0 - ZE, XE])


def perturbation_map(V0: float) -> np.ndarray:
    """P with (u, w, q, theta) = P (dV, d alpha, q, d theta) to first order at a trim with
    speed V0 in its stability axes: P = diag(1, V0, 1, 1) (u = dV cos 0, w = V0 d alpha)."""
    return np.diag([1.0, float(V0), 1.0, 1.0])


def to_linear_states(trim: Trim, x) -> np.ndarray:
    """The exact body-axis perturbations (u, w, q, theta) of nonlinear states ``x`` (4 or 6
    rows, any number of columns), in the stability axes of ``trim``:
    u = V cos(alpha - alpha0) - V0, w = V sin(alpha - alpha0)."""
    x = np.asarray(x, dtype=float)
    da = x[1] - trim.alpha
    return np.array([x[0] * np.cos(da) - trim.V, x[0] * np.sin(da), x[2], x[3] - trim.theta])


def from_linear_states(trim: Trim, y) -> np.ndarray:
    """The inverse of :func:`to_linear_states`: (dV, d alpha, q, d theta) from (u, w, q, theta)."""
    y = np.asarray(y, dtype=float)
    V = np.hypot(trim.V + y[0], y[1])
    return np.array([V - trim.V, np.arctan2(y[1], trim.V + y[0]), y[2], y[3]])
