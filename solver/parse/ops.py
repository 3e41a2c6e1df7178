"""Arithmetic on parsed values (scalars and vectors) with the grammar's type rules and limits.

A rule broken by the *kind* of value (a vector to a power, a division by x) raises
:class:`Problem`, which the parser turns into a ParseError at the operator's column; a value
too big for the engine raises :class:`~solver.errors.LimitError` at once.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NoReturn

import sympy as sp

from ..errors import LimitError, NegativeRoot
from . import values as V
from .cursor import Cursor, T
from .guard import sympy_bug
from .tokens import Token
from .values import Term, Value, VecTerm


class Problem(Exception):
    """A value-level error: ``message`` and ``hint``, placed by the parser."""

    def __init__(self, message: str, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint


def add(a: Value, b: Value, sign: int) -> Value:
    """a + b or a − b (``sign`` −1): two scalars or two vectors."""
    if isinstance(a, Term) and isinstance(b, Term):
        return V.add(a, b, sign)
    if isinstance(a, VecTerm) and isinstance(b, VecTerm):
        (a0, a1, a2), (b0, b1, b2) = a.items, b.items
        return VecTerm((V.add(a0, b0, sign), V.add(a1, b1, sign), V.add(a2, b2, sign)))
    raise Problem(
        f"cannot {'add' if sign > 0 else 'subtract'} a number and a vector",
        "write a vector as (1, 0, -2) and a ray as (1, 0, 0) + t(1, 0, -2)",
    )


def mul(a: Value, b: Value) -> Value:
    """a·b: scalars, or a scalar and a vector."""
    if isinstance(a, Term) and isinstance(b, Term):
        return V.mul(a, b)
    if isinstance(a, VecTerm) and isinstance(b, VecTerm):
        raise Problem(
            "cannot multiply two vectors",
            "multiply a vector by a number, as in t(1, 0, -2)",
        )
    k, vec = (a, b) if isinstance(a, Term) else (b, a)
    c0, c1, c2 = vec.items  # type: ignore[union-attr]
    return VecTerm((V.mul(k, c0), V.mul(k, c1), V.mul(k, c2)))  # type: ignore[arg-type]


def div(a: Value, b: Value) -> Value:
    """a / b for a non-zero constant b."""
    if isinstance(b, VecTerm):
        raise Problem("cannot divide by a vector")
    if b.symbols:
        names = ", ".join(sorted(str(s) for s in b.symbols))
        raise Problem(
            f"cannot divide by an expression with {names} in it",
            "divide by numbers only, e.g. x/2",
        )
    if (not b.poly) if b.flat else V.is_zero(b.expr):
        raise Problem("division by zero")
    if isinstance(a, VecTerm):
        return VecTerm(tuple(V.div(c, b) for c in a.items))  # type: ignore[arg-type]
    return V.div(a, b)


def power(base: Value, exponent: Value, column: int) -> Value:
    """base ** exponent, refusing anything but a whole exponent 0 … MAX_POWER."""
    hint = f"use whole-number powers from 0 to {V.MAX_POWER}, such as x^2 or x²"
    if isinstance(exponent, VecTerm):
        raise Problem("an exponent cannot be a vector", hint)
    n = exponent.rational()
    if isinstance(base, Term) and n is not None and n.denominator == 1 and 0 <= n <= V.MAX_POWER:
        return V.power(base, int(n))  # the common case, read without sympy
    e = exponent.expr
    if e.free_symbols:
        raise Problem("an exponent must be a number, not an expression", hint)
    if not e.is_Rational:
        raise Problem(f"the exponent {e} is not a whole number", hint)
    if not e.is_Integer:
        raise Problem(f"the exponent {e} is a fraction", "write sqrt(…) or √ for a square root")
    if e < 0:
        raise Problem(f"the exponent {e} is negative", "write a fraction instead, such as 1/2^3")
    if e > V.MAX_POWER:
        shown = str(e) if len(str(e)) <= 12 else f"{str(e)[:6]}…"
        raise LimitError(
            f"the exponent {shown} (column {column + 1}) is too large: raysolve allows "
            f"powers up to {V.MAX_POWER}"
        )
    if isinstance(base, VecTerm):
        raise Problem("a vector cannot be raised to a power")
    return V.power(base, int(e))


def root(arg: Value, column: int) -> Term:
    """√arg for a non-negative rational arg."""
    if isinstance(arg, VecTerm):
        raise Problem("cannot take the square root of a vector")
    q = arg.rational()
    if q is not None and q >= 0:
        return V.root(q)
    value = arg.expr
    if value.free_symbols:
        names = ", ".join(sorted(str(s) for s in value.free_symbols))
        raise Problem(
            f"√ of an expression with {names} in it",
            "raysolve takes square roots of numbers only",
        )
    if not value.is_Rational:
        raise LimitError(
            f"a surd inside a surd (column {column + 1}) is not supported: "
            "raysolve takes square roots of rational numbers only"
        )
    if value < 0:
        raise NegativeRoot(
            f"√({value}) at column {column + 1} is not a real number: "
            "raysolve works with real numbers only",
            value,
        )
    return Term(sp.sqrt(value))


class Operators(Cursor):
    """The operations above as parser methods (a mixin of :class:`~solver.parse.expr.Parser`):
    a :class:`Problem` becomes a ParseError placed at the operator's token."""

    def _add(self, a: Value, b: Value, tok: Token) -> Value:
        if isinstance(a, Term) != isinstance(b, Term):
            scalar = a if isinstance(a, Term) else b
            if T in scalar.symbols:  # (1, 0, 0) + t
                raise self.error(
                    "t must multiply the ray's direction vector",
                    tok,
                    "write a ray as (1, 0, 0) + t(1, 0, -2)",
                )
        try:  # what _apply does, without its call (a sum and a product are the commonest)
            return add(a, b, -1 if tok.text == "-" else 1)
        except (Problem, ValueError) as err:
            self._failed(err, tok)

    def _mul(self, a: Value, b: Value, tok: Token) -> Value:
        try:  # as _add
            return mul(a, b)
        except (Problem, ValueError) as err:
            self._failed(err, tok)

    def _div(self, a: Value, b: Value, tok: Token) -> Value:
        return self._apply(tok, div, a, b)

    def _raise(self, base: Value, exponent: Value, tok: Token) -> Value:
        return self._apply(tok, power, base, exponent, tok.pos)

    def _root(self, arg: Value, tok: Token) -> Term:
        return self._apply(tok, root, arg, tok.pos)  # type: ignore[return-value]

    def _apply(self, tok: Token, op: Callable[..., Value], *args: object) -> Value:
        try:  # what V.sympy_guard() does, without a context manager made per operation
            return op(*args)
        except (Problem, ValueError) as err:
            self._failed(err, tok)

    def _failed(self, err: Exception, tok: Token) -> NoReturn:
        """Raise an operation's failure at ``tok``: a Problem as the parser's error there,
        sympy's factorisation bug as a LimitError, any other ValueError as it was."""
        if isinstance(err, Problem):
            raise self.error(err.message, tok, err.hint) from None
        limit = sympy_bug(err)
        if limit is None:
            raise err
        raise limit from err
