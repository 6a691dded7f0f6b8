"""smallpert.paths finds the project folder by what it holds (lib/smallpert/), not
by counting folders up from the package: an installed copy of the package, away from any
project, finds it from the current folder or SMALLPERT_PROJECT, else fails saying so."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from smallpert.errors import ProjectNotFoundError, SmallpertError
from smallpert.paths import data_dir, project_root

ROOT = Path(__file__).resolve().parents[2]


def fake_project(folder: Path) -> Path:
    (folder / "lib" / "smallpert").mkdir(parents=True)
    return folder


def test_the_checkout_is_found():
    assert project_root() == ROOT
    assert data_dir() == ROOT / "data"


def test_the_variable_names_the_project(tmp_path, monkeypatch):
    other = fake_project(tmp_path / "p")
    monkeypatch.setenv("SMALLPERT_PROJECT", str(other))
    assert project_root() == other.resolve() and data_dir() == other.resolve() / "data"


def test_a_variable_naming_no_project_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("SMALLPERT_PROJECT", str(tmp_path))
    with pytest.raises(ProjectNotFoundError, match="SMALLPERT_PROJECT=.*lib/smallpert/") as e:
        project_root()
    assert isinstance(e.value, SmallpertError)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A copy of the package in a site folder outside any project (as pip installs it)."""
    site = tmp_path_factory.mktemp("site")
    shutil.copytree(ROOT / "lib" / "smallpert", site / "smallpert", ignore=shutil.ignore_patterns("__pycache__"))
    return site


def root_seen_by(installed: Path, cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "SMALLPERT_PROJECT"}
    env["PYTHONPATH"] = str(installed)
    code = ("import smallpert, smallpert.paths as p\n"
            f"assert smallpert.__file__.startswith({str(installed)!r}), smallpert.__file__\n"
            "print(p.project_root())")
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, env=env, capture_output=True, text=True)


def test_an_installed_package_finds_the_project_it_is_run_in(installed, tmp_path):
    project = fake_project(tmp_path / "course")
    (project / "chapters").mkdir()
    r = root_seen_by(installed, project / "chapters")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == str(project.resolve())


def test_an_installed_package_outside_a_project_says_where_it_looked(installed, tmp_path):
    r = root_seen_by(installed, tmp_path)
    assert r.returncode != 0
    assert "ProjectNotFoundError" in r.stderr and str(tmp_path.resolve()) in r.stderr
    assert "SMALLPERT_PROJECT" in r.stderr
