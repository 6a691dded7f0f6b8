"""Chapter 16.8A: NASA CR-2144's own derivatives reproduce its published modes; the comparison table."""

import csv

import numpy as np
import pytest

from smallpert.course import cr2144
from smallpert.data import load_printed, printed_tolerance
from smallpert.errors import DataError
from smallpert.units import SLUG_FT2
from smallpert.paths import project_root

@pytest.mark.parametrize("cid", cr2144.CONDITIONS)
def test_report_derivatives_reproduce_its_published_modes_within_rounding(cid):
    """Each published mode quantity (Tables IX-5, IX-9) equals the one the report's printed
    derivatives give, to within what the rounding of those derivatives and of the published
    value allows; the quantities of cr2144.BEYOND_ROUNDING really lie outside (the list, which
    chapter 16.8A prints, is not slack)."""
    pub, own, bound = cr2144.published(cid), cr2144.report_modes(cid), cr2144.rounding_bound(cid)
    assert set(pub) == set(own) == set(bound)
    for q in pub:
        within = abs(own[q] - pub[q]) <= bound[q]
        assert within != ((cid, q) in cr2144.BEYOND_ROUNDING), (cid, q, own[q], pub[q], bound[q])


@pytest.mark.parametrize("cid", cr2144.CONDITIONS)
def test_rounding_bound_is_reached_at_the_worst_corner(cid):
    """The first-order bound against the thing it bounds: every printed input moved at once by
    its rounding, each in the direction that moves the quantity the same way, changes each
    mode quantity by the bound's input part to within second-order terms (here 0.95-1.13 of
    it; 0.8-1.25 allowed). A bound too small or too large fails."""
    raw, inputs = load_printed(cr2144.FILE), cr2144.report_inputs(cid)
    own, bound = cr2144.modes_from_inputs(inputs), cr2144.rounding_bound(cid)
    steps = {(t, k): printed_tolerance(raw[t][cid][k]) for t, values in inputs.items() for k in values}
    single = {tk: cr2144.modes_from_inputs({**inputs, tk[0]: {**inputs[tk[0]], tk[1]: inputs[tk[0]][tk[1]] + step}})
              for tk, step in steps.items()}
    for q in own:
        corner = {t: dict(values) for t, values in inputs.items()}
        for (t, k), step in steps.items():
            corner[t][k] += np.sign(single[t, k][q] - own[q]) * step
        change = abs(cr2144.modes_from_inputs(corner)[q] - own[q])
        first_order = bound[q] - printed_tolerance(raw["modes"][cid][q])
        assert 0.8 * first_order <= change <= 1.25 * first_order, (cid, q, change, first_order)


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
