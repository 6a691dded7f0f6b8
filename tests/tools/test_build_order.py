"""tools/build.py: a page that shows what other chapters published (an instructors' checks
page reading their tables through smallpert.course.book.published_table) runs after those chapters,
and again whenever a table it read has changed. In-process, with the kernels replaced by a
stand-in that publishes what a chapter would: the order and the staleness are the build's own
decisions, tested without starting a kernel."""

import hashlib
import json
from pathlib import Path

import pytest

from tools import build as b
from tools.project import Project

ROOT = Path(__file__).resolve().parents[2]


def sha256(path: Path) -> str:  # the build's file hash, written out independently
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture
def project(tmp_path):
    for name in ("matplotlibrc", "environment.txt"):
        (tmp_path / name).write_text((ROOT / name).read_text())
    (tmp_path / "tools").mkdir()
    for tool in ("__init__.py", "project.py", "build.py", "kernel_state.py"):
        (tmp_path / "tools" / tool).write_text((ROOT / "tools" / tool).read_text())
    (tmp_path / "chapters").mkdir()
    for name in ("a", "instructors-x"):
        (tmp_path / "chapters" / f"{name}.md").write_text(f"# {name}\n")
    return Project(tmp_path)


def _publish(p: Project, name, table_text):
    """What executing chapter ``name`` leaves: its notebook, a table for 'a', and its state entry
    (the page's inputs include the table it read, hashed as it was read)."""
    p.notebooks.mkdir(parents=True, exist_ok=True)
    (p.notebooks / f"{name}.ipynb").write_text("{}")
    inputs = {f"chapters/{name}.md": sha256(p.chapters / f"{name}.md")}
    for f in b.COMMON_INPUTS:
        inputs[f] = sha256(p.root / f)
    if name == "a":
        t = p.book / "tables" / "a" / "t.md"
        t.parent.mkdir(parents=True, exist_ok=True)
        t.write_text(table_text)
    else:
        inputs["book/tables/a/t.md"] = sha256(p.book / "tables" / "a" / "t.md")
    state = b.load_state(p)
    state[name] = {"inputs": inputs, "outputs": b.outputs_digest(p.book, name)}
    b.save_state(p, state)


def test_page_runs_after_the_chapters_it_shows_and_when_their_tables_change(project, monkeypatch):
    p = project
    calls = []
    table = {"text": "| v1 |\n"}

    def fake_execute(proj, names, state, hashes, jobs, fresh):
        assert proj == p
        calls.append(list(names))
        for n in names:
            _publish(p, n, table["text"])
            state.update(b.load_state(p))
        return 0

    monkeypatch.setattr(b, "execute", fake_execute)
    args = ["--root", str(p.root)]
    assert b.main(args) == 0
    assert calls == [["a"], ["instructors-x"]]  # a fresh tree: the page after the chapter
    calls.clear()
    assert b.main(args) == 0 and calls == []  # nothing changed: nothing runs
    # the chapter changes and publishes another table: the page follows, after it
    (p.chapters / "a.md").write_text("# a, edited\n")
    table["text"] = "| v2 |\n"
    assert b.main(args) == 0
    assert calls == [["a"], ["instructors-x"]]
    calls.clear()
    # the chapter changes but publishes the same table: the page is not run again
    (p.chapters / "a.md").write_text("# a, edited twice\n")
    assert b.main(args) == 0
    assert calls == [["a"]]
    state = json.loads(p.state.read_text())
    assert state["instructors-x"]["inputs"]["book/tables/a/t.md"] == sha256(p.book / "tables" / "a" / "t.md")


def test_shows_outputs():
    assert b.shows_outputs("instructors-checks", {})
    assert b.shows_outputs("p", {"p": {"inputs": {"book/tables/a/t.md": "h"}}})
    assert not b.shows_outputs("16-7-longitudinal-dynamics", {"16-7-longitudinal-dynamics": {"inputs": {"lib/x.py": "h"}}})
