"""The nonlinear longitudinal model (Exercise 16.5): ISA, trim, Jacobian against 16.147b,
and the nonlinear response against python-control's linear one.

The independent facts are: the ISA tables of ``smallpert.atmosphere`` (the ``ambiance``
package), the closed-form trim of steady flight, the matrices 16.147b-c built from Table
16.2 by ``smallpert.linear.models``, analytic derivatives of the density term, and
python-control's integration of the linear model.
"""

import math

import numpy as np
import pytest

from smallpert.linear import responses
from smallpert.atmosphere import isa, isa_layer
from smallpert.data import load_aircraft
from smallpert.linear.derivatives import longitudinal_derivatives
from smallpert.errors import ModelError
from smallpert.linear.models import longitudinal_matrices, longitudinal_system
from smallpert.nonlinear.longitudinal import (LongitudinalModel, from_linear_states,
                                 perturbation_map, to_linear_states)

CASES = [("b747", c) for c in ("2", "5", "7", "9", "10")] + [("navion", "1")]


def consistent(fc, gamma0=None):
    """The condition with C_L replaced by the one that balances the weight, so that the
    data's trim and the linear derivatives describe the same flight (and a flight-path
    angle if asked)."""
    if gamma0 is not None:
        fc = fc.with_values(gamma0=gamma0)
    return fc.with_coefficients(CL=fc.m * fc.g * math.cos(fc.gamma0) / (fc.qbar * fc.S))


@pytest.mark.parametrize("ac,cid", [("b747", "2"), ("b747", "5"), ("b747", "9")])
def test_model_atmosphere_is_the_isa_in_its_layer(ac, cid):
    """The model's closed-form density rho0 (1 - k_T Z_E)^n exp(k_x Z_E) and speed of sound
    a0 sqrt(1 - k_a Z_E) (its parameters, Z_E = h0 - h) against the ISA of ``ambiance`` over
    the reference condition's layer (relative to the reference values, which the data file
    states)."""
    fc = load_aircraft(ac).condition(cid)
    full = LongitudinalModel.from_condition(fc).full
    v, (lo, hi) = full.values, full.altitudes
    ref = isa(fc.altitude)
    for h in np.linspace(max(lo, 0.0), hi, 7):
        z = fc.altitude - h
        rho = (1 - v["kT"] * z) ** v["nh"] * math.exp(v["kx"] * z)
        a = math.sqrt(1 - v["ka"] * z)
        assert rho == pytest.approx(isa(h).density / ref.density, rel=1e-5), h
        assert a == pytest.approx(isa(h).speed_of_sound / ref.speed_of_sound, rel=1e-6), h


def test_leaving_the_layer_is_refused(b747_cond2):
    """Outside the reference condition's ISA layer the closed form would be extrapolated:
    a trim or a flight there is refused by name, not computed wrongly."""
    model = LongitudinalModel.from_condition(load_aircraft("b747").condition("5"))  # 6096 m, troposphere
    assert model.trim(h=9000.0).residual < 1e-9
    for h in (14000.0, 50000.0):
        with pytest.raises(ModelError, match="outside -5000..11000 m, the ISA layer"):
            model.trim(h=h)
    with pytest.raises(ModelError, match="ISA layer"):  # a climb that crosses 11 km
        model.simulate(model.trim(), np.linspace(0.0, 600.0, 61), thrust=lambda s: 3e5)
    constant = LongitudinalModel.from_condition(load_aircraft("b747").condition("5"), density="constant")
    assert constant.trim(h=14000.0).residual < 1e-9  # a constant atmosphere holds anywhere, by assumption


@pytest.mark.parametrize("ac,cid", CASES)
def test_trim_of_consistent_data_is_the_reference_condition(ac, cid):
    """With C_L = W/(qbar S) the trim is alpha = 0, delta_e = 0, T = D (closed form)."""
    fc = consistent(load_aircraft(ac).condition(cid))
    model = LongitudinalModel.from_condition(fc)
    tr = model.trim()
    assert abs(tr.alpha) < 1e-10 and abs(tr.delta_e) < 1e-10
    assert tr.thrust == pytest.approx(fc.qbar * fc.S * fc.coefficient("CD"), rel=1e-9)
    assert np.abs(model.rates(tr.x, tr.u)[:4]).max() < 1e-9


def test_trim_of_the_data_as_printed_balances_the_weight(b747_cond2):
    """The tabulated C_L = 1.108 is slightly more than the weight needs: the trim finds the
    incidence that removes the excess. To first order the lift and the thrust component
    T alpha = qbar S C_D alpha together balance the weight, and the moment stays zero."""
    model = LongitudinalModel.from_condition(b747_cond2)
    tr = model.trim()
    clw = b747_cond2.m * b747_cond2.g / (b747_cond2.qbar * b747_cond2.S)
    c = b747_cond2.coefficient
    # first order in alpha and delta_e: lift and moment balance
    A = np.array([[c("CL_alpha") + c("CD"), c("CL_de")], [c("CM_alpha"), c("CM_de")]])
    alpha, de = np.linalg.solve(A, [clw - c("CL"), 0.0])
    assert tr.alpha == pytest.approx(alpha, rel=1e-3)
    assert tr.delta_e == pytest.approx(de, rel=1e-3)
    assert np.abs(model.rates(tr.x, tr.u)[:3]).max() < 1e-9


@pytest.mark.parametrize("law", ["constant_thrust", "constant_power"])
@pytest.mark.parametrize("gamma_deg", [0.0, -3.0, 2.0])
@pytest.mark.parametrize("ac,cid", CASES)
def test_jacobian_at_trim_is_A_lon_16_147b(ac, cid, gamma_deg, law):
    """Consistent data, constant density: the numerical Jacobian in (u, w, q, theta) equals
    16.147b-c entry by entry (relative to the matrix's scale), for climbing and descending
    flight and for both thrust laws of 16.166."""
    fc = consistent(load_aircraft(ac).condition(cid), math.radians(gamma_deg))
    model = LongitudinalModel.from_condition(fc, density="constant", thrust_law=law)
    A, b = model.jacobian_lon(model.trim())
    A_lon, B_lon = longitudinal_matrices(longitudinal_derivatives(fc, thrust_law=law))
    scale = np.abs(A_lon) + 1e-4 * np.abs(A_lon).max()
    assert np.max(np.abs(A - A_lon) / scale) < 1e-6
    assert np.allclose(b, B_lon[:, 1], rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("ac,cid", CASES)
def test_data_as_printed_differ_only_where_C_L_enters(ac, cid):
    """With the data as printed the Jacobian still matches 16.147b except in the entries
    that contain the trim lift coefficient - X_w (C_L - C_D_alpha), Z_u (2 C_L) and, through
    kappa Z_u, M_u - and in X_u (through the trim thrust). The linear model takes C_L from the
    table, the nonlinear trim from the weight; replacing the tabulated C_L by the trim's
    reproduces those entries too."""
    fc = load_aircraft(ac).condition(cid)
    model = LongitudinalModel.from_condition(fc, density="constant")
    tr = model.trim()
    A, _ = model.jacobian_lon(tr)
    A_lon, _ = longitudinal_matrices(longitudinal_derivatives(fc))
    scale = np.abs(A_lon) + 1e-4 * np.abs(A_lon).max()
    rel = np.abs(A - A_lon) / scale
    differ = np.zeros((4, 4), bool)
    differ[0, 0] = differ[0, 1] = differ[1, 0] = differ[2, 0] = True
    assert rel[~differ].max() < 1e-4  # the remaining entries see only the (tiny) trim incidence
    # the trim's own coefficients, put back into Table 16.2, give the nonlinear Jacobian
    c = model.coefficients
    dM = 0.0
    CL_trim = c["CL0"] + c["CL_alpha"] * tr.alpha + c["CL_de"] * tr.delta_e + c["CL_M"] * dM
    CD_trim = c["CD0"] + c["CD_alpha"] * tr.alpha
    fc_trim = fc.with_coefficients(CL=CL_trim, CD=CD_trim)
    A_trim, _ = longitudinal_matrices(longitudinal_derivatives(fc_trim))
    assert np.abs(A - A_trim)[differ].max() < 0.05 * np.abs(A - A_lon)[differ].max() + 1e-9


def test_density_gradient_column(b747_cond2):
    """ISA density: the Jacobian gains an h column (absent from 16.147b, since 16.71 drops
    the z_E dependence) equal to the analytic d rho/dh terms: at a trim with C_M = 0,
    dV'/dh = -(D/m) rho'/rho, d alpha'/dh = -(L/(m V)) rho'/rho / (1 - Z_wdot), dq'/dh
    from C_M_alphadot alpha' only."""
    fc = consistent(b747_cond2)
    isa_m = LongitudinalModel.from_condition(fc, density="isa")
    cst_m = LongitudinalModel.from_condition(fc, density="constant")
    tr = isa_m.trim()
    A, _ = isa_m.jacobian(tr)
    A0, _ = cst_m.jacobian(cst_m.trim())
    assert np.allclose(A[:4, :4], A0[:4, :4], rtol=1e-6, atol=1e-9)
    assert np.all(A0[:, 4] == 0.0)
    # ISA troposphere: rho ~ (1 - L h / T0)^(g/(R L) - 1)
    T0, L, R, g0 = 288.15, 0.0065, 287.05287, 9.80665
    drho = -(g0 / (R * L) - 1.0) * L / T0  # (1/rho) d rho/dh at h = 0
    D = fc.qbar * fc.S * fc.coefficient("CD")
    Lift = fc.qbar * fc.S * fc.coefficient("CL")
    zwdot = longitudinal_derivatives(fc).Zwdot
    assert A[0, 4] == pytest.approx(-D / fc.m * drho, rel=1e-4)
    assert A[1, 4] == pytest.approx(-Lift / (fc.m * fc.U0) * drho / (1.0 - zwdot), rel=1e-4)
    # C_M = 0 at trim: only the alphadot coupling, M_wdot U0 d alpha'/dh
    assert A[2, 4] == pytest.approx(longitudinal_derivatives(fc).Mwdot * fc.U0 * A[1, 4], rel=1e-3)
    # navigation rows: h' = V sin(gamma), x_E' = V cos(gamma)
    assert A[4, 3] == pytest.approx(fc.U0, rel=1e-6) and A[4, 1] == pytest.approx(-fc.U0, rel=1e-6)
    assert A[5, 0] == pytest.approx(1.0, rel=1e-6)


def test_small_nonlinear_response_is_the_linear_one_and_errors_are_second_order(b747_cond2):
    """An elevator doublet: the nonlinear response (solve_ivp) approaches python-control's
    linear response as the amplitude shrinks, the error falling as the amplitude squared.
    The command has short ramps whose corners lie on the time grid, so that the first-order
    hold of ``forced_response`` and the nonlinear integration see the same input."""
    fc = consistent(b747_cond2)
    model = LongitudinalModel.from_condition(fc, density="constant")
    tr = model.trim()
    sys = longitudinal_system(longitudinal_derivatives(fc), name="nl_test_lon")
    t = np.linspace(0.0, 30.0, 601)
    errs = []
    for deg in (0.5, 1.0):
        amp = math.radians(deg)
        law = ([0, 1, 1.1, 3, 3.2, 5, 5.1, 30], [0, 0, -amp, -amp, amp, amp, 0, 0])
        res = model.simulate(tr, t, elevator=lambda s, law=law: float(responses.piecewise_linear(s, *law)),
                             breakpoints=law[0][1:-1])
        de = responses.piecewise_linear(t, *law)
        _, y = responses.forced_response(sys, t, np.vstack([np.zeros_like(t), de]))
        lin = from_linear_states(tr, y)
        non = res.perturbations(tr)
        peak = np.abs(non).max(axis=1)
        errs.append(np.abs(lin - non).max(axis=1) / peak)
        assert np.all(errs[-1] < 0.015 * deg)  # about 1.2 % per degree in V, less elsewhere
    ratio = errs[1] / errs[0]  # doubling the amplitude doubles the relative error
    assert np.all((ratio > 1.6) & (ratio < 2.4)), ratio


def test_free_response_from_nonlinear_state(b747_cond2):
    """The linear free response from a state given in nonlinear variables: the round trip
    of the change of variables, and agreement for a small perturbation."""
    model = LongitudinalModel.from_condition(consistent(b747_cond2), density="constant")
    tr = model.trim()
    x0 = tr.x.copy()
    x0[0] += 0.5
    x0[1] += math.radians(0.3)
    y0 = to_linear_states(tr, x0)
    assert np.allclose(from_linear_states(tr, y0), (x0 - tr.x)[:4], atol=1e-12)
    assert np.allclose(y0, perturbation_map(tr.V) @ (x0 - tr.x)[:4], rtol=1e-2, atol=1e-6)  # first order
    t = np.linspace(0.0, 60.0, 301)
    res = model.simulate(tr, t, x0=x0)
    sys = longitudinal_system(longitudinal_derivatives(consistent(b747_cond2)), name="nl_test_free")
    _, y = responses.free_response(sys, y0, t)
    lin, non = from_linear_states(tr, y), res.perturbations(tr)
    assert np.abs(lin - non).max(axis=1)[0] < 0.01 * 0.5
    assert np.abs(lin - non).max(axis=1)[1] < 0.01 * math.radians(0.3)


def test_integration_restarts_at_break_points(b747_cond2):
    """A step at a break point: the response is the same whether t_eval contains the jump
    or not, and the steady climb after a thrust step has the energy balance dh/dt = dT V/W."""
    model = LongitudinalModel.from_condition(consistent(b747_cond2), density="constant")
    tr = model.trim()
    dT = 0.05 * tr.thrust
    t = np.linspace(0.0, 2000.0, 401)
    res = model.simulate(tr, t, thrust=lambda s: dT if s >= 10.0 else 0.0, breakpoints=[10.0],
                         rtol=1e-9)
    hdot = np.gradient(res.x[4], t)[-50:].mean()
    assert hdot == pytest.approx(dT * tr.V / (b747_cond2.m * b747_cond2.g), rel=0.02)


def test_bad_arguments(b747_cond2):
    with pytest.raises(ModelError, match="closed-form ISA range"):
        isa_layer(25000.0)
    with pytest.raises(ModelError):
        LongitudinalModel.from_condition(b747_cond2, density="exponential")
    with pytest.raises(ModelError):
        LongitudinalModel.from_condition(b747_cond2, cl0="guess")
    with pytest.raises(ModelError):
        LongitudinalModel.from_condition(b747_cond2, thrust_law="rocket")
    with pytest.raises(ModelError):
        LongitudinalModel.from_condition(b747_cond2).trim(V=25.0)  # would need alpha > 30 deg


@pytest.mark.parametrize("cid", ["2", "7"])
def test_jacobian_agrees_with_the_symbolic_12_state_model(cid):
    """The view against the model it views: the symbolic rigid-body model of 16.1 in body
    axes (``smallpert.nonlinear.rigid_body_model``, exact Jacobians by sympy and the implicit-function
    theorem, evaluated through the full 12-state residual), as the chapters make it (C_L0 from
    the weight, constant density, thrust 16.76), against the wind-axes view's central
    differences with the same choices. Its (U, W, Q, Theta) block and elevator column must
    equal ours in (u, w, q, theta): the thrust-density option changes only the throttle column
    and the h column, which this comparison leaves out."""
    from smallpert.nonlinear.rigid_body_model import model_for

    fc = load_aircraft("b747").condition(cid)
    sym = model_for(fc, density="constant")
    F, G = sym.jacobians()
    keep = [0, 1, 2, 5]  # U, W, Q, Theta in the order of 16.84
    mine = LongitudinalModel.from_condition(fc, density="constant", cl0="weight")
    A, b = mine.jacobian_lon(mine.trim())
    scale = np.abs(A) + 1e-4 * np.abs(A).max()
    assert np.max(np.abs(F[np.ix_(keep, keep)] - A) / scale) < 1e-6
    assert np.allclose(G[keep, 1], b, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("ac,cid,density", [("b747", "2", "isa"), ("b747", "9", "isa"),
                                            ("navion", "1", "isa"), ("b747", "2", "constant")])
def test_view_jacobian_is_the_symmetric_block_of_the_full_model(ac, cid, density):
    """The view's 6x6 central-difference Jacobian in (V, alpha, q, theta, h, x_E), data C_L0
    (trim off alpha = 0), equals the exact symbolic Jacobian of the full 12-state model it is
    built on, at the same trim, after the change of variables y = phi(x) of the view
    (V = |(U, W)|, alpha = atan(W/U), h = h0 - Z_E): A = Dphi F Dphi^-1 (U, W are steady at
    a trim, so the second derivative of phi does not enter). The lateral-longitudinal blocks
    of F vanish there: the symmetric motion is invariant. The elevator and thrust columns
    likewise."""
    fc = load_aircraft(ac).condition(cid)
    model = LongitudinalModel.from_condition(fc, density=density)
    tr = model.trim()
    full = model.full
    x12, u4, _ = full.trim()
    F, G = full.jacobians(x12, u4)
    assert np.abs(F[:6, 6:]).max() < 1e-12 and np.abs(F[6:, :6]).max() < 1e-12
    U, W = x12[0], x12[1]
    V = math.hypot(U, W)
    assert V == pytest.approx(tr.V, rel=1e-14) and math.atan2(W, U) == pytest.approx(tr.alpha, rel=1e-12)
    # rows: (V, alpha, q, theta, h, x_E); columns: (U, W, Q, X_E, Z_E, Theta) (order 16.84)
    D = np.zeros((6, 6))
    D[0, :2] = U / V, W / V
    D[1, :2] = -W / V**2, U / V**2
    D[2, 2] = D[3, 5] = D[5, 3] = 1.0
    D[4, 4] = -1.0
    A_full = D @ F[:6, :6] @ np.linalg.inv(D)
    B_full = D @ G[:6, [1, 0]]  # (delta_e, T): delta_T is the thrust in newtons (Tmax = 1 N)
    A, B = model.jacobian(tr)
    scale = np.abs(A_full) + 1e-4 * np.abs(A_full).max()  # floor: the differencing error of x_E'
    assert np.max(np.abs(A - A_full) / scale) < 1e-6
    for k in range(2):  # each input column on its own scale (rad, N)
        assert np.allclose(B[:, k], B_full[:, k], rtol=1e-6, atol=1e-9 * np.abs(B_full[:, k]).max())
    if density == "constant":
        assert np.all(A[:, 4] == 0.0)
