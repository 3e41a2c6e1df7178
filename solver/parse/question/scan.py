"""A cleaned question split into its maths: each run of maths is a :class:`Piece`, with the label
written before it (``P =``, ``v =``, ``Π:``) and the words that lead up to it.

A run of maths is made of numbers, brackets, operators, ``=``, the letters x, y, z and t, ``√``
and ``sqrt``, superscripts, and the commas and spaces between them; any other word, a full stop
or a question mark ends it. The words decide nothing here: they are kept for the reader.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..letters import writes_basis
from ..lookalike import QUOTES, VULGAR
from ..tokens import DIGITS, DIVIDE, MINUS, SUBSCRIPTS, SUPERSCRIPTS, TIMES

#: what the expression parser reads (its digits, signs and brackets) is maths to the scanner too,
#: so a run is never cut at a sign the option reader reads (÷, ∕) or explains (½)
_MATH = set(DIGITS + MINUS + TIMES + DIVIDE + VULGAR + "()[]{},;=+^√≤≥<>_∈")
_MATH |= set(SUPERSCRIPTS) | set(SUBSCRIPTS)
#: punctuation that prose puts beside maths ('the plane z = 0.', '(see above)', 'Π: x = 0');
#: between two runs of maths with nothing else there, ':' or a quote is refused (see :func:`stray`)
_PROSE = set(".,;:?!()[]{}…") | set(QUOTES)
_OPENERS, _CLOSERS = "([{", ")]}"
_AXIS = frozenset("xyztXYZ")
_IJK = _AXIS | frozenset("ijk")  # in a question that writes vectors as 3i − j + 2k
_LETTER = r"[^\W\d_⁰¹²³⁴⁵⁶⁷⁸⁹₀₁₂₃₄₅₆₇₈₉]"
_WORD = re.compile(_LETTER + "+")
#: a label: one letter (P, v, Π), maybe P0 or P₀, maybe P(t), then '=' or ':'
_LABEL = re.compile(
    "(" + _LETTER + r"[0₀]?)(\([^()]{0,8}\))? ?[=:] ?(?=[-+(\[√\d]|sqrt|[xyztXYZ]\W)"
)


#: a coordinate plane by its name: 'the xy-plane', 'the xy plane', 'the x-y plane' (the plane of
#: the two axes it names, where the third coordinate is 0), unless its equation follows the name
_COORDINATE_PLANE = re.compile(
    r"(?<![\w.·^(])(?:(the) )?([xyz]) ?[-‐–]? ?((?!\2)[xyz])[- ]plane\b"
    r"(?!,? ?:? ?(?:[xyz] ?[-+=]|[-+(\d]))",  # 'the xy-plane z = 0': its equation follows
    re.IGNORECASE,
)


def coordinate_planes(text: str) -> str:
    """``text`` with each coordinate plane named as its equation: 'the yz-plane' is 'the plane
    x = 0' (a plane with words the reader names it by, and maths the parser reads)."""

    def equation(m: re.Match[str]) -> str:
        axis = ({"x", "y", "z"} - {m[2].lower(), m[3].lower()}).pop()
        return f"{m[1] or 'the'} plane {axis} = 0"

    return _COORDINATE_PLANE.sub(equation, text)


#: 'x in [0, 2]': the word 'in' of an axis in a closed interval (a box's range), as ∈
_IN_INTERVAL = re.compile(r"(?<![\w.·^])([xyz]) in (?=\[)", re.IGNORECASE)


#: the notes' P in n·P beside a bracketed vector, '(1, 1, 1)·P' or 'P·(1, 1, 1)': the point
#: (x, y, z) of the plane
_DOT_P = re.compile(r"(?<=\))(\s*·\s*)P(?![\w(])|(?<![\w.])P(?=\s*·\s*\()")
#: n = (a, b, c) given beside n·P = d (the normal's own brackets, none inside), and that n·P
_N_GIVEN = re.compile(r"(?<![\w.])n\s*=\s*(\([^()]*\))")
_N_DOT = re.compile(r"(?<![\w.])n(?=\s*·\s*P(?![\w(]))")


def dot_planes(text: str) -> str:
    """``text`` with the notes' n·P = d as a plane the parser reads: n as its vector when
    ``n = (…)`` is given once, then P beside a vector as (x, y, z): 'n·P = 6 with n = (1, 1, 1)'
    is '(1, 1, 1)·(x, y, z) = 6 with n = (1, 1, 1)'."""
    given = set(_N_GIVEN.findall(text))
    if len(given) == 1:
        text = _N_DOT.sub(given.pop(), text)
    return _DOT_P.sub(lambda m: (m[1] or "") + "(x, y, z)", text)


_BOUND = r"(-?\d+(?:[.·/]\d+)?)"
#: 'x from 0 to 2', 'x between 0 and 2': a box's range in words, 0 ≤ x ≤ 2
_FROM_TO = re.compile(
    r"(?<![\w.·^])([xyz]) (?:from (?=\S+ to )|between (?=\S+ and ))"
    + _BOUND
    + r" (?:to|and) "
    + _BOUND
    + r"(?![\w.·/(])",
    re.IGNORECASE,
)


def words_as_maths(text: str) -> str:
    """``text`` with the words that stand for maths written as maths: the coordinate planes
    (:func:`coordinate_planes`), the 'in' of 'x in [0, 2]' (∈), a range 'x from 0 to 2' (0 ≤ x ≤ 2)
    and the P and n of n·P = d (:func:`dot_planes`), so that a run of maths is not cut at a letter
    or a word."""
    text = _FROM_TO.sub(r"\2 ≤ \1 ≤ \3", _IN_INTERVAL.sub(r"\1 ∈ ", coordinate_planes(text)))
    return dot_planes(text)


@dataclass(frozen=True)
class Piece:
    """One run of maths: its text, where it is, its label and the words before it."""

    text: str
    start: int
    end: int
    label: str = ""
    lead: tuple[str, ...] = ()

    def joined(self, other: Piece) -> Piece:
        """This piece and the next as one (``x = 0, x = 5`` and ``y = 0 …``)."""
        return Piece(f"{self.text}, {other.text}", self.start, other.end, self.label, self.lead)


def words(text: str) -> tuple[str, ...]:
    """The words of ``text``, lower-cased."""
    return tuple(w.lower() for w in _WORD.findall(text))


def _math_word(text: str, start: int, end: int, axis: frozenset[str] = _AXIS) -> bool:
    """Whether the word text[start:end] is maths: x, y, z, t (and runs such as xy), sqrt, or
    the e of 2.5e-3 — but not the y of 'the y-plane' or the x of 'x-axis' (a hyphen to a word
    that is not maths itself)."""
    word = text[start:end]
    if word == "sqrt":
        return True
    if word in ("e", "E") and start and text[start - 1].isdigit():
        return end < len(text) and (text[end].isdigit() or text[end] in "+-")
    if not set(word) <= axis or len(word) > 3 or (len(word) > 1 and set(word) & set("ijk")):
        return False
    if text[end : end + 1] != "-":
        return True
    after = _WORD.match(text, end + 1)  # the y of 'the y-plane' is prose; of 'y-z = 3' maths
    return after is None or _math_word(text, end + 1, after.end(), axis)


def _starts_math(text: str, i: int, axis: frozenset[str] = _AXIS) -> bool:
    c = text[i]
    if c.isdigit() or c in "([√":
        return True
    if c in "+-":
        rest = text[i + 1 :].lstrip()
        if rest and rest[0] in axis:  # −y − 2x = 2, −i + 3k: the minus is the equation's
            at = len(text) - len(rest)
            word = _WORD.match(text, at)
            return word is not None and _math_word(text, at, word.end(), axis)
        return bool(rest) and (rest[0].isdigit() or rest[0] in "(√")
    if c.isalpha() and (i == 0 or not text[i - 1].isalpha()):
        m = _WORD.match(text, i)
        return m is not None and _math_word(text, i, m.end(), axis)
    return False


def _run_end(text: str, i: int, axis: frozenset[str] = _AXIS) -> int:
    """Where the run of maths starting at ``i`` ends."""
    n = len(text)
    j = i
    while j < n:
        c = text[j]
        if c == " " or c in _MATH:
            j += 1
        elif c == ".":  # 0.5 or the notes' t.v; a full stop otherwise
            after = text[j + 1 : j + 2]
            if after.isdigit() or (after not in ("", " ") and text[j - 1] != " "):
                j += 1
            else:
                break
        elif c.isalpha():
            m = _WORD.match(text, j)
            end = m.end() if m else j + 1
            if not _math_word(text, j, end, axis):
                break
            j = end
        else:
            break
    return j


def _trim(text: str, start: int, end: int) -> tuple[int, int]:
    """Drop trailing commas and spaces, and a closing bracket that closes nothing."""
    while True:
        while end > start and text[end - 1] in " ,;":
            end -= 1
        while start < end and text[start] in " ,;":
            start += 1
        span = text[start:end]
        depth = 0
        for c in span:
            depth += (c in _OPENERS) - (c in _CLOSERS)
        if depth < 0 and span and span[-1] in _CLOSERS:
            end -= 1
            continue
        if depth > 0 and span and span[0] in _OPENERS and span.count(span[0]) == 1:
            start += 1  # '(the plane x = 0' : the bracket belongs to the prose
            continue
        if depth > 0 and span and span[-1] in _OPENERS:
            end -= 1  # 'x² + y² + z² = 25 (radius 5)': the bracket opens an aside
            continue
        return start, end


def _odd(c: str) -> bool:
    """A sign that is neither maths nor prose's punctuation (±, •, %, #, @, ✕, ∓ …)."""
    return bool(c) and not c.isalnum() and not c.isspace() and c not in _MATH | _PROSE


def stray(text: str, pieces: list[Piece]) -> tuple[str, str] | None:
    """A sign touching a run of maths that no reader of maths reads (±, •, %, #, @ …; ':' or a
    quote only between two runs): the sign and the maths around it. The run was cut there, and
    reading a part of it would solve another problem than the one asked."""
    for k, piece in enumerate(pieces):
        nxt = pieces[k + 1] if k + 1 < len(pieces) else None
        at = len(text) - len(text[piece.end :].lstrip(" "))  # the first sign after the run
        sign = text[at : at + 1]
        after = at + 1 + len(text[at + 1 :]) - len(text[at + 1 :].lstrip(" "))
        touching = nxt is not None and nxt.start == after
        if _odd(sign) or (touching and sign in ":" + QUOTES):
            end = nxt.end if touching and nxt is not None else at + 1
            return sign, text[piece.start : end]
        before = text[: piece.start].rstrip(" ")  # a sign just before it: '#5', '@ z = 1'
        if _odd(before[-1:]):
            return before[-1], text[len(before) - 1 : piece.end]
        letter = _GLUED.search(text, 0, piece.start) if piece.text[:1] in _JOINS else None
        if letter is not None:  # 'х + 2y - z = 3' (a Cyrillic х): not the plane 2y - z = 3
            return letter[1], text[letter.start(1) : piece.end]
    return None


#: signs that join what is before them to what is after: a run of maths never starts with one
_JOINS = frozenset("+*/^=·×÷")
#: one letter that is not maths, standing alone just before a run that starts with such a sign
_GLUED = re.compile(r"(?<![^\W\d_])(" + _LETTER + r") ?\Z")


def scan(text: str) -> list[Piece]:
    """Every run of maths in the cleaned ``text``, in order."""
    pieces: list[Piece] = []
    i, last = 0, 0
    n = len(text)
    axis = _IJK if writes_basis(text) else _AXIS
    while i < n:
        label_at = i
        label = ""
        if i == 0 or not text[i - 1].isalnum():
            m = _LABEL.match(text, i)
            if m and not (set(m.group(1)) <= _AXIS):
                label = m.group(1) + (m.group(2) or "")
                i = m.end()
        if i < n and _starts_math(text, i, axis):
            start, end = _trim(text, i, _run_end(text, i, axis))
            if start < end and any(c.isalnum() for c in text[start:end]):
                lead = words(text[last:label_at])
                pieces.append(Piece(text[start:end], start, end, label, lead))
                last = end
            i = max(end, i + 1)
        elif label:
            i = label_at + 1
        else:
            i += 1
    return pieces
