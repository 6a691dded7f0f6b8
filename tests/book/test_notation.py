"""The notation page's table (data/notation.toml, smallpert.data.notation) and the glossary: every
equation a symbol names is a tagged display of a chapter, every section label they link to
exists in a chapter, every symbol is typeset and linked, and bad entries are refused by name.

The chapters are read as text (``\\tag{16.NNN}``, ``(sec-...)=``): the facts come from the
chapters, not from the table checked.
"""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import pytest

from smallpert.data import notation
from smallpert.errors import DataError

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted((ROOT / "chapters").glob("*.md"))

# Section labels the notation page and the glossary link to that the chapters of this branch
# do not carry yet (the chapter helpers add them above their headings): the lead empties this
# set at merge; a label that exists must leave it (test_missing_labels_are_current).
LABELS_PENDING: set[str] = set()


def _chapter_text() -> str:
    return "\n".join(p.read_text(encoding="utf-8") for p in CHAPTERS)


def _tags() -> set[str]:
    return {t.lower() for t in re.findall(r"\\tag\{(16\.[0-9]+[a-zA-Z]?)\}", _chapter_text())}


def _labels() -> set[str]:
    return set(re.findall(r"^\(([A-Za-z0-9_-]+)\)=\s*$", _chapter_text(), re.M))


def _linked_labels() -> set[str]:
    table = notation.load()
    refs = {s.section for s in table.symbols if s.section}
    glossary = (ROOT / "chapters" / "glossary.md").read_text(encoding="utf-8")
    refs |= set(re.findall(r"\{ref\}`(?:[^`<]*<)?(sec-[a-z0-9-]+)>?`", glossary))
    return refs


def test_every_equation_named_is_tagged_in_a_chapter():
    table = notation.load()
    named = {s.eq for s in table.symbols if s.eq} | {r.eq for r in table.relations}
    assert len(named) > 30
    missing = sorted(named - _tags())
    assert missing == [], f"data/notation.toml names equations no chapter tags with \\tag{{...}}: {missing}"


def test_every_section_linked_exists():
    missing = sorted(_linked_labels() - _labels() - LABELS_PENDING)
    assert missing == [], f"the notation page or the glossary link to labels no chapter has: {missing}"


def test_missing_labels_are_current():
    present = sorted(LABELS_PENDING & _labels())
    assert present == [], f"labels the chapters carry now; remove them from LABELS_PENDING: {present}"
    assert LABELS_PENDING <= _linked_labels(), "LABELS_PENDING lists labels nothing links to"


def test_the_groups_the_page_shows():
    table = notation.load()
    page = (ROOT / "chapters" / "notation.md").read_text(encoding="utf-8")
    shown = re.findall(r"```\{notation-table\} (\w+)", page)
    assert shown == list(table.groups), "chapters/notation.md must show every group once, in the file's order"
    headings = re.findall(r"^## (.+)$", page, re.M)
    assert headings == list(table.groups.values())
    for group in table.groups:  # the four kinds of derivative are all there
        assert table.of(group)
    derivs = " ".join(s.tex for s in table.of("derivatives"))
    for kind in (r"\hat", "'", "C_", r"\mathcal M_q"):
        assert kind in derivs


def test_every_symbol_typeset_and_linked():
    table = notation.load()
    for group in table.groups:
        rows = notation.to_markdown(table, group).splitlines()[2:]
        assert len(rows) == len(table.of(group))
        for row, sym in zip(rows, table.of(group), strict=True):
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", row)[1:-1]]
            assert cells[0].startswith("$") and cells[0].endswith("$"), row
            link = f"{{eq}}`eq-{sym.eq.replace('.', '-').lower()}`" if sym.eq else f"{{ref}}`{sym.section}`"
            assert cells[3] == link, row
    assert notation.eq_label("16.147B") == "eq-16-147b"
    # the moments are the script letters, never a plain L/M/N with a moment's meaning
    moments = [s for s in table.symbols if "moments" in s.meaning.lower() and "pitching" in s.meaning.lower()]
    assert moments and all(r"\mathcal" in s.tex for s in moments)


def test_index_entries():
    table = notation.load()
    text = notation.index_directive(table, "modes")
    assert "```{index} single: phugoid\n```" in text and "single: Dutch roll" in text


@pytest.mark.parametrize("entry, field, words", [
    ('tex = "u"\nmeaning = "m"\ngroup = "states"', "symbol[0].eq", "needs `eq`"),
    ('tex = "u"\nmeaning = "m"\ngroup = "states"\neq = "16.x"', "symbol[0].eq", "not an equation number"),
    ('tex = "u"\nmeaning = "m"\ngroup = "nowhere"\neq = "16.1"', "symbol[0].group", "not one of"),
    ('tex = "u"\nmeaning = "m"\ngroup = "states"\nsection = "16.7"', "symbol[0].section", "not a section label"),
    ('meaning = "m"\ngroup = "states"\neq = "16.1"', "symbol[0].tex", ""),
])
def test_bad_entries_are_refused_by_name(tmp_path, entry, field, words):
    path = tmp_path / "notation.toml"
    path.write_text(textwrap.dedent('''
        [groups]
        order = ["states"]
        states = "States"
        [[symbol]]
        ''') + entry + "\n", encoding="utf-8")
    with pytest.raises(DataError) as info:
        notation.load(path)
    message = str(info.value)
    assert str(path) in message and field in message and words in message


def test_groups_without_titles_are_refused(tmp_path):
    path = tmp_path / "notation.toml"
    path.write_text('[groups]\norder = ["states"]\n', encoding="utf-8")
    with pytest.raises(DataError, match="group 'states' of `order` has no title"):
        notation.load(path)
