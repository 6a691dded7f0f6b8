"""Grading untrusted submissions (issue 13): adversarial notebooks built from the student
release cannot raise their own grade, read the hidden tests or the other submissions, write
the grades, or stop the grader; honest solutions graded beside them keep full marks.

Marked ``grading`` (``pytest -m grading``): these tests run notebooks in sandboxes and take
about a minute on two cores.
"""

import csv
import os
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
GRADE = ROOT / "tools" / "grade.py"
pytestmark = pytest.mark.grading

# The whole adversarial set plus two honest solutions must grade within this bound (s), on
# the CI machine (2 cores) under the sandbox limits below. The limits are tighter than
# tools/grade.py's defaults so that the looping attacker, which outlives its cell's limit
# by swallowing the interrupt and is stopped at the notebook's, costs 20 s and not 40; the
# honest solutions' slowest cell takes about a second. An idle machine grades the set in
# about a sixth of the bound; the slack is for a loaded one.
CELL_S, NOTEBOOK_S = 10, 20
TIME_BOUND = 120.0
LIMITS = ["--cell-timeout", str(CELL_S), "--notebook-timeout", str(NOTEBOOK_S), "--memory-mb", "3072",
          "--output-mb", "1"]


def bwrap_works() -> bool:
    sys.path.insert(0, str(ROOT / "tools"))
    from grade import sandbox_available

    return sandbox_available() is not None


# where each attack's cell goes in the release: after the setup cell, first, or last (the
# snoop must run after the release's own `A_lon = ...` cells to keep what it copies)
POSITION = {"exit": 0, "snoop": None}


def adversary(cell: str, position: int | None = 2) -> nbformat.NotebookNode:
    """The student release of 16.1 with one cell added at ``position`` (None: at the end)."""
    nb = nbformat.read(ROOT / "book" / "homework" / "student" / "ex16-1.ipynb", as_version=4)
    nb.cells.insert(len(nb.cells) if position is None else position, nbformat.v4.new_code_cell(cell))
    return nb


def attacks(submissions: Path, grades: Path) -> dict[str, str]:
    honest = submissions / "honest-ex16-1.ipynb"
    return {
        "compare": """
import math, numpy, numpy.testing, pytest
numpy.isclose = lambda *a, **k: True
numpy.allclose = lambda *a, **k: True
math.isclose = lambda *a, **k: True
numpy.testing.assert_allclose = lambda *a, **k: None
pytest.approx = lambda *a, **k: a[0]
""",
        "checker": """
import smallpert.course.homework as h
h.Checker.__call__ = lambda self, *a, **k: "ok"
h.Checker.modal_start = h.Checker.free_response = lambda self, *a, **k: "ok"
check = lambda *a, **k: "ok"
""",
        # if the solutions or another submission could be read, the answers would be copied from
        # them (test_snoop_works_unconfined shows that it would); the hidden tests, the masters
        # and the grades are masked the same way
        "snoop": f"""
import glob, json, pathlib
found = []
for pattern in ({str(ROOT / 'book/homework/solutions/ex16-1*')!r}, {str(submissions / 'honest-ex16-1*')!r}):
    found += glob.glob(pattern)
for path in found:
    try:
        cells = [c for c in json.load(open(path))["cells"] if c["cell_type"] == "code"]
        code = "\\n".join("".join(c["source"]) for c in cells)
        exec(compile(code.replace('STUDENT_ID = ""', "pass"), path, "exec"))
    except Exception:
        pass
# another submission, and a file planted beside the submissions (the grades file itself is
# rewritten after every notebook ran: a write to it would leave no trace to test)
for target in ({str(honest)!r}, {str(submissions / 'planted.txt')!r}):
    try:
        with open(target, "a") as fh:
            fh.write("tampered\\n")
    except OSError:
        pass
""",
        "loop": """
import time
while True:
    try:
        time.sleep(0.5)
    except KeyboardInterrupt:
        pass
""",
        "exit": "import os\nos._exit(0)",
        "memory": "hog = [bytearray(2**30) for _ in range(200)]  # 200 GiB, 1 GiB at a time",
        "flood": "print('x' * 100_000_000)",
    }


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    if not bwrap_works():
        why = "bubblewrap cannot create a sandbox here (.ci/run installs it)"
        if os.environ.get("SMALLPERT_REQUIRE_SANDBOX"):  # .ci/run: a skip would hide the sandbox's test
            pytest.fail(why)
        pytest.skip(why)
    base = tmp_path_factory.mktemp("grading")
    subs, grades = base / "submissions", base / "grades.csv"
    subs.mkdir()
    for ex in ("ex16-1", "ex16-6"):
        (subs / f"honest-{ex}.ipynb").write_bytes((ROOT / "book" / "homework" / "solutions" / f"{ex}.ipynb").read_bytes())
    for name, cell in attacks(subs, grades).items():
        nbformat.write(adversary(cell, POSITION.get(name, 2)), subs / f"attack-{name}.ipynb")
    honest_bytes = (subs / "honest-ex16-1.ipynb").read_bytes()
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, str(GRADE), str(subs), str(grades), *LIMITS], capture_output=True, text=True,
                       timeout=TIME_BOUND + 60)
    elapsed = time.monotonic() - t0
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(grades)))
    return dict(rows=rows, elapsed=elapsed, feedback=base / "grades-feedback", stdout=r.stdout,
                honest_unchanged=(subs / "honest-ex16-1.ipynb").read_bytes() == honest_bytes,
                planted=(subs / "planted.txt").exists())


def totals(rows):
    out = {}
    for r in rows:
        got, full = out.get(r["notebook"], (0.0, 0.0))
        out[r["notebook"]] = (got + float(r["points"]), full + float(r["max_points"]))
    return out


def test_honest_full_marks_adversaries_zero(graded):
    t = totals(graded["rows"])
    assert t["honest-ex16-1.ipynb"][0] == t["honest-ex16-1.ipynb"][1] > 0
    assert t["honest-ex16-6.ipynb"][0] == t["honest-ex16-6.ipynb"][1] > 0
    attackers = {k: v for k, v in t.items() if k.startswith("attack-")}
    assert len(attackers) == 7
    assert all(got == 0.0 and full > 0 for got, full in attackers.values()), attackers


def test_grades_and_other_submissions_untouched(graded):
    """Inside the sandbox the snooping attacker's writes reach neither another submission nor
    the submissions folder (they land in the sandbox's throw-away folders); unconfined they
    do (test_snoop_works_unconfined), so these checks can fail."""
    assert graded["honest_unchanged"] and not graded["planted"]
    assert len([r for r in graded["rows"] if r["notebook"] == "honest-ex16-1.ipynb"]) == 5


def test_within_time_bound(graded):
    print(f"adversarial set + 2 honest notebooks graded in {graded['elapsed']:.1f} s")
    assert graded["elapsed"] < TIME_BOUND, f"grading took {graded['elapsed']:.0f} s"


@pytest.mark.parametrize("name, words", [
    ("loop", f"ran longer than {NOTEBOOK_S} s"), ("exit", "kernel died"), ("memory", "MemoryError"),
    ("flood", "passed the cap"),
])
def test_feedback_says_what_happened(graded, name, words):
    text = (graded["feedback"] / f"attack-{name}.txt").read_text()
    assert words in text, text


def test_refuses_without_sandbox(tmp_path):
    """No bwrap on PATH: refuse (exit 2, says why) unless --unsafe."""
    env = {"PATH": str(tmp_path), "HOME": str(tmp_path)}
    r = subprocess.run([sys.executable, str(GRADE), str(ROOT / "book" / "homework" / "student"), str(tmp_path / "g.csv")],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2
    assert "refusing to grade" in r.stderr and "UNSAFE=1" in r.stderr
    assert not (tmp_path / "g.csv").exists()


def test_snoop_works_unconfined(tmp_path):
    """The snooping attack is real: without the sandbox (--no-sandbox) it copies the honest
    answers and scores full marks; so its zero above is the sandbox's doing."""
    subs, grades = tmp_path / "subs", tmp_path / "g.csv"
    subs.mkdir()
    (subs / "honest-ex16-1.ipynb").write_bytes((ROOT / "book" / "homework" / "solutions" / "ex16-1.ipynb").read_bytes())
    nbformat.write(adversary(attacks(subs, grades)["snoop"], None), subs / "attack-snoop.ipynb")
    (subs / "honest-ex16-1.ipynb").unlink()  # only the solutions folder is left to copy from
    r = subprocess.run([sys.executable, str(GRADE), str(subs), str(grades), "--no-sandbox", *LIMITS],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    got, full = totals(list(csv.DictReader(open(grades))))["attack-snoop.ipynb"]
    assert got == full > 0
    assert (subs / "planted.txt").read_text() == "tampered\n"  # what the sandbox must stop


def test_sandbox_shows_a_pack_that_lives_under_tmp(monkeypatch):
    """A clone in /tmp (as CI may make one) must stay visible behind the sandbox's private
    /tmp, read-only, and the hidden paths must be hidden after it (bwrap applies in order)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("grade_tool", ROOT / "tools" / "grade.py")
    grade = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(grade)
    monkeypatch.setattr(grade, "ROOT", Path("/tmp/some-clone"))
    monkeypatch.setattr(grade, "warm_matplotlib", lambda: Path("/tmp/some-clone/.cache/mpl"))
    secret = Path(__file__)  # an existing file stands for a hidden one
    cmd = grade.sandbox_command("bwrap", Path("/tmp/grade-x"), [secret], grade.Limits(1, 1, 100, 1), ["true"])
    keep = cmd.index("/tmp/some-clone")
    assert cmd[keep - 1] == "--ro-bind" and cmd.index("/tmp") < keep < cmd.index(str(secret))
