"""tools/build.py: a page that shows what other chapters published (an instructors' checks
page reading their tables through smallpert.course.book.published_table) runs after those chapters,
and again whenever a table it read has changed. In-process, with the kernels replaced by a
stand-in that publishes what a chapter would: the order and the staleness are the build's own
decisions, tested without starting a kernel."""

import hashlib
import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def build(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "tools"))
    import build as b

    for name in ("matplotlibrc", "environment.txt"):
        (tmp_path / name).write_text((ROOT / name).read_text())
    (tmp_path / "tools").mkdir()
    for tool in ("build.py", "kernel_state.py"):
        (tmp_path / "tools" / tool).write_text((ROOT / "tools" / tool).read_text())
    (tmp_path / "chapters").mkdir()
    for name in ("a", "instructors-x"):
        (tmp_path / "chapters" / f"{name}.md").write_text(f"# {name}\n")
    b.set_root(tmp_path)
    yield b
    b.set_root(ROOT)
    sys.modules.pop("build", None)


def _publish(b, name, table_text):
    """What executing chapter ``name`` leaves: its notebook, a table for 'a', and its state entry
    (the page's inputs include the table it read, hashed as it was read)."""
    (b.NOTEBOOKS).mkdir(parents=True, exist_ok=True)
    (b.NOTEBOOKS / f"{name}.ipynb").write_text("{}")
    inputs = {f"chapters/{name}.md": hashlib.sha256((b.CHAPTERS / f"{name}.md").read_bytes()).hexdigest()}
    for f in b.COMMON_INPUTS:
        inputs[f] = b.sha256(b.ROOT / f)
    if name == "a":
        t = b.BOOK / "tables" / "a" / "t.md"
        t.parent.mkdir(parents=True, exist_ok=True)
        t.write_text(table_text)
    else:
        inputs["book/tables/a/t.md"] = b.sha256(b.BOOK / "tables" / "a" / "t.md")
    state = b.load_state()
    state[name] = {"inputs": inputs, "outputs": b.outputs_digest(b.BOOK, name)}
    b.save_state(state)


def test_page_runs_after_the_chapters_it_shows_and_when_their_tables_change(build, monkeypatch):
    b = build
    calls = []
    table = {"text": "| v1 |\n"}

    def fake_execute(names, state, hashes, jobs, fresh):
        calls.append(list(names))
        for n in names:
            _publish(b, n, table["text"])
            state.update(b.load_state())
        return 0

    monkeypatch.setattr(b, "execute", fake_execute)
    assert b.main([]) == 0
    assert calls == [["a"], ["instructors-x"]]  # a fresh tree: the page after the chapter
    calls.clear()
    assert b.main([]) == 0 and calls == []  # nothing changed: nothing runs
    # the chapter changes and publishes another table: the page follows, after it
    (b.CHAPTERS / "a.md").write_text("# a, edited\n")
    table["text"] = "| v2 |\n"
    assert b.main([]) == 0
    assert calls == [["a"], ["instructors-x"]]
    calls.clear()
    # the chapter changes but publishes the same table: the page is not run again
    (b.CHAPTERS / "a.md").write_text("# a, edited twice\n")
    assert b.main([]) == 0
    assert calls == [["a"]]
    state = json.loads(b.STATE.read_text())
    assert state["instructors-x"]["inputs"]["book/tables/a/t.md"] == b.sha256(b.BOOK / "tables" / "a" / "t.md")


def test_shows_outputs(build):
    b = build

    assert b.shows_outputs("instructors-checks", {})
    assert b.shows_outputs("p", {"p": {"inputs": {"book/tables/a/t.md": "h"}}})
    assert not b.shows_outputs("16-7-longitudinal-dynamics", {"16-7-longitudinal-dynamics": {"inputs": {"lib/x.py": "h"}}})
