"""Body and stability axes (16.237-16.240, Figure 16.31).

The stability axes (x_S, z_S) of a reference condition are the body axes (x_B, z_B)
rotated about y by the reference angle of attack alpha_B0. Vector components transform
with T_SB (16.238); the inertias with 16.237; derivatives of a moment with respect to the
side velocity v or to a control transform like the moment (16.240).

Derivatives with respect to the rates p and r need one rotation more than the source's
16.240 shows: p and r are themselves the components of a vector that rotates, so the 2x2
block D = [[L_p, L_r], [N_p, N_r]] transforms as D_S = T D_B T^T (and (Y_p, Y_r) as a row
vector times T^T). :func:`rate_derivatives_to_stability` does that;
:func:`rate_derivatives_printed` applies 16.240 as printed, for comparison.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ModelError

__all__ = [
    "T_SB", "inertia_matrix_237", "inertia_to_stability", "inertia_to_body", "inertia_tensor",
    "moment_derivatives_to_stability", "rate_derivatives_to_stability", "rate_derivatives_printed",
    "side_force_rate_to_stability", "InertiaFit", "fit_body_inertia",
]


def T_SB(alpha_B0: float) -> np.ndarray:
    """T_SB of 16.238: components in stability axes = T_SB @ components in body axes."""
    c, s = math.cos(alpha_B0), math.sin(alpha_B0)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def inertia_matrix_237(alpha_B0: float) -> np.ndarray:
    """The 3x3 matrix of 16.237 acting on (I_xx, I_zz, I_xz)."""
    c2, s2 = math.cos(alpha_B0) ** 2, math.sin(alpha_B0) ** 2
    S2, C2 = math.sin(2 * alpha_B0), math.cos(2 * alpha_B0)
    return np.array([[c2, s2, -S2], [s2, c2, S2], [0.5 * S2, -0.5 * S2, C2]])


def inertia_to_stability(Ixx_B: float, Izz_B: float, Ixz_B: float, alpha_B0: float):
    """(I_xx, I_zz, I_xz) in stability axes from body axes, 16.237. I_xz is the product of
    inertia int(x z dm), which enters the tensor with a minus sign."""
    return tuple(float(x) for x in inertia_matrix_237(alpha_B0) @ np.array([Ixx_B, Izz_B, Ixz_B]))


def inertia_to_body(Ixx_S: float, Izz_S: float, Ixz_S: float, alpha_B0: float):
    """The inverse of 16.237: a rotation by -alpha_B0."""
    return inertia_to_stability(Ixx_S, Izz_S, Ixz_S, -alpha_B0)


def inertia_tensor(Ixx: float, Iyy: float, Izz: float, Ixz: float) -> np.ndarray:
    """The inertia tensor of a body symmetric about its x-z plane."""
    return np.array([[Ixx, 0.0, -Ixz], [0.0, Iyy, 0.0], [-Ixz, 0.0, Izz]])


def moment_derivatives_to_stability(L_B: float, N_B: float, alpha_B0: float):
    """(L, N) derivatives with respect to v or a control deflection, 16.240:
    (L, 0, N)_S = T_SB (L, 0, N)_B."""
    v = T_SB(alpha_B0) @ np.array([L_B, 0.0, N_B])
    return float(v[0]), float(v[2])


def _T2(alpha_B0: float) -> np.ndarray:
    c, s = math.cos(alpha_B0), math.sin(alpha_B0)
    return np.array([[c, s], [-s, c]])  # the (x, z) block of T_SB


def rate_derivatives_to_stability(D_B, alpha_B0: float) -> np.ndarray:
    """D = [[L_p, L_r], [N_p, N_r]] in stability axes: D_S = T D_B T^T, with T the (x, z)
    block of T_SB. The moment rotates (16.239) and so do the rates it responds to."""
    T = _T2(alpha_B0)
    return T @ np.asarray(D_B, dtype=float) @ T.T


def rate_derivatives_printed(D_B, alpha_B0: float) -> np.ndarray:
    """16.240 as printed: only the moment vector rotated, (L_p, 0, N_p)_S = T_SB (L_p, 0, N_p)_B
    and likewise for r. Incomplete: kept to show the difference."""
    return _T2(alpha_B0) @ np.asarray(D_B, dtype=float)


def side_force_rate_to_stability(Yp_B: float, Yr_B: float, alpha_B0: float):
    """(Y_p, Y_r)_S = (Y_p, Y_r)_B T^T: Y itself is unchanged (y is common to both frames)
    but p and r rotate. Only Y_v is truly invariant (the source says Y_v, Y_p, Y_r)."""
    y = np.array([Yp_B, Yr_B]) @ _T2(alpha_B0).T
    return float(y[0]), float(y[1])


@dataclass(frozen=True)
class InertiaFit:
    """One body-axis inertia set fitted to several conditions' stability-axis inertias."""

    body: tuple  # (Ixx_B, Izz_B, Ixz_B)
    conditions: tuple  # condition ids
    alphas: tuple  # alpha_B0 of each condition (rad)
    given: np.ndarray  # (n, 3) stability-axis inertias from the data
    predicted: np.ndarray  # (n, 3) the fitted body set rotated by each alpha (16.237)

    @property
    def residuals(self) -> np.ndarray:
        return self.given - self.predicted


def fit_body_inertia(conditions) -> InertiaFit:
    """Least-squares body-axis (I_xx, I_zz, I_xz) whose rotations by each condition's alpha_B
    (16.237) best match the conditions' stability-axis inertias. The conditions should share
    one mass distribution (same weight)."""
    conditions = list(conditions)
    if not conditions:
        raise ModelError("no conditions")
    rows, rhs, alphas = [], [], []
    for fc in conditions:
        a = fc.require("alpha_B")
        alphas.append(a)
        rows.append(inertia_matrix_237(a))
        rhs.append([fc.require("Ixx"), fc.require("Izz"), fc.require("Ixz")])
    M = np.vstack(rows)
    y = np.asarray(rhs, dtype=float)
    body, *_ = np.linalg.lstsq(M, y.ravel(), rcond=None)
    pred = (M @ body).reshape(-1, 3)
    return InertiaFit(body=tuple(float(b) for b in body), conditions=tuple(fc.id for fc in conditions),
                      alphas=tuple(alphas), given=y, predicted=pred)
