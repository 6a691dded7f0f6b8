r"""Displays that carry their own ``\tag{16.xx}`` typeset without a MathJax error.

Sphinx's MathJax writer wraps every display whose text holds ``\\`` in
``\begin{split}...\end{split}``, even when the ``\\`` belongs to a ``cases`` or a matrix,
and MathJax refuses ``\tag`` inside ``split``. For displays with a ``\tag`` this post-
transform writes the delimiters itself (``nowrap``): ``\[ ... \]`` when every ``\\`` is
inside an environment, else (rows at the top level) ``align*`` if the rows hold ``&``,
``gather*`` if not; amsmath and MathJax accept ``\tag`` on a row of both.

A labelled display (MyST ``$$ ... \tag{16.143} $$ (eq-16-143)``) also takes its tag as its
equation number: Sphinx would number it 1, 2, ... per page, and ``{eq}`eq-16-143``` would
read "(1)". :class:`TagNumbers` gives the math domain the tag instead, so every reference
reads "16.143" (``math_eqref_format``) and the display shows only MathJax's own tag.
"""

from __future__ import annotations

import re

from docutils import nodes
from sphinx.transforms import SphinxTransform
from sphinx.transforms.post_transforms import SphinxPostTransform

_TOKEN = re.compile(r"\\begin\{[^}]*\}|\\end\{[^}]*\}|\\\\|\\[{}&]|[{}&]")


def top_level(tex: str) -> set[str]:
    r"""Which of ``\\`` and ``&`` occur outside every brace group and environment."""
    depth, found = 0, set()
    for tok in _TOKEN.findall(tex):
        if tok.startswith(r"\begin") or tok == "{":
            depth += 1
        elif tok.startswith(r"\end") or tok == "}":
            depth -= 1
        elif tok in (r"\\", "&") and depth == 0:
            found.add(tok)
    return found


def wrap_tagged(tex: str) -> str:
    r"""The display ``tex`` (Sphinx's text: equations separated by blank lines) with its
    own delimiters, so no ``split`` surrounds its ``\tag``."""
    body = r" \\ ".join(p.strip() for p in re.split(r"\n\s*\n", tex) if p.strip())
    rows = top_level(body)
    if r"\\" not in rows:
        return r"\[" + body + r"\]"
    env = "align*" if "&" in rows else "gather*"
    return rf"\begin{{{env}}}{body}\end{{{env}}}"


_TAG = re.compile(r"\\tag\{([^{}]*)\}")


class TagNumbers(SphinxTransform):
    """Read phase: a labelled display with one ``\\tag{...}`` is numbered by that tag."""

    default_priority = 999  # after the MyST parser registered the label

    def apply(self, **kwargs) -> None:
        equations = self.env.get_domain("math").data["objects"]
        for node in self.document.findall(nodes.math_block):
            label = node.get("label")
            tags = _TAG.findall(node.astext())
            if label and len(tags) == 1 and label in equations:
                equations[label] = (self.env.docname, tags[0])
                node["number"] = tags[0]


class TaggedDisplays(SphinxPostTransform):
    default_priority = 900  # after myst-nb has chosen each output's mime type
    formats = ("html",)

    def run(self, **kwargs) -> None:
        for node in self.document.findall(nodes.math_block):
            tex = node.astext()
            if node.get("nowrap") or r"\tag" not in tex:
                continue
            node[:] = [nodes.Text(wrap_tagged(tex))]
            node["nowrap"] = True


def setup(app):
    app.add_transform(TagNumbers)
    app.add_post_transform(TaggedDisplays)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
