"""Dimensional stability derivatives.

Longitudinal: Table 16.2 (16.150-16.193). Lateral-directional: Table 16.10.

The derivatives returned are the *hatted* ones of 16.147d: forces divided by the mass,
moments divided by the moment of inertia (``Xu`` is X-hat_u, in 1/s).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from ..data.aircraft import THRUST_LAWS, FlightCondition, condition_argument
from ..errors import ModelError
from ..validate import instance

__all__ = [
    "LongitudinalDerivatives",
    "longitudinal_derivatives",
    "LateralDerivatives",
    "lateral_derivatives",
    "LONGITUDINAL_UNITS",
    "LONGITUDINAL_FORMULAS",
    "LATERAL_UNITS",
    "inertia_ratios",
    "primed_inertias",
    "PrimedLateralDerivatives",
    "primed_lateral_derivatives",
    "primed_pair",
    "unprimed_pair",
    "LATERAL_FORMULAS",
]

# SI unit of each hatted derivative (the "Unita" column of Table 16.2).
LONGITUDINAL_UNITS = {
    "Xu": "1/s", "Xw": "1/s", "Xwdot": "-", "Xq": "m/s", "Xde": "m/s^2", "XdT": "m/s^2",
    "Zu": "1/s", "Zw": "1/s", "Zwdot": "-", "Zq": "m/s", "Zde": "m/s^2", "ZdT": "m/s^2",
    "Mu": "1/(m s)", "Mw": "1/(m s)", "Mwdot": "1/m", "Mq": "1/s", "Mde": "1/s^2", "MdT": "1/s^2",
}


# The "formula" column of Table 16.2 (constant-thrust law for X_u and X_dT), as LaTeX.
LONGITUDINAL_FORMULAS = {
    "Xu": r"-\frac{\bar q_0 S}{m U_0}\left(2C_D + M_0 C_{D_M}\right)",
    "Xw": r"\frac{\bar q_0 S}{m U_0}\left(C_L - C_{D_\alpha}\right)",
    "Xwdot": r"\approx 0",
    "Xq": r"\approx 0",
    "Xde": r"\approx 0",
    "XdT": r"\frac{\bar q_0 S}{m}\left(C_{T_\mathrm{Fix}} + k_V/U_0^2\right)",
    "Zu": r"-\frac{\bar q_0 S}{m U_0}\left(2C_L + M_0 C_{L_M}\right)",
    "Zw": r"-\frac{\bar q_0 S}{m U_0}\left(C_D + C_{L_\alpha}\right)",
    "Zwdot": r"-\frac{1}{2\mu_0} C_{L_{\dot\alpha}}",
    "Zq": r"-\frac{U_0}{2\mu_0} C_{L_q}",
    "Zde": r"-\frac{\bar q_0 S}{m} C_{L_{\delta_e}}",
    "ZdT": r"0",
    "Mu": r"\frac{\bar q_0 S \bar c}{I_{yy} U_0} M_0 C_{\mathcal{M}_M}",
    "Mw": r"\frac{\bar q_0 S \bar c}{I_{yy} U_0} C_{\mathcal{M}_\alpha}",
    "Mwdot": r"\frac{\rho_0 S \bar c^2}{4 I_{yy}} C_{\mathcal{M}_{\dot\alpha}}",
    "Mq": r"\frac{\rho_0 U_0 S \bar c^2}{4 I_{yy}} C_{\mathcal{M}_q}",
    "Mde": r"\frac{\bar q_0 S \bar c}{I_{yy}} C_{\mathcal{M}_{\delta_e}}",
    "MdT": r"0",
}


@dataclass(frozen=True)
class LongitudinalDerivatives:
    """Hatted longitudinal derivatives (16.147d) of one condition, SI units."""

    Xu: float
    Xw: float
    Xwdot: float
    Xq: float
    Xde: float
    XdT: float
    Zu: float
    Zw: float
    Zwdot: float
    Zq: float
    Zde: float
    ZdT: float
    Mu: float
    Mw: float
    Mwdot: float
    Mq: float
    Mde: float
    MdT: float
    U0: float
    g: float
    gamma0: float
    throttle_modelled: bool

    @property
    def kappa_hat(self) -> float:
        """kappa-hat = M-hat_wdot / (1 - Z-hat_wdot), 16.147e."""
        return self.Mwdot / (1.0 - self.Zwdot)

    def as_dict(self) -> dict[str, float]:
        """The eighteen derivatives, in the order of Table 16.2."""
        return {k: v for k, v in asdict(self).items() if k in LONGITUDINAL_UNITS}


def _subsonic(mach: float, where: str) -> None:
    if mach >= 1.0:
        raise ModelError(f"{where}: the Prandtl-Glauert correction (16.173-16.175) holds only for "
                         f"subsonic flight; Mach = {mach} >= 1")


def longitudinal_derivatives(fc: FlightCondition, *, thrust_law: str | None = None,
                             compressibility: str = "data") -> LongitudinalDerivatives:
    """Table 16.2 for condition ``fc``.

    ``thrust_law`` overrides the aircraft's (``constant_thrust``, ``constant_power``,
    ``constant_mass_flow``, ``constant_coefficient``: eta = -2, -3, -1, 0 of 16.79).
    ``compressibility`` chooses M0 * dC_L/dM in Z-hat_u: ``"data"`` takes the condition's
    ``CL_M`` (16.172), ``"prandtl_glauert"`` the estimate M0^2/(1-M0^2) C_L of 16.174-16.175
    (subsonic only).

    Parameters
    ----------
    fc : FlightCondition
        The reference condition.
    thrust_law : str, optional
        One of the laws of 16.79 (default: the aircraft's).
    compressibility : {"data", "prandtl_glauert"}
        Where M0 dC_L/dM comes from (16.172 or 16.174-16.175).

    Returns
    -------
    LongitudinalDerivatives
        The dimensional derivatives of Table 16.2 (hatted: per unit mass or inertia).

    Examples
    --------
    The B747 in condition 2; Section 16.7.4 prints Z-hat_w = -0.6040, Z-hat_wdot = -0.0341
    and M-hat_q = -0.4378:

    >>> import smallpert as sp
    >>> d = sp.longitudinal_derivatives(sp.load_aircraft("b747").condition("2"))
    >>> round(d.Zw, 4), round(d.Zwdot, 4), round(d.Mq, 4)
    (-0.604, -0.0341, -0.4378)
    """
    fc = condition_argument(fc)
    law = thrust_law or fc.thrust_law
    if law not in THRUST_LAWS:
        raise ModelError(f"unknown thrust law {law!r}; known: {sorted(THRUST_LAWS)}")
    eta = THRUST_LAWS[law]
    c = fc.coefficient
    U0, m, S, cbar, rho, M0 = fc.U0, fc.m, fc.S, fc.cbar, fc.rho, fc.mach
    qS = fc.qbar * S
    k = qS / (m * U0)  # qbar_0 S / (m U0), the common factor of 16.150
    tg = math.tan(fc.gamma0)
    CL, CD = c("CL"), c("CD")

    # 16.159 with C_T|0 = C_D|0 + C_L|0 tan(Gamma0) (16.164) and C_Tu = eta C_T|0 (16.79):
    # X_u = k [(2 + eta)(C_D + C_L tan G0) - 2 C_D - M0 C_DM]; eta = -2 and -3 give 16.166.
    Xu = k * ((2 + eta) * (CD + CL * tg) - 2.0 * CD - M0 * c("CD_M"))
    Xw = k * (CL - c("CD_alpha"))  # 16.178
    if compressibility == "data":
        M0CLM = M0 * c("CL_M")  # 16.172
    elif compressibility == "prandtl_glauert":
        _subsonic(M0, f"file {fc.file}, condition {fc.id!r}, field 'mach'")
        M0CLM = M0**2 / (1.0 - M0**2) * CL  # 16.174
    else:
        raise ModelError(f"compressibility must be 'data' or 'prandtl_glauert', not {compressibility!r}")
    Zu = -k * (2.0 * CL + M0CLM)  # 16.172 / 16.175
    Zw = -k * (CD + c("CL_alpha"))  # 16.179
    Zwdot = -c("CL_alphadot") / (2.0 * fc.mu0)  # 16.181
    Zq = -U0 / (2.0 * fc.mu0) * c("CL_q")  # 16.185
    kM = qS * cbar / (fc.Iyy * U0)
    Mu = kM * M0 * c("CM_M")  # 16.176
    Mw = kM * c("CM_alpha")  # 16.180
    Mwdot = rho * S * cbar**2 / (4.0 * fc.Iyy) * c("CM_alphadot")  # 16.183
    Mq = rho * U0 * S * cbar**2 / (4.0 * fc.Iyy) * c("CM_q")  # 16.186
    CD_de = fc.coefficients.get("CD_de", 0.0)  # X_de ~ 0 (Table 16.2) unless the data give C_D,de
    Xde = -qS / m * CD_de + 0.0  # + 0.0: no negative zero in printed tables
    Zde = -qS / m * c("CL_de")  # 16.190
    Mde = qS * cbar / fc.Iyy * c("CM_de")  # 16.190
    throttle = "CT_fix" in fc.thrust and "kV" in fc.thrust
    # 16.193 (16.78): X_dT = qbar S / m (C_T,Fix + k_V U0^eta); Z_dT = M_dT = 0 (thrust
    # through the CG, along the velocity). Without thrust data the throttle column is zero.
    XdT = qS / m * (fc.thrust["CT_fix"] + fc.thrust["kV"] * U0**eta) if throttle else 0.0
    return LongitudinalDerivatives(
        Xu=Xu, Xw=Xw, Xwdot=0.0, Xq=0.0, Xde=Xde, XdT=XdT,
        Zu=Zu, Zw=Zw, Zwdot=Zwdot, Zq=Zq, Zde=Zde, ZdT=0.0,
        Mu=Mu, Mw=Mw, Mwdot=Mwdot, Mq=Mq, Mde=Mde, MdT=0.0,
        U0=U0, g=fc.g, gamma0=fc.gamma0, throttle_modelled=throttle,
    )


LATERAL_UNITS = {
    "Ybeta": "m/s^2", "Yp": "m/s", "Yr": "m/s", "Yda": "m/s^2", "Ydr": "m/s^2",
    "Lbeta": "1/s^2", "Lp": "1/s", "Lr": "1/s", "Lda": "1/s^2", "Ldr": "1/s^2",
    "Nbeta": "1/s^2", "Np": "1/s", "Nr": "1/s", "Nda": "1/s^2", "Ndr": "1/s^2",
}


@dataclass(frozen=True)
class _LateralSet:
    """The fifteen lateral-directional derivatives (Y, L, N by beta, p, r, da, dr), SI per rad."""

    Ybeta: float
    Yp: float
    Yr: float
    Yda: float
    Ydr: float
    Lbeta: float
    Lp: float
    Lr: float
    Lda: float
    Ldr: float
    Nbeta: float
    Np: float
    Nr: float
    Nda: float
    Ndr: float

    def as_dict(self) -> dict[str, float]:
        """The fifteen derivatives, in the order of Table 16.10."""
        return {k: getattr(self, k) for k in LATERAL_UNITS}


@dataclass(frozen=True)
class LateralDerivatives(_LateralSet):
    """Hatted lateral-directional derivatives of Table 16.10, SI units (per rad)."""

    U0: float
    g: float
    gamma0: float
    Ixx: float
    Izz: float
    Ixz: float


def lateral_derivatives(fc: FlightCondition) -> LateralDerivatives:
    """Table 16.10 for condition ``fc``. Coefficients the file omits among the side-force
    rate and aileron terms (``CY_p``, ``CY_r``, ``CY_da``) are taken as zero, as the source
    does; every other one must be given.

    Parameters
    ----------
    fc : FlightCondition
        The reference condition (with ``b``, ``Ixx``, ``Izz``, ``Ixz``).

    Returns
    -------
    LateralDerivatives
        The hatted derivatives of Table 16.10 (:func:`primed_lateral_derivatives` gives 16.236h).

    Examples
    --------
    The B747 in condition 2; Section 16.8.4 prints L-hat_p = -1.099 1/s and
    N-hat_beta = 0.3299 1/s^2:

    >>> import smallpert as sp
    >>> d = sp.lateral_derivatives(sp.load_aircraft("b747").condition("2"))
    >>> round(d.Lp, 3), round(d.Nbeta, 4)
    (-1.099, 0.3299)
    """
    fc = condition_argument(fc)
    b = fc.require("b")
    Ixx, Izz, Ixz = fc.require("Ixx"), fc.require("Izz"), fc.require("Ixz")
    c = fc.coefficient
    opt = fc.coefficients.get
    qS = fc.qbar * fc.S
    rate = b / (2.0 * fc.U0)
    kY, kL, kN = qS / fc.m, qS * b / Ixx, qS * b / Izz
    return LateralDerivatives(
        Ybeta=kY * c("CY_beta"), Yp=kY * rate * opt("CY_p", 0.0), Yr=kY * rate * opt("CY_r", 0.0),
        Yda=kY * opt("CY_da", 0.0), Ydr=kY * c("CY_dr"),
        Lbeta=kL * c("Cl_beta"), Lp=kL * rate * c("Cl_p"), Lr=kL * rate * c("Cl_r"),
        Lda=kL * c("Cl_da"), Ldr=kL * c("Cl_dr"),
        Nbeta=kN * c("Cn_beta"), Np=kN * rate * c("Cn_p"), Nr=kN * rate * c("Cn_r"),
        Nda=kN * c("Cn_da"), Ndr=kN * c("Cn_dr"),
        U0=fc.U0, g=fc.g, gamma0=fc.gamma0, Ixx=Ixx, Izz=Izz, Ixz=Ixz,
    )


# --- lateral-directional: inertia ratios and primed derivatives (16.236c-h) -------------

def inertia_ratios(Ixx: float, Izz: float, Ixz: float) -> tuple[float, float]:
    """i1 = I_xz / I_xx and i2 = I_xz / I_zz (16.236d)."""
    return Ixz / Ixx, Ixz / Izz


def primed_inertias(Ixx: float, Izz: float, Ixz: float) -> tuple[float, float, float]:
    """I'_xx, I'_zz and I'_xz of 16.236c. I'_xz is infinite when I_xz = 0 (then
    1/I'_xz = 0, 16.236f)."""
    det = Ixx * Izz - Ixz**2
    return det / Izz, det / Ixx, (det / Ixz if Ixz != 0 else math.inf)


@dataclass(frozen=True)
class PrimedLateralDerivatives(_LateralSet):
    """Primed lateral-directional derivatives of 16.236g-h, SI units (per rad):
    Y' = Y-hat, L' = (L-hat + i1 N-hat)/(1 - i1 i2), N' = (i2 L-hat + N-hat)/(1 - i1 i2),
    for the subscripts beta, p, r, da, dr. ``hatted`` keeps the Table 16.10 values."""

    U0: float
    g: float
    gamma0: float
    i1: float
    i2: float
    hatted: LateralDerivatives


def primed_lateral_derivatives(d: LateralDerivatives) -> PrimedLateralDerivatives:
    """The primed derivatives 16.236h from the hatted ones of Table 16.10.

    With I_xz = 0 the primed derivatives equal the hatted ones (i1 = i2 = 0)."""
    if isinstance(d, PrimedLateralDerivatives):
        return d
    instance("d", d, LateralDerivatives, "LateralDerivatives (from lateral_derivatives(fc))")
    i1, i2 = inertia_ratios(d.Ixx, d.Izz, d.Ixz)
    out = {}
    for s in ("beta", "p", "r", "da", "dr"):
        out["Y" + s] = getattr(d, "Y" + s)
        out["L" + s], out["N" + s] = primed_pair(getattr(d, "L" + s), getattr(d, "N" + s), d.Ixx, d.Izz, d.Ixz)
    return PrimedLateralDerivatives(**out, U0=d.U0, g=d.g, gamma0=d.gamma0, i1=i1, i2=i2, hatted=d)


def primed_pair(L: float, N: float, Ixx: float, Izz: float, Ixz: float) -> tuple[float, float]:
    """One pair of moment derivatives primed, 16.236h: L' = (L + i1 N) / (1 - i1 i2),
    N' = (i2 L + N) / (1 - i1 i2), with i1, i2 of 16.236d."""
    i1, i2 = inertia_ratios(Ixx, Izz, Ixz)
    den = 1.0 - i1 * i2
    if den <= 0:
        raise ModelError(f"1 - i1 i2 = {den:.4g} <= 0: non-physical inertias (16.236e)")
    return (L + i1 * N) / den, (i2 * L + N) / den


def unprimed_pair(Lp: float, Np: float, Ixx: float, Izz: float, Ixz: float) -> tuple[float, float]:
    """The inverse of :func:`primed_pair`: L = L' - i1 N', N = N' - i2 L' (16.236h solved
    for L and N; substitute to check: L' - i1 N' = L (1 - i1 i2) / (1 - i1 i2))."""
    i1, i2 = inertia_ratios(Ixx, Izz, Ixz)
    return Lp - i1 * Np, Np - i2 * Lp


# The "formula" column of Table 16.10, as LaTeX (coefficients per radian, rates made
# non-dimensional with b / 2U0, 16.246).
LATERAL_FORMULAS = {
    "Ybeta": r"\frac{\bar q_0 S}{m} C_{Y_\beta}",
    "Yp": r"\frac{\bar q_0 S}{m}\frac{b}{2U_0} C_{Y_p}",
    "Yr": r"\frac{\bar q_0 S}{m}\frac{b}{2U_0} C_{Y_r}",
    "Yda": r"\frac{\bar q_0 S}{m} C_{Y_{\delta_a}}",
    "Ydr": r"\frac{\bar q_0 S}{m} C_{Y_{\delta_r}}",
    "Lbeta": r"\frac{\bar q_0 S b}{I_{xx}} C_{\mathcal L_\beta}",
    "Lp": r"\frac{\bar q_0 S b}{I_{xx}}\frac{b}{2U_0} C_{\mathcal L_p}",
    "Lr": r"\frac{\bar q_0 S b}{I_{xx}}\frac{b}{2U_0} C_{\mathcal L_r}",
    "Lda": r"\frac{\bar q_0 S b}{I_{xx}} C_{\mathcal L_{\delta_a}}",
    "Ldr": r"\frac{\bar q_0 S b}{I_{xx}} C_{\mathcal L_{\delta_r}}",
    "Nbeta": r"\frac{\bar q_0 S b}{I_{zz}} C_{\mathcal N_\beta}",
    "Np": r"\frac{\bar q_0 S b}{I_{zz}}\frac{b}{2U_0} C_{\mathcal N_p}",
    "Nr": r"\frac{\bar q_0 S b}{I_{zz}}\frac{b}{2U_0} C_{\mathcal N_r}",
    "Nda": r"\frac{\bar q_0 S b}{I_{zz}} C_{\mathcal N_{\delta_a}}",
    "Ndr": r"\frac{\bar q_0 S b}{I_{zz}} C_{\mathcal N_{\delta_r}}",
}