"""Reading one stretch of an answer's text into pieces, on the project's parser
(:class:`solver.parse.Parser`): labels (``t =``, ``R:``, ``P(1) =``), runs of words and their
meaning, and values (a point, a number) with their digits as written."""

from __future__ import annotations

from ...core.vector import Vec3
from .. import KEYWORDS, Parser, Token
from .pieces import Piece
from .vocabulary import (
    COORDINATES,
    LABEL_WORDS,
    LABELS,
    MEANINGS,
    NEGATIVE,
    PARTS,
    T_INDEX,
    VECTOR_LABELS,
    WORDS,
)
from .written import written

#: every word that ends an expression in an answer (the problem grammar's keywords and ours)
_ENDS = frozenset(KEYWORDS | {w.lower() for w in WORDS})


def read_pieces(text: str, how: str) -> list[Piece]:
    """The pieces of ``text``, read left to right; a ParseError (with ``how`` as its hint)
    for text that is not an answer."""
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
                if p.peek().kind == ":":  # 'side: behind', 'points: (…)', 'Answer: …'
                    p.advance()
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
        part = next((f"part-{name}" for name, ws in PARTS.items() if ws & set(words)), None)
        return [Piece("word", part, p.text[start:end], start)] if part else []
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
