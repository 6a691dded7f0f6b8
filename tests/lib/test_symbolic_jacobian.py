"""16.94-16.99 from the nonlinear B747 model: symbolic Jacobian vs finite differences, and
vs the A_LON / A_LD the library builds from the derivative tables."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from smallpert.data import load_aircraft
from smallpert.errors import ModelError
from smallpert.nonlinear.rigid_body_model import model_for


@pytest.fixture(scope="module")
def model():
    return model_for(load_aircraft("b747").condition("2"))


def test_trim_is_an_equilibrium(model):
    xd = model.xdot0
    assert np.allclose(np.delete(xd, 3), 0, atol=1e-9)  # everything but Xdot_E = U0
    assert np.isclose(xd[3], model.fc.U0)


_state = st.tuples(*[st.floats(-1, 1)] * 12)
_input = st.tuples(*[st.floats(-1, 1)] * 4)


@given(dx=_state, du=_input)
def test_symbolic_jacobian_matches_finite_differences(model, dx, du):
    scale = np.array([8, 8, 0.1, 100, 100, 0.2, 8, 0.1, 0.1, 100, 0.3, 0.5])
    x = model.x0 + scale * np.array(dx)
    u = model.u0 + np.array([0.2, 0.1, 0.1, 0.1]) * np.array(du)
    F, G = model.jacobians(x, u)
    Ff, Gf = model.finite_difference_jacobians(x, u)
    assert np.allclose(F, Ff, rtol=1e-5, atol=1e-7)
    assert np.allclose(G, Gf, rtol=1e-5, atol=1e-7)


def test_block_diagonal_at_trim(model):
    F, G = model.jacobians()
    assert np.abs(F[:6, 6:]).max() < 1e-12 and np.abs(F[6:, :6]).max() < 1e-12
    assert np.abs(G[:6, 2:]).max() < 1e-12 and np.abs(G[6:, :2]).max() < 1e-12


def test_matches_library_matrices(model):
    from smallpert.linear.derivatives import lateral_derivatives, longitudinal_derivatives
    from smallpert.linear.models import lateral_matrices, longitudinal_matrices

    fc = model.fc
    F, G = model.jacobians()
    i = [0, 1, 2, 5]
    # with the lift coefficient that balances the weight, the tables give the Jacobian exactly
    fc_trim = fc.with_coefficients(CL=model.values["CL0"])
    A, B = longitudinal_matrices(longitudinal_derivatives(fc_trim), "exact")
    assert np.allclose(F[np.ix_(i, i)], A, rtol=1e-12, atol=1e-12)
    assert np.allclose(G[np.ix_(i, [1])], B[:, [1]], atol=1e-12)
    # with the data's C_L = 1.108 (0.03 % above the weight-balancing value) the residual is
    # confined to the entries that carry C_L: X_w, Z_u and, through kappa, M_u
    A, B = longitudinal_matrices(longitudinal_derivatives(fc), "exact")
    R = F[np.ix_(i, i)] - A
    assert set(zip(*np.nonzero(np.abs(R) > 1e-12), strict=True)) == {(0, 1), (1, 0), (2, 0)}
    assert np.abs(R).max() < 1e-4
    AL, BL = lateral_matrices(lateral_derivatives(fc), order="v,p,r,phi")
    j = [6, 7, 8, 10]
    assert np.allclose(F[np.ix_(j, j)], AL, atol=1e-9)
    assert np.allclose(G[np.ix_(j, [2, 3])], BL, atol=1e-9)


def test_density_gradient_is_the_height_coupling(model):
    const = model_for(model.fc, density="constant")
    F, _ = model.jacobians()
    Fc, _ = const.jacobians()
    assert np.abs(Fc[:, 4]).max() == 0  # z_E column vanishes with constant density
    assert F[1, 4] < 0 and abs(F[1, 4]) < 1e-2


@pytest.mark.parametrize("cid", ["2", "5", "9"])
def test_height_coupling_follows_the_isa_density_gradient(cid):
    """The z_E column of F at trim against the density gradient of the ISA tables
    (``ambiance``, by central differences): with C_L0 = weight / (qbar0 S) and alpha = 0,
    dW'/dz_E = g cos(gamma0) (d ln rho / dh) / (1 - Z_wdot). Conditions at 0, 20 000 and
    40 000 ft: the last lies in the isothermal layer above 11 km."""
    from smallpert.atmosphere import isa
    from smallpert.linear.derivatives import longitudinal_derivatives

    fc = load_aircraft("b747").condition(cid)
    model = model_for(fc)
    F, _ = model.jacobians()
    h = fc.altitude
    # second-order one-sided difference from just above h (ambiance's layers meet at 0 m
    # with a 3e-7 jump in density)
    rho = [isa(h + 1e-9 + k).density for k in (0.0, 1.0, 2.0)]
    dlnrho = (-3.0 * rho[0] + 4.0 * rho[1] - rho[2]) / (2.0 * rho[0])
    zwdot = longitudinal_derivatives(fc.with_coefficients(CL=model.values["CL0"])).Zwdot
    expected = fc.g * np.cos(fc.gamma0) * dlnrho / (1.0 - zwdot)
    assert F[1, 4] == pytest.approx(expected, rel=1e-5)


def test_bad_density_is_a_model_error():

    with pytest.raises(ModelError, match="density"):
        model_for(load_aircraft("b747").condition("2"), density="exponential")


def test_constant_atmosphere_needs_no_isa_layer(b747):
    """With constant density and speed of sound the model uses no ISA layer, so a condition
    above the closed-form layers (20 km) still forms; the ISA options refuse it, naming the range."""
    fc = b747.condition("9").with_values(altitude=25000.0)
    assert model_for(fc, density="constant").trim_residual < 1e-9
    for options in ({"density": "isa"}, {"density": "constant", "speed_of_sound": "isa"}):
        with pytest.raises(ModelError, match="outside the closed-form ISA range"):
            model_for(fc, **options)
