"""The answer grammar: a student's answer text → :class:`Piece` s (points, numbers, words).

It reuses the problem parser (:class:`solver.parse.Parser`): numbers, surds, vectors and the notes'
typography (``0·5``, ``−``, ``√``) mean exactly what they mean in a problem, and nothing is ever
evaluated. On top of that an answer may hold labels (``t =``, ``R =``, ``P(1) =``, ``enters``,
``leaves``, ``first``) and words (``front``, ``behind``/``back``, ``no intersection``,
``misses``, ``tangent``). Each number keeps the text it was written as, because the tolerance
rule reads the digits (``0.50`` has two significant figures).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp

from ..core.vector import Vec3
from ..errors import ParseError
from ..parse import Parser, Token
from .numbers import Written, written

HINT = (
    "write an answer as a point (5/3, 0, -4/3), points (-2, 1, 0), (-1, 2, 0), t = 2/3, "
    "a word (front, behind, no intersection, tangent), or enters (5, 4, 3) leaves (2, 1, 0)"
)

#: label names that may stand before '=' or ':' (lower-cased), and the part each names.
LABELS = {
    "t": "t",
    "p": "point",
    "q": "point",
    "r": "reflected",
    "n": "normal",
    "l": "light",
    "v": "incoming",
    "point": "point",
    "entry": "entry",
    "exit": "exit",
    "first": "first",
    "normal": "normal",
    "reflected": "reflected",
    "direction": "reflected",
}
_T_INDEX = re.compile(r"(t|p|q|n|r)_?\d\Z")

#: words that label the value after them.
LABEL_WORDS = {
    "entry": {"enters", "enter", "entry", "entering", "in", "into", "entrance"},
    "exit": {"leaves", "leave", "exits", "exit", "leaving", "out", "leaves at"},
    "first": {"first", "nearest", "nearer", "closest"},
    "normal": {"normal"},
    "reflected": {"reflected"},
}
NEGATIVE = {"no", "not", "doesnt", "dont", "never", "none", "miss", "misses", "missed"}
NEGATIVE |= {"nothing", "cannot", "cant", "isnt"}
MEANINGS = {
    "front": {"front"},
    "behind": {"behind", "back", "rear", "backside", "underneath"},
    "touch": {"tangent", "touch", "touches", "touching", "tangential", "grazes", "edge"},
    "contained": {"contained", "lies", "within"},
    "parallel": {"parallel"},
}
FILLER = {
    "a",
    "an",
    "the",
    "at",
    "it",
    "its",
    "ray",
    "line",
    "hits",
    "hit",
    "meets",
    "meet",
    "and",
    "intersects",
    "intersect",
    "intersection",
    "intersections",
    "point",
    "points",
    "is",
    "are",
    "of",
    "on",
    "plane",
    "sphere",
    "box",
    "from",
    "then",
    "with",
    "side",
    "face",
    "to",
    "where",
    "reflected",
    "reflection",
    "direction",
    "so",
    "does",
    "do",
    "just",
    "only",
    "one",
    "two",
    "both",
    "there",
    "roots",
    "root",
    "when",
    "answer",
    "mirror",
    "vector",
    "surface",
    "second",
    "again",
    "twice",
    "by",
    "comes",
    "coming",
    "goes",
    "passes",
    "through",
    "all",
    "hence",
    "t",
    "p",
    "r",
    "n",
    "l",
    "v",
    "q",
    "x",
    "y",
    "z",
    "unit",
}
WORDS = (
    set(FILLER)
    | NEGATIVE
    | set().union(*MEANINGS.values())
    | set().union(*LABEL_WORDS.values())
    | set(LABELS)
)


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
    text: str
    pieces: tuple[Piece, ...]

    def of(self, kind: str) -> list[Piece]:
        return [p for p in self.pieces if p.kind == kind]

    def words(self) -> list[str]:
        return [p.value for p in self.pieces if p.kind == "word"]  # type: ignore[misc]


def _normalise(text: str) -> str:
    """Same-length clean-ups: subscript digits, apostrophes in doesn't, curly quotes."""
    text = text.translate(str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789"))
    return re.sub(r"n['’]t\b", "nt ", text)


def parse_answer(text: str) -> Answer:
    """Read an answer; raises :class:`ParseError` (with the column) for text that is not one."""
    text = _normalise(text)
    p = Parser(text, (), words=WORDS, what="an answer", hint=HINT)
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
                pieces.append(_value(p, label))
                continue
            if tok.text.lower() in WORDS:
                run.append(p.advance())
                continue
        label = _run_label(run)
        pieces.extend(_flush(p, run))
        pieces.append(_value(p, label))
    pieces.extend(_flush(p, run))
    if not pieces:
        raise ParseError("the answer has no point, number or word in it", text, 0, HINT)
    return Answer(text, tuple(pieces))


def _label(p: Parser) -> str | None:
    """``t =``, ``R:``, ``t1 =``, ``P(1) =`` (skipped, returning the part named), else None."""
    low = p.peek().text.lower()
    name = LABELS.get(low) or (LABELS.get(low[0]) if _T_INDEX.match(low) else None)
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
