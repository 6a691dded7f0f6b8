"""Homework 16.4 (the thrust's speed and throttle derivatives) and 16.5 (the mass matrix and a
steady roll rate's coupling): the references against independent facts (the nonlinear
longitudinal model's own trim and Jacobian, the library's Table 16.2 with thrust data, the
library's symbolic 16.26 and 16.91a, the chapter's printed turbofan exponent, the trace of
A), the classic mistakes named, the multiple choices fair. The parametrized checks of
tests/test_homework.py (full marks, zero for the release, variants spread, every answer
varies, no reference value in the checker) cover these two exercises as well.
"""

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sym
from smallpert.course import homework
from smallpert.course.homework import MC, N_VARIANTS

ROOT = Path(__file__).resolve().parents[2]
from tests.homework.helpers import failing, ids_for, score, solve
from tools import homework_reference as ref

pytestmark = pytest.mark.grading
ALL = range(0, N_VARIANTS + 1)


def refs(ex, k):
    return ref.reference(ex, index=k)


def sid_for(ex, k):
    return ids_for(ex, (k,))[0]


# --- hw16-4 ------------------------------------------------------------------------------------

def test_hw16_4_trim_thrust_and_power_term_against_the_nonlinear_model():
    """T0 against the nonlinear longitudinal model's own trim thrust, and the constant-power
    X_u contribution against the difference of that model's finite-difference Jacobians
    with the two thrust laws (smallpert.nonlinear, its own trim and its own thrust law), the
    lift expanded about the value that balances the weight (the data's C_L misses it by
    parts in 10^4 to 10^3, chapter 16.5.4)."""
    from smallpert.nonlinear.longitudinal import LongitudinalModel

    for k in (0, 1, 2, 3, 4, 9, 22, 40):
        r, _ = refs("hw16-4", k)
        fc = homework.flight_condition(homework.variant("hw16-4", index=k))
        xu = {}
        for law in ("constant_thrust", "constant_power"):
            model = LongitudinalModel.from_condition(fc, density="constant", thrust_law=law, cl0="weight")
            trim = model.trim()
            xu[law] = model.jacobian_lon(trim)[0][0, 0]
            assert trim.u[1] == pytest.approx(r["T0"], rel=1e-8), (k, law)
        assert xu["constant_power"] - xu["constant_thrust"] == pytest.approx(r["Xu_T_power"], rel=1e-7), k


def test_hw16_4_against_table_16_2_and_the_chapter():
    """X_u of the library's Table 16.2 (smallpert.linear.derivatives, 16.159 with eta of 16.79)
    moves by the reference's constant-power term; X_dT of its 16.193 with thrust data
    (C_T,Fix = 0, k_V from the trim setting) is the reference's; the jet's X_u term is
    sympy's derivative of the law itself; variant 0 is the chapter's turbofan (16.4.3: the
    B747 at 85 m/s, Ve = 300 m/s, n about -0.4)."""
    from smallpert.linear.derivatives import longitudinal_derivatives

    Vs, Ves, mdot = sym.symbols("V V_e mdot", positive=True)
    n_sym = sym.diff(mdot * (Ves - Vs), Vs) * Vs / (mdot * (Ves - Vs))
    for k in ALL:
        v = homework.variant("hw16-4", index=k)
        r, _ = refs("hw16-4", k)
        fc = homework.flight_condition(v)
        base = longitudinal_derivatives(fc, thrust_law="constant_thrust").Xu
        power = longitudinal_derivatives(fc, thrust_law="constant_power").Xu
        assert power - base == pytest.approx(r["Xu_T_power"], rel=1e-9), k
        CT0 = r["T0"] / (fc.qbar * fc.S)
        thr = fc.with_values(thrust={"CT_fix": 0.0, "kV": CT0 / v["throttle"] / fc.U0**-2})
        assert longitudinal_derivatives(thr, thrust_law="constant_thrust").XdT == pytest.approx(r["XdT"], rel=1e-9)
        assert float(n_sym.subs({Vs: fc.U0, Ves: v["Ve"]})) == pytest.approx(r["n_jet"], rel=1e-12)
        u = sym.Symbol("u")
        dT = float(sym.diff(r["T0"] * ((fc.U0 + u) / fc.U0) ** r["n_jet"], u).subs(u, 0))
        assert dT / fc.m == pytest.approx(r["Xu_T_jet"], rel=1e-9)
        assert -1.0 < r["n_jet"] < 0.0  # between constant power and constant thrust (V < Ve/2)
    assert round(refs("hw16-4", 0)[0]["n_jet"], 1) == -0.4
    assert round(homework.flight_condition(homework.variant("hw16-4", index=0)).U0) == 85


def test_hw16_4_phugoid_takes_the_added_damping():
    """The trace of A_LON is minus the sum of 2 zeta omega_n over both modes: the jet's X_u
    term changes it by exactly Xu_T_jet, and the phugoid (the reference's root) takes nearly
    all of it, the short period almost none; the variants include a phugoid that the lapse
    turns from unstable to stable."""
    from smallpert.linear.analysis import longitudinal_analysis

    flipped = False
    for k in range(1, N_VARIANTS + 1):
        r, wrong = refs("hw16-4", k)
        fc = homework.flight_condition(homework.variant("hw16-4", index=k))
        an = longitudinal_analysis(fc)
        A2 = an.A.copy()
        A2[0, 0] += r["Xu_T_jet"]
        w = np.linalg.eigvals(A2)
        assert -np.sum(w).real == pytest.approx(-np.trace(an.A) - r["Xu_T_jet"], rel=1e-9)
        ph0 = an.modes.phugoid
        up = w[w.imag > 0]
        ph = up[np.argmin(np.abs(up - complex(ph0.eigenvalue.real, abs(ph0.eigenvalue.imag))))]
        assert -ph.real / abs(ph) == pytest.approx(r["zeta_ph_jet"], rel=1e-9), k
        shift = 2 * (-ph.real) - 2 * (-ph0.eigenvalue.real)
        assert 0.9 < shift / -r["Xu_T_jet"] < 1.1, k
        flipped |= wrong["zeta_ph_jet"]["constant_thrust"] < 0 < r["zeta_ph_jet"]
    assert flipped


def test_hw16_4_classic_mistakes_score_less():
    sid = sid_for("hw16-4", 5)
    a = solve("hw16-4", sid)
    _, wrong = ref.reference("hw16-4", sid)
    a["Xu_T_power"] = wrong["Xu_T_power"]["no_qbar_term"]
    a["n_jet"] = wrong["n_jet"]["lapse_sign"]
    a["XdT"] = wrong["XdT"]["no_setting"]
    a["zeta_ph_jet"] = wrong["zeta_ph_jet"]["constant_thrust"]
    bad = failing("hw16-4", a, sid)
    assert set(bad) == {"engine contributions to X_u: Xu_T_power", "local exponent of the jet",
                        "throttle derivative", "phugoid damping with the lapse"}
    assert "dynamic pressure" in bad["engine contributions to X_u: Xu_T_power"]
    assert "negative" in bad["local exponent of the jet"] and "delta_T0" in bad["throttle derivative"]
    assert "constant-thrust" in bad["phugoid damping with the lapse"]
    rows = score("hw16-4", sid, a)
    assert sum(r["points"] for r in rows.values()) == sum(r["max_points"] for r in rows.values()) - 2 - 2 - 2 - 3


# --- hw16-5 ------------------------------------------------------------------------------------

def test_hw16_5_inverse_against_the_symbolic_mass_matrix():
    """The reference's [M_LON]^-1 is the numerical inverse of the library's symbolic 16.91a
    (smallpert.symbolic.mass_matrix, dimensional), restricted to (u, w, q, theta) and scaled
    to hatted rows; its (q, w) entry is the kappa-hat of 16.147e."""
    from smallpert.linear.derivatives import longitudinal_derivatives
    from smallpert.symbolic import mass_matrix as mm

    M6 = mm.mass_matrices()[0]
    sy = {s.name: s for s in M6.free_symbols}
    for k in ALL:
        r, _ = refs("hw16-5", k)
        fc = homework.flight_condition(homework.variant("hw16-5", index=k))
        d = longitudinal_derivatives(fc)
        num = np.array(M6.subs({sy["m"]: fc.m, sy["I_yy"]: fc.Iyy, sy[r"Z_{\dot{w}}"]: fc.m * d.Zwdot,
                                sy[r"\mathcal{M}_{\dot{w}}"]: fc.Iyy * d.Mwdot}), dtype=float)
        M4 = num[np.ix_([0, 1, 2, 5], [0, 1, 2, 5])] / np.array([[fc.m], [fc.m], [fc.Iyy], [1.0]])
        assert np.allclose(np.linalg.inv(M4), r["Minv_lon"], rtol=1e-12, atol=1e-15), k
        assert r["Minv_lon"][2, 1] == pytest.approx(d.kappa_hat, rel=1e-12)  # 16.147e


def test_hw16_5_coupling_against_the_library_16_26():
    """The library's symbolic first-order moment equations 16.26 (smallpert.symbolic.linearize,
    derived there from 16.1b) at P0 != 0, Q0 = R0 = 0, solved for the rates: the reference's
    coupling coefficients in every variant; at P0 = 0 they vanish (16.97)."""
    from smallpert.symbolic import linearize as lz

    eqs = lz.linear_rotational()
    sy = {s.name: s for e in eqs for s in e.free_symbols}
    rates = [sy[r"\dot{p}"], sy[r"\dot{q}"], sy[r"\dot{r}"]]
    moments = {s: 0 for n, s in sy.items() if n.startswith(r"\Delta")}
    # solved once with the inertias and P0 as symbols (the equations are linear in the rates),
    # then evaluated per variant
    sol = sym.solve([e.subs({sy["Q_0"]: 0, sy["R_0"]: 0, **moments}) for e in eqs], rates, dict=True)[0]
    pitch = [sym.diff(sol[rates[1]], sy[x]) for x in ("p", "r")]
    lat = [sym.diff(sol[rates[j]], sy["q"]) for j in (0, 2)]
    for k in ALL:
        v = homework.variant("hw16-5", index=k)
        r, _ = refs("hw16-5", k)
        fc = homework.flight_condition(v)
        for P0, scale in ((math.radians(v["P0_deg_s"]), 1.0), (0.0, 0.0)):
            vals = {sy["I_xx"]: fc.Ixx, sy["I_yy"]: fc.Iyy, sy["I_zz"]: fc.Izz, sy["I_xz"]: fc.Ixz, sy["P_0"]: P0}
            got_pitch = [float(c.subs(vals)) for c in pitch]
            got_lat = [float(c.subs(vals)) for c in lat]
            assert np.allclose(got_pitch, scale * r["c_pitch"], rtol=1e-10, atol=1e-15), k
            assert np.allclose(got_lat, scale * r["c_lat"], rtol=1e-10, atol=1e-15), k


def test_hw16_5_classic_mistakes_score_less():
    sid = sid_for("hw16-5", 3)
    a = solve("hw16-5", sid)
    _, wrong = ref.reference("hw16-5", sid)
    a["Minv_lon"] = wrong["Minv_lon"]["no_factor"]
    a["c_pitch"] = wrong["c_pitch"]["half_p2"]
    a["c_lat"] = wrong["c_lat"]["no_inertia_coupling"]
    bad = failing("hw16-5", a, sid)
    assert set(bad) == {"inverse of the mass matrix", "coupling by a steady roll rate: c_pitch",
                        "coupling by a steady roll rate: c_lat"}
    assert "1/(1 - Z_wdot)" in bad["inverse of the mass matrix"]
    assert "2 P0" in bad["coupling by a steady roll rate: c_pitch"]
    assert "2x2" in bad["coupling by a steady roll rate: c_lat"]
    a = solve("hw16-5", sid)
    a["c_lat"] = wrong["c_lat"]["degrees"]
    assert "180/pi" in failing("hw16-5", a, sid)["coupling by a steady roll rate: c_lat"]


# --- both ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("ex, name", [("hw16-4", "mc_lapse"), ("hw16-5", "mc_mirror")])
def test_multiple_choice_right_option_is_not_the_longest(ex, name):
    options = MC[name][1]
    right = options[ref.MC_RIGHT[ex, name]]
    lengths = [len(o) for o in options]
    assert len(right) < max(lengths)
    assert max(lengths) / min(lengths) < 1.2
    letters = {ref.right_letter(ex, k, name) for k in range(1, N_VARIANTS + 1)}
    assert letters == {"a", "b", "c", "d"}


@pytest.mark.parametrize("ex", ["hw16-4", "hw16-5"])
def test_every_variant_solution_scores_full_marks(ex):
    """All forty variants (the three of tests/test_homework.py are a sample)."""
    for k in range(1, N_VARIANTS + 1):
        sid = sid_for(ex, k)
        rows = score(ex, sid, solve(ex, sid))
        lost = {t: r["message"] for t, r in rows.items() if r["points"] != r["max_points"]}
        assert not lost, (ex, k, lost)
