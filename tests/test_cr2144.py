"""Chapter 16.8A: NASA CR-2144's own derivatives reproduce its published modes; the comparison table."""

import csv

import numpy as np
import pytest

from smallpert import cr2144
from smallpert.data import load_printed, printed_tolerance
from smallpert.errors import DataError
from smallpert.units import SLUG_FT2
from smallpert.paths import project_root

# The published modes the report's own printed derivatives do NOT reproduce within their
# rounding (beyond the first-order bound below): the report computed its modes from its
# simulator model (Boeing D6-30643), not from these three-figure derivatives. 9 % of the
# phugoid damping at condition 2 is the largest such gap.
BEYOND_ROUNDING = {("2", "phugoid_zeta"), ("5", "phugoid_zeta"), ("9", "phugoid_zeta"), ("7", "short_period_zeta")}


@pytest.mark.parametrize("cid", cr2144.CONDITIONS)
def test_report_derivatives_reproduce_its_published_modes_within_rounding(cid):
    """Each published mode quantity (Tables IX-5, IX-9) equals the one the report's printed
    derivatives give, to within what the rounding of those derivatives and of the published
    value allows; the quantities of BEYOND_ROUNDING really lie outside (the list is not slack)."""
    pub, own, bound = cr2144.published(cid), cr2144.report_modes(cid), cr2144.rounding_bound(cid)
    assert set(pub) == set(own) == set(bound)
    for q in pub:
        within = abs(own[q] - pub[q]) <= bound[q]
        assert within != ((cid, q) in BEYOND_ROUNDING), (cid, q, own[q], pub[q], bound[q])


@pytest.mark.parametrize("cid", ["2", "7"])
def test_rounding_bound_covers_random_roundings(cid):
    """The first-order bound against the thing it bounds: the report's printed inputs moved at
    random within their rounding (fixed seed) never move a mode quantity by more than the
    bound (less the published value's own rounding), give or take 10 % for second-order terms."""
    raw, rng = load_printed(cr2144.FILE), np.random.default_rng(7)
    own, bound = cr2144.report_modes(cid), cr2144.rounding_bound(cid)
    block = cr2144._block
    for _ in range(40):
        def moved(table, c):
            values = block(table, c)
            if table == "modes" or c != cid:
                return values
            return {k: v + rng.uniform(-1, 1) * printed_tolerance(raw[table][c][k]) for k, v in values.items()}
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(cr2144, "_block", moved)
            sample = cr2144.report_modes(cid)
        for q in own:
            inputs_only = bound[q] - printed_tolerance(raw["modes"][cid][q])
            assert abs(sample[q] - own[q]) <= 1.1 * inputs_only, (cid, q)


def test_zwdot_sign_matters():
    """With the source's sign of Z_wdot the report's own short period would move: the check bites."""
    A = cr2144.report_longitudinal("2")
    assert A[1, 1] == pytest.approx(-0.613 / (1 - 0.0338))


def test_stability_axis_inertia_of_the_report_equals_the_source():
    from smallpert.data import load_aircraft
    fc = load_aircraft("b747").conditions["9"]
    ixz = cr2144.lateral_in_stability_axes("9")["Ixz_stability"] * SLUG_FT2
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
