"""The Boeing 747 of NASA CR-2144 (Heffley and Jewell 1972), Section IX, beside the source's.

Reads ``data/printed/cr2144_b747.toml`` (the report's body-axis derivatives, Tables IX-3,
IX-4 and IX-8, and its published mode characteristics, Tables IX-5 and IX-9) and builds the
report's own state matrices, so that a chapter can show (1) that the report's derivatives
reproduce its modes and (2) how the source's data (``data/aircraft/b747.toml``) compare.
"""

from __future__ import annotations

import numpy as np

from ..data import load_printed, printed_tolerance, printed_value
from ..errors import DataError
from ..linear import axes
from ..linear.derivatives import primed_pair, unprimed_pair
from ..linear.modes import characteristics

__all__ = ["CONDITIONS", "G_FT", "condition", "published", "report_longitudinal", "report_lateral",
           "report_inputs", "modes_from_inputs", "report_modes", "rounding_bound", "BEYOND_ROUNDING",
           "lateral_in_stability_axes"]

CONDITIONS = ("2", "5", "7", "9", "10")
# The published mode quantities (condition, quantity) that the report's own printed numbers
# do not reproduce within their rounding (:func:`rounding_bound`), found by chapter 16.8A:
# the report computed its modes from its simulator model, not from its three-figure tables.
BEYOND_ROUNDING = frozenset({("2", "phugoid_zeta"), ("5", "phugoid_zeta"), ("9", "phugoid_zeta"),
                             ("7", "short_period_zeta")})
G_FT = 32.174  # ft/s^2
FILE = "cr2144_b747"


def _block(table: str, cid: str) -> dict[str, float]:
    data = load_printed(FILE)
    try:
        return {k: printed_value(v) for k, v in data[table][cid].items()}
    except KeyError:
        raise DataError(f"no condition {cid!r} in table [{table}]", file=f"data/printed/{FILE}.toml") from None


def condition(cid: str) -> dict[str, float]:
    """Table IX-3: h, mach, V (ft/s), alpha (deg, body axes), W, Ix, Iy, Iz, Ixz (body axes)."""
    return _block("conditions", cid)


def published(cid: str) -> dict[str, float]:
    """Tables IX-5 and IX-9: phugoid, short period, Dutch roll (zeta, omega), spiral and roll 1/T."""
    return _block("modes", cid)


def report_inputs(cid: str) -> dict[str, dict[str, float]]:
    """The printed numbers the report's matrices are built from, for condition ``cid``: the
    speed and angle of attack of Table IX-3 and the derivatives of Tables IX-4 and IX-8."""
    c = _block("conditions", cid)
    return {"conditions": {"V": c["V"], "alpha": c["alpha"]}, "longitudinal": _block("longitudinal", cid),
            "lateral": _block("lateral", cid)}


def _longitudinal(c: dict, d: dict) -> np.ndarray:
    a = np.radians(c["alpha"])
    U0, W0, g = c["V"] * np.cos(a), c["V"] * np.sin(a), G_FT
    den = 1.0 - d["Zwd"]
    z = np.array([d["Zu"], d["Zw"], U0 + d["Zq"], -g * np.sin(a)]) / den
    return np.array([[d["Xu"], d["Xw"], -W0, -g * np.cos(a)], z,
                     np.array([d["Mu"], d["Mw"], d["Mq"], 0.0]) + d["Mwd"] * z, [0.0, 0.0, 1.0, 0.0]])


def _lateral(c: dict, d: dict) -> np.ndarray:
    a, V = np.radians(c["alpha"]), c["V"]
    return np.array([[d["Yv"], np.sin(a), -np.cos(a), G_FT * np.cos(a) / V],
                     [d["Lb"], d["Lp"], d["Lr"], 0.0], [d["Nb"], d["Np"], d["Nr"], 0.0],
                     [0.0, 1.0, np.tan(a), 0.0]])


def report_longitudinal(cid: str) -> np.ndarray:
    """The report's body-axis A matrix (u, w, q, theta) from Table IX-4, its own Z_wdot sign."""
    return _longitudinal(condition(cid), _block("longitudinal", cid))


def report_lateral(cid: str) -> np.ndarray:
    """The report's body-axis A matrix (beta, p, r, phi) from Table IX-8 (primed L, N)."""
    return _lateral(condition(cid), _block("lateral", cid))


def _pairs_and_reals(A):
    """(zeta, omega_n) of each oscillatory pair, by frequency, and 1/T of each real root, by size."""
    ev = np.linalg.eigvals(A)
    pairs = sorted((e for e in ev if e.imag > 1e-9), key=abs)
    reals = sorted((e.real for e in ev if abs(e.imag) <= 1e-9), key=abs)
    modes = [characteristics([e, e.conjugate()]) for e in pairs]
    return [(m["zeta"], m["omega_n"]) for m in modes], [-r for r in reals]


def modes_from_inputs(inputs: dict) -> dict[str, float]:
    """The modes of the report's matrices built from ``inputs`` (as :func:`report_inputs`
    gives them, or with some values moved), keyed like :func:`published`."""
    (ph, sp), _ = _pairs_and_reals(_longitudinal(inputs["conditions"], inputs["longitudinal"]))
    (dr,), (spiral, roll) = _pairs_and_reals(_lateral(inputs["conditions"], inputs["lateral"]))
    return {"phugoid_zeta": ph[0], "phugoid_omega": ph[1], "short_period_zeta": sp[0],
            "short_period_omega": sp[1], "spiral_inv_T": spiral, "roll_inv_T": roll,
            "dutch_roll_zeta": dr[0], "dutch_roll_omega": dr[1]}


def report_modes(cid: str) -> dict[str, float]:
    """The modes of the report's matrices, keyed like :func:`published`."""
    return modes_from_inputs(report_inputs(cid))


def rounding_bound(cid: str) -> dict[str, float]:
    """How far rounding can separate :func:`report_modes` from :func:`published`, to first
    order: the rounding of the published value (half a unit of its last digit) plus the sum,
    over every input of :func:`report_inputs` (speed, angle of attack, derivatives), of the
    change of the computed value when that input moves by half a unit of its last digit."""
    raw, inputs = load_printed(FILE), report_inputs(cid)
    nominal = modes_from_inputs(inputs)
    bound = {q: printed_tolerance(raw["modes"][cid][q]) for q in nominal}
    for table, values in inputs.items():
        for key, value in values.items():
            moved = modes_from_inputs({**inputs, table: {**values, key: value + printed_tolerance(raw[table][cid][key])}})
            for q in bound:
                bound[q] += abs(moved[q] - nominal[q])
    return bound


def lateral_in_stability_axes(cid: str) -> dict[str, float]:
    """Table IX-8's primed moment derivatives moved to stability axes (SI = per rad, 1/s).

    Unprime with the body inertias, rotate the moments (16.239-16.240) and, for the rate
    derivatives, the rates too (``axes.rate_derivatives_to_stability``), prime again with the
    stability-axis inertias (16.237).
    """
    c, d = condition(cid), _block("lateral", cid)
    a, Ix, Iz, Ixz = np.radians(c["alpha"]), c["Ix"], c["Iz"], c["Ixz"]
    un = {k: unprimed_pair(d["L" + k], d["N" + k], Ix, Iz, Ixz) for k in ("b", "p", "r")}
    Ixs, Izs, Ixzs = axes.inertia_to_stability(Ix, Iz, Ixz, a)
    Lb, Nb = axes.moment_derivatives_to_stability(un["b"][0] * Ix, un["b"][1] * Iz, a)
    R = axes.rate_derivatives_to_stability([[un["p"][0] * Ix, un["r"][0] * Ix],
                                            [un["p"][1] * Iz, un["r"][1] * Iz]], a)
    out = {}
    for name, (L, N) in (("beta", (Lb, Nb)), ("p", (R[0, 0], R[1, 0])), ("r", (R[0, 1], R[1, 1]))):
        out["L" + name], out["N" + name] = primed_pair(L / Ixs, N / Izs, Ixs, Izs, Ixzs)
    out["Ixz_stability"] = Ixzs
    return out
