"""A pasted question made plain: what text copied from a PDF or a web page carries that the
expression parser should never have to know about.

Arrows and hats over letters (P⃗ is P and U+20D7), ligatures (ﬁ), mathematical italic letters
(𝑥), odd spaces and invisible characters, every kind of minus sign, line breaks (and words
hyphenated across them), the PDF's spaced decimal dot (``0 · 5`` is 0·5) and superscripts lost in
the copy (``x2 + y2 + z2``). Nothing here reads the maths: it only tidies characters.
"""

from __future__ import annotations

import re
import unicodedata

from ..front import plain
from ..lookalike import invisible
from ..tokens import DOTS, MINUS, SUBSCRIPTS

#: blocks whose characters mean what NFKC makes of them: ligatures, mathematical
#: alphanumerics (𝑥, 𝐏, 𝟓) and fullwidth forms (ｘ, ５)
_COMPAT = ((0xFB00, 0xFB06), (0x1D400, 0x1D7FF), (0xFF01, 0xFF5E))
_BRACKETS = {"⟨": "(", "⟩": ")", "〈": "(", "〉": ")", "∗": "*"}
_HYPHENATED = re.compile(r"([A-Za-z]{2})-[ \t]*\n\s*([a-z])")
_SPACED_DOT = re.compile(r"(?<![\d.·])(?<!· )(\d+) *· *(?=\d+(?![\d·]|\.\d| ·))")
_LOST_SQUARE = re.compile(r"(?<![A-Za-z])([xyzXYZ])2(?![\d.·A-Za-z(])")
_LOST_SQUARE_BRACKET = re.compile(r"\)2(?=\s*[-+=])")
#: a subscript written as LaTeX or ASCII, 'P_0' or 'P_{0}' (after the LaTeX is read): P₀
_SUBSCRIPT = re.compile(r"\b([A-Za-z])_\{?([0-9])\}?(?![0-9])")
#: a question's marks, '(3 marks)', '[5 marks]', '[2]' at the end: not part of its maths
_MARKS = re.compile(r"\s*(?:\(\s*\d{1,3}\s*marks?\s*\)|\[\s*\d{1,3}(?:\s*marks?)?\s*\])", re.I)
#: what the notes add after a ray, which changes nothing: ', t ∈ ℝ', 'where t in R', '(t ≥ 0)',
#: ', t ∈ ℝ⁺' (a ray is t ≥ 0 already)
_DOMAIN = re.compile(
    r"[,;]?\s*(\()?\s*(?:(?:where|for|with)\s+)?\bt\s*(?:∈|\bin\b|≥|>=|>)\s*"
    r"(?:(?:ℝ|\bR\b)(?:⁺|\+)?|\breals?\b|0\b|(?P<interval>[\[(]\s*0\s*,\s*(?:∞|\+∞|inf(?:inity)?)"
    r"\s*[)\[]))\s*(?(1)\))",
    re.IGNORECASE,
)
#: a spaced dash before words ('z = −2 — front or back?') and an ellipsis: prose, not a minus
_DASH = re.compile(r"\s[—―–]\s+(?=[A-Za-z]{2})")
_ELLIPSIS = re.compile(r"\.{2,}")


def _compat(c: str) -> bool:
    code = ord(c)
    return any(lo <= code <= hi for lo, hi in _COMPAT)


def _char(c: str) -> str:
    """One character as plain text ('' for one that shows nothing)."""
    if c in "\n\r\t":
        return "\n" if c != "\t" else " "
    if unicodedata.combining(c):  # the arrow of P⃗, the hat of n̂
        return ""
    if c.isspace():
        return " "
    if invisible(c):  # zero-width spaces, soft hyphens, byte-order marks
        return ""
    if _compat(c):
        return unicodedata.normalize("NFKC", c)
    if c in MINUS:
        return "-"
    if c in DOTS:
        return "·"
    return _BRACKETS.get(c, c)


#: Markdown's emphasis and headings, which carry no maths: **Example**, *Solution:*, ## 1.3
_EMPHASIS = re.compile(r"\*\*|__|(?<![\w*])\*(?=\S)|(?<=\S)\*(?![\w*])|^#+ ", re.MULTILINE)
#: a list bullet and an item numeral at the start of a line: '- i', '- (ii)', '(iii)', '2.', 'b)'
_BULLET = re.compile(
    r"^[ \t]*(?:[-*+•‣◦][ \t]+)?(?:\((?:[ivx]{1,4}|[a-h]|\d{1,2})\)(?=[ \t]+[A-Za-z])"
    r"|(?:[ivx]{1,4}|\d{1,2}|[a-h])[.)]?(?=[ \t]+[A-Z]))[ \t]+"
    r"|^[ \t]*[-*+•‣◦][ \t]+(?=[A-Za-z]{2})",
    re.MULTILINE,
)


def markdown(text: str) -> str:
    """``text`` without Markdown's bullets, item numerals, emphasis and LaTeX (see
    :mod:`..front`): the words and the maths in the plain notation."""
    text = _BULLET.sub("", text)
    text = plain(_EMPHASIS.sub("", text)).text
    return text


def decimals_of(text: str) -> tuple[tuple[str, str], ...]:
    """Each ``\\cdot`` of the question read as a decimal point: (as typed, as read), once each."""
    return tuple(dict.fromkeys(plain(_EMPHASIS.sub("", _BULLET.sub("", text))).decimals))


def clean(text: str) -> str:
    """``text`` on one line with plain characters, the notes' maths typography kept (·, ², √)."""
    return _DOMAIN.sub("", _tidy(text))


#: t in an interval that is not the ray's own [0, ∞) (which :data:`_DOMAIN` takes out first)
_T_INTERVAL = re.compile(
    r"(?:\b(?:for|where|with|when)\s+)?(?<![\w(])t\s*(?:∈|\bin\b)\s*[\[(][^\[\]()]*[\])]",
    re.IGNORECASE,
)


def t_interval(text: str) -> str:
    """A bound on t written as an interval in the cleaned question, 't ∈ [0, 5]' or
    't ∈ [1, ∞)' ('' when there is none): raysolve cannot restrict t."""
    m = _T_INTERVAL.search(text)
    return "" if m is None else m[0]


def interval_domain(text: str) -> str:
    """The ray's own domain written as an interval, 't ∈ [0, ∞)', when the question states it
    ('' when it does not): read as t ≥ 0, which a ray is, and said."""
    m = next((m for m in _DOMAIN.finditer(_tidy(text)) if m["interval"]), None)
    return "" if m is None else "t ∈ " + " ".join(m["interval"].split())


def _tidy(text: str) -> str:
    text = _ELLIPSIS.sub("…", _DASH.sub(" … ", text))
    text = "".join(_char(c) for c in markdown(text))
    text = _HYPHENATED.sub(r"\1\2", text)
    text = " ".join(text.split())
    text = _SPACED_DOT.sub(r"\1·", text)
    if _LOST_SQUARE.search(text):
        text = _LOST_SQUARE_BRACKET.sub(")²", _LOST_SQUARE.sub(r"\1²", text))
    text = _SUBSCRIPT.sub(lambda m: m[1] + SUBSCRIPTS[int(m[2])], text)
    return _MARKS.sub("", text)
