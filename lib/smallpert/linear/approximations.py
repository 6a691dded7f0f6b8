"""Reduced-order approximations of the longitudinal modes (16.7.5).

Each function returns a :class:`SecondOrder` (omega_n, zeta and, where a reduced matrix
exists, that matrix), so that chapters can tabulate them beside the full model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..data import FlightCondition
from ..errors import ModelError
from ..validate import choice
from .derivatives import LongitudinalDerivatives, primed_lateral_derivatives
from .lti import characteristic_polynomial
from .modes import characteristics

__all__ = [
    "SecondOrder", "short_period", "short_period_coarse", "short_period_matrix",
    "pure_pitching", "pure_pitching_step", "phugoid", "phugoid_matrix", "phugoid_coarse",
    "lanchester", "phillips_phugoid",
    "FirstOrder", "spiral", "spiral_sideslip_ratio", "spiral_stable", "roll_spiral_matrix",
    "roll", "dutch_roll_matrix", "dutch_roll", "spiral_from_polynomial",
]


@dataclass(frozen=True)
class SecondOrder:
    """s^2 + 2 zeta omega_n s + omega_n^2, with the reduced matrix when there is one."""

    omega_n: float
    zeta: float
    matrix: np.ndarray | None = None
    parts: dict | None = None  # named contributions (Phillips' damping terms)

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.roots([1.0, 2.0 * self.zeta * self.omega_n, self.omega_n**2])


def _from_coefficients(two_zeta_wn: float, wn2: float, matrix=None, parts=None) -> SecondOrder:
    if wn2 <= 0:
        raise ModelError(f"omega_n^2 = {wn2:.4g} <= 0: the approximation predicts a real divergence")
    wn = math.sqrt(wn2)
    return SecondOrder(omega_n=wn, zeta=two_zeta_wn / (2.0 * wn), matrix=matrix, parts=parts)


def _from_matrix(A2: np.ndarray) -> SecondOrder:
    # characteristic polynomial of a 2x2 matrix: s^2 - tr s + det
    return _from_coefficients(-float(np.trace(A2)), float(np.linalg.det(A2)), matrix=A2)


def short_period_matrix(d: LongitudinalDerivatives) -> np.ndarray:
    """The 2x2 matrix of 16.215 (state w, q; Theta0 = 0)."""
    return np.array([
        [d.Zw, d.U0],
        [d.Mw + d.Mwdot * d.Zw, d.Mq + d.Mwdot * d.U0],
    ])


def short_period(d: LongitudinalDerivatives) -> SecondOrder:
    """Short-period approximation 16.217:
    2 zeta omega_n = -(Z_w + M_q + M_wdot U0), omega_n^2 = Z_w M_q - M_w U0.

    (The printed 16.217a has M_w U0 in place of M_wdot U0; the trace of 16.215 and the
    printed Table 16.6 both need M_wdot: see the errata.)"""
    A2 = short_period_matrix(d)
    out = _from_coefficients(-(d.Zw + d.Mq + d.Mwdot * d.U0), d.Zw * d.Mq - d.Mw * d.U0, matrix=A2)
    return out


def short_period_coarse(d: LongitudinalDerivatives) -> SecondOrder:
    """Coarse short-period approximation 16.218: 2 zeta omega_n ~ -M_q, omega_n^2 ~ -M_w U0."""
    return _from_coefficients(-d.Mq, -d.Mw * d.U0)


def pure_pitching(d: LongitudinalDerivatives) -> SecondOrder:
    """Pure pitching (theta = alpha, Figure 16.24): alpha'' - (M_q + M_alphadot) alpha' - M_alpha alpha
    = M_de delta_e, with M_alpha = U0 M_w and M_alphadot = U0 M_wdot."""
    return _from_coefficients(-(d.Mq + d.U0 * d.Mwdot), -d.U0 * d.Mw)


def pure_pitching_step(zeta: float, omega_n: float, alpha_trim: float, t) -> np.ndarray:
    """Closed-form step response of pure pitching (Figure 16.25), valid for 0 < zeta < 1:
    alpha(t) = alpha_trim [1 - e^{-zeta wn t} / sqrt(1 - zeta^2) sin(sqrt(1 - zeta^2) wn t + phi)],
    phi = atan(sqrt(1/zeta^2 - 1)).

    The source prints ``1 + ...``: with the plus sign alpha(0) = 2 alpha_trim instead of 0,
    so the sign must be minus (see the errata)."""
    if not 0.0 < zeta < 1.0:
        raise ModelError("the closed form holds for 0 < zeta < 1")
    t = np.asarray(t, dtype=float)
    wd = math.sqrt(1.0 - zeta**2) * omega_n
    phi = math.atan(math.sqrt(1.0 / zeta**2 - 1.0))
    return alpha_trim * (1.0 - np.exp(-zeta * omega_n * t) / math.sqrt(1.0 - zeta**2) * np.sin(wd * t + phi))


def phugoid_matrix(d: LongitudinalDerivatives) -> np.ndarray:
    """The 2x2 matrix of the phugoid approximation 16.222 (state u, theta; Theta0 = 0),
    from w-dot = q-dot = 0 in 16.219-16.221."""
    den = -d.Mw * d.U0 + d.Mq * d.Zw
    w_over_u = (d.Mu * d.U0 - d.Mq * d.Zu) / den
    q_over_u = (d.Mw * d.Zu - d.Mu * d.Zw) / den
    return np.array([
        [d.Xu + d.Xw * w_over_u, -d.g],
        [q_over_u, 0.0],
    ])


def phugoid(d: LongitudinalDerivatives) -> SecondOrder:
    """Phugoid approximation 16.222."""
    return _from_matrix(phugoid_matrix(d))


def phugoid_coarse(d: LongitudinalDerivatives) -> SecondOrder:
    """Coarse phugoid approximation 16.225-16.227a: 2 zeta omega_n = -X_u,
    omega_n^2 = -g Z_u / U0."""
    A2 = np.array([[d.Xu, -d.g], [-d.Zu / d.U0, 0.0]])
    return _from_coefficients(-d.Xu, -d.g * d.Zu / d.U0, matrix=A2)


def lanchester(fc: FlightCondition) -> SecondOrder:
    """Lanchester's constant-energy phugoid (16.230, 16.232): omega_n = sqrt(2) g / U0,
    zeta = C_D / (sqrt(2) C_L)."""
    return SecondOrder(omega_n=math.sqrt(2.0) * fc.g / fc.U0,
                       zeta=fc.coefficient("CD") / (math.sqrt(2.0) * fc.coefficient("CL")))


def phillips_phugoid(fc: FlightCondition) -> SecondOrder:
    """Phillips' phugoid approximation 16.233-16.234.

    omega_n = sqrt(2) g/U0 sqrt(R_s), R_s = R_Ma / (R_Ma - R_Za R_Mq), with
    R_Xa = rho S cbar C_Xa / 4m, R_Za = rho S cbar C_Za / 4m, R_Ma = rho S cbar^3 C_Ma / 8 Iyy,
    R_Mq = rho S cbar^3 C_Mq / 8 Iyy, C_Xa = C_L - C_D,a and C_Za = -(C_L,a + C_D).

    The three damping terms as the source prints them have the dimension of 1/s: they are
    contributions to the damping rate sigma = zeta omega_n (drag: (g/U0) C_D/C_L), and
    zeta = (sigma_drag + sigma_pitch + sigma_phase) / omega_n. (Printed as zeta's: see the
    errata.) ``parts`` holds the three sigma's.
    """
    c = fc.coefficient
    g, U0, rho, S, cbar, m, Iyy = fc.g, fc.U0, fc.rho, fc.S, fc.cbar, fc.m, fc.Iyy
    CXa = c("CL") - c("CD_alpha")
    CZa = -(c("CL_alpha") + c("CD"))
    CMa, CMq = c("CM_alpha"), c("CM_q")
    mu4 = 4.0 * m / (rho * S * cbar)  # 4m / (rho S cbar)
    i8 = 8.0 * Iyy / (rho * S * cbar**3)  # 8 Iyy / (rho S cbar^3)
    den = mu4 * CMa - CZa * CMq
    Rs = mu4 * CMa / den
    if Rs <= 0:
        raise ModelError(f"phugoid stability ratio R_s = {Rs:.4g} <= 0: Phillips' phugoid diverges")
    wn = math.sqrt(2.0) * g / U0 * math.sqrt(Rs)
    sigma_drag = g / U0 * c("CD") / c("CL")
    sigma_pitch = g / U0 * CXa * CMq / den
    sigma_phase = -g**2 * cbar / (2.0 * U0**3) * Rs * (i8 * CZa + mu4 * CMq) / den
    parts = {"drag": sigma_drag, "pitch_damping": sigma_pitch, "phase_damping": sigma_phase, "R_s": Rs}
    return SecondOrder(omega_n=wn, zeta=(sigma_drag + sigma_pitch + sigma_phase) / wn, parts=parts)


# --- lateral-directional approximations (16.8.5) ----------------------------------------


@dataclass(frozen=True)
class FirstOrder:
    """A first-order mode x-dot = lambda x: the root, its time constant tau = -1/lambda
    (16.262) and the time to half (or double) amplitude."""

    eigenvalue: float
    matrix: np.ndarray | None = None

    @property
    def tau(self) -> float:
        return -1.0 / self.eigenvalue if self.eigenvalue != 0 else math.inf

    @property
    def t_half(self) -> float | None:
        return characteristics((self.eigenvalue,))["t_half"]

    @property
    def t_double(self) -> float | None:
        return characteristics((self.eigenvalue,))["t_double"]

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.array([self.eigenvalue])


def spiral_sideslip_ratio(d, form: str = "primed") -> float:
    """beta / r in the spiral mode from p = p-dot = 0 in the rolling-moment equation:
    -L'_r / L'_beta (16.252-16.253) or, with i1 = i2 = 0, -L-hat_r / L-hat_beta (16.254)."""
    choice("form", form, ("primed", "hatted"))
    p = primed_lateral_derivatives(d)
    src = p if form == "primed" else p.hatted
    return -src.Lr / src.Lbeta


def spiral(d, form: str = "hatted") -> FirstOrder:
    """Spiral approximation.

    ``form="hatted"`` is 16.256-16.257, the source's final form with the product of inertia
    neglected: lambda = (L-hat_beta N-hat_r - L-hat_r N-hat_beta) / L-hat_beta.
    ``form="primed"`` keeps the primed derivatives of 16.253 and 16.255:
    lambda = N'_r - L'_r N'_beta / L'_beta.
    """
    choice("form", form, ("hatted", "primed"))
    p = primed_lateral_derivatives(d)
    if form == "hatted":
        h = p.hatted
        lam = (h.Lbeta * h.Nr - h.Lr * h.Nbeta) / h.Lbeta
    else:
        lam = p.Nr - p.Lr * p.Nbeta / p.Lbeta
    return FirstOrder(eigenvalue=float(lam))


def spiral_stable(d) -> bool:
    """Spiral stability criterion 16.258 for a conventional aircraft (L-hat_beta < 0):
    L-hat_beta N-hat_r > L-hat_r N-hat_beta."""
    h = primed_lateral_derivatives(d).hatted
    return h.Lbeta * h.Nr > h.Lr * h.Nbeta


def roll_spiral_matrix(d):
    """A_RS and B_RS of 16.259-16.261: state (p, phi), input delta_a."""
    p = primed_lateral_derivatives(d)
    return np.array([[p.Lp, 0.0], [1.0, 0.0]]), np.array([[p.Lda], [0.0]])


def roll(d, form: str = "primed") -> FirstOrder:
    """Roll-mode approximation: lambda_ROLL = -1/tau = L'_p = (L-hat_p + i1 N-hat_p)/(1 - i1 i2)
    (16.262-16.263, ``form="primed"``) or lambda_ROLL ~ L-hat_p (16.264, ``form="hatted"``)."""
    choice("form", form, ("primed", "hatted"))
    p = primed_lateral_derivatives(d)
    lam = p.Lp if form == "primed" else p.hatted.Lp
    return FirstOrder(eigenvalue=float(lam), matrix=roll_spiral_matrix(d)[0])


def dutch_roll_matrix(d):
    """A_DR and B_DR of 16.265-16.267: state (r, beta), input delta_r."""
    p = primed_lateral_derivatives(d)
    A = np.array([[p.Nr, p.Nbeta], [p.Yr / p.U0 - 1.0, p.Ybeta / p.U0]])
    B = np.array([[p.Ndr], [p.Ydr / p.U0]])
    return A, B


def dutch_roll(d, neglect_Yr: bool = False) -> SecondOrder:
    """Dutch-roll approximation from the (r, beta) block 16.267:
    s^2 - (N'_r + Y'_beta/U0) s + [N'_beta (1 - Y'_r/U0) + N'_r Y'_beta/U0];
    with ``neglect_Yr`` the side force due to yaw rate is dropped:
    omega_n^2 = N'_beta + N'_r Y'_beta/U0 (the variant the source quotes after 16.264)."""
    p = primed_lateral_derivatives(d)
    A2, _ = dutch_roll_matrix(d)
    Yr = 0.0 if neglect_Yr else p.Yr
    wn2 = p.Nbeta * (1.0 - Yr / p.U0) + p.Nr * p.Ybeta / p.U0
    return _from_coefficients(-(p.Nr + p.Ybeta / p.U0), wn2, matrix=A2)


def spiral_from_polynomial(A) -> FirstOrder:
    """Small-root estimate of the spiral mode (not in the source): for a root much smaller
    than the others, Delta(s) ~ a_{n-1} s + a_n near s = 0, so lambda ~ -a_n / a_{n-1}, the
    ratio of the last two coefficients of the characteristic polynomial 16.112. The constant
    term a_n of Delta_LD is proportional to L'_beta N'_r - L'_r N'_beta, which is why the
    criterion 16.258 marks the spiral stability boundary exactly."""
    c = characteristic_polynomial(A)
    return FirstOrder(eigenvalue=float(-c[-1] / c[-2]))
