"""Reading an answer part by part, each part's reading cached by its text.

A class gives the same parts again and again — "(2, 1, 0)", "behind", "0" — inside answers that
differ, so each part between top-level commas (and each component of a plain (a, b, c)) is read
once by the same parser and kept. Reading part by part gives the pieces reading the whole text
gives (``tests/test_check_forms.py`` checks it): a run of words, a label and a value never cross a
top-level comma. Where it could differ (a comma that may be a decimal comma, a part that does not
read) the whole text is read instead, so every error is the whole text's own, with its column.
"""

from __future__ import annotations

import re
from functools import lru_cache
from math import gcd

import sympy as sp

from ...core.vector import Vec3
from ...errors import ParseError
from .. import MAX_DIGITS, tokenize
from ..answers import _plain_already
from .pieces import Piece
from .reader import read_pieces
from .vocabulary import LABELS, OUTSIDE, REASONS, SIDES, WORKING
from .written import KEPT, literal, written


def pieces_by_part(text: str, how: str) -> list[Piece]:
    parts = _top_commas(text) if text.strip() else None  # an empty text: the parser says so
    if parts is None:
        return read_pieces(text, how)
    out: list[Piece] = []
    try:
        for start, end in parts:
            if text[start:end].strip():
                out.extend(_shifted(p, start) for p in _part(text[start:end], how))
    except ParseError:
        return read_pieces(text, how)  # the whole text's own error, at its own column
    return out


def plain_pieces(text: str, how: str) -> list[Piece] | None:
    """The pieces of an answer that is points in brackets and at most one side, in plain ASCII
    (``(1.66, 0, -1.33), behind``, ``(-2, 1, 0), (-1, 2, 0)``), which every step of the grammar
    after :func:`pieces_by_part` leaves as they are (no ``=``, ``+``, ``;``, tab, reason, label,
    number, claim or ``outside``); None for any other text, which the grammar reads whole."""
    if (
        _PLAIN.fullmatch(text) is None
        or not _plain_already(text)
        or REASONS.search(text)
        or WORKING.search(text)
        or OUTSIDE.search(text)
    ):
        return None
    try:
        pieces = pieces_by_part(text, how)
    except ParseError:
        return None  # said by the grammar, of the whole text
    side = None
    for p in pieces:
        if p.label is not None or p.at is not None:
            return None
        if p.kind == "word" and p.value in SIDES and side in (None, p.value):
            side = p.value
        elif p.kind != "point":
            return None
    return pieces or None


#: the characters of a plain answer (:func:`plain_pieces`)
_PLAIN = re.compile(r"[0-9A-Za-z ,()./\-]*")
_SPECIAL = re.compile(r"[()\[\]{},;]")


def _top_commas(text: str) -> list[tuple[int, int]] | None:
    """The parts between top-level ',' and ';', or None when a comma touches a digit on each
    side (16,5 may be a decimal comma: the whole text is read, to say so)."""
    out, depth, start = [], 0, 0
    for m in _SPECIAL.finditer(text):  # the brackets, commas and semicolons alone
        i, ch = m.start(), m.group()
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch in ",;" and depth == 0:
            if (
                ch == ","
                and 0 < i < len(text) - 1
                and text[i - 1].isdigit()
                and text[i + 1].isdigit()
            ):
                return None
            out.append((start, i))
            start = i + 1
    out.append((start, len(text)))
    return out


def _shifted(piece: Piece, by: int) -> Piece:
    if not by:
        return piece
    p = piece
    at = None if p.at is None else _shifted(p.at, by)
    # every field in order: the record's quick ``__init__`` (``replace`` takes the slow one)
    moved = Piece(p.kind, p.value, p.text, p.column + by, p.label, p.comps, at, p.unit)
    if p.kind == "point":  # its judgements, which its numbers alone decide, shared with it
        moved.__dict__["_how"] = p.__dict__.setdefault("_how", {})
    return moved


@lru_cache(maxsize=KEPT)
def _part(text: str, how: str) -> tuple[Piece, ...]:
    """The pieces of one part of an answer (columns from the part's start)."""
    point = _plain_point(text, how)
    if point is not None:
        return (point,)
    number = _plain_number(text) if _NUMBER_ONLY.fullmatch(text) else _labelled_number(text)
    return (number,) if number is not None else tuple(read_pieces(text, how))


#: what a part that is one number looks like, a cheap test before the tokenizer reads it
_NUMBER_ONLY = re.compile(r"\s*[-+\u2212]?\s*[0-9][0-9.\u00b7]*(?:[eE][-+\u2212]?[0-9]+)?\s*")


#: a number in plain ASCII (a sign, digits, a point and digits): read without the tokenizer
_ASCII_NUMBER = re.compile(r"( *)([-+]?)([0-9]+)(?:\.([0-9]+))? *")


def _plain_number(text: str) -> Piece | None:
    """A part that the tokenizer reads as one number (with its sign): the piece the grammar
    would build from it, without the descent through the grammar's rules."""
    found = _ascii_number(text)
    if found is not None:
        return found
    tokens = tokenize(text)[:-1]
    signs, num = tokens[:-1], tokens[-1] if tokens else None
    if num is None or num.kind != "num" or any(t.kind != "op" or t.text not in "+-" for t in signs):
        return None
    value: sp.Expr = num.value  # type: ignore[assignment]
    if sum(t.text == "-" for t in signs) % 2:
        value = -value
    source = text[tokens[0].pos : num.end]
    return Piece(
        "number", value, source, tokens[0].pos, None, (written(value, tokens),), None, False
    )


#: a label, '=' or ':', and a number in plain ASCII: ``t = 2.5``, ``x = 7.5``, ``R: 3``
_LABELLED = re.compile(r" *([A-Za-z]+(?:_[A-Za-z]+)?) *[=:]")


def _labelled_number(text: str) -> Piece | None:
    """``t = 2.5``, ``x = 7.5``: the piece the reader gives (the number, labelled with the part
    its label names), read without the reader when the label is one of its own and the number
    is plain ASCII; None for any other text (it is read whole)."""
    m = _LABELLED.match(text)
    if m is None:
        return None
    label = LABELS.get(m.group(1).lower())
    p = _ascii_number(text, m.end()) if label is not None else None
    return (
        None if p is None else Piece(p.kind, p.value, p.text, p.column, label, p.comps, None, False)
    )


def _ascii_number(text: str, at: int = 0) -> Piece | None:
    """The piece :func:`_plain_number` reads from the tokens, read from the digits themselves
    when ``text[at:]`` is a number in plain ASCII (None otherwise, or when it has more digits
    than the tokenizer allows: it says so): the same exact value, the same digits as written."""
    m = _ASCII_NUMBER.fullmatch(text, at)
    if m is None:
        return None
    sign, whole, frac = m.group(2), m.group(3), m.group(4) or ""
    if len(whole) + len(frac) > MAX_DIGITS:
        return None
    negative = sign == "-"
    p, q = int(whole + frac), 10 ** len(frac)
    g = gcd(p, q)  # sp.Rational(±p, q) made as sympy makes it, without its checks of the types
    value: sp.Expr = sp.Rational.from_coprime_ints(-p // g if negative else p // g, q // g)
    start = m.start(2)
    source = text[start : m.end(4) if frac else m.end(3)]
    digits = f"{whole}.{frac}" if frac else whole
    comps = (literal(value, digits, not frac, negative),)
    return Piece("number", value, source, start, None, comps, None, False)


def _plain_point(text: str, how: str) -> Piece | None:
    """``(a, b, c)`` with plain numbers for a, b and c, from each component's own reading; None
    for any other part (it is read whole)."""
    stripped = text.strip()
    if not (stripped.startswith("(") and stripped.endswith(")")):
        return None
    inner = stripped[1:-1]
    if any(c in inner for c in "()[]{};") or inner.count(",") != 2:
        return None
    values, comps = [], []
    for chunk in inner.split(","):
        found = _part(chunk, how) if chunk.strip() else ()
        if len(found) != 1 or found[0].kind != "number" or found[0].label is not None:
            return None
        values.append(found[0].value)
        comps.append(found[0].comps[0])
    start = text.index("(")
    return Piece("point", Vec3(*values), stripped, start, None, tuple(comps), None, False)
