"""Loading and validating aircraft files: SI conversion and clear errors on bad input."""

import math
import re
import textwrap

import pytest

from smallpert.data import load_aircraft, printed_tolerance, printed_value
from smallpert.linear.derivatives import longitudinal_derivatives
from smallpert.errors import DataError, ModelError, SmallpertError, UnitParseError
from smallpert.units import parse_quantity

GOOD = textwrap.dedent('''
    name = "Test aircraft"
    source = "made up for the tests"
    thrust_law = "constant_thrust"
    [geometry]
    S = "500 m**2"
    cbar = "8 m"
    b = "60 m"
    [conditions.1]
    altitude = "0 m"
    mach = 0.25
    weight = "2.5e6 N"
    Iyy = "4.4e7 kg*m**2"
    Ixx = "2e7 kg*m**2"
    Izz = "6e7 kg*m**2"
    Ixz = "-3e6 kg*m**2"
    [conditions.1.coefficients]
    CL = 1.1
    CD = 0.1
    CL_alpha = "5.7 1/rad"
    CD_alpha = "0.66 1/rad"
    CM_alpha = "-1.26 1/rad"
    CL_alphadot = "6.7 1/rad"
    CM_alphadot = "-3.2 1/rad"
    CL_q = "5.4 1/rad"
    CM_q = "-20.8 1/rad"
    CL_M = 0.0
    CD_M = 0.0
    CM_M = 0.0
    CL_de = "0.338 1/rad"
    CM_de = "-1.34 1/rad"
''')


def write(tmp_path, text, name="plane.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_b747_condition_2_in_si(b747):
    fc = b747.condition("2")
    assert fc.U0 == pytest.approx(85.07, abs=0.005)
    assert fc.m == pytest.approx(255753, abs=1)
    assert fc.Iyy == pytest.approx(4.38e7, rel=1e-3)
    assert fc.S == pytest.approx(510.97, abs=0.005)
    assert fc.cbar == pytest.approx(8.32, abs=0.005)
    assert fc.b == pytest.approx(59.64, abs=0.005)
    assert fc.coefficient("CL_alpha") == pytest.approx(5.70)
    assert fc.alpha_B == pytest.approx(math.radians(5.7))


def test_per_degree_is_converted_to_per_radian(tmp_path):
    text = GOOD.replace('CL_alpha = "5.7 1/rad"', 'CL_alpha = "0.1 1/deg"')
    fc = load_aircraft(write(tmp_path, text)).condition("1")
    assert fc.coefficient("CL_alpha") == pytest.approx(0.1 * 180 / math.pi)


def test_conditions_sorted_numerically(b747):
    assert b747.condition_ids == ["2", "5", "7", "9", "10"]


@pytest.mark.parametrize("old,new,field", [
    ('S = "500 m**2"', 'S = "500 m"', "geometry.S"),                        # wrong dimension
    ('cbar = "8 m"', 'cbar = "8 furlongz"', "geometry.cbar"),               # unit does not parse
    ('Iyy = "4.4e7 kg*m**2"', 'Iyy = "-4.4e7 kg*m**2"', "Iyy"),             # non-physical
    ('weight = "2.5e6 N"', 'weight = "-2.5e6 N"', "weight"),                # mass <= 0
    ('Ixz = "-3e6 kg*m**2"', 'Ixz = "-5e7 kg*m**2"', "Ixz"),                # Ixx*Izz <= Ixz^2
    ('CL = 1.1', 'CLL = 1.1', "coefficients.CLL"),                          # unknown coefficient
    ('mach = 0.25', 'mach = 0.25\nspeed = "85 m/s"', "speed"),             # unknown field
    ('altitude = "0 m"', 'altitude = 0', "altitude"),                       # bare number for a length
    ('mach = 0.25', 'mach = -0.25', "mach"),                                # non-physical Mach
    ('Iyy = "4.4e7 kg*m**2"\n', '', "Iyy"),                                 # missing required field
    ('Izz = "6e7 kg*m**2"\n', '', "Izz"),                                   # lateral inertias go together
    ('thrust_law = "constant_thrust"', 'thrust_law = "warp"', "thrust_law"),  # unknown enum
    ('CD = 0.1', 'CD = "0.1 m"', "coefficients.CD"),                        # coefficient with a unit
    ('altitude = "0 m"', 'altitude = "200 km"', "altitude"),                # outside the ISA range
    ('[geometry]', '[geometry]\nspan = "3 m"', "geometry.span"),            # unknown geometry field
])
def test_malformed_files_name_the_field(tmp_path, old, new, field):
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(DataError) as err:
        load_aircraft(path)
    msg = str(err.value)
    assert f"'{field}'" in msg, msg
    assert str(path) in msg
    assert err.value.field == field


def test_missing_coefficient_is_reported_when_needed(tmp_path):
    path = write(tmp_path, GOOD.replace('CM_q = "-20.8 1/rad"\n', ""))
    fc = load_aircraft(path).condition("1")  # loading is fine: not every use needs C_M_q
    with pytest.raises(DataError) as err:
        longitudinal_derivatives(fc)
    assert "coefficients.CM_q" in str(err.value) and "condition '1'" in str(err.value)


def test_unknown_condition(b747):
    with pytest.raises(DataError, match="unknown condition id '3'"):
        b747.condition(3)


def test_not_toml_and_missing_file(tmp_path):
    with pytest.raises(DataError, match="not valid TOML"):
        load_aircraft(write(tmp_path, "name = [unclosed"))
    with pytest.raises(DataError, match="no such aircraft file"):
        load_aircraft(tmp_path / "nothing.toml")


def test_supersonic_is_refused(tmp_path):
    with pytest.raises(DataError) as err:  # the file: the model is subsonic
        load_aircraft(write(tmp_path, GOOD.replace("mach = 0.25", "mach = 1.2")))
    assert err.value.field == "mach" and "below 1" in str(err.value)
    fc = load_aircraft(write(tmp_path, GOOD)).condition("1").with_values(mach=1.2)
    longitudinal_derivatives(fc)  # with the data's C_L_M any Mach number is fine
    with pytest.raises(ModelError, match="Mach = 1.2 >= 1"):
        longitudinal_derivatives(fc, compressibility="prandtl_glauert")


def test_no_eval_in_units(tmp_path):
    path = write(tmp_path, GOOD.replace('S = "500 m**2"', 'S = "__import__(\'os\').getcwd()"'))
    with pytest.raises(DataError, match="geometry.S"):
        load_aircraft(path)


@pytest.mark.parametrize("text, kind, si", [
    ("5500 ft**2", "area", 510.967), ("32.3e6 slug*ft**2", "inertia", 4.3793e7), ("0.1 1/deg", "per_angle", 5.7296),
    ("9.81 m/s**2", "acceleration", 9.81), ("5.7 deg", "angle", 0.099484), ("-2.23e6 slug ft^2", "inertia", -3.0235e6),
    ("3 (m/s)**2", "(m/s)**2", 3.0), ("1.5", "dimensionless", 1.5), (0.5, "angle", 0.5), ("0 ft", "length", 0.0),
])
def test_quantities_read(text, kind, si):
    assert parse_quantity(text, kind) == pytest.approx(si, rel=1e-4)


@pytest.mark.parametrize("text, kind, reason", [
    ("9**9**9 lbf", "force", "no arithmetic"),        # pint would evaluate it (for ever)
    ("2*3 ft", "length", "no arithmetic"),
    ("ft", "length", "a number followed by a unit"),
    ("nan ft", "length", "a number followed by a unit"),
    ("1e999 ft", "length", "not a finite number"),
    ("1e-200 lbf", "force", "plausible range"),
    ("1.7e308 slug*ft**2", "inertia", "not a finite number"),
    ("3 ft**9**9", "length", "no arithmetic"),
    ("3 furlongz", "length", "unknown unit"),
    ("3 ft", "mass", "cannot be converted"),
    ("3", "length", "has no unit"),
    (3.0, "length", "has no unit"),
    (True, "dimensionless", "boolean"),
    ([1, 2], "length", "got list"),
    ("x" * 5000, "length", "..."),
])
def test_quantities_refused(text, kind, reason):
    with pytest.raises(UnitParseError, match=re.escape(reason)):
        parse_quantity(text, kind)


def test_unit_errors_are_smallpert_errors():
    assert issubclass(UnitParseError, SmallpertError) and issubclass(UnitParseError, ValueError)


@pytest.mark.parametrize("text,value,tol", [("-0.0212", -0.0212, 5e-5), ("0,6255", 0.6255, 5e-5),
                                            ("391.13", 391.13, 5e-3), ("4.38e7", 4.38e7, 5e4), ("0", 0.0, 0.5)])
def test_printed_numbers(text, value, tol):
    assert printed_value(text) == pytest.approx(value)
    assert printed_tolerance(text) == pytest.approx(tol)


def test_matrix_zero_is_not_anything_below_half():
    from smallpert.course.compare import agrees
    assert agrees("0", 0.4)                    # a lone printed integer: half a unit
    assert not agrees("0", 0.1153, tol=5e-5)   # a "0" in a matrix printed to 4 decimals
    assert agrees("0", 2e-5, tol=5e-5)


def test_class_and_flight_phase(b747, tmp_path):
    assert b747.airplane_class == "III"
    assert [b747.condition(c).flight_phase for c in b747.condition_ids] == ["C", "B", "B", "B", "B"]
    with pytest.raises(DataError) as err:
        load_aircraft(write(tmp_path, GOOD.replace('thrust_law = "constant_thrust"',
                                                   'thrust_law = "constant_thrust"\nairplane_class = "V"')))
    assert err.value.field == "airplane_class"
    with pytest.raises(DataError) as err:
        load_aircraft(write(tmp_path, GOOD.replace('mach = 0.25', 'mach = 0.25\nflight_phase = "D"')))
    assert err.value.field == "flight_phase" and err.value.condition == "1"


def test_a_file_is_parsed_once_per_content(tmp_path):
    """load_aircraft hands out the same (immutable) object for an unchanged file, and a new
    one as soon as the content changes, even at the same size and in the same second."""
    from smallpert.paths import data_dir

    text = (data_dir() / "aircraft" / "navion.toml").read_text(encoding="utf-8")
    path = tmp_path / "navion.toml"
    path.write_text(text, encoding="utf-8")
    first = load_aircraft(path)
    assert load_aircraft(path) is first
    weight = re.search(r'^weight = "([0-9.]+) lbf"', text, re.M)
    assert weight, "the Navion file gives its weight in lbf"
    path.write_text(text.replace(weight.group(0), weight.group(0).replace(weight.group(1), "2851")), encoding="utf-8")
    second = load_aircraft(path)
    assert second is not first
    assert second.condition("1").m == pytest.approx(first.condition("1").m * 2851 / float(weight.group(1)))


def test_the_parse_cache_knows_where_the_data_folder_is(tmp_path, monkeypatch):
    """A file without [provenance] is accepted outside the data folder and refused inside it:
    the same content must not come back from the cache once the folder has moved onto it."""
    from smallpert.paths import data_dir

    text = (data_dir() / "aircraft" / "navion.toml").read_text(encoding="utf-8")
    path = tmp_path / "aircraft" / "plain.toml"
    path.parent.mkdir()
    path.write_text(text[:text.index("\n[provenance]\n")], encoding="utf-8")
    assert load_aircraft(path).name
    monkeypatch.setenv("SMALLPERT_DATA", str(tmp_path))
    with pytest.raises(DataError, match="provenance"):
        load_aircraft(path)


def test_customary_unit_factors_agree_with_pint():
    """smallpert.units' exact factors for the sources' feet and slugs, against pint's definitions."""
    from smallpert.units import FT, LBF, SLUG, SLUG_FT2, ureg

    assert FT == pytest.approx(ureg("ft").to("m").magnitude, rel=1e-15)
    assert LBF == pytest.approx(ureg("lbf").to("N").magnitude, rel=1e-14)
    assert SLUG == pytest.approx(ureg("slug").to("kg").magnitude, rel=1e-14)
    assert SLUG_FT2 == pytest.approx(ureg("slug*ft**2").to("kg*m**2").magnitude, rel=1e-14)
