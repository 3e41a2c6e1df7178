"""Words and maths for one document format: sentences filled with that format's maths, and
plain text (questions, errata) made safe for it.

A sentence from ``templates/steps*.toml`` is filled through :func:`solver.words.fill`
with a ``show`` that leaves a marker for each value; the words are then escaped for the format
and the markers replaced by the printed maths, so words are escaped and maths never is.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from markupsafe import Markup, escape

from ...core.derivation import Derivation, Step
from ...printing import to_latex, to_mathml
from ...words import fill, step_sentence, title
from .formulas import formulas, is_root, scripts
from .latex import TRAILING_OP, TexUnsupported, formula_tex, tex_text

FORMATS = ("md", "tex", "html")
__all__ = ["FORMATS", "TEXT", "TexUnsupported", "html_text", "md_text", "tex_text"]

_MD_SPECIAL = re.compile(r"([\\`*_\[\]$<])")


def md_text(text: str) -> str:
    """Running text for Markdown: characters that would start markup or maths escaped; the
    notes' symbols (·, −, ‖, √ …) stay as they are, and a formula of the words is maths
    (``$t > 0$``, :mod:`.formulas`)."""
    return _with_formulas(
        text, lambda f: f"${_md_bars(formula_tex(f))}$", lambda s: _MD_SPECIAL.sub(r"\\\1", s)
    )


def html_text(text: str) -> Markup:
    """Running text for HTML, escaped (as Markup, so the autoescaping templates keep it), a
    formula of the words as MathML (:mod:`.formulas`)."""
    return Markup(_with_formulas(text, formula_mathml, lambda s: str(escape(s))))


def _with_formulas(text: str, maths: Callable[[list], str], words: Callable[[str], str]) -> str:
    out, pos = [], 0
    for start, end, pieces in formulas(text):
        out += [words(text[pos:start]), maths(pieces)]
        pos = end
    return "".join([*out, words(text[pos:])])


_MATHML = '<math xmlns="http://www.w3.org/1998/Math/MathML">{}</math>'
#: a formula of the words that ends in an operator and the value after it, or a value and the
#: relation after it (``> 0``): one formula
_HTML_TRAILING_OP = re.compile(
    r'(<mo>(?:[=≤≥≈+−·]|&lt;|&gt;)</mo>)</math> <math xmlns="http://www.w3.org/1998/Math/MathML">'
    r'|</math> <math xmlns="http://www.w3.org/1998/Math/MathML">(?=<mo>(?:[=≤≥≈]|&lt;|&gt;)</mo>)'
)


def formula_mathml(pieces: list) -> str:
    """A formula of the words (:mod:`.formulas`) as inline MathML, as the working's values are
    (each bracket's contents an ``<mrow>``, so the brackets sit close); a long one (the
    errata's R = (…) ≈ (…)) as several of about 12 characters or more, each ending at a comma
    or an operator outside brackets, since a browser never breaks a line inside one
    ``<math>``."""
    chunks, depth = [[]], 0
    for m in pieces:
        chunks[-1].append(m)
        depth += (m[0] == "(") - (m[0] == ")")
        binary = depth == 0 and m["op"] and m[0] in "=≈+−<>≤≥" and len(chunks[-1]) > 1
        if (binary or m["comma"]) and sum(len(p[0]) for p in chunks[-1]) >= 12:
            chunks.append([])
    return " ".join(_MATHML.format(_mathml_row(c)) for c in chunks if c)


def _mathml_row(pieces: list) -> str:
    """The pieces as MathML, a bracket and what it holds in an ``<mrow>`` of their own."""
    rows: list[list[str]] = [[]]
    for m in pieces:
        if m[0] == "(":
            rows.append([])
        rows[-1].append(_mathml_token(m))
        if m[0] == ")" and len(rows) > 1:
            inner = rows.pop()
            rows[-1].append(f"<mrow>{''.join(inner)}</mrow>")
    while len(rows) > 1:  # a chunk of a long formula may end inside a bracket
        inner = rows.pop()
        rows[-1].append("".join(inner))
    return "".join(rows[0])


def _mathml_token(m) -> str:
    if m["letter"]:
        letter, where, run = scripts(m)
        base = f"<mi>{letter}</mi>"
        script = f"<mi>{escape(run)}</mi>" if run.isalpha() else f"<mn>{escape(run)}</mn>"
        return f"<m{where}>{base}{script}</m{where}>" if where else base
    if is_root(m):
        return f"<msqrt><mn>{m[0][1:]}</mn></msqrt>"
    if m["num"]:
        return f"<mn>{m[0]}</mn>"
    return "" if m["space"] else f"<mo>{escape(m[0].strip())}</mo>"


def _md_bars(s: str) -> str:
    r"""``\|`` spelt ``\Vert`` so no Markdown renderer reads it as an escaped ``|``."""
    return (
        s.replace(r"\left\|", r"\left\Vert ")
        .replace(r"\right\|", r"\right\Vert ")
        .replace(r"\|", r"\Vert ")
    )


TEXT: dict[str, Callable[[str], str]] = {"md": md_text, "tex": tex_text, "html": html_text}


def md_latex(value: Any) -> str:
    r"""LaTeX for Markdown maths: ``\|`` spelt ``\Vert`` so no Markdown renderer reads it as an
    escaped ``|``."""
    return _md_bars(to_latex(value))


def inline_math(value: Any, fmt: str) -> str:
    """A value inside a sentence: ``$…$`` for tex and md, an inline <math> for html."""
    if fmt == "html":
        return to_mathml(value)
    if fmt == "md":
        return f"${md_latex(value)}$"
    return f"${_breakable(to_latex(value))}$"


def _breakable(s: str) -> str:
    r"""A bracketed list in running text that pdflatex may break after its commas: TeX breaks
    inline maths only after an operator, and never inside ``\left( … \right)``, so a point of
    long fractions ran past the margin. Its brackets become ``\bigl( … \bigr)`` (the size
    ``\left`` gives an inline fraction) and each top-level comma takes an ``\allowbreak``."""
    stretched = s.startswith(r"\left(") and s.endswith(r"\right)")
    inner = s[6:-7] if stretched else s[1:-1] if s[:1] == "(" and s[-1:] == ")" else None
    if inner is None:
        return s
    pieces, depth, start = [], 0, 0
    for i, ch in enumerate(inner):
        depth += (ch in "{(") - (ch in "})")
        if depth < 0:
            return s  # "(a) + (b)": not one bracket round the whole
        if ch == "," and depth == 0:
            pieces.append(inner[start:i])
            start = i + 1
    if not pieces:
        return s
    pieces.append(inner[start:])
    left, right = (r"\bigl(", r"\bigr)") if stretched else ("(", ")")
    return left + r",\allowbreak".join(pieces) + right


def _sentence(fmt: str, render: Callable[[Callable[[Any], str]], str]) -> str:
    """Fill a sentence with markers, escape its words, then put the maths in the markers."""
    maths: list[str] = []

    def show(value: Any) -> str:
        maths.append(inline_math(value, fmt))
        return f"\x00{len(maths) - 1}\x00"

    out = with_maths(render(show), maths, fmt)
    return Markup(out) if fmt == "html" else out


def with_maths(words: str, maths: list[str], fmt: str) -> str:
    """``words`` escaped for ``fmt`` around its markers (``\x00N\x00``), each replaced by the
    printed ``maths[N]``, which is never escaped."""
    parts = re.split("\x00([0-9]+)\x00", words)
    out = "".join(maths[int(p)] if i % 2 else str(TEXT[fmt](p)) for i, p in enumerate(parts))
    if fmt == "html":  # <math>t =</math> <math>5</math> is <math>t = 5</math>
        return _HTML_TRAILING_OP.sub(lambda m: m[1] or "", out)
    return TRAILING_OP.sub(lambda m: (m[1] or "") + " ", out)  # $t =$ $5$ is $t = 5$


def sentence(step: Step, fmt: str) -> str:
    """The step's sentence, as the terminal says it, in this format."""
    return _sentence(fmt, lambda show: step_sentence(step, show))


def filled(template: str, values: dict[str, Any], fmt: str) -> str:
    """A sentence template filled with ``values`` (a practice key's one-line answer)."""
    return _sentence(fmt, lambda show: fill(template, values, show))


def heading(derivation: Derivation, fmt: str) -> str:
    """The derivation's title sentence in this format."""
    return _sentence(fmt, lambda show: title(derivation, show))
