"""Chapter 16.8A: NASA CR-2144's own derivatives reproduce its published modes; the comparison table."""

import csv

import pytest

from smallpert import cr2144
from smallpert.errors import DataError
from smallpert.paths import project_root

KEYS = ("short_period_omega", "short_period_zeta", "phugoid_omega", "dutch_roll_omega",
        "dutch_roll_zeta", "roll_inv_T", "spiral_inv_T")


@pytest.mark.parametrize("cid", cr2144.CONDITIONS)
def test_report_derivatives_reproduce_its_published_modes(cid):
    pub, own = cr2144.published(cid), cr2144.report_modes(cid)
    for k in KEYS:
        tol = 0.045 if k == "phugoid_omega" else 0.02
        assert own[k] == pytest.approx(pub[k], rel=tol), (cid, k)
    assert own["phugoid_zeta"] == pytest.approx(pub["phugoid_zeta"], rel=0.10)


def test_zwdot_sign_matters():
    """With the source's sign of Z_wdot the report's own short period would move: the check bites."""
    A = cr2144.report_longitudinal("2")
    assert A[1, 1] == pytest.approx(-0.613 / (1 - 0.0338))


def test_stability_axis_inertia_of_the_report_equals_the_source():
    from smallpert.data import load_aircraft
    fc = load_aircraft("b747").conditions["9"]
    ixz = cr2144.lateral_in_stability_axes("9")["Ixz_stability"] * 14.5939 * 0.3048**2
    assert ixz == pytest.approx(fc.Ixz, rel=2e-3)


def test_unknown_condition_is_a_data_error():
    with pytest.raises(DataError, match="condition '4'"):
        cr2144.published("4")


def test_modes_table_explains_every_difference_over_5_percent():
    # the committed table (the suite's SMALLPERT_BOOK_DIR is nbval's scratch folder, which
    # holds it only once a worker has run the 16.8A notebook)
    path = project_root() / "book" / "tables" / "16-8a-validation-cr2144" / "cr2144-modes.csv"
    rows = list(csv.DictReader(path.open(encoding="utf-8")))
    assert {r["condition"] for r in rows} == set(cr2144.CONDITIONS)
    assert {r["quantity"] for r in rows} <= {"omega_n", "zeta", "one_over_T"}
    for r in rows:
        d = r["difference_percent"]
        if d == "" or abs(float(d)) > 5:
            assert r["explanation"] and r["explanation"] != "within 5 %", r
