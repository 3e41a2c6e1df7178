"""Reading one line of a working: which parts are maths and which are words, and each maths part
as a chain ``head = member = member …``, read by the problem parser (never evaluated as text).

Reading is in two stages, as pbrt intersects before it shades: :func:`read_line` finds the
structure once (token spans, labels such as ``P(3) =`` or ``n =``, runs of words), and
:meth:`Line.value` reads a span into sympy values with the names (n, v, L, R, P0, C, P, r, a, b, c)
bound to the values in force at that line. :class:`WorkParser` is the project's
:class:`~solver.parse.Parser` with three small extensions: names with values, ``a·b`` of two
vectors as their dot product, and ``‖v‖`` as a length.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

import sympy as sp

from ...core.exact import simplest
from ...core.vector import AXES, Vec3
from ...errors import ParseError, RaysolveError
from ...parse import VARIABLES, Parser, Token, tokenize
from ...parse import values as V
from ...parse.values import Term, Value, VecTerm
from .text import BarError, prepare
from .words import phrase

#: names that stand for vectors and numbers of the problem (P0 also as P₀, p0, P_0)
VECTORS = frozenset({"n", "v", "L", "R", "P0", "C", "P", "Q"})
SCALARS = frozenset({"r", "a", "b", "c"})
_COMPONENT = re.compile(r"([nvLRPC])_([xyz])\Z")
_COMBO = re.compile(r"[abc]{2,3}\Z")  # 4ac, ab: products of the quadratic's coefficients
_SUBSCRIPTS = str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789")
_P0 = {"p0", "P_0", "p_0", "P0"}


def canon(name: str) -> str:
    """A name as the working knows it: P₀, p0 and P_0 are P0."""
    name = name.translate(_SUBSCRIPTS)
    return "P0" if name in _P0 else name


def is_math_name(name: str) -> bool:
    """A name that belongs to the maths of a line (x, t, n, P0, v_z, 4ac's ac, sqrt2 …)."""
    name = canon(name)
    return (
        name in VECTORS
        or name in SCALARS
        or name in VARIABLES
        or bool(_COMPONENT.match(name))
        or bool(_COMBO.match(name))
        or all(c in "xyzt" for c in name)
        or name == "sqrt"
        or bool(re.match(r"sqrt\d+\Z", name))
    )


@dataclass(frozen=True)
class NamedVec(VecTerm):
    """A vector that came from a name (n, L …): a dot product of two names may have a value the
    student stated (``n·L = −1/√6``), which is then used instead of the one worked out."""

    name: str = ""


class WorkParser(Parser):
    """The problem parser, with names bound to values (``env``), stated dot products and lengths
    (``quantities``, keyed by their symbolic form), and ``symbolic`` mode, where every name is a
    plain symbol so that a formula (R = 2(n·L)n − L) can be compared with the notes' formula."""

    def __init__(self, text: str, words: frozenset[str], norms: frozenset[int]) -> None:
        super().__init__(text, VARIABLES, words=words, what=phrase("what"), hint=phrase("hint"))
        self.norms = norms
        self.env: Mapping[str, Value] = {}
        self.quantities: Mapping[sp.Expr, sp.Expr] = {}
        self.symbolic = False

    def span(self, start: int, end: int) -> Value:
        """The value of the tokens [start, end), which must be one expression."""
        whole = self.tokens
        stop = whole[end]
        self.tokens = [*whole[:end], Token("end", "", stop.pos, stop.pos)]
        self.i = start
        try:
            value = self.expression()
            if not self.at_end():
                tok = self.peek()
                raise self.error(phrase("unexpected", token=tok), tok)
        finally:
            self.tokens = whole
        return value

    def _atom(self) -> Value:
        tok = self.peek()
        if tok.kind == "(" and tok.pos in self.norms:
            return self._length(super()._atom(), tok)
        return super()._atom()

    def _length(self, inner: Value, tok: Token) -> Value:
        """‖inner‖: a vector's length (a stated one first), or a number's size."""
        if self.symbolic:
            if isinstance(inner, Term) and isinstance(inner.expr, sp.Symbol):
                return Term(sp.Symbol(f"‖{inner.expr.name}‖"), 1)
            raise self.error(phrase("formula-length"), tok)
        if isinstance(inner, NamedVec):
            key = sp.Symbol(f"‖{inner.name}‖")
            if key in self.quantities:
                return Term(self.quantities[key])
            if key**2 in self.quantities:
                return Term(simplest(sp.sqrt(self.quantities[key**2])))
        if isinstance(inner, VecTerm):
            comps = [c.expr for c in inner.items]
            if any(c.free_symbols for c in comps):
                raise self.error(phrase("length-variables"), tok)
            return Term(simplest(sp.sqrt(simplest(sum(c**2 for c in comps)))))
        if inner.expr.free_symbols:
            raise self.error(phrase("size-variables"), tok)
        return Term(sp.Abs(inner.expr))

    def _mul(self, a: Value, b: Value, tok: Token) -> Value:
        if isinstance(a, VecTerm) and isinstance(b, VecTerm):
            if isinstance(a, NamedVec) and isinstance(b, NamedVec):
                key = sp.Symbol(a.name) * sp.Symbol(b.name)
                if key in self.quantities:
                    return Term(self.quantities[key])
            total = Term(sp.Integer(0))
            for p, q in zip(a.items, b.items, strict=True):
                total = V.add(total, V.mul(p, q))
            return total
        return super()._mul(a, b, tok)

    def _name(self) -> Value:
        tok = self.peek()
        name = canon(tok.text)
        if name in VARIABLES:
            return super()._name()
        if self.symbolic and (name in VECTORS or name in SCALARS):
            self.advance()
            return Term(sp.Symbol(name), 1)
        found = self._named(name)
        if found is None:
            return super()._name()
        self.advance()
        return found

    def _named(self, name: str) -> Value | None:
        if name in self.env:
            return self.env[name]
        part = _COMPONENT.match(name)
        if part and isinstance(self.env.get(part.group(1)), VecTerm):
            return self.env[part.group(1)].items[AXES.index(part.group(2))]  # type: ignore[union-attr]
        if _COMBO.match(name) and all(isinstance(self.env.get(c), Term) for c in name):
            value: Term = self.env[name[0]]  # type: ignore[assignment]
            for c in name[1:]:
                value = V.mul(value, self.env[c])  # type: ignore[arg-type]
            return value
        return None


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

    @property
    def text(self) -> str:
        return " = ".join(m.text for m in self.members)


@dataclass(frozen=True)
class Words:
    """A run of words (lower-cased), such as 'so it hits from behind'."""

    words: tuple[str, ...]
    column: int


Part = Chain | Words


@dataclass
class Line:
    """A read line: its parts in order, and a parser per reading (two when it has ±)."""

    text: str
    parts: tuple[Part, ...]
    parsers: tuple[WorkParser, ...]
    _cache: dict = field(default_factory=dict, repr=False)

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
        self, span: Span, env: Mapping[str, Value], quantities: Mapping[sp.Expr, sp.Expr]
    ) -> tuple[sp.Expr | Vec3, ...]:
        """The value(s) of a span with names bound by ``env``: two for a span with ±."""
        out: list[sp.Expr | Vec3] = []
        for p in self.parsers:
            p.env, p.quantities, p.symbolic = env, quantities, False
            with V.sympy_guard():
                value = V.unwrap(p.span(span.start, span.end))
            if value not in out:
                out.append(value)
        return tuple(out)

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
    kinds = _classify(tokens)
    words = frozenset(t.text.lower() for t, k in zip(tokens, kinds, strict=True) if k == "word")
    parts = tuple(_parts(tokens, kinds, raw))
    parsers = tuple(WorkParser(text, words, prepared.norms) for text in prepared.texts)
    return Line(raw, parts, parsers)


def _classify(tokens: list[Token]) -> list[str]:
    """'word', 'punct' (a comma or colon among words) or 'math' for each token."""
    basic = [_basic(t) for t in tokens]
    for i, tok in enumerate(tokens[:-1]):  # sin(t), sqrt(2): a name touching '(' is maths,
        after = tokens[i + 1]  # so the parser says what it knows of it
        if basic[i] == "word" and after.kind == "(" and after.pos == tok.end:
            basic[i] = "math"
    kinds = list(basic)
    for i, tok in enumerate(tokens):
        if basic[i] != "math" or tok.kind != "name" or len(canon(tok.text)) != 1:
            continue
        before = basic[i - 1] if i else "edge"
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        after_kind = basic[i + 1] if after is not None and after.kind != "end" else "edge"
        lone = before in ("word", "edge", "punct") and after_kind in ("word", "edge")
        article = tok.text == "a" and after_kind == "word"
        if lone or article:
            kinds[i] = "word"
    for i, tok in enumerate(tokens):  # a comma or colon between two words is punctuation
        if tok.kind in (",", ";", ":") and ((i and kinds[i - 1] == "word") or tok.kind == ":"):
            kinds[i] = "punct"
    return kinds


def _basic(tok: Token) -> str:
    if tok.kind == "end":
        return "edge"
    if tok.kind == "name":
        return "math" if is_math_name(tok.text) else "word"
    if tok.kind == ":":
        return "punct"
    return "math"


def _parts(tokens: list[Token], kinds: list[str], raw: str) -> list[Part]:
    parts: list[Part] = []
    i, n = 0, len(tokens) - 1  # the last token is 'end'
    while i < n:
        j = i
        if kinds[i] in ("word", "punct"):
            while j < n and kinds[j] in ("word", "punct"):
                j += 1
            run = zip(tokens[i:j], kinds[i:j], strict=True)
            found = tuple(t.text.lower() for t, k in run if k == "word")
            if found:
                parts.append(Words(found, tokens[i].pos))
        else:
            while j < n and kinds[j] == "math":
                j += 1
            parts.extend(_clauses(tokens, i, j, raw))
        i = j
    return parts


def _clauses(tokens: list[Token], start: int, end: int, text: str) -> list[Chain]:
    """Split a run of maths at top-level commas into chains; each chain at top-level '='."""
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
    relation = None
    depth = 0
    for k in range(start, end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and tokens[k].kind == "rel":
            if k + 1 >= end:
                message = phrase("relation-empty", relation=tokens[k].text)
                raise ParseError(message, text, tokens[k].pos, phrase("hint"))
            relation = (tokens[k].text, _span(tokens, k + 1, end, text))
            end = k
            break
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
    return Chain(tuple(members), label, continued, relation)


def _span(tokens: list[Token], start: int, end: int, text: str) -> Span:
    first, last = tokens[start], tokens[end - 1]
    return Span(start, end, text[first.pos : last.end], first.pos)


def _label(tokens: list[Token], head: Span, text: str) -> Label | None:
    """``t``, ``n``, ``v_z`` … alone, or ``P(…)`` / ``Q(…)``, before the first '='."""
    first = tokens[head.start]
    if first.kind != "name":
        return None
    name = canon(first.text)
    labelled = name in VECTORS or name in SCALARS or name in VARIABLES or _COMPONENT.match(name)
    if not labelled:
        return None
    if head.end - head.start == 1:
        return Label(name)
    if (
        name in ("P", "Q")
        and tokens[head.start + 1].kind == "("
        and tokens[head.end - 1].kind == ")"
    ):
        depth = 0
        for k in range(head.start + 1, head.end):
            depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
            if depth == 0 and k != head.end - 1:
                return None  # P(1)(2): not one bracket
        if head.end - 1 <= head.start + 2:
            return None
        return Label(name, _span(tokens, head.start + 2, head.end - 1, text))
    return None
