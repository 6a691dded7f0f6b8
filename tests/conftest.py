"""Shared fixtures (the B747 data and the source's printed values), the one Hypothesis
profile of the suite, and the order in which the two test workers pick up files."""

import fnmatch
import os

import pytest
from hypothesis import HealthCheck, settings

from smallpert.data import load_aircraft, load_printed

# One Hypothesis profile for every run, loaded here so that it wins over the `ci` profile
# Hypothesis activates by itself when CI is set: derandomized (the same examples on every
# machine and every run), no example database (no state carried from run to run), and no
# timing-based verdicts (deadline, too_slow) on a loaded machine. `make test-explore` selects
# the "explore" profile instead (SMALLPERT_HYPOTHESIS=explore): fresh random examples and
# many more of them; whatever it finds becomes a fix or an explicit example.
_COMMON = dict(database=None, deadline=None, print_blob=True, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("smallpert", settings.get_profile("default"), derandomize=True, max_examples=30,
                          **_COMMON)
settings.register_profile("explore", settings.get_profile("default"), derandomize=False, max_examples=1000,
                          **_COMMON)
settings.load_profile(os.environ.get("SMALLPERT_HYPOTHESIS", "smallpert"))


@pytest.fixture(scope="session")
def b747():
    return load_aircraft("b747")


@pytest.fixture(scope="session")
def printed_b747():
    return load_printed("b747")


# Files that take seconds each (measured with --durations): every notebook runs all its cells,
# the symbolic and nonlinear-model tests derive and lambdify sympy models. The rest are short.
# (tests/test_build.py, the longest file, runs alone: make test-build.)
_LONG = ("*.ipynb",)
_MEDIUM = ("test_nonlinear.py", "test_symbolic_*.py", "test_flying_qualities.py")


def _cost_rank(item) -> int:
    name = item.path.name
    for rank, patterns in enumerate((_LONG, _MEDIUM)):
        if any(fnmatch.fnmatch(name, p) for p in patterns):
            return rank
    return 2


def pytest_collection_modifyitems(config, items):
    """Long files first, then medium ones, so that the two workers (`--dist loadfile
    --no-loadscope-reorder`) end together on short unit-test files instead of one worker
    running a long file alone at the end. The sort is stable: the order within a file is kept."""
    items.sort(key=_cost_rank)


def pytest_configure(config):
    config.addinivalue_line("markers", "grading: runs homework notebooks in sandboxes (tests/test_grading.py); "
                            "time them alone with -m grading")
