"""Tables as the book shows them: Markdown cells that render (no raw TeX, no broken rows)."""

from smallpert.course.book import Table


def test_tex_cells_are_set_as_math_and_text_is_left_alone():
    md = Table(["printed", "computed", "note"],
               [[r"\frac{C_{L_q} S}{2 U_0 m}", r"$\zeta$ = 0.62", "a | b\nc"]]).to_markdown()
    row = md.splitlines()[-1]
    assert r"| $\frac{C_{L_q} S}{2 U_0 m}$ |" in row       # TeX expression: typeset
    assert r"| $\zeta$ = 0.62 |" in row                     # already math: untouched
    assert r"| a \| b c |" in row                           # pipe escaped, one line
