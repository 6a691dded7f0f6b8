"""Homework 16.1-16.8 (issue 9): the solutions score full marks for several variants, the
release scores zero, each classic mistake fails the test meant for it with a message that
names it, and the build is byte-identical.

The solutions run here in-process (the masters' code cells, test cells left out); the
tests then run on their answers exactly as ``make grade`` runs them on exported data.
"""

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import jupytext
import numpy as np
import pytest

from smallpert.course import homework
from smallpert.course.homework import ANSWERS, EXERCISES, Checker, CheckFailure, variant_index

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import grade  # noqa: E402

pytestmark = pytest.mark.grading


def ids_for(ex, wanted=(1, 2)):
    """Student ids whose variants are ``wanted`` (by the documented rule)."""
    out, k = {}, 0
    while len(out) < len(wanted):
        sid = f"s{k:05d}"
        v = variant_index(ex, sid)
        if v in wanted and v not in out:
            out[v] = sid
        k += 1
    return [out[v] for v in wanted]


_CACHE = {}


def solve(ex, sid=""):
    """Run the master's code cells (not the tests) with STUDENT_ID = sid; return the answers."""
    if (ex, sid) not in _CACHE:
        import matplotlib

        matplotlib.use("Agg")
        nb = jupytext.read(ROOT / "chapters" / "homework" / f"{ex}.md")
        ns = {}
        for cell in nb.cells:
            if cell.cell_type != "code" or "test" in cell.metadata.get("tags", []):
                continue
            src = cell.source.replace('STUDENT_ID = ""', f"STUDENT_ID = {sid!r}")
            exec(compile(src, f"<{ex}>", "exec"), ns)
        _CACHE[ex, sid] = {n: np.asarray(ns[n]) for n in ANSWERS[ex] if n in ns and ns[n] is not Ellipsis}
    return dict(_CACHE[ex, sid])


def spec(ex):
    return json.loads((ROOT / "book" / "homework" / "autograder" / f"{ex}.json").read_text())


def score(ex, sid, answers):
    return {r["test"]: r for r in grade.run_tests(spec(ex), sid, answers)}


def test_variant_rule():
    assert all(variant_index(ex, "") == 0 and variant_index(ex, "Default") == 0 for ex in EXERCISES)
    assert variant_index("ex16-1", " S123 ") == variant_index("ex16-1", "s123")  # stripped, case-blind
    seen = {variant_index("ex16-1", f"s{k}") for k in range(50)}
    assert seen == {1, 2, 3}  # every non-default variant is handed out
    assert homework.variant("ex16-1")["condition"] == "2" and homework.variant("ex16-1")["static_margin"] == 0.22


@pytest.mark.parametrize("ex", EXERCISES)
def test_solutions_full_marks_three_variants(ex):
    for sid in ["", *ids_for(ex)]:
        rows = score(ex, sid, solve(ex, sid))
        lost = {t: r["message"] for t, r in rows.items() if r["points"] != r["max_points"]}
        assert not lost, (ex, sid, lost)
        assert sum(r["max_points"] for r in rows.values()) > 0


def test_variants_give_different_numbers():
    a, b = solve("ex16-1", ""), solve("ex16-1", ids_for("ex16-1")[0])
    assert not np.allclose(a["zeta_sp"], b["zeta_sp"], rtol=1e-3)


@pytest.mark.parametrize("ex", EXERCISES)
def test_release_scores_zero(ex):
    rows = score(ex, "", {})
    assert all(r["points"] == 0 for r in rows.values())
    assert all("not answered yet" in r["message"] for r in rows.values())


def test_release_graded_without_running(tmp_path):
    """The untouched release is recognised (fingerprint) and graded zero, without crashing."""
    out = tmp_path / "z.csv"
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "grade.py"), str(ROOT / "book" / "homework" / "student"),
                        str(out), "--unsafe"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    lines = out.read_text().splitlines()
    assert lines[0] == "notebook,exercise,student_id,variant,test,points,max_points,status"
    rows = [line.split(",") for line in lines[1:]]
    assert {row[1] for row in rows} == set(EXERCISES)
    assert all(float(row[5]) == 0 for row in rows)
    assert "submitted unmodified" in (tmp_path / "z-feedback" / "ex16-1.txt").read_text()


def failing(ex, answers):
    rows = score(ex, "", answers)
    return {t: r["message"] for t, r in rows.items() if r["points"] < r["max_points"]}


def test_mistake_zeta_sign_lost():
    a = solve("ex16-1")
    z, wn = float(a["zeta_unstable"]), float(a["omega_n_unstable"])
    a["zeta_unstable"] = np.asarray(abs(z))  # the listing: sqrt(1/(1+(omega/sigma)^2))
    assert z < 0
    bad = failing("ex16-1", a)
    assert set(bad) == {"unstable pair"}
    assert "sign is lost" in bad["unstable pair"] and "zeta_unstable" in bad["unstable pair"]
    a["zeta_unstable"], a["omega_n_unstable"] = np.asarray(z), np.asarray(-wn)  # the listing's -sigma/zeta
    assert "sign is lost" in failing("ex16-1", a)["unstable pair"]


def test_mistake_mode_by_lapack_order():
    a = solve("ex16-4")
    for q in ("zeta", "omega_n", "T", "t_half"):
        a[f"{q}_sp"], a[f"{q}_ph"] = a[f"{q}_ph"], a[f"{q}_sp"]
    bad = failing("ex16-4", a)
    assert set(bad) == {"short period", "phugoid"}
    assert all("LAPACK" in m for m in bad.values())


def test_mistake_left_eigenvector():
    a = solve("ex16-1")
    refs, wrong, _ = homework.reference("ex16-1")
    a["chi_sp"] = wrong["chi_sp"]["left"]
    a["phase_sp_deg"] = np.degrees(np.angle(a["chi_sp"]))
    bad = failing("ex16-1", a)
    assert set(bad) == {"phasors"}
    assert "left eigenvector" in bad["phasors"]


def test_mistake_degrees_for_radians():
    a = solve("ex16-3")
    for name in ("peak_alpha_deg", "peak_q_deg_s", "theta_15_deg"):
        a[name] = np.radians(a[name])  # np.degrees forgotten
    bad = failing("ex16-3", a)
    assert set(bad) == {"peaks"} and "radians" in bad["peaks"]
    a = solve("ex16-3")
    a["delta_e"], a["x"] = np.degrees(a["delta_e"]), np.degrees(1.0) * a["x"]  # break points not converted
    bad = failing("ex16-3", a)
    assert "elevator law and response" in bad and "degrees" in bad["elevator law and response"]


def test_mistake_modal_start_from_other_mode():
    a = solve("ex16-2")
    a["x0_sp"] = a["x0_ph"]
    bad = failing("ex16-2", a)
    assert "modal initial conditions" in bad and "LAPACK" in bad["modal initial conditions"]


def test_messages_name_quantity_tolerance_and_value():
    check = Checker("ex16-1")
    with pytest.raises(CheckFailure) as err:
        check("omega_n_sp", 1.5)
    msg = str(err.value)
    assert msg.startswith("omega_n_sp:") and "found 1.5" in msg and "relative tolerance 0.001" in msg
    ref = homework.reference("ex16-1")[0]["omega_n_sp"]
    assert f"{ref:.4f}" not in msg  # never the answer
    with pytest.raises(CheckFailure, match="expected shape"):
        check("A_lon", np.zeros(3))
    with pytest.raises(CheckFailure, match="NaN"):
        check("zeta_sp", math.nan)


def test_build_byte_identical_and_incremental(tmp_path):
    """One exercise rebuilt into a scratch folder equals the committed files; a second run
    is a no-op."""
    cmd = [sys.executable, str(ROOT / "tools" / "homework.py"), "ex16-6", "--out", str(tmp_path)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    for kind, ext in (("student", "ipynb"), ("solutions", "ipynb"), ("autograder", "json")):
        assert (tmp_path / kind / f"ex16-6.{ext}").read_bytes() == \
            (ROOT / "book" / "homework" / kind / f"ex16-6.{ext}").read_bytes(), kind
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert "up to date" in again.stdout


def test_release_has_no_solutions():
    for ex in EXERCISES:
        text = (ROOT / "book" / "homework" / "student" / f"{ex}.ipynb").read_text()
        assert "BEGIN SOLUTION" not in text and "HIDDEN TESTS" not in text
        assert "= ..." in text and re.search(r"check(\.\w+)?\(", text)
