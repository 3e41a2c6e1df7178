"""The answer grammar: a student's answer text → :class:`Piece` s (points, numbers, words).

It reuses the problem parser (:class:`solver.parse.Parser`): numbers, surds, vectors and the notes'
typography (``0·5``, ``−``, ``√``) mean exactly what they mean in a problem, and nothing is ever
evaluated. On top of that an answer may hold labels (``t =``, ``R =``, ``P(1) =``, ``enters``,
``first``), words (``front``, ``behind``, ``no intersection``, ``tangent``), a point without
brackets (``5/3, 0, -4/3``) or by coordinates (``x = 5/3, y = 0, z = -4/3``), ``±`` (``t = (3 ±
√5)/2`` is two values), and a reason after the answer (``behind, since n·v = 3 > 0``), which is
kept but not marked. Each number keeps the text it was written as, because the number rule reads
the digits (``0.50`` has two significant figures).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import lru_cache

import sympy as sp

from ..core.vector import Vec3
from ..errors import ParseError
from ..parse import KEYWORDS, Parser, Token, tokenize
from ..words import wording
from .numbers import Written, written
from .vocabulary import (
    COORDINATES,
    LABEL_WORDS,
    LABELS,
    MEANINGS,
    NEGATIVE,
    PLUS_MINUS,
    REASONS,
    T_INDEX,
    VECTOR_LABELS,
    WORDS,
    WORKING,
)


def hint(kind: str | None = None) -> str:
    """How to write an answer (to a question of ``kind``), for a message about one not read."""
    hints = wording()["hint"]
    return hints.get(kind or "", hints["default"])


@dataclass(frozen=True)
class Piece:
    """One item of an answer: a ``point`` (Vec3), a ``number`` or a ``word``.

    ``label`` names the part it answers when the student said so (``t``, ``entry``, ``exit``,
    ``first``, ``point``, ``reflected``, ``normal``, ``light``, ``incoming``), else None.
    ``comps`` are its numbers as written (three for a point, one for a number; a component
    written as an expression such as ``1/√2`` is exact). ``text`` is the source of the piece.
    """

    kind: str
    value: Vec3 | sp.Expr | str
    text: str
    column: int
    label: str | None = None
    comps: tuple[Written, ...] = ()


@dataclass(frozen=True)
class Answer:
    """The pieces of an answer, and the reasons given with it (read, never marked)."""

    text: str
    pieces: tuple[Piece, ...]
    reasons: tuple[str, ...] = ()

    def of(self, kind: str) -> list[Piece]:
        return [p for p in self.pieces if p.kind == kind]

    def words(self) -> list[str]:
        return [p.value for p in self.pieces if p.kind == "word"]  # type: ignore[misc]


def _normalise(text: str) -> str:
    """Same-length clean-ups: subscript digits, apostrophes in doesn't, curly quotes."""
    text = text.translate(str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789"))
    return re.sub(r"n['’]t\b", "nt ", text)


def parse_answer(text: str, hint_text: str | None = None) -> Answer:
    """Read an answer; raises :class:`ParseError` (with the column, and ``hint_text`` saying how
    to write one) for text that is not one."""
    how = hint_text or hint()
    text = _normalise(text)
    cleaned, reasons = _reasons(text)
    if reasons and not cleaned.strip():
        raise ParseError("the answer gives only a reason: give the answer itself too", text, 0, how)
    variants = _plus_minus(cleaned)
    if variants is None:
        pieces = _pieces_by_part(cleaned, how)
    else:
        pieces = _merge(_pieces(variants[0], how), _pieces(variants[1], how), text, how)
    pieces = _bare_points(_coordinates(pieces, text, how), text)
    if not pieces:
        raise ParseError("the answer has no point, number or word in it", text, 0, how)
    return Answer(text, tuple(_source(p, text) for p in pieces), tuple(reasons))


# ----- reasons and working: read, blanked out, never marked --------------------------------------


def _segments(text: str) -> list[tuple[int, int]]:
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


def _reasons(text: str) -> tuple[str, list[str]]:
    """The text with its reasons blanked (same length, so columns stay true), and the reasons.

    A reason runs from a word such as 'since' or 'because' to the end of its part of the text;
    a part that is working (an inequality, a dot product such as n·v) is a reason too.
    """
    reasons: list[str] = []
    chars = list(text)
    for start, end in _segments(text):
        part = text[start:end]
        found = REASONS.search(part)
        cut = start + found.start() if found else (start if WORKING.search(part) else None)
        if cut is None:
            continue
        if text[cut:end].strip():
            reasons.append(text[cut:end].strip())
        chars[cut:end] = " " * (end - cut)
    return "".join(chars), reasons


def _plus_minus(text: str) -> tuple[str, str] | None:
    """The text with ± read as + and as −, or None when it has no ±."""
    plus = minus = text
    for symbol, with_plus, with_minus in PLUS_MINUS:
        plus, minus = plus.replace(symbol, with_plus), minus.replace(symbol, with_minus)
    return None if plus == text else (plus, minus)


def _merge(plus: list[Piece], minus: list[Piece], text: str, how: str) -> list[Piece]:
    """Each piece of the + reading, and beside it the − reading's where the two differ."""
    if [(p.kind, p.label) for p in plus] != [(p.kind, p.label) for p in minus]:
        raise ParseError("'±' can stand only inside a value, as in t = (3 ± √5)/2", text, 0, how)
    out: list[Piece] = []
    for a, b in zip(plus, minus, strict=True):
        out.append(a)
        if a.value != b.value:
            out.append(b)
    return out


def _source(piece: Piece, text: str) -> Piece:
    """The piece with its text as the student typed it (±, reasons and all)."""
    shown = text[piece.column : piece.column + len(piece.text)]
    return piece if shown == piece.text else replace(piece, text=shown)


# ----- the pieces, read part by part (each part's reading cached by its text) --------------------
#
# A class gives the same parts again and again — "(2, 1, 0)", "behind", "0" — inside answers that
# differ, so each part between top-level commas (and each component of a plain (a, b, c)) is read
# once by the same parser and kept. Reading part by part gives the pieces reading the whole text
# gives: a run of words, a label and a value never cross a top-level comma. Where it could differ
# (a comma that may be a decimal comma, a part that does not read) the whole text is read instead,
# so every error is the whole text's own, with its column.


def _pieces_by_part(text: str, how: str) -> list[Piece]:
    parts = _top_commas(text) if text.strip() else None  # an empty text: the parser says so
    if parts is None:
        return _pieces(text, how)
    out: list[Piece] = []
    try:
        for start, end in parts:
            if text[start:end].strip():
                out.extend(_shifted(p, start) for p in _part(text[start:end], how))
    except ParseError:
        return _pieces(text, how)  # the whole text's own error, at its own column
    return out


def _top_commas(text: str) -> list[tuple[int, int]] | None:
    """The parts between top-level ',' and ';', or None when a comma touches a digit on each
    side (16,5 may be a decimal comma: the whole text is read, to say so)."""
    out, depth, start = [], 0, 0
    for i, ch in enumerate(text):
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
    return Piece(p.kind, p.value, p.text, p.column + by, p.label, p.comps)


@lru_cache(maxsize=65536)
def _part(text: str, how: str) -> tuple[Piece, ...]:
    """The pieces of one part of an answer (columns from the part's start)."""
    point = _plain_point(text, how)
    if point is not None:
        return (point,)
    number = _plain_number(text) if _NUMBER_ONLY.fullmatch(text) else None
    return (number,) if number is not None else tuple(_pieces(text, how))


#: what a part that is one number looks like, a cheap test before the tokenizer reads it
_NUMBER_ONLY = re.compile(r"\s*[-+\u2212]?\s*[0-9][0-9.\u00b7]*(?:[eE][-+\u2212]?[0-9]+)?\s*")


def _plain_number(text: str) -> Piece | None:
    """A part that the tokenizer reads as one number (with its sign): the piece the grammar
    would build from it, without the descent through the grammar's rules."""
    tokens = tokenize(text)[:-1]
    signs, num = tokens[:-1], tokens[-1] if tokens else None
    if num is None or num.kind != "num" or any(t.kind != "op" or t.text not in "+-" for t in signs):
        return None
    value: sp.Expr = num.value  # type: ignore[assignment]
    if sum(t.text == "-" for t in signs) % 2:
        value = -value
    source = text[tokens[0].pos : num.end]
    return Piece("number", value, source, tokens[0].pos, None, (written(value, tokens),))


def _plain_point(text: str, how: str) -> Piece | None:
    """``(a, b, c)`` with plain numbers for a, b and c, from each component's own reading; None
    for any other part (it is read whole)."""
    stripped = text.strip()
    if not (stripped.startswith("(") and stripped.endswith(")")):
        return None
    inner = stripped[1:-1]
    if any(c in inner for c in "()[]{};") or inner.count(",") != 2:
        return None
    lead = text.index("(") + 1
    comps, at = [], lead
    for chunk in inner.split(","):
        found = _part(chunk, how) if chunk.strip() else ()
        if len(found) != 1 or found[0].kind != "number" or found[0].label is not None:
            return None
        comps.append(_shifted(found[0], at))
        at += len(chunk) + 1
    start = text.index("(")
    value = Vec3(*(p.value for p in comps))
    return Piece("point", value, stripped, start, None, tuple(p.comps[0] for p in comps))


# ----- the pieces --------------------------------------------------------------------------------


#: every word that ends an expression in an answer (the problem grammar's keywords and ours)
_ENDS = frozenset(KEYWORDS | {w.lower() for w in WORDS})


def _pieces(text: str, how: str) -> list[Piece]:
    p = Parser(text, (), what="an answer", hint=how)
    p.words = _ENDS  # the same set as words=WORDS gives, built once rather than per answer
    pieces: list[Piece] = []
    run: list[Token] = []
    while not p.at_end():
        tok = p.peek()
        if tok.kind in (",", ";"):
            p.check_comma_decimal(p.i)
            p.advance()
            pieces.extend(_flush(p, run))
            continue
        if tok.kind == "name":
            label = _label(p)
            if label is not None:
                pieces.extend(_flush(p, run))
                if label in VECTOR_LABELS and _at_coordinate(p):  # R: x = …, y = …, z = …
                    pieces.append(Piece("label", label, p.text[tok.pos : tok.end], tok.pos))
                    continue
                pieces.append(_value(p, label))
                continue
            if tok.text.lower() in WORDS:
                run.append(p.advance())
                continue
        label = _run_label(run)
        pieces.extend(_flush(p, run))
        pieces.append(_value(p, label))
    pieces.extend(_flush(p, run))
    return pieces


def _label(p: Parser) -> str | None:
    """``t =``, ``R:``, ``t1 =``, ``x =``, ``P(1) =`` (skipped, returning the part named)."""
    low = p.peek().text.lower()
    name = LABELS.get(low) or (LABELS.get(low[0]) if T_INDEX.match(low) else None)
    if name is None:
        return None
    if p.peek(1).kind in ("=", ":"):
        p.advance()
        p.advance()
        return name
    if p.peek(1).kind == "(" and name == "point":
        depth, k = 0, 1
        while p.peek(k).kind != "end":
            kind = p.peek(k).kind
            depth += {"(": 1, ")": -1}.get(kind, 0)
            if depth == 0:
                break
            k += 1
        if p.peek(k + 1).kind == "=":
            for _ in range(k + 2):
                p.advance()
            return name
    return None


def _at_coordinate(p: Parser) -> bool:
    """Whether the next tokens are ``x =`` (``y =``, ``z =``): a point by its coordinates."""
    return p.peek().text.lower() in COORDINATES and p.peek(1).kind in ("=", ":")


def _run_label(run: list[Token]) -> str | None:
    """The part named by the last label word of a run of words before a value."""
    for tok in reversed(run):
        for part, words in LABEL_WORDS.items():
            if tok.text.lower() in words:
                return part
    return None


def _flush(p: Parser, run: list[Token]) -> list[Piece]:
    """A run of words → at most one word piece (its meaning), or a ParseError if it is unclear."""
    if not run:
        return []
    words = [t.text.lower() for t in run]
    start, end = run[0].pos, run[-1].end
    run.clear()
    found = [m for m, ws in MEANINGS.items() if ws & set(words)]
    sides = [m for m in found if m in ("front", "behind")]
    if NEGATIVE & set(words) and len(sides) == 1 and len(found) == 1:
        found = ["behind" if sides[0] == "front" else "front"]  # not the front: from behind
    elif NEGATIVE & set(words):
        found = ["miss"] + [m for m in found if m not in ("front", "behind", "parallel", "touch")]
        found = [m for m in found if m != "cross"]
    elif "parallel" in found:
        found = ["miss" if m == "parallel" else m for m in found]
    if len(found) > 1:
        raise p.error(
            f"'{p.text[start:end]}' says both {found[0]} and {found[1]}: which is it?",
            start,
        )
    if not found:
        return []
    return [Piece("word", found[0], p.text[start:end], start)]


def _value(p: Parser, label: str | None) -> Piece:
    """An expression: a point (three components) or a number, with its digits as written."""
    start = p.i
    tok = p.peek()
    value = p.value()
    if p.at("="):
        raise p.error("unexpected '=' in an answer", hint="write t = 2/3 or P = (1, 2, 3)")
    tokens = p.tokens[start : p.i]
    source = p.text[tok.pos : tokens[-1].end]
    if isinstance(value, Vec3):
        groups = _components(tokens)
        comps = (
            tuple(written(c, g) for c, g in zip(value, groups, strict=True))
            if groups
            else tuple(written(c, []) for c in value)
        )
        return Piece("point", value, source, tok.pos, label, comps)
    return Piece("number", value, source, tok.pos, label, (written(value, tokens),))


def _components(tokens: list[Token]) -> list[list[Token]] | None:
    """The tokens of each component when the value is one bracket (a, b, c), else None."""
    if not tokens or tokens[0].kind != "(" or tokens[-1].kind != ")":
        return None
    groups: list[list[Token]] = [[]]
    depth = 0
    for tok in tokens[1:-1]:
        if tok.kind == "(":
            depth += 1
        elif tok.kind == ")":
            depth -= 1
            if depth < 0:
                return None  # (a)(b): not one bracket
        if tok.kind == "," and depth == 0:
            groups.append([])
        else:
            groups[-1].append(tok)
    return groups if len(groups) == 3 else None


# ----- points written without brackets -----------------------------------------------------------


def _point(run: list[Piece], text: str, label: str | None) -> Piece:
    """Three number pieces as one point piece, its text spanning all three."""
    first, last = run[0], run[-1]
    source = text[first.column : last.column + len(last.text)]
    value = Vec3(*(p.value for p in run))
    return Piece("point", value, source, first.column, label, tuple(p.comps[0] for p in run))


def _coordinates(pieces: list[Piece], text: str, how: str) -> list[Piece]:
    """``x = 5/3, y = 0, z = -4/3`` → the point (5/3, 0, −4/3)."""
    out: list[Piece] = []
    i = 0
    while i < len(pieces):
        piece = pieces[i]
        named = None
        if piece.kind == "label" and i + 1 < len(pieces) and pieces[i + 1].label in COORDINATES:
            named, i = piece, i + 1  # R: x = …: the point gets the label R
            piece = pieces[i]
        if piece.label not in COORDINATES:
            out.append(piece)
            i += 1
            continue
        run: dict[str, Piece] = {}
        while i < len(pieces) and pieces[i].label in COORDINATES and pieces[i].label not in run:
            if pieces[i].kind != "number":
                raise ParseError(
                    f"{pieces[i].label} = … must be a number", text, pieces[i].column, how
                )
            run[pieces[i].label] = pieces[i]  # type: ignore[index]
            i += 1
        if len(run) < 3:
            given = " and ".join(f"{a} =" for a in run)
            raise ParseError(
                f"the answer gives {given} but not all three coordinates: "
                "write x = …, y = …, z = …",
                text,
                max(text.rfind(piece.label, 0, piece.column), 0),  # type: ignore[arg-type]
                how,
            )
        ordered = [run[a] for a in COORDINATES]
        span = sorted(run.values(), key=lambda p: p.column)
        point = _point(ordered, text, named.value if named else None)  # type: ignore[arg-type]
        start = max(text.rfind(span[0].label, 0, span[0].column), 0)  # type: ignore[arg-type]
        source = text[start : span[-1].column + len(span[-1].text)]
        out.append(replace(point, text=source, column=start))
    return out


def _bare_points(pieces: list[Piece], text: str) -> list[Piece]:
    """Runs of three numbers (``5/3, 0, -4/3``) as points; any other run stays numbers."""
    out: list[Piece] = []
    i = 0
    while i < len(pieces):
        run = [pieces[i]] if _opens_run(pieces[i]) else []
        j = i + 1
        while run and j < len(pieces) and pieces[j].kind == "number" and pieces[j].label is None:
            run.append(pieces[j])
            j += 1
        if run and len(run) % 3 == 0:
            for k in range(0, len(run), 3):
                out.append(_point(run[k : k + 3], text, run[k].label))
            i = j
        else:
            out.append(pieces[i])
            i += 1
    return out


def _opens_run(piece: Piece) -> bool:
    return piece.kind == "number" and piece.label in VECTOR_LABELS


__all__ = ["Answer", "Piece", "hint", "parse_answer"]
