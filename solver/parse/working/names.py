"""The project parser with names: :class:`WorkParser` is :class:`~solver.parse.Parser` with three
small extensions for a working — names bound to values (n, v, L, R, P0, C, P, r, a, b, c), ``a·b``
of two vectors as their dot product, and ``‖v‖`` as a length — and a ``symbolic`` mode in which
every name is a plain symbol, so that a formula can be compared with the notes' formula. Nothing
is ever evaluated as text: values are built by the parser's own rules. :func:`classify` says
which tokens of a line are maths (a name the working knows, a number, an operator) and which are
words.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

from ...core.exact import simplest
from ...core.vector import AXES
from .. import VARIABLES, Parser, Token
from .. import values as V
from ..tokens import SUBSCRIPTS
from ..values import Term, Value, VecTerm
from .text import phrase

#: names that stand for vectors and numbers of the problem (P0 also as P₀, p0, P_0)
VECTORS = frozenset({"n", "v", "L", "R", "P0", "C", "P", "Q"})
SCALARS = frozenset({"r", "a", "b", "c", "Δ"})
#: names a shape's own derivation gives its values (a cylinder's axis A, u, w = P0 − A and the
#: parts v⊥, w⊥ across it; a triangle's corners and its edge tests AB, BC, CA): bound only where
#: the problem's solution graph has them (``Kind.graph``)
DERIVED = frozenset({"A", "B", "u", "w", "v_perp", "w_perp", "AB", "BC", "CA"})
_COMPONENT = re.compile(r"([nvLRPC])_([xyz])\Z")
_COMBO = re.compile(r"[abc]{2,3}\Z")  # 4ac, ab: products of the quadratic's coefficients
_SUBSCRIPTS = str.maketrans(SUBSCRIPTS, "0123456789")
_P0 = {"p0", "P_0", "p_0", "P0"}
#: a value of t named by a subscript: t_in, t_out, t₁ (t1), t_x, t_min …
T_NAMED = re.compile(r"t(?:_[A-Za-z0-9]+|[0-9]+)\Z")


def canon(name: str) -> str:
    """A name as the working knows it: P₀, p0 and P_0 are P0; D is Δ."""
    name = name.translate(_SUBSCRIPTS)
    if name in ("v_", "w_"):  # v⊥ (⊥ is read as '_'), v_perp
        return name + "perp"
    if name == "D":  # the discriminant, as many write Δ
        return "Δ"
    return "P0" if name in _P0 else name


def is_math_name(name: str) -> bool:
    """A name that belongs to the maths of a line (x, t, n, P0, v_z, 4ac's ac, sqrt2 …)."""
    name = canon(name)
    return (
        name in VECTORS
        or name in SCALARS
        or name in DERIVED
        or name in VARIABLES
        or bool(_COMPONENT.match(name))
        or bool(_COMBO.match(name))
        or bool(T_NAMED.match(name))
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

    def span(self, start: int, end: int, moved: Mapping[int, Fraction] | None = None) -> Value:
        """The value of the tokens [start, end), which must be one expression; ``moved``: the
        numbers (by token index) read as moved by an amount."""
        whole = self.tokens
        stop = whole[end]
        tokens = [*whole[:end], Token("end", "", stop.pos, stop.pos)]
        for i, h in (moved or {}).items():
            tokens[i] = _moved(tokens[i], h)
        self.tokens = tokens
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
        if isinstance(a, VecTerm) and isinstance(b, VecTerm) and tok.typed == "×":
            return _cross(a, b)  # (B − A) × (C − A): a triangle's normal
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
        if self.symbolic and (name in VECTORS or name in SCALARS or name in DERIVED):
            self.advance()
            return Term(sp.Symbol(name), 1)
        if self.symbolic and _COMBO.match(name):  # 4ac: a·c, as its value is read
            self.advance()
            return Term(sp.Mul(*(sp.Symbol(c) for c in name)), len(name))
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


def _moved(tok: Token, h: Fraction) -> Token:
    """A number token read as moved by ``h`` (its text, where it was written, kept)."""
    exact = tok.exact + h  # type: ignore[operator]
    value = sp.Rational(exact.numerator, exact.denominator)
    return Token("num", tok.text, tok.pos, tok.end, value, tok.plain, tok.newline, tok.typed, exact)


def _cross(a: VecTerm, b: VecTerm) -> VecTerm:
    """a × b of two written or named vectors (each component by the parser's own rules)."""
    p, q = a.items, b.items
    parts = []
    for i, j in ((1, 2), (2, 0), (0, 1)):
        parts.append(V.add(V.mul(p[i], q[j]), V.mul(p[j], q[i]), -1))
    return VecTerm(tuple(parts))


# ----- which tokens of a line are maths ---------------------------------------------------------


def classify(tokens: list[Token], basis: bool = False) -> list[str]:
    """'word', 'punct' (a comma or colon among words) or 'math' for each token; ``basis``: the
    line writes vectors with i, j, k (5/3 i − 4/3 k), which are then maths."""
    units = ("i", "j", "k") if basis else ()
    basic = ["math" if t.kind == "name" and t.text in units else _basic(t) for t in tokens]
    _prose_brackets(tokens, basic)
    for i, tok in enumerate(tokens[:-1]):  # "sqrt of a negative": the word, not a root of a value
        if (tok.kind == "sqrt" or tok.text == "sqrt") and basic[i + 1] == "word":
            basic[i] = "word"
    for i, tok in enumerate(tokens[:-1]):  # sin(t), sqrt(2): a name touching '(' is maths,
        after = tokens[i + 1]  # so the parser says what it knows of it (point(s) is words)
        if basic[i] == "word" and after.kind == "(" and after.pos == tok.end:
            basic[i] = "math" if basic[i + 1] != "punct" else "word"
    kinds = list(basic)
    for i, tok in enumerate(tokens):
        if basic[i] != "math" or tok.kind != "name" or len(canon(tok.text)) != 1:
            continue
        before = basic[i - 1] if i else "edge"
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        after_kind = basic[i + 1] if after is not None and after.kind != "end" else "edge"
        if after is not None and after.kind in (",", ";", ":") and before != "edge":
            after_kind = "edge"  # "the terms in t:", "the smallest exit t,": a word
        elif after is not None and after.kind == ":" and before == "edge" and tok.text in AXES:
            after_kind = "edge"  # "x: t = 4 and t = 9": the axis a line is about, a heading
        lone = before in ("word", "edge", "punct") and after_kind in ("word", "edge")
        article = tok.text == "a" and after_kind == "word"
        if lone or article:
            kinds[i] = "word"
    for i, tok in enumerate(tokens):  # a comma or colon between two words is punctuation
        if tok.kind in (",", ";", ":") and ((i and kinds[i - 1] == "word") or tok.kind == ":"):
            kinds[i] = "punct"
    return kinds


def _prose_brackets(tokens: list[Token], kinds: list[str]) -> None:
    """A bracket in a sentence around words or a step of its own — "(t < 0: behind the start)",
    "(‖v‖ = √3)" — is punctuation: what is inside is read as words and steps of their own."""
    opens: list[int] = []
    for k, tok in enumerate(tokens):
        if tok.kind == "(":
            opens.append(k)
        elif tok.kind == ")" and opens:
            start, depth, prose = opens.pop(), 0, False
            for j in range(start + 1, k):
                depth += {"(": 1, ")": -1}.get(tokens[j].kind, 0)
                direct = depth == 0 and tokens[j].kind in ("=", ":", ";", "rel")
                prose = prose or direct or (depth == 0 and kinds[j] == "word")
            if prose:
                kinds[start] = kinds[k] = "punct"
                if _worded(tokens, kinds, start, k):  # (n·(edge × (P − corner)) ≥ 0 for AB …)
                    for j in range(start + 1, k):
                        kinds[j] = "word" if tokens[j].kind == "name" else "punct"


def _worded(tokens: list[Token], kinds: list[str], start: int, end: int) -> bool:
    """A bracket of words with a formula in it whose terms are words (``n·(edge × (P −
    corner))``): a rule said in words, not a value (a bracket of words right after an
    operator)."""
    return any(
        tokens[j].kind == "(" and kinds[j] == "punct" and tokens[j - 1].kind == "op"
        for j in range(start + 2, end)
    )


def _basic(tok: Token) -> str:
    if tok.kind == "end":
        return "edge"
    if tok.kind == "name":
        return "math" if is_math_name(tok.text) else "word"
    if tok.kind == ":":
        return "punct"
    return "math"
