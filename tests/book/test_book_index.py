"""The index of the single-page build (book/_ext/book_index.py): Sphinx's grouped entries
rendered with links to the targets of the one page, and the book's summary labels."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "book" / "_ext"))

from book_index import _INDEX_SECTION, render_index  # noqa: E402


def test_entries_link_to_their_targets_by_page_title():
    # the shape of sphinx.environment.adapters.indexentries.IndexEntries.create_index
    entries = [("D", [("Dutch roll", ([("main", "#document-notebooks/glossary#term-Dutch-roll"),
                                       ("", "#document-notebooks/notation#index-notebooks-notation-9")],
                                      [], None))]),
               ("S", [("stability derivative", ([], [("primed", [("", "#document-notebooks/notation#index-x")])], None))])]
    titles = {"notebooks/glossary": "Glossary", "notebooks/notation": "Notation"}
    out = render_index(entries, titles)
    assert ('<li>Dutch roll: <a href="#term-Dutch-roll"><strong>Glossary</strong></a>; '
            '<a href="#index-notebooks-notation-9">Notation</a></li>') in out
    assert '<li>primed: <a href="#index-x">Notation</a></li>' in out
    assert out.count("<h2") == 2


def test_the_index_goes_into_the_index_section():
    body = '<p>x</p><span id="document-genindex"></span>\n<section id="index"><h1>Index</h1></section>'
    m = _INDEX_SECTION.search(body)
    assert m and m.group(1).endswith("<h1>Index</h1>")
    nested = ('<span id="document-genindex"></span><section class="x" id="index">\n'
              '<h2>Index<a class="headerlink" href="#index">#</a></h2>\n</section><h1>Later</h1>')
    m = _INDEX_SECTION.search(nested)
    assert m and m.group(1).endswith('#</a></h2>')
