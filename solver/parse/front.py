"""The front end every reader shares: a student's text in the notes' Markdown/LaTeX, or with
angle brackets, made into the plain notation the grammar reads — with, for each character of the
plain text, the column of the original it came from (so a message points at what was typed).

What it rewrites (and nothing else; text without these comes back unchanged):

- ``$…$`` and ``$$…$$`` (dropped), ``\\vec{P}``, ``\\mathbf{v}``, ``\\hat{n}``, ``\\text{…}`` (their
  contents), ``\\frac{a}{b}`` (``(a)/(b)``), ``\\sqrt{6}`` (``√(6)``), ``\\left( … \\right)``,
  ``\\,`` ``\\;`` ``\\quad`` (spaces), ``^\\circ`` (°), ``\\|…\\|`` (‖…‖), ``\\begin{aligned}``,
  ``&`` and ``\\\\`` (a line break), ``\\begin{pmatrix} a \\\\ b \\\\ c \\end{pmatrix}``
  (``(a, b, c)``),
  ``\\times``, ``\\in``, ``\\mathbb{R}``, ``\\geq`` …, Greek letters (``\\lambda`` is λ);
- ``\\cdot`` between two digits is the notes' decimal point (``16 \\cdot 5`` is 16·5, read 33/2),
  and every such reading is kept in :attr:`Plain.decimals`; elsewhere ``\\cdot`` is a product;
- ``⟨a, b, c⟩`` and ``<a, b, c>`` are the vector (a, b, c).

Nothing here evaluates anything: it only respells characters.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

#: commands that stand for one character (or nothing)
SYMBOL = {
    "cdot": "·",
    "times": "×",
    "div": "÷",
    "pm": "±",
    "in": "∈",
    "geq": "≥",
    "ge": "≥",
    "leq": "≤",
    "le": "≤",
    "approx": "≈",
    "neq": "≠",
    "ne": "≠",
    "infty": "∞",
    "parallel": "∥",
    "perp": "⊥",
    "circ": "°",
    "degree": "°",
    "langle": "⟨",
    "rangle": "⟩",
    "lbrace": "{",
    "rbrace": "}",
    "cdots": "…",
    "ldots": "…",
    "dots": "…",
    "to": "→",
    "rightarrow": "→",
    "implies": "⇒",
    "Rightarrow": "⇒",
    "therefore": "∴",
    "quad": " ",
    "qquad": " ",
    "displaystyle": "",
    "textstyle": "",
    "left": "",
    "right": "",
    "bigl": "",
    "bigr": "",
    "Bigl": "",
    "Bigr": "",
    "big": "",
    "Big": "",
    "mid": "|",
    "vert": "|",
    "Vert": "‖",
    "prime": "′",
    "R": "ℝ",
    "Reals": "ℝ",
}
GREEK = {
    "alpha": "α",
    "beta": "β",
    "gamma": "γ",
    "delta": "δ",
    "epsilon": "ε",
    "varepsilon": "ε",
    "theta": "θ",
    "lambda": "λ",
    "mu": "μ",
    "nu": "ν",
    "pi": "π",
    "rho": "ρ",
    "sigma": "σ",
    "tau": "τ",
    "phi": "φ",
    "varphi": "φ",
    "omega": "ω",
    "Omega": "Ω",
    "Pi": "Π",
    "Sigma": "Σ",
    "Delta": "Δ",
    "Gamma": "Γ",
    "Lambda": "Λ",
    "Theta": "Θ",
    "Phi": "Φ",
}
#: commands whose one argument is kept as it stands (the arrow, the bold, the words)
WRAPPERS = frozenset(
    {"vec", "overrightarrow", "overline", "mathbf", "boldsymbol", "bm", "hat", "widehat", "bar"}
    | {"tilde", "mathit", "mathrm", "mathsf", "operatorname", "text", "textbf", "textit"}
    | {"textrm", "emph", "mbox", "underline", "boxed", "pmb", "dot"}
)
FRACTIONS = frozenset({"frac", "dfrac", "tfrac", "cfrac"})
SPACES = {",": " ", ";": " ", ":": " ", "!": "", " ": " ", "|": "‖", "{": "{", "}": "}"}
MATRICES = frozenset({"pmatrix", "bmatrix", "matrix", "vmatrix", "Bmatrix", "smallmatrix"})
_SIMPLE = re.compile(r"[-−]?[\w.·]+\Z")
_PART = re.compile(_SIMPLE.pattern + r"|\([^()]*\)\Z")  # a fraction's part it brackets no more
ANGLE = _ANGLE = re.compile(r"[<⟨〈]([^<>⟨⟩〈〉=]*,[^<>⟨⟩〈〉=]*,[^<>⟨⟩〈〉=]*)[>⟩〉]")


@dataclass(frozen=True)
class Plain:
    """Text in the plain notation, the original column of each of its characters (one more for
    its end), and each ``\\cdot`` read as a decimal point: (as typed, as read)."""

    text: str
    cols: tuple[int, ...]
    decimals: tuple[tuple[str, str], ...] = ()
    original: str = field(default="", compare=False)

    @property
    def changed(self) -> bool:
        return self.text != self.original

    def column(self, i: int) -> int:
        """The original column of plain column ``i``."""
        if i < 0:
            return 0
        return self.cols[min(i, len(self.cols) - 1)]

    def end_column(self, end: int) -> int:
        """The original column just after a span of the plain text ending at ``end``."""
        if end <= 0:
            return 0
        last = self.cols[min(end - 1, len(self.cols) - 1)] + 1
        return last if end < len(self.cols) else len(self.original)


def is_marked_up(text: str) -> bool:
    """Whether ``text`` holds anything :func:`plain` rewrites."""
    if "\\" in text or "$" in text or "⟨" in text or "〈" in text:
        return True
    return "<" in text and _ANGLE.search(text) is not None


@lru_cache(maxsize=1024)
def plain(text: str) -> Plain:
    """``text`` in the plain notation (see the module's doc)."""
    if not is_marked_up(text):
        return Plain(text, tuple(range(len(text) + 1)), (), text)
    out = _Writer(text)
    out.run(0, len(text))
    chars, cols = out.chars, out.cols
    joined = "".join(chars)
    joined, cols = _angles(joined, cols)
    return Plain(joined, (*cols, len(text)), tuple(out.decimals), text)


def _angles(text: str, cols: list[int]) -> tuple[str, list[int]]:
    """⟨a, b, c⟩ and <a, b, c> as (a, b, c)."""
    chars = list(text)
    for m in _ANGLE.finditer(text):
        chars[m.start()] = "("
        chars[m.end() - 1] = ")"
    return "".join(chars), cols


class _Writer:
    """A left-to-right pass over the LaTeX, writing plain characters and their columns."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.chars: list[str] = []
        self.cols: list[int] = []
        self.decimals: list[tuple[str, str]] = []
        self.latex = "\\" in text
        self.dollars = text.count("$") >= 2 and text.count("$") % 2 == 0  # $…$ delimit maths

    def put(self, s: str, col: int) -> None:
        for c in s:
            self.chars.append(c)
            self.cols.append(col)

    def run(self, i: int, end: int) -> None:
        text = self.text
        while i < end:
            c = text[i]
            if (c == "$" and self.dollars) or (c == "&" and self.latex):
                i += 1
            elif c == "\\":
                i = self.command(i, end)
            elif c == "^" and text.startswith("\\circ", i + 1):
                self.put("°", i)
                i += 6
            elif c == "^" and text.startswith("{\\circ}", i + 1):
                self.put("°", i)
                i += 8
            elif c in "^_" and i + 1 < end and text[i + 1] == "{":
                close = _closing(text, i + 1, end)
                inner = text[i + 2 : close]
                if c == "_" or _SIMPLE.match(inner):
                    self.put("^" if c == "^" else "_", i)
                    self.run(i + 2, close)
                else:
                    self.put("^(", i)
                    self.run(i + 2, close)
                    self.put(")", close)
                i = close + 1
            elif c == "{" and _latex_group(text, i):
                close = _closing(text, i, end)
                self.run(i + 1, close)
                i = close + 1
            else:
                self.put(c, i)
                i += 1

    def command(self, i: int, end: int) -> int:
        """One backslash command at ``i``; returns where the text after it starts."""
        text = self.text
        if i + 1 >= end:
            self.put("\\", i)
            return i + 1
        nxt = text[i + 1]
        if nxt == "\\":  # a line break in aligned or a matrix
            self.put("\n", i)
            return i + 2
        if not nxt.isalpha():
            self.put(SPACES.get(nxt, nxt), i)
            return i + 2
        j = i + 1
        while j < end and text[j].isalpha():
            j += 1
        name = text[i + 1 : j]
        if name in ("begin", "end") and j < end and text[j] == "{":
            close = _closing(text, j, end)
            env = text[j + 1 : close].rstrip("*")
            if name == "begin" and env in MATRICES:
                return self.matrix(close + 1, end, i)
            self.put(" ", i)
            return close + 1
        if name == "cdot" or name == "cdotp":
            return self.dot(i, j)
        if name in FRACTIONS:
            return self.fraction(i, j, end)
        if name == "sqrt":
            return self.root(i, j, end)
        if name == "mathbb" and j < end and text[j] == "{":
            close = _closing(text, j, end)
            inner = text[j + 1 : close].strip()
            self.put("ℝ" if inner == "R" else inner, i)
            return close + 1
        if name in WRAPPERS:
            k = j
            while k < end and text[k] == " ":
                k += 1
            if k < end and text[k] == "{":
                close = _closing(text, k, end)
                if name.startswith("text") or name in ("mbox", "emph"):
                    self.put(" ", i)
                    self.run(k + 1, close)
                    self.put(" ", close)
                else:
                    self.run(k + 1, close)
                return close + 1
            return k
        if name in GREEK:
            self.put(GREEK[name], i)
            return j
        if name in SYMBOL:
            shown = SYMBOL[name]
            if name in ("quad", "qquad"):
                shown = " "
            self.put(shown, i)
            return j
        self.put(text[i:j], i)  # unknown: left as typed, for the grammar to name
        return j

    def dot(self, i: int, j: int) -> int:
        """``\\cdot``: a decimal point between two digits (the notes' 16 \\cdot 5), else times."""
        text = self.text
        k = len(self.chars) - 1
        while k >= 0 and self.chars[k] == " ":
            k -= 1
        m = j
        while m < len(text) and text[m] in " {}":
            m += 1
        if k >= 0 and self.chars[k].isdigit() and m < len(text) and text[m].isdigit():
            del self.chars[k + 1 :]
            del self.cols[k + 1 :]
            start = k
            while start > 0 and self.chars[start - 1].isdigit():
                start -= 1
            before = "".join(self.chars[start : k + 1])
            stop = m
            while stop < len(text) and text[stop].isdigit():
                stop += 1
            after = text[m:stop]
            typed = text[self.cols[start] : stop]
            self.decimals.append((typed, f"{before}.{after}"))
            self.put("·", i)
            return m
        self.put("·", i)
        return j

    def fraction(self, i: int, j: int, end: int) -> int:
        text = self.text
        parts: list[tuple[int, int]] = []
        k = j
        for _ in range(2):
            while k < end and text[k] == " ":
                k += 1
            if k < end and text[k] == "{":
                close = _closing(text, k, end)
                parts.append((k + 1, close))
                k = close + 1
            elif k < end:
                parts.append((k, k + 1))
                k += 1
        if len(parts) != 2:
            self.put(text[i:j], i)
            return j
        for n, (a, b) in enumerate(parts):
            simple = _PART.match(part := text[a:b].strip()) is not None or not part
            if n:
                self.put("/", i)
            if not simple:
                self.put("(", a - 1)
            self.run(a, b)
            if not simple:
                self.put(")", b)
        return k

    def root(self, i: int, j: int, end: int) -> int:
        text = self.text
        k = j
        while k < end and text[k] == " ":
            k += 1
        self.put("√", i)
        if k < end and text[k] == "{":
            close = _closing(text, k, end)
            self.put("(", k)
            self.run(k + 1, close)
            self.put(")", close)
            return close + 1
        return k

    def matrix(self, start: int, end: int, at: int) -> int:
        """A column vector: the rows of ``\\begin{pmatrix} a \\\\ b \\\\ c \\end{pmatrix}``."""
        text = self.text
        stop = text.find("\\end{", start, end)
        if stop < 0:
            self.put("(", at)
            return start
        close = text.find("}", stop)
        self.put("(", at)
        first = True
        offset = start
        for m in [*re.finditer(r"\\\\|&", text[start:stop]), None]:
            cut = start + m.start() if m is not None else stop
            if text[offset:cut].strip():
                if not first:
                    self.put(",", offset - 1)
                self.run(offset, cut)
                first = False
            if m is not None:
                offset = start + m.end()
        self.put(")", stop)
        return close + 1 if close >= 0 else end


def _closing(text: str, i: int, end: int) -> int:
    """The index of the '}' closing the '{' at ``i`` (``end`` when it is never closed)."""
    depth = 0
    k = i
    while k < end:
        c = text[k]
        if c == "\\" and k + 1 < end:
            k += 2
            continue
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
            if depth == 0:
                return k
        k += 1
    return end


def _latex_group(text: str, i: int) -> bool:
    """Whether the '{' at ``i`` is a LaTeX group (in text with backslashes), not a bracket."""
    return "\\" in text
