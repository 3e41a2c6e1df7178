"""The expression grammar: a recursive-descent :class:`Parser` over the tokens, building sympy.

Grammar (``·``, ``×``, ``*`` and juxtaposition all multiply)::

    sequence   := item ((',' | ';' | 'and' | newline) item)*
    item       := word | expression ['=' expression]
    equation   := expression '=' expression
    expression := term (('+' | '-') term)*
    term       := unary (('*' | '/') unary | power)*      -- 2y, t(1, 0, -2), 2√3
    unary      := ('+' | '-')* power
    power      := postfix ('^' ('+' | '-')* postfix)*    -- right-associative, exponents 0…4
    postfix    := atom ('²' | '³' | …)*
    atom       := number | variable | '(' expression [',' expression ',' expression] ')'
                | ('√' | 'sqrt') (atom | '-' atom)

Values are exact: numbers are Rationals, only x, y, z, t become Symbols (real), square roots are
of rational numbers only. Nothing here ever evaluates text.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Generic, TypeVar

import sympy as sp

from ..core.vector import Vec3
from ..errors import LimitError, ParseError
from . import values as V
from .tokens import Token, tokenize
from .values import Term, Value, VecTerm, unwrap

VARIABLES = ("x", "y", "z", "t")
SYMBOLS: dict[str, sp.Symbol] = {name: sp.Symbol(name, real=True) for name in VARIABLES}
X, Y, Z, T = (SYMBOLS[n] for n in VARIABLES)

#: Words that end an expression (the objects' keywords); a Parser may add more.
KEYWORDS = frozenset(
    {"point", "through", "normal", "origin", "start", "from", "direction", "dir", "centre"}
    | {"center", "radius", "to", "and", "between", "corners", "in", "where"}
)

_SQRT_NAME = re.compile(r"sqrt(\d+)\Z")
_VAR_DIGITS = re.compile(r"([xyzt])(\d+)\Z")
_T = TypeVar("_T")


@dataclass(frozen=True)
class Equation:
    """``lhs = rhs`` as sympy values (scalars or Vec3), with the columns it spans."""

    lhs: sp.Expr | Vec3
    rhs: sp.Expr | Vec3
    column: int = 0
    end: int = 0


@dataclass(frozen=True)
class Word:
    """A bare word in a sequence (``front``, ``miss``), lower-cased."""

    text: str
    column: int = 0


@dataclass(frozen=True)
class Located(Generic[_T]):
    """An item of a sequence and the columns [column, end) it came from."""

    value: _T
    column: int
    end: int


Item = sp.Expr | Vec3 | Equation | Word


class Parser:
    """A cursor over the tokens of ``text`` with the grammar's rules as methods.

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
        unknown = set(self.variables) - set(VARIABLES)
        if unknown:
            raise ValueError(f"unsupported variables {sorted(unknown)}: use some of {VARIABLES}")
        self.words = KEYWORDS | {w.lower() for w in words}
        self.what = what
        self.hint = hint
        self.tokens: list[Token] = tokenize(text)
        self.i = 0
        if self.at("end"):
            raise ParseError(f"the input is empty: expected {what}", text, 0, hint)

    # ----- the cursor -------------------------------------------------------------------------

    def peek(self, k: int = 0) -> Token:
        return self.tokens[min(self.i + k, len(self.tokens) - 1)]

    @property
    def previous(self) -> Token | None:
        return self.tokens[self.i - 1] if self.i > 0 else None

    def advance(self) -> Token:
        tok = self.tokens[self.i]
        if tok.kind != "end":
            self.i += 1
        return tok

    def at(self, kind: str, text: str | None = None) -> bool:
        tok = self.peek()
        return tok.kind == kind and (text is None or tok.text == text)

    def accept(self, kind: str, text: str | None = None) -> Token | None:
        return self.advance() if self.at(kind, text) else None

    def at_word(self, *words: str) -> bool:
        tok = self.peek()
        return tok.kind == "name" and tok.text.lower() in words

    def accept_word(self, *words: str) -> Token | None:
        return self.advance() if self.at_word(*words) else None

    def at_end(self) -> bool:
        return self.at("end")

    def error(self, message: str, where: Token | int | None = None, hint: str | None = None):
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
        raise self.error(
            f"a comma cannot be a decimal point: '{before.text},{after.text}'",
            tok,
            f"write {before.text}.{after.text} (or the notes' {before.text}·{after.text})",
        )

    def skip_label(self) -> bool:
        """Skip a leading name such as ``P =``, ``P(t) =``, ``v =``, ``Π:`` (not ``x =``)."""
        tok = self.peek()
        if tok.kind != "name" or tok.text in VARIABLES or tok.text.lower() in self.words:
            return False
        if self.peek(1).kind in ("=", ":"):
            self.i += 2
            return True
        if [self.peek(k).kind for k in (1, 3, 4)] == ["(", ")", "="] and self.peek(2).text == "t":
            self.i += 5
            return True
        return False

    # ----- public grammar ---------------------------------------------------------------------

    def value(self) -> sp.Expr | Vec3:
        """An expression: a sympy scalar or a Vec3."""
        return unwrap(self.expression())

    def scalar(self) -> sp.Expr:
        """An expression that must be a scalar."""
        tok = self.peek()
        value = self.expression()
        if isinstance(value, VecTerm):
            raise self.error("expected a number or expression, but this is a vector", tok)
        return value.expr

    def vector(self) -> Vec3:
        """An expression that must be a vector."""
        tok = self.peek()
        value = self.expression()
        if not isinstance(value, VecTerm):
            raise self.error(
                "expected a vector (x, y, z), but this is a single number",
                tok,
                "write a vector as (1, 0, -2)",
            )
        return value.vec3()

    def equation(self) -> Equation:
        """``expression = expression``."""
        start = self.peek()
        lhs = self.expression()
        if not self.at("="):
            raise self.error(f"expected '=' but found {self.peek()}")
        self.advance()
        rhs = self.expression()
        if self.at("="):
            raise self.error("two '=' signs in one equation", hint="separate equations with commas")
        return Equation(unwrap(lhs), unwrap(rhs), start.pos, self._end_column())

    def item(self) -> Item:
        """A word (any name that cannot start an expression), an equation, or an expression."""
        tok = self.peek()
        if tok.kind == "name" and not self._is_expression_name(tok.text):
            self.advance()
            return Word(tok.text.lower(), tok.pos)
        lhs = self.expression()
        if self.accept("="):
            rhs = self.expression()
            return Equation(unwrap(lhs), unwrap(rhs), tok.pos, self._end_column())
        return unwrap(lhs)

    def sequence(self, item: Callable[[], _T] | None = None) -> list[Located[_T]]:
        """Items separated by ',', ';', 'and' or line breaks."""
        read = item or self.item
        items: list[Located[_T]] = []
        while True:
            start = self.peek().pos
            value = read()
            items.append(Located(value, start, self._end_column()))  # type: ignore[arg-type]
            if self.at(",") or self.at(";"):
                self.check_comma_decimal(self.i)
                self.advance()
                self.accept_word("and")
            elif not (self.accept_word("and") or (self.peek().newline and not self.at_end())):
                return items
            if self.at_end():
                return items

    def _end_column(self) -> int:
        return self.previous.end if self.previous else 0

    # ----- expression grammar -----------------------------------------------------------------

    def expression(self) -> Value:
        """A scalar or vector expression (unwrap it with :func:`unwrap`)."""
        left = self._term()
        while self.at("op", "+") or self.at("op", "-"):
            tok = self.advance()
            right = self._term()
            left = self._add(left, right, tok)
        return left

    def _term(self) -> Value:
        left = self._unary()
        while True:
            tok = self.peek()
            if tok.kind == "op" and tok.text in "*/":
                self.advance()
                right = self._unary()
                left = (
                    self._mul(left, right, tok) if tok.text == "*" else self._div(left, right, tok)
                )
            elif self._starts_factor(tok) and not tok.newline:
                if tok.kind == "num":
                    prev = self.previous
                    raise self.error(
                        f"missing an operator before the number {tok.text}",
                        tok,
                        f"write {prev.text if prev else ''}*{tok.text} for a product"
                        if prev is not None and prev.kind == "num"
                        else "put an operator (+ − × /) between the parts",
                    )
                right = self._power()
                left = self._mul(left, right, tok)
            else:
                return left

    def _starts_factor(self, tok: Token) -> bool:
        if tok.kind in ("num", "(", "sqrt"):
            return True
        return tok.kind == "name" and tok.text.lower() not in self.words

    def _is_expression_name(self, name: str) -> bool:
        return (
            name == "sqrt"
            or bool(_SQRT_NAME.match(name))
            or (bool(name) and all(c in self.variables for c in name))
        )

    def _unary(self) -> Value:
        negative = False
        while self.at("op", "+") or self.at("op", "-"):
            negative ^= self.advance().text == "-"
        value = self._power()
        return V.neg(value) if negative else value

    def _power(self) -> Value:
        base = self._postfix()
        chain: list[tuple[Token, Value]] = []
        while self.at("op", "^"):
            tok = self.advance()
            negative = False
            while self.at("op", "+") or self.at("op", "-"):
                negative ^= self.advance().text == "-"
            operand = self._postfix()
            chain.append((tok, V.neg(operand) if negative else operand))
        if not chain:
            return base
        exponent = chain[-1][1]  # right-associative: a^b^c = a^(b^c), each exponent checked
        for k in range(len(chain) - 1, 0, -1):
            exponent = self._raise(chain[k - 1][1], exponent, chain[k][0])
        return self._raise(base, exponent, chain[0][0])

    def _postfix(self) -> Value:
        value = self._atom()
        while self.at("sup"):
            tok = self.advance()
            value = self._raise(value, Term(sp.Integer(tok.value)), tok)  # type: ignore[arg-type]
        return value

    def _atom(self) -> Value:
        tok = self.peek()
        if tok.kind == "num":
            self.advance()
            return Term(tok.value)  # type: ignore[arg-type]
        if tok.kind == "(":
            return self._group()
        if tok.kind == "sqrt":
            self.advance()
            return self._sqrt(tok)
        if tok.kind == "name":
            return self._name()
        prev = self.previous
        if tok.kind == "end":
            message = f"the input ends too early: expected a value after {prev}"
        elif prev is None:
            message = f"expected a value but found {tok}"
        else:
            message = f"expected a value after {prev} but found {tok}"
        raise self.error(message, tok)

    def _group(self) -> Value:
        opener = self.advance()
        if self.at(")"):
            raise self.error("empty brackets '()'", opener, "put a number or a vector inside")
        items = [self.expression()]
        commas: list[int] = []
        while self.at(","):
            commas.append(self.i)
            self.advance()
            if self.at(")"):
                raise self.error("a comma with nothing after it", self.tokens[commas[-1]])
            items.append(self.expression())
        if not self.at(")"):
            raise self.error(f"expected ',' or ')' but found {self.peek()}")
        self.advance()
        if len(items) == 1:
            return items[0]
        if len(items) != 3:
            tight = [index for index in commas if self.tight_comma(index)]
            if tight and len(items) - len(tight) == 3:  # (0,5, 1, 2): 0,5 meant 0.5
                self.comma_decimal_error(tight[0])
            raise self.error(
                f"a vector has 3 components (x, y, z), but this one has {len(items)}",
                opener,
                "write a vector as (1, 0, -2)",
            )
        if any(isinstance(c, VecTerm) for c in items):
            raise self.error("a vector cannot have a vector as a component", opener)
        return VecTerm(tuple(items))  # type: ignore[arg-type]

    def _sqrt(self, tok: Token) -> Value:
        """The operand of √ / sqrt: an atom (optionally negated)."""
        if self.at("sqrt") or self.at("name", "sqrt") or self.at_word("sqrt"):
            raise LimitError(
                f"a surd inside a surd (column {self.peek().pos + 1}) is not supported: "
                "raysolve takes square roots of rational numbers only"
            )
        negative = False
        while self.at("op", "-") or self.at("op", "+"):
            negative ^= self.advance().text == "-"
        if self.at_end():
            raise self.error("√ with nothing after it", tok, "write sqrt(2) or √2")
        arg = self._atom()
        if negative:
            arg = V.neg(arg)
        return self._root(arg, tok)

    def _root(self, arg: Value, tok: Token) -> Term:
        if isinstance(arg, VecTerm):
            raise self.error("cannot take the square root of a vector", tok)
        value = arg.expr
        if value.free_symbols:
            names = ", ".join(sorted(str(s) for s in value.free_symbols))
            raise self.error(
                f"√ of an expression with {names} in it",
                tok,
                "raysolve takes square roots of numbers only",
            )
        if not value.is_Rational:
            raise LimitError(
                f"a surd inside a surd (column {tok.pos + 1}) is not supported: "
                "raysolve takes square roots of rational numbers only"
            )
        if value < 0:
            raise LimitError(
                f"√({value}) at column {tok.pos + 1} is not a real number: "
                "raysolve works with real numbers only"
            )
        return Term(sp.sqrt(value))

    def _name(self) -> Value:
        tok = self.advance()
        name = tok.text
        if name in self.variables:
            return Term(SYMBOLS[name], 1)
        if name == "sqrt":
            return self._sqrt(tok)
        match = _SQRT_NAME.match(name)
        if match:
            return self._root(Term(sp.Integer(int(match.group(1)))), tok)
        if len(name) > 1 and all(c in self.variables for c in name):  # xy, 2xyz
            value: Term = Term(SYMBOLS[name[0]], 1)
            for c in name[1:]:
                value = V.mul(value, Term(SYMBOLS[c], 1))
            return value
        match = _VAR_DIGITS.match(name)
        if match:
            v, n = match.groups()
            raise self.error(
                f"unknown name '{name}'",
                tok,
                f"write {v}^{n} or {v}{_superscript(n)} for a power, or {n}{v} for {n} times {v}",
            )
        if name in VARIABLES or all(c in VARIABLES for c in name):
            allowed = ", ".join(self.variables) if self.variables else "no variables"
            raise self.error(
                f"'{name}' is not allowed in {self.what}",
                tok,
                self.hint or f"this may contain {allowed}",
            )
        if name.lower() in self.words:
            raise self.error(f"unexpected word '{name}'", tok)
        known = ", ".join(self.variables)
        raise self.error(
            f"unknown name '{name}'",
            tok,
            f"raysolve knows {known + ', ' if known else ''}sqrt and √, and numbers such as "
            "1/2, 0.5 and 0·5",
        )

    # ----- operations with their type errors ---------------------------------------------------

    def _add(self, a: Value, b: Value, tok: Token) -> Value:
        sign = -1 if tok.text == "-" else 1
        if isinstance(a, Term) and isinstance(b, Term):
            return V.add(a, b, sign)
        if isinstance(a, VecTerm) and isinstance(b, VecTerm):
            return VecTerm(tuple(V.add(p, q, sign) for p, q in zip(a.items, b.items, strict=True)))  # type: ignore[arg-type]
        raise self.error(
            f"cannot {'add' if sign > 0 else 'subtract'} a number and a vector",
            tok,
            "write a vector as (1, 0, -2) and a ray as (1, 0, 0) + t(1, 0, -2)",
        )

    def _mul(self, a: Value, b: Value, tok: Token) -> Value:
        if isinstance(a, Term) and isinstance(b, Term):
            return V.mul(a, b)
        if isinstance(a, VecTerm) and isinstance(b, VecTerm):
            raise self.error(
                "cannot multiply two vectors",
                tok,
                "multiply a vector by a number, as in t(1, 0, -2)",
            )
        k, vec = (a, b) if isinstance(a, Term) else (b, a)
        return VecTerm(tuple(V.mul(k, c) for c in vec.items))  # type: ignore[union-attr,arg-type]

    def _div(self, a: Value, b: Value, tok: Token) -> Value:
        if isinstance(b, VecTerm):
            raise self.error("cannot divide by a vector", tok)
        if b.expr.free_symbols:
            names = ", ".join(sorted(str(s) for s in b.expr.free_symbols))
            raise self.error(
                f"cannot divide by an expression with {names} in it",
                tok,
                "divide by numbers only, e.g. x/2",
            )
        if V.is_zero(b.expr):
            raise self.error("division by zero", tok)
        if isinstance(a, VecTerm):
            return VecTerm(tuple(V.div(c, b) for c in a.items))  # type: ignore[arg-type]
        return V.div(a, b)

    def _raise(self, base: Value, exponent: Value, tok: Token) -> Value:
        """base ** exponent, refusing anything but a whole exponent 0 … MAX_POWER."""
        hint = f"use whole-number powers from 0 to {V.MAX_POWER}, such as x^2 or x²"
        if isinstance(exponent, VecTerm):
            raise self.error("an exponent cannot be a vector", tok, hint)
        e = exponent.expr
        if e.free_symbols:
            raise self.error("an exponent must be a number, not an expression", tok, hint)
        if not e.is_Rational:
            raise self.error(f"the exponent {e} is not a whole number", tok, hint)
        if not e.is_Integer:
            raise self.error(
                f"the exponent {e} is a fraction", tok, "write sqrt(…) or √ for a square root"
            )
        if e < 0:
            raise self.error(
                f"the exponent {e} is negative", tok, "write a fraction instead, such as 1/2^3"
            )
        if e > V.MAX_POWER:
            shown = str(e) if len(str(e)) <= 12 else f"{str(e)[:6]}…"
            raise LimitError(
                f"the exponent {shown} (column {tok.pos + 1}) is too large: raysolve allows "
                f"powers up to {V.MAX_POWER}"
            )
        if isinstance(base, VecTerm):
            raise self.error("a vector cannot be raised to a power", tok)
        return V.power(base, int(e))


def _superscript(digits: str) -> str:
    return "".join("⁰¹²³⁴⁵⁶⁷⁸⁹"[int(d)] for d in digits)


def parse_expression(text: str, variables: Iterable[str] = VARIABLES) -> sp.Expr:
    """A scalar expression in ``variables`` (symbols are real: ``Symbol('t', real=True)``)."""
    p = Parser(text, variables, what="an expression", hint="write an expression such as 2x - z")
    value = p.scalar()
    p.expect_end()
    return value


def parse_equation(text: str, variables: Iterable[str] = VARIABLES) -> tuple[sp.Expr, sp.Expr]:
    """A scalar equation ``lhs = rhs`` → (lhs, rhs); use :meth:`Parser.equation` for vectors."""
    p = Parser(text, variables, what="an equation", hint="write an equation such as 3t = 2")
    eq = p.equation()
    p.expect_end()
    for side in (eq.lhs, eq.rhs):
        if isinstance(side, Vec3):
            raise p.error("expected an equation between numbers, but one side is a vector", 0)
    return eq.lhs, eq.rhs  # type: ignore[return-value]
