"""Chapter 16.7 in numbers: the source's printed values (within their rounding), python-control,
similarity invariance, and properties of the eigen-analysis."""

import math

import control
import numpy as np
import pytest
from hypothesis import given, strategies as st

from smallpert.linear import approximations as approx
from smallpert.course.compare import agrees
from smallpert.data import printed_tolerance
from smallpert.linear.derivatives import longitudinal_derivatives
from smallpert.errors import ModeIdentificationError
from smallpert.linear.models import (longitudinal_matrices, longitudinal_matrices_6, longitudinal_system,
                              scaling_matrix_lon)
from smallpert.linear.modes import (characteristics, eig_sorted, longitudinal_modes, modes_by_name,
                             normalized_eigenvector, real_block_form)


def close(printed, computed, slack=0.0, tol=None):
    """|computed - printed| within half a unit of the printed last digit (times 1 + 2 slack)."""
    assert agrees(printed, computed, slack=slack, tol=tol), (printed, computed, tol or printed_tolerance(printed))


@pytest.fixture(scope="module")
def lon_model_cond2(b747):
    fc = b747.condition("2")
    d = longitudinal_derivatives(fc)
    A, B = longitudinal_matrices(d)
    return fc, d, A, B, modes_by_name(longitudinal_modes(A, fc.U0, fc.cbar))


def test_derivatives_as_printed(lon_model_cond2, printed_b747):
    _, d, *_ = lon_model_cond2
    assert len(printed_b747["derivatives"]) == 10  # the ten of 16.196's table
    for key, text in printed_b747["derivatives"].items():
        close(text, getattr(d, key))


def test_A_lon_16_196(lon_model_cond2, printed_b747):
    A = lon_model_cond2[2]
    assert np.shape(printed_b747["A_lon"]["rows"]) == A.shape == (4, 4)
    for i, row in enumerate(printed_b747["A_lon"]["rows"]):
        for j, text in enumerate(row):
            close(text, A[i, j], tol=5e-5)  # printed to four decimals: its "0" is 0.0000


def test_characteristic_polynomial_16_198(lon_model_cond2, printed_b747):
    for text, c in zip(printed_b747["characteristic_polynomial"]["coefficients"], np.poly(lon_model_cond2[2]), strict=True):
        close(text, c)


def test_eigenvalues_and_characteristics_16_199_to_16_204(lon_model_cond2, printed_b747):
    modes = lon_model_cond2[4]
    for name in ("short_period", "phugoid"):
        m = modes[name]
        sigma, omega = printed_b747["eigenvalues"][name]
        close(sigma, m.eigenvalue.real)
        close(omega, m.eigenvalue.imag)
        assert set(printed_b747[name]) == {"zeta", "omega_n", "period", "t_half", "n_half"}
        for key, text in printed_b747[name].items():
            close(text, getattr(m, key))


def test_scaled_eigenvectors_16_211(lon_model_cond2, printed_b747):
    fc, _, _, _, modes = lon_model_cond2
    T = scaling_matrix_lon(fc.U0, fc.cbar)
    for name in ("short_period", "phugoid"):
        chi = normalized_eigenvector(modes[name].eigenvector, T)
        printed = printed_b747["eigenvectors"][name]
        assert len(printed) == len(chi) == 4
        for k, (re, im) in enumerate(printed):
            close(re, chi[k].real, slack=1.0)
            close(im, chi[k].imag, slack=1.0)


def test_tables_16_6_and_16_7(lon_model_cond2, printed_b747):
    fc, d, _, _, modes = lon_model_cond2
    t6, t7 = printed_b747["table_16_6"], printed_b747["table_16_7"]
    for key, res in (("full_model", modes["short_period"]), ("short_period_approximation", approx.short_period(d)),
                     ("short_period_coarse", approx.short_period_coarse(d))):
        close(t6[key][0], res.omega_n)
        close(t6[key][1], res.zeta)
    for key, res in (("full_model", modes["phugoid"]), ("phugoid_approximation", approx.phugoid(d)),
                     ("phugoid_coarse", approx.phugoid_coarse(d))):
        close(t7[key][0], res.omega_n)
        close(t7[key][1], res.zeta)


def test_python_control_damp_agrees(b747):
    for cid in b747.condition_ids:
        fc = b747.condition(cid)
        d = longitudinal_derivatives(fc)
        wn, zeta, poles = control.damp(longitudinal_system(d, name=f"lon_{cid}"), doprint=False)
        modes = longitudinal_modes(longitudinal_matrices(d)[0], fc.U0, fc.cbar)
        key = lambda z: (round(z.real, 9), round(z.imag, 9))
        ours = sorted((complex(e) for m in modes for e in m.eigenvalues), key=key)
        assert np.allclose(sorted((complex(p) for p in poles), key=key), ours, atol=1e-10)
        for m in modes:
            if m.oscillatory:
                k = int(np.argmin(np.abs(poles - m.eigenvalue)))
                assert m.omega_n == pytest.approx(wn[k], rel=1e-10)
                assert m.zeta == pytest.approx(zeta[k], rel=1e-10)


def test_similarity_16_210_keeps_eigenvalues(lon_model_cond2):
    fc, _, A, _, _ = lon_model_cond2
    T = scaling_matrix_lon(fc.U0, fc.cbar)
    A_hat = T @ A @ np.linalg.inv(T)
    assert not np.allclose(A_hat, A)
    assert np.allclose(np.sort_complex(np.linalg.eigvals(A_hat)), np.sort_complex(np.linalg.eigvals(A)), atol=1e-12)


def test_explicit_6_state_form_reduces_to_16_147b(b747):
    for cid in b747.condition_ids:
        d = longitudinal_derivatives(b747.condition(cid))
        A6, B6 = longitudinal_matrices_6(d)
        A4, B4 = longitudinal_matrices(d)
        keep = [0, 1, 2, 5]
        assert np.allclose(A6[np.ix_(keep, keep)], A4, rtol=1e-12, atol=1e-14)
        assert np.allclose(B6[keep], B4, rtol=1e-12, atol=1e-14)
        assert np.all(A6[:, 3] == 0) and np.all(A6[:, 4] == 0)


def test_simplified_form_16_195_is_close_for_large_mu(lon_model_cond2):
    fc, d, A, _, modes = lon_model_cond2
    As, _ = longitudinal_matrices(d, form="simplified")
    assert not np.allclose(As, A)
    # 16.194: |Z_wdot| << 1 and |Z_q| << U0, so the mode frequencies move by a few per cent
    simple = modes_by_name(longitudinal_modes(As, fc.U0, fc.cbar))
    for name in ("short_period", "phugoid"):
        assert simple[name].omega_n == pytest.approx(modes[name].omega_n, rel=0.03)
    # ... and Table 16.6's "full model, cfr. (16.195)" is in fact 16.147b
    assert not agrees("0.8816", simple["short_period"].omega_n)
    assert agrees("0.8816", modes["short_period"].omega_n)


def test_thrust_laws_match_16_166(lon_model_cond2):
    fc, *_ = lon_model_cond2
    k = fc.qbar * fc.S / (fc.m * fc.U0)
    CD, CL, M0, CDM, tg = 0.102, 1.108, fc.mach, 0.0, math.tan(fc.gamma0)
    assert longitudinal_derivatives(fc, thrust_law="constant_thrust").Xu == pytest.approx(-k * (2 * CD + M0 * CDM))
    assert longitudinal_derivatives(fc, thrust_law="constant_power").Xu == pytest.approx(
        -k * (3 * CD + CL * tg + M0 * CDM))


def test_real_block_form_and_modal_response(lon_model_cond2):
    _, _, A, _, modes = lon_model_cond2
    P, J = real_block_form([modes["short_period"], modes["phugoid"]])
    assert np.allclose(P @ J @ np.linalg.inv(P), A, atol=1e-12)
    lam = modes["short_period"].eigenvalue
    assert J[0, 0] == pytest.approx(lam.real) and J[0, 1] == pytest.approx(lam.imag)
    assert J[1, 0] == pytest.approx(-lam.imag)


def test_degenerated_phugoid_condition_7(b747):
    fc = b747.condition("7")
    modes = modes_by_name(longitudinal_modes(longitudinal_matrices(longitudinal_derivatives(fc))[0], fc.U0, fc.cbar))
    assert set(modes) == {"short_period", "phugoid_real"}
    ph = modes["phugoid_real"]
    assert len(ph.eigenvalues) == 2 and all(complex(e).imag == 0 for e in ph.eigenvalues)
    assert not ph.stable and ph.t_double > 0 and ph.t_half is None and ph.period is None


def test_six_state_modes_include_range_and_height(lon_model_cond2):
    fc, d, *_ = lon_model_cond2
    modes = modes_by_name(longitudinal_modes(longitudinal_matrices_6(d)[0], fc.U0, fc.cbar))
    assert set(modes) == {"short_period", "phugoid", "range", "height"}
    assert modes["range"].eigenvalues == (0.0,)
    A6 = longitudinal_matrices_6(d)[0]
    for m in modes.values():
        for k, lam in enumerate(m.eigenvalues):
            v = m.eigenvectors[:, k]
            assert np.allclose(A6 @ v, lam * v, atol=1e-9)


def test_static_margin_sweep_gives_unrecognised_structure(lon_model_cond2):
    fc, *_ = lon_model_cond2
    c = fc.with_static_margin(-0.0145)  # the "third oscillatory mode" of Figure 16.20
    A = longitudinal_matrices(longitudinal_derivatives(c))[0]
    with pytest.raises(ModeIdentificationError, match="third oscillatory"):
        longitudinal_modes(A, c.U0, c.cbar)


def test_characteristics_formulas():
    lam = complex(-0.5515, 0.6879)
    c = characteristics((lam, lam.conjugate()))
    assert c["zeta"] == pytest.approx(math.sqrt(1 / (1 + (0.6879 / 0.5515) ** 2)))  # 16.203a
    assert c["period"] == pytest.approx(2 * math.pi / (c["omega_n"] * math.sqrt(1 - c["zeta"] ** 2)))  # 16.203c
    assert c["t_half"] == pytest.approx(math.log(2) / (c["omega_n"] * c["zeta"]))  # 16.203d
    u = characteristics((complex(0.1, 0.5), complex(0.1, -0.5)))
    assert u["zeta"] < 0 and u["t_half"] is None and u["t_double"] == pytest.approx(math.log(2) / 0.1)
    r = characteristics((-2.0,))
    assert r["zeta"] == 1.0 and r["omega_n"] == 2.0 and r["period"] is None


@given(st.lists(st.floats(-3.0, 3.0).map(lambda x: round(x, 6)), min_size=16, max_size=16))
def test_eig_sorted_order_phase_and_eigenpairs(values):
    """eig_sorted on arbitrary 4x4 matrices (defective ones included): every column is an
    eigenpair, the order is by imaginary part descending, each vector's largest component
    is real positive, and the vectors of real eigenvalues are real."""
    A = np.array(values).reshape(4, 4)
    w, V = eig_sorted(A)
    scale = 1.0 + np.abs(A).max()
    assert np.allclose(A @ V, V * w, atol=1e-8 * scale)
    assert np.all(np.diff(w.imag) <= 1e-9 * scale)
    for k in range(4):
        mag = np.abs(V[:, k])
        top = mag >= mag.max() * (1 - 1e-9)  # ties: any of the largest components
        assert np.any(top & (V[:, k].real > 0) & (np.abs(V[:, k].imag) <= 1e-12 * mag.max()))
        if w[k].imag == 0:
            assert np.all(V[:, k].imag == 0)


def _lon_matrix(lam_sp, lam_ph, U0=100.0, cbar=8.0):
    """A with known short-period and phugoid eigenvectors (scaled state of 16.208)."""
    T = np.diag([1 / U0, 1 / U0, cbar / (2 * U0), 1.0])
    chi_sp = np.array([0.05 + 0.02j, 0.9 + 0.8j, -0.03 + 0.03j, 1.0])   # incidence-dominated
    chi_ph = np.array([-0.15 + 0.8j, 0.03 - 0.1j, 0.0 + 0.006j, 1.0])   # speed-dominated
    V = np.linalg.inv(T) @ np.column_stack([chi_sp, chi_sp.conj(), chi_ph, chi_ph.conj()])
    return (V @ np.diag([lam_sp, lam_sp.conjugate(), lam_ph, lam_ph.conjugate()]) @ np.linalg.inv(V)).real


def _pole(wn, zeta):
    return complex(-zeta * wn, wn * math.sqrt(1 - zeta**2))


# (omega_n, zeta) of the two modes, with phugoid frequencies above the short period's too (the
# order LAPACK returns them in varies), but never two coincident pairs: there the eigenvectors
# are any basis of one 4-dimensional invariant subspace and no name is meaningful (see below).
_two_pairs = st.tuples(st.floats(0.05, 2.0), st.floats(0.1, 0.95), st.floats(0.005, 0.3), st.floats(0.01, 0.5)).filter(
    lambda p: abs(_pole(*p[:2]) - _pole(*p[2:])) >= 1e-3 * abs(_pole(*p[:2])))


@given(_two_pairs)
def test_identification_by_structure_not_order(pairs):
    """Permuting the eigenvalue order the solver sees must not change which mode gets which name."""
    lam_sp, lam_ph = _pole(*pairs[:2]), _pole(*pairs[2:])
    modes = modes_by_name(longitudinal_modes(_lon_matrix(lam_sp, lam_ph), 100.0, 8.0))
    assert modes["short_period"].eigenvalue == pytest.approx(lam_sp, abs=1e-6)
    assert modes["phugoid"].eigenvalue == pytest.approx(lam_ph, abs=1e-6)


@given(st.floats(0.05, 0.3), st.floats(0.1, 0.5))
def test_coincident_pairs_are_refused_or_carry_one_eigenvalue(wn, zeta):
    """Two coincident oscillatory pairs (the degenerate case the strategy above excludes):
    LAPACK returns an arbitrary basis of the double eigenspace, so longitudinal_modes either
    refuses to name the modes or names two modes whose eigenvalue is the same; both are right.
    It never returns another eigenvalue or fails in any other way."""
    lam = _pole(wn, zeta)
    try:
        modes = modes_by_name(longitudinal_modes(_lon_matrix(lam, lam), 100.0, 8.0))
    except ModeIdentificationError as exc:
        assert "cannot tell the phugoid from the short period" in str(exc)
        return
    assert set(modes) == {"short_period", "phugoid"}
    for m in modes.values():
        assert m.eigenvalue == pytest.approx(lam, abs=1e-6)


def test_phillips_as_damping_rates(lon_model_cond2):
    fc, _, _, _, modes = lon_model_cond2
    ph = approx.phillips_phugoid(fc)
    assert ph.omega_n == pytest.approx(modes["phugoid"].omega_n, rel=0.01)
    assert ph.zeta == pytest.approx(modes["phugoid"].zeta, rel=0.2)
    s = ph.parts
    assert ph.zeta * ph.omega_n == pytest.approx(s["drag"] + s["pitch_damping"] + s["phase_damping"])


def test_pure_pitching_step_starts_at_zero_and_settles():
    t = np.linspace(0, 60, 601)
    a = approx.pure_pitching_step(0.3, 1.0, 2.0, t)
    assert a[0] == pytest.approx(0.0, abs=1e-12)
    assert a[-1] == pytest.approx(2.0, rel=1e-6)


def test_tail_volume_variant(lon_model_cond2):
    fc = lon_model_cond2[0]
    same = fc.with_tail_volume(1.0)
    assert dict(same.coefficients) == pytest.approx(dict(fc.coefficients))
    big = fc.with_tail_volume(1.5)
    for k in ("CL_q", "CM_q", "CL_alphadot", "CM_alphadot", "CL_de", "CM_de"):  # 16.184, 16.187, 16.191
        assert big.coefficient(k) == pytest.approx(1.5 * fc.coefficient(k))
    assert big.coefficient("CM_alpha") < fc.coefficient("CM_alpha") < 0  # more tail, more static stability
    assert big.coefficient("CL_alpha") > fc.coefficient("CL_alpha")


def test_static_margin_variant(lon_model_cond2):
    fc = lon_model_cond2[0]
    half = fc.with_static_margin(0.11)
    assert half.coefficient("CM_alpha") == pytest.approx(-0.63) and half.static_margin == 0.11
