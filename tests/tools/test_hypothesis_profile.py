"""The suite's one Hypothesis profile (tests/conftest.py) is active in every run, CI or not."""

import os
import subprocess
import sys
from pathlib import Path

from hypothesis import settings

CONFTEST = Path(__file__).resolve().parents[1] / "conftest.py"


def test_this_run_uses_the_suite_profile():
    expected = os.environ.get("SMALLPERT_HYPOTHESIS", "smallpert")
    assert settings.get_current_profile_name() == expected
    current = settings.get_profile(expected)
    assert current.database is None and current.deadline is None
    assert current.derandomize == (expected == "smallpert")


def test_ci_variable_cannot_switch_profiles():
    """Hypothesis loads its own `ci` profile at import when CI is set; the conftest must win."""
    code = ("import runpy, hypothesis\n"
            "assert hypothesis.settings.get_current_profile_name() == 'ci'\n"
            f"runpy.run_path({str(CONFTEST)!r})\n"
            "s = hypothesis.settings.default\n"
            "print(hypothesis.settings.get_current_profile_name(), s.derandomize, s.database, s.max_examples)\n")
    env = {k: v for k, v in os.environ.items() if k != "SMALLPERT_HYPOTHESIS"}
    env["CI"] = "true"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    assert out.split() == ["smallpert", "True", "None", str(settings.get_profile("smallpert").max_examples)]
