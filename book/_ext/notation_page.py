"""The notation page's tables, rendered from ``data/notation.toml`` when the book is built.

``chapters/notation.md`` writes, under each of its headings::

    ```{notation-table} states
    ```

and, for the relations between the kinds of derivatives, ``{notation-relations}``. Each
directive asks :mod:`smallpert.data.notation` for the MyST text (index entries, the table of
symbols with ``{eq}`` links to their equations) and parses it in place, so the index entries
reach Sphinx's index and the links resolve like any in the chapters; the page is rebuilt
whenever the data file changes.
"""

from __future__ import annotations

from sphinx.util.docutils import SphinxDirective


def _notation(directive: SphinxDirective):
    from smallpert.data import notation
    from smallpert.paths import data_dir

    path = data_dir() / "notation.toml"
    directive.env.note_dependency(str(path))
    return notation, notation.load(path)


class NotationTable(SphinxDirective):
    """The symbols of one group of data/notation.toml, with their index entries."""

    required_arguments = 1

    def run(self):
        notation, table = _notation(self)
        group = self.arguments[0]
        text = notation.index_directive(table, group) + "\n\n" + notation.to_markdown(table, group)
        return self.parse_text_to_nodes(text)


class NotationRelations(SphinxDirective):
    """The relations between dimensional, hatted, primed and nondimensional derivatives."""

    def run(self):
        notation, table = _notation(self)
        return self.parse_text_to_nodes(notation.relations_markdown(table))


def setup(app):
    app.add_directive("notation-table", NotationTable)
    app.add_directive("notation-relations", NotationRelations)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
