"""A 12-state nonlinear model of an aircraft in one flight condition and its Jacobians F
and G (16.94-16.99); the chapters fly it with the Boeing 747 of the data files.

The model is the full 12-state rigid body of 16.1 (states in the order of 16.84, inputs
16.85) with aerodynamic coefficients expanded about the trim of a flight condition, in the
stability axes of that trim, with the dynamic pressure, the Mach number, the aerodynamic
angles and the non-dimensional rates computed from the instantaneous velocity:

    |V| = sqrt(U^2 + V^2 + W^2),  alpha = atan(W/U),  beta = asin(V/|V|),
    qbar = rho |V|^2 / 2,  M = |V| / a0,  alphadot = (U Wdot - W Udot) / (U^2 + W^2),
    C_L = C_L0 + C_La alpha + C_Lalphadot alphadot cbar/(2|V|) + C_Lq Q cbar/(2|V|)
          + C_LM (M - M0) + C_Lde (delta_e - delta_e0),
    C_D = C_D0 + C_Da alpha + C_DM (M - M0) (+ C_Dde ...),
    C_M = C_Ma alpha + C_Malphadot ... + C_Mq ... + C_MM (M - M0) + C_Mde (delta_e - delta_e0),
    C_Y, C_l, C_n linear in beta, P b/(2|V|), R b/(2|V|), delta_a, delta_r,
    X_A = qbar S (C_L sin alpha - C_D cos alpha),  Z_A = -qbar S (C_L cos alpha + C_D sin alpha),
    T = C_T qbar S with C_T = k_V |V|^eta delta_T (16.76 with C_T,Fix = 0), along x.

The density follows the ISA layer of the trim altitude with the height h = h0 - Z_E
(``density="isa"``, :func:`smallpert.atmosphere.isa_layer`):
rho = rho0 (1 - k_T Z_E)^n exp(k_x Z_E) with k_T = (dT/dh) / T(h0), n = -g0/(R dT/dh) - 1
in the troposphere and k_T = 0, k_x = g0 / (R T) in the isothermal layer above it; with
``density="constant"`` (k_T = k_x = 0) the z_E dependence is left out, as 16.71 does.
The speed of sound stays a0. C_L0 is the lift coefficient that balances the weight,
m g cos(gamma0) / (qbar0 S), and the throttle setting delta_T0 balances the drag; the
elevator setting of the trim is the origin of the C_M expansion. Because alphadot contains
Wdot, the equations are implicit, r(xdot, x, u) = M(x) xdot - f(x, u) = 0; the Jacobians
follow from the implicit function theorem: F = -(dr/dxdot)^-1 dr/dx,
G = -(dr/dxdot)^-1 dr/du at the trim.

:mod:`smallpert.nonlinear` holds the other nonlinear model of the package, the fast 3-DoF
longitudinal one of Exercise 16.5; the two share the ISA, the central differences and the
integrator, and the tests check that their Jacobians agree.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..atmosphere import G0, R_AIR, isa_layer
from ..nonlinear import central_differences, integrate
from ..validate import choice
from . import rigid_body as rb
from .cache import cached
from .mass_matrix import X_LD, X_LON

__all__ = ["STATES", "RATES", "INPUTS", "PARAMETERS", "COEFF_NAMES", "symbolic_residual",
           "symbolic_actions", "symbolic_jacobians", "RigidBodyModel", "model_for", "simulate",
           "simulate_linear"]

STATES = X_LON + X_LD
RATES = tuple(rb.rate_of(s) for s in STATES)
INPUTS = sp.symbols("delta_T delta_e delta_a delta_r", real=True)

COEFF_NAMES = ("CL_alpha", "CL_alphadot", "CL_q", "CL_M", "CL_de", "CD_alpha", "CD_M", "CD_de",
               "CM_alpha", "CM_alphadot", "CM_q", "CM_M", "CM_de",
               "CY_beta", "CY_p", "CY_r", "CY_da", "CY_dr",
               "Cl_beta", "Cl_p", "Cl_r", "Cl_da", "Cl_dr",
               "Cn_beta", "Cn_p", "Cn_r", "Cn_da", "Cn_dr")
_OTHER = ("m", "g", "Ixx", "Iyy", "Izz", "Ixz", "S", "cbar", "b", "rho", "a0", "M0",
          "CL0", "CD0", "kV", "de0", "kT", "nh", "kx")
PARAMETERS = tuple(sp.Symbol(n, real=True) for n in _OTHER + COEFF_NAMES)
_P = {s.name: s for s in PARAMETERS}


def symbolic_residual(eta: int = -2) -> sp.Matrix:
    """r(xdot, x, u) of the nonlinear model (12-vector, order 16.84), parameters symbolic."""
    return _model(eta)[0]


@cached
def symbolic_actions(eta: int = -2) -> sp.Matrix:
    """Aerodynamic + propulsive (X, Y, Z, L, M, N) of the model in body axes (6-vector)."""
    return _model(eta)[1]


def _model(eta):
    p = _P
    U, V, W, P, Q, R = rb.U, rb.V, rb.W, rb.P, rb.Q, rb.R
    dT, de, da, dr = INPUTS
    Vt = sp.sqrt(U**2 + V**2 + W**2)
    alpha = sp.atan(W / U)
    beta = sp.asin(V / Vt)
    # ISA density about the trim altitude (altitude h0 - Z_E, see the module docstring);
    # kT = kx = 0 gives the constant density the text assumes
    rho = p["rho"] * (1 - p["kT"] * rb.Z_E)**p["nh"] * sp.exp(p["kx"] * rb.Z_E)
    qbar = rho * Vt**2 / 2
    alphadot = (U * rb.Wdot - W * rb.Udot) / (U**2 + W**2)
    dM = Vt / p["a0"] - p["M0"]
    lon_rate = p["cbar"] / (2 * Vt)
    lat_rate = p["b"] / (2 * Vt)
    dde = de - p["de0"]
    CL = (p["CL0"] + p["CL_alpha"] * alpha + p["CL_alphadot"] * alphadot * lon_rate
          + p["CL_q"] * Q * lon_rate + p["CL_M"] * dM + p["CL_de"] * dde)
    CD = p["CD0"] + p["CD_alpha"] * alpha + p["CD_M"] * dM + p["CD_de"] * dde
    CM = (p["CM_alpha"] * alpha + p["CM_alphadot"] * alphadot * lon_rate + p["CM_q"] * Q * lon_rate
          + p["CM_M"] * dM + p["CM_de"] * dde)
    CY = p["CY_beta"] * beta + (p["CY_p"] * P + p["CY_r"] * R) * lat_rate + p["CY_da"] * da + p["CY_dr"] * dr
    Cl = p["Cl_beta"] * beta + (p["Cl_p"] * P + p["Cl_r"] * R) * lat_rate + p["Cl_da"] * da + p["Cl_dr"] * dr
    Cn = p["Cn_beta"] * beta + (p["Cn_p"] * P + p["Cn_r"] * R) * lat_rate + p["Cn_da"] * da + p["Cn_dr"] * dr
    S_ = p["S"]
    thrust = p["kV"] * Vt**eta * dT * qbar * S_
    forces = (qbar * S_ * (CL * sp.sin(alpha) - CD * sp.cos(alpha)) + thrust,
              qbar * S_ * CY,
              -qbar * S_ * (CL * sp.cos(alpha) + CD * sp.sin(alpha)))
    moments = (qbar * S_ * p["b"] * Cl, qbar * S_ * p["cbar"] * CM, qbar * S_ * p["b"] * Cn)
    sub = {rb.m: p["m"], rb.g: p["g"], rb.Ixx: p["Ixx"], rb.Iyy: p["Iyy"], rb.Izz: p["Izz"], rb.Ixz: p["Ixz"],
           **rb.actions_substitution(forces, moments)}
    by = rb.residuals(lambda e: e.xreplace(sub))
    return sp.Matrix([by[s] for s in STATES]), sp.Matrix(list(forces) + list(moments))


@cached
def symbolic_jacobians(eta: int = -2):
    """(r, dr/dxdot, dr/dx, dr/du) of the model, symbolic in states, rates, inputs, parameters."""
    r = symbolic_residual(eta)
    return r, r.jacobian(list(RATES)), r.jacobian(list(STATES)), r.jacobian(list(INPUTS))


def _values(fc, Tmax: float, eta: int, density: str) -> dict:
    c = dict(fc.coefficients)
    get = lambda k: float(c.get(k, 0.0))  # noqa: E731  coefficients the file omits are zero
    qbar0 = fc.qbar
    CL0 = fc.m * fc.g * math.cos(fc.gamma0) / (qbar0 * fc.S)
    CD0 = get("CD")
    kV = Tmax / (qbar0 * fc.S * fc.U0**eta)  # T = Tmax at delta_T = 1 and |V| = U0
    choice("density", density, ("isa", "constant"))
    layer = isa_layer(fc.altitude)
    T_h0 = layer.T_base + layer.lapse * (fc.altitude - layer.base)
    isa = density == "isa"
    vals = {"m": fc.m, "g": fc.g, "Ixx": fc.require("Ixx"), "Iyy": fc.Iyy, "Izz": fc.require("Izz"),
            "Ixz": fc.require("Ixz"), "S": fc.S, "cbar": fc.cbar, "b": fc.require("b"), "rho": fc.rho,
            "a0": fc.a, "M0": fc.mach, "CL0": CL0, "CD0": CD0, "kV": kV, "de0": 0.0,
            "kT": layer.lapse / T_h0 if isa else 0.0, "nh": layer.exponent,
            "kx": G0 / (R_AIR * T_h0) if isa and not layer.lapse else 0.0}
    vals.update({k: get(k) for k in COEFF_NAMES})
    return vals


@dataclass
class RigidBodyModel:
    """The 12-state nonlinear model of one flight condition with numbers (the parameters
    substituted, lambdified): residual, rates, Jacobians (numpy). Made by :func:`model_for`."""

    fc: object
    Tmax: float
    eta: int
    values: dict
    x0: np.ndarray
    u0: np.ndarray
    _r: object
    _Mx: object
    _Rx: object
    _Ru: object
    _act: object = None

    def actions(self, x, u, xdot=None) -> np.ndarray:
        """Aerodynamic + propulsive forces and moments (X, Y, Z, L, M, N) at (x, u)."""
        xdot = np.zeros(12) if xdot is None else xdot
        return np.array(self._act(xdot, x, u), dtype=float).ravel()

    @property
    def xdot0(self) -> np.ndarray:
        return self.rates(self.x0, self.u0)

    def rates(self, x, u) -> np.ndarray:
        """xdot = M(x, u)^-1 f(x, u) with f = -r(0, x, u) (the model is linear in xdot)."""
        z = np.zeros(12)
        M = np.array(self._Mx(z, x, u), dtype=float)
        f = -np.array(self._r(z, x, u), dtype=float).ravel()
        return np.linalg.solve(M, f)

    def jacobians(self, x=None, u=None):
        """F = -M^-1 dr/dx and G = -M^-1 dr/du at (x, u), with xdot = rates(x, u)."""
        x = self.x0 if x is None else np.asarray(x, dtype=float)
        u = self.u0 if u is None else np.asarray(u, dtype=float)
        xd = self.rates(x, u)
        M = np.array(self._Mx(xd, x, u), dtype=float)
        F = -np.linalg.solve(M, np.array(self._Rx(xd, x, u), dtype=float))
        G = -np.linalg.solve(M, np.array(self._Ru(xd, x, u), dtype=float))
        return F, G

    def finite_difference_jacobians(self, x=None, u=None, h: float = 1e-6):
        """Central differences of rates(x, u), relative step h (the independent check of
        :meth:`jacobians`)."""
        x = self.x0 if x is None else np.asarray(x, dtype=float)
        u = self.u0 if u is None else np.asarray(u, dtype=float)
        return central_differences(self.rates, x, u, h * np.maximum(1.0, np.abs(x)),
                                   h * np.maximum(1.0, np.abs(u)))


def model_for(fc, Tmax: float = 4 * 205e3, thrust_law: str | None = None,
              density: str = "isa") -> RigidBodyModel:
    """The nonlinear model of condition ``fc`` (stability axes of its trim).

    ``density="isa"`` lets the air density follow the ISA with the altitude h0 - Z_E (the
    text neglects this, dropping the z_E term of 16.66); ``"constant"`` freezes it.

    ``Tmax`` is the maximum thrust at the reference speed (default four engines of about
    205 kN, the JT9D class); it only scales the throttle column of G, since the derivative
    tables of the data files carry no throttle data.
    """
    from ..data import THRUST_LAWS

    eta = THRUST_LAWS[choice("thrust_law", thrust_law or fc.thrust_law, sorted(THRUST_LAWS))]
    vals = _values(fc, Tmax, eta, density)
    p = [vals[s.name] for s in PARAMETERS]

    def lam(f):
        return lambda xdot, x, u: f(xdot, x, u, p)

    # trim: level flight in stability axes, W0 = Theta0 ... = 0 except Theta0 = gamma0
    U0 = fc.U0
    x0 = np.zeros(12)
    x0[STATES.index(rb.U)] = U0
    x0[STATES.index(rb.Theta)] = fc.gamma0
    qS = fc.qbar * fc.S
    D0 = qS * vals["CD0"]
    T0 = D0 + fc.m * fc.g * math.sin(fc.gamma0)
    dT0 = T0 / Tmax
    u0 = np.array([dT0, 0.0, 0.0, 0.0])
    return RigidBodyModel(fc=fc, Tmax=Tmax, eta=eta, values=vals, x0=x0, u0=u0,
                          **{k: lam(f) for k, f in zip(("_r", "_Mx", "_Rx", "_Ru", "_act"), _lambdified(eta), strict=True)})


@functools.lru_cache(maxsize=None)
def _lambdified(eta: int) -> tuple:
    """r, dr/dxdot, dr/dx, dr/du and the actions as numpy functions of (rates, states,
    inputs, parameters): lambdified once per thrust law and process (half a second each
    time), every flight condition then only supplies its parameter values."""
    args = (list(RATES), list(STATES), list(INPUTS), list(PARAMETERS))
    return tuple(sp.lambdify(args, e, modules="numpy", cse=True) for e in (*symbolic_jacobians(eta), symbolic_actions(eta)))


def simulate(model: RigidBodyModel, t_eval, x0=None, u_fun=None, rtol: float = 1e-9,
             atol: float = 1e-9):
    """Integrate the nonlinear model (:func:`smallpert.nonlinear.integrate`, RK45, steps of
    at most 0.5 s) from ``x0`` (default the trim) with inputs ``u_fun(t)`` (default the trim
    settings); returns the states at ``t_eval`` as an array of shape (len(t_eval), 12)."""
    x0 = model.x0 if x0 is None else np.asarray(x0, dtype=float)
    u_fun = u_fun or (lambda t: model.u0)
    x, _ = integrate(model.rates, t_eval, x0, u_fun, rtol=rtol, atol=atol, max_step=0.5)
    return x.T


def simulate_linear(F, G, t_eval, dx0=None, du_fun=None):
    """The linearized model dx' = F dx + G du from ``dx0`` (default 0) with inputs
    ``du_fun(t)`` (default 0), integrated like :func:`simulate`; returns dx at ``t_eval``,
    shape (len(t_eval), n). The states that drift along the nominal trajectory (X_E) are
    added by the caller."""
    n = F.shape[0]
    dx0 = np.zeros(n) if dx0 is None else np.asarray(dx0, dtype=float)
    du_fun = du_fun or (lambda t: np.zeros(G.shape[1]))
    x, _ = integrate(lambda x, u: F @ x + G @ u, t_eval, dx0, du_fun, rtol=1e-10, atol=1e-10,
                     max_step=0.5)
    return x.T
