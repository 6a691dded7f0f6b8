r"""The book's Sphinx extension for tagged displays (book/_ext/math_tags.py): which
delimiters a display with ``\tag`` gets instead of Sphinx's ``split`` wrapper."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "book" / "_ext"))

from math_tags import top_level, wrap_tagged  # noqa: E402


def test_rows_inside_an_environment_stay_in_plain_display_math():
    tex = r"\begin{cases} a &= b \\ c &= d \end{cases} \tag{16.1a}"
    assert top_level(tex) == set()
    assert wrap_tagged(tex) == r"\[" + tex + r"\]"


def test_matrix_rows_and_braces_are_not_top_level():
    tex = r"M = \left[\begin{matrix}1 & 0\\0 & 1\end{matrix}\right] \quad {a \\ b} \tag{16.91d}"
    assert top_level(tex) == set()


def test_top_level_rows_become_align_or_gather():
    assert wrap_tagged(r"a &= b \\ c &= d \tag{2}") == r"\begin{align*}a &= b \\ c &= d \tag{2}\end{align*}"
    assert wrap_tagged(r"a = b \\ c = d \tag{3}") == r"\begin{gather*}a = b \\ c = d \tag{3}\end{gather*}"


def test_escaped_braces_and_ampersands_do_not_count():
    assert top_level(r"\{ a \& b \} \\ c") == {r"\\"}


def test_blank_line_separated_equations_become_rows():
    assert wrap_tagged("a = b\n\nc = d \\tag{4}") == r"\begin{gather*}a = b \\ c = d \tag{4}\end{gather*}"


def test_labelled_tagged_display_is_numbered_and_linked_by_its_tag(tmp_path):
    """A MyST display `$$ ... \\tag{16.143} $$ (eq-16-143)` keeps MathJax's tag as its only
    number, and {eq}`eq-16-143` on another page reads "16.143" (not Sphinx's "(1)")."""
    from sphinx.application import Sphinx

    src = tmp_path / "src"
    src.mkdir()
    ext = Path(__file__).resolve().parents[2] / "book" / "_ext"
    (src / "conf.py").write_text(
        f"import sys; sys.path.insert(0, {str(ext)!r})\n"
        "extensions = ['myst_parser', 'math_tags']\n"
        "myst_enable_extensions = ['dollarmath', 'amsmath']\n"
        "math_eqref_format = '{number}'\n")
    (src / "index.md").write_text("# A\n\n```{toctree}\nb\n```\n\nBefore\n\n$$\nx = 1\n\\tag{16.143}\n$$ (eq-16-143)\n")
    (src / "b.md").write_text("# B\n\nSee {eq}`eq-16-143`.\n")
    app = Sphinx(str(src), str(src), str(tmp_path / "out"), str(tmp_path / "doctree"), "html",
                 status=None, warning=None, freshenv=True)
    app.build()
    a = (tmp_path / "out" / "index.html").read_text()
    b = (tmp_path / "out" / "b.html").read_text()
    assert 'id="equation-eq-16-143"' in a and 'class="eqno"' not in a
    assert '<a class="reference internal" href="index.html#equation-eq-16-143">16.143</a>' in b
