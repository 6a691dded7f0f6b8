"""The book's own style sheets (static/): ``book.css`` for every medium (wide displayed
equations scroll instead of being clipped) and ``print.css`` for paper, what `make pdf`
and a reader's "Print" get (no sidebars, code wrapped, figures kept whole)."""

from __future__ import annotations

from pathlib import Path

STATIC = Path(__file__).parent / "static"


def _static(app, config) -> None:
    config.html_static_path.append(str(STATIC))


# myst-nb names the <summary> of every folded cell "Toggle hidden content", which does not
# contain its visible label ("Show code cell source": WCAG 2.5.3, axe-core
# label-content-name-mismatch); without the attribute the label is the name.
_SUMMARY = '<summary aria-label="Toggle hidden content">'


def _summary_names(app, pagename, templatename, context, doctree) -> None:
    if "body" in context and _SUMMARY in context["body"]:
        context["body"] = context["body"].replace(_SUMMARY, "<summary>")


def setup(app):
    app.connect("config-inited", _static)
    app.connect("html-page-context", _summary_names)
    app.add_css_file("book.css")
    app.add_css_file("print.css", media="print")
    return {"parallel_read_safe": True, "parallel_write_safe": True}
