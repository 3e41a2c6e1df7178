"""The token cursor every grammar here is built on, and the small result types they share."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from typing import Generic, TypeVar

import sympy as sp

from ..core.vector import Vec3
from ..errors import ParseError
from ..limits import MAX_TOTAL_DIGITS, check_expression
from ..record import frozen
from .tokens import Token, tokenize
from .values import Value, unwrap

VARIABLES = ("x", "y", "z", "t")
_KNOWN = frozenset(VARIABLES)
SYMBOLS: dict[str, sp.Symbol] = {name: sp.Symbol(name, real=True) for name in VARIABLES}
X, Y, Z, T = (SYMBOLS[n] for n in VARIABLES)

#: Words that end an expression (the objects' keywords); a grammar may add more.
KEYWORDS = frozenset(
    {"point", "through", "normal", "origin", "start", "from", "direction", "dir", "centre"}
    | {"center", "radius", "to", "and", "between", "corners", "in", "∈", "where", "for"}
)

_T = TypeVar("_T")


@lru_cache(maxsize=64)
def _keywords(words: tuple[str, ...]) -> frozenset[str]:
    """:data:`KEYWORDS` and a grammar's own ``words``, lower-cased (made once per grammar)."""
    return KEYWORDS | {w.lower() for w in words}


class Equation:
    """``lhs = rhs`` as sympy values (scalars or Vec3), with the columns it spans.

    The grammar makes it from its own values (:meth:`of`): ``terms`` holds them, and each side's
    sympy value is made when it is first asked for (a plane read off ``terms`` never needs it).
    """

    __slots__ = ("_lhs", "_rhs", "column", "end", "terms")

    def __init__(
        self, lhs: sp.Expr | Vec3 | None, rhs: sp.Expr | Vec3 | None, column: int = 0, end: int = 0
    ) -> None:
        self._lhs, self._rhs = lhs, rhs
        self.column, self.end = column, end
        self.terms: tuple[Value, Value] | None = None

    @classmethod
    def of(cls, lhs: Value, rhs: Value, column: int, end: int) -> Equation:
        eq = cls(None, None, column, end)
        eq.terms = (lhs, rhs)
        return eq

    @property
    def lhs(self) -> sp.Expr | Vec3:
        if self._lhs is None:
            self._lhs = unwrap(self.terms[0])  # type: ignore[index]
        return self._lhs

    @property
    def rhs(self) -> sp.Expr | Vec3:
        if self._rhs is None:
            self._rhs = unwrap(self.terms[1])  # type: ignore[index]
        return self._rhs

    def _key(self) -> tuple[object, ...]:
        return (self.lhs, self.rhs, self.column, self.end)

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        return self._key() == other._key()  # type: ignore[attr-defined]

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return (
            f"Equation(lhs={self.lhs!r}, rhs={self.rhs!r}, column={self.column!r}, "
            f"end={self.end!r})"
        )


@frozen
class Word:
    """A bare word in a sequence (``front``, ``miss``), lower-cased."""

    text: str
    column: int = 0


@dataclass(frozen=True, init=False)
class Located(Generic[_T]):
    """An item of a sequence and the columns [column, end) it came from."""

    value: _T
    column: int
    end: int

    def __init__(self, value: _T, column: int, end: int) -> None:
        # as Token's: the frozen dataclass's own __init__ sets each field through __setattr__
        d = self.__dict__
        d["value"], d["column"], d["end"] = value, column, end


Item = sp.Expr | Vec3 | Equation | Word


def _writes_basis(tokens: list[Token]) -> bool:
    """Whether a name i or j is among the tokens, or a k not followed by '(' (k(1, 0, 0) is a
    parameter); the last token is the end, never a name."""
    for k, tok in enumerate(tokens):
        if tok.kind == "name" and tok.text in ("i", "j", "k"):  # noqa: SIM102 - reads as said
            if tok.text != "k" or tokens[k + 1].kind != "(":
                return True
    return False


def _may_name_basis(text: str) -> bool:
    """Whether a name i, j or k can be among the tokens of ``text``: not in plain ASCII (no
    LaTeX, whose commands could make one) without an i, j or k in it."""
    return not (text.isascii() and "\\" not in text) or "i" in text or "j" in text or "k" in text


def _within_limits(text: str) -> bool:
    """Whether ``text`` surely passes :func:`check_expression`: plain ASCII (no LaTeX) of at
    most MAX_TOTAL_DIGITS characters, so fewer digits, with no ``sqrt`` (no square root)."""
    return (
        len(text) <= MAX_TOTAL_DIGITS
        and text.isascii()
        and "\\" not in text
        and "sqrt" not in text.lower()
    )


class Cursor:
    """A position in the tokens of ``text``, with look-ahead, matching and placed errors.

    ``variables`` are the names that become symbols (a subset of x, y, z, t); ``words`` are
    extra keywords that end an expression; ``what`` names the thing being read and ``hint`` says
    how to write it, for error messages.
    """

    def __init__(
        self,
        text: str,
        variables: Iterable[str] = VARIABLES,
        *,
        words: Iterable[str] = (),
        what: str = "an expression",
        hint: str = "",
    ) -> None:
        self.text = text
        self.variables = tuple(variables)
        if not _KNOWN.issuperset(self.variables):
            unknown = set(self.variables) - _KNOWN
            raise ValueError(f"unsupported variables {sorted(unknown)}: use some of {VARIABLES}")
        self.words = _keywords(tuple(words))
        self.what = what
        self.hint = hint
        self.tokens: list[Token] = tokenize(text)
        #: i, j, k are the unit vectors when the text writes a vector with them (3i − j + 2k)
        self.basis = _writes_basis(self.tokens) if _may_name_basis(text) else False
        if not _within_limits(text):
            check_expression(self.tokens)  # surds and digits, before sympy is asked
        self.i = 0
        if self.at("end"):
            raise ParseError(f"the input is empty: expected {what}", text, 0, hint)

    # ``self.i`` never passes the end token (the last), so the grammar's hottest lines read
    # ``self.tokens[self.i]`` for ``peek()``

    def peek(self, k: int = 0) -> Token:
        try:
            return self.tokens[self.i + k]
        except IndexError:  # past the end: the end token (the last) again
            return self.tokens[-1]

    @property
    def previous(self) -> Token | None:
        return self.tokens[self.i - 1] if self.i > 0 else None

    def advance(self) -> Token:
        tok = self.tokens[self.i]
        if tok.kind != "end":
            self.i += 1
        return tok

    def at(self, kind: str, text: str | None = None) -> bool:
        try:
            tok = self.tokens[self.i]
        except IndexError:  # past the end: the end token
            tok = self.tokens[-1]
        return tok.kind == kind and (text is None or tok.text == text)

    def accept(self, kind: str, text: str | None = None) -> Token | None:
        return self.advance() if self.at(kind, text) else None

    def at_word(self, *words: str) -> bool:
        return self.at_word_at(0, *words)

    def source(self, tok: Token) -> str:
        """The original text of a token (``text`` is normalised: ``−`` becomes ``-``)."""
        return self.text[tok.pos : tok.end]

    def at_word_at(self, k: int, *words: str) -> bool:
        """Whether the token ``k`` ahead is one of ``words`` (lower-cased)."""
        tok = self.peek(k)
        return tok.kind == "name" and tok.text.lower() in words

    def accept_word(self, *words: str) -> Token | None:
        return self.advance() if self.at_word(*words) else None

    def at_end(self) -> bool:
        return self.at("end")

    def error(
        self, message: str, where: Token | int | None = None, hint: str | None = None
    ) -> ParseError:
        """A ParseError at a token (default: the next one) or a column."""
        if where is None:
            where = self.peek()
        column = where.pos if isinstance(where, Token) else where
        return ParseError(message, self.text, column, self.hint if hint is None else hint)

    def expect(self, kind: str, text: str | None = None, message: str = "") -> Token:
        if self.at(kind, text):
            return self.advance()
        want = f"'{text or kind}'"
        raise self.error(message or f"expected {want} but found {self.peek()}")

    def expect_end(self) -> None:
        """Fail unless every token has been read."""
        if self.at_end():
            return
        if self.at(","):
            self.check_comma_decimal(self.i)
        tok = self.peek()
        raise self.error(f"unexpected {tok} after the end of {self.what}", tok)

    def tight_comma(self, index: int) -> bool:
        """Whether the ',' at token ``index`` touches a number on each side, as in 16,5."""
        tok = self.tokens[index]
        before, after = self.tokens[index - 1] if index else None, self.tokens[index + 1]
        return (
            before is not None
            and before.kind == "num"
            and after.kind == "num"
            and before.end == tok.pos
            and after.pos == tok.end
        )

    def check_comma_decimal(self, index: int) -> None:
        """Raise if the ',' at token ``index`` looks like a decimal comma (16,5 but not 1,2,3)."""
        later = self.tokens[index + 2] if index + 2 < len(self.tokens) else None
        if self.tight_comma(index) and not (later is not None and later.kind == ","):
            self.comma_decimal_error(index)

    def comma_decimal_error(self, index: int) -> None:
        tok, before, after = self.tokens[index], self.tokens[index - 1], self.tokens[index + 1]
        a, b = before.text, after.text
        hint = f"write {a}.{b} (or the notes' {a}·{b})"
        if len(b) == 3 and before.plain and after.plain:
            hint += f" for a decimal, or {a}{b} for a whole number"
        raise self.error(f"a comma cannot be a decimal point: '{a},{b}'", tok, hint)

    def skip_label(self) -> bool:
        """Skip a leading name such as ``P =``, ``P(t) =``, ``P(11/3) =``, ``v =``, ``Π:``, or
        the point named by its coordinates, ``(x, y, z) =`` (never ``x =``: an equation)."""
        tok = self.peek()
        if tok.kind == "(" and self.peek(1).kind == "name":  # the point named (x, y, z) =
            kinds = [self.peek(k).kind for k in range(8)]
            if kinds == ["(", "name", ",", "name", ",", "name", ")", "="] and [
                self.peek(k).text for k in (1, 3, 5)
            ] == ["x", "y", "z"]:
                self.i += 8
                return True
        if tok.kind != "name" or tok.text in VARIABLES or tok.text.lower() in self.words:
            return False
        if self.peek(1).kind in ("=", ":"):
            self.i += 2
            return True
        if self.peek(1).kind == "(":
            depth, k = 0, 1
            while self.peek(k).kind != "end":
                depth += {"(": 1, ")": -1}.get(self.peek(k).kind, 0)
                k += 1
                if depth == 0:
                    break
            if self.peek(k).kind == "=":
                self.i += k + 1
                return True
        return False

    def at_equation_start(self) -> bool:
        """Whether the next tokens read ``name =``, as in a new equation ``y = 0``."""
        return self.peek().kind == "name" and self.peek(1).kind == "="

    def end_column(self) -> int:
        """The column just after the last token read."""
        previous = self.previous
        return previous.end if previous else 0
