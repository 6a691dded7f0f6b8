"""The import contract of smallpert (lib/.importlinter, checked by import-linter): the layers
hold, the printed forms do not import the derivations they check, and no import cycle is
left anywhere in the package (grimp, import-linter's graph, sees imports inside functions
too). The contract is shown able to fail: an upward import added to a copy breaks it."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

LIB = Path(__file__).resolve().parents[2] / "lib"
LINT = Path(sys.executable).with_name("lint-imports")


def lint(lib: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(lib)}
    return subprocess.run([str(LINT), "--no-cache", str(lib / ".importlinter")], cwd=lib, env=env,
                          capture_output=True, text=True)


def test_contract_is_kept():
    res = lint(LIB)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "0 broken" in res.stdout and "kept" in res.stdout


@pytest.fixture(scope="module")
def graph():
    import grimp

    return grimp.build_graph("smallpert", cache_dir=None)


def test_no_import_cycle(graph):
    cycles = [(a, b) for a in graph.modules for b in graph.find_modules_directly_imported_by(a)
              if graph.chain_exists(importer=b, imported=a)]
    assert not cycles, sorted(cycles)


def test_an_upward_import_breaks_the_contract(tmp_path):
    copy = tmp_path / "lib"
    shutil.copytree(LIB / "smallpert", copy / "smallpert", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(LIB / ".importlinter", copy / ".importlinter")
    modes = copy / "smallpert" / "linear" / "modes.py"
    modes.write_text(modes.read_text(encoding="utf-8") + "\n\ndef _up():\n    from . import analysis  # noqa\n",
                     encoding="utf-8")
    res = lint(copy)
    assert res.returncode == 1 and "smallpert.linear.modes -> smallpert.linear.analysis" in res.stdout, res.stdout


@pytest.mark.parametrize("module", ["smallpert.nonlinear.longitudinal", "smallpert.nonlinear.rigid_body_model", "smallpert.data.aircraft",
                                    "smallpert.data.variants", "smallpert.symbolic.printed",
                                    "smallpert.symbolic.modes_algebra"])
def test_the_three_former_cycles_are_gone(graph, module):
    for other in graph.find_modules_directly_imported_by(module):
        assert not graph.chain_exists(importer=other, imported=module), (module, other)
