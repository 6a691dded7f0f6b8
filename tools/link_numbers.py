"""Label the 16.xx equations and numbered headings of chapters, and turn bare equation,
section, figure, table and chapter numbers in their prose into links (issue 22).

    python3 -m tools.link_numbers --labels chapters/16-2-linearization.md ...   # labels only
    python3 -m tools.link_numbers --links chapters/*.md                         # links only

--labels: a tagged display becomes `$$ ... \\tag{16.x} $$ (eq-16-x)` (an equation* block
becomes a $$ block), a display made by a code cell gets std targets `(eq-16-x)=` above the
cell, a numbered heading gets `(sec-16-x-y)=`. --links: numbers in prose outside math, code,
links, headings and Source-note asides become {eq}`eq-16-x`, [16.x](#eq-16-x),
[16.x.y](#sec-16-x-y), [Figure 16.x](#fig-...), [Table 16.x](#tab-16-x) or a chapter link,
each only when its target exists in chapters/. Idempotent; review the diff. Written for a
one-time conversion (a regex pass, not a Markdown parser): no library does this for MyST.
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "chapters"
OTHERS = [ROOT]  # every chapter of this tree: links go only to targets that exist

CHAPTER_FILES = {
    "16.1": "16-1-introduction", "16.2": "16-2-linearization", "16.3": "16-3-aerodynamic-actions",
    "16.4": "16-4-propulsive-actions", "16.5": "16-5-separation", "16.6": "16-6-modes-and-stability",
    "16.7": "16-7-longitudinal-dynamics", "16.7A": "16-7a-stability-derivatives",
    "16.8": "16-8-lateral-directional-dynamics", "16.8A": "16-8a-validation-cr2144",
    "16.9": "16-9-flying-qualities",
}


def lab(num: str) -> str:
    return "eq-16-" + re.sub(r"[^0-9a-z]+", "-", num.lower().removeprefix("16.")).strip("-")


def split_cells(text):
    """[(kind, text)] with kind 'code' for code cells (fences included), 'md' otherwise."""
    out, pos = [], 0
    for m in re.finditer(r"^```\{code-cell\}.*?^```[ \t]*$", text, re.M | re.S):
        out.append(("md", text[pos:m.start()]))
        out.append(("code", m.group(0)))
        pos = m.end()
    out.append(("md", text[pos:]))
    return out


# ---------- pass 1: labels ----------
def label_equations(md: str) -> str:
    def eqstar(m):
        body = m.group(1)
        tags = re.findall(r"\\tag\{([^{}]*)\}", body)
        if len(tags) != 1:
            return m.group(0)
        return f"$$\n{body.strip()}\n$$ ({lab(tags[0].split('-')[0])})" + alias(tags[0])

    md = re.sub(r"\\begin\{equation\*\}\n(.*?)\n\\end\{equation\*\}", eqstar, md, flags=re.S)

    def dollars(m):
        whole, rest = m.group(0), m.group(2)
        if re.match(r"[ \t]*\(", rest):  # already labelled
            return whole
        tags = re.findall(r"\\tag\{([^{}]*)\}", m.group(1))
        if len(tags) != 1:
            return whole
        return f"$${m.group(1)}$$ ({lab(tags[0].split('-')[0])})" + alias(tags[0]) + rest

    md = re.sub(r"\$\$(.+?)\$\$([^\n]*)", dollars, md, flags=re.S)
    return md


def alias(tag):
    """For a range tag 16.84-16.85 a std target for the second number, after the display."""
    parts = tag.split("-")
    if len(parts) == 2 and parts[1].startswith("16."):
        return f"\n\n({lab(parts[1])})="
    return ""


def label_headings(md: str) -> str:
    def head(m):
        num = m.group(2)
        label = "sec-" + num.lower().replace(".", "-")
        return f"({label})=\n{m.group(0)}"
    md = re.sub(r"(?<!=\n)^(#{1,3}) (16\.\d[A-Za-z]?(?:\.\d+)*)\b[^\n]*$", head, md, flags=re.M)
    md = re.sub(r"(?<!=\n)^(## Exercise (16\.\d))[^\n]*$",
                lambda m: f"(sec-ex-{m.group(2).replace('.', '-')})=\n{m.group(0)}", md, flags=re.M)
    return md


def code_targets(code: str):
    tags = re.findall(r"\\tag\{(16\.[0-9a-z.\-]+)\}", code)
    tags += re.findall(r"system\([^\n]*?\"(16\.\d+[a-z]?)\"", code)
    return [t for t in tags if "{" not in t]


def pass1(text: str) -> str:
    cells = split_cells(text)
    out = []
    for i, (kind, t) in enumerate(cells):
        if kind == "md":
            t = label_headings(label_equations(t))
            # std targets for equations displayed by the following code cell
            if i + 1 < len(cells) and cells[i + 1][0] == "code":
                targets = []
                for tag in code_targets(cells[i + 1][1]):
                    for n in tag.split("-"):
                        if n.startswith("16.") and f"({lab(n)})=" not in t:
                            targets.append(f"({lab(n)})=")
                if targets:
                    t = t.rstrip("\n") + "\n\n" + "\n".join(dict.fromkeys(targets)) + "\n"
        out.append(t)
    return "".join(out)


# ---------- the book's targets ----------
def book_targets():
    math, std, figs, tabs, secs = set(), set(), {}, set(), set()
    for d in OTHERS:
        for f in d.glob("*.md"):
            s = f.read_text()
            math |= set(re.findall(r"\$\$[ \t]*\((eq-16-[0-9a-z-]+)\)", s))
            std |= set(re.findall(r"^\((eq-16-[0-9a-z-]+)\)=", s, re.M))
            secs |= set(re.findall(r"^\((sec-[0-9a-z-]+)\)=", s, re.M))
            tabs |= set(re.findall(r"^\((tab-16-[0-9a-z-]+)\)=", s, re.M))
            for cap, name in re.findall(r'caption: "Figure (16\.\d+(?:-[A-Z])?)[ .][^\n]*(?:\n[^\n]*?)*?\n\s*name: (fig-[\w-]+)', s):
                figs.setdefault(cap, name)
    return math, std, figs, tabs, secs


# ---------- pass 2: links ----------
PROTECT = re.compile(
    r"^```\{admonition\} Source note.*?^```[ \t]*$"      # Source notes (exempt)
    r"|^:::\{admonition\} Source note.*?^:::[ \t]*$"
    r"|\$\$.*?\$\$(?:[ \t]*\([^)\n]*\))?"                 # displays with their label
    r"|\$[^$\n]*(?:\n[^$\n]+)*?\$"                         # inline math
    r"|`[^`\n]*`"                                          # code and roles' content
    r"|\{[a-z]+\}(?=`)"                                    # role names
    r"|\[[^\]\n]*\]\([^)\n]*\)"                            # existing links
    r"|^#{1,6} [^\n]*$"                                    # headings
    r"|^\([^)\n]*\)=[ \t]*$"                               # targets
    r"|^```[^\n]*$|^:[a-z]+:[^\n]*$",                      # fences, directive options
    re.M | re.S)

NUM = r"16\.\d{1,3}[a-z]?"


def link_prose(seg: str, T, here: str) -> str:
    math, std, figs, tabs, secs = T

    def eqlink(n):
        key = lab(n)
        if key in math:
            return f"{{eq}}`{key}`"
        if key in std:
            return f"[{n}](#{key})"
        return n

    def chap(n):
        f = CHAPTER_FILES.get(n)
        if not f:
            return n
        if f == here:
            return f"[{n}](#sec-{n.lower().replace('.', '-')})" if f"sec-{n.lower().replace('.', '-')}" in secs else n
        return f"[{n}]({f}.ipynb)"

    def sub(text):
        # chapters: "chapter(s) 16.7, 16.8 and 16.9" / "Section 16.5" (two-level) / "16.7A"
        def chapters(m):
            return m.group(1) + re.sub(r"16\.\d[A]?", lambda k: chap(k.group(0)), m.group(2))
        text = re.sub(r"(\b[Cc]hapters? |\b[Ss]ections? (?=16\.\d\b(?!\.\d)))"
                      r"((?:16\.\d[A]?(?![\d.]\d)(?:(?:, | and | or |-|–)(?=16\.\d))?)+)", chapters, text)
        # sections 16.x.y
        def section(m):
            key = "sec-" + m.group(2).replace(".", "-").lower()
            return m.group(1) + (f"[{m.group(2)}](#{key})" if key in secs else m.group(2))
        text = re.sub(r"(\b[Ss]ections? |\()(16\.\d[A]?\.\d+)(?![\d.])", section, text)
        text = re.sub(r"(?<![\w.\[#-])(16\.\d[A]?\.\d+)(?![\d.\w])",
                      lambda m: (f"[{m.group(1)}](#sec-{m.group(1).replace('.', '-').lower()})"
                                 if f"sec-{m.group(1).replace('.', '-').lower()}" in secs else m.group(1)), text)
        # figures, tables: "Figures 16.32 and 16.33", "Figures 16.34-16.35", "Table 16.2"
        def fig(n):
            return f"[{n}](#{figs[n]})" if n in figs else n.replace(".", "\x00")
        def tab(n):
            key = f"tab-{n.replace('.', '-')}"
            return f"[{n}](#{key})" if key in tabs else n.replace(".", "\x00")
        seq = r"((?:16\.\d+(?:-[A-Z])?(?![\d.]\d)(?:(?:, | and | or |-|–| / )(?=16\.))?)+)"
        text = re.sub(r"\b(Figures? )" + seq, lambda m: m.group(1) + re.sub(
            r"16\.\d+(?:-[A-Z])?", lambda k: fig(k.group(0)), m.group(2)), text)
        text = re.sub(r"\b(Tables? )" + seq, lambda m: m.group(1) + re.sub(
            r"16\.\d+", lambda k: tab(k.group(0)), m.group(2)), text)
        # equations
        text = re.sub(r"(?<![\w.\[#/])(" + NUM + r")(?![\d.]\d|\w|\])",
                      lambda m: eqlink(m.group(1)) if not re.fullmatch(r"16\.\d", m.group(1)) else m.group(1), text)
        return text.replace("\x00", ".")

    out, pos = [], 0
    for m in PROTECT.finditer(seg):
        out.append(sub(seg[pos:m.start()]))
        out.append(m.group(0))
        pos = m.end()
    out.append(sub(seg[pos:]))
    return "".join(out)


def pass2(text: str, T, here: str) -> str:
    return "".join(link_prose(t, T, here) if k == "md" else t for k, t in split_cells(text))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    stage = "1" if "--labels" in sys.argv else "2" if "--links" in sys.argv else "12"
    files = [Path(a) for a in args]
    if "1" in stage:
        for f in files:
            f.write_text(pass1(f.read_text()))
    if "2" in stage:
        T = book_targets()
        print(len(T[0]), "math labels", len(T[1]), "std", len(T[2]), "figs", len(T[3]), "tabs", len(T[4]), "secs")
        for f in files:
            f.write_text(pass2(f.read_text(), T, f.stem))
