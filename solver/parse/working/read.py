"""Reading one line of a working: which parts are maths and which are words, and each maths part
as a chain ``head = member = member …``, read by the problem parser (never evaluated as text).

Reading is in two stages, as pbrt intersects before it shades: :func:`read_line` finds the
structure once (token spans, labels such as ``P(3) =`` or ``n =``, runs of words), and
:meth:`Line.values` reads a span into sympy values with the names bound to the values in force at
that line, through :class:`~.names.WorkParser`. How each number was written (its decimal
places, the text of each component of a bracket) is read here too, and :func:`written_at` makes
the :class:`~solver.parse.answer.Written` the number rule reads with the answer reader's own
:func:`~solver.parse.answer.literal`, so ``x = 1.66`` is the same number, written the same way,
in a working and in an answer.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from decimal import Decimal
from fractions import Fraction

import sympy as sp

from ...core.exact import sign
from ...core.vector import Vec3
from ...errors import ParseError, RaysolveError
from .. import VARIABLES, Token, tokenize
from .. import values as V
from ..answer.reader import _components
from ..answer.vocabulary import T_ENTRY, T_EXIT
from ..answer.written import Written, literal, written
from ..letters import writes_basis
from ..values import Term, Value
from .clauses import clause_ends, component_of
from .names import (
    _COMPONENT,
    DERIVED,
    SCALARS,
    T_NAMED,
    VECTORS,
    WorkParser,
    canon,
    classify,
)
from .text import BarError, phrase, prepare

# ----- the structure of a line -------------------------------------------------------------------


@dataclass(frozen=True)
class Span:
    """Tokens [start, end) of the line, and the text they came from."""

    start: int
    end: int
    text: str
    column: int


@dataclass(frozen=True)
class Label:
    """The name a chain gives a value to: ``t``, ``n``, ``P`` or ``P(3)`` (``arg`` is the 3)."""

    name: str
    arg: Span | None = None


@dataclass(frozen=True)
class Chain:
    """``head = m1 = m2 …``: ``label`` when the head names a value, else the head is
    ``members[0]``; ``continued`` when the line starts with '=' (the last line's chain goes on)."""

    members: tuple[Span, ...]
    label: Label | None = None
    continued: bool = False
    relation: tuple[str, Span] | None = None  # a trailing "> 0", as in n·v = 3 > 0
    more: tuple[tuple[str, Span], ...] = ()  # the relations after it: 0 ≤ 3 ≤ 4
    clause: int = 0  # which clause of its sentence (split at ':', ';' and brackets of words)

    @property
    def text(self) -> str:
        return " = ".join(m.text for m in self.members)


@dataclass(frozen=True)
class Words:
    """A run of words (lower-cased), such as 'so it hits from behind'."""

    words: tuple[str, ...]
    column: int
    clause: int = 0


Part = Chain | Words


@dataclass
class Line:
    """A read line: its parts in order, and a parser per reading (two when it has ±)."""

    text: str
    parts: tuple[Part, ...]
    parsers: tuple[WorkParser, ...]

    @property
    def chains(self) -> list[Chain]:
        return [p for p in self.parts if isinstance(p, Chain)]

    @property
    def words(self) -> list[str]:
        return [w for p in self.parts if isinstance(p, Words) for w in p.words]

    @property
    def has_pm(self) -> bool:
        return len(self.parsers) > 1

    def values(
        self,
        span: Span,
        env: Mapping[str, Value],
        quantities: Mapping[sp.Expr, sp.Expr],
        moved: Mapping[int, Fraction] | None = None,
    ) -> tuple[sp.Expr | Vec3, ...]:
        """The value(s) of a span with names bound by ``env``: two for a span with ±.
        ``moved``: numbers read as moved by an amount (by token index), as a decimal known to
        its last digit may be."""
        out: list[sp.Expr | Vec3] = []
        for p in self.parsers:
            p.env, p.quantities, p.symbolic = env, quantities, False
            with V.sympy_guard():
                value = V.unwrap(p.span(span.start, span.end, moved))
            if value not in out:
                out.append(value)
        return tuple(out)

    def argument(self, span: Span) -> Span | None:
        """The argument of ``P(…)`` written as the whole span (``P(−0.5)``), else None."""
        return _argument(self.parsers[0].tokens, span, self.text)

    def decimals(self, span: Span) -> list[tuple[int, Written]]:
        """Each decimal written in a span (not one with an exponent): its token index and how
        it was written, as the answer reader reads it."""
        out = []
        for i in range(span.start, span.end):
            tok = self.parsers[0].tokens[i]
            if tok.kind != "num" or tok.exact is None or "e" in tok.text.lower():
                continue
            written = literal(tok.value, tok.text, tok.plain, False)
            if written.literal == "decimal":
                out.append((i, written))
        return out

    def formula(self, span: Span) -> sp.Expr | None:
        """The span with every name a symbol (R = 2(n·L)n − L → 2·L·n² − L), or None when it
        mixes names with written-out vectors (those are read by value instead)."""
        p = self.parsers[0]
        p.env, p.quantities, p.symbolic = {}, {}, True
        try:
            with V.sympy_guard():
                value = p.span(span.start, span.end)
        except RaysolveError:
            return None
        finally:
            p.symbolic = False
        return value.expr if isinstance(value, Term) else None


def read_line(raw: str) -> Line:
    """The structure of one line; raises ParseError for a line that cannot be read."""
    try:
        prepared = prepare(raw)
    except BarError as err:
        raise ParseError(phrase("lone-bar"), raw, err.column, phrase("bar-hint")) from None
    tokens = tokenize(prepared.text)
    kinds = classify(tokens, writes_basis(prepared.text))
    words = frozenset(t.text.lower() for t, k in zip(tokens, kinds, strict=True) if k == "word")
    words -= {"t"}  # "the value of t where ‖v‖²t² + …": the prose's t is the maths' t
    parts = tuple(_parts(tokens, kinds, raw))
    parsers = tuple(WorkParser(text, words, prepared.norms) for text in prepared.texts)
    return Line(raw, parts, parsers)


def _parts(tokens: list[Token], kinds: list[str], raw: str) -> list[Part]:
    """The line's runs of words and chains, each with the number of its clause: a sentence's
    clauses end at ':' and ';' and at a bracket round words ("(this point is outside the box)")."""
    parts: list[Part] = []
    i, n, clause = 0, len(tokens) - 1, 0  # the last token is 'end'
    while i < n:
        j = i
        if kinds[i] in ("word", "punct"):
            words: list[str] = []
            start = tokens[i].pos
            while j < n and kinds[j] in ("word", "punct"):
                if kinds[j] == "word":
                    words.append(tokens[j].text.lower())
                elif tokens[j].kind in (":", ";", "(", ")"):
                    if words:
                        parts.append(Words(tuple(words), start, clause))
                    words, start, clause = [], tokens[j].end, clause + 1
                j += 1
            if words:
                parts.append(Words(tuple(words), start, clause))
        else:
            while j < n and kinds[j] == "math":
                j += 1
            ends = clause_ends(tokens, i, j)  # a ';' among the maths ends a clause too
            for c in _clauses(tokens, i, j, raw):
                named = (
                    component_of(getattr(parts[-1], "words", None), c)
                    if parts and c.label
                    else None
                )
                c = replace(c, label=Label(named)) if named else c  # the z-value of v = −0·5
                parts.append(replace(c, clause=clause + sum(k < c.members[0].start for k in ends)))
            clause += len(ends)
        i = j
    return parts


def _clauses(tokens: list[Token], start: int, end: int, text: str) -> list[Chain]:
    """Split a run of maths at top-level commas into chains; each chain at top-level '='."""
    out: list[Chain] = []
    for chain in _split(tokens, start, end, text):
        listed = out and chain.label is None and len(chain.members) == 1 and _is_t(out[-1])
        span = chain.members[0]  # t = 1, 2: the 2 is a t too; t = 1, (2, 0, −2): a point
        if listed and _components(tokens[span.start : span.end]) is None:
            chain = Chain(chain.members, out[-1].label)
        out.append(chain)
    return out


def _is_t(chain: Chain) -> bool:
    return chain.label is not None and chain.label.name == "t" and not chain.continued


def _split(tokens: list[Token], start: int, end: int, text: str) -> list[Chain]:
    out: list[Chain] = []
    depth, begin = 0, start
    for k in range(start, end + 1):
        kind = tokens[k].kind if k < end else ","
        depth += {"(": 1, ")": -1}.get(kind, 0)
        if depth == 0 and kind in (",", ";"):
            if k > begin:
                out.append(_chain(tokens, begin, k, text))
            begin = k + 1
        elif depth == 0 and k > begin + 2 and _starts_equation(tokens, k):
            out.append(_chain(tokens, begin, k, text))  # x = 1 + t y = 0: a space is enough
            begin = k
    return out


def _starts_equation(tokens: list[Token], k: int) -> bool:
    """``y =`` after a space, where the value before it has ended (as the parser reads it)."""
    tok, before = tokens[k], tokens[k - 1]
    return (
        tok.kind == "name"
        and canon(tok.text) in VARIABLES
        and tokens[k + 1].kind == "="
        and before.end < tok.pos
        and before.kind in ("num", "name", ")", "sup")
        and any(t.kind == "=" for t in tokens[:k])
    )


def _chain(tokens: list[Token], start: int, end: int, text: str) -> Chain:
    relations, depth = [], 0
    for k in range(start, end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and tokens[k].kind == "rel":
            relations.append(k)
    compared = []
    for n, k in enumerate(relations):  # a ≤ b ≤ c: b after the first, c after the second
        stop = relations[n + 1] if n + 1 < len(relations) else end
        if k + 1 >= stop:
            message = phrase("relation-empty", relation=tokens[k].typed or tokens[k].text)
            raise ParseError(message, text, tokens[k].pos, phrase("hint"))
        compared.append((tokens[k].text, _span(tokens, k + 1, stop, text)))
    relation = compared[0] if compared else None
    end = relations[0] if relations else end
    cuts, depth = [], 0
    for k in range(start, end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and tokens[k].kind == "=":
            cuts.append(k)
    continued = bool(cuts) and cuts[0] == start
    bounds = [start - 1, *cuts, end] if not continued else [*cuts, end]
    members = []
    for a, b in zip(bounds, bounds[1:], strict=False):
        if b - a <= 1:
            tok = tokens[min(b, end - 1)] if b < len(tokens) else tokens[-1]
            raise ParseError(phrase("equals-empty"), text, tok.pos, phrase("hint"))
        members.append(_span(tokens, a + 1, b, text))
    label = _label(tokens, members[0], text) if len(members) > 1 and not continued else None
    if label is not None:
        members = members[1:]
    return Chain(tuple(members), label, continued, relation, tuple(compared[1:]))


def _span(tokens: list[Token], start: int, end: int, text: str) -> Span:
    first, last = tokens[start], tokens[end - 1]
    return Span(start, end, text[first.pos : last.end], first.pos)


def _label(tokens: list[Token], head: Span, text: str) -> Label | None:
    """``t``, ``n``, ``v_z`` … alone, or ``P(…)`` / ``Q(…)``, before the first '='."""
    first = tokens[head.start]
    if first.kind != "name":
        return None
    name = canon(first.text)
    if T_NAMED.match(name) and head.end - head.start == 1:  # t₁ = 2: a value of t, named;
        return Label(name if name in T_ENTRY | T_EXIT else "t")  # t_in = 5: the entry's t
    labelled = name in VECTORS or name in SCALARS or name in DERIVED or name in VARIABLES
    labelled = labelled or _COMPONENT.match(name)
    if not labelled:
        return None
    if head.end - head.start == 1:
        return Label(name)
    arg = _argument(tokens, head, text)
    return Label(name, arg) if arg is not None else None


def _argument(tokens: list[Token], head: Span, text: str) -> Span | None:
    """The argument of ``P(…)`` (or ``Q(…)``) when ``head`` is that and nothing more: the t
    the point is at."""
    first = tokens[head.start]
    if first.kind != "name" or canon(first.text) not in ("P", "Q") or head.end - head.start < 4:
        return None
    if tokens[head.start + 1].kind != "(" or tokens[head.end - 1].kind != ")":
        return None
    depth = 0
    for k in range(head.start + 1, head.end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and k != head.end - 1:
            return None  # P(1)(2), P(1) + (2, 0, 0): not one bracket
    return _span(tokens, head.start + 2, head.end - 1, text)


# ----- how each number was written -------------------------------------------------------------

Places = tuple[int | None, ...]  # per component (one for a number): decimal places, or exact


def places_of(line: Line, span: Span) -> Places:
    """How many decimal places each component of a span is written with (None: exact)."""
    tokens = line.parsers[0].tokens[span.start : span.end]
    groups = _components(tokens)
    if groups is not None:  # a bracket's expression (1 + 0.6) is the number it is worth
        return tuple(
            None if [t.kind for t in g].count("num") > 1 else _number_places(g) for g in groups
        )
    return (_number_places(tokens),)


def _number_places(tokens: list[Token]) -> int | None:
    """A decimal number (with an optional sign): its places, as the answer reader reads its
    digits. An expression with decimals in it (``1 + 0.67``, ``-2(0.67)``) is known to the
    places of its least precise decimal. None: exact (no decimal written; a number with an
    exponent, ``2e-3``, is read as exact here)."""
    read = [literal(t.value, t.text, t.plain, False) for t in tokens if t.kind == "num"]
    found = [w.places for w in read if w.literal == "decimal" and "e" not in w.text.lower()]
    return min(found) if found else None


def written_of(line: Line, span: Span, value: sp.Expr | Vec3) -> tuple[Written, ...]:
    """How each component of a span worth ``value`` was written, as the answer reader reads a
    value's digits (each component of one bracket; a vector worked out, as exact); none for a
    span written in the working's names (P0 + v, 2(n·L)n − L), which no answer reader reads."""
    tokens = line.parsers[0].tokens[span.start : span.end]
    if any(t.kind == "name" and t.text not in _READ_NAMES for t in tokens):
        return ()
    if not isinstance(value, Vec3):
        return (written(value, tokens),)
    groups = _components(tokens) or [[], [], []]
    return tuple(written(c, g) for c, g in zip(value, groups, strict=True))


#: the names an answer's value may be written with (√ as sqrt, and i, j, k)
_READ_NAMES = frozenset({"sqrt", "i", "j", "k"})


def component_texts(line: Line, span: Span) -> tuple[str, ...] | None:
    """The text of each component of a span written as one bracket (a, b, c), else None."""
    groups = _components(line.parsers[0].tokens[span.start : span.end])
    if groups is None or any(not g for g in groups):
        return None
    return tuple(line.text[g[0].pos : g[-1].end] for g in groups)


def written_at(value: sp.Expr, places: int | None) -> Written:
    """The number a component stands for, as the number rule reads it: its value written to
    ``places`` decimal places (a decimal literal, read by the answer reader's :func:`literal`),
    or an exact form (``places`` None, or a value that is not a rational)."""
    if places is None or not getattr(value, "is_Rational", False):
        return Written(value)
    d = Decimal(int(value.p)) / Decimal(int(value.q))
    text = format(abs(d).quantize(Decimal(1).scaleb(-places)), "f")
    return literal(value, text, False, sign(value) < 0)
