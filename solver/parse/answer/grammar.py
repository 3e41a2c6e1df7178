"""The answer grammar: a student's answer text → :class:`Piece` s (points, numbers, words).

It reuses the problem parser (:class:`solver.parse.Parser`): numbers, surds, vectors and the notes'
typography (``0·5``, ``−``, ``√``) mean exactly what they mean in a problem, and nothing is ever
evaluated. On top of that an answer may hold labels (``t =``, ``R =``, ``P(1) =``, ``enters``,
``first``), words (``front``, ``behind``, ``no intersection``, ``tangent``), a point without
brackets (``5/3, 0, -4/3``) or by coordinates (``x = 5/3, y = 0, z = -4/3``), ``±`` (``t = (3 ±
√5)/2`` is two values), and a reason after the answer (``behind, since n·v = 3 > 0``), which is
kept but not marked, as is a formula in names before the value (``R = 2(n·L)n − L = (…)`` is
``R = (…)``). Each number keeps the text it was written as, because the number rule reads the
digits (``0.50`` has two significant figures).
"""

from __future__ import annotations

import itertools
import re
from dataclasses import replace

from ...core.vector import Vec3
from ...errors import ParseError
from ...words import wording
from ..answers import Aside, plain_answer, segments, with_points
from .byparts import pieces_by_part, plain_pieces
from .pieces import Answer, Piece
from .reader import read_pieces
from .reasons import mixed_number, reasons_of
from .vocabulary import (
    COORDINATES,
    LABELS,
    OUTSIDE,
    OUTSIDE_LEAD,
    PLUS_MINUS,
    SIDES,
    T_INDEX,
    UNSAID,
    VECTOR_LABELS,
    WORDS,
)
from .withpoint import with_t


def hint(kind: str | None = None) -> str:
    """How to write an answer (to a question of ``kind``), for a message about one not read."""
    hints = wording()["hint"]
    return hints.get(kind or "", hints["default"])


def _normalise(text: str) -> str:
    """Same-length clean-ups: subscript digits, apostrophes in doesn't, curly quotes."""
    return _NT.sub("nt ", text.translate(_SUBSCRIPT_DIGITS))


_SUBSCRIPT_DIGITS = str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789")
_NT = re.compile(r"n['’]t\b")


def parse_answer(text: str, hint_text: str | None = None) -> Answer:
    """Read an answer; raises :class:`ParseError` (with the column, and ``hint_text`` saying how
    to write one) for text that is not one."""
    how = hint_text or hint()
    mixed_number(text, how)
    plain = plain_pieces(text, how)  # points and a side: what the steps below leave alone
    if plain is not None:
        plain.sort(key=lambda p: p.column)
        return Answer(text, tuple(_source(p, text) for p in plain), ())
    typed = text
    text, asides = plain_answer(_normalise(text))  # the same length: columns stay the typed ones
    try:
        pieces, reasons = _read(text, how)
    except ParseError as err:  # said of the text as typed
        raise ParseError(err.message, typed, err.column, err.hint) from None
    pieces = _outside(pieces, text)
    points = [(p.column, p.value) for p in pieces if p.kind == "point"]
    asides = with_points(asides, points)  # type: ignore[arg-type]
    reasons += [a.text.strip() for a in asides if a.kind == "aside"]
    pieces += [_face(a, pieces) for a in asides if a.face is not None]
    pieces.sort(key=lambda p: p.column)
    return Answer(typed, tuple(_source(p, typed) for p in pieces), tuple(reasons))


def _read(text: str, how: str) -> tuple[list[Piece], list[str]]:
    text, formulas = _formulas(text)
    cleaned, reasons = reasons_of(text)
    reasons = formulas + reasons
    if reasons and not cleaned.strip():
        raise ParseError("the answer gives only a reason: give the answer itself too", text, 0, how)
    variants = _plus_minus(cleaned)
    if variants is None:
        pieces = pieces_by_part(cleaned, how)
    else:
        try:
            plus, minus = read_pieces(variants[0], how), read_pieces(variants[1], how)
        except ParseError as err:  # said with the ± as typed, not the + or − read for it
            raise ParseError(_as_typed(err.message, text), text, err.column, err.hint) from None
        pieces = _merge(plus, minus, text, how)
    pieces = _claimed(_bare_points(_coordinates(pieces, text, how), text), text, how)
    pieces = with_t(pieces, text)  # '(…) at t = 2': the point is P(t), the answer says
    _one_side(pieces, text, how)
    if not pieces:
        raise ParseError("the answer has no point, number or word in it", text, 0, how)
    return pieces, reasons


def _claimed(pieces: list[Piece], text: str, how: str) -> list[Piece]:
    """The pieces, without the claims that say nothing marked: 'it meets it' beside a point or
    another claim (it is the whole claim only alone: 'the ray does intersect the sphere'), and a
    negation that leaves it open ('not tangent'), which alone is refused."""
    unsaid = [p for p in pieces if p.kind == "word" and p.value == UNSAID]
    out = [p for p in pieces if p not in unsaid]
    if unsaid and not out:
        raise ParseError(
            f"'{unsaid[0].text}' says only what the ray does not do: say how it meets it "
            "(where), or that it does not (no intersection)",
            text,
            unsaid[0].column,
            how,
        )
    meets = [p for p in out if p.kind == "word" and p.value == "meet"]
    return meets[:1] if len(meets) == len(out) else [p for p in out if p not in meets]


def _one_side(pieces: list[Piece], text: str, how: str) -> None:
    """Both sides named, in any order and anywhere in the answer ('(…), behind, front'), are
    refused as 'front and behind' in one run of words is: the answer says two things."""
    sides = [p for p in pieces if p.kind == "word" and p.value in SIDES]
    other = next((p for p in sides if p.value != sides[0].value), None)
    if other is not None:
        first = sides[0]
        raise ParseError(
            f"'{first.text}' and '{other.text}' say both {first.value} and {other.value}: "
            "which is it?",
            text,
            other.column,
            how,
        )


def _outside(pieces: list[Piece], text: str) -> list[Piece]:
    """A point the answer says is outside the shape ('(5, 11, −3) outside the box', the notes'
    way of listing the planes' points) is labelled 'outside': it is no answer to mark. Where
    the answer says nothing else, saying so is its claim: the ray misses the shape there."""
    out = list(pieces)
    said = []
    for m in OUTSIDE.finditer(text):
        before = [k for k, p in enumerate(out) if p.kind == "point" and p.column < m.start()]
        if not before:
            continue
        point = out[before[-1]]
        end = point.column + len(point.text)
        if OUTSIDE_LEAD.fullmatch(text, end, m.start()):
            out[before[-1]] = replace(point, label="outside")
            for k, p in enumerate(out):  # its own t: "(…), when t = 7, which is outside"
                if p.kind == "number" and end <= p.column < m.start():
                    out[k] = replace(p, label="outside")
            said.append(Piece("word", "miss", m.group(0), m.start()))
    rest = [p for p in out if p.kind in ("point", "number", "word") and p.label != "outside"]
    return out + said[:1] if said and not rest else out


def _as_typed(message: str, text: str) -> str:
    """A message about a ± reading, naming the ± where the student typed no + or −."""
    for sign in "+-":
        if sign not in text.replace("+/-", "").replace("+-", ""):
            message = message.replace(f"'{sign}'", "'±'")
    return message


def _face(aside: Aside, pieces: list[Piece]) -> Piece:
    """A face named in the answer as a piece ('face', its :class:`Face`), labelled as the point
    it goes with is (entry, exit …)."""
    face = aside.face
    assert face is not None
    label = next((p.label for p in pieces if p.kind == "point" and p.value == face.point), None)
    return Piece(
        "face", face, aside.text.strip(), aside.column + _lead(aside.text), label, (), None
    )  # type: ignore[arg-type]


def _lead(text: str) -> int:
    return len(text) - len(text.lstrip())


# ----- reasons and working: read, blanked out, never marked --------------------------------------


def _formulas(text: str) -> tuple[str, list[str]]:
    """``R = 2(n·L)n − L = (…)`` read as ``R = (…)``: in a chain label = formula = value, each
    formula written in names only (no value in it) is blanked (same length) and kept as
    working, never marked nor worked out; the chains' text is returned beside."""
    if text.count("=") < 2:
        return text, []  # no chain: the common case, at once
    chars, kept = list(text), []
    for start, end in segments(text):
        part = text[start:end]
        equals = _top_equals(part)
        label = _LABEL_BEFORE.search(part, 0, equals[0]) if len(equals) > 1 else None
        if label is None or not _labels_a_value(label.group(1)):
            continue
        middles = [part[a + 1 : b] for a, b in itertools.pairwise(equals)]
        if not all(_names_only(m) for m in middles):
            continue
        kept.append(part[label.start(1) : equals[-1]].strip())
        cut = start + equals[0] + 1
        chars[cut : start + equals[-1] + 1] = " " * (equals[-1] - equals[0])
    return "".join(chars), kept


#: the label a chain starts with: 'R =', 'n =', 't =', 'P(1) ='
_LABEL_BEFORE = re.compile(r"(?:^|(?<=[\s:]))([A-Za-z][\w]*(?:\([^()]*\))?)\s*\Z")
#: a formula in names: letters, coefficients, brackets, operators, roots and ± (no value)
_FORMULA = re.compile(r"[\s\w()|‖+\-−*·⋅./^²√±∓]+")
_DECIMAL = re.compile(r"\d\s*[.·⋅]\s*\d")
#: a name after a value with only a space between: the next label ('t = 1 or t = 2')
_NEXT_LABEL = re.compile(r"[\w)]\s+[^\W\d_]\w*\s*\Z")


def _top_equals(part: str) -> list[int]:
    out, depth = [], 0
    for i, ch in enumerate(part):
        depth += {"(": 1, "[": 1, "{": 1, ")": -1, "]": -1, "}": -1}.get(ch, 0)
        if ch == "=" and depth == 0:
            out.append(i)
    return out


def _labels_a_value(name: str) -> bool:
    low = name.lower().split("(")[0]
    return low in LABELS or bool(T_INDEX.match(low))


def _names_only(formula: str) -> bool:
    """Whether a formula is written in names only: 2(n·L)n − L, (P − C)/r, (−b ± √Δ)/2a."""
    runs = re.findall(r"[^\W\d_]+", formula)
    return (
        bool(runs)
        and _FORMULA.fullmatch(formula) is not None
        and _DECIMAL.search(formula) is None
        and _NEXT_LABEL.search(formula) is None
        and all(len(r) == 1 or r == "sqrt" or (len(r) == 2 and r not in WORDS) for r in runs)
    )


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
    if piece.at is not None:
        piece = replace(piece, at=_source(piece.at, text))
    shown = text[piece.column : piece.column + len(piece.text)]
    return piece if shown == piece.text else replace(piece, text=shown)


# ----- points written without brackets -----------------------------------------------------------


def _point(run: list[Piece], text: str, label: str | None) -> Piece:
    """Three number pieces as one point piece, its text spanning all three."""
    first, last = run[0], run[-1]
    source = text[first.column : last.column + len(last.text)]
    value = Vec3(*(p.value for p in run))
    comps = tuple(p.comps[0] for p in run)
    # P(1) = 1, 2, 3
    return Piece("point", value, source, first.column, label, comps, first.at, False)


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
