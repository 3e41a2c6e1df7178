"""What an answer or a line of working says around its maths, made plain column for column
(every rewrite keeps the text's length, so a column the grammar reports is one the student typed):

- Markdown's ``**bold**`` and a sentence's closing ``.``, ``!`` or ``?`` (never a decimal point);
- ``≈`` after a name (``t ≈ 0.67``) is ``=``: a decimal is judged by its digits anyway;
- ``the origin`` is (0, 0, 0) where no point follows it;
- ``{…}`` and ``[…]`` around a list of points are separators, not a vector;
- an aside in brackets, ``(the start of the ray)``, and a remark in brackets beside the answer,
  ``behind (n·v > 0)``, ``(−2, 1, 0) (t = 1)``, are set aside (kept as reasons, never marked);
- a face of a box named in the answer, ``on z = 0``, ``the top y-plane``, ``the front z-plane,
  z = 0``, is read as a :class:`Face` (its axis, its value or word, and the point it goes with)
  and set aside from the maths, so that the grammar reads the points and the judge marks the faces.
"""

from __future__ import annotations

import re

import sympy as sp

from ..core.vector import Vec3
from ..errors import RaysolveError
from ..record import frozen
from .front import ANGLE

#: Markdown's emphasis (``**towards the light**``, ``*Solution:*``: a '*' at a word's start
#: after a space, or at its end before one), a list's bullet with the notes' numeral
#: (``- ii The ray …``: a '-' then a word, never a minus sign before maths), the
#: abbreviations i.e. and e.g.: blanked by the answer and the working readers, none is maths
MARKDOWN = re.compile(
    r"\*\*|__|(?:^|(?<=\s))\*(?=[A-Za-z])|(?<=[A-Za-z:.!?])\*(?=\s|$|[,;.])"
    r"|^\s*(?:•|-(?=\s+(?:i{1,3}\s+)?[A-Za-z]{2}))\s*(?:i{1,3}\s+(?=[A-Za-z]{2}))?"
    r"|\b(?:i\.e|e\.g)\.,?"
)
#: a dash between a point and its side, '(5/3, 0, -4/3) - back': a separator, as a comma is
_SIDE_DASH = re.compile(r"(?<=[)\]])\s*([-–—])(?=\s*(?:front|back|behind|from)\b)", re.IGNORECASE)
_STOP = re.compile(r"(?<![\d])[.!?](?=[\s$]|\Z)|[.!?]+(?=\s*\Z)")
_SENTENCE = re.compile(r"\s+[A-Z]")  # what follows a full stop that ends a sentence
_ORIGIN = re.compile(r"(?i)\b(?:the\s+)?origin\b(?!\s*[$(\[⟨<])")
_ORIGIN_WORD = re.compile(r"(?i)\borigin\b(?=\s*[$(\[⟨<])")
_SIDE_WORDS = "top|bottom|base|front|back|rear|left|right|near|far|upper|lower"
_NUMBER = r"\$?\s*([-−+]?\s*[\d.·/√]+(?:\s*\\cdot\s*\d+)?)\s*\$?"
#: 'on z = 0', 'at the face x = 5', 'through the plane y = 10', 'hits the plane y = 0 at (…)'
_FACE_EQUATION = re.compile(
    r"(?i)\b(?:(?:on|at|through|via|in|onto)\s+(?:the\s+)?(?:(?:face|plane|side)\s+)?"
    r"|(?:the\s+)?(?:face|plane|side)\s+)\$?\s*([xyz])\s*=\s*"
    + _NUMBER
    + r"(?=\s*(?:[,;)]|\s(?:and|then|at|when|where|so|which)\b|\Z))"
)
#: 'the z = 0 face', 'through y = 10 face': the equation before the word
_FACE_EQUATION_FIRST = re.compile(
    r"(?i)\b(?:(?:on|at|through|via|in|onto)\s+)?(?:the\s+)?\$?\s*([xyz])\s*=\s*"
    + _NUMBER
    + r"\s*(?:face|plane|side)\b"
)
#: a point that follows the face it goes with: 'through y = 10 at (4.5, 10, -2)'
_AT_POINT = re.compile(r"\s*,?\s*at\s*\$?\s*[(\[⟨<]")
#: 'the top y-plane', 'the front z-plane, z = 0,', 'the right side x-plane'
_FACE_NAMED = re.compile(
    r"(?i)\b(?:(?:on|at|through|via|in|onto)\s+)?(?:the\s+)?(?:((?:"
    + _SIDE_WORDS
    + r")(?:\s+side)?)\s+)?([xyz])\s*[-‐‑– ]\s*"
    r"(?:plane|face)\b(?:\s*,?\s*\$?\s*([xyz])\s*=\s*" + _NUMBER + r"\s*,?)?"
)
#: a value given again as a decimal, 't = 2/3 ≈ 0.667', 'P = (5/3, 0, -4/3) ≈ (1.667, 0, -1.333)':
#: the '≈ …' is set aside (the value before it is the answer)
_RESTATED = re.compile(
    r"=\s*(?:\([^()]*\)|[^,;=≈≃≅()]*\w)\s*([≈≃≅]\s*(?:[-−+]?\s*\d[\d.]*|\([^()]*\)))"
)
_ASIDE_WORD = re.compile(r"[A-Za-z]{3,}")
_MATH_WORDS = frozenset({"sqrt", "cdot", "frac", "left", "right", "vec", "text", "times"})


@frozen
class Face:
    """A face of a box named in an answer: its axis ('x', 'y', 'z'), its value when the answer
    gives it (``y = 10``), the word it is named by ('top', 'front', '' for none), and the point
    of the answer it goes with (None when there is none beside it)."""

    axis: str
    at: sp.Expr | None
    word: str
    point: Vec3 | None = None


@frozen
class Aside:
    """Text set aside from the maths: ``kind`` 'face' (with the :class:`Face`) or 'aside'."""

    kind: str
    text: str
    column: int
    face: Face | None = None
    #: whether the point it goes with follows it ('… at (4.5, 10, -2)'), whatever its words
    after: bool = False


def _blank(chars: list[str], start: int, end: int) -> None:
    chars[start:end] = " " * (end - start)


def _number(text: str) -> sp.Expr | None:
    from .objects import parse_number

    try:
        return parse_number(text.strip())
    except RaysolveError:
        return None


def plain_answer(text: str) -> tuple[str, tuple[Aside, ...]]:
    """``text`` made plain for the answer grammar (same length), and what was set aside."""
    text = side_dashes(text)
    if _plain_already(text):
        return text, ()
    chars = list(text)
    asides: list[Aside] = []
    for m in MARKDOWN.finditer(text):
        _blank(chars, m.start(), m.end())
    if "$" in text:  # an answer's $ only ever delimits LaTeX
        chars = [" " if c == "$" else c for c in chars]
    text = "".join(chars)
    for pattern in (_FACE_EQUATION_FIRST, _FACE_EQUATION):
        for m in pattern.finditer(text):
            at = _number(m.group(2))
            if at is not None:
                face = Face(m.group(1).lower(), at, "")
                after = _AT_POINT.match(text, m.end()) is not None
                asides.append(Aside("face", m.group(0).rstrip(" ,;"), m.start(), face, after))
                _blank(chars, m.start(), m.end())
        text = "".join(chars)
    for m in _FACE_NAMED.finditer(text):
        word = " ".join((m.group(1) or "").lower().split())
        at = _number(m.group(4)) if m.group(4) else None
        axis = m.group(2).lower()
        if m.group(3) and m.group(3).lower() != axis:
            continue
        face, after = Face(axis, at, word), _AT_POINT.match(text, m.end()) is not None
        asides.append(Aside("face", m.group(0).rstrip(" ,;"), m.start(), face, after))
        _blank(chars, m.start(), m.end())
    text = "".join(chars)
    for m in _ORIGIN.finditer(text):
        shown, width = "(0, 0, 0)", m.end() - m.start()
        if width >= len(shown):  # padded inside the bracket: the point spans the words typed
            chars[m.start() : m.end()] = shown[:-1].ljust(width - 1) + ")"
    for m in _ORIGIN_WORD.finditer(text):
        _blank(chars, m.start(), m.end())
    text = "".join(chars)
    for m in ANGLE.finditer(text):  # <a, b, c> is a vector, not two inequalities
        chars[m.start()], chars[m.end() - 1] = "(", ")"
    text = "".join(chars)
    text = _separators(text, chars, asides)
    for m in _STOP.finditer(text):  # a stop between sentences parts them, as ';' does
        _blank(chars, m.start(), m.end())
        if m.end() - m.start() == 1 and _SENTENCE.match(text, m.end()):
            chars[m.start()] = ";"
    text = "".join(chars)
    for m in _RESTATED.finditer(text):
        asides.append(Aside("aside", m.group(1), m.start(1)))
        _blank(chars, m.start(1), m.end(1))
    text = "".join(chars)
    for i, c in enumerate(text):
        if c in "≈≃≅":
            before = text[:i].rstrip()[-1:]
            chars[i] = "=" if before and (before.isalnum() or before in ")]}") else " "
    asides.sort(key=lambda a: a.column)
    return "".join(chars), tuple(asides)


#: text that none of :func:`plain_answer`'s rewrites can touch (the common answer: ASCII
#: digits, brackets, commas and words): no Markdown, $, ≈, [ ] { } < >, and a '.' only between
#: digits (no full stop)
_ALREADY = re.compile(r"[0-9A-Za-z ,()=+\-/]*(?:(?<=[0-9])\.(?=[0-9])[0-9A-Za-z ,()=+\-/]*)*")
#: a bracket with a letter in it before the next bracket (an aside, a nested bracket …)
_LETTER_INSIDE = re.compile(r"\([^()]*(?:[A-Za-z(]|\Z)")
#: the words a rewrite starts from: a face by its equation ('on z = 0'), the origin
_STARTS = frozenset({"on", "at", "through", "via", "in", "onto", "origin"})
_LETTERS = re.compile(r"[A-Za-z]+")


def segments(text: str) -> list[tuple[int, int]]:
    """The [start, end) of each part of the text between top-level ',' ';' and line breaks."""
    out, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth = max(depth - 1, 0)
        elif (ch in ",;" and depth == 0) or ch in "\n\r":
            out.append((start, i))
            start = i + 1
    out.append((start, len(text)))
    return out


def side_dashes(text: str) -> str:
    """``text`` with each dash between a point and its side (``(5/3, 0, -4/3) - back``) made a
    comma, the same length: a separator, as the answer and a line of working both read it."""
    return _SIDE_DASH.sub(lambda m: m[0].replace(m[1], ","), text)


def _plain_already(text: str) -> bool:
    """Whether every rewrite of :func:`plain_answer` leaves ``text`` as it is: each one needs
    a character outside :data:`_ALREADY`, a word in a bracket (an aside, 'the origin'), a word
    of :data:`_STARTS`, or a word starting 'plane' or 'face' (a face named: 'the top y-plane')."""
    if _ALREADY.fullmatch(text) is None or _LETTER_INSIDE.search(text) is not None:
        return False
    for word in _LETTERS.findall(text):
        low = word.lower()
        if low in _STARTS or low.startswith(("plane", "face")):
            return False
    return True


def _separators(text: str, chars: list[str], asides: list[Aside]) -> str:
    """``{…}`` and ``[…]`` around points are separators; ``(words)`` is an aside."""
    stack: list[int] = []
    for i, c in enumerate(text):
        if c in "([{":
            stack.append(i)
        elif c in ")]}" and stack:
            start = stack.pop()
            inner = text[start + 1 : i]
            if stack:
                continue
            if text[start] in "[{" and "(" in inner and not _latex_group(text, start):
                chars[start] = chars[i] = " "
            elif text[start] == "(" and not text[start - 1 : start].isalnum() and _named(inner):
                chars[start] = chars[i] = " "  # (x = 1, y = 0, z = 2), (t = 1): as unbracketed
            elif (text[start] == "(" and _is_aside(inner)) or _is_remark(text, start, inner):
                asides.append(Aside("aside", text[start : i + 1], start))
                _blank(chars, start, i + 1)
    return "".join(chars)


def _latex_group(text: str, start: int) -> bool:
    """Whether the brace at ``start`` is a LaTeX command's group (``\\frac{(4, 0, 0)}{4}``,
    after a command's name or another group), not a set of points."""
    return (
        text[start] == "{" and start > 0 and (text[start - 1].isalpha() or text[start - 1] == "}")
    )


#: one value named as an answer names it: a coordinate or t, then '='
_NAMED = re.compile(r"\s*[xyztXYZT]\s*=(?!=)")


def _named(inner: str) -> bool:
    """Whether a bracket holds only named values (``x = 1, y = 0, z = 2``, ``t = 1``), each
    part between its top-level commas (:func:`segments`) its name, '=' and a value with no
    other relation in it (``t = 2/3 > 0`` is working): the point or t, bracketed."""
    for part in (inner[start:end] for start, end in segments(inner)):
        named = _NAMED.match(part)
        if named is None or _RELATION.search(part, named.end()) is not None:
            return False  # not a name, or working (t = 2/3 > 0): a remark
    return True


#: a relation or a dot product in brackets: ``(n·v > 0)``, ``[n·v = 3]``, ``(t = 1)``
_RELATION = re.compile(r"[=<>≤≥≠]|(?<![\w])[nvlrNVLR]\s*[·⋅.*]\s*[nvlrNVLR](?![\w])")
_COORDINATE = re.compile(r"\s*[xyzXYZ]\s*=")


def _is_remark(text: str, start: int, inner: str) -> bool:
    """Whether a bracket is a remark beside the answer, read as a reason (never as a part):
    working in brackets (``behind (n·v > 0)``, ``(5/3, 0, −4/3) (n·v = 3)``, ``(t < 0)``) after
    something of the answer. A bracket of named values (``(t = 7)``, ``(x = 1, y = 0, z = 2)``)
    is none: it is read as those values, a claim that is marked (:func:`_named`)."""
    if text[start] not in "([" or not text[:start].strip() or text[start - 1 : start].isalnum():
        return False
    return _RELATION.search(inner) is not None and _COORDINATE.match(inner) is None


def _is_aside(inner: str) -> bool:
    """Whether bracketed text is words (an aside), not maths: a word of three letters or more
    that is not a name the maths uses."""
    words = [w.lower() for w in _ASIDE_WORD.findall(re.sub(r"\\[A-Za-z]+", " ", inner))]
    return any(w not in _MATH_WORDS for w in words) and "=" not in inner


def with_points(asides: tuple[Aside, ...], points: list[tuple[int, Vec3]]) -> tuple[Aside, ...]:
    """Each face with the point it goes with: the point just before it ('(3.5, 8, 0) on z = 0')
    when the face is named by where ('on', 'at'), else the point just after it ('the top y-plane
    at (4.5, 10, −2)'), else the one before."""
    out = []
    for aside in asides:
        if aside.face is None:
            out.append(aside)
            continue
        before = [v for col, v in points if col < aside.column]
        after = [v for col, v in points if col > aside.column]
        where = aside.text.lstrip().lower().startswith(("on", "at", "through", "via", "in"))
        where = where and not aside.after
        point = (before[-1:] or after[:1]) if where else (after[:1] or before[-1:])
        face = Face(aside.face.axis, aside.face.at, aside.face.word, point[0] if point else None)
        out.append(Aside(aside.kind, aside.text, aside.column, face, aside.after))
    return tuple(out)
