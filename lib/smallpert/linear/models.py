"""State-space models of the perturbed motion as python-control systems.

Longitudinal: the hybrid form 16.143 (mass matrix 16.91a times x-dot), the explicit
6-state form 16.144 obtained by multiplying by the inverse mass matrix, the 4-state
matrices 16.147b-c (range and height dropped) and their simplification 16.195.
"""

from __future__ import annotations

import math

import numpy as np

from ..validate import choice, instance
from .derivatives import (
    LateralDerivatives,
    LongitudinalDerivatives,
    PrimedLateralDerivatives,
    primed_lateral_derivatives,
)

__all__ = [
    "LON_STATES", "LON_STATES_6", "LON_INPUTS",
    "longitudinal_hybrid", "longitudinal_matrices_6", "longitudinal_matrices",
    "longitudinal_system", "scaling_matrix_lon",
    "LAT_ORDERS", "LAT_STATES", "LAT_STATES_6", "LAT_INPUTS", "lateral_matrices",
    "lateral_transform", "lateral_hybrid", "lateral_matrices_6", "lateral_system",
    "scaling_matrix_lat",
]

LON_STATES = ("u", "w", "q", "theta")  # 16.147a
LON_STATES_6 = ("u", "w", "q", "x_E", "z_E", "theta")  # 16.84 / 16.144
LON_INPUTS = ("delta_T", "delta_e")


def longitudinal_hybrid(d: LongitudinalDerivatives, m: float = 1.0, Iyy: float = 1.0,
                        Q0: float = 0.0, W0: float = 0.0):
    """Mass matrix M (16.91a), state matrix K and input matrix G of the hybrid form 16.143,
    ``M x_dot = K x + G u`` with x = (u, w, q, x_E, z_E, theta).

    The hatted derivatives are turned back into dimensional ones with ``m`` and ``Iyy``;
    with the defaults (1, 1) the equations are the hatted ones, which have the same
    solution since M scales with them row by row.
    """
    U0, g, th = d.U0, d.g, d.gamma0
    C, S = math.cos(th), math.sin(th)
    X = {k: m * getattr(d, "X" + k) for k in ("u", "w", "q", "wdot", "de", "dT")}
    Z = {k: m * getattr(d, "Z" + k) for k in ("u", "w", "q", "wdot", "de", "dT")}
    M_ = {k: Iyy * getattr(d, "M" + k) for k in ("u", "w", "q", "wdot", "de", "dT")}
    M = np.array([
        [m, -X["wdot"], 0, 0, 0, 0],
        [0, m - Z["wdot"], 0, 0, 0, 0],
        [0, -M_["wdot"], Iyy, 0, 0, 0],
        [0, 0, 0, 1, 0, 0],
        [0, 0, 0, 0, 1, 0],
        [0, 0, 0, 0, 0, 1],
    ], dtype=float)
    K = np.array([
        [X["u"], X["w"] - Q0 * m, X["q"] - W0 * m, 0, 0, -C * g * m],
        [Z["u"] + Q0 * m, Z["w"], Z["q"] + U0 * m, 0, 0, -S * g * m],
        [M_["u"], M_["w"], M_["q"], 0, 0, 0],
        [C, S, 0, 0, 0, C * W0 - S * U0],
        [-S, C, 0, 0, 0, -S * W0 - C * U0],
        [0, 0, 1, 0, 0, 0],
    ], dtype=float)
    G = np.array([
        [X["dT"], X["de"]],
        [Z["dT"], Z["de"]],
        [M_["dT"], M_["de"]],
        [0, 0], [0, 0], [0, 0],
    ], dtype=float)
    return M + 0.0, K + 0.0, G + 0.0  # + 0.0: no negative zeros (e.g. -X_wdot = -0.0) in print


def longitudinal_matrices_6(d: LongitudinalDerivatives):
    """A (6x6) and B (6x2) of 16.144: the hybrid form 16.143 solved for x-dot."""
    M, K, G = longitudinal_hybrid(d)
    return np.linalg.solve(M, K) + 0.0, np.linalg.solve(M, G) + 0.0


def longitudinal_matrices(d: LongitudinalDerivatives, form: str = "exact"):
    """A_LON (4x4) and B_LON (4x2), state (u, w, q, theta), inputs (delta_T, delta_e).

    ``form="exact"`` is 16.147b-c, ``form="simplified"`` is 16.195 (Z_q + U0 ~ U0,
    1 - Z_wdot ~ 1, 16.194).
    """
    instance("d", d, LongitudinalDerivatives, "LongitudinalDerivatives (from longitudinal_derivatives(fc))")
    choice("form", form, ("exact", "simplified"))
    C, S = math.cos(d.gamma0), math.sin(d.gamma0)
    g, U0 = d.g, d.U0
    if form == "exact":
        den = 1.0 - d.Zwdot
        kh = d.kappa_hat
        Zq_U0 = d.Zq + U0
    else:  # simplified
        den, kh, Zq_U0 = 1.0, d.Mwdot, U0
    A = np.array([
        [d.Xu, d.Xw, 0.0, -g * C],
        [d.Zu / den, d.Zw / den, Zq_U0 / den, -g * S / den],
        [d.Mu + kh * d.Zu, d.Mw + kh * d.Zw, d.Mq + kh * Zq_U0, -kh * g * S],
        [0.0, 0.0, 1.0, 0.0],
    ])
    B = np.array([
        [d.XdT, d.Xde],
        [d.ZdT / den, d.Zde / den],
        [d.MdT + kh * d.ZdT, d.Mde + kh * d.Zde],
        [0.0, 0.0],
    ])
    return A + 0.0, B + 0.0  # + 0.0 turns -0.0 (e.g. -g sin 0) into 0.0 for printing


def longitudinal_system(d: LongitudinalDerivatives, form: str = "exact", name: str = "lon"):
    """The 4-state longitudinal model as a python-control ``StateSpace`` with every state
    as an output. A ``name`` is always given: python-control's default ``sys[N]`` depends
    on how many systems were made before, which would make notebook outputs unstable.

    Parameters
    ----------
    d : LongitudinalDerivatives
        From :func:`~smallpert.linear.derivatives.longitudinal_derivatives`.
    form : {"exact", "simplified"}
        16.147b-c or 16.195.
    name : str
        The system's name.

    Returns
    -------
    control.StateSpace
        States (u, w, q, theta), inputs (delta_T, delta_e), outputs = states.

    Examples
    --------
    Its poles are the roots of the characteristic polynomial 16.198, which the source
    prints as s^4 + 1.1065 s^3 + 0.7992 s^2 + 0.0225 s + 0.0140:

    >>> import numpy as np, smallpert as sp
    >>> sys = sp.longitudinal_system(sp.longitudinal_derivatives(sp.load_aircraft("b747").condition("2")))
    >>> np.round(np.poly(sys.poles()), 4).tolist()
    [1.0, 1.1065, 0.7992, 0.0225, 0.014]
    """
    import control  # ~2 s: only the callers pay

    A, B = longitudinal_matrices(d, form)
    return control.ss(A, B, np.eye(4), np.zeros((4, 2)), name=name,
                      states=list(LON_STATES), inputs=list(LON_INPUTS), outputs=list(LON_STATES))


def scaling_matrix_lon(U0: float, cbar: float) -> np.ndarray:
    """T_LON of 16.208: x-hat = (u/U0, w/U0, q cbar/(2U0), theta) = T_LON x.

    (The printed 16.208 is a 5x4 matrix with U0 where 1/U0 belongs: see the errata.)"""
    return np.diag([1.0 / U0, 1.0 / U0, cbar / (2.0 * U0), 1.0])


# --- lateral-directional (16.235-16.244) --------------------------------------------------

LAT_ORDERS = {
    "r,beta,p,phi": ("r", "beta", "p", "phi"),  # 16.244a
    "v,p,r,phi": ("v", "p", "r", "phi"),  # 16.236a / 16.243
}
LAT_STATES = LAT_ORDERS["r,beta,p,phi"]
LAT_STATES_6 = ("v", "p", "r", "y_E", "phi", "psi")  # 16.84 / 16.242
LAT_INPUTS = ("delta_a", "delta_r")


def lateral_matrices(d, order: str = "r,beta,p,phi"):
    """A_LD (4x4) and B_LD (4x2), inputs (delta_a, delta_r), from the hatted derivatives of
    Table 16.10 (or already primed ones, 16.236h).

    ``order="v,p,r,phi"`` is 16.236b / 16.243: state (v, p, r, phi) with
    Y'_v = Y'_beta / U0, L'_v = L'_beta / U0, N'_v = N'_beta / U0.
    ``order="r,beta,p,phi"`` is 16.244b: the same system after beta = v / U0 and the
    reordering of 16.244a. For Theta0 = Gamma0 != 0 the exact change of variables keeps
    g cos(Theta0) / U0 in the beta row and tan(Theta0) in the phi row (16.243); with
    Theta0 = 0, as the source assumes from 16.244 on, they are g / U0 and 0.
    """
    choice("order", order, LAT_ORDERS)
    p = primed_lateral_derivatives(d)
    U0, g = p.U0, p.g
    C, T = math.cos(p.gamma0), math.tan(p.gamma0)
    if order == "v,p,r,phi":
        A = np.array([
            [p.Ybeta / U0, p.Yp, p.Yr - U0, g * C],
            [p.Lbeta / U0, p.Lp, p.Lr, 0.0],
            [p.Nbeta / U0, p.Np, p.Nr, 0.0],
            [0.0, 1.0, T, 0.0],
        ])
        B = np.array([
            [p.Yda, p.Ydr],
            [p.Lda, p.Ldr],
            [p.Nda, p.Ndr],
            [0.0, 0.0],
        ])
    else:  # r,beta,p,phi
        A = np.array([
            [p.Nr, p.Nbeta, p.Np, 0.0],
            [p.Yr / U0 - 1.0, p.Ybeta / U0, p.Yp / U0, g * C / U0],
            [p.Lr, p.Lbeta, p.Lp, 0.0],
            [T, 0.0, 1.0, 0.0],
        ])
        B = np.array([
            [p.Nda, p.Ndr],
            [p.Yda / U0, p.Ydr / U0],
            [p.Lda, p.Ldr],
            [0.0, 0.0],
        ])
    return A, B


def lateral_transform(U0: float, source: str = "v,p,r,phi", target: str = "r,beta,p,phi") -> np.ndarray:
    """The matrix T with x_target = T x_source between the two 4-state orders (beta = v/U0)."""
    choice("source", source, LAT_ORDERS)
    choice("target", target, LAT_ORDERS)

    # each state expressed in (v, p, r, phi) physical units: beta = v / U0
    def basis(order):
        names = LAT_ORDERS[order]
        E = np.zeros((4, 4))  # row i: state i of `order` as a combination of (v, p, r, phi)
        for i, name in enumerate(names):
            if name == "beta":
                E[i, 0] = 1.0 / U0
            else:
                E[i, ("v", "p", "r", "phi").index(name)] = 1.0
        return E

    T = basis(target) @ np.linalg.inv(basis(source))
    return T


def lateral_hybrid(d, m: float = 1.0, W0: float = 0.0):
    """Mass matrix M (16.91b), state matrix K and input matrix G of the hybrid form 16.241
    (Figure 16.28), ``M x_dot = K x + G u`` with x = (v, p, r, y_E, phi, psi), for Q0 = 0.

    The hatted derivatives are turned back into dimensional ones with ``m``, I_xx and I_zz.
    ``W0`` is the reference vertical speed (zero in stability axes). The printed 16.241 has
    S/(Q0 C) in the phi row where the linearized gimbal equation gives Q0 S/C; with Q0 = 0
    both vanish.
    """
    instance("d", d, (LateralDerivatives, PrimedLateralDerivatives), "lateral derivatives (from lateral_derivatives(fc))")
    h = d.hatted if isinstance(d, PrimedLateralDerivatives) else d
    Ixx, Izz, Ixz = h.Ixx, h.Izz, h.Ixz
    U0, g = h.U0, h.g
    C, S = math.cos(h.gamma0), math.sin(h.gamma0)
    Y = {k: m * getattr(h, "Y" + k) for k in ("beta", "p", "r", "da", "dr")}
    L = {k: Ixx * getattr(h, "L" + k) for k in ("beta", "p", "r", "da", "dr")}
    N = {k: Izz * getattr(h, "N" + k) for k in ("beta", "p", "r", "da", "dr")}
    M = np.array([
        [m, 0, 0, 0, 0, 0],
        [0, Ixx, -Ixz, 0, 0, 0],
        [0, -Ixz, Izz, 0, 0, 0],
        [0, 0, 0, 1, 0, 0],
        [0, 0, 0, 0, 1, 0],
        [0, 0, 0, 0, 0, 1],
    ], dtype=float)
    K = np.array([
        [Y["beta"] / U0, Y["p"] + W0 * m, Y["r"] - U0 * m, 0, g * C * m, 0],
        [L["beta"] / U0, L["p"], L["r"], 0, 0, 0],
        [N["beta"] / U0, N["p"], N["r"], 0, 0, 0],
        [1, 0, 0, 0, -W0, S * W0 + C * U0],
        [0, 1, S / C, 0, 0, 0],
        [0, 0, 1 / C, 0, 0, 0],
    ], dtype=float)
    G = np.array([
        [Y["da"], Y["dr"]],
        [L["da"], L["dr"]],
        [N["da"], N["dr"]],
        [0, 0], [0, 0], [0, 0],
    ], dtype=float)
    return M + 0.0, K + 0.0, G + 0.0  # + 0.0: no negative zeros in print


def lateral_matrices_6(d):
    """A (6x6) and B (6x2) of 16.242, state (v, p, r, y_E, phi, psi): the hybrid form
    16.241 solved for x-dot (Figure 16.29).

    The printed 16.242 drops the gravity term g cos(Theta0) of the v row (present in
    16.241 and 16.243) and writes (Y_p + W0)/m for Y_p/m + W0: see the errata."""
    M, K, G = lateral_hybrid(d)
    return np.linalg.solve(M, K) + 0.0, np.linalg.solve(M, G) + 0.0


def lateral_system(d, order: str = "r,beta,p,phi", name: str = "lat"):
    """The lateral-directional model as a python-control ``StateSpace`` with every state as
    an output. ``order`` is one of the 4-state orders of :func:`lateral_matrices` or
    ``"6"`` for 16.242. An explicit ``name`` keeps notebook outputs reproducible.

    Parameters
    ----------
    d : LateralDerivatives or PrimedLateralDerivatives
        From :func:`~smallpert.linear.derivatives.lateral_derivatives`.
    order : {"r,beta,p,phi", "v,p,r,phi", "6"}
        16.244b, 16.243 or 16.242.
    name : str
        The system's name.

    Returns
    -------
    control.StateSpace
        Inputs (delta_a, delta_r), outputs = states.

    Examples
    --------
    Its poles are the roots of 16.249 (roll -1.2306, spiral -0.0464, Dutch roll
    -0.0806 +- 0.7433j, as printed):

    >>> import numpy as np, smallpert as sp
    >>> sys = sp.lateral_system(sp.lateral_derivatives(sp.load_aircraft("b747").condition("2")))
    >>> np.round(np.sort_complex(sys.poles()), 3).tolist()
    [(-1.231+0j), (-0.081-0.743j), (-0.081+0.743j), (-0.046+0j)]
    """
    import control  # ~2 s: only the callers pay

    if order == "6":
        A, B = lateral_matrices_6(d)
        states = list(LAT_STATES_6)
    else:
        A, B = lateral_matrices(d, order)
        states = list(LAT_ORDERS[order])
    n = len(states)
    return control.ss(A, B, np.eye(n), np.zeros((n, 2)), name=name,
                      states=states, inputs=list(LAT_INPUTS), outputs=states)


def scaling_matrix_lat(U0: float, b: float, order: str = "r,beta,p,phi") -> np.ndarray:
    """Non-dimensional lateral state: rates times b/(2U0), v divided by U0 (so v becomes
    beta), angles unchanged; the lateral counterpart of 16.208."""
    names = LAT_STATES_6 if order == "6" else LAT_ORDERS[choice("order", order, (*LAT_ORDERS, "6"))]
    f = {"r": b / (2.0 * U0), "p": b / (2.0 * U0), "v": 1.0 / U0, "beta": 1.0, "phi": 1.0,
         "psi": 1.0, "y_E": 1.0 / b}
    return np.diag([f[k] for k in names])

