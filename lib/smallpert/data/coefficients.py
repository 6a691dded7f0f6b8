"""The aerodynamic coefficients a flight condition may give, with their kind: one table
that the aircraft files' schema and the what-if variants both read (its own module, so that
neither imports the other for it)."""

from __future__ import annotations

from types import MappingProxyType

__all__ = ["COEFFICIENTS"]

# Aerodynamic coefficients and derivatives a condition may give, with their kind.
# Angular derivatives are per radian; rate derivatives are with respect to the
# non-dimensional rates (q cbar / 2U0, alphadot cbar / 2U0, p b / 2U0, r b / 2U0).
_LON = {
    "CL": "dimensionless", "CD": "dimensionless",
    "CL_alpha": "per_angle", "CD_alpha": "per_angle", "CM_alpha": "per_angle",
    "CL_alphadot": "per_angle", "CD_alphadot": "per_angle", "CM_alphadot": "per_angle",
    "CL_q": "per_angle", "CD_q": "per_angle", "CM_q": "per_angle",
    "CL_M": "dimensionless", "CD_M": "dimensionless", "CM_M": "dimensionless",
    "CL_de": "per_angle", "CD_de": "per_angle", "CM_de": "per_angle",
}
_LAT = {
    "CY_beta": "per_angle", "Cl_beta": "per_angle", "Cn_beta": "per_angle",
    "CY_p": "per_angle", "Cl_p": "per_angle", "Cn_p": "per_angle",
    "CY_r": "per_angle", "Cl_r": "per_angle", "Cn_r": "per_angle",
    "CY_da": "per_angle", "Cl_da": "per_angle", "Cn_da": "per_angle",
    "CY_dr": "per_angle", "Cl_dr": "per_angle", "Cn_dr": "per_angle",
}
COEFFICIENTS = MappingProxyType({**_LON, **_LAT})
