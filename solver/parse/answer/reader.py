"""Reading one stretch of an answer's text into pieces, on the project's parser
(:class:`solver.parse.Parser`): labels (``t =``, ``R:``, ``P(1) =``), runs of words and their
meaning, and values (a point, a number) with their digits as written."""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

from ...core.vector import Vec3
from ...errors import RaysolveError
from ...words import wording
from .. import KEYWORDS, Parser, Token
from .pieces import Piece
from .vocabulary import (
    AHEAD_ONLY,
    COORDINATES,
    LABEL_WORDS,
    LABELS,
    LATER,
    MEANINGS,
    NOT_AN_ENTRY,
    PARTS,
    T_INDEX,
    THEN,
    UNSAID,
    VECTOR_LABELS,
    WORDS,
    claims,
)
from .written import written

#: every word that ends an expression in an answer (the problem grammar's keywords and ours)
_ENDS = frozenset(KEYWORDS | {w.lower() for w in WORDS})


@lru_cache(maxsize=1)
def _known() -> tuple[frozenset[str], frozenset[str]]:
    """The answer's words and the words that end an expression, with every registered shape's
    noun (``[shape-nouns]``: 'it misses the cylinder'), read once."""
    nouns = {w.lower() for w in wording()["shape-nouns"].values()}
    return frozenset(WORDS | nouns), frozenset(_ENDS | nouns)


def read_pieces(text: str, how: str) -> list[Piece]:
    """The pieces of ``text``, read left to right; a ParseError (with ``how`` as its hint)
    for text that is not an answer."""
    p = Parser(text, (), what="an answer", hint=how)
    known, p.words = _known()  # the same set as words=WORDS gives, built once
    pieces: list[Piece] = []
    run: list[Token] = []
    # the values of the part read so far (index, label given with '='), and the words before
    # its first value, then after each: a label word labels the value before it or after it
    values: list[tuple[int, str | None]] = []
    gaps: list[list[str]] = [[]]
    while not p.at_end():
        tok = p.peek()
        if tok.kind in (",", ";") or (tok.kind == ":" and pieces and pieces[-1].kind == "number"):
            if tok.kind == ",":
                p.check_comma_decimal(p.i)
            p.advance()  # 't = 1: (…)': the t, then the point it is given with
            gaps[-1] = [t.text.lower() for t in run]
            pieces.extend(_flush(p, run))
            _relabel(pieces, values, gaps)
            values, gaps = [], [[]]
            continue
        label = at = None
        if tok.kind == "name":
            label, at = _label(p)
            if label is None and tok.text.lower() in known:
                run.append(p.advance())
                if p.peek().kind == ":":  # 'side: behind', 'points: (…)', 'Answer: …'
                    p.advance()
                continue
        gaps[-1] = [t.text.lower() for t in run]
        pieces.extend(_flush(p, run))
        if label in VECTOR_LABELS and label is not None and _at_coordinate(p):
            pieces.append(
                Piece("label", label, p.text[tok.pos : tok.end], tok.pos, None, (), None, False)
            )
            continue  # R: x = …, y = …, z = …
        values.append((len(pieces), label))
        gaps.append([])
        piece = _value(p, label)
        pieces.append(piece if at is None else replace(piece, at=at))  # P(2) = (…): its t
    gaps[-1] = [t.text.lower() for t in run]
    pieces.extend(_flush(p, run))
    _relabel(pieces, values, gaps)
    return pieces


def _relabel(pieces: list[Piece], values: list[tuple[int, str | None]], gaps) -> None:
    """Each value of one part labelled by the label words around it: a word before it
    (``first (…)``, ``enters at t = 3``), or after it (``(…) first``, ``(…) is hit first, then
    …``, ``t = 3 entry``) where nothing comes after the word, or a word such as 'then', 'and'
    or 'second' does; a label given with '=' other than t or P stays (``x =``, ``R =``)."""
    labels: list[str | None] = []
    for i, (_, given) in enumerate(values):
        ahead = _ahead(gaps[i], after_value=i > 0)
        back = _back(gaps[i + 1], before_value=i + 1 < len(values))
        labels.append(given if given not in (None, "t", "point") else ahead or back or given)
        if (
            ahead == labels[i] == "first"
            and i
            and labels[i - 1] is None
            and LATER & set(gaps[i + 1])
        ):
            labels[i - 1 :] = ["first", given]  # '(…) first (…) second': first is the one before
    for i, ((index, _), label) in enumerate(zip(values, labels, strict=True)):
        if pieces[index].label != label:
            pieces[index] = replace(pieces[index], label=label)
        if label == LABELS["n"] and "unit" in gaps[i]:  # 'unit normal (…)': it says its length is 1
            pieces[index] = replace(pieces[index], unit=True)


def _label_words(words: list[str]) -> list[tuple[int, str]]:
    return [
        (k, part)
        for k, w in enumerate(words)
        for part, ws in LABEL_WORDS.items()
        if w in ws and not (w in ("in", "into") and NOT_AN_ENTRY & set(words[k + 1 :]))
    ]


def _ahead(words: list[str], after_value: bool) -> str | None:
    """The part named by the last label word before a value; after another value, only one
    with no 'then' or 'and' after it ('(…) first and (…)': the first is the one before)."""
    found = [
        part for k, part in _label_words(words) if not (after_value and THEN & set(words[k + 1 :]))
    ]
    return found[-1] if found else None


def _back(words: list[str], before_value: bool) -> str | None:
    """The part named by a label word after a value: the first with nothing after it but
    filler, or with a 'then' or 'and' after it before the next value."""
    for k, part in _label_words(words):
        if words[k] in AHEAD_ONLY:
            continue
        if not before_value or THEN & set(words[k + 1 :]):
            return part
    return None


def _label(p: Parser) -> tuple[str | None, Piece | None]:
    """``t =``, ``R:``, ``t1 =``, ``x =``, ``P(1) =`` (skipped, returning the part named, and
    for ``P(1) =`` or ``P(t = 1) =`` the t it names, a number piece labelled t: None for
    ``P(t) =``)."""
    low = p.peek().text.lower()
    name = LABELS.get(low) or (LABELS.get(low[0]) if T_INDEX.match(low) else None)
    if name is None:
        return None, None
    if p.peek(1).kind in ("=", ":"):
        p.advance()
        p.advance()
        return name, None
    if p.peek(1).kind == "(" and name == "point":
        depth, k = 0, 1
        while p.peek(k).kind != "end":
            kind = p.peek(k).kind
            depth += {"(": 1, ")": -1}.get(kind, 0)
            if depth == 0:
                break
            k += 1
        if p.peek(k + 1).kind == "=":
            named = p.peek(2).text.lower() == "t" and p.peek(3).kind == "="  # P(t = 2/3) =
            at = _argument(p, p.i + (4 if named else 2), p.i + k)
            for _ in range(k + 2):
                p.advance()
            return name, at
    return None, None


def _argument(p: Parser, start: int, end: int) -> Piece | None:
    """The number between tokens ``start`` and ``end`` (P(2/3): 2/3) as a piece labelled t, or
    None when it is not one number (P(t), P(t1)); the parser is left where it was."""
    if start >= end:
        return None
    here = p.i
    p.i = start
    try:
        value = p.value()
        ends = p.i == end
    except RaysolveError:  # not a number the parser reads: no t (the label stays, as before)
        value, ends = None, False
    p.i = here
    if not ends or isinstance(value, Vec3) or value is None or value.free_symbols:
        return None
    tokens = p.tokens[start:end]
    first, last = tokens[0], tokens[-1]
    return Piece(
        "number",
        value,
        p.text[first.pos : last.end],
        first.pos,
        "t",
        (written(value, tokens),),
        None,
    )


def _at_coordinate(p: Parser) -> bool:
    """Whether the next tokens are ``x =`` (``y =``, ``z =``): a point by its coordinates."""
    return p.peek().text.lower() in COORDINATES and p.peek(1).kind in ("=", ":")


def _flush(p: Parser, run: list[Token]) -> list[Piece]:
    """A run of words → at most one word piece (its claim, :func:`claims`: negation is read
    there), or a ParseError if it says two things."""
    if not run:
        return []
    words = [t.text.lower() for t in run]
    start, end = run[0].pos, run[-1].end
    run.clear()
    said = claims(words)
    order = list(MEANINGS)
    strong = {"miss" if m == "parallel" else m for m in said if m is not None and m != "meet"}
    found = sorted(strong, key=order.index)
    if len(found) > 1:
        raise p.error(
            f"'{p.text[start:end]}' says both {found[0]} and {found[1]}: which is it?",
            start,
        )
    if not found:
        part = next((f"part-{name}" for name, ws in PARTS.items() if ws & set(words)), None)
        found = [part] if part else ["meet"] if "meet" in said else [UNSAID] if said else []
    return (
        [Piece("word", found[0], p.text[start:end], start, None, (), None, False)] if found else []
    )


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
        return Piece("point", value, source, tok.pos, label, comps, None, False)
    return Piece("number", value, source, tok.pos, label, (written(value, tokens),), None, False)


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
